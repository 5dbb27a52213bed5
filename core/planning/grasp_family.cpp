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

bool nearlySameState(const HandModel& hand, const HandState& s, const HandState& t) {
  if ((s.wrist.translation() - t.wrist.translation()).norm() > 0.003) return false;
  if (Eigen::AngleAxisd(s.wrist.linear().transpose() * t.wrist.linear()).angle() > 3.0 * M_PI / 180) return false;
  for (int ji : hand.reportedJoints()) {
    const int i = hand.joints()[static_cast<size_t>(ji)].stateIndex;
    if (std::abs(s.joints[i] - t.joints[i]) > 0.02) return false;
  }
  return true;
}

}  // namespace semgrasp
