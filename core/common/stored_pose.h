#pragma once
// A rigid pose as a stored record holds it: a position (metres) and a unit quaternion, kept as
// they were read or written. A rotation matrix turned into a quaternion and back moves the last
// digits, so a record that kept its poses as matrices would not write back the numbers it was
// read with, and a plan on it in memory would not be the plan on its file.
#include <Eigen/Geometry>

namespace semgrasp {

struct StoredPose {
  static StoredPose of(const Eigen::Isometry3d& pose);  // the rotation's quaternion as Eigen gives it
  Eigen::Isometry3d isometry() const;                   // the quaternion normalised, as a rotation matrix

  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

}  // namespace semgrasp
