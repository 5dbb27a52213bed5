#include "core/map/map_query.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"

namespace semgrasp {

std::vector<double> distancesToAll(const AffordanceMap& map, const Feature& feature) {
  const size_t n = map.size(), dim = static_cast<size_t>(map.featureSize());
  if (feature.size() != dim) {
    throw InvalidArgument("feature length " + std::to_string(feature.size()) + " does not match the map's " +
                          std::to_string(dim));
  }
  std::vector<double> d(n);
  if (map.binMajor().size() != n * dim) {  // not prepared: the plain definition, entry by entry
    for (size_t i = 0; i < n; ++i) d[i] = chi2Distance(feature.data(), map.feature(i), static_cast<int>(dim));
    return d;
  }
  // Since (a-b)^2/(a+b) = a + b - 4ab/(a+b), the chi-squared distance is
  //   1/2 (sum a + sum b) - 2 sum_{a_i > 0} a_i b_i / (a_i + b_i),
  // so only the query's non-empty bins are visited, each as one contiguous column of the
  // bin-major table: a loop the compiler vectorises, with no reduction across lanes.
  std::vector<float> acc(n, 0.0f);
  float qsum = 0.0f;
  for (size_t b = 0; b < dim; ++b) {
    const float q = feature[b];
    if (q <= 0.0f) continue;
    qsum += q;
    const float* col = map.binMajor().data() + b * n;
    for (size_t e = 0; e < n; ++e) acc[e] += q * col[e] / (q + col[e]);
  }
  const auto& sums = map.featureSums();
  for (size_t e = 0; e < n; ++e) d[e] = std::max(0.0, 0.5 * (static_cast<double>(qsum) + static_cast<double>(sums[e])) - 2.0 * static_cast<double>(acc[e]));
  return d;
}

std::vector<Neighbour> nearestOf(const std::vector<double>& distances, int k) {
  if (k < 1) throw InvalidArgument("k must be at least 1");
  std::vector<Neighbour> all;
  all.reserve(distances.size());
  for (size_t i = 0; i < distances.size(); ++i) {
    if (std::isfinite(distances[i])) all.push_back({i, distances[i]});
  }
  const size_t kk = std::min(all.size(), static_cast<size_t>(k));
  auto less = [](const Neighbour& a, const Neighbour& b) { return a.distance < b.distance || (a.distance == b.distance && a.entry < b.entry); };
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kk), all.end(), less);
  all.resize(kk);
  return all;
}

std::vector<Neighbour> nearestEntries(const AffordanceMap& map, const Feature& feature, int k) {
  return nearestOf(distancesToAll(map, feature), k);
}

size_t mostAgreedNeighbour(const AffordanceMap& map, const std::vector<Neighbour>& nb, bool weighted) {
  if (nb.empty()) throw InvalidArgument("no neighbours to vote among");
  std::vector<Eigen::Vector3d> dirs;
  for (const auto& n : nb) dirs.push_back(map.entries[n.entry].direction.unit());
  const double dmin = nb.front().distance;
  size_t best = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < nb.size(); ++i) {
    double cost = 0;
    for (size_t j = 0; j < nb.size(); ++j) {
      if (j == i) continue;
      const double w = weighted ? (dmin + 1e-12) / (nb[j].distance + 1e-12) : 1.0;
      cost += w * angleBetweenDeg(dirs[i], dirs[j]);
    }
    if (cost < bestCost - 1e-12) {
      bestCost = cost;
      best = i;
    }
  }
  return best;
}

}  // namespace semgrasp
