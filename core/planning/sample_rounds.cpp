// The sampled pre-grasps in rounds (sample_rounds.h): where they are centred, and how each
// round's best centre the next.
#include "core/planning/sample_rounds.h"

#include <algorithm>

#include "core/common/error.h"
#include "core/planning/grasp_ranking.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp::planner {

SampleCentre sampleCentre(const Search& S, const Eigen::Isometry3d& palm, const FitPrediction& fit, const PlacedParts& placed,
                          const PartPrior& prior, const Eigen::AlignedBox3d& box) {
  const GraspRecord& exemplar = S.exemplar;
  SampleCentre c;
  approachOfPalm(palm, &c.pose.direction, &c.pose.rollDeg);
  for (size_t d = 0; d < S.hand.dofs().size(); ++d) {
    if (!S.hand.dofs()[d].closes) {
      c.pose.spreadRad = exemplar.dofs[d];
    } else {
      c.pose.flexRad = S.preshape(d);  // the closing DOFs share one pre-flexion in a sample
    }
  }
  const Eigen::Vector3d axis = palm.linear().col(2);
  const Eigen::Vector3d onLine = palm.translation() + axis * axis.dot(box.center() - palm.translation());
  c.pose.aim = onLine;
  c.aimHalf = 0.1 * box.sizes();
  const PartRegion* part = fit.part(taskTargetPart(fit.task()));
  if (part != nullptr) {
    c.pose.aim = placed.aimAt(part->name).value_or(placed.frame * part->box.center());
    c.aimAxes = placed.frame.linear();
    c.aimHalf = 0.35 * part->box.sizes();
  } else if (!placed.parts.empty() && !exemplar.tactileContacts.empty() && !prior.onTarget) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    const Eigen::Isometry3d wrist = exemplar.wrist.isometry();
    for (const auto& t : exemplar.tactileContacts) m += wrist * t.position;
    m /= static_cast<double>(exemplar.tactileContacts.size());
    c.pose.aim = placed.frame * mapByProportions(m, prior.bounds, placed.bounds);
    c.aimAxes = placed.frame.linear();
    c.aimHalf = 0.1 * placed.bounds.sizes();
  }
  return c;
}

std::optional<std::vector<ChainOutput>> sampleInRounds(const Search& S, const SampleCentre& first, const FitPrediction& fit,
                                                       size_t exemplarIndex, int samples, WorkCounter& work) {
  const PlannerParams& p = S.p;
  const int threads = resolveThreadCount(p.threads);
  auto keepGoing = [&](size_t, size_t) { return !work.cancelled(); };
  SampleSpread spread = p.spread;
  spread.table = p.table;
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;  // volume only for the kept grasps
  std::vector<ChainOutput> sampled;
  std::vector<PlannedGrasp> kept;  // stable samples so far, in sample order
  std::vector<SweepPose> posesOf(static_cast<size_t>(samples));
  const uint64_t sampleSeed = p.seed + 0x632BE59BD9B4E019ull * (exemplarIndex + 1);
  const size_t roundSize = static_cast<size_t>(std::max(1, p.roundSize));
  std::vector<SampleCentre> centres{first};
  long predictedFit = 0;
  for (size_t from = 0, round = 0; from < static_cast<size_t>(samples) && !work.cancelled(); from += roundSize, ++round) {
    if (round >= 2 && predictedFit >= p.enoughFit) {
      work.add(static_cast<size_t>(samples) - from);  // skipped: the bar completes
      break;
    }
    const size_t to = std::min(static_cast<size_t>(samples), from + roundSize);
    std::vector<ChainOutput> outs(static_cast<size_t>(std::max(1, threads)));
    try {
      parallelFor(to - from, threads, [&](size_t k, int worker) {
        const size_t i = from + k;
        const SampleCentre& c = centres[k % centres.size()];
        // Sample 0 is the exemplar's approach itself; later rounds never re-close their centres (i > 0).
        posesOf[i] = localSample(c, S.hand, spread, sampleSeed, i);
        ChainOutput& o = outs[static_cast<size_t>(worker)];
        keepIfStable(S, closeSweepPose(S.world, posesOf[i], gp), sweepPoseDofs(S.hand, posesOf[i]), 0.0, -1, static_cast<int>(i), o);
        ++o.stats.samples;
        work.add();
      }, keepGoing);
    } catch (const Cancelled&) {
      return std::nullopt;  // the caller sees `work` cancelled and throws
    }
    std::vector<PlannedGrasp> fresh;
    for (auto& o : outs) {
      for (auto& g : o.grasps) fresh.push_back(std::move(g));
      o.grasps.clear();
      sampled.push_back(std::move(o));
    }
    std::sort(fresh.begin(), fresh.end(), [](const PlannedGrasp& a, const PlannedGrasp& b) { return a.iteration < b.iteration; });
    for (auto& g : fresh) {
      judge(fit, g);
      predictedFit += g.predictedFit;
      kept.push_back(std::move(g));
    }
    // The next round's centres: the best so far (leadsRound).
    std::vector<const PlannedGrasp*> order;
    for (const auto& g : kept) order.push_back(&g);
    std::sort(order.begin(), order.end(), [&](const PlannedGrasp* a, const PlannedGrasp* b) { return leadsRound(*a, *b, p.centreOnMargin); });
    if (order.empty()) continue;  // nothing stable yet: the next round is centred as this one
    centres.clear();
    // While nothing is predicted to fit, the exemplar's own approach stays a centre: the best so
    // far are then only the nearest misses, and a round centred on misses alone can keep missing.
    if (predictedFit == 0) centres.push_back(first);
    for (size_t e = 0; e < order.size() && static_cast<int>(e) < std::max(1, p.elites); ++e) {
      SampleCentre c = first;
      c.pose = posesOf[static_cast<size_t>(order[e]->iteration)];
      c.aimHalf *= 0.5;
      centres.push_back(c);
    }
  }
  ChainOutput all;
  all.grasps = std::move(kept);
  sampled.push_back(std::move(all));
  return sampled;
}

}  // namespace semgrasp::planner
