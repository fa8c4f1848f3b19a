#!/usr/bin/env bash
# Wingbeat against FLUSI on this machine, side by side in one script, on the same FLUSI
# parameter files (each code reads them unchanged):
#   tg128, tg256  periodic Taylor–Green (FLUSI's taylor_green_2d), 128³ and 256³, dt fixed
#   bee128        FLUSI's own bee test geometry (insects_flow_BB_tethered_AB2 from ../shared) at 128³
#   tunnel        the tethered bee in the 6 x 4 x 4 tunnel, 192 x 128 x 128, with its outlet
#                 vorticity sponge (app/cases/bumblebee_tethered_coarse.ini)
# The cost per step is (wall(nt = B) − wall(nt = A)) / (B − A), so start-up and planning cancel
# (an untimed run first fills Wingbeat's wisdom, so both timed runs read it); each pair is run
# REPEAT times and the median is printed, with every sample in parentheses. Peak resident memory per rank comes
# from /usr/bin/time around each rank. Wingbeat runs as 2 ranks x 1 thread and 1 rank x 2 threads.
#
# Usage: bash benchmarks/bench_vs_flusi.sh [FLUSI_EXECUTABLE] [SHARED_DIR]
#   environment: REPEAT (default 2), CASES (default "tg128 tg256 bee128 tunnel")
# The project cannot ship FLUSI: without an executable the script says so and prints
# Wingbeat's numbers alone. (benchmarks/RESULTS.md says how FLUSI was built for its numbers.)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
flusi=${1:-${FLUSI:-}}
shared=${2:-$root/../shared}
repeat=${REPEAT:-2}
cases=${CASES:-tg128 tg256 bee128 tunnel}
if [ -n "$flusi" ] && [ ! -x "$flusi" ]; then
  echo "bench_vs_flusi: '$flusi' is not an executable (give the path of FLUSI's 'flusi' binary)" >&2
  exit 2
fi
[ -z "$flusi" ] && echo "== no FLUSI executable given: Wingbeat's numbers alone (usage: $0 PATH/TO/flusi)"
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc --all)" --target wingbeat >/dev/null
wingbeat=$root/build/release/app/wingbeat
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ulimit -s unlimited 2>/dev/null || ulimit -s 1048576 2>/dev/null || true  # FLUSI's large automatic arrays
export WINGBEAT_WISDOM_DIR=$work/wisdom  # the same (fresh) wisdom for every run of this script

taylor_green() {  # n -> FLUSI parameter file on stdout
  cat <<EOF
[Resolution]
nx=$1;
ny=$1;
nz=$1;
[Geometry]
xl=6.283185307179586;
yl=6.283185307179586;
zl=6.283185307179586;
[Time]
nt=NT;
Tmax=1000;
iTimeMethodFluid=AB2;
dt_fixed=1.0e-3;
CFL=0.5;
[ReynoldsNumber]
nu=1.0e-2;
[InitialCondition]
inicond=taylor_green_2d;
[Dealiasing]
iDealias=1;
[Penalization]
iPenalization=0;
[Saving]
tsave=1000;
tintegral=1000;
iDoBackup=0;
iSaveVelocity=0;
iSaveVorticity=0;
truntime=1000;
[FFT]
planner=measure;
EOF
}

make_case() {  # name -> folder $work/name with case.ini containing NT; prints the step counts "A B"
  local d=$work/$1
  mkdir -p "$d"
  case $1 in
    tg128) taylor_green 128 > "$d/case.ini"; echo "4 14" ;;
    tg256) taylor_green 256 > "$d/case.ini"; echo "2 6" ;;
    bee128)
      local f=$shared/data/bumblebee/flusi_tests/insects_flow_BB_tethered_AB2
      [ -d "$f" ] || { echo "skip: no $f"; return; }
      cp "$f/kinematics.ini" "$d/"
      sed -e 's/^nx=64;/nx=128;/; s/^ny=64;/ny=128;/; s/^nz=64;/nz=128;/' -e 's/^Tmax=0.25;/Tmax=10;/' \
          -e 's/^\[Time\]/[Time]\nnt=NT;/' -e 's/^iDoBackup=1;/iDoBackup=0;/' -e 's/^tsave=0.25;/tsave=100;/' \
          "$f/insect_test.ini" > "$d/case.ini"
      echo "4 24" ;;
    tunnel)
      cp app/cases/bumblebee_kinematics.ini "$d/"
      sed -e 's/^\[Time\]/[Time]\nnt=NT;/' -e 's/^tsave=0.25;/tsave=100;/' -e 's/^truntime=1.0;/iDoBackup=0;/' \
          app/cases/bumblebee_tethered_coarse.ini > "$d/case.ini"
      echo "4 24" ;;
    *) echo "bench_vs_flusi: unknown case '$1' (allowed: tg128 tg256 bee128 tunnel)" >&2; exit 2 ;;
  esac
}

