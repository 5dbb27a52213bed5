#pragma once
// One planning run as SemGrasp reports it, whoever asks (the `plan` command, eval-plan, the
// demo, the app): plan, check each grasp's task constraint in the target's own frame, and build
// the JSON document and the database rows.
#include <memory>
#include <string>
#include <vector>

#include "core/database/grasp_database.h"
#include "core/mesh/object_model.h"
#include "core/planning/semantic_planner.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp {

// Step 2's estimator for plan, eval-plan, the demo and the app: twelve views 30 degrees apart with
// the gravity prior. Its extra renders cost about 30 ms; with it the heading is within 7 degrees on
// every bundled target (multiview+gravity is off by 45-179 degrees on some).
inline constexpr const char* kDefaultPlanMethod = "orbit";
// ... and from one sensor's frame, which has no hand motions for extra views: one view with the
// gravity prior, the sensor's elevation being known from its pose (docs/method.md, One view).
inline constexpr const char* kFramePlanMethod = "gravity";

struct PlanReport {
  PlanResult result;
  std::string json;                     // the document `semgrasp plan --json` (or `search --json`) writes
  std::vector<DbGrasp> rows;            // in the target's own frame, for a database
  std::vector<ConstraintCheck> checks;  // per grasp, in the target's own frame, with their detail
  std::vector<double> checkedRobustness;  // per grasp: robustness judged by the target's own parts (-1: not checkable)
  bool checkable = true;                // the target has the task's parts (a bare scan does not)
  // The check's word for grasp i: "holds", "FAILS", or "not checkable" on a target without parts.
  const char* verdict(size_t i) const { return !checkable ? "not checkable" : checks[i].ok ? "holds" : "FAILS"; }
  bool search = false;                  // grasps of a ceiling sweep, not of the planner
  long closed = 0, stable = 0, fitting = 0;  // a sweep's counts (search only)
};

// The database row of a grasp on `target` (its own frame): object, hash, label, quality, and the
// grasp record (core/grasp/grasp_record.h) with constraint_ok. Source and params are the caller's.
DbGrasp graspRow(const GraspWorld& world, const ObjectModel& target, const std::string& task, const GraspOutcome& g,
                 const GraspEvalParams& params, double distance, bool constraintOk, double robustness = -1.0);

// The error model and seed of a run's robustness figures, as JSON text (plan, search, eval-plan).
std::string robustnessModelJson(const RobustnessParams& seeded);

// A grasp on a target posed at `yawDeg` (yawedMesh) in the target's own frame: wrist and contacts turned back.
GraspOutcome inTargetFrame(const GraspOutcome& posed, double yawDeg);

// A target without a class (a bare scan) takes the map's; a target of another class is refused.
void adoptMapClass(ObjectModel& target, const AffordanceMap& map);

// Where the planner may read the task's parts: "source" (the default: the map's source object's
// parts, carried over to the target), "target" (the target's own), or "none". `note` says what
// was found, e.g. why a source prior is empty.
struct PriorChoice {
  PartPrior prior;
  std::string mode;  // "source", "registered", "target" or "none"
  std::string note;
};
PriorChoice partPriorFor(const AffordanceMap& map, const ObjectModel& target, double yawDeg, const std::string& mode,
                         const std::string& modelsDir);

PlanReport planAndReport(const AffordanceMap& map, const std::string& mapPath, std::shared_ptr<const HandModel> hand,
                         const ObjectModel& target, const std::string& task, double yawDeg, const PlannerParams& params,
                         const std::string& method, const Progress& progress = {},
                         const std::vector<std::string>& imagePaths = {},  // picture of grasp #i+1 per path
                         const PriorChoice& prior = {});

}  // namespace semgrasp
