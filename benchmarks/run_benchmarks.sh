#!/usr/bin/env bash
# Runs the step benchmark in both layouts of a 2-core machine, side by side in one script:
# 1 rank × 2 threads and 2 ranks × 1 thread, alternating case by case (this VM's speed drifts
# within minutes, so each case's two layouts run back to back). Usage:
# bash benchmarks/run_benchmarks.sh [filter] (builds the release preset first). Output:
# build/release/bench_1x2.json and bench_2x1.json (every case) and the console tables.
# Then bench_layouts times the layouts round by round inside one process (Taylor–Green 128³
# and 256³; build/release/bench_layouts_N.json): its ratios compare the same minute.
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-.}
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc)" --target bench_step bench_layouts
exe=build/release/benchmarks/bench_step
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

echo "== $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
mapfile -t cases < <("$exe" --benchmark_list_tests --benchmark_filter="$filter")
for i in "${!cases[@]}"; do
  case_filter="^$(printf '%s' "${cases[$i]}" | sed 's/[][\.*^$+?(){}|]/\\&/g')\$"
  echo "== ${cases[$i]}: 1 rank x 2 threads, then 2 ranks x 1 thread"
  OMP_NUM_THREADS=2 "$exe" --benchmark_filter="$case_filter" \
    --benchmark_out="$out/1x2_$i.json" --benchmark_out_format=json
  mpirun -np 2 --oversubscribe "${root[@]}" -x OMP_NUM_THREADS=1 "$exe" --benchmark_filter="$case_filter" \
    --benchmark_out="$out/2x1_$i.json" --benchmark_out_format=json
done
# One JSON file per layout, every case's "benchmarks" entries together.
for layout in 1x2 2x1; do
  /usr/bin/python3 - "$out" "$layout" "build/release/bench_$layout.json" <<'PY'
import glob, json, sys
folder, layout, target = sys.argv[1:]
files = sorted(glob.glob(f"{folder}/{layout}_*.json"), key=lambda f: int(f.rsplit("_", 1)[1].split(".")[0]))
merged = None
for f in files:
    with open(f) as h:
        d = json.load(h)
    if merged is None:
        merged = d
    else:
        merged["benchmarks"] += d["benchmarks"]
with open(target, "w") as h:
    json.dump(merged or {"benchmarks": []}, h, indent=1)
PY
done
for size in "128 12 4" "256 8 2"; do
  read -r n rounds steps <<< "$size"
  echo "== bench_layouts $n^3: $rounds rounds of $steps steps per layout"
  mpirun -np 2 --oversubscribe --bind-to none "${root[@]}" -x OMP_NUM_THREADS=2 build/release/benchmarks/bench_layouts \
    "$n" "$rounds" "$steps" --json "build/release/bench_layouts_$n.json"
done
