#!/usr/bin/env bash
# The sanitizer step of CI (run by .ci/run after ci/test.sh): the unit and app tests built with
# AddressSanitizer and UndefinedBehaviorSanitizer (the `asan` preset), any report failing the
# test that printed it.
# Left out, to keep .ci/run within its 35 min: the app runs at 1 rank (the code of their 2-rank
# twins on one rank: 570 of the 750 s all took under the sanitizers) and the FLUSI regressions
# (label regression: the same insect, free-flight and penalization code as the app tests, at
# FLUSI's sizes, 130 s more) and the kill test (SIGKILLs at timed moments: what it proves is the
# restart logic, which the other app tests exercise under the sanitizers) and the unwritable-
# folder test (1405-step runs, about 40 s under the sanitizers; the folder claim it tests runs at
# the start of every app test here), the render test (ParaView's time, not ours) and the bad-input
# corpus (the parameter reader it exercises is fuzzed under these sanitizers by ci/fuzz.sh) and
# the campaign tests app_campaign and app_campaign_slurm (22 runs of the solver, 157 s under the
# sanitizers; by hand, 2026-12-15, app_campaign passed here with zero reports; the campaign's
# file reading, planning and statistics run here in test_campaign and app_campaign_stats). The
# coverage build runs them all. Measured in a fresh clone, 2026-12-17: ci/test.sh 1040 s, this step
# 524 s (build 324, tests 195, threaded unit tests 5), ci/fuzz.sh 213 s: .ci/run 1778 s. The build
# is at -O1 (the asan preset): at -O2 it took 475 s and the tests 225 s, the step 705 s, and
# .ci/run 2085 s in CI, 15 s short of its 35 min.
# Leak checking is off: every MPI program reports ~117 kB "leaked" at exit by Open MPI's plugins,
# FFTW's planner and the sanitizer runtimes themselves, mostly without usable stacks (unloaded
# modules), so they cannot be told apart from ours by suppressions. Out-of-bounds accesses,
# use-after-free, double frees and undefined behaviour are all on and fatal.
# ThreadSanitizer is ci/tsan.sh, run by hand (its own clang build would take .ci/run past 35 min).
# Prints the time of its build and test stages at the end.
source "$(dirname "$0")/sanitizer_common.sh"
build=build/asan
# Warnings are errors in the coverage build already; under the sanitizers GCC 12 warns falsely
# inside <regex> (maybe-uninitialized), so they stay warnings here.
cmake --preset asan -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
# Only what the tests below run: the unit-test programs and wingbeat (not the verification
# programs, the FLUSI regression programs or the benchmarks, which no sanitized test runs).
unit_tests=$(sed -n 's/^wingbeat_add_gtest(NAME \([a-z_0-9]*\) .*/\1/p' tests/CMakeLists.txt)
cmake --build "$build" -j "$jobs" --target wingbeat $unit_tests
built=$SECONDS
# halt_on_error/-fno-sanitize-recover: a report ends the process with an error, so the test fails.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# FLUSI's suite (label flusi_suite) is .ci/run's own step in an optimized build; its command
# line, judges and file conventions are in the app tests run here (app_flusi_command_line_np2).
ctest --test-dir "$build" -LE 'slow|verification|regression|flusi_suite' -E '^app_.*_np1$|^app_kill_|^app_unwritable_|^app_render$|^app_bad_inputs$|^app_campaign$|^app_campaign_slurm$' -j "$jobs" --output-on-failure --timeout 1200
tested=$SECONDS
# The threaded paths (OpenMP spectral loops, point loops, reductions) under the sanitizers: the
# unit tests of the layers that have them, 2 threads, 1 rank (ctest pins OMP_NUM_THREADS=1).
for t in "${threaded_tests[@]}"; do
  OMP_NUM_THREADS=2 "$build/tests/$t" --gtest_brief=1 > "$build/$t.omp2.log" 2>&1 ||
    { cat "$build/$t.omp2.log"; echo "sanitize: $t failed with OMP_NUM_THREADS=2"; exit 1; }
  echo "sanitize: $t passed with OMP_NUM_THREADS=2"
done
threaded=$SECONDS
echo "== sanitize stage times (s): build $((built - start)), tests $((tested - built)), threaded $((threaded - tested)), total $((SECONDS - start)) =="
