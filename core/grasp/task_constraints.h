#pragma once
// The paper's Table 1 tasks as checks on a closed grasp, made from the object's part regions and
// independent of the planner: what "the grasp fits the task" means for eval-plan and the tests.
// Which class has which task, the parts each reads and its rule are the vocabulary's table
// (core/vocabulary/task_vocabulary.h). Each rule, then its geometric test:
//   pour-water     (mug)    No part of the hand is over the opening.
//       No link triangle reaches into the opening's column: the ellipse inscribed in the opening
//       box's footprint (a mouth is round; the box's corners lie outside it), from the box's
//       bottom upward without limit. Each triangle's part above the bottom, seen from above, is
//       tested against the ellipse, so a link surface crossing the column with every vertex
//       outside fails. (internal/task_geometry.h also keeps the box-prism separating-axis test.)
//   answer-call    (phone)  The hand holds the handset by its grip.
//   hold-and-drill (drill)  The hand holds the drill by its grip.
//       Every object contact is on the grip (its box, 5 mm slack), and the contacts come from at
//       least 2 sides of the hand (the palm side, each finger), so a one-finger poke fails.
//   pull-push      (handle) A power grasp at the middle of the grip.
//       The palm side and all three fingers touch, at the mid-third.
//   push-sideways  (handle) A hook: at least two fingers hold the bar in their curl, the palm free.
//       No palm-side contact, and at least 2 fingers each have a contact beyond the bar's centre
//       line from the palm by at least 1/4 of the bar's half thickness, at the mid-third. In the
//       plane perpendicular to the grip box's longest side, the bar at a contact is the object's
//       surface in the grip box within 5 mm of the contact along the bar (the box's own section
//       where the mesh has none); the half thickness is its half extent toward the palm centre.
//       A fingertip pinch across the bar, on its two sides, is at about 0 and fails.
//   At the mid-third: every contact on the grip, and the mean contact in the grip_mid box.
//   The palm side is the palm and the knuckles (the spread links, moved by no closing DOF): a
//   knuckle touching breaks a hook, serves as the palm of a power grasp, and is one side of a grip.
// ConstraintCheck::detail names the rule that failed ("FAILS: ...").
#include <string>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/mesh/object_model.h"
#include "core/vocabulary/task_vocabulary.h"

namespace semgrasp {

struct ConstraintCheck {
  bool ok = false;
  std::string detail;      // why it fails, or what was checked
  double shortfall = 1.0;  // 0 when ok; else how far from holding: one per unmet condition, fractions
                           // for contacts off the part, links over the opening (plus 10 per metre
                           // deep), sides missing from a grip, fingers not yet curled (searches climb it)
};

// The tasks of a class are the vocabulary's (tasksOfClass, core/vocabulary/task_vocabulary.h).

// The part regions a task's check reads ("pour-water" -> {"opening"}); empty for an unknown task.
std::vector<std::string> partsOfTask(const std::string& task);

// True when `object` has every part `task` needs: a bare mesh has none, so its fit is not checkable.
bool taskCheckable(const std::string& task, const ObjectModel& object);

// The part a grasp for `task` should be centred on ("grip_mid" for the handle tasks, "grip" for
// answer-call and hold-and-drill), or "" when the task says where not to be (pour-water).
std::string taskTargetPart(const std::string& task);

// Throws InvalidArgument for a task this class does not have (listing the ones it has), or when
// the object lacks the part the task needs.
ConstraintCheck checkTaskConstraint(const std::string& task, const ObjectModel& object, const HandModel& hand,
                                    const HandState& state, const std::vector<Contact>& contacts);

// The same check for a grasp expressed in another frame: `objectFromWorld` takes the state and
// the contacts into the object's (parts') frame first, e.g. to undo the yaw of a posed target.
ConstraintCheck checkTaskConstraintIn(const std::string& task, const ObjectModel& object, const HandModel& hand,
                                      const Eigen::Isometry3d& objectFromWorld, const HandState& state,
                                      const std::vector<Contact>& contacts);

}  // namespace semgrasp
