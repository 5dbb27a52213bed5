#pragma once
// The ranking distance of the paper's eq. 1 between two grasps:
//   dist(G1, G2) = 1/2 sum_m min_n |c1_m - c2_n| + 1/2 sum_m min_n |c2_m - c1_n| + alpha |js1 - js2|
// with c the contact positions in the hand frame (here: the tactile contacts) and js the joint
// values. Metres plus alpha * radians; Dang's code used alpha = 100 per radian of spread only, we
// take the whole joint vector.
#include <Eigen/Core>
#include <vector>

namespace semgrasp {

// Infinity when exactly one side has no contacts (nothing to compare); 0 contact term when both
// have none. Throws InvalidArgument when the joint vectors differ in size or alpha < 0.
double graspDistance(const std::vector<Eigen::Vector3d>& contacts1, const std::vector<double>& joints1,
                     const std::vector<Eigen::Vector3d>& contacts2, const std::vector<double>& joints2, double alpha);

}  // namespace semgrasp
