#include "app/cli/search_report.h"

#include "app/cli/sweep_io.h"
#include "core/common/error.h"

namespace semgrasp::cli {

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
  rep.json = sweepJson(world, target, r, t, params);
  rep.json["search"] = true;
  for (const SweptGrasp& g : t.best) {
    PlannedGrasp pg;
    pg.outcome = g.outcome;
    pg.chain = -1;
    pg.iteration = static_cast<int>(g.index);
    rep.result.grasps.push_back(pg);
    rep.constraintOk.push_back(g.constraintOk);
    DbGrasp row = graspRow(world, target, task, g.outcome, params.grasp, 0.0, g.constraintOk);
    row.source = nlohmann::json{{"search", rep.json.at("grid")}, {"pregrasp_index", g.index}}.dump();
    row.params = rep.json.at("grid").dump();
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

}  // namespace semgrasp::cli
