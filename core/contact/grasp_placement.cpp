#include "core/contact/grasp_placement.h"

#include <cmath>

#include "core/common/error.h"

namespace semgrasp {

Eigen::Isometry3d wristOnViewSphere(const HandModel& hand, const Eigen::Vector3d& centre, const ViewDirection& dir,
                                    double distance, double rollRad) {
  if (!std::isfinite(dir.latDeg) || !std::isfinite(dir.lonDeg) || !std::isfinite(rollRad) || !centre.allFinite())
    throw InvalidArgument("approach direction, roll and centre must be finite");
  if (!(distance > 0) || !std::isfinite(distance)) throw InvalidArgument("approach distance must be positive");
  if (dir.latDeg < -90 || dir.latDeg > 90) throw InvalidArgument("approach latitude must be within [-90, 90] degrees");
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.linear() = viewRotation(dir, rollRad);
  palm.translation() = centre + distance * dir.unit();
  return palm * hand.palmFrame().inverse();
}

Eigen::Isometry3d palmPose(const HandModel& hand, const HandState& state) { return state.wrist * hand.palmFrame(); }

}  // namespace semgrasp
