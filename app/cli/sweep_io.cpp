#include "app/cli/sweep_io.h"

#include <cmath>
#include <sstream>

#include "app/cli/grasp_io.h"
#include "core/planning/search_report.h"
#include "core/common/error.h"

namespace semgrasp::cli {

const std::set<std::string> kSweepOptions = {"lats", "lon-step", "rolls", "spreads", "flexes", "jitter",
                                             "seed", "threads",  "keep",  "mu"};
const std::set<std::string> kSweepFlags = {"no-table", "no-part-aims"};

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
