#include "core/common/stored_pose.h"

namespace semgrasp {

StoredPose StoredPose::of(const Eigen::Isometry3d& pose) { return {pose.translation(), Eigen::Quaterniond(pose.linear())}; }

Eigen::Isometry3d StoredPose::isometry() const {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = rotation.normalized().toRotationMatrix();
  p.translation() = position;
  return p;
}

}  // namespace semgrasp
