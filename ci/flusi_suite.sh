#!/usr/bin/env bash
# FLUSI's own test suite (CTest label flusi_suite), run by .ci/run after ci/test.sh: FLUSI's 22
# scripts of ../shared/data/flusi_suite unchanged, each as FLUSI's unittest.sh runs it (2 ranks),
# with the optimized build of ci/test.sh's verification stage (only the wingbeat program is
# compiled on top). Prints the suite's table (expectation, verdict, happy and sad checks, time
# per test) and its time; writes build/ci-verification/flusi_suite.json. Without ../shared every
# test skips, saying so. What each test must show, and why: docs/flusi.md.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash ci/setup.sh
ver=build/ci-verification
shared=${WINGBEAT_SHARED_DIR:-$(pwd)/../shared}
cmake --preset release -B "$ver" -DWINGBEAT_WERROR=ON -DWINGBEAT_BUILD_BENCHMARKS=OFF \
  -DWINGBEAT_SHARED_DIR="$shared" > /dev/null
cmake --build "$ver" -j "$(nproc)" --target wingbeat
built=$SECONDS
rm -rf "$ver/flusi_suite"  # per-test results of an earlier run must not enter this summary
status=0
ctest --test-dir "$ver" -L flusi_suite -j "$(nproc)" --output-on-failure --timeout 900 || status=$?
/usr/bin/python3 tests/flusi_suite/summarize.py "$ver/flusi_suite" "$ver/flusi_suite.json" || true
echo "flusi_suite: build $((built - start)) s, tests $((SECONDS - built)) s"
exit "$status"
