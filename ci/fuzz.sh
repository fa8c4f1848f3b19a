#!/usr/bin/env bash
# The fuzzing step of CI (run by .ci/run after the sanitizer step): the libFuzzer targets of
# tests/fuzz (the INI reader + schema + run configuration, the kinematics file reader, the .t
# reader + cycle averages), built with clang, -fsanitize=fuzzer, address and undefined (the
# `fuzz` preset). First every kept regression input (tests/fuzz/regressions/TARGET/, inputs that
# once crashed) is run once; then each target fuzzes for FUZZ_SECONDS (default 30) from a seed
# corpus made of the project's case files, the bad-input corpus and small .t files. A crash,
# an uncaught exception, a sanitizer report, a leak or a time-out fails the step; the inputs
# libFuzzer writes then sit in build/fuzz/artifacts/. Prints executions and coverage per target.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${FUZZ_SECONDS:-30}
start=$SECONDS
bash ci/setup.sh
build=build/fuzz
cmake --preset fuzz > /dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_ini fuzz_kinematics fuzz_time_series
built=$SECONDS
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/ini" "$work/kinematics" "$work/time_series" "$build/artifacts"
cp app/cases/*.ini tests/bad_inputs/*.ini tests/app/*.ini "$work/ini/"
cp app/cases/bumblebee_kinematics.ini "$work/kinematics/"
printf '%% time a b\n 0.0 1 2\n 0.5 2 3\n 1.0 3 4\n 1.5 1 1\n 2.0 0 0\n' > "$work/time_series/two_beats.t"
awk 'BEGIN { printf "%% time Fx Fy Fz Fx_unst Fy_unst Fz_unst Mx My Mz Mx_unst My_unst Mz_unst Aero_Power Inert_power\n"
             for (i = 0; i <= 20; i++) printf "%.8e 0 0 %.6e 0 0 0 0 0 0 0 0 0 1 0\n", i / 10, 1 + sin(i) }' \
  > "$work/time_series/forces.t"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export TMPDIR=$work
for target in ini kinematics time_series; do
  exe=$build/tests/fuzz/fuzz_$target
  regressions=$root/tests/fuzz/regressions/$target
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$exe" "$regressions"/* > "$work/$target.regressions.log" 2>&1 ||
      { cat "$work/$target.regressions.log"; echo "fuzz: $target fails on a kept regression input"; exit 1; }
    echo "fuzz: $target: $(ls "$regressions" | wc -l) regression input(s) pass"
  fi
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/${target}_" \
    -print_final_stats=1 "$work/$target" > "$work/$target.log" 2>&1 ||
    { tail -60 "$work/$target.log"; echo "fuzz: $target found a failing input (build/fuzz/artifacts/)"; exit 1; }
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target.log")
  cov=$(grep -o 'cov: [0-9]*' "$work/$target.log" | tail -1)
  echo "fuzz: $target: $runs executions in ${seconds} s, $cov (edges), corpus $(ls "$work/$target" | wc -l) inputs"
done
echo "== fuzz stage times (s): build $((built - start)), fuzzing $((SECONDS - built)), total $((SECONDS - start)) =="
