#!/usr/bin/env bash
# Runs the step benchmark in both layouts of a 2-core machine, side by side in one script:
# 1 rank × 2 threads and 2 ranks × 1 thread. Usage: bash benchmarks/run_benchmarks.sh [filter]
# (builds the release preset first). Output: build/release/bench_*.json and the console tables.
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-.}
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc)" --target bench_step
exe=build/release/benchmarks/bench_step
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)

echo "== $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
echo "== 1 rank x 2 threads"
OMP_NUM_THREADS=2 "$exe" --benchmark_filter="$filter" \
  --benchmark_out=build/release/bench_1x2.json --benchmark_out_format=json
echo "== 2 ranks x 1 thread"
mpirun -np 2 --oversubscribe "${root[@]}" -x OMP_NUM_THREADS=1 "$exe" --benchmark_filter="$filter" \
  --benchmark_out=build/release/bench_2x1.json --benchmark_out_format=json
