#include "app/cli/plan_io.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/geometry/view_sphere.h"

namespace semgrasp::cli {

void printPlan(const PlanReport& rep, const ObjectModel& target, const std::string& task, double yaw, const PlannerParams& p) {
  const PlanResult& r = rep.result;
  std::printf("%s on %s (yaw %g): %zu exemplar(s); the best grasp's is at entry %zu (lat %g, lon %g), epsilon %.4f\n",
              task.c_str(), target.info.name.c_str(), yaw, r.exemplars.size(), r.exemplarEntry, r.exemplar.direction.latDeg,
              r.exemplar.direction.lonDeg, r.exemplar.epsilon);
  std::printf("  from lat %g lon %g the map says lat %g lon %g: heading %.0f deg (true %g); hand sent to lat %g lon %g\n",
              p.initial.latDeg, p.initial.lonDeg, r.estimate.direction.latDeg, r.estimate.direction.lonDeg, r.headingDeg,
              wrapLongitudeDeg(yaw), r.adjusted.latDeg, r.adjusted.lonDeg);
  std::printf("  %ld sampled pre-grasps, %ld annealing states (%ld collided, %ld backed off free); %ld closed, %ld with contacts, "
              "%ld stable, %ld predicted to fit; %.1f s\n",
              r.stats.samples, r.stats.states, r.stats.collisions, r.stats.backedOff, r.stats.closed, r.stats.withContacts,
              r.stats.stable, r.stats.predictedFit, r.seconds);
  const nlohmann::json doc = nlohmann::json::parse(rep.json);
  const std::string mode = doc.at("part_prior").at("mode").get<std::string>();
  std::printf("  part prior: %s (%s)\n", mode.c_str(), doc.at("part_prior").at("note").get<std::string>().c_str());
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    std::printf("  #%zu epsilon %.4f  volume %.4g  distance %.4f  task %s (%s)\n", i + 1, r.grasps[i].outcome.quality.epsilon,
                r.grasps[i].outcome.quality.volume, r.grasps[i].distance,
                !rep.checkable ? "not checkable" : rep.checks[i].ok ? "holds" : "FAILS", rep.checks[i].detail.c_str());
  }
  if (r.grasps.empty()) std::printf("  %s\n", r.reason.c_str());
}

}  // namespace semgrasp::cli
