#pragma once
// What the part prior says of a closed grasp on the target: whether it fits the task (the task's
// own check, run on the placed parts), how far from fitting it is, and how far its contacts reach
// from the centre of the task's part along that part's long axis. The placed parts are estimates,
// so the prediction is conservative by as much as the mapping is uncertain (mappingMargin): a part
// the grasp must be on is shortened by that fraction at both ends of its long axis, and the
// opening it must keep clear of is widened by it. On the source itself the margin is 0. A
// clearance (metres) is added to both, so that a grasp predicted to fit still fits when the
// wrist is a few millimetres off (grasp_robustness.h).
#include <string>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/mesh/object_model.h"
#include "core/planning/part_prior.h"

namespace semgrasp {

struct FitVerdict {
  bool predictable = false;  // the prior could judge the task
  bool fits = false;
  std::string detail;
  double shortfall = 0.0;    // ConstraintCheck::shortfall of the prediction
  double partOffset = 0.0;   // metres: farthest contact from the task part's centre along its long axis
};

// Per axis, the relative difference of the target's and the source's bounding-box sizes, at most
// `cap`; zero for the target's own parts (nothing is mapped) or an empty prior.
Eigen::Vector3d mappingMargin(const PartPrior& prior, const PlacedParts& placed, double cap);

class FitPrediction {
 public:
  // `target` (world frame, may be empty) is the target's own surface: where a check reads the
  // object's geometry (a hook's bar section), it reads the target's, inside the placed parts.
  FitPrediction(const HandModel& hand, const std::string& task, const std::string& objectClass, const PlacedParts& placed,
                const Eigen::Vector3d& margin, double clearance = 0.0, const TriangleMesh& target = {});

  // `state` and `contacts` in the world (posed target) frame.
  FitVerdict judge(const HandState& state, const std::vector<Contact>& contacts) const;
  // The conservative parts (parts frame), e.g. to aim a search at the task's part.
  const PartRegion* part(const std::string& name) const { return predicted_.part(name); }
  const std::string& task() const { return task_; }

 private:
  const HandModel& hand_;
  std::string task_;
  ObjectModel predicted_;  // the class, the conservative parts and the target's surface near them (parts frame)
  Eigen::Isometry3d partsFromWorld_ = Eigen::Isometry3d::Identity();
  bool usable_ = false;
  bool hasCentre_ = false;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();   // world: the part's long axis
};

}  // namespace semgrasp
