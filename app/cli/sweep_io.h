#pragma once
// The ceiling sweep on the command line: its grid options (shared by search and eval-plan), a
// one-paragraph summary (the JSON is core/planning/search_report.h).
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/cli/args.h"
#include "core/contact/grasp_world.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/search_report.h"  // tableCeilingSweep

namespace semgrasp::cli {

// --lats 0,15,... --lon-step 30 --rolls 0,45,... --spreads 0,0.8 --flexes 0,0.6,1.2 --no-part-aims
// --jitter 0.3 --seed 1 --threads 0 --keep 10 --mu 0.5 --no-table
extern const std::set<std::string> kSweepOptions;
extern const std::set<std::string> kSweepFlags;
SweepParams sweepParams(const Args& args, SweepParams base = {});

// "0,15,30" -> numbers; InvalidArgument naming `what` if any item is not a finite number.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);

// "7 latitudes x 12 longitudes x 8 rolls x 2 spreads x 3 flexions x 5 aims = 20160 pre-grasps"
std::string describeSweepGrid(const ObjectModel& object, const SweepParams& params);

}  // namespace semgrasp::cli
