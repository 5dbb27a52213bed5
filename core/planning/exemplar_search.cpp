// Step 3 around one exemplar (exemplar_search.h): the adjusted pose, the search set up around
// it, then its two parts, merged in a fixed order.
#include "core/planning/exemplar_search.h"

#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"
#include "core/contact/pregrasp_spec.h"
#include "core/planning/annealer.h"
#include "core/planning/grasp_margin.h"
#include "core/planning/grasp_ranking.h"
#include "core/planning/sample_rounds.h"

namespace semgrasp::planner {

// The annealing's start stops this short of contact (metres), not at kContactGapM: its energy
// pulls the exemplar's pads onto the surface from there. Stopping at kContactGapM instead was
// measured on 2026-12-25: over seeds 1-3, 72 of 99 Table 1 rows meeting both bars against 73, and
// five rows' grasps changed; plans were to stay as they were (docs/method.md, One pre-grasp).
constexpr double kAnnealStartGapM = 2e-3;

ExemplarSearch searchAroundExemplar(const GraspWorld& world, const HandModel& hand, const TriangleMesh& posedTarget,
                                    const GraspRecord& exemplar, ExemplarUse use, double headingDeg,
                                    const PlannerParams& p, const Budget& budget, const FitPrediction& fit, const PlacedParts& placed,
                                    const PartPrior& prior, WorkCounter& work) {
  ExemplarSearch out;
  const MapPlacement& placement = *exemplar.placement;
  use.adjusted = {placement.direction.latDeg, wrapLongitudeDeg(placement.direction.lonDeg + headingDeg)};
  const Eigen::AlignedBox3d box = posedTarget.bounds();
  const double radius = 0.5 * box.diagonal().norm();
  const Eigen::Isometry3d placedPalm = viewFrame(use.adjusted, box.center()) * placement.palmInView.isometry();
  Eigen::VectorXd open(static_cast<Eigen::Index>(hand.dofs().size()));
  for (size_t d = 0; d < hand.dofs().size(); ++d)
    open[static_cast<Eigen::Index>(d)] = hand.dofs()[d].closes ? (exemplar.preDofs.empty() ? 0.0 : exemplar.preDofs[d])
                                                               : exemplar.dofs[d];
  // Backed off beyond the bounding sphere, then in to contact, passing the placed palm by as far;
  // stopped kAnnealStartGapM short, where the annealing starts.
  PregraspSpec start = PregraspSpec::backedOff(hand, placedPalm, radius + 0.05, radius, open);
  start.gap = kAnnealStartGapM;
  use.start = start.moveIn(world);
  PlannerParams q = p;
  q.iterations = budget.iterations;
  Search S{world, hand, q, exemplar, use.start, palmPose(hand, use.start), virtualContacts(hand, exemplar.tactile), {}, {}, {}};
  for (const auto& c : exemplar.tactileContacts) S.exemplarContacts.push_back(c.position);
  S.freeCells = freePadCells(hand, exemplar.tactile);
  S.range = {p.spreadRangeRad, p.flexRangeRad, p.maxTurnRad, p.maxTurnRad, p.maxTurnRad, p.maxShiftM, p.maxShiftM, p.maxShiftM};
  // Part 1: the sampled pre-grasps, in rounds.
  const SampleCentre first = sampleCentre(S, placedPalm, fit, placed, prior, box);
  std::optional<std::vector<ChainOutput>> sampled = sampleInRounds(S, first, fit, budget.stream, budget.samples, work);
  if (!sampled) return out;
  // Part 2: the annealing chains; each chain is one task, whatever the thread count.
  std::vector<ChainOutput> chains;
  if (budget.iterations > 0) chains = anneal(S, resolveThreadCount(p.threads), work);
  for (auto* list : {&*sampled, &chains})
    for (auto& o : *list) {
      out.stats.add(o.stats);
      for (auto& g : o.grasps) {
        if (g.chain >= 0) judge(fit, g);  // samples were judged during their rounds
        out.grasps.push_back(std::move(g));
      }
    }
  // Part 3: small moves around the strongest grasps predicted to fit.
  refineStrongest(S, fit, budget.stream, out.grasps, out.stats, work);
  // Part 4: the robustness of the strongest, and small moves around the most robust.
  climbRobustness(S, fit, budget.stream, out.grasps, out.stats, work);
  out.use = use;
  return out;
}

}  // namespace semgrasp::planner
