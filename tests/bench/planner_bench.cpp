// Planning time per bundled target and planner throughput (annealing states, auto-grasps and
// epsilon evaluations per second), with the default parameters: 2 chains on 2 cores, 12,000
// iterations each, the orbit estimator. Run by hand after scripts/make-maps.sh:
//   build/release/tests/bench/semgrasp_planner_bench [--maps build/maps] [benchmark flags]
// One benchmark per (target, task) whose source map holds an exemplar of the task.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "core/map/approach_methods.h"
#include "core/map/map_io.h"
#include "core/mesh/object_model.h"
#include "core/planning/semantic_planner.h"
#include "core/planning/task_constraints.h"

namespace semgrasp {
namespace {

void planOnce(benchmark::State& state, const AffordanceMap* map, const ObjectModel* target, std::string task) {
  static const auto hand = HandModel::loadDefault();
  PlannerParams p;
  p.estimator = approachMethod("orbit", map->meta.sphere.stepDeg);
  PlanStats total;
  double seconds = 0.0;
  size_t found = 0;
  for (auto _ : state) {
    const PlanResult r = planSemanticGrasp(*map, hand, target->mesh, task, p);
    total.states += r.stats.states;
    total.closed += r.stats.closed;
    total.stable += r.stats.stable;
    seconds += r.seconds;
    found = r.grasps.size();
  }
  state.counters["states_per_s"] = static_cast<double>(total.states) / seconds;
  state.counters["autograsps_per_s"] = static_cast<double>(total.closed) / seconds;  // each with tactile and epsilon
  state.counters["stable_pct"] = 100.0 * static_cast<double>(total.stable) / static_cast<double>(std::max<long>(1, total.closed));
  state.counters["grasps"] = static_cast<double>(found);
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
      targets.push_back(std::move(o));
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
