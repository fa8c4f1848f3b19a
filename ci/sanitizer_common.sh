# Sourced by ci/sanitize.sh and ci/tsan.sh: strict mode, the repository root (root, the working
# folder), the shared data folder, the job count, the start time, the packages, and the unit
# tests of the layers with threaded (OpenMP) loops that both sanitizers run at 2 threads.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)
shared=${WINGBEAT_SHARED_DIR:-$root/../shared}
jobs=$(nproc)
start=$SECONDS
bash ci/setup.sh
threaded_tests=(test_grid_fft test_pruned_transform test_operators test_solver test_penalization test_turbulence test_inflow)
