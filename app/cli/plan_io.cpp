#include "app/cli/plan_io.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/robustness_io.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp::cli {

Options marginOptions() {
  const PlannerParams p;
  return Options{{"refine-rounds", "N", std::to_string(p.refineRounds), "rounds of small moves around the strongest grasps predicted to fit"},
                 {"refine-size", "N", std::to_string(p.refineSize), "closes per refinement round"},
                 {"robust-candidates", "N", std::to_string(p.robustCandidates),
                  "the strongest grasps predicted to fit whose robustness is measured and ranked on"},
                 {"similarity-weight", "W", numberText(p.similarityWeight),
                  "ranking: margin x robustness units per metre of eq. 1 + part term"},
                 {"no-margin-centres", "", "", "centre the sampled rounds by eq. 1, not by epsilon"},
                 {"restart-work", "N", std::to_string(p.restartWork),
                  "a search ending with fewer than two solid grasps runs again from another stream when it cost at most N "
                  "tests of collision work (FCL's); 0: never"}} +
         robustnessOptions(p.robustness.tries);
}

Options partPriorOptions() {
  return Options{Option("registered-parts", "", "", "carry the source's parts over by registering its surface to the target's").inGroup("parts"),
                 Option("target-parts", "", "", "read the target's own part regions").inGroup("parts"),
                 Option("no-parts", "", "", "read no part regions").inGroup("parts")};
}

std::string partPriorMode(const Args& args) {
  return args.flag("target-parts") ? "target" : args.flag("no-parts") ? "none" : args.flag("registered-parts") ? "registered" : "source";
}

void readMarginOptions(const Args& args, PlannerParams& p) {
  p.refineRounds = args.integer("refine-rounds", p.refineRounds);
  p.refineSize = args.integer("refine-size", p.refineSize);
  p.robustCandidates = args.integer("robust-candidates", p.robustCandidates);
  p.similarityWeight = args.number("similarity-weight", p.similarityWeight);
  p.centreOnMargin = !args.flag("no-margin-centres");
  const double restart = args.number("restart-work", static_cast<double>(p.restartWork));
  if (p.refineRounds < 0 || p.refineSize < 0 || p.robustCandidates < 0 || !(restart >= 0.0) || restart > 1e15 ||
      restart != std::floor(restart))
    throw UsageError("--refine-rounds, --refine-size, --robust-candidates and --restart-work must be whole numbers, not negative");
  p.restartWork = static_cast<uint64_t>(restart);
  p.robustness = robustnessParams(args, p.robustness.tries);
}

void printPlan(const PlanReport& rep, const ObjectModel& target, const std::string& task, double yaw, const PlannerParams& p) {
  const PlanResult& r = rep.result;
  std::printf("%s on %s (yaw %g): %zu exemplar(s); the best grasp's is at entry %zu (lat %g, lon %g), epsilon %s\n",
              task.c_str(), target.info.name.c_str(), yaw, r.exemplars.size(), r.exemplarEntry, r.exemplar.placement->direction.latDeg,
              r.exemplar.placement->direction.lonDeg, fixedFigure(r.exemplar.epsilon, 4).c_str());
  std::printf("  from lat %.1f lon %.1f the map says lat %g lon %g: heading %.0f deg (true %g); hand sent to lat %g lon %.1f\n",
              p.initial.latDeg, p.initial.lonDeg, r.estimate.direction.latDeg, r.estimate.direction.lonDeg, r.headingDeg,
              wrapLongitudeDeg(yaw), r.adjusted.latDeg, r.adjusted.lonDeg);
  std::printf("  %ld sampled pre-grasps, %ld annealing states (%ld collided, %ld backed off free); %ld closed, %ld with contacts, "
              "%ld stable, %ld predicted to fit; %ld refinement closes, %ld re-executions%s; %.1f s\n",
              r.stats.samples, r.stats.states, r.stats.collisions, r.stats.backedOff, r.stats.closed, r.stats.withContacts,
              r.stats.stable, r.stats.predictedFit, r.stats.refined, r.stats.reexecuted,
              r.stats.restarts > 0 ? "; searched again from another stream (fewer than two solid grasps)" : "", r.seconds);
  if (p.robustness.tries > 0) std::printf("  robustness: %s\n", describeRobustness(seededRobustness(p.robustness, p.seed)).c_str());
  const nlohmann::json doc = nlohmann::json::parse(rep.json);
  const std::string mode = doc.at("part_prior").at("mode").get<std::string>();
  std::printf("  part prior: %s (%s)\n", mode.c_str(), doc.at("part_prior").at("note").get<std::string>().c_str());
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    const PlannedGrasp& g = r.grasps[i];
    const double checked = i < rep.checkedRobustness.size() ? rep.checkedRobustness[i] : -1.0;
    std::printf("  #%zu epsilon %s  volume %.4g  distance %.4f  eps/best %s  robustness %s (by its own parts %s)  task %s (%s)\n",
                i + 1, fixedFigure(g.outcome.quality.epsilon, 4).c_str(), g.outcome.quality.volume, g.distance,
                fixedFigure(g.margin, 2).c_str(), measuredFigure(g.robustness, 2).c_str(),
                measuredFigure(checked, 2).c_str(), rep.verdict(i),
                rep.checks[i].detail.c_str());
  }
  if (r.grasps.empty()) std::printf("  %s\n", r.reason.c_str());
}

}  // namespace semgrasp::cli
