// semgrasp eval-plan: the paper's Table 1 on the bundled targets: for each (target, task, yaw),
// the top grasps' epsilon, eq. 1 distance, whether the task constraint holds, and the time.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/plan_table.h"
#include "app/cli/sweep_io.h"
#include "core/common/error.h"
#include "core/common/figures.h"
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

// The ceiling's grid: search's options, each value option prefixed with "ceiling-" (its flags,
// --no-table and --no-part-aims, keep their names and also apply to the ceiling only).
Options ceilingOptions() {
  Options out;
  for (Option o : sweepOptions(tableCeilingSweep())) {
    if (!o.isFlag()) o.name = "ceiling-" + o.name;
    o.help = "the ceiling's sweep: " + o.help;
    out.push_back(o);
  }
  return out;
}

int run(const Args& args) {
  PlanTableParams tp;
  tp.yaws = parseYawList(args.str("yaws", "0,90,200"));
  if (args.has("targets")) {
    std::stringstream ss(args.str("targets"));
    for (std::string t; std::getline(ss, t, ',');)
      if (!t.empty()) tp.targets.push_back(t);
    if (tp.targets.empty()) throw UsageError("--targets: give at least one target name");
    const auto known = listObjects(modelsDirFrom(args));
    for (const std::string& t : tp.targets) {
      if (std::find(known.begin(), known.end(), t) != known.end()) continue;
      // Not a bundled name: an object folder (or object.json) of the person's own, whose parts the check reads.
      if (t.find('/') == std::string::npos)
        throw InvalidArgument("--targets: no bundled or own object named '" + t + "' (semgrasp objects lists them)");
      loadObject(t, modelsDirFrom(args));  // a bad folder fails here, named, before any work
    }
  }
  tp.method = args.str("method", tp.method);
  approachMethod(tp.method, 5.0);  // an unknown name fails before any work
  tp.planner.seed = static_cast<uint64_t>(args.integer("seed", 1));
  tp.planner.iterations = args.integer("iterations", tp.planner.iterations);
  tp.planner.top = args.integer("top", 2);
  tp.planner.offsetWeight = args.number("offset-weight", tp.planner.offsetWeight);
  tp.planner.samples = args.integer("samples", tp.planner.samples);
  tp.planner.partWeight = args.number("part-weight", tp.planner.partWeight);
  readMarginOptions(args, tp.planner);
  tp.partsMode = partPriorMode(args);
  tp.ceiling = !args.flag("no-ceiling");
  {  // the ceiling's grid: --ceiling-lats etc., read as search reads its own options
    Argv sweepArgv;
    for (const Option& o : sweepOptions()) {
      const std::string name = o.isFlag() ? o.name : "ceiling-" + o.name;
      if (!args.has(name)) continue;
      sweepArgv.push_back("--" + o.name);
      if (!o.isFlag()) sweepArgv.push_back(args.str(name));
    }
    tp.sweep = sweepParams(Args(sweepArgv, sweepOptions()), tableCeilingSweep());
  }
  // Every option is read before any file: a bad one is a usage error wherever it is run.
  const auto maps = mapsIn(args.str("maps", "build/maps"));
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  std::printf("%s\n", planTableHeader().c_str());
  const PlanTable t = runPlanTable(maps, modelsDirFrom(args), hand, tp);
  std::printf("%d of %d (target, task, yaw) rows have both top grasps stable, fitting the task, in under %g s\n", t.fullRows,
              t.totalRows, tp.barSeconds);
  if (tp.ceiling) {
    std::printf("%d of the %d rows whose ceiling holds at least 2 fitting grasps meet that bar (planning %.0f s, ceilings %.0f s)\n",
                t.servedRows, t.servableRows, t.planSeconds, t.ceilingSeconds);
    std::printf("%d of %d rows also have both top grasps at %.0f %% or more of the ceiling's best epsilon and robustness %s or more\n",
                t.strongRows, t.totalRows, 100.0 * tp.marginBar, fixedFigure(tp.robustnessBar, 2).c_str());
  }
  if (args.has("json"))
    writeJson(args.str("json"), {{"rows", t.rows},
                                 {"all_ok", t.fullRows},
                                 {"total", t.totalRows},
                                 {"servable", t.servableRows},
                                 {"served", t.servedRows},
                                 {"strong", t.strongRows},
                                 {"margin_bar", tp.marginBar},
                                 {"robustness_bar", tp.robustnessBar},
                                 {"part_prior", tp.partsMode},
                                 {"plan_seconds", t.planSeconds},
                                 {"ceiling_seconds", t.ceilingSeconds}});
  return 0;
}

Options evalPlanOptions() {
  const PlannerParams p;
  return Options{{"maps", "DIR", "build/maps", "a folder of source maps with exemplars"},
                 {"yaws", "DEG,...", "0,90,200", "the target yaws planned at"},
                 {"targets", "NAME,...", "every bundled target", "only these targets (bundled names or object folders)"},
                 {"iterations", "N", std::to_string(p.iterations), "annealing iterations per chain"},
                 {"seed", "N", "1", "the planner's seed"},
                 {"samples", "N", std::to_string(p.samples), "sampled pre-grasps at most"},
                 {"method", "NAME", kDefaultPlanMethod, "the approach estimator (as plan --method)"},
                 {"top", "N", "2", "grasps reported per row"},
                 {"offset-weight", "W", numberText(p.offsetWeight), "annealing energy per squared wrist offset (over its range)"},
                 {"part-weight", "W", numberText(p.partWeight), "ranking: eq. 1 metres per metre of part offset"}} +
         partPriorOptions() + Options{{"no-ceiling", "", "", "skip the ceilings"}} +
         marginOptions() +
         ceilingOptions() + Options{{"json", "FILE", "", "write the rows as JSON"}, modelsOption(), handOption()};
}

SEMGRASP_COMMAND(CommandInfo{"eval-plan", "the paper's Table 1: plan every task on every bundled target at a few yaws",
                             {{evalPlanOptions()}},
                             "--maps: a folder of source maps with exemplars (scripts/make-maps.sh makes it)\n"
                             "Beside every row: the ceiling, what `semgrasp search` finds on that target for that task\n"
                             "(--ceiling-* take search's grid options). Table 1 is measured with the source's parts carried over.",
                             run});

}  // namespace
}  // namespace semgrasp::cli
