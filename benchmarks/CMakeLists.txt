# benchmarks: see bench_step.cpp
