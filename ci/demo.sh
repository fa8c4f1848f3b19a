#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the default case and plots it.
# Default case: the tethered bumblebee in laminar inflow (app/cases/bumblebee_tethered_demo.ini,
# 96 x 64 x 64 in the 6R x 4R x 4R tunnel, one wing beat) on 2 MPI ranks.
# Outputs: runs/bumblebee_tethered_demo/ (forces.t, forces.png, mask, vorticity and velocity series) and,
# where ParaView is installed (bash ci/setup.sh render), bee_vortices.png: the bee and its
# vortices at t = 0.8 (without ParaView the demo says how to get that picture).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

bash ci/setup.sh
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc)" --target wingbeat

case_file=app/cases/bumblebee_tethered_demo.ini
out=runs/bumblebee_tethered_demo
rm -rf "$out" && mkdir -p "$out"
mpi=(mpirun -np 2 --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
(cd "$out" && OMP_NUM_THREADS=1 "${mpi[@]}" "$root/build/release/app/wingbeat" run "$root/$case_file" | tee run.log)

/usr/bin/python3 app/scripts/plot_forces.py "$out" "$out/forces.png"
# The picture: the mask and |omega| at 5 sigma, oblique view (ParaView, headless).
picture=(bash app/scripts/render_flow.sh "$out/bee_vortices.png" --mask "$out/mask_000800.h5"
         --iso "$out/vorabs_000800.h5" --sigma 5 --camera oblique --size 900x600)
set +e
"${picture[@]}"
rendered=$?
set -e
echo
if [ "$rendered" -ne 0 ]; then
  echo "no picture of the flow: ParaView is missing or cannot start here. To get it:"
  echo "  bash ci/setup.sh render && ${picture[*]}"
fi
echo "outputs in $out/:"
echo "  forces.png                     lift, thrust, side force and aerodynamic power over the wing beat"
[ "$rendered" -eq 0 ] && echo "  bee_vortices.png               the bee and its vortices (|omega| at 5 sigma) at t = 0.8"
echo "  forces.t forces_part1..3.t     loads of the whole insect, body, left and right wing (FLUSI columns)"
echo "  kinematics.t                   wing angles, angular velocities and accelerations"
echo "  fields.xmf                     open in ParaView (XDMF Reader): mask, |vorticity| and velocity every 0.1 beat"
echo "  ekin.t energy.t dt.t divu.t    fluid time series"
echo "  runtime_backup*.h5                restart with: wingbeat run $case_file --restart auto"
echo "  run.log                        progress and timers"
echo "(the Taylor-Green vortex of the spectral core runs with: wingbeat run app/cases/taylor_green_64.ini)"
echo "next: docs/guide/tethered_bee.md (these steps by hand, the plots, the fields) and the other guides in docs/guide/"
