#pragma once
// The ceiling sweep on the command line: its grid options (shared by search and eval-plan), a
// one-paragraph summary (the JSON is core/planning/search_report.h).
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "core/contact/grasp_world.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/search_report.h"  // tableCeilingSweep

namespace semgrasp::cli {

// --lats --lon-step --rolls --spreads --flexes --no-part-aims --jitter --seed --threads --keep --mu
// --no-table, what sweepParams reads; the defaults shown are those of `base`.
Options sweepOptions(const SweepParams& base = {});
SweepParams sweepParams(const Args& args, SweepParams base = {});

// "0,15,30" -> numbers; InvalidArgument naming `what` if any item is not a finite number.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);

// "7 latitudes x 12 longitudes x 8 rolls x 2 spreads x 3 flexions x 5 aims = 20160 pre-grasps"
std::string describeSweepGrid(const ObjectModel& object, const SweepParams& params);

}  // namespace semgrasp::cli
