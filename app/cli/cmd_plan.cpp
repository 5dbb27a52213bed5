// semgrasp plan: the paper's three steps on a target: retrieve the exemplar, estimate the approach
// and move to the exemplar's direction, then search locally (sampled pre-grasps and annealing) and
// rank the stable grasps by the carried-over parts and eq. 1.
#include <cstdio>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/frame_io.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "app/cli/plan_io.h"
#include "app/cli/robustness_io.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"
#include "core/database/grasp_database.h"
#include "core/map/map_io.h"
#include "core/planning/semantic_planner.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  const std::string mapPath = args.required("map");
  const AffordanceMap map = loadMap(mapPath);
  ObjectModel target = loadObject(args.required("target"), modelsDirFrom(args));
  adoptMapClass(target, map);
  const std::string task = args.required("task");
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const bool fromFrame = args.form() == "--depth";
  const std::string method = args.str("method", fromFrame ? kFramePlanMethod : kDefaultPlanMethod);
  PlannerParams p;
  p.estimator = approachMethod(method, map.meta.sphere.stepDeg);
  p.seed = static_cast<uint64_t>(args.integer("seed", 1));
  p.top = args.integer("top", 2);
  p.iterations = args.integer("iterations", p.iterations);
  p.chains = args.integer("chains", p.chains);
  p.threads = args.integer("threads", p.threads);
  p.samples = args.integer("samples", p.samples);
  p.partWeight = args.number("part-weight", p.partWeight);
  p.alpha = args.number("alpha", p.alpha);
  p.offsetWeight = args.number("offset-weight", p.offsetWeight);
  p.table = !args.flag("no-table");
  p.grasp = graspEvalParams(args);
  readMarginOptions(args, p);
  if (!fromFrame && args.has("initial")) {
    const auto [lat, lon] = args.pair("initial");
    p.initial = {lat, lon};
  }
  nlohmann::json frameDoc;
  if (fromFrame) {  // step 2 from the sensor's frame: its view direction is where the hand starts
    const FrameView view = frameViewFrom(args);
    p.initial = view.direction;
    p.givenEstimate = estimateFromFrame(map, view, p.estimator);
    frameDoc = frameViewJson(args, view);
    std::printf("step 2 from %s: %zu of %zu pixels with a depth kept, seen from lat %.1f lon %.1f (table frame)\n",
                args.str("depth").c_str(), view.points.size(), view.readings, view.direction.latDeg, view.direction.lonDeg);
  }
  const double yaw = args.number("yaw", 0.0);
  const PriorChoice prior = partPriorFor(map, target, yaw, partPriorMode(args),
                                         modelsDirFrom(args));
  // Opened first: a database that cannot take the grasps is refused before minutes of planning.
  std::optional<GraspDatabase> db;
  if (args.has("db")) db.emplace(args.str("db"));
  PlanReport rep;
  {
    ProgressBar bar("plan " + target.info.name + " " + task);
    rep = planAndReport(map, mapPath, hand, target, task, yaw, p, method, bar.callback(), {args.str("image")}, prior);
  }
  printPlan(rep, target, task, yaw, p);
  if (db && !rep.rows.empty()) {
    const int64_t plan = db->insertPlan(rep.rows);
    std::printf("  stored %zu grasps as plan %lld in %s\n", rep.rows.size(), static_cast<long long>(plan), args.str("db").c_str());
  }
  if (args.has("json")) {
    nlohmann::json j = nlohmann::json::parse(rep.json);
    if (fromFrame) j["depth_frame"] = frameDoc;
    writeJson(args.str("json"), j);
  }
  return 0;
}

// With a frame, step 2 comes from it: no initial direction to render from, a one-view method.
Options planOptions(bool fromFrame) {
  const PlannerParams p;
  Options start = fromFrame ? frameOptions()
                            : Options{{"initial", "LAT,LON", numberText(p.initial.latDeg) + "," + numberText(p.initial.lonDeg),
                                       "the hand's arbitrary initial direction (degrees, world frame)"}};
  return Options{{"map", "MAP", "", "the source object's map, holding the exemplar grasps (build-map, author)", true},
                 {"target", "OBJECT", "", fromFrame ? "the object to plan on: the one the frame shows" : "the object to plan on", true},
                 {"task", "LABEL", "", "the task: a label of the map's exemplars", true},
                 {"yaw", "DEG", "0", fromFrame ? "turn of the target about +z, as the frame shows it" : "turn of the target about +z"},
                 {"top", "N", "2", "grasps reported"},
                 {"seed", "N", "1", "seed of the sampling and annealing"}} +
         start +
         Options{{"iterations", "N", std::to_string(p.iterations), "annealing iterations per chain, shared by the exemplars"},
                 {"chains", "N", std::to_string(p.chains), "annealing chains"},
                 {"samples", "N", std::to_string(p.samples), "sampled pre-grasps at most, shared by the exemplars"},
                 {"threads", "N", std::to_string(p.threads), "worker threads; 0: all cores"},
                 {"method", "NAME", fromFrame ? kFramePlanMethod : kDefaultPlanMethod,
                  fromFrame ? "the approach estimator: a one-view method (as eval-approach --method)"
                            : "the approach estimator (as eval-approach --method)"},
                 {"alpha", "M_PER_RAD", numberText(p.alpha), "eq. 1 joint weight, metres per radian"},
                 {"offset-weight", "W", numberText(p.offsetWeight), "annealing energy per squared wrist offset (over its range)"},
                 {"part-weight", "W", numberText(p.partWeight), "ranking: eq. 1 metres per metre of part offset"}} +
         marginOptions() +
         partPriorOptions() +
         Options{frictionOption(),
                 {"no-table", "", "", "no table: the target floats instead of standing on z = 0"},
                 {"db", "DB", "", "also store the grasps in this grasp database"},
                 {"json", "FILE", "", "write the planning report as JSON"},
                 {"image", "PNG", "", "picture of the best grasp"},
                 modelsOption(),
                 handOption()};
}

SEMGRASP_COMMAND(CommandInfo{
    "plan", "plan semantic grasps on a target: exemplar, approach estimate, local search, ranking by parts and eq. 1",
    {{planOptions(false)}, {planOptions(true), "", "--depth", ""}},
    "--target: a bundled name, an object folder, an object.json or a bare mesh (a bare mesh takes the map's class;\n"
    "its task fit is then reported as not checkable). The planner reads the source's part regions carried over to\n"
    "the target by rules (the default) or by registering the source's surface to the target's (--registered-parts),\n"
    "the target's own (--target-parts), or none (--no-parts).\n"
    "--depth: step 2 from a sensor's frame (as estimate --depth) instead of a rendered view; the hand starts from the\n"
    "frame's view direction, and the grasps are still closed on --target, which must be what the frame shows.",
    run});

}  // namespace
}  // namespace semgrasp::cli
