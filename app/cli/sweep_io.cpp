#include "app/cli/sweep_io.h"

#include <cmath>
#include <sstream>

#include "app/cli/grasp_io.h"
#include "app/cli/robustness_io.h"
#include "core/planning/search_report.h"
#include "core/common/error.h"

namespace semgrasp::cli {

Options sweepOptions(const SweepParams& base) {
  return Options{{"lats", "DEG,...", numberListText(base.grid.latDeg), "approach latitudes of the grid"},
          {"lon-step", "DEG", numberText(base.grid.lonStepDeg), "longitude step of the grid"},
          {"rolls", "DEG,...", numberListText(base.grid.rollDeg), "palm rolls about the approach axis"},
          {"spreads", "RAD,...", numberListText(base.grid.spreadRad), "finger spreads"},
          {"flexes", "RAD,...", numberListText(base.grid.flexRad), "finger flexions before closing"},
          {"no-part-aims", "", "", "aim at the bounding-box centre (and above and below it) only, not at the part regions"},
          {"jitter", "FRACTION", numberText(base.jitter), "moves each grid point by up to this fraction of half a step"},
          {"seed", "N", std::to_string(base.seed), "seed of the jitter"},
          {"threads", "N", std::to_string(base.threads), "worker threads; 0: all cores"},
          {"keep", "N", std::to_string(base.keep), "fitting grasps kept per task, best epsilon first"},
          {"refine-rounds", "N", std::to_string(base.refineRounds), "rounds of small moves around the strongest fitting grasps"},
          {"refine-size", "N", std::to_string(base.refineSize), "closes per refinement round"},
          {"robust-top", "N", std::to_string(base.robustTop), "the best fitting grasps whose robustness is measured"},
          frictionOption(),
          {"no-table", "", "", "no table: the object floats instead of standing on z = 0"}} +
         robustnessOptions(base.robustness.tries);
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) throw UsageError(what + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(what + ": give at least one number");
  return out;
}

SweepParams sweepParams(const Args& a, SweepParams base) {
  SweepParams p = std::move(base);
  if (a.has("lats")) p.grid.latDeg = parseNumberList(a.str("lats"), "--lats");
  p.grid.lonStepDeg = a.number("lon-step", p.grid.lonStepDeg);
  if (a.has("rolls")) p.grid.rollDeg = parseNumberList(a.str("rolls"), "--rolls");
  if (a.has("spreads")) p.grid.spreadRad = parseNumberList(a.str("spreads"), "--spreads");
  if (a.has("flexes")) p.grid.flexRad = parseNumberList(a.str("flexes"), "--flexes");
  p.grid.partAims = !a.flag("no-part-aims");
  p.jitter = a.number("jitter", p.jitter);
  const int seed = a.integer("seed", 1);
  if (seed < 0) throw InvalidArgument("--seed must not be negative");
  p.seed = static_cast<uint64_t>(seed);
  p.threads = a.integer("threads", p.threads);
  p.keep = a.integer("keep", p.keep);
  if (p.keep < 0) throw InvalidArgument("--keep must not be negative");
  p.grasp = graspEvalParams(a);
  p.table = !a.flag("no-table");
  p.refineRounds = a.integer("refine-rounds", p.refineRounds);
  p.refineSize = a.integer("refine-size", p.refineSize);
  p.robustTop = a.integer("robust-top", p.robustTop);
  if (p.refineRounds < 0 || p.refineSize < 0 || p.robustTop < 0)
    throw UsageError("--refine-rounds, --refine-size and --robust-top must not be negative");
  p.robustness = robustnessParams(a, p.robustness.tries);
  return p;
}

std::string describeSweepGrid(const ObjectModel& object, const SweepParams& p) {
  const size_t lons = static_cast<size_t>(sweepLongitudes(p.grid));
  const size_t aims = sweepAims(object, p.grid).size();
  std::ostringstream os;
  os << p.grid.latDeg.size() << " latitudes x " << lons << " longitudes x " << p.grid.rollDeg.size() << " rolls x "
     << p.grid.spreadRad.size() << " spreads x " << p.grid.flexRad.size() << " flexions x " << aims << " aims = "
     << p.grid.latDeg.size() * lons * p.grid.rollDeg.size() * p.grid.spreadRad.size() * p.grid.flexRad.size() * aims
     << " pre-grasps";
  return os.str();
}

}  // namespace semgrasp::cli
