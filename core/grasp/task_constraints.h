#pragma once
// The paper's Table 1 tasks as checks on a closed grasp, made from the object's part regions and
// independent of the planner: what "the grasp fits the task" means for eval-plan and the tests.
//   pour-water     (mug)    no hand geometry over the opening (inside its box or above it)
//   answer-call    (phone)  every object contact on the grip
//   pull-push      (handle) power grasp: palm and all three fingers touch, at the grip's mid-third
//   push-sideways  (handle) hook grasp: fingers touch, the palm does not, at the mid-third
//   ("at the mid-third": every contact on the grip, the mean contact in the grip_mid box)
//   hold-and-drill (drill)  every object contact on the grip
#include <string>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

struct ConstraintCheck {
  bool ok = false;
  std::string detail;      // why it fails, or what was checked
  double shortfall = 1.0;  // 0 when ok; else how far from holding: one per unmet condition, fractions
                           // for contacts off the part or links over the opening (searches climb it)
};

// The tasks known for a class ("mug" -> {"pour-water"}), empty for an unknown class.
std::vector<std::string> tasksOfClass(const std::string& objectClass);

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
