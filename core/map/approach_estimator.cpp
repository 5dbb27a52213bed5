#include "core/map/approach_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/common/error.h"

namespace semgrasp {

namespace {

// Each view's distances divided by its best over the entries still admitted (JointScore::Relative).
void scaleToBest(std::vector<double>& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const double x : d) best = std::min(best, x);
  if (!std::isfinite(best)) return;
  constexpr double kExactMatch = 1e-9;  // a view identical to an entry: the scale of a float feature's rounding
  for (double& x : d) x /= std::max(best, kExactMatch);
}

}  // namespace

ApproachEstimate estimateApproach(const AffordanceMap& map, const std::vector<ViewObservation>& views,
                                  const EstimatorParams& params) {
  if (views.empty()) throw InvalidArgument("no view to estimate from");
  float mass = 0;
  for (const float f : views.front().feature) mass += f;
  if (mass <= 0.0f) throw Error("the object is not in view (the depth image holds no object pixel)");
  const double inf = std::numeric_limits<double>::infinity();
  // Which entries are candidates: inside the gravity prior's window, and kept on the map by every
  // motion.
  std::vector<bool> admitted(map.size(), true);
  if (params.gravityPrior) {
    // A sensor's elevation falls anywhere, and a coarse map's rings may all lie further from it
    // than the tolerance: the nearest ring is then kept, as the elevation's best reading.
    double nearestRing = inf;
    for (const auto& e : map.entries) nearestRing = std::min(nearestRing, std::abs(e.direction.latDeg - params.knownLatDeg));
    const double window = std::max(params.latToleranceDeg, nearestRing) + 1e-9;
    for (size_t i = 0; i < map.size(); ++i) admitted[i] = std::abs(map.entries[i].direction.latDeg - params.knownLatDeg) <= window;
  }
  for (size_t v = 1; v < views.size(); ++v)
    for (size_t i = 0; i < map.size(); ++i) admitted[i] = admitted[i] && map.shiftedIndex(i, views[v].dLatSteps, views[v].dLonSteps) >= 0;
  // View v's distance at entry i is to the entry its motion reaches from i.
  std::vector<double> total(map.size(), 0.0);
  for (size_t v = 0; v < views.size(); ++v) {
    const std::vector<double> dv = distancesToAll(map, views[v].feature);
    std::vector<double> atEntry(map.size(), inf);
    for (size_t i = 0; i < map.size(); ++i)
      if (admitted[i]) atEntry[i] = dv[static_cast<size_t>(map.shiftedIndex(i, views[v].dLatSteps, views[v].dLonSteps))];
    if (params.joint == JointScore::Relative && views.size() > 1) scaleToBest(atEntry);
    for (size_t i = 0; i < map.size(); ++i) total[i] += atEntry[i];
  }
  ApproachEstimate est;
  est.neighbours = nearestOf(total, params.k);
  if (est.neighbours.empty()) throw Error("no map entry is consistent with the hand motions given");
  est.chosen = mostAgreedNeighbour(map, est.neighbours, params.weightedVote);
  est.entry = est.neighbours[est.chosen].entry;
  est.direction = map.entries[est.entry].direction;
  if (params.gravityPrior && params.knownElevation) est.direction.latDeg = params.knownLatDeg;
  return est;
}

std::vector<std::pair<int, int>> parseExtraViews(const std::string& spec, double stepDeg) {
  // Grammar: item[;item...], item = "lon:" or "lat:" followed by comma-separated degrees.
  std::vector<std::pair<int, int>> out;
  if (spec.empty() || spec == "none") return out;
  std::stringstream items(spec);
  for (std::string item; std::getline(items, item, ';');) {
    const auto colon = item.find(':');
    const std::string axis = colon == std::string::npos ? "" : item.substr(0, colon);
    if (axis != "lon" && axis != "lat") throw InvalidArgument("extra views \"" + spec + "\": expected lon:DEG[,DEG] or lat:DEG[,DEG]");
    std::stringstream degs(item.substr(colon + 1));
    for (std::string d; std::getline(degs, d, ',');) {
      char* end = nullptr;
      const double deg = std::strtod(d.c_str(), &end);
      if (d.empty() || *end != '\0') throw InvalidArgument("extra views: \"" + d + "\" is not a number");
      const double steps = deg / stepDeg;
      if (std::abs(steps - std::round(steps)) > 1e-6 || std::round(steps) == 0) {
        throw InvalidArgument("extra view offset " + d + " deg must be a non-zero multiple of the map step " + std::to_string(stepDeg));
      }
      const int s = static_cast<int>(std::lround(steps));
      out.emplace_back(axis == "lat" ? s : 0, axis == "lon" ? s : 0);
    }
  }
  return out;
}

}  // namespace semgrasp
