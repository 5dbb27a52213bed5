#include "core/common/internal/json_pose.h"

#include <cmath>
#include <stdexcept>

namespace semgrasp::json_io {

nlohmann::json vec3Json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d vec3(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("a 3-vector must be an array of 3 numbers");
  const Eigen::Vector3d v(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
  if (!v.allFinite()) throw std::runtime_error("a 3-vector is not finite");
  return v;
}

nlohmann::json poseJson(const StoredPose& p) {
  const Eigen::Quaterniond& q = p.rotation;
  return {{"position", vec3Json(p.position)}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

StoredPose pose(const nlohmann::json& j) {
  const nlohmann::json& q = j.at("quaternion_wxyz");
  if (!q.is_array() || q.size() != 4) throw std::runtime_error("pose quaternion_wxyz must be an array of 4 numbers");
  const Eigen::Quaterniond quat(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>());
  if (!quat.coeffs().allFinite()) throw std::runtime_error("pose is not finite");
  if (std::abs(quat.norm() - 1.0) > 1e-3) throw std::runtime_error("pose quaternion is not unit length");
  return {vec3(j.at("position")), quat};
}

}  // namespace semgrasp::json_io
