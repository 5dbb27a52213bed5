#pragma once
// One planning run as the command line reports it: plan, check each grasp's task constraint in
// the target's own frame, and build the JSON (and database rows). Shared by plan and eval-plan.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/database/grasp_database.h"
#include "core/mesh/object_model.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::cli {

struct PlanReport {
  PlanResult result;
  nlohmann::json json;             // the keys `semgrasp plan --json` documents
  std::vector<DbGrasp> rows;       // in the target's own frame, for --db
  std::vector<bool> constraintOk;  // per grasp
};

PlanReport planAndReport(const AffordanceMap& map, const std::string& mapPath, std::shared_ptr<const HandModel> hand,
                         const ObjectModel& target, const std::string& task, double yawDeg, const PlannerParams& params,
                         const std::string& method, const Progress& progress = {}, const std::string& imagePath = "");

void printPlan(const PlanReport& report, const ObjectModel& target, const std::string& task, double yawDeg,
               const PlannerParams& params);

}  // namespace semgrasp::cli
