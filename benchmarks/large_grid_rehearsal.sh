#!/usr/bin/env bash
# The largest-grid rehearsal (issue 32): 20 steps of the tethered bee at dx = R/96 (576 x 384 x 384,
# 85 M points, about 10 GB) at 2 ranks x 1 thread and 1 rank x 2 threads, each once without and
# once with its FFTW wisdom, one after another; then a restart from the 2-rank checkpoint (its read
# time) and a field snapshot of ux, uy, uz, |omega| and the mask (its `output` timer). It prints
# each run's planning time, peak memory per rank against `wingbeat check --ranks N`'s estimate, the
# step's timers and the checkpoint timer. Needs about 10 GB of memory and 15 GB of disk, and a
# quiet machine: run it by hand (results: benchmarks/RESULTS.md, docs/results/performance.md).
# Usage: bash benchmarks/large_grid_rehearsal.sh [WORK_DIR]   (default: a fresh temporary folder)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$root/build/release/app/wingbeat
work=${1:-$(mktemp -d)}
mkdir -p "$work"
cmake --build "$root/build/release" -j "$(nproc)" --target wingbeat > /dev/null
mpi=(mpirun)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
cd "$work"
"$exe" case "$root/app/cases/bumblebee_tethered_coarse.ini" --resolution 96 --out r96.ini --force > case.log
# 20 steps, a checkpoint at the last, the fields at t = 0; the kinematics by absolute path.
sed -e 's/^Tmax=3.0;/Tmax=3.0;\nnt=20;/' -e 's/^it_log=100;/it_log=1;\nit_checkpoint=20;\ntsave_first=0;/' \
    -e "s#from_file::.*bumblebee_kinematics.ini#from_file::$root/app/cases/bumblebee_kinematics.ini#" r96.ini > r96_20.ini
summary() {  # summary FOLDER RANKS
  echo "== $1"
  grep -h "planned in\|peak resident\|^step  *[0-9]* *[0-9.]*  *[0-9.]*  *[0-9.]*$\|^step/\|^checkpoint  \|^output \|restarting" "$1/run.log" || true
  "$exe" check r96_20.ini --ranks "$2" 2> /dev/null | grep "^; memory"
}
for layout in np2 np1t2; do
  for wisdom in nowisdom wisdom; do
    d=${layout}_$wisdom
    rm -rf "$d" && mkdir "$d"
    export WINGBEAT_WISDOM_DIR=$work/wisdom_$layout
    [ "$wisdom" = nowisdom ] && rm -rf "$WINGBEAT_WISDOM_DIR"
    mkdir -p "$WINGBEAT_WISDOM_DIR"
    if [ "$layout" = np2 ]; then
      (cd "$d" && "${mpi[@]}" -np 2 --bind-to core -x OMP_NUM_THREADS=1 "$exe" run ../r96_20.ini > run.log 2>&1)
      summary "$d" 2
    else
      (cd "$d" && "${mpi[@]}" -np 1 --bind-to none -x OMP_NUM_THREADS=2 "$exe" run ../r96_20.ini > run.log 2>&1)
      summary "$d" 1
    fi
  done
done
# The restart read (from the 2-rank checkpoint, 4 more steps) and one snapshot (at t = 0.0025 of a fresh run).
export WINGBEAT_WISDOM_DIR=$work/wisdom_np2
sed -e 's/^nt=20;/nt=24;/' -e 's/^it_checkpoint=20;/it_checkpoint=0;/' r96_20.ini > np2_nowisdom/restart.ini
(cd np2_nowisdom && "${mpi[@]}" -np 2 --bind-to core -x OMP_NUM_THREADS=1 "$exe" run restart.ini --restart runtime_backup0.h5 \
   > restart.log 2>&1 && grep "restarting" restart.log)
rm -rf snap && mkdir snap
sed -e 's/^nt=20;/nt=6;/' -e 's/^tsave=0.25;/tsave=0.0025;/' -e 's/^iSaveVelocity=0;/iSaveVelocity=1;/' \
    -e 's/^it_checkpoint=20;/it_checkpoint=0;/' r96_20.ini > snap/snap.ini
(cd snap && "${mpi[@]}" -np 2 --bind-to core -x OMP_NUM_THREADS=1 "$exe" run snap.ini > run.log 2>&1 && grep "^output " run.log)
echo "folders in $work"
