// semgrasp search: the ceiling. Sweeps a grid of pre-grasps over an object, closes each, and
// reports how many closed, how many were stable and how many fit the task by the object's own
// part regions, with the best fitting ones. Ctrl-C stops the sweep and reports what it found.
#include <csignal>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "app/cli/sweep_io.h"
#include "core/common/error.h"
#include "core/common/figures.h"

namespace semgrasp::cli {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onInterrupt(int) { gInterrupted = 1; }

int run(const Args& args) {
  ObjectModel object = loadObject(args.required("object"), modelsDirFrom(args));
  if (args.has("class")) {
    if (!object.info.objectClass.empty() && object.info.objectClass != args.str("class"))
      throw InvalidArgument(object.info.name + " is a '" + object.info.objectClass + "', not a '" + args.str("class") + "'");
    object.info.objectClass = args.str("class");
  }
  const std::string task = args.required("task");
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const SweepParams p = sweepParams(args);
  std::printf("search %s for %s: %s\n", object.info.name.c_str(), task.c_str(), describeSweepGrid(object, p).c_str());
  std::fflush(stdout);
  gInterrupted = 0;
  auto* previous = std::signal(SIGINT, onInterrupt);
  SweepResult r;
  {
    ProgressBar bar("search " + object.info.name);
    r = sweepGrasps(hand, object, {task}, p, [&](size_t d, size_t t) { return bar.update(d, t) && gInterrupted == 0; });
  }
  std::signal(SIGINT, previous);
  const TaskSweep& t = r.tasks.front();
  std::printf("%s%ld of %ld closed, %ld stable (epsilon > 0), ", r.cancelled ? "interrupted: " : "", r.closed, r.total, r.stable);
  if (t.checkable)
    std::printf("%ld stable and fitting %s; refinement: %ld more of %ld closes; best epsilon %s (the grid alone %s), "
                "best robustness %s; %.1f s\n",
                t.fitting, task.c_str(), t.refinedFitting, t.refined, fixedFigure(t.bestEpsilon(), 4).c_str(),
                fixedFigure(t.gridBestEpsilon, 4).c_str(), fixedFigure(t.bestRobustness(), 2).c_str(), r.seconds);
  else
    std::printf("fit not checkable (%s has no part regions for %s); %.1f s\n", object.info.name.c_str(), task.c_str(), r.seconds);
  for (size_t i = 0; i < t.best.size(); ++i) {
    const SweptGrasp& g = t.best[i];
    const std::string rob = measuredFigure(g.robustness, 2);
    const std::string eps = fixedFigure(g.outcome.quality.epsilon, 4);
    if (g.foundBy == "grid") {
      std::printf("  #%zu epsilon %s  robustness %s  --approach %.1f,%.1f --roll %.1f --spread %.2f --flex %.2f --aim %.4f,%.4f,%.4f  (%s)\n",
                  i + 1, eps.c_str(), rob.c_str(), g.pose.direction.latDeg, g.pose.direction.lonDeg, g.pose.rollDeg,
                  g.pose.spreadRad, g.pose.flexRad, g.pose.aim.x(), g.pose.aim.y(), g.pose.aim.z(), g.constraint.c_str());
      continue;
    }
    // A refined grasp closes from its own pre-grasp, given as a wrist pose and joints.
    const Eigen::Quaterniond q(g.start.wrist.linear());
    const Eigen::Vector3d w = g.start.wrist.translation();
    std::string joints;
    for (int ji : hand->reportedJoints()) {
      char b[24];
      std::snprintf(b, sizeof b, "%s%.4f", joints.empty() ? "" : ",", g.start.joints[hand->joints()[static_cast<size_t>(ji)].stateIndex]);
      joints += b;
    }
    std::printf("  #%zu epsilon %s  robustness %s  (%s) --pose %.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f --joints %s  (%s)\n", i + 1,
                eps.c_str(), rob.c_str(), g.foundBy.c_str(), w.x(), w.y(), w.z(), q.w(), q.x(), q.y(), q.z(), joints.c_str(),
                g.constraint.c_str());
  }
  WorldOptions wo;
  wo.table = p.table;
  const GraspWorld world(hand, object.mesh, wo);
  if (args.has("json")) {
    writeJson(args.str("json"), nlohmann::json::parse(sweepReportJson(world, object, r, t, p)));
    std::printf("search -> %s\n", args.str("json").c_str());
  }
  if (args.has("image")) {
    if (t.best.empty()) throw InvalidArgument("--image: no fitting grasp was found to picture");
    saveGraspImage(world, t.best.front().outcome, args.str("image"));
    std::printf("picture of #1 -> %s\n", args.str("image").c_str());
  }
  return r.cancelled ? kExitCancelled : kExitOk;
}

SEMGRASP_COMMAND(CommandInfo{
    "search", "the ceiling: sweep a grid of pre-grasps over an object; how many are stable and fit the task",
    {{Options{{"object", "OBJECT", "", "the object to sweep", true},
              {"task", "LABEL", "", "the task fit is judged for", true},
              {"class", "CLASS", "", "the object's class, for a bare mesh (or to confirm a bundled object's)"}} +
      sweepOptions() +
      Options{{"json", "FILE", "", "write the sweep report as JSON"},
              {"image", "PNG", "", "picture of the best fitting grasp"},
              modelsOption(),
              handOption()}}},
    "Every approach direction (lat x lon) x roll x spread x pre-flexion x aim point (the bounding-box centre and\n"
    "each part region's centre; without parts, a quarter of the height above and below the centre) is moved in\n"
    "to contact and closed.\n"
    "--jitter moves each grid point by up to that fraction of half a step, seeded by --seed. Fit is judged by the\n"
    "object's own part regions (not checkable on a bare mesh, which needs --class for its tasks).\n"
    "Ctrl-C stops and reports (exit 130).",
    run});

}  // namespace
}  // namespace semgrasp::cli
