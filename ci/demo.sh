#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the default case and plots it.
# Default case (until the bumblebee exists): 3-D Taylor–Green vortex, Re = 1600, 64³, t = 0..10,
# on 2 MPI ranks. Outputs: runs/taylor_green_64/ (fields, .t files, energy.png).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

bash ci/setup.sh
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc)" --target wingbeat

case_file=app/cases/taylor_green_64.ini
out=runs/taylor_green_64
rm -rf "$out" && mkdir -p "$out"
mpi=(mpirun -np 2 --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
(cd "$out" && OMP_NUM_THREADS=1 "${mpi[@]}" "$root/build/release/app/wingbeat" run "$root/$case_file" | tee run.log)

/usr/bin/python3 app/scripts/plot_energy.py "$out" "$out/energy.png" "$root/../shared/data/reference/tgv_re1600_512.csv"
echo
echo "outputs in $out/:"
echo "  energy.png                     kinetic energy and dissipation (with the 512³ reference)"
echo "  ekin.t energy.t dt.t divu.t    time series (FLUSI columns)"
echo "  fields.xmf                     open in ParaView (XDMF Reader): u, vorabs at t = 0, 2, ..., 10"
echo "  checkpoint_*.h5                restart with: wingbeat run $case_file --restart auto"
echo "  run.log                        progress and timers"
