// Planning time per bundled target and planner throughput (sampled pre-grasps, annealing states,
// auto-grasps with tactile readings and epsilon per second), with the defaults and the source's
// part regions carried over, as Table 1 is planned; and beside each, the ceiling sweep's cost
// (search's default grid) on the same target. Run by hand after scripts/make-maps.sh:
//   build/release/tests/bench/semgrasp_planner_bench [--maps build/maps] [benchmark flags]
// One BM_Plan per (target, task) whose source map holds an exemplar of the task; one BM_Search
// per target.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "core/map/approach_methods.h"
#include "core/map/map_io.h"
#include "core/mesh/object_model.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/semantic_planner.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp {
namespace {

void planOnce(benchmark::State& state, const AffordanceMap* map, const ObjectModel* target, std::string task) {
  static const auto hand = HandModel::loadDefault();
  PlannerParams p;
  p.estimator = approachMethod("orbit", map->meta.sphere.stepDeg);
  const PartPrior prior = sourcePartPrior(loadObject(map->meta.objectName, SEMGRASP_MODEL_DIR));
  PlanStats total;
  double seconds = 0.0;
  size_t found = 0;
  for (auto _ : state) {
    const PlanResult r = planSemanticGrasp(*map, hand, target->mesh, task, p, {}, prior);
    total.states += r.stats.states;
    total.samples += r.stats.samples;
    total.closed += r.stats.closed;
    total.stable += r.stats.stable;
    seconds += r.seconds;
    found = r.grasps.size();
  }
  state.counters["samples_per_s"] = static_cast<double>(total.samples) / seconds;
  state.counters["states_per_s"] = static_cast<double>(total.states) / seconds;
  state.counters["autograsps_per_s"] = static_cast<double>(total.closed) / seconds;  // each with tactile and epsilon
  state.counters["stable_pct"] = 100.0 * static_cast<double>(total.stable) / static_cast<double>(std::max<long>(1, total.closed));
  state.counters["grasps"] = static_cast<double>(found);
}

void searchOnce(benchmark::State& state, const ObjectModel* target) {
  static const auto hand = HandModel::loadDefault();
  const SweepParams p;  // search's default grid, all cores
  long closed = 0, stable = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const SweepResult r = sweepGrasps(hand, *target, tasksOfClass(target->info.objectClass), p);
    closed += r.closed;
    stable += r.stable;
    seconds += r.seconds;
  }
  state.counters["closes_per_s"] = static_cast<double>(closed) / seconds;
  state.counters["closed"] = static_cast<double>(closed) / static_cast<double>(state.iterations());
  state.counters["stable_pct"] = 100.0 * static_cast<double>(stable) / static_cast<double>(std::max<long>(1, closed));
}

}  // namespace
}  // namespace semgrasp

int main(int argc, char** argv) {
  using namespace semgrasp;
  std::string dir = "build/maps";
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--maps") == 0 && i + 1 < argc) {
      dir = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "%s: no such folder of maps; run scripts/make-maps.sh or pass --maps DIR\n", dir.c_str());
    return 1;
  }
  static std::vector<std::unique_ptr<AffordanceMap>> maps;
  static std::vector<std::unique_ptr<ObjectModel>> targets;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".sgmap") continue;
    maps.push_back(std::make_unique<AffordanceMap>(loadMap(e.path().string())));
    std::set<std::string> labels;
    for (const auto& entry : maps.back()->entries)
      for (const auto& g : entry.grasps) labels.insert(g.label);
    for (const auto& name : listObjects(SEMGRASP_MODEL_DIR)) {
      auto o = std::make_unique<ObjectModel>(loadObject(name, SEMGRASP_MODEL_DIR));
      if (o->info.role != "target" || o->info.objectClass != maps.back()->meta.objectClass) continue;
      for (const auto& task : tasksOfClass(o->info.objectClass))
        if (labels.count(task))
          benchmark::RegisterBenchmark(("BM_Plan/" + name + "/" + task).c_str(), planOnce, maps.back().get(), o.get(), task)
              ->Unit(benchmark::kSecond)
              ->UseRealTime()
              ->Iterations(2);
      benchmark::RegisterBenchmark(("BM_Search/" + name).c_str(), searchOnce, o.get())
          ->Unit(benchmark::kSecond)
          ->UseRealTime()
          ->Iterations(1);
      targets.push_back(std::move(o));
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
