#include "app/cli/plan_table.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>

#include "app/cli/plan_io.h"
#include "core/common/error.h"
#include "core/common/figures.h"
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
  std::snprintf(buf, sizeof buf, "%-22s %-15s %5s | %-36s | %-36s | %6s | %s", "target", "task", "yaw",
                "#1 eps %ceil robust / dist / task", "#2 eps %ceil robust / dist / task", "s",
                "ceiling: fitting (grid+refined) / stable / closed, best eps, robust, solid");
  return buf;
}

namespace {

// The ceiling must hold against the planner: when a planner grasp that fits by the target's own
// parts beats the ceiling's best (or the ceiling has none), the ceiling is refined around those
// grasps too (refineTaskSweep keeps them, re-judged). Returns how many grasps were given.
int topUpCeiling(const GraspWorld& world, const ObjectModel& obj, TaskSweep& cs, const PlanTableParams& tp,
                 const std::vector<std::optional<PlanReport>>& reports, double* seconds) {
  std::vector<SweptGrasp> given;
  for (size_t yi = 0; yi < reports.size(); ++yi) {
    if (!reports[yi]) continue;
    const PlanReport& rep = *reports[yi];
    for (size_t i = 0; i < rep.result.grasps.size(); ++i) {
      const PlannedGrasp& g = rep.result.grasps[i];
      if (!rep.checks[i].ok || !(g.outcome.quality.epsilon > cs.bestEpsilon())) continue;
      SweptGrasp k;
      k.outcome = inTargetFrame(g.outcome, tp.yaws[yi]);
      k.openDofs = g.openDofs;
      k.index = static_cast<size_t>(-1);
      given.push_back(std::move(k));
    }
  }
  if (given.empty()) return 0;
  const auto t0 = std::chrono::steady_clock::now();
  refineTaskSweep(world, obj, cs, tp.sweep, given);
  *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<int>(given.size());
}

std::string yawTag(double yaw) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "yaw%g", yaw);
  return buf;
}

}  // namespace

