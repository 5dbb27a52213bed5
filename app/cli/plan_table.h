#pragma once
// The paper's Table 1 as the command line runs it: every task of every target of each map's
// class, at a few yaws, with the top grasps' epsilon, eq. 1 distance and task constraint.
// `semgrasp eval-plan` prints it; `semgrasp demo` also pictures the top grasps for its report.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/plan_io.h"
#include "core/hand/hand_model.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::cli {

struct PlanTableParams {
  std::vector<double> yaws{0.0, 90.0, 200.0};
  PlannerParams planner;  // seed, iterations, top (the estimator is set from `method` per map)
  std::string method = kDefaultPlanMethod;
  std::string imageDir;   // when set: IMAGE_DIR/TARGET_TASK_yawY_N.png for grasps 1 and 2 of every row
  double barSeconds = 10.0;
  double marginBar = 0.5;       // a strong row: both top-2 reach this share of the ceiling's best epsilon ...
  double robustnessBar = 0.75;  // ... and this robustness (judged by the target's own parts)
  std::string partsMode = "source";  // the planner's part prior: source, registered, target or none
  bool ceiling = true;               // sweep each target once (all its tasks) and print the ceiling beside its rows
  SweepParams sweep;                 // the ceiling's grid
  std::vector<std::string> targets;  // only these targets, names or object folders (empty: every bundled target of each map's class)
};

struct PlanTable {
  nlohmann::json rows = nlohmann::json::array();  // the keys eval-plan --json documents
  std::vector<std::string> lines;                 // printed rows
  int fullRows = 0, totalRows = 0;                // rows with both top grasps stable, fitting, in time
  int servableRows = 0, servedRows = 0;           // rows whose ceiling holds >= 2 fitting grasps; of them, full rows
  int strongRows = 0;                             // full rows whose top-2 also meet the margin and robustness bars
  double ceilingSeconds = 0.0, planSeconds = 0.0;
};

std::vector<double> parseYawList(const std::string& text);  // "0,90,200"; InvalidArgument if not

std::string planTableHeader();

// Plans each row (printing it as it finishes). Rows whose map has no exemplar of the task say so.
PlanTable runPlanTable(const std::vector<std::string>& mapPaths, const std::string& modelsDir,
                       const std::shared_ptr<const HandModel>& hand, const PlanTableParams& params);

}  // namespace semgrasp::cli
