// Per-stage costs of a map query on the bundled source mug: rendering one view, its feature,
// the chi-squared search over all 8100 entries (fast bin-major form vs the plain definition).
#include <benchmark/benchmark.h>

#include "core/map/map_builder.h"
#include "core/map/map_query.h"

namespace semgrasp {
namespace {

struct Fixture {
  ObjectModel mug = loadObject("ycb_025_mug", SEMGRASP_MODEL_DIR);
  std::unique_ptr<DepthRenderer> renderer = makeEmbreeRenderer(mug.mesh);
  Camera camera = viewCamera(mug.mesh.bounds(), {30, 100}, {});
  DepthImage image = renderer->render(camera);
  Feature feature = shapeContext(image);
  AffordanceMap map = buildMap(mug, {});
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RenderEmbree(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(f.renderer->render(f.camera));
}
void BM_ShapeContext(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(shapeContext(f.image));
}
void BM_SearchBinMajor(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(distancesToAll(f.map, f.feature));
}
void BM_SearchDefinition(benchmark::State& s) {
  auto& f = fixture();
  std::vector<double> d(f.map.size());
  for (auto _ : s) {
    for (size_t i = 0; i < f.map.size(); ++i) d[i] = chi2Distance(f.feature.data(), f.map.feature(i), f.map.featureSize());
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_RenderEmbree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShapeContext)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SearchBinMajor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SearchDefinition)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace semgrasp

BENCHMARK_MAIN();
