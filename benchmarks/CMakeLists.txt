# Google Benchmark programs (not part of ctest); run_benchmarks.sh runs them in both layouts.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE wingbeat::all benchmark::benchmark wingbeat_warnings)
# The transposes' all-to-all, shared windows against MPI_Alltoallv (plain MPI: mpirun -np 2).
add_executable(bench_exchange bench_exchange.cpp)
target_link_libraries(bench_exchange PRIVATE wingbeat::fft wingbeat_warnings)
# Every layout of a 2-core node in one process, round by round (mpirun -np 2 --bind-to none).
add_executable(bench_layouts bench_layouts.cpp)
target_link_libraries(bench_layouts PRIVATE wingbeat::all wingbeat_warnings)
