// semgrasp eval-plan: the paper's Table 1 on the bundled targets: for each (target, task, yaw),
// the top grasps' epsilon, eq. 1 distance, whether the task constraint holds, and the time.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/plan_table.h"
#include "app/cli/sweep_io.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"

namespace semgrasp::cli {
namespace {

std::vector<std::string> mapsIn(const std::string& dir) {
  if (!std::filesystem::is_directory(dir))
    throw FileError(dir, "no such folder of maps (make it with scripts/make-maps.sh)");
  std::vector<std::string> maps;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".sgmap") maps.push_back(e.path().string());
  std::sort(maps.begin(), maps.end());
  if (maps.empty()) throw FileError(dir, "holds no .sgmap files (make them with scripts/make-maps.sh)");
  return maps;
}

int run(const Argv& argv) {
  std::set<std::string> flags = kSweepFlags;
  flags.insert({"target-parts", "no-parts", "no-ceiling"});
  const Args args(argv, flags);
  std::set<std::string> known{"maps", "yaws", "iterations", "samples", "seed", "top", "json", "models", "hand", "method",
                              "offset-weight", "part-weight"};
  known.insert(flags.begin(), flags.end());
  for (const auto& o : kSweepOptions) known.insert("ceiling-" + o);
  args.allowOnly(known);
  if (args.flag("target-parts") && args.flag("no-parts")) throw UsageError("give at most one of --target-parts and --no-parts");
  const auto maps = mapsIn(args.str("maps", "build/maps"));
  PlanTableParams tp;
  tp.yaws = parseYawList(args.str("yaws", "0,90,200"));
  tp.method = args.str("method", tp.method);
  approachMethod(tp.method, 5.0);  // an unknown name fails before any work
  tp.planner.seed = static_cast<uint64_t>(args.integer("seed", 1));
  tp.planner.iterations = args.integer("iterations", tp.planner.iterations);
  tp.planner.top = args.integer("top", 2);
  tp.planner.offsetWeight = args.number("offset-weight", tp.planner.offsetWeight);
  tp.planner.samples = args.integer("samples", tp.planner.samples);
  tp.planner.partWeight = args.number("part-weight", tp.planner.partWeight);
  tp.partsMode = args.flag("target-parts") ? "target" : args.flag("no-parts") ? "none" : "source";
  tp.ceiling = !args.flag("no-ceiling");
  {  // the ceiling's grid: --ceiling-lats etc., read as search reads its own options
    Argv sweepArgv;
    for (const auto& o : kSweepOptions)
      if (args.has("ceiling-" + o)) sweepArgv.insert(sweepArgv.end(), {"--" + o, args.str("ceiling-" + o)});
    for (const auto& f : kSweepFlags)
      if (args.flag(f)) sweepArgv.push_back("--" + f);
    tp.sweep = sweepParams(Args(sweepArgv, kSweepFlags), tableCeilingSweep());
  }
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  std::printf("%s\n", planTableHeader().c_str());
  const PlanTable t = runPlanTable(maps, modelsDirFrom(args), hand, tp);
  std::printf("%d of %d (target, task, yaw) rows have both top grasps stable, fitting the task, in under %g s\n", t.fullRows,
              t.totalRows, tp.barSeconds);
  if (tp.ceiling)
    std::printf("%d of the %d rows whose ceiling holds at least 2 fitting grasps meet that bar (planning %.0f s, ceilings %.0f s)\n",
                t.servedRows, t.servableRows, t.planSeconds, t.ceilingSeconds);
  if (args.has("json"))
    writeJson(args.str("json"), {{"rows", t.rows},
                                 {"all_ok", t.fullRows},
                                 {"total", t.totalRows},
                                 {"servable", t.servableRows},
                                 {"served", t.servedRows},
                                 {"part_prior", tp.partsMode},
                                 {"plan_seconds", t.planSeconds},
                                 {"ceiling_seconds", t.ceilingSeconds}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"eval-plan", "the paper's Table 1: plan every task on every bundled target at a few yaws",
                             "semgrasp eval-plan [--maps build/maps] [--yaws 0,90,200] [--iterations 3000] [--seed 1]\n"
                             "                   [--samples 3200] [--method orbit] [--top 2] [--offset-weight 2] [--part-weight 3]\n"
                             "                   [--target-parts | --no-parts] [--no-ceiling] [--ceiling-lats ...] [--ceiling-lon-step ...]\n"
                             "                   [--ceiling-rolls ...] [--ceiling-spreads ...] [--ceiling-flexes ...] [--json FILE]\n"
                             "  --maps: a folder of source maps with exemplars (scripts/make-maps.sh makes it)\n"
                             "  Beside every row: the ceiling, what `semgrasp search` finds on that target for that task\n"
                             "  (--ceiling-* take search's grid options). Table 1 is measured with the source's parts carried over.",
                             run});

}  // namespace
}  // namespace semgrasp::cli
