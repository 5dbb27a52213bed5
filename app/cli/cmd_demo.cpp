// semgrasp demo: the headless main job, the whole pipeline on the bundled objects. It builds (or
// reuses cached) maps of the source objects, authors their exemplar grasps from exemplars.txt,
// runs the approach-direction experiment on every target of each class, plans every task on
// every target at a few yaws, and writes a report (report.md, report.json, pictures).
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/demo_report.h"
#include "app/cli/exemplar_recipes.h"
#include "app/cli/map_cache.h"
#include "app/cli/output.h"
#include "app/cli/plan_table.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::set<std::string> stagesFrom(const Args& args) {
  std::set<std::string> stages;
  for (const auto& s : commaList(args.str("stages", "approach,plan"))) {
    if (s != "approach" && s != "plan") throw InvalidArgument("--stages: unknown stage '" + s + "' (known: approach, plan)");
    stages.insert(s);
  }
  if (stages.empty()) throw UsageError("--stages: name at least one of approach, plan");
  return stages;
}

// The approach-direction experiment of one (source map, target) pair, one row per method.
std::string approachRow(const AffordanceMap& map, const ObjectModel& source, const ObjectModel& target,
                        const std::vector<std::string>& methods, const MapBuildParams& params, double yaw, int trials,
                        const SensorNoise& noise, nlohmann::json& rows) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%-7s %-20s %-22s", source.info.objectClass.c_str(), source.info.name.c_str(),
                target.info.name.c_str());
  std::string line = buf;
  for (const auto& m : methods) {
    ApproachEvalParams p = approachMethod(m, map.meta.sphere.stepDeg);
    p.threads = params.threads;
    p.renderer = params.renderer;
    p.yawDeg = yaw;
    p.maxTrials = static_cast<size_t>(std::max(0, trials));
    p.noise = noise;
    ApproachEvalResult r;
    {
      ProgressBar bar("eval " + target.info.name + " (" + m + ")");
      r = evaluateApproach(map, target, p, bar.callback());
    }
    std::snprintf(buf, sizeof buf, " | %5.1f %5.1f %6.2f", 100 * r.within10, 100 * r.within20, r.msPerQuery);
    line += buf;
    if (r.symmetryOrder > 1) {  // a symmetric target's turned views are as right as its own
      std::snprintf(buf, sizeof buf, " (up to its symmetry: %.1f %.1f)", 100 * r.upToSymmetry.within10, 100 * r.upToSymmetry.within20);
      line += buf;
    }
    nlohmann::json row = toJson(r, false);
    row["class"] = source.info.objectClass;
    row["source"] = source.info.name;
    row["target"] = target.info.name;
    row["method"] = m;
    row["yaw_deg"] = yaw;
    row["noise"] = describeSensorNoise(noise);
    rows.push_back(row);
  }
  std::printf("%s\n", line.c_str());
  return line;
}

// Copies the source's map into the report folder and authors its exemplars into the copy with
// `semgrasp author`, exactly as scripts/make-maps.sh does. Returns the copy's path ("" if none).
std::string authorExemplars(const AffordanceMap& map, const ObjectModel& source, const std::string& models,
                            const std::string& out, nlohmann::json& exemplars) {
  const auto recipes = loadExemplarRecipes(exemplarRecipePath(models, source.info.name));
  if (recipes.empty()) return "";
  const std::string mapPath = out + "/maps/" + source.info.name + ".sgmap";
  saveMap(map, mapPath);
  for (const ExemplarRecipe& r : recipes) {
    const std::string stem = "exemplar_" + source.info.name + "_" + r.label;
    Argv argv{"author", "--map", mapPath, "--label", r.label, "--models", models,
              "--image", out + "/images/" + stem + ".png", "--json", out + "/exemplars/" + stem + ".json"};
    argv.insert(argv.end(), r.options.begin(), r.options.end());
    std::printf("== %s: semgrasp author --label %s", source.info.name.c_str(), r.label.c_str());
    for (const auto& o : r.options) std::printf(" %s", o.c_str());
    std::printf("\n");
    const bool ok = runSemgrasp(argv) == 0;
    nlohmann::json e{{"source", source.info.name}, {"task", r.label}, {"ok", ok}, {"comment", r.comment}, {"epsilon", 0.0}};
    if (ok) {
      e["epsilon"] = nlohmann::json::parse(readFileBytes(out + "/exemplars/" + stem + ".json")).at("epsilon");
      e["image"] = "images/" + stem + ".png";
    }
    exemplars.push_back(e);
  }
  return mapPath;
}