PlanTable runPlanTable(const std::vector<std::string>& mapPaths, const std::string& modelsDir,
                       const std::shared_ptr<const HandModel>& hand, const PlanTableParams& tp) {
  PlanTable table;
  std::set<std::string> warned;  // maps whose source was not found
  for (const std::string& path : mapPaths) {
    const AffordanceMap map = loadMap(path);
    PlannerParams planner = tp.planner;
    planner.estimator = approachMethod(tp.method, map.meta.sphere.stepDeg);
    const std::vector<std::string> all = map.labels();
    const std::set<std::string> labels(all.begin(), all.end());
    // Named targets are taken whatever their role (an object folder of one's own); else every
    // bundled target.
    for (const std::string& named : tp.targets.empty() ? listObjects(modelsDir) : tp.targets) {
      const ObjectModel obj = loadObject(named, modelsDir);
      if (obj.info.objectClass != map.meta.objectClass || (tp.targets.empty() && obj.info.role != "target")) continue;
      const std::string& target = obj.info.name;
      // The ceiling: one sweep of the target in its own frame, judged for every task of its class.
      // The yaw turns target and table together about z, so one sweep serves every yaw.
      SweepResult ceiling;
      if (tp.ceiling) {
        ceiling = sweepGrasps(hand, obj, tasksOfClass(obj.info.objectClass), tp.sweep);
        table.ceilingSeconds += ceiling.seconds;
      }
      const GraspWorld ownWorld(hand, obj.mesh, WorldOptions{tp.sweep.table, 0.0});
      for (size_t ti = 0; ti < tasksOfClass(obj.info.objectClass).size(); ++ti) {
        const std::string task = tasksOfClass(obj.info.objectClass)[ti];
        TaskSweep* cs = tp.ceiling ? &ceiling.tasks[ti] : nullptr;
        const PriorChoice prior = partPriorFor(map, obj, 0.0, tp.partsMode, modelsDir);
        // Without its source the map's parts cannot be carried over, and every row would rank by
        // eq. 1 alone: say so where the table is read, once per map.
        if ((tp.partsMode == "source" || tp.partsMode == "registered") && prior.prior.empty() && warned.insert(path).second)
          std::fprintf(stderr, "semgrasp eval-plan: warning: %s: %s (is %s in --models %s?)\n", path.c_str(), prior.note.c_str(),
                       map.meta.objectName.c_str(), modelsDir.c_str());
        // Every yaw is planned first, so that the ceiling can be refined around any planner
        // grasp that beats it before the rows are judged against it.
        std::vector<std::optional<PlanReport>> reports;
        std::vector<std::vector<std::string>> imagesOf;
        for (double yaw : tp.yaws) {
          std::vector<std::string> images;
          if (!tp.imageDir.empty())
            for (int i = 1; i <= 2; ++i)
              images.push_back(tp.imageDir + "/" + target + "_" + task + "_" + yawTag(yaw) + "_" + std::to_string(i) + ".png");
          imagesOf.push_back(images);
          if (!labels.count(task)) {
            reports.emplace_back();
            continue;
          }
          const PriorChoice yawed = tp.partsMode == "target" ? partPriorFor(map, obj, yaw, tp.partsMode, modelsDir) : prior;
          reports.emplace_back(planAndReport(map, path, hand, obj, task, yaw, planner, tp.method, {}, images, yawed));
          table.planSeconds += reports.back()->result.seconds;
        }
        int topUps = 0;
        if (cs && cs->checkable) topUps = topUpCeiling(ownWorld, obj, *cs, tp, reports, &table.ceilingSeconds);
        const int solid = cs ? cs->solidCount(tp.marginBar, tp.robustnessBar) : 0;  // after the top-up
        for (size_t yi = 0; yi < tp.yaws.size(); ++yi) {
          const double yaw = tp.yaws[yi];
          ++table.totalRows;
          nlohmann::json row{{"target", target}, {"task", task}, {"yaw_deg", yaw}, {"map", path}};
          char line[480];
          const double best = cs ? cs->bestEpsilon() : 0.0;
          if (!reports[yi]) {
            row["grasps"] = nlohmann::json::array();
            row["reason"] = "no exemplar for " + task + " in " + path;
            row["seconds"] = 0.0;
            row["all_ok"] = false;
            std::snprintf(line, sizeof line, "%-22s %-15s %5g | no exemplar authored", target.c_str(), task.c_str(), yaw);
          } else {
            const PlanReport& rep = *reports[yi];
            const auto& images = imagesOf[yi];
            nlohmann::json gs = nlohmann::json::array();
            std::string cells[2];
            bool ok = static_cast<int>(rep.result.grasps.size()) >= std::min(2, tp.planner.top);
            bool strong = ok && cs && best > 0.0;
            const nlohmann::json doc = nlohmann::json::parse(rep.json);
            for (size_t i = 0; i < rep.result.grasps.size(); ++i) {
              const auto& g = rep.result.grasps[i];
              const double rob = rep.checkedRobustness[i];
              const double margin = best > 0.0 ? g.outcome.quality.epsilon / best : 0.0;
              nlohmann::json gj{{"epsilon", g.outcome.quality.epsilon}, {"volume", g.outcome.quality.volume},
                                {"distance", g.distance}, {"constraint_ok", rep.checks[i].ok},
                                {"constraint", rep.checks[i].detail},
                                {"predicted_fit", doc.at("grasps")[i].at("predicted_fit")},
                                {"found_by", doc.at("grasps")[i].at("found_by")},
                                {"robustness", rob >= 0.0 ? nlohmann::json(rob) : nlohmann::json()},
                                {"robustness_predicted", g.robustness >= 0.0 ? nlohmann::json(g.robustness) : nlohmann::json()}};
              if (cs) gj["margin"] = best > 0.0 ? nlohmann::json(margin) : nlohmann::json();
              if (i < images.size()) gj["image"] = images[i];
              gs.push_back(gj);
              if (i >= 2) continue;
              ok = ok && g.outcome.quality.epsilon > 0 && rep.checks[i].ok;
              strong = strong && margin >= tp.marginBar && rob >= tp.robustnessBar;
              char buf[72], pct[16] = "-";
              if (cs && best > 0.0) std::snprintf(pct, sizeof pct, "%3s%%", fixedFigure(100.0 * margin, 0).c_str());
              std::snprintf(buf, sizeof buf, "%s %4s r%s / %.3f / %s", fixedFigure(g.outcome.quality.epsilon, 4).c_str(), pct,
                            measuredFigure(rob, 2).c_str(), g.distance, rep.checks[i].ok ? "ok" : "FAIL");
              cells[i] = buf;
            }
            ok = ok && rep.result.seconds < tp.barSeconds;
            strong = strong && ok;
            table.fullRows += ok;
            table.strongRows += strong;
            if (cs && cs->fitting + cs->refinedFitting >= 2) {
              ++table.servableRows;
              table.servedRows += ok;
            }
            row["grasps"] = gs;
            row["seconds"] = rep.result.seconds;
            row["stats"] = doc.at("stats");
            row["robustness_model"] = doc.at("robustness_model");
            row["heading_error_deg"] = std::abs(wrapLongitudeDeg(rep.result.headingDeg - yaw + 180.0) - 180.0);
            row["all_ok"] = ok;
            row["strong"] = strong;
            if (rep.result.grasps.empty()) row["reason"] = rep.result.reason;
            char ceilingCell[120] = "";
            if (cs)
              std::snprintf(ceilingCell, sizeof ceilingCell, "%ld+%ld / %ld / %ld, best %s r%s, solid %d", cs->fitting, cs->refinedFitting,
                            ceiling.stable, ceiling.closed, fixedFigure(best, 4).c_str(), fixedFigure(cs->bestRobustness(), 2).c_str(),
                            solid);
            std::snprintf(line, sizeof line, "%-22s %-15s %5g | %-36s | %-36s | %6.1f | %s", target.c_str(), task.c_str(), yaw,
                          cells[0].empty() ? "none" : cells[0].c_str(), cells[1].empty() ? "none" : cells[1].c_str(),
                          rep.result.seconds, ceilingCell);
          }
          if (cs) {
            row["ceiling"] = {{"closed", ceiling.closed}, {"stable", ceiling.stable}, {"fitting", cs->fitting},
                              {"seconds", ceiling.seconds}, {"total", ceiling.total}, {"best_epsilon", best},
                              {"grid_best_epsilon", cs->gridBestEpsilon}, {"best_robustness", cs->bestRobustness()},
                              {"solid", solid},
                              {"best_robust_epsilon", cs->bestRobustEpsilon(tp.robustnessBar)},
                              {"measured", std::min<long>(static_cast<long>(cs->best.size()), tp.sweep.robustTop)},
                              {"refined", cs->refined}, {"refined_fitting", cs->refinedFitting}, {"topped_up", topUps}};
            if (cs->fitting + cs->refinedFitting == 0)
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
