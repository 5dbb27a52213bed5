#include "core/planning/search_report.h"

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/grasp/internal/grasp_document.h"

namespace semgrasp {

using nlohmann::json;

SweepParams tableCeilingSweep() {
  SweepParams p;
  p.grid.latDeg = {0.0, 20.0, 40.0, 60.0, 85.0};
  p.grid.flexRad = {0.0, 1.0};
  // Robustness of every kept grasp, so a row can say whether two meet both bars at all.
  p.keep = 16;
  p.robustTop = 16;
  return p;
}

namespace {
json gridJson(const SweepParams& p) {
  return {{"lat_deg", p.grid.latDeg}, {"lon_step_deg", p.grid.lonStepDeg}, {"roll_deg", p.grid.rollDeg},
          {"spread_rad", p.grid.spreadRad}, {"flex_rad", p.grid.flexRad}, {"part_aims", p.grid.partAims},
          {"jitter", p.jitter}, {"seed", p.seed}, {"table", p.table}, {"friction", p.grasp.friction},
          {"refine_rounds", p.refineRounds}, {"refine_size", p.refineSize}, {"refine_centres", p.refineCentres}};
}

json sweepDocument(const GraspWorld& world, const ObjectModel& object, const SweepResult& r, const TaskSweep& t,
                   const SweepParams& p) {
  json grasps = json::array();
  for (const SweptGrasp& g : t.best) {
    json j = json_io::graspDocument(world, object, g.outcome, p.grasp);
    j["constraint_ok"] = g.constraintOk;
    j["constraint"] = g.constraint;
    j["pregrasp"] = {{"approach", {g.pose.direction.latDeg, g.pose.direction.lonDeg}},
                     {"roll_deg", g.pose.rollDeg},
                     {"spread", g.pose.spreadRad},
                     {"flex", g.pose.flexRad},
                     {"aim", {g.pose.aim.x(), g.pose.aim.y(), g.pose.aim.z()}},
                     {"index", g.index}};
    j["found_by"] = g.foundBy;  // "refinement": moved a little from the grid point above, then closed
    // The pre-grasp it closed from, as `semgrasp grasp --pose ... --joints ...` takes it.
    const Eigen::Quaterniond q(g.start.wrist.linear());
    const Eigen::Vector3d at = g.start.wrist.translation();
    json joints = json::array();
    for (int ji : world.hand().reportedJoints())
      joints.push_back(g.start.joints[world.hand().joints()[static_cast<size_t>(ji)].stateIndex]);
    j["start"] = {{"pose", {at.x(), at.y(), at.z(), q.w(), q.x(), q.y(), q.z()}}, {"joints", joints}};
    j["robustness"] = g.robustness >= 0.0 ? json(g.robustness) : json();
    grasps.push_back(j);
  }
  RobustnessParams rp = seededRobustness(p.robustness, p.seed);
  return json{{"object", object.info.name}, {"task", t.task},         {"checkable", t.checkable},
              {"total", r.total},           {"closed", r.closed},     {"stable", r.stable},
              {"fitting", t.fitting},       {"seconds", r.seconds},   {"cancelled", r.cancelled},
              {"refined", t.refined},       {"refined_fitting", t.refinedFitting}, {"best_epsilon", t.bestEpsilon()},
              {"grid_best_epsilon", t.gridBestEpsilon}, {"best_robustness", t.bestRobustness()},
              {"robustness_model", json::parse(robustnessModelJson(rp))},
              {"grid", gridJson(p)},        {"grasps", grasps}};
}
}  // namespace

std::string sweepReportJson(const GraspWorld& world, const ObjectModel& object, const SweepResult& r, const TaskSweep& t,
                            const SweepParams& p) {
  return sweepDocument(world, object, r, t, p).dump();
}

PlanReport searchAndReport(std::shared_ptr<const HandModel> hand, const ObjectModel& target, const std::string& task,
                           const SweepParams& params, const Progress& progress) {
  const SweepResult r = sweepGrasps(hand, target, {task}, params, progress);
  if (r.cancelled) throw Cancelled();
  const TaskSweep& t = r.tasks.front();
  WorldOptions wo;
  wo.table = params.table;
  const GraspWorld world(hand, target.mesh, wo);
  PlanReport rep;
  rep.checkable = t.checkable;
  rep.search = true;
  rep.closed = r.closed;
  rep.stable = r.stable;
  rep.fitting = t.fitting + t.refinedFitting;
  json doc = sweepDocument(world, target, r, t, params);
  doc["search"] = true;
  rep.json = doc.dump();
  for (const SweptGrasp& g : t.best) {
    PlannedGrasp pg;
    pg.outcome = g.outcome;
    pg.chain = -1;
    pg.iteration = static_cast<int>(g.index);
    pg.openDofs = g.openDofs;
    pg.robustness = g.robustness;
    rep.result.grasps.push_back(pg);
    rep.checkedRobustness.push_back(g.robustness);
    rep.checks.push_back({g.constraintOk, g.constraint, g.constraintOk ? 0.0 : 1.0});
    DbGrasp row = graspRow(world, target, task, g.outcome, params.grasp, 0.0, g.constraintOk, g.robustness);
    row.source = json{{"search", doc.at("grid")}, {"pregrasp_index", g.index}}.dump();
    row.params = doc.at("grid").dump();
    rep.rows.push_back(std::move(row));
  }
  rep.result.seconds = r.seconds;
  rep.result.stats.closed = r.closed;
  rep.result.stats.stable = r.stable;
  if (t.best.empty())
    rep.result.reason = "the sweep closed " + std::to_string(r.closed) + " pre-grasps: " + std::to_string(r.stable) + " stable, " +
                        (t.checkable ? "none fitting " + task : "fit not checkable (no part regions)");
  return rep;
}

}  // namespace semgrasp
