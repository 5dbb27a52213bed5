#pragma once
// The JSON form of a 3-vector and of a rigid pose, for the grasp record (core/grasp/grasp_record.h),
// so that a stored pose is checked in one place. Private to core: headers under internal/
// may include nlohmann, and only core's .cpp files include them (tests/unit/test_layering.cpp).
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/common/stored_pose.h"

namespace semgrasp::json_io {

nlohmann::json vec3Json(const Eigen::Vector3d& v);
// Throws std::runtime_error for anything but three finite numbers.
Eigen::Vector3d vec3(const nlohmann::json& j);

// {"position": [x, y, z], "quaternion_wxyz": [w, x, y, z]}: metres, a unit quaternion.
nlohmann::json poseJson(const StoredPose& p);
// Reads what poseJson() writes, every number as written. The quaternion may be off unit length by
// 1e-3 (a hand-edited file with four decimals; StoredPose::isometry normalises it); more, or
// anything not finite, throws std::runtime_error.
StoredPose pose(const nlohmann::json& j);

}  // namespace semgrasp::json_io
