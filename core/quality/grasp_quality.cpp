// epsilon and volume of a grasp wrench space: checks the rank of the wrench set first (a clear
// reason instead of a qhull error for flat sets), then asks the hull layer (wrench_hull.h).
#include "core/quality/grasp_quality.h"

#include <Eigen/SVD>
#include <algorithm>

#include "core/common/error.h"
#include "core/quality/wrench_hull.h"

namespace semgrasp {
namespace {

// A wrench set whose k-th singular value is below kRankTol * sigma_1 counts as spanning fewer
// than k dimensions. That loses nothing real: with u the k-th singular vector, every wrench has
// |w . u| <= sigma_k, so epsilon <= sigma_k anyway.
constexpr double kRankTol = 1e-9;
// |signed distance| below this (relative to the largest wrench) is "on the boundary".
constexpr double kBoundaryTol = 1e-12;

using WrenchRows = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

// Exact duplicates removed, first occurrences kept in their original order (contact by contact:
// the order decides ties in the lazy hull, so it stays the caller's).
std::vector<Wrench> distinct(const std::vector<Wrench>& w) {
  std::vector<size_t> order(w.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (w[a] == w[b]) return a < b;
    return std::lexicographical_compare(w[a].data(), w[a].data() + 6, w[b].data(), w[b].data() + 6);
  });
  std::vector<char> keep(w.size(), 1);
  for (size_t k = 1; k < order.size(); ++k) {
    if (w[order[k]] == w[order[k - 1]]) keep[order[k]] = 0;
  }
  std::vector<Wrench> out;
  for (size_t i = 0; i < w.size(); ++i)
    if (keep[i] != 0) out.push_back(w[i]);
  return out;
}

// Descending, padded with zeros when there are fewer than 6 rows.
Eigen::Matrix<double, 6, 1> singularValues(const WrenchRows& m) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 6>> svd(m);
  Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
  s.head(svd.singularValues().size()) = svd.singularValues();
  return s;
}

int rankAbove(const Eigen::Matrix<double, 6, 1>& singular, double tol) {
  return static_cast<int>((singular.array() > tol).count());
}

}  // namespace

GraspQuality wrenchSetQuality(const std::vector<Wrench>& wrenches, bool computeVolume) {
  for (size_t i = 0; i < wrenches.size(); ++i) {
    if (!wrenches[i].allFinite()) throw InvalidArgument("wrench " + std::to_string(i) + " is not finite");
  }
  const std::vector<Wrench> w = distinct(wrenches);
  GraspQuality q;
  q.wrenchCount = static_cast<int>(w.size());
  if (w.empty()) {
    q.reason = "no wrenches";
    return q;
  }
  WrenchRows m(static_cast<Eigen::Index>(w.size()), 6);
  double maxNorm = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    m.row(static_cast<Eigen::Index>(i)) = w[i].transpose();
    maxNorm = std::max(maxNorm, w[i].norm());
  }
  const Eigen::Matrix<double, 6, 1> singular = singularValues(m);
  const double rankTol = kRankTol * singular[0];
  const int rank = rankAbove(singular, rankTol);
  if (rank < 6) {
    q.reason = "wrenches span only " + std::to_string(rank) + " of 6 dimensions";
    return q;
  }
  const WrenchRows centred = m.rowwise() - m.colwise().mean();
  if (rankAbove(singularValues(centred), rankTol) < 6) {
    q.reason = "the wrenches lie in a 5-D hyperplane that misses the origin (origin outside the grasp wrench space)";
    return q;
  }
  const std::vector<double> points(m.data(), m.data() + m.size());
  const hull::FacetDistance nearest = hull::nearestFacetDistance(points, computeVolume);
  if (!nearest.ok) {
    q.reason = "qhull failed: " + nearest.error;
    return q;
  }
  const double boundaryTol = kBoundaryTol * maxNorm;
  if (nearest.distance > boundaryTol) {
    q.epsilon = nearest.distance;
    q.forceClosure = true;
  } else if (nearest.distance >= -boundaryTol) {
    q.reason = "origin on the boundary of the grasp wrench space";
  } else {
    q.reason = "origin outside the grasp wrench space";
  }
  if (computeVolume) {
    if (nearest.volumeOk) {
      q.volume = nearest.volume;
    } else if (q.reason.empty()) {
      q.reason = "qhull failed to compute the volume: " + nearest.error;
    }
  }
  return q;
}

GraspQuality evaluateGraspQuality(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centerOfMass,
                                  double maxRadius, const QualityParams& params) {
  const std::vector<Wrench> w = contactWrenches(contacts, centerOfMass, maxRadius, params);  // validates
  if (contacts.size() < 2) {
    // One contact pushes only inside its cone (n . f > 0): never force closure, never 6-D.
    GraspQuality q;
    q.wrenchCount = static_cast<int>(distinct(w).size());
    q.reason = "fewer than 2 contacts (got " + std::to_string(contacts.size()) + ")";
    return q;
  }
  return wrenchSetQuality(w, params.computeVolume);
}

}  // namespace semgrasp
