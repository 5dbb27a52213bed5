# Micro-benchmarks (Google Benchmark), run by hand: build/<preset>/tests/bench/semgrasp_micro_bench.
# Whole-pipeline figures come from `semgrasp bench`.
find_package(benchmark REQUIRED)
add_executable(semgrasp_micro_bench micro_bench.cpp)
target_link_libraries(semgrasp_micro_bench PRIVATE semgrasp_core benchmark::benchmark)
semgrasp_warnings(semgrasp_micro_bench)
