# Micro-benchmarks (Google Benchmark), run by hand: build/<preset>/tests/bench/semgrasp_micro_bench.
# Whole-pipeline figures come from `semgrasp bench`.
find_package(benchmark REQUIRED)
add_executable(semgrasp_micro_bench micro_bench.cpp)
target_link_libraries(semgrasp_micro_bench PRIVATE semgrasp_core benchmark::benchmark)
semgrasp_warnings(semgrasp_micro_bench)

# Hand mechanics: auto-grasp, tactile, contacts (build/<preset>/tests/bench/semgrasp_hand_bench).
add_executable(semgrasp_hand_bench hand_bench.cpp)
target_link_libraries(semgrasp_hand_bench PRIVATE semgrasp_core benchmark::benchmark benchmark::benchmark_main)
semgrasp_warnings(semgrasp_hand_bench)

# Grasp quality: epsilon with and without volume for 3-16 contacts (semgrasp_quality_bench).
add_executable(semgrasp_quality_bench quality_bench.cpp)
target_link_libraries(semgrasp_quality_bench PRIVATE semgrasp_core benchmark::benchmark)
semgrasp_warnings(semgrasp_quality_bench)

# Planning time per target and planner throughput, on the maps of scripts/make-maps.sh
# (semgrasp_planner_bench [--maps build/maps]).
add_executable(semgrasp_planner_bench planner_bench.cpp)
target_link_libraries(semgrasp_planner_bench PRIVATE semgrasp_core benchmark::benchmark)
semgrasp_warnings(semgrasp_planner_bench)

# The app's slider-to-frame time (semgrasp_gui_bench, under xvfb-run).
if(SEMGRASP_BUILD_GUI)
  add_executable(semgrasp_gui_bench gui_bench.cpp)
  target_link_libraries(semgrasp_gui_bench PRIVATE semgrasp_gui benchmark::benchmark Qt6::Test)
  semgrasp_warnings(semgrasp_gui_bench)
endif()

# One view with surface normals beside the shape context, as the paper's Discussion suggests
# (semgrasp_normals_experiment MAP TARGET; docs/method.md, Error up to symmetry, and fewer views).
add_executable(semgrasp_normals_experiment normals_experiment.cpp)
target_link_libraries(semgrasp_normals_experiment PRIVATE semgrasp_core)
semgrasp_warnings(semgrasp_normals_experiment)
