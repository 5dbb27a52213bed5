#include "core/planning/grasp_distance.h"

#include <cmath>
#include <limits>

#include "core/common/error.h"

namespace semgrasp {

namespace {
double halfNearestSum(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  double sum = 0.0;
  for (const auto& a : from) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& b : to) best = std::min(best, (a - b).norm());
    sum += best;
  }
  return 0.5 * sum;
}
}  // namespace

double graspDistance(const std::vector<Eigen::Vector3d>& contacts1, const std::vector<double>& joints1,
                     const std::vector<Eigen::Vector3d>& contacts2, const std::vector<double>& joints2, double alpha) {
  if (joints1.size() != joints2.size()) throw InvalidArgument("grasp distance: the two grasps have different joint counts");
  if (!(alpha >= 0) || !std::isfinite(alpha)) throw InvalidArgument("grasp distance: alpha must be a non-negative number");
  double js = 0.0;
  for (size_t i = 0; i < joints1.size(); ++i) js += (joints1[i] - joints2[i]) * (joints1[i] - joints2[i]);
  const double jointTerm = alpha * std::sqrt(js);
  if (contacts1.empty() != contacts2.empty()) return std::numeric_limits<double>::infinity();
  return halfNearestSum(contacts1, contacts2) + halfNearestSum(contacts2, contacts1) + jointTerm;
}

}  // namespace semgrasp
