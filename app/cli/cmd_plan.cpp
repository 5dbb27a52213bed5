// semgrasp plan: the paper's three steps on a target: retrieve the exemplar, estimate the approach
// and move to the exemplar's direction, then anneal and rank stable grasps by eq. 1.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"
#include "core/database/grasp_database.h"
#include "core/map/map_io.h"
#include "core/planning/semantic_planner.h"
#include "core/planning/task_constraints.h"

namespace semgrasp::cli {
namespace {

nlohmann::json dirJson(const ViewDirection& d) { return {{"lat_deg", d.latDeg}, {"lon_deg", d.lonDeg}}; }

int run(const Argv& argv) {
  const Args args(argv, {"no-table"});
  args.allowOnly({"map", "target", "task", "yaw", "top", "seed", "initial", "iterations", "chains", "method", "alpha", "mu",
                  "json", "image", "models", "hand", "no-table", "db"});
  const std::string mapPath = args.required("map");
  const AffordanceMap map = loadMap(mapPath);
  const ObjectModel target = loadObject(args.required("target"), modelsDirFrom(args));
  if (!target.info.objectClass.empty() && target.info.objectClass != map.meta.objectClass)
    throw InvalidArgument("the map is of class '" + map.meta.objectClass + "' (" + map.meta.objectName + ") but " +
                          target.info.name + " is a '" + target.info.objectClass + "'");
  const std::string task = args.required("task");
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  PlannerParams p;
  p.estimator = approachMethod(args.str("method", "multiview+gravity"), map.meta.sphere.stepDeg);
  p.seed = static_cast<uint64_t>(args.integer("seed", 1));
  p.top = args.integer("top", 2);
  p.iterations = args.integer("iterations", p.iterations);
  p.chains = args.integer("chains", p.chains);
  p.alpha = args.number("alpha", p.alpha);
  p.table = !args.flag("no-table");
  p.grasp = graspEvalParams(args);
  if (args.has("initial")) {
    const auto [lat, lon] = args.pair("initial");
    p.initial = {lat, lon};
  }
  const double yaw = args.number("yaw", 0.0);
  const TriangleMesh posed = yawedMesh(target.mesh, yaw);
  ProgressBar bar("plan " + target.info.name + " " + task);
  const PlanResult r = planSemanticGrasp(map, hand, posed, task, p, bar.callback());
  std::printf("%s on %s (yaw %g): exemplar at entry %zu (lat %g, lon %g), epsilon %.4f\n", task.c_str(), target.info.name.c_str(),
              yaw, r.exemplarEntry, r.exemplar.direction.latDeg, r.exemplar.direction.lonDeg, r.exemplar.epsilon);
  std::printf("  from lat %g lon %g the map says lat %g lon %g: heading %.0f deg (true %g); hand sent to lat %g lon %g\n",
              p.initial.latDeg, p.initial.lonDeg, r.estimate.direction.latDeg, r.estimate.direction.lonDeg, r.headingDeg,
              wrapLongitudeDeg(yaw), r.adjusted.latDeg, r.adjusted.lonDeg);
  std::printf("  %ld states, %ld collided, %ld closed, %ld with contacts, %ld stable; %.1f s\n", r.stats.states, r.stats.collisions,
              r.stats.closed, r.stats.withContacts, r.stats.stable, r.seconds);
  // Constraint checks are made in the target's own frame: undo the yaw.
  const Eigen::Isometry3d unyaw(Eigen::AngleAxisd(-yaw * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  nlohmann::json grasps = nlohmann::json::array();
  std::vector<DbGrasp> rows;  // for --db: in the target's own frame
  const GraspWorld world(hand, posed, WorldOptions{p.table, 0.0});
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    const PlannedGrasp& g = r.grasps[i];
    HandState local = g.outcome.grasp.state;
    local.wrist = unyaw * local.wrist;
    std::vector<Contact> localContacts = g.outcome.grasp.contacts;
    for (auto& c : localContacts) {
      c.position = unyaw * c.position;
      c.normal = unyaw.linear() * c.normal;
    }
    const ConstraintCheck c = checkTaskConstraint(task, target, *hand, local, localContacts);
    std::printf("  #%zu epsilon %.4f  volume %.4g  distance %.4f  task %s (%s)\n", i + 1, g.outcome.quality.epsilon,
                g.outcome.quality.volume, g.distance, c.ok ? "holds" : "FAILS", c.detail.c_str());
    nlohmann::json j = graspJson(world, target, g.outcome, p.grasp);
    j["distance"] = g.distance;
    j["constraint_ok"] = c.ok;
    j["constraint"] = c.detail;
    j["pose"] = j["wrist"];
    grasps.push_back(j);
    GraspOutcome own = g.outcome;  // the same grasp in the target's own (unturned) frame
    own.grasp.state = local;
    own.grasp.contacts = localContacts;
    DbGrasp row;
    row.object = target.info.name;
    row.objectHash = target.mesh.contentHash();
    row.label = task;
    row.epsilon = g.outcome.quality.epsilon;
    row.volume = g.outcome.quality.volume;
    row.distance = g.distance;
    nlohmann::json ownJson = graspJson(world, target, own, p.grasp);
    ownJson["constraint_ok"] = c.ok;
    row.grasp = ownJson.dump();
    rows.push_back(std::move(row));
    if (i == 0 && args.has("image")) saveGraspImage(world, g.outcome, args.str("image"));
  }
  if (r.grasps.empty()) std::printf("  %s\n", r.reason.c_str());
  if (args.has("db") && !rows.empty()) {
    const nlohmann::json source{{"map", mapPath}, {"source_object", map.meta.objectName}, {"source_hash", map.meta.objectHash},
                                {"exemplar_entry", r.exemplarEntry}, {"exemplar_index", r.exemplarIndex}};
    const nlohmann::json params{{"seed", p.seed}, {"iterations", p.iterations}, {"chains", p.chains}, {"alpha", p.alpha},
                                {"method", args.str("method", "multiview+gravity")}, {"yaw_deg", yaw}, {"table", p.table},
                                {"initial", dirJson(p.initial)}, {"friction", p.grasp.friction}};
    for (auto& row : rows) {
      row.source = source.dump();
      row.params = params.dump();
    }
    GraspDatabase db(args.str("db"));
    const int64_t plan = db.insertPlan(rows);
    std::printf("  stored %zu grasps as plan %lld in %s\n", rows.size(), static_cast<long long>(plan), args.str("db").c_str());
  }
  if (args.has("json")) {
    nlohmann::json out{{"target", target.info.name}, {"task", task}, {"yaw_deg", yaw}, {"seed", p.seed}, {"map", mapPath},
                       {"exemplar", {{"entry", r.exemplarEntry}, {"index", r.exemplarIndex}, {"direction", dirJson(r.exemplar.direction)}}},
                       {"estimate", {{"initial", dirJson(p.initial)}, {"estimated", dirJson(r.estimate.direction)},
                                     {"heading_deg", r.headingDeg}, {"adjusted", dirJson(r.adjusted)}}},
                       {"stats", {{"states", r.stats.states}, {"collisions", r.stats.collisions}, {"closed", r.stats.closed},
                                  {"with_contacts", r.stats.withContacts}, {"stable", r.stats.stable}}},
                       {"grasps", grasps}, {"seconds", r.seconds}};
    if (r.grasps.empty()) out["reason"] = r.reason;
    writeJson(args.str("json"), out);
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "plan", "plan semantic grasps on a target: exemplar, approach estimate, annealing, ranking by eq. 1",
    "semgrasp plan --map MAP --target OBJECT --task LABEL [--yaw DEG] [--top 2] [--seed 1] [--initial 30,45]\n"
    "              [--iterations 4000] [--chains 2] [--method multiview+gravity] [--alpha 0.05] [--no-table] [--db DB]\n"
    "              [--json FILE] [--image PNG]",
    run});

}  // namespace
}  // namespace semgrasp::cli
