#pragma once
// A planning report (core/planning/plan_report.h) printed as `semgrasp plan` does.
#include <string>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "core/planning/plan_report.h"

namespace semgrasp::cli {

// The planner's margin options, shared by plan and eval-plan: --refine-rounds, --refine-size,
// --robust-candidates, --similarity-weight, --no-margin-centres, --restart-work, and robustnessOptions.
Options marginOptions();
void readMarginOptions(const Args& args, PlannerParams& p);

// The planner's part prior, shared by plan and eval-plan: the source's parts carried over by rules
// (the default), by registration (--registered-parts), the target's own (--target-parts) or none.
Options partPriorOptions();
std::string partPriorMode(const Args& args);

void printPlan(const PlanReport& report, const ObjectModel& target, const std::string& task, double yawDeg,
               const PlannerParams& params);

}  // namespace semgrasp::cli
