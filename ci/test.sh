#!/usr/bin/env bash
# The test command: installs what is missing, then runs every CTest except label `slow`:
#   coverage  unit, app and regression tests in a gcov build (warnings as errors), line coverage of lib/
#             (ParaView for the render test and Slurm for the campaign's are installed meanwhile:
#             bash ci/setup.sh render slurm)
#   noshared  the tests that read ../shared (label `shared`), with the folder pointed at a missing
#             path: each must skip, as in a clone that has no ../shared beside it
#   verify    the verification studies (label `verification`) in an optimized build: instrumented,
#             they ran 2-6x slower and measured nothing more
# and prints the time of each stage at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
shared=${WINGBEAT_SHARED_DIR:-$root/../shared}
jobs=$(nproc)

stage_names=()
stage_seconds=()
stage_start=$SECONDS
end_stage() {  # records the time since the last call under the name $1
  stage_names+=("$1")
  stage_seconds+=($((SECONDS - stage_start)))
  stage_start=$SECONDS
}
print_stage_times() {
  echo "== stage times (s) =="
  local i
  for i in "${!stage_names[@]}"; do printf '  %-22s %5d\n' "${stage_names[$i]}" "${stage_seconds[$i]}"; done
  printf '  %-22s %5d\n' total "$SECONDS"
}
trap print_stage_times EXIT

bash ci/setup.sh
# ParaView and Xvfb for the render test (app_render), Slurm and munge for the campaign's Slurm
# test (app_campaign_slurm), installed while the coverage build runs (the install is mostly
# unpacking, the build is compiling); waited for before the tests.
mkdir -p build
bash ci/setup.sh render slurm > build/setup_render.log 2>&1 &
render_setup=$!
end_stage setup

# --- coverage: unit, app, regression -------------------------------------------------------------
# The preset compiles without -g (22-26 % faster per file; this build took 267 s with it and 208 s
# without, in two fresh clones of 2026-12-17). gcov then
# counts only the lines that hold code (lib/ 4700 lines instead of 5209 with -g, whose debug
# records also mark declarations and braces); the share covered was 97.0 % either way.
cov=build/coverage
cmake --preset coverage -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
cmake --build "$cov" -j "$jobs"
end_stage coverage-build
if wait "$render_setup"; then
  tail -n 1 build/setup_render.log
else  # without it the render test skips, saying so; everything else still runs
  cat build/setup_render.log
  echo "setup: ParaView or Slurm could not be installed: app_render or app_campaign_slurm will skip"
fi
end_stage render-setup
find "$cov" -name '*.gcda' -delete  # old counters would mix into this run's coverage
# FLUSI's suite (label flusi_suite) is .ci/run's next step, in an optimized build (ci/flusi_suite.sh).
ctest --test-dir "$cov" -LE 'slow|verification|flusi_suite' -j "$jobs" --output-on-failure --timeout 1200
end_stage coverage-tests

# --- noshared: the same binaries, the shared folder missing --------------------------------------
# Only the configure-time path changes (the tests read it from their environment), so nothing is
# rebuilt; the path is restored afterwards, whatever happens.
missing=$root/build/no-such-shared-folder
restore_shared() { cmake "$cov" -DWINGBEAT_SHARED_DIR="$shared" >/dev/null; }
cmake "$cov" -DWINGBEAT_SHARED_DIR="$missing" >/dev/null
trap 'restore_shared; print_stage_times' EXIT
log=$cov/noshared.log
ctest --test-dir "$cov" -L shared -j "$jobs" --output-on-failure | tee "$log"
total=$(ctest --test-dir "$cov" -N -L shared | sed -n 's/^Total Tests: //p')
skipped=$(grep -c '(Skipped)' "$log" || true)
if [ "$total" -lt 1 ] || [ "$skipped" -ne "$total" ]; then
  echo "noshared: $skipped of $total tests labelled 'shared' skipped without the shared folder; all must" >&2
  exit 1
fi
echo "noshared: all $total tests that read the shared folder skipped without it"
restore_shared
trap print_stage_times EXIT
end_stage noshared

echo "== line coverage of lib/ (full table: $cov/coverage.txt) =="
gcovr --root . --filter 'lib/' --print-summary -o "$cov/coverage.txt" "$cov"
end_stage coverage-report

# --- verify: the verification studies, optimized ------------------------------------------------
ver=build/ci-verification
cmake --preset release -B "$ver" -DWINGBEAT_WERROR=ON -DWINGBEAT_BUILD_BENCHMARKS=OFF \
  -DWINGBEAT_SHARED_DIR="$shared" >/dev/null
cmake --build "$ver" -j "$jobs" --target taylor_green poiseuille thin_wing rigid_body hit wingbeat_json_check
end_stage verify-build
ctest --test-dir "$ver" -L verification -LE slow -j "$jobs" --output-on-failure --timeout 1200
end_stage verify-tests
