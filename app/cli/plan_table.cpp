#include "app/cli/plan_table.h"

#include <cstdio>
#include <set>
#include <sstream>

#include "app/cli/plan_io.h"
#include "core/common/error.h"
#include "core/map/approach_methods.h"
#include "core/map/map_io.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp::cli {

std::vector<double> parseYawList(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    try {
      out.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw UsageError("yaws: '" + item + "' is not a number of degrees");
    }
  }
  if (out.empty()) throw UsageError("yaws: give at least one yaw in degrees");
  return out;
}

std::string planTableHeader() {
  char buf[240];
  std::snprintf(buf, sizeof buf, "%-22s %-15s %5s | %-34s | %-34s | %6s | %s", "target", "task", "yaw", "#1 eps / dist / task",
                "#2 eps / dist / task", "s", "ceiling: fitting / stable / closed");
  return buf;
}

namespace {

std::string yawTag(double yaw) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "yaw%g", yaw);
  return buf;
}

}  // namespace

PlanTable runPlanTable(const std::vector<std::string>& mapPaths, const std::string& modelsDir,
                       const std::shared_ptr<const HandModel>& hand, const PlanTableParams& tp) {
  PlanTable table;
  for (const std::string& path : mapPaths) {
    const AffordanceMap map = loadMap(path);
    PlannerParams planner = tp.planner;
    planner.estimator = approachMethod(tp.method, map.meta.sphere.stepDeg);
    const std::vector<std::string> all = map.labels();
    const std::set<std::string> labels(all.begin(), all.end());
    for (const std::string& target : listObjects(modelsDir)) {
      const ObjectModel obj = loadObject(target, modelsDir);
      if (obj.info.objectClass != map.meta.objectClass || obj.info.role != "target") continue;
      // The ceiling: one sweep of the target in its own frame, judged for every task of its class.
      // The yaw turns target and table together about z, so one sweep serves every yaw.
      SweepResult ceiling;
      if (tp.ceiling) {
        ceiling = sweepGrasps(hand, obj, tasksOfClass(obj.info.objectClass), tp.sweep);
        table.ceilingSeconds += ceiling.seconds;
      }
      for (size_t ti = 0; ti < tasksOfClass(obj.info.objectClass).size(); ++ti) {
        const std::string task = tasksOfClass(obj.info.objectClass)[ti];
        const TaskSweep* cs = tp.ceiling ? &ceiling.tasks[ti] : nullptr;
        char ceilingCell[96] = "";
        if (cs) std::snprintf(ceilingCell, sizeof ceilingCell, "%ld / %ld / %ld", cs->fitting, ceiling.stable, ceiling.closed);
        const PriorChoice prior = partPriorFor(map, obj, 0.0, tp.partsMode, modelsDir);
        for (double yaw : tp.yaws) {
          ++table.totalRows;
          nlohmann::json row{{"target", target}, {"task", task}, {"yaw_deg", yaw}, {"map", path}};
          char line[400];
          if (!labels.count(task)) {
            row["grasps"] = nlohmann::json::array();
            row["reason"] = "no exemplar for " + task + " in " + path;
            row["seconds"] = 0.0;
            row["all_ok"] = false;
            std::snprintf(line, sizeof line, "%-22s %-15s %5g | no exemplar authored", target.c_str(), task.c_str(), yaw);
          } else {
            std::vector<std::string> images;
            if (!tp.imageDir.empty())
              for (int i = 1; i <= 2; ++i)
                images.push_back(tp.imageDir + "/" + target + "_" + task + "_" + yawTag(yaw) + "_" + std::to_string(i) + ".png");
            const PriorChoice yawed = tp.partsMode == "target" ? partPriorFor(map, obj, yaw, tp.partsMode, modelsDir) : prior;
            const PlanReport rep = planAndReport(map, path, hand, obj, task, yaw, planner, tp.method, {}, images, yawed);
            table.planSeconds += rep.result.seconds;
            nlohmann::json gs = nlohmann::json::array();
            std::string cells[2];
            bool ok = static_cast<int>(rep.result.grasps.size()) >= std::min(2, tp.planner.top);
            const nlohmann::json doc = nlohmann::json::parse(rep.json);
            for (size_t i = 0; i < rep.result.grasps.size(); ++i) {
              const auto& g = rep.result.grasps[i];
              nlohmann::json gj{{"epsilon", g.outcome.quality.epsilon}, {"volume", g.outcome.quality.volume},
                                {"distance", g.distance}, {"constraint_ok", rep.checks[i].ok},
                                {"constraint", rep.checks[i].detail},
                                {"predicted_fit", doc.at("grasps")[i].at("predicted_fit")},
                                {"found_by", doc.at("grasps")[i].at("found_by")}};
              if (i < images.size()) gj["image"] = images[i];
              gs.push_back(gj);
              if (i >= 2) continue;
              ok = ok && g.outcome.quality.epsilon > 0 && rep.checks[i].ok;
              char buf[64];
              std::snprintf(buf, sizeof buf, "%.4f / %.3f / %s", g.outcome.quality.epsilon, g.distance,
                            rep.checks[i].ok ? "ok" : "FAIL");
              cells[i] = buf;
            }
            ok = ok && rep.result.seconds < tp.barSeconds;
            table.fullRows += ok;
            if (cs && cs->fitting >= 2) {
              ++table.servableRows;
              table.servedRows += ok;
            }
            row["grasps"] = gs;
            row["seconds"] = rep.result.seconds;
            row["stats"] = doc.at("stats");
            row["heading_error_deg"] = std::abs(wrapLongitudeDeg(rep.result.headingDeg - yaw + 180.0) - 180.0);
            row["all_ok"] = ok;
            if (rep.result.grasps.empty()) row["reason"] = rep.result.reason;
            std::snprintf(line, sizeof line, "%-22s %-15s %5g | %-34s | %-34s | %6.1f | %s", target.c_str(), task.c_str(), yaw,
                          cells[0].empty() ? "none" : cells[0].c_str(), cells[1].empty() ? "none" : cells[1].c_str(),
                          rep.result.seconds, ceilingCell);
          }
          if (cs) {
            row["ceiling"] = {{"closed", ceiling.closed}, {"stable", ceiling.stable}, {"fitting", cs->fitting},
                              {"seconds", ceiling.seconds}, {"total", ceiling.total}};
            if (cs->fitting == 0)
              row["ceiling"]["reason"] = "the sweep closed " + std::to_string(ceiling.closed) + " pre-grasps on " + target + ": " +
                                         std::to_string(ceiling.stable) + " stable, none of them fitting " + task;
          }
          row["part_prior"] = tp.partsMode;
          std::printf("%s\n", line);
          std::fflush(stdout);
          table.lines.push_back(line);
          table.rows.push_back(row);
        }
      }
    }
  }
  return table;
}

}  // namespace semgrasp::cli
