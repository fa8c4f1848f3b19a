#!/usr/bin/env bash
# The test command: installs what is missing, builds with coverage instrumentation, runs every
# CTest except label `slow`, and prints a line-coverage summary of lib/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash ci/setup.sh

preset=coverage
build=build/$preset
cmake --preset "$preset" -DWINGBEAT_SHARED_DIR="$(pwd)/../shared" >/dev/null
cmake --build "$build" -j "$(nproc)"

# Old counters would mix into this run's coverage.
find "$build" -name '*.gcda' -delete

ctest --test-dir "$build" -LE slow -j "$(nproc)" --output-on-failure --timeout 1200

echo "== line coverage of lib/ (full table: $build/coverage.txt) =="
gcovr --root . --filter 'lib/' --print-summary -o "$build/coverage.txt" "$build"
