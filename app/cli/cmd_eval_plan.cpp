// semgrasp eval-plan: the paper's Table 1 on the bundled targets: for each (target, task, yaw),
// the top grasps' epsilon, eq. 1 distance, whether the task constraint holds, and the time.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/plan_io.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"
#include "core/map/map_io.h"
#include "core/planning/task_constraints.h"

namespace semgrasp::cli {
namespace {

std::vector<double> yawList(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    try {
      out.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw InvalidArgument("--yaws: '" + item + "' is not a number of degrees");
    }
  }
  if (out.empty()) throw InvalidArgument("--yaws needs at least one yaw");
  return out;
}

int run(const Argv& argv) {
  const Args args(argv);
  args.allowOnly({"maps", "yaws", "iterations", "seed", "top", "json", "models", "hand", "method"});
  const std::string dir = args.str("maps", "build/maps");
  if (!std::filesystem::is_directory(dir))
    throw FileError(dir, "no such folder of maps (make it with scripts/make-maps.sh)");
  std::vector<std::string> maps;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".sgmap") maps.push_back(e.path().string());
  std::sort(maps.begin(), maps.end());
  if (maps.empty()) throw FileError(dir, "holds no .sgmap files (make them with scripts/make-maps.sh)");
  const auto yaws = yawList(args.str("yaws", "0,90,200"));
  const std::string modelsDir = modelsDirFrom(args);
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const std::string method = args.str("method", "multiview+gravity");
  nlohmann::json rows = nlohmann::json::array();
  int full = 0, total = 0;
  std::printf("%-22s %-15s %5s | %-34s | %-34s | %6s\n", "target", "task", "yaw", "#1 eps / dist / task", "#2 eps / dist / task", "s");
  for (const std::string& path : maps) {
    const AffordanceMap map = loadMap(path);
    std::set<std::string> labels;
    for (const auto& e : map.entries)
      for (const auto& g : e.grasps) labels.insert(g.label);
    for (const std::string& target : listObjects(modelsDir)) {
      const ObjectModel obj = loadObject(target, modelsDir);
      if (obj.info.objectClass != map.meta.objectClass || obj.info.role != "target") continue;
      for (const std::string& task : tasksOfClass(obj.info.objectClass)) {
        for (double yaw : yaws) {
          ++total;
          nlohmann::json row{{"target", target}, {"task", task}, {"yaw_deg", yaw}, {"map", path}};
          if (!labels.count(task)) {
            row["grasps"] = nlohmann::json::array();
            row["reason"] = "no exemplar for " + task + " in " + path;
            row["seconds"] = 0.0;
            std::printf("%-22s %-15s %5g | no exemplar authored\n", target.c_str(), task.c_str(), yaw);
            rows.push_back(row);
            continue;
          }
          PlannerParams p;
          p.estimator = approachMethod(method, map.meta.sphere.stepDeg);
          p.seed = static_cast<uint64_t>(args.integer("seed", 1));
          p.iterations = args.integer("iterations", p.iterations);
          p.top = args.integer("top", 2);
          const PlanReport rep = planAndReport(map, path, hand, obj, task, yaw, p, method);
          nlohmann::json gs = nlohmann::json::array();
          std::string cells[2];
          bool ok = static_cast<int>(rep.result.grasps.size()) == p.top;
          for (size_t i = 0; i < rep.result.grasps.size(); ++i) {
            const auto& g = rep.result.grasps[i];
            gs.push_back({{"epsilon", g.outcome.quality.epsilon}, {"distance", g.distance}, {"constraint_ok", rep.constraintOk[i]}});
            ok = ok && g.outcome.quality.epsilon > 0 && rep.constraintOk[i];
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.4f / %.3f / %s", g.outcome.quality.epsilon, g.distance, rep.constraintOk[i] ? "ok" : "FAIL");
            if (i < 2) cells[i] = buf;
          }
          ok = ok && rep.result.seconds < 10.0;
          full += ok;
          row["grasps"] = gs;
          row["seconds"] = rep.result.seconds;
          row["heading_error_deg"] = std::abs(wrapLongitudeDeg(rep.result.headingDeg - yaw + 180.0) - 180.0);
          row["all_ok"] = ok;
          if (rep.result.grasps.empty()) row["reason"] = rep.result.reason;
          std::printf("%-22s %-15s %5g | %-34s | %-34s | %6.1f\n", target.c_str(), task.c_str(), yaw,
                      cells[0].empty() ? "none" : cells[0].c_str(), cells[1].empty() ? "none" : cells[1].c_str(), rep.result.seconds);
          rows.push_back(row);
        }
      }
    }
  }
  std::printf("%d of %d (target, task, yaw) rows have both top grasps stable, fitting the task, in under 10 s\n", full, total);
  if (args.has("json")) writeJson(args.str("json"), {{"rows", rows}, {"all_ok", full}, {"total", total}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"eval-plan", "the paper's Table 1: plan every task on every bundled target at a few yaws",
                             "semgrasp eval-plan [--maps build/maps] [--yaws 0,90,200] [--iterations 12000] [--seed 1]\n"
                             "                   [--method multiview+gravity] [--json FILE]\n"
                             "  --maps: a folder of source maps with exemplars (scripts/make-maps.sh makes it)",
                             run});

}  // namespace
}  // namespace semgrasp::cli
