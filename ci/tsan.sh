#!/usr/bin/env bash
# ThreadSanitizer on the threaded paths (issue: reliability), run by hand: `bash ci/tsan.sh`
# (about 3 minutes on 2 cores; not in .ci/run, whose 35 minutes its own clang build would
# exceed — CI runs the same threaded unit tests at 2 threads under AddressSanitizer instead).
# A canary race must be reported first; then the unit tests of the six threaded layers and a
# whole 20-step run of the free bee with the sponge at 1 rank x 2 threads and 2 ranks x 2
# threads, any report fatal. Prints its build and run times.
source "$(dirname "$0")/sanitizer_common.sh"

# --- ThreadSanitizer: the same threaded unit tests and the whole app step, 2 threads ------------
# clang with LLVM's OpenMP runtime (libomp), whose Archer tool (OMP_TOOL_LIBRARIES) tells
# ThreadSanitizer about OpenMP's barriers and reductions; GCC's libgomp cannot, and would make
# every parallel loop a false report. FFTW's threads are POSIX threads, which TSan sees itself.
# Open MPI and FFTW are not instrumented: ignore_noninstrumented_modules keeps their internal
# accesses out of the reports, while races between our threads are still found (the canary).
tsan=build/tsan
cmake --preset tsan -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
cmake --build "$tsan" -j "$jobs" --target tsan_canary wingbeat "${threaded_tests[@]}"
tsan_built=$SECONDS
export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
export TSAN_OPTIONS="halt_on_error=1:ignore_noninstrumented_modules=1:second_deadlock_stack=1"
if OMP_NUM_THREADS=2 "$tsan/tests/tsan_canary" > "$tsan/canary.log" 2>&1 ||
   ! grep -q 'WARNING: ThreadSanitizer: data race' "$tsan/canary.log"; then
  cat "$tsan/canary.log"; echo "tsan: ThreadSanitizer missed the canary's race: it does not see the threads"; exit 1
fi
echo "tsan: ThreadSanitizer reports the canary's deliberate race"
for t in "${threaded_tests[@]}"; do
  OMP_NUM_THREADS=2 "$tsan/tests/$t" --gtest_brief=1 > "$tsan/$t.log" 2>&1 ||
    { cat "$tsan/$t.log"; echo "tsan: $t fails under ThreadSanitizer (2 threads)"; exit 1; }
  echo "tsan: $t clean under ThreadSanitizer (2 threads)"
done
# The whole step in place (mask, free flight, sponge, AB2, diagnostics, checkpoint): the free
# bee of the restart test, 1 rank x 2 threads and 2 ranks x 2 threads.
run_dir=$(mktemp -d)
cp tests/app/restart_free_case.ini app/cases/bumblebee_kinematics.ini "$run_dir/"
mpi_env=(OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
for ranks in 1 2; do
  (cd "$run_dir" && rm -f ./*.t ./*.h5 ./params_used.ini &&
   env "${mpi_env[@]}" mpirun -np "$ranks" --oversubscribe -x OMP_NUM_THREADS=2 -x OMP_TOOL_LIBRARIES \
     -x TSAN_OPTIONS "$root/$tsan/app/wingbeat" run restart_free_case.ini > "run_np$ranks.log" 2>&1) ||
    { cat "$run_dir/run_np$ranks.log"; echo "tsan: wingbeat run fails under ThreadSanitizer ($ranks ranks x 2 threads)"; exit 1; }
  if grep -q ThreadSanitizer "$run_dir/run_np$ranks.log"; then
    cat "$run_dir/run_np$ranks.log"; echo "tsan: ThreadSanitizer report in wingbeat run ($ranks ranks)"; exit 1
  fi
  echo "tsan: wingbeat run (free bee, 20 steps) clean under ThreadSanitizer, $ranks rank(s) x 2 threads"
done
rm -rf "$run_dir"
echo "== tsan stage times (s): build $((tsan_built - start)), runs $((SECONDS - tsan_built)), total $((SECONDS - start)) =="
