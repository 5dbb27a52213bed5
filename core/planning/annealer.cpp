// The annealing chains (annealer.h): each walks the 8-D search space from the adjusted pose,
// closing the promising states it accepts.
#include "core/planning/annealer.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace semgrasp::planner {

namespace {

void runChain(const Search& S, int chain, WorkCounter& work, ChainOutput& out) {
  std::mt19937_64 rng(S.p.seed + static_cast<uint64_t>(chain) * 0x9E3779B97F4A7C15ull);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec8 x{};
  HandState s = S.stateOf(x);
  double e = S.energy(x);
  int lastClose = -S.p.closeEvery;
  Vec8 best = x;
  double bestE = e;
  GraspEvalParams gp = S.p.grasp;
  gp.quality.computeVolume = false;  // volume only for the kept grasps
  // The adjusted pose itself is the first candidate: on the source object it is the exemplar.
  if (chain == 0 && !S.collides(s)) closeState(S, s, e, chain, -1, gp, out);
  for (int k = 0; k < S.p.iterations && !work.cancelled(); ++k) {
    work.add();
    const double t = S.p.t0 * std::exp(-S.p.cooling * k / S.p.iterations);
    const double scale = std::max(0.02, std::sqrt(t / S.p.t0));
    Vec8 y = x;
    for (int i = 0; i < kDims; ++i) {
      y[static_cast<size_t>(i)] += gauss(rng) * scale * S.range[static_cast<size_t>(i)];
      y[static_cast<size_t>(i)] = std::clamp(y[static_cast<size_t>(i)], -S.range[static_cast<size_t>(i)], S.range[static_cast<size_t>(i)]);
    }
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);  // drawn every step: keeps the stream fixed
    ++out.stats.states;
    HandState sy = S.stateOf(y);
    if (S.collides(sy)) {
      ++out.stats.collisions;
      if (!S.backOff(y, sy)) continue;
      ++out.stats.backedOff;
    }
    const double ey = S.energy(y);
    if (ey <= e || u < std::exp(-(ey - e) / t)) {
      x = y;
      s = sy;
      e = ey;
      if (e < bestE) {
        bestE = e;
        best = x;
      }
    } else {
      continue;
    }
    if (e >= S.p.closeBelowEnergy || k - lastClose < S.p.closeEvery) continue;
    lastClose = k;
    closeState(S, s, e, chain, k, gp, out);
  }
  // A chain that never got low enough still closes its best state: report what it gives.
  if (out.stats.closed == (chain == 0 ? 1 : 0) && !work.cancelled()) closeState(S, S.stateOf(best), bestE, chain, S.p.iterations, gp, out);
}

}  // namespace

std::vector<ChainOutput> anneal(const Search& S, int threads, WorkCounter& work) {
  std::vector<ChainOutput> outs(static_cast<size_t>(S.p.chains));
  parallelFor(static_cast<size_t>(S.p.chains), std::min(threads, S.p.chains), [&](size_t c, int) {
    runChain(S, static_cast<int>(c), work, outs[c]);
  });
  return outs;
}

}  // namespace semgrasp::planner
