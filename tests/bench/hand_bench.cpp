// Hand mechanics per grasp: auto-grasp (close every finger to contact), the 96 tactile readings,
// contact extraction, and building the FCL world, on the bundled YCB mug (16k triangles).
#include <benchmark/benchmark.h>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"
#include "core/mesh/object_model.h"
#include "core/tactile/tactile_sensor.h"

namespace semgrasp {
namespace {

struct HandFixture {
  std::shared_ptr<const HandModel> hand = HandModel::loadDefault();
  ObjectModel mug = loadObject("ycb_025_mug", SEMGRASP_MODEL_DIR);
  GraspWorld world{hand, mug.mesh, {true, 0.0}};
  HandState pregrasp;
  GraspResult grasp;
  HandFixture() {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(4);
    pregrasp = hand->stateFromDofs(wristOnViewSphere(*hand, mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2), d);
    approachToContact(world, pregrasp, 0.3, kContactGapM, nullptr);
    grasp = autoGrasp(world, pregrasp);
  }
};
HandFixture& fixture() {
  static HandFixture f;
  return f;
}

void BM_AutoGraspMug(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(autoGrasp(f.world, f.pregrasp));
  s.counters["contacts"] = static_cast<double>(f.grasp.contacts.size());
}
void BM_ApproachToContactMug(benchmark::State& s) {
  auto& f = fixture();
  const HandState start = f.hand->stateFromDofs(
      wristOnViewSphere(*f.hand, f.mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2), Eigen::VectorXd::Zero(4));
  for (auto _ : s) {
    HandState st = start;
    benchmark::DoNotOptimize(approachToContact(f.world, st, 0.3, kContactGapM, nullptr));
  }
}
void BM_TactileMug(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(readTactile(f.world, f.grasp.state));
}
void BM_FindContactsMug(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(findContacts(f.world, f.grasp.state, {}));
}
void BM_GraspWorldBuildMug(benchmark::State& s) {
  auto& f = fixture();
  for (auto _ : s) benchmark::DoNotOptimize(GraspWorld(f.hand, f.mug.mesh));
}

BENCHMARK(BM_AutoGraspMug)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApproachToContactMug)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TactileMug)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FindContactsMug)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GraspWorldBuildMug)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace semgrasp
