// Refinement and the margin-and-robustness ranking (grasp_margin.h).
#include "core/planning/grasp_margin.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/planning/grasp_family.h"
#include "core/planning/grasp_ranking.h"

namespace semgrasp::planner {

namespace {

constexpr double kRefineBackOffM = 0.01;
constexpr double kRefineShiftM = 0.003;  // the first round's steps (sigma)
constexpr double kRefineTurnRad = 3.0 * M_PI / 180.0;
constexpr double kRefinePostureRad = 0.1;
const SmallMove kClimbStep{0.0015, 1.5 * M_PI / 180.0, 0.05};  // the robustness climb's moves (sigma)
// The climb looks for this many distinct solid grasps, and the confirmations cover this many of
// the first, however many results are asked for: so the first grasps do not depend on `top`.
constexpr size_t kSolidWanted = 2;

// The best grasp of each of the strongest families predicted to fit (grasp_family.h), at most
// `n`, strongest first; when there are fewer families, the next strongest distinct grasps fill up.
std::vector<const PlannedGrasp*> strongest(const HandModel& hand, const std::vector<PlannedGrasp>& grasps, size_t n,
                                           bool fitOnly = true) {
  std::vector<const PlannedGrasp*> fit;
  for (const auto& g : grasps)
    if (g.predictedFit || !fitOnly) fit.push_back(&g);
  std::stable_sort(fit.begin(), fit.end(), [](const PlannedGrasp* a, const PlannedGrasp* b) {
    return a->outcome.quality.epsilon > b->outcome.quality.epsilon;
  });
  std::vector<const PlannedGrasp*> out;
  for (bool families : {true, false})
    for (const PlannedGrasp* g : fit) {
      if (out.size() >= n) break;
      const bool taken = std::any_of(out.begin(), out.end(), [&](const PlannedGrasp* k) {
        return families ? sameFamily(hand, k->outcome.grasp.state, g->outcome.grasp.state) : nearlySame(hand, *k, *g);
      });
      if (!taken) out.push_back(g);
    }
  return out;
}

// One small move of `c` (seeded), re-executed from a stand-off and closed; kept in `out` when stable.
void moveAndClose(const Search& S, const PlannedGrasp& c, const SmallMove& step, uint64_t seed, int index, const GraspEvalParams& gp,
                  ChainOutput& out) {
  Eigen::Isometry3d delta;
  Eigen::VectorXd open = c.openDofs;
  smallMove(S.hand, step, seed, &delta, &open);
  const HandState start = reexecutionStart(S.world, c.outcome.grasp.state, open, delta, kRefineBackOffM);
  keepIfStable(S, closeAndEvaluate(S.world, start, gp), open, 0.0, -2, index, out);
}

// The workers' kept grasps in index order, their counts added to `stats` (closes as refinement).
std::vector<PlannedGrasp> inIndexOrder(std::vector<ChainOutput>& outs, PlanStats& stats) {
  std::vector<PlannedGrasp> fresh;
  for (auto& o : outs) {
    stats.add(o.stats);
    stats.refined += o.stats.closed;
    for (auto& g : o.grasps) fresh.push_back(std::move(g));
  }
  std::sort(fresh.begin(), fresh.end(), [](const PlannedGrasp& a, const PlannedGrasp& b) { return a.iteration < b.iteration; });
  return fresh;
}

// Each round's moves are 0.7 times the last's: wide first, then fine.
SmallMove refineStep(int round) {
  const double f = std::pow(0.7, round);
  return {kRefineShiftM * f, kRefineTurnRad * f, kRefinePostureRad * f};
}

}  // namespace

void refineStrongest(const Search& S, const FitPrediction& fit, size_t exemplarIndex, std::vector<PlannedGrasp>& grasps,
                     PlanStats& stats, WorkCounter& work) {
  const PlannerParams& p = S.p;
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;
  const int threads = resolveThreadCount(p.threads);
  const size_t size = static_cast<size_t>(std::max(0, p.refineSize));
  for (int round = 0; round < p.refineRounds && size > 0 && !work.cancelled(); ++round) {
    const auto centres = strongest(S.hand, grasps, static_cast<size_t>(std::max(1, p.elites)));
    if (centres.empty()) {
      work.add(size * static_cast<size_t>(p.refineRounds - round));  // nothing to refine: the bar completes
      break;
    }
    std::vector<ChainOutput> outs(static_cast<size_t>(threads));
    try {
      parallelFor(size, threads, [&](size_t k, int worker) {
        const PlannedGrasp& c = *centres[k % centres.size()];
        const uint64_t seed = p.seed * 0x9FB21C651E98DF25ull + (exemplarIndex + 1) * 0x632BE59BD9B4E019ull + round * size + k;
        moveAndClose(S, c, refineStep(round), seed, static_cast<int>(round * size + k), gp, outs[static_cast<size_t>(worker)]);
        work.add();
      }, [&](size_t, size_t) { return !work.cancelled(); });
    } catch (const Cancelled&) {
      return;  // the caller sees `work` cancelled and throws
    }
    for (auto& g : inIndexOrder(outs, stats)) {
      judge(fit, g);
      grasps.push_back(std::move(g));
    }
  }
}

namespace {

// Those that meet both bars (a robot can count on them) rank first, then the rest; each by the key.
bool solidGrasp(const PlannerParams& p, const PlannedGrasp& g) { return g.margin >= p.marginBar && g.robustness >= p.robustnessBar; }
double rankKey(const PlannerParams& p, const PlannedGrasp& g) { return g.margin * g.robustness - p.similarityWeight * g.score; }
bool ranksFirst(const PlannerParams& p, const PlannedGrasp& a, const PlannedGrasp& b) {
  if (solidGrasp(p, a) != solidGrasp(p, b)) return solidGrasp(p, a);
  return rankKey(p, a) > rankKey(p, b);
}

// How many of `in`, taken in order, meet both bars and are not a near-copy of an earlier one.
size_t distinctSolid(const HandModel& hand, const PlannerParams& p, const std::vector<const PlannedGrasp*>& in) {
  std::vector<const PlannedGrasp*> solid;
  for (const PlannedGrasp* g : in)
    if (g->robustness >= 0.0 && solidGrasp(p, *g) &&
        std::none_of(solid.begin(), solid.end(), [&](const PlannedGrasp* k) { return nearlySame(hand, *k, *g); }))
      solid.push_back(g);
  return solid.size();
}

FitTest predictedFits(const FitPrediction& fit) {
  return [&fit](const HandState& s, const std::vector<Contact>& c) {
    const FitVerdict v = fit.judge(s, c);
    return !v.predictable || v.fits;
  };
}

// `tries` re-executions of `g`, continuing its draws (none yet: from the first); its figure
// becomes the whole count's.
void measure(const GraspWorld& world, const PlannerParams& p, const FitPrediction& fit, PlannedGrasp& g, PlanStats& stats,
             int tries) {
  RobustnessParams rp = plannerRobustness(p);
  rp.firstTry = g.robustnessTries;
  rp.tries = tries;
  const Robustness rb = measureRobustness(world, g.outcome.grasp.state, g.openDofs, p.grasp, rp, predictedFits(fit));
  const double heldBefore = g.robustnessTries > 0 ? std::round(g.robustness * g.robustnessTries) : 0.0;
  g.robustnessTries += tries;
  g.robustness = (heldBefore + rb.held) / g.robustnessTries;
  stats.reexecuted += tries;
}

}  // namespace

void climbRobustness(const Search& S, const FitPrediction& fit, size_t exemplarIndex, std::vector<PlannedGrasp>& grasps,
                     PlanStats& stats, WorkCounter& work) {
  const PlannerParams& p = S.p;
  if (p.robustness.tries < 1 || p.robustCandidates < 1 || work.cancelled()) return;
  double best = 0.0;
  for (const auto& g : grasps)
    if (g.predictedFit) best = std::max(best, g.outcome.quality.epsilon);
  if (!(best > 0.0)) return;
  auto prepare = [&](PlannedGrasp& g) {
    g.margin = g.outcome.quality.epsilon / best;
    g.score = g.distance + p.partWeight * g.partOffset;
  };
  // The best of the strongest families, measured.
  std::vector<size_t> measured;
  for (const PlannedGrasp* c : strongest(S.hand, grasps, static_cast<size_t>(p.robustCandidates))) {
    const size_t i = static_cast<size_t>(c - grasps.data());
    prepare(grasps[i]);
    measure(S.world, p, fit, grasps[i], stats, p.robustness.tries);
    measured.push_back(i);
  }
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;
  const int threads = resolveThreadCount(p.threads);
  // Enough grasps a robot can count on: kSolidWanted distinct ones that meet both bars.
  auto enough = [&] {
    std::vector<const PlannedGrasp*> in;
    for (size_t i : measured) in.push_back(&grasps[i]);
    return distinctSolid(S.hand, p, in) >= kSolidWanted;
  };
  for (int round = 0; round < p.robustRounds && !work.cancelled() && !enough(); ++round) {
    // Small moves around the leaders, closed; the strongest of their children that fit are measured.
    std::sort(measured.begin(), measured.end(), [&](size_t a, size_t b) { return ranksFirst(p, grasps[a], grasps[b]); });
    const size_t leaders = std::min<size_t>(measured.size(), static_cast<size_t>(p.robustLeaders));
    std::vector<PlannedGrasp> parents;
    for (size_t k = 0; k < leaders; ++k) parents.push_back(grasps[measured[k]]);
    const size_t moves = static_cast<size_t>(std::max(0, p.robustMoves));
    std::vector<ChainOutput> outs(static_cast<size_t>(threads));
    parallelFor(parents.size() * moves, threads, [&](size_t k, int worker) {
      const PlannedGrasp& c = parents[k / moves];
      const uint64_t seed = p.seed * 0x94D049BB133111EBull + (exemplarIndex + 1) * 0xBF58476D1CE4E5B9ull + round * 1000 + k;
      moveAndClose(S, c, kClimbStep, seed, static_cast<int>(1000000 + round * 1000 + k), gp, outs[static_cast<size_t>(worker)]);
    });
    std::vector<PlannedGrasp> children;
    for (auto& g : inIndexOrder(outs, stats)) {
      judge(fit, g);
      prepare(g);
      if (g.predictedFit && g.margin >= p.marginBar) children.push_back(std::move(g));
    }
    std::stable_sort(children.begin(), children.end(), [](const PlannedGrasp& a, const PlannedGrasp& b) {
      return a.outcome.quality.epsilon > b.outcome.quality.epsilon;
    });
    if (children.size() > leaders * 2) children.resize(leaders * 2);
    for (auto& g : children) {
      measure(S.world, p, fit, g, stats, p.robustness.tries);
      grasps.push_back(std::move(g));
      measured.push_back(grasps.size() - 1);
    }
  }
}

bool enoughSolid(const HandModel& hand, const PlannerParams& p, const std::vector<PlannedGrasp>& grasps) {
  std::vector<const PlannedGrasp*> in;
  for (const auto& g : grasps) in.push_back(&g);
  return distinctSolid(hand, p, in) >= kSolidWanted;
}

RobustnessParams plannerRobustness(const PlannerParams& p) {
  RobustnessParams r = seededRobustness(p.robustness, p.seed);
  r.threads = p.threads;
  return r;
}

std::vector<PlannedGrasp> rankByMargin(const GraspWorld& world, const FitPrediction& fit, const PlannerParams& p,
                                       std::vector<PlannedGrasp> ranked, PlanStats& stats) {
  const HandModel& hand = world.hand();
  std::vector<PlannedGrasp> distinct;
  for (auto& g : ranked)
    if (std::none_of(distinct.begin(), distinct.end(), [&](const PlannedGrasp& k) { return nearlySame(hand, k, g); }))
      distinct.push_back(std::move(g));
  // The pool the margin is measured in: the grasps predicted to fit, else every grasp.
  const bool anyFit = std::any_of(distinct.begin(), distinct.end(), [](const PlannedGrasp& g) { return g.predictedFit; });
  auto inPool = [&](const PlannedGrasp& g) { return !p.fitFirst || !anyFit || g.predictedFit; };
  double best = 0.0;
  for (const auto& g : distinct)
    if (inPool(g)) best = std::max(best, g.outcome.quality.epsilon);
  for (auto& g : distinct) g.margin = best > 0.0 ? g.outcome.quality.epsilon / best : 0.0;
  // The candidates: the best of each of the strongest families in the pool.
  std::vector<PlannedGrasp> poolGrasps;
  std::vector<size_t> poolIndex;
  for (size_t i = 0; i < distinct.size(); ++i)
    if (inPool(distinct[i])) {
      poolGrasps.push_back(distinct[i]);
      poolIndex.push_back(i);
    }
  const size_t budget = p.robustness.tries > 0 ? static_cast<size_t>(std::max(0, p.robustCandidates)) : 0;
  std::vector<size_t> cands;
  for (const PlannedGrasp* g : strongest(hand, poolGrasps, budget, false))
    cands.push_back(poolIndex[static_cast<size_t>(g - poolGrasps.data())]);
  for (size_t i : cands)
    if (distinct[i].robustness < 0.0) measure(world, p, fit, distinct[i], stats, p.robustness.tries);  // the climb measured some already
  // Every measured grasp ranks before the unmeasured ones.
  for (size_t i = 0; i < distinct.size(); ++i)
    if (distinct[i].robustness >= 0.0 && std::find(cands.begin(), cands.end(), i) == cands.end()) cands.push_back(i);
  std::vector<PlannedGrasp> out;
  std::vector<size_t> measured = cands;
  auto rank = [&] {
    std::stable_sort(measured.begin(), measured.end(), [&](size_t a, size_t b) {
      if (ranksFirst(p, distinct[a], distinct[b]) != ranksFirst(p, distinct[b], distinct[a])) return ranksFirst(p, distinct[a], distinct[b]);
      return a < b;
    });
  };
  rank();
  // Confirm the solid grasps about to be returned: the first unconfirmed one among the top is
  // re-executed more, then all rank again, until the top is confirmed or the budget spent.
  const int confirmed = p.robustness.tries + p.confirmTries;
  for (int n = 0; p.confirmTries > 0 && n < p.maxConfirmations; ++n) {
    const size_t shown = std::min(measured.size(), kSolidWanted);
    auto next = std::find_if(measured.begin(), measured.begin() + static_cast<std::ptrdiff_t>(shown), [&](size_t i) {
      return solidGrasp(p, distinct[i]) && distinct[i].robustnessTries < confirmed;
    });
    if (next == measured.begin() + static_cast<std::ptrdiff_t>(shown)) break;
    measure(world, p, fit, distinct[*next], stats, p.confirmTries);
    rank();
  }
  for (size_t i : measured) out.push_back(distinct[i]);
  for (size_t i = 0; i < distinct.size(); ++i)
    if (std::find(cands.begin(), cands.end(), i) == cands.end()) out.push_back(std::move(distinct[i]));
  if (out.size() > static_cast<size_t>(p.top)) out.resize(static_cast<size_t>(p.top));
  return out;
}

}  // namespace semgrasp::planner
