// semgrasp eval-plan: the paper's Table 1 on the bundled targets: for each (target, task, yaw),
// the top grasps' epsilon, eq. 1 distance, whether the task constraint holds, and the time.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/plan_table.h"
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
  const Args args(argv);
  args.allowOnly({"maps", "yaws", "iterations", "seed", "top", "json", "models", "hand", "method", "offset-weight"});
  const auto maps = mapsIn(args.str("maps", "build/maps"));
  PlanTableParams tp;
  tp.yaws = parseYawList(args.str("yaws", "0,90,200"));
  tp.method = args.str("method", tp.method);
  approachMethod(tp.method, 5.0);  // an unknown name fails before any work
  tp.planner.seed = static_cast<uint64_t>(args.integer("seed", 1));
  tp.planner.iterations = args.integer("iterations", tp.planner.iterations);
  tp.planner.top = args.integer("top", 2);
  tp.planner.offsetWeight = args.number("offset-weight", tp.planner.offsetWeight);
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  std::printf("%s\n", planTableHeader().c_str());
  const PlanTable t = runPlanTable(maps, modelsDirFrom(args), hand, tp);
  std::printf("%d of %d (target, task, yaw) rows have both top grasps stable, fitting the task, in under %g s\n", t.fullRows,
              t.totalRows, tp.barSeconds);
  if (args.has("json")) writeJson(args.str("json"), {{"rows", t.rows}, {"all_ok", t.fullRows}, {"total", t.totalRows}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"eval-plan", "the paper's Table 1: plan every task on every bundled target at a few yaws",
                             "semgrasp eval-plan [--maps build/maps] [--yaws 0,90,200] [--iterations 12000] [--seed 1]\n"
                             "                   [--method orbit] [--top 2] [--offset-weight 2] [--json FILE]\n"
                             "  --maps: a folder of source maps with exemplars (scripts/make-maps.sh makes it)",
                             run});

}  // namespace
}  // namespace semgrasp::cli
