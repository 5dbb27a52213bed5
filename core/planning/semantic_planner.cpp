// The planner's orchestration (semantic_planner.h): the exemplars of the task, the approach
// estimate and heading, the search around each exemplar in turn with one progress count, then
// judging, ranking and dropping near-duplicates. The search's pieces: exemplar_search.h.
#include "core/planning/semantic_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/planning/exemplar_search.h"
#include "core/planning/fit_prediction.h"
#include "core/planning/grasp_margin.h"
#include "core/planning/grasp_ranking.h"

namespace semgrasp {

std::vector<std::pair<size_t, size_t>> findExemplars(const AffordanceMap& map, const std::string& label) {
  std::vector<std::pair<size_t, size_t>> found;
  for (size_t i = 0; i < map.size(); ++i)
    for (size_t k = 0; k < map.entries[i].grasps.size(); ++k)
      if (map.entries[i].grasps[k].label == label) found.emplace_back(i, k);
  if (found.empty()) {
    std::string known;
    for (const auto& l : map.labels()) known += (known.empty() ? "" : ", ") + l;
    throw InvalidArgument("the map of " + map.meta.objectName + " holds no grasp labelled '" + label + "' (it holds: " +
                          (known.empty() ? "no grasps at all; add some with semgrasp author" : known) + ")");
  }
  return found;
}

PlanResult planSemanticGrasp(const AffordanceMap& map, std::shared_ptr<const HandModel> handPtr, const TriangleMesh& posedTarget,
                             const std::string& task, const PlannerParams& p, const Progress& progress, const PartPrior& prior) {
  using namespace planner;
  const auto t0 = std::chrono::steady_clock::now();
  if (p.chains < 1 || p.iterations < 1 || p.top < 1 || p.maxExemplars < 1 || p.samples < 0 || p.roundSize < 1)
    throw InvalidArgument("planner: chains, iterations, top, max exemplars and the round size must be positive, samples not negative");
  if (p.refineRounds < 0 || p.refineSize < 0 || p.robustCandidates < 0 || p.robustRounds < 0 || p.robustLeaders < 0 ||
      p.robustMoves < 0)
    throw InvalidArgument("planner: refinement rounds and size and the robustness candidates, rounds, leaders and moves must not be negative");
  if (!(p.similarityWeight >= 0.0) || !std::isfinite(p.similarityWeight))
    throw InvalidArgument("planner: the similarity weight must be a non-negative number");
  validateRobustness(p.robustness);
  if (!(p.partWeight >= 0.0) || !std::isfinite(p.partWeight)) throw InvalidArgument("planner: the part weight must be a non-negative number");
  const HandModel& hand = *handPtr;
  PlanResult r;
  // Step 1: the exemplars of the label, in map order (at most maxExemplars).
  auto ex = findExemplars(map, task);
  if (ex.size() > static_cast<size_t>(p.maxExemplars)) ex.resize(static_cast<size_t>(p.maxExemplars));
  // Each is taken into the hand by name: joints in its order, pads by index (inHandOrder).
  std::vector<GraspRecord> exemplars;
  for (const auto& [entry, index] : ex) {
    const std::string which = map.meta.objectName + " map (grasp " + std::to_string(index) + " of entry " + std::to_string(entry) + ")";
    exemplars.push_back(inHandOrder(map.entries[entry].grasps[index], hand, which));
    if (!exemplars.back().placement) throw FileError(which, "the exemplar is not placed at a map direction");
  }
  // Step 2: estimate the approach from the initial view, which fixes the heading; the part prior
  // is placed with that heading.
  if (p.givenEstimate) {
    r.estimate = *p.givenEstimate;
  } else {
    auto renderer = makeDepthRenderer(p.estimator.renderer, posedTarget);
    r.estimate = estimateFromView(map, *renderer, posedTarget, p.initial, p.estimator);
  }
  r.headingDeg = wrapLongitudeDeg(p.initial.lonDeg - r.estimate.direction.lonDeg);
  if (!prior.empty()) r.parts = placeParts(prior, posedTarget, r.headingDeg);
  r.partsOnTarget = prior.onTarget && !prior.empty();
  const FitPrediction fit(hand, task, map.meta.objectClass, r.parts, mappingMargin(prior, r.parts, p.predictMargin),
                          p.fitClearanceM, posedTarget);
  WorldOptions wo;
  wo.table = p.table;
  const GraspWorld world(handPtr, posedTarget, wo);
  // Step 3 around each exemplar in turn; the samples and the annealing are shared between them.
  // Every sample closed and every annealing iteration counts into one progress.
  // A restart's samples and refinement are counted in too; a search not restarted completes them.
  const int n = static_cast<int>(exemplars.size());
  const Budget budget{p.samples / n, std::max(1, p.iterations / n), 0};
  const long refine = static_cast<long>(std::max(0, p.refineRounds)) * std::max(0, p.refineSize);
  const size_t restartCount = static_cast<size_t>(budget.samples + refine);
  WorkCounter work(static_cast<size_t>((static_cast<long>(p.chains) * budget.iterations + budget.samples + refine) * n) +
                       (p.restartWork > 0 ? restartCount * static_cast<size_t>(n) : 0),
                   progress);
  std::vector<ExemplarSearch> searches;
  for (size_t e = 0; e < exemplars.size() && !work.cancelled(); ++e) {
    const ExemplarUse use{ex[e].first, ex[e].second, {}, {}};
    Budget b = budget;
    b.stream = e;
    const uint64_t before = world.collisionWork();
    searches.push_back(searchAroundExemplar(world, hand, posedTarget, exemplars[e], use, r.headingDeg, p, b, fit, r.parts, prior, work));
    ExemplarSearch& s = searches.back();
    s.stats.collisionWork = world.collisionWork() - before;
    if (p.restartWork == 0 || work.cancelled()) continue;
    if (enoughSolid(hand, p, s.grasps) || s.stats.collisionWork > p.restartWork) {
      work.add(restartCount);
      continue;
    }
    // Another stream (indices past the exemplars'), no annealing: it never led a Table 1 result.
    Budget again{budget.samples, 0, exemplars.size() + e};
    const uint64_t restartBefore = world.collisionWork();
    ExemplarSearch more = searchAroundExemplar(world, hand, posedTarget, exemplars[e], use, r.headingDeg, p, again, fit, r.parts,
                                               prior, work);
    more.stats.collisionWork = world.collisionWork() - restartBefore;
    more.stats.restarts = 1;
    s.stats.add(more.stats);
    for (auto& g : more.grasps) s.grasps.push_back(std::move(g));
  }
  work.throwIfCancelled();
  // Judge, score and merge in a fixed order; drop near-duplicates.
  std::vector<PlannedGrasp> all;
  for (size_t e = 0; e < searches.size(); ++e) {
    r.stats.add(searches[e].stats);  // predictedFit is counted below, once every grasp is judged
    r.exemplars.push_back(searches[e].use);
    for (auto& g : searches[e].grasps) {
      g.exemplar = e;
      g.score = g.distance + p.partWeight * g.partOffset;
      r.stats.predictedFit += g.predictedFit;
      all.push_back(std::move(g));
    }
  }
  std::sort(all.begin(), all.end(), [&](const PlannedGrasp& a, const PlannedGrasp& b) { return ranksBefore(a, b, p.fitFirst); });
  // The strongest of those predicted to fit, by margin and robustness, first (grasp_margin.h).
  r.grasps = rankByMargin(world, fit, p, std::move(all), r.stats);
  for (auto& g : r.grasps) g.outcome.quality = contactQuality(world, g.outcome.grasp.contacts, p.grasp);  // now with the volume
  // The exemplar reported on its own is the one behind the best grasp (the first when none).
  const size_t lead = r.grasps.empty() ? 0 : r.grasps.front().exemplar;
  r.exemplar = exemplars[lead];
  r.exemplarEntry = r.exemplars[lead].entry;
  r.exemplarIndex = r.exemplars[lead].index;
  r.adjusted = r.exemplars[lead].adjusted;
  r.start = r.exemplars[lead].start;
  if (r.grasps.empty()) {
    std::ostringstream os;
    os << "no stable grasp from " << exemplars.size() << (exemplars.size() == 1 ? " exemplar: " : " exemplars: ")
       << r.stats.samples << " sampled pre-grasps and " << r.stats.states << " annealing states tried, " << r.stats.collisions
       << " collided (" << r.stats.backedOff << " backed off free), " << r.stats.closed << " closed, " << r.stats.withContacts
       << " with contacts, " << r.stats.stable << " stable (epsilon > 0)";
    r.reason = os.str();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace semgrasp
