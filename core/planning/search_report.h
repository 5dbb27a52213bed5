#pragma once
// A ceiling sweep as a planning report, so that its fitting grasps are reviewed, shown, stored and
// accepted exactly as planned ones are (they have no exemplar: distance 0, chain -1).
#include <memory>
#include <string>

#include "core/planning/grasp_sweep.h"
#include "core/planning/plan_report.h"

namespace semgrasp {

// The ceiling grid eval-plan uses beside Table 1 (and the app's Search): coarser than search's
// default so that the whole table, ceilings included, runs in minutes: latitudes 0, 20, 40, 60, 85
// and pre-flexions 0 and 1.0 rad; the same longitudes, rolls, spreads and aims.
SweepParams tableCeilingSweep();

// The document `semgrasp search --json` writes: closed, stable, fitting, seconds, checkable,
// cancelled, grid, and grasps (each a grasp record plus constraint_ok, constraint and the
// pre-grasp it closed from).
std::string sweepReportJson(const GraspWorld& world, const ObjectModel& object, const SweepResult& r, const TaskSweep& t,
                            const SweepParams& params);

// Sweeps `target` (its own frame) for `task` and reports its best fitting grasps, best first.
// `progress` may cancel (Cancelled is thrown, as planning does).
PlanReport searchAndReport(std::shared_ptr<const HandModel> hand, const ObjectModel& target, const std::string& task,
                           const SweepParams& params, const Progress& progress = {});

}  // namespace semgrasp
