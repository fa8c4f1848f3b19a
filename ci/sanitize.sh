#!/usr/bin/env bash
# The sanitizer step of CI (run by .ci/run after ci/test.sh): the unit and app tests built with
# AddressSanitizer and UndefinedBehaviorSanitizer (the `asan` preset), any report failing the
# test that printed it.
# Left out, to keep .ci/run within its 35 min: the app runs at 1 rank (the code of their 2-rank
# twins on one rank: 570 of the 750 s all took under the sanitizers) and the FLUSI regressions
# (label regression: the same insect, free-flight and penalization code as the app tests, at
# FLUSI's sizes, 130 s more) and the kill test (SIGKILLs at timed moments: what it proves is the
# restart logic, which the other app tests exercise under the sanitizers) and the unwritable-
# folder test (1405-step runs, about 40 s under the sanitizers; the folder claim it tests runs at the
# start of every app test here) and the render test (ParaView's time, not ours). The coverage
# build runs them all. Measured in a fresh clone, 2026-12-15: ci/test.sh 973 s, this step 563 s
# (build 321, tests 238, threaded unit tests 4), ci/fuzz.sh 215 s.
# Leak checking is off: every MPI program reports ~117 kB "leaked" at exit by Open MPI's plugins,
# FFTW's planner and the sanitizer runtimes themselves, mostly without usable stacks (unloaded
# modules), so they cannot be told apart from ours by suppressions. Out-of-bounds accesses,
# use-after-free, double frees and undefined behaviour are all on and fatal.
# Then ThreadSanitizer (the `tsan` preset) on the threaded layers' unit tests and on a whole run at
# 2 threads, after a canary race proves that it sees the threads.
# Prints the time of its build and test stages at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
shared=${WINGBEAT_SHARED_DIR:-$root/../shared}
jobs=$(nproc)
start=$SECONDS

bash ci/setup.sh
build=build/asan
# Warnings are errors in the coverage build already; under the sanitizers GCC 12 warns falsely
# inside <regex> (maybe-uninitialized), so they stay warnings here.
cmake --preset asan -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
cmake --build "$build" -j "$jobs"
built=$SECONDS
# halt_on_error/-fno-sanitize-recover: a report ends the process with an error, so the test fails.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir "$build" -LE 'slow|verification|regression' -E '^app_.*_np1$|^app_kill_|^app_unwritable_|^app_render$' -j "$jobs" --output-on-failure --timeout 1200
tested=$SECONDS
# The threaded paths (OpenMP spectral loops, point loops, reductions) under the sanitizers: the
# unit tests of the layers that have them, 2 threads, 1 rank (ctest pins OMP_NUM_THREADS=1).
for t in test_grid_fft test_operators test_solver test_penalization test_turbulence test_inflow; do
  OMP_NUM_THREADS=2 "$build/tests/$t" --gtest_brief=1 > "$build/$t.omp2.log" 2>&1 ||
    { cat "$build/$t.omp2.log"; echo "sanitize: $t failed with OMP_NUM_THREADS=2"; exit 1; }
  echo "sanitize: $t passed with OMP_NUM_THREADS=2"
done
threaded=$SECONDS

# --- ThreadSanitizer: the same threaded unit tests and the whole app step, 2 threads ------------
# clang with LLVM's OpenMP runtime (libomp), whose Archer tool (OMP_TOOL_LIBRARIES) tells
# ThreadSanitizer about OpenMP's barriers and reductions; GCC's libgomp cannot, and would make
# every parallel loop a false report. FFTW's threads are POSIX threads, which TSan sees itself.
# Open MPI and FFTW are not instrumented: ignore_noninstrumented_modules keeps their internal
# accesses out of the reports, while races between our threads are still found (the canary).
tsan=build/tsan
cmake --preset tsan -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
tsan_tests=(test_grid_fft test_operators test_solver test_penalization test_turbulence test_inflow)
cmake --build "$tsan" -j "$jobs" --target tsan_canary wingbeat "${tsan_tests[@]}"
tsan_built=$SECONDS
export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
export TSAN_OPTIONS="halt_on_error=1:ignore_noninstrumented_modules=1:second_deadlock_stack=1"
if OMP_NUM_THREADS=2 "$tsan/tests/tsan_canary" > "$tsan/canary.log" 2>&1 ||
   ! grep -q 'WARNING: ThreadSanitizer: data race' "$tsan/canary.log"; then
  cat "$tsan/canary.log"; echo "sanitize: ThreadSanitizer missed the canary's race: it does not see the threads"; exit 1
fi
echo "sanitize: ThreadSanitizer reports the canary's deliberate race"
for t in "${tsan_tests[@]}"; do
  OMP_NUM_THREADS=2 "$tsan/tests/$t" --gtest_brief=1 > "$tsan/$t.log" 2>&1 ||
    { cat "$tsan/$t.log"; echo "sanitize: $t fails under ThreadSanitizer (2 threads)"; exit 1; }
  echo "sanitize: $t clean under ThreadSanitizer (2 threads)"
done
# The whole step in place (mask, free flight, sponge, AB2, diagnostics, checkpoint): the free
# bee of the restart test, 1 rank x 2 threads and 2 ranks x 2 threads.
run_dir=$(mktemp -d)
cp tests/app/restart_free_case.ini app/cases/bumblebee_kinematics.ini "$run_dir/"
mpi_env=(OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
for ranks in 1 2; do
  (cd "$run_dir" && rm -f ./*.t ./*.h5 &&
   env "${mpi_env[@]}" mpirun -np "$ranks" --oversubscribe -x OMP_NUM_THREADS=2 -x OMP_TOOL_LIBRARIES \
     -x TSAN_OPTIONS "$root/$tsan/app/wingbeat" run restart_free_case.ini > "run_np$ranks.log" 2>&1) ||
    { cat "$run_dir/run_np$ranks.log"; echo "sanitize: wingbeat run fails under ThreadSanitizer ($ranks ranks x 2 threads)"; exit 1; }
  if grep -q ThreadSanitizer "$run_dir/run_np$ranks.log"; then
    cat "$run_dir/run_np$ranks.log"; echo "sanitize: ThreadSanitizer report in wingbeat run ($ranks ranks)"; exit 1
  fi
  echo "sanitize: wingbeat run (free bee, 20 steps) clean under ThreadSanitizer, $ranks rank(s) x 2 threads"
done
rm -rf "$run_dir"
echo "== sanitize stage times (s): build $((built - start)), tests $((tested - built)), threaded $((threaded - tested)), tsan build $((tsan_built - threaded)), tsan runs $((SECONDS - tsan_built)), total $((SECONDS - start)) =="
