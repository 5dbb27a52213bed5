#include "core/planning/grasp_family.h"

#include <algorithm>
#include <cmath>

#include "core/contact/grasp_placement.h"

namespace semgrasp {

bool sameFamily(const HandModel& hand, const HandState& a, const HandState& b) {
  const Eigen::Isometry3d pa = palmPose(hand, a), pb = palmPose(hand, b);
  if ((pa.translation() - pb.translation()).norm() > kFamilyShiftM) return false;
  const double c = std::clamp(pa.linear().col(2).dot(pb.linear().col(2)), -1.0, 1.0);
  return std::acos(c) <= kFamilyTurnRad;
}

}  // namespace semgrasp
