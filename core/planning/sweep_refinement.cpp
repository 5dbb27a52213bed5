// The ceiling's refinement (grasp_sweep.h refineTaskSweep): small moves around the strongest
// fitting grasps, judged by the object's own parts, then the robustness of the best.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/thread_pool.h"
#include "core/grasp/task_constraints.h"
#include "core/planning/grasp_family.h"
#include "core/planning/grasp_sweep.h"

namespace semgrasp {

namespace {

constexpr double kBackOffM = 0.01;  // the stand-off each refinement move starts from
constexpr double kShiftM = 0.003;   // the first round's steps (sigma); each round's are 0.7 times the last's
constexpr double kTurnRad = 3.0 * M_PI / 180.0;
constexpr double kPostureRad = 0.1;

// Best epsilon first (ties keep their order), near-duplicates dropped; with `families`, only the
// best of each family (grasp_family.h), then the next distinct ones fill up to `n`.
std::vector<SweptGrasp> strongestDistinct(const HandModel& hand, std::vector<SweptGrasp> pool, size_t n, bool families) {
  std::stable_sort(pool.begin(), pool.end(), [](const SweptGrasp& a, const SweptGrasp& b) {
    return a.outcome.quality.epsilon > b.outcome.quality.epsilon;
  });
  std::vector<SweptGrasp> out;
  std::vector<char> used(pool.size(), 0);
  for (bool byFamily : {families, false})
    for (size_t i = 0; i < pool.size() && out.size() < n; ++i) {
      if (used[i]) continue;
      const HandState& s = pool[i].outcome.grasp.state;
      if (std::any_of(out.begin(), out.end(), [&](const SweptGrasp& k) {
            return byFamily ? sameFamily(hand, k.outcome.grasp.state, s) : nearlySameState(hand, k.outcome.grasp.state, s);
          }))
        continue;
      used[i] = 1;
      out.push_back(pool[i]);
    }
  std::stable_sort(out.begin(), out.end(), [](const SweptGrasp& a, const SweptGrasp& b) {
    return a.outcome.quality.epsilon > b.outcome.quality.epsilon;
  });
  return out;
}

uint64_t taskSeed(uint64_t seed, const std::string& task) {
  uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a: the same on every platform, unlike std::hash
  for (unsigned char ch : task) h = (h ^ ch) * 0x100000001B3ull;
  return seed * 0x9E3779B97F4A7C15ull + h;
}

}  // namespace

double TaskSweep::bestRobustness() const {
  double r = 0.0;
  for (const SweptGrasp& g : best) r = std::max(r, g.robustness);
  return r;
}

int TaskSweep::solidCount(double marginBar, double robustnessBar) const {
  int n = 0;
  for (const SweptGrasp& g : best)
    n += g.robustness >= robustnessBar && g.outcome.quality.epsilon >= marginBar * bestEpsilon();
  return n;
}

double TaskSweep::bestRobustEpsilon(double robustnessBar) const {
  double e = 0.0;
  for (const SweptGrasp& g : best)
    if (g.robustness >= robustnessBar) e = std::max(e, g.outcome.quality.epsilon);
  return e;
}

void refineTaskSweep(const GraspWorld& world, const ObjectModel& object, TaskSweep& t, const SweepParams& p,
                     const std::vector<SweptGrasp>& given) {
  const HandModel& hand = world.hand();
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;
  auto check = [&](const GraspOutcome& o) { return checkTaskConstraint(t.task, object, hand, o.grasp.state, o.grasp.contacts); };
  std::vector<SweptGrasp> pool = t.best;
  for (const SweptGrasp& g : given) {
    if (!(g.outcome.quality.epsilon > 0.0) || g.openDofs.size() != static_cast<Eigen::Index>(hand.dofs().size())) continue;
    const ConstraintCheck c = check(g.outcome);
    if (!c.ok) continue;
    SweptGrasp k = g;
    k.constraintOk = true;
    k.constraint = c.detail;
    k.foundBy = "given";
    pool.push_back(std::move(k));
    ++t.refinedFitting;
  }
  const int threads = resolveThreadCount(p.threads);
  const size_t size = static_cast<size_t>(std::max(0, p.refineSize));
  const uint64_t seed = taskSeed(p.seed, t.task);
  for (int round = 0; round < p.refineRounds && size > 0; ++round) {
    const auto centres = strongestDistinct(hand, pool, static_cast<size_t>(std::max(1, p.refineCentres)), true);
    if (centres.empty()) break;
    std::vector<std::vector<std::pair<size_t, SweptGrasp>>> found(static_cast<size_t>(threads));
    parallelFor(size, threads, [&](size_t k, int worker) {
      const SweptGrasp& c = centres[k % centres.size()];
      Eigen::Isometry3d delta;
      Eigen::VectorXd open = c.openDofs;
      const double f = std::pow(0.7, round);  // wide first, then fine
      smallMove(hand, SmallMove{kShiftM * f, kTurnRad * f, kPostureRad * f}, seed + static_cast<uint64_t>(round) * size + k, &delta,
                &open);
      SweptGrasp g = c;
      g.start = reexecutionStart(world, c.outcome.grasp.state, open, delta, kBackOffM);
      g.openDofs = open;
      g.outcome = closeAndEvaluate(world, g.start, gp);
      g.foundBy = "refinement";
      g.robustness = -1.0;
      if (!(g.outcome.quality.epsilon > 0.0)) return;
      const ConstraintCheck cc = check(g.outcome);
      if (!cc.ok) return;
      g.constraint = cc.detail;
      found[static_cast<size_t>(worker)].emplace_back(k, std::move(g));
    });
    std::vector<std::pair<size_t, SweptGrasp>> fresh;
    for (auto& f : found)
      for (auto& g : f) fresh.push_back(std::move(g));
    std::sort(fresh.begin(), fresh.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    t.refined += static_cast<long>(size);
    t.refinedFitting += static_cast<long>(fresh.size());
    for (auto& g : fresh) pool.push_back(std::move(g.second));
  }
  t.best = strongestDistinct(hand, std::move(pool), static_cast<size_t>(std::max(0, p.keep)), false);
  RobustnessParams rp = seededRobustness(p.robustness, p.seed);
  rp.threads = p.threads;
  const FitTest fits = [&](const HandState& s, const std::vector<Contact>& c) {
    return checkTaskConstraint(t.task, object, hand, s, c).ok;
  };
  for (size_t i = 0; i < t.best.size(); ++i) {
    SweptGrasp& g = t.best[i];
    g.outcome.quality = contactQuality(world, g.outcome.grasp.contacts, p.grasp);  // now with the volume
    if (static_cast<int>(i) < p.robustTop && rp.tries > 0) g.robustness = measureRobustness(world, g.outcome.grasp.state, g.openDofs, p.grasp, rp, fits).fraction();
  }
}

}  // namespace semgrasp
