// Grasp wrench space quality (GraspIt!: 28.9 ms for its 10-contact mug grasp, 63.4 ms for a
// 16-contact cube grasp, GWS + epsilon). Grasps: 3..10 contacts on a mug-like cylinder (radius
// 40 mm, max radius 83.4 mm) and 16 on a 50 mm cube (4 per face on 4 faces), mu 0.5, 8 edges.
//   BM_Epsilon           what the planner calls: epsilon only (lazy hull)
//   BM_EpsilonAndVolume  the default: epsilon plus the full hull's volume
//   BM_FullHullEpsilon   the plain method for comparison: qhull's full hull, nearest facet
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/quality/grasp_quality.h"
#include "core/quality/wrench_hull.h"

namespace semgrasp {
namespace {

struct Grasp {
  std::vector<WrenchContact> contacts;
  double maxRadius;
};

Grasp mug(int n) {
  Grasp g{{}, 0.0834};
  for (int i = 0; i < n; ++i) {
    const double th = 2 * std::numbers::pi * (i * 0.37 + (i % 3) * 0.1);
    const double z = -0.04 + 0.08 * ((i * 7) % n) / n;
    const Eigen::Vector3d p(0.04 * std::cos(th), 0.04 * std::sin(th), z);
    g.contacts.push_back({p, Eigen::Vector3d(-p.x(), -p.y(), 0).normalized(), 0.5});
  }
  return g;
}

Grasp cube16() {
  Grasp g{{}, 0.025 * std::sqrt(3.0)};
  const Eigen::Vector3d faces[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (const Eigen::Vector3d& f : faces) {
    const Eigen::Vector3d u = f.x() != 0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    for (double a : {-1.0, 1.0})
      for (double b : {-1.0, 1.0}) g.contacts.push_back({0.025 * f + 0.0125 * (a * u + b * Eigen::Vector3d::UnitZ()), -f, 0.5});
  }
  return g;
}

Grasp grasp(int id) { return id == 16 ? cube16() : mug(id); }

void run(benchmark::State& state, bool volume) {
  const Grasp g = grasp(static_cast<int>(state.range(0)));
  QualityParams p;
  p.computeVolume = volume;
  GraspQuality q;
  for (auto _ : state) benchmark::DoNotOptimize(q = evaluateGraspQuality(g.contacts, Eigen::Vector3d::Zero(), g.maxRadius, p));
  state.counters["eps"] = q.epsilon;
  if (volume) state.counters["vol"] = q.volume;
}

void BM_Epsilon(benchmark::State& s) { run(s, false); }
void BM_EpsilonAndVolume(benchmark::State& s) { run(s, true); }

void BM_FullHullEpsilon(benchmark::State& state) {
  const Grasp g = grasp(static_cast<int>(state.range(0)));
  std::vector<double> flat;
  for (const Wrench& w : contactWrenches(g.contacts, Eigen::Vector3d::Zero(), g.maxRadius, {})) flat.insert(flat.end(), w.data(), w.data() + 6);
  hull::FacetDistance d;
  for (auto _ : state) benchmark::DoNotOptimize(d = hull::nearestFacetDistanceFullHull(flat));
  state.counters["eps"] = d.distance;
  state.counters["used"] = d.pointsUsed;
}

void BM_LazyHullPointsUsed(benchmark::State& state) {
  const Grasp g = grasp(static_cast<int>(state.range(0)));
  std::vector<double> flat;
  for (const Wrench& w : contactWrenches(g.contacts, Eigen::Vector3d::Zero(), g.maxRadius, {})) flat.insert(flat.end(), w.data(), w.data() + 6);
  hull::FacetDistance d;
  for (auto _ : state) benchmark::DoNotOptimize(d = hull::nearestFacetDistance(flat));
  state.counters["eps"] = d.distance;
  state.counters["used"] = d.pointsUsed;
  state.counters["fallbacks"] = d.fallbacks;
}

// 3, 5, 8, 10 contacts on the mug; 16 means the cube.
void cases(benchmark::internal::Benchmark* b) {
  for (int n : {3, 5, 8, 10, 16}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Epsilon)->Apply(cases);
BENCHMARK(BM_EpsilonAndVolume)->Apply(cases);
BENCHMARK(BM_FullHullEpsilon)->Apply(cases);
BENCHMARK(BM_LazyHullPointsUsed)->Apply(cases);

}  // namespace
}  // namespace semgrasp

BENCHMARK_MAIN();