wall_of() {  # folder nt ranks threads command... -> seconds on stdout; peak RSS per rank (MB) in $d/rss
  local d=$1 nt=$2 ranks=$3 threads=$4
  shift 4
  local run=$d/run_$nt
  rm -rf "$run" && mkdir -p "$run"
  cp "$d"/*.ini "$run/" && sed -i "s/^nt=NT;/nt=$nt;/" "$run/case.ini"
  local t0 t1
  t0=$(date +%s.%N)
  (cd "$run" && "${mpi[@]}" -np "$ranks" --bind-to none -x OMP_NUM_THREADS="$threads" -x WINGBEAT_WISDOM_DIR \
      sh -c 'exec /usr/bin/time -f "rss_kb %M" -o "rss_$OMPI_COMM_WORLD_RANK" "$@"' sh "$@" case.ini > log 2>&1) ||
    { echo "run failed in $run:" >&2; tail -20 "$run/log" >&2; exit 1; }
  t1=$(date +%s.%N)
  cat "$run"/rss_* 2>/dev/null | awk '$1 == "rss_kb" && $2 > m { m = $2 } END { printf "%.0f", m / 1024 }' > "$d/rss"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}

per_step() {  # folder A B ranks threads command... -> "ms_per_step peak_rss_mb" (median over repeats)
  local d=$1 a=$2 b=$3 ranks=$4 threads=$5
  shift 5
  local samples=() rss=0
  # One untimed run first: it leaves Wingbeat's FFTW wisdom for the timed ones, whose start-up
  # then costs the same at both step counts and cancels in the difference.
  wall_of "$d" "$a" "$ranks" "$threads" "$@" > /dev/null
  for ((k = 0; k < repeat; k++)); do
    local wa wb
    wa=$(wall_of "$d" "$a" "$ranks" "$threads" "$@")
    wb=$(wall_of "$d" "$b" "$ranks" "$threads" "$@")
    rss=$(cat "$d/rss")
    samples+=("$(awk -v x="$wa" -v y="$wb" -v n=$((b - a)) 'BEGIN { printf "%.1f", 1e3 * (y - x) / n }')")
  done
  local median
  median=$(printf '%s\n' "${samples[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
  echo "$median $rss ${samples[*]}"
}

echo "== $(nproc --all) cores:$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-); $(date -u +%F); median of $repeat"
echo "| case | FLUSI 2 ranks ms/step | Wingbeat 2 ranks x 1 thread | Wingbeat 1 rank x 2 threads | best ratio FLUSI/Wingbeat | peak RSS per rank MB (FLUSI / Wingbeat 2x1) |"
echo "|---|---|---|---|---|---|"
for name in $cases; do
  counts=$(make_case "$name")
  if [[ $counts == skip:* ]]; then
    echo "| $name | ${counts} | | | | |"
    continue
  fi
  read -r a b <<< "$counts"
  d=$work/$name
  read -r w2 rss_w2 s_w2 <<< "$(per_step "$d" "$a" "$b" 2 1 "$wingbeat" run)"
  read -r w1 _ s_w1 <<< "$(per_step "$d" "$a" "$b" 1 2 "$wingbeat" run)"
  best=$(awk -v x="$w2" -v y="$w1" 'BEGIN { print (x < y) ? x : y }')
  if [ -n "$flusi" ]; then
    read -r f2 rss_f2 s_f2 <<< "$(per_step "$d" "$a" "$b" 2 1 "$flusi")"
    ratio=$(awk -v f="$f2" -v w="$best" 'BEGIN { printf "%.2f", f / w }')
    echo "| $name | $f2 ($s_f2) | $w2 ($s_w2) | $w1 ($s_w1) | $ratio | $rss_f2 / $rss_w2 |"
  else
    echo "| $name | (no FLUSI) | $w2 ($s_w2) | $w1 ($s_w1) | | – / $rss_w2 |"
  fi
done
