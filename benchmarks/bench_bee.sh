#!/usr/bin/env bash
# Tethered-bumblebee step benchmark, side by side in one script on 2 ranks x 1 thread:
#  (a) FLUSI's own 128^3 bee test geometry: insects_flow_BB_tethered_AB2's parameter file from
#      ../shared (3^3 box, eps 1e-2, body + 2 wings) with nx = ny = nz = 128;
#  (b) the paper tunnel's coarse grid, app/cases/bumblebee_tethered_coarse.ini (192 x 128 x 128);
#  (c) the same bee free in 6 DoF, app/cases/bumblebee_free_coarse.ini: the whole insect (body
#      and wings) redrawn every right-hand side in its moving region, and the rigid body stepped;
#      its ms/step over (b)'s is printed last (the free-flight issue's goal: at most 1.3).
# Each runs NT steps (default 40) of `wingbeat run`; the run's own timer table (warm-up steps
# excluded) gives ms/step and the per-term times: the insect term is the mask drawing (wings
# redrawn into the insect's region each right-hand side), the penalization term is the
# penalty and its force/moment/power integration in the same pass, the sponge its 3 FFTs.
# A term's time is that of the rank that spends longest on it (max total / count): the table's
# mean is rank 0's, and the wings are drawn on the ranks whose slabs they cross (the other
# ranks wait for them in the next transpose).
# Usage: bash benchmarks/bench_bee.sh [NT] [SHARED_DIR]   (builds the release preset first)
set -euo pipefail
cd "$(dirname "$0")/.."
nt=${1:-40}
shared=${2:-$(pwd)/../shared}
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc --all)" --target wingbeat >/dev/null
exe=$(pwd)/build/release/app/wingbeat
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bench() {  # name, folder with case.ini
  (cd "$2" && mpirun -np 2 --oversubscribe "${root[@]}" -x OMP_NUM_THREADS=1 "$exe" run case.ini > log 2>&1) ||
    { tail -20 "$2/log"; exit 1; }
  awk -v name="$1" '
    $1 == "step" && NF == 5 { step = $3 }
    $1 ~ /^step\/terms\// { t[substr($1, 12)] = 1e3 * $5 / $2 }
    $1 == "step/fft" { fft = $3 }
    END {
      shared = t["insect"] + t["penalization"]
      printf "| %s | %.1f | %.1f | %.1f (%.1f %%) | %.1f (%.1f %%) | %.1f (%.1f %%) | %.1f %% |\n", name, step, fft,
             t["insect"], 100 * t["insect"] / step, t["penalization"], 100 * t["penalization"] / step,
             t["vorticity"], 100 * t["vorticity"] / step, 100 * shared / step
    }' "$2/log"
}

echo "== $(nproc --all) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-); $nt steps each, 2 ranks x 1 thread"
echo "| case | ms/step | FFT ms | mask drawing ms | penalization + forces ms | sponge ms | drawing + forces share |"
echo "|---|---|---|---|---|---|---|"
flusi="$shared/data/bumblebee/flusi_tests/insects_flow_BB_tethered_AB2"
if [ -d "$flusi" ]; then
  mkdir "$work/flusi128"
  cp "$flusi/kinematics.ini" "$work/flusi128/"
  sed -e 's/^nx=64;/nx=128;/; s/^ny=64;/ny=128;/; s/^nz=64;/nz=128;/' -e 's/^Tmax=0.25;/Tmax=10;/' \
      -e "s/^\[Time\]/[Time]\nnt=$nt;/" -e 's/^iDoBackup=1;/iDoBackup=0;/' -e 's/^tsave=0.25;/tsave=100;/' \
      "$flusi/insect_test.ini" > "$work/flusi128/case.ini"
  bench "FLUSI bee test geometry, 128³" "$work/flusi128"
else
  echo "| FLUSI bee test geometry | skipped: no $flusi | | | | | |"
fi
mkdir "$work/coarse"
cp app/cases/bumblebee_kinematics.ini "$work/coarse/"
sed -e "s/^\[Time\]/[Time]\nnt=$nt;/" -e 's/^tsave=0.25;/tsave=100;/' -e 's/^truntime=1.0;/iDoBackup=0;/' \
    app/cases/bumblebee_tethered_coarse.ini > "$work/coarse/case.ini"
bench "coarse, 192×128×128" "$work/coarse"
mkdir "$work/free"
cp app/cases/bumblebee_kinematics.ini "$work/free/"
sed -e "s/^\[Time\]/[Time]\nnt=$nt;/" -e 's/^tsave=0.25;/tsave=100;/' -e 's/^truntime=1.0;/iDoBackup=0;/' \
    app/cases/bumblebee_free_coarse.ini > "$work/free/case.ini"
bench "coarse, free flight" "$work/free"
ms() { awk '$1 == "step" && NF == 5 { print $3 }' "$1/log"; }
echo "free flight / tethered, ms per step: $(awk -v f="$(ms "$work/free")" -v t="$(ms "$work/coarse")" 'BEGIN { printf "%.3f", f / t }')"
