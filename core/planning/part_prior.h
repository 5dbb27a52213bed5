#pragma once
// Where the task's parts are on the target, as the planner may know it. The paper's target is an
// unlabelled scan, so by default the planner carries the source's part regions over: each box is
// mapped by the bounding-box proportions of source and target, the target's box measured in the
// frame of its estimated heading (objects stand upright in their class frame, so heading and
// proportions are all that is unknown). A person who labels the target may give its own parts
// instead (onTarget: plan --target-parts). The planner uses the parts to aim its search, to
// predict whether a grasp fits the task, and to rank; the independent check of a result always
// reads the target's own parts, never these.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/mesh/object_model.h"

namespace semgrasp {

struct PartPrior {
  std::vector<PartRegion> parts;  // in the parts frame (canonical: z up, table z = 0)
  Eigen::AlignedBox3d bounds;     // of the object the parts were drawn on, parts frame
  bool onTarget = false;          // the target's own parts: `frame` is known, nothing is mapped
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // world (posed target) from parts frame, when onTarget

  bool empty() const { return parts.empty(); }
};

// The source object's parts and bounds (an empty prior when it has no parts).
PartPrior sourcePartPrior(const ObjectModel& source);

// A point of the source's frame at the same bounding-box proportions in the target's.
Eigen::Vector3d mapByProportions(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to);

// The parts on the posed target: `frame` is world-from-parts. For a source prior, `headingDeg` is
// the estimated heading: the target is turned back by it, measured, and each part mapped.
struct PlacedParts {
  std::vector<PartRegion> parts;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  Eigen::AlignedBox3d bounds;  // the target's bounding box in the parts frame
};
PlacedParts placeParts(const PartPrior& prior, const TriangleMesh& posedTarget, double headingDeg);

}  // namespace semgrasp