int run(const Args& args) {
  const std::set<std::string> stages = stagesFrom(args);
  const std::string models = modelsDirFrom(args);
  const MapBuildParams params = mapBuildParams(args);
  const std::string cache = args.str("cache", defaultMapCacheDir());
  const std::vector<std::string> methods = commaList(args.str("methods", "paper,multiview+gravity,orbit"));
  for (const auto& m : methods) approachMethod(m, params.sphere.stepDeg);  // reject unknown names before any work
  const int trials = args.integer("trials", 2025);  // about a quarter: 11 whole rings; 0: all
  const double yaw = args.number("yaw", 0.0);
  const SensorNoise noise = noiseParams(args);
  PlanTableParams tp;
  tp.yaws = parseYawList(args.str("yaws", "0,90,200"));
  tp.planner.seed = static_cast<uint64_t>(args.integer("seed", 1));
  tp.planner.iterations = args.integer("iterations", tp.planner.iterations);
  tp.planner.samples = args.integer("samples", tp.planner.samples);
  tp.ceiling = false;  // the ceilings are eval-plan's measure; the demo shows the plans
  const std::string out = args.str("out", "demo-report");
  for (const char* sub : {"", "/maps", "/images", "/exemplars"}) fs::create_directories(out + sub);
  tp.imageDir = out + "/images";

  std::vector<ObjectModel> objects;
  for (const auto& name : listObjects(models)) objects.push_back(loadObject(name, models));
  if (objects.empty()) throw Error("no bundled objects found under " + models + "/objects");
  nlohmann::json approach = nlohmann::json::array(), exemplars = nlohmann::json::array();
  std::vector<std::string> table, planMaps;
  for (const auto& source : objects) {
    if (source.info.role != "source") continue;
    const AffordanceMap map = cachedMap(source, params, cache);
    if (stages.count("plan")) {
      const std::string p = authorExemplars(map, source, models, out, exemplars);
      if (!p.empty()) planMaps.push_back(p);
    }
    if (!stages.count("approach")) continue;
    for (const auto& target : objects)
      if (target.info.role == "target" && target.info.objectClass == source.info.objectClass)
        table.push_back(approachRow(map, source, target, methods, params, yaw, trials, noise, approach));
  }
  if (stages.count("approach")) {
    std::printf("\napproach-direction accuracy (%% of trials with error under 10 / 20 deg; ms per query), yaw %g deg\n", yaw);
    std::string header = "class   source               target                ";
    for (const auto& m : methods) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " | %-18s", (m + " <10 <20 ms").c_str());
      header += buf;
    }
    std::printf("%s\n", header.c_str());
    for (const auto& l : table) std::printf("%s\n", l.c_str());
  }
  PlanTable plan;
  if (stages.count("plan")) {
    std::printf("\nplanning every task on every target (seed %llu, yaws %s)\n%s\n",
                static_cast<unsigned long long>(tp.planner.seed), args.str("yaws", "0,90,200").c_str(), planTableHeader().c_str());
    plan = runPlanTable(planMaps, models, HandModel::load(args.str("hand", HandModel::defaultPath())), tp);
    std::printf("%d of %d (target, task, yaw) rows have both top grasps stable, fitting the task, in under %g s\n",
                plan.fullRows, plan.totalRows, tp.barSeconds);
    for (auto& r : plan.rows)  // pictures relative to the report
      for (auto& g : r.at("grasps"))
        if (g.contains("image")) g["image"] = fs::relative(g.at("image").get<std::string>(), out).string();
  }
  nlohmann::json summary = nlohmann::json::array();
  summary.push_back("maps: " + cache + " (cached by mesh hash and parameters); exemplar maps: " + out + "/maps");
  if (stages.count("approach")) summary.push_back("approach: " + std::to_string(trials) + " trials per target (0: all), yaw " + std::to_string(static_cast<int>(yaw)) + " deg");
  if (stages.count("plan"))
    summary.push_back("planning: seed " + std::to_string(tp.planner.seed) + ", " + std::to_string(tp.planner.iterations) +
                      " iterations per chain, " + std::to_string(plan.fullRows) + " of " + std::to_string(plan.totalRows) +
                      " rows with both top grasps stable and fitting the task in under 10 s");
  writeFileAtomically(out + "/report.md", demoReportMarkdown(exemplars, approach, plan.rows, summary));
  const nlohmann::json all{{"rows", approach}, {"yaw_deg", yaw}, {"methods", methods}, {"cache", cache},
                           {"exemplars", exemplars}, {"plan", plan.rows}, {"plan_all_ok", plan.fullRows},
                           {"plan_total", plan.totalRows}};
  writeJson(out + "/report.json", all);
  if (args.has("json")) writeJson(args.str("json"), all);
  std::printf("\nreport: %s/report.md\n", out.c_str());
  return 0;
}

Options demoOptions() {
  const PlannerParams planner;
  return Options{{"out", "DIR", "demo-report", "the report's folder"},
                 {"stages", "approach,plan", "approach,plan", "the stages to run"},
                 {"methods", "NAME,...", "paper,multiview+gravity,orbit", "approach stage: the estimators compared"},
                 {"trials", "N", "2025", "approach stage: trials per target (0: all 8100)"},
                 {"yaw", "DEG", "0", "approach stage: turn of every target about +z"}} +
         noiseOptions() +
         Options{
                 {"yaws", "DEG,...", "0,90,200", "plan stage: the target yaws planned at"},
                 {"seed", "N", "1", "plan stage: the planner's seed"},
                 {"iterations", "N", std::to_string(planner.iterations), "plan stage: annealing iterations per chain"},
                 {"samples", "N", std::to_string(planner.samples), "plan stage: sampled pre-grasps at most"},
                 {"cache", "DIR", defaultMapCacheDir(), "where the source maps are cached"},
                 {"json", "FILE", "", "also write report.json there"}} +
         mapBuildOptions() + Options{modelsOption(), handOption()};
}

SEMGRASP_COMMAND(CommandInfo{
    "demo", "headless main job: maps, exemplars, approach accuracy and planned grasps on every bundled target",
    {{demoOptions()}},
    "The map options (--step-deg ... --threads) are build-map's.\n"
    "Maps are cached in --cache (default ~/.cache/semgrasp/maps) and rebuilt when the mesh or parameters change.\n"
    "Exemplars come from models/objects/SOURCE/exemplars.txt. The report (report.md, report.json, images/)\n"
    "goes to --out.",
    run});

}  // namespace
}  // namespace semgrasp::cli
