#pragma once
// A planning report (core/planning/plan_report.h) printed as `semgrasp plan` does.
#include <string>

#include "core/planning/plan_report.h"

namespace semgrasp::cli {

void printPlan(const PlanReport& report, const ObjectModel& target, const std::string& task, double yawDeg,
               const PlannerParams& params);

}  // namespace semgrasp::cli
