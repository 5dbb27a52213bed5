#pragma once
// A ceiling sweep's fitting grasps as a planning report, so that the app reviews, shows and
// accepts them exactly as it does planned ones (they have no exemplar: distance 0, chain -1).
#include <string>

#include "app/cli/plan_io.h"
#include "core/planning/grasp_sweep.h"

namespace semgrasp::cli {

// Sweeps `target` (its own frame) for `task` and reports its best fitting grasps, best first.
// `progress` may cancel (Cancelled is thrown, as planning does).
PlanReport searchAndReport(std::shared_ptr<const HandModel> hand, const ObjectModel& target, const std::string& task,
                           const SweepParams& params, const Progress& progress = {});

}  // namespace semgrasp::cli
