#include "core/map/affordance_map.h"

#include <cmath>
#include <set>

#include "core/common/error.h"

namespace semgrasp {

namespace {
int gridCount(double lo, double hi, double step) { return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1; }
// Directions written as degrees by one program and read back: alike to far below a step.
bool sameDirection(const ViewDirection& a, const ViewDirection& b) {
  return std::abs(a.latDeg - b.latDeg) <= 1e-6 && std::abs(a.lonDeg - b.lonDeg) <= 1e-6;
}
}  // namespace

long AffordanceMap::shiftedIndex(size_t from, int dLatSteps, int dLonSteps) const {
  const ViewSphereParams& s = meta.sphere;
  const int nLon = gridCount(s.lonMinDeg, s.lonMaxDeg, s.stepDeg);
  const int nLat = gridCount(s.latMinDeg, s.latMaxDeg, s.stepDeg);
  const int lat = static_cast<int>(from / static_cast<size_t>(nLon)) + dLatSteps;
  int lon = static_cast<int>(from % static_cast<size_t>(nLon)) + dLonSteps;
  if (lat < 0 || lat >= nLat) return -1;
  const bool fullCircle = std::abs(nLon * s.stepDeg - 360.0) < 1e-6;
  if (fullCircle) {
    lon = ((lon % nLon) + nLon) % nLon;
  } else if (lon < 0 || lon >= nLon) {
    return -1;
  }
  return static_cast<long>(lat) * nLon + lon;
}

void AffordanceMap::prepareSearch() {
  const size_t n = size(), dim = static_cast<size_t>(featureSize());
  binMajor_.assign(n * dim, 0.0f);
  sums_.assign(n, 0.0f);
  for (size_t e = 0; e < n; ++e) {
    for (size_t b = 0; b < dim; ++b) {
      binMajor_[b * n + e] = features[e * dim + b];
      sums_[e] += features[e * dim + b];
    }
  }
}

void AffordanceMap::validate(const std::string& label) const {
  const auto expected = sampleViewSphere(meta.sphere);
  if (expected.size() != entries.size()) {
    throw FileError(label, "map has " + std::to_string(entries.size()) + " entries but its sampling gives " +
                               std::to_string(expected.size()));
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    if (!sameDirection(expected[i], entries[i].direction)) {
      throw FileError(label, "entry " + std::to_string(i) + " is not at its sampled direction");
    }
    for (size_t k = 0; k < entries[i].grasps.size(); ++k) {
      const GraspRecord& g = entries[i].grasps[k];
      const std::string which = "grasp " + std::to_string(k) + " of entry " + std::to_string(i);
      if (g.label.empty()) throw FileError(label, which + " has no label");
      if (!g.placement || !sameDirection(g.placement->direction, entries[i].direction))
        throw FileError(label, which + " is not placed at its entry's direction");
    }
  }
  if (features.size() != entries.size() * static_cast<size_t>(featureSize())) {
    throw FileError(label, "feature table size does not match entries x feature length");
  }
  for (const float f : features) {
    if (!std::isfinite(f) || f < 0.0f || f > 1.0f + 1e-5f) throw FileError(label, "feature value out of [0, 1] or not finite");
  }
}

std::vector<std::string> AffordanceMap::labels() const {
  std::set<std::string> all;
  for (const MapEntry& e : entries)
    for (const GraspRecord& g : e.grasps) all.insert(g.label);
  return {all.begin(), all.end()};
}

GraspRecord removeGrasp(AffordanceMap& map, long entry, long index) {
  if (entry < 0 || static_cast<size_t>(entry) >= map.size())
    throw InvalidArgument("--entry must name an entry 0.." + std::to_string(map.size() - 1) + " (see semgrasp map show)");
  auto& bag = map.entries[static_cast<size_t>(entry)].grasps;
  if (index < 0 || static_cast<size_t>(index) >= bag.size())
    throw InvalidArgument("entry " + std::to_string(entry) + " holds " + std::to_string(bag.size()) + " grasps; no #" +
                          std::to_string(index));
  GraspRecord g = std::move(bag[static_cast<size_t>(index)]);
  bag.erase(bag.begin() + index);
  return g;
}

}  // namespace semgrasp
