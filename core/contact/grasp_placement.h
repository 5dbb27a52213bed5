#pragma once
// Placing the hand for a grasp: the palm frame on the view sphere around the object, looking at
// its centre, with the same frame as the depth camera of that direction (viewRotation): the
// approach axis +z toward the centre, x along the latitude line, then `rollRad` about the approach.
#include <Eigen/Geometry>

#include "core/hand/hand_model.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp {

// Wrist (root-link) pose that puts the palm frame at centre + distance * dir.unit().
Eigen::Isometry3d wristOnViewSphere(const HandModel& hand, const Eigen::Vector3d& centre, const ViewDirection& dir,
                                    double distance, double rollRad);

// The palm frame in the object frame for a hand state.
Eigen::Isometry3d palmPose(const HandModel& hand, const HandState& state);

}  // namespace semgrasp
