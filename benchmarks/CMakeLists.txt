# Google Benchmark programs (not part of ctest); run_benchmarks.sh runs them in both layouts.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE wingbeat::all benchmark::benchmark wingbeat_warnings)
