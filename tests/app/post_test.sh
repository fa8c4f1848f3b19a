#!/usr/bin/env bash
# `wingbeat post cycle-average`: on a forces.t of FLUSI's 15 columns with Fz = 2 mg + a sine,
# the beat means are Fz/mg = 1 exactly (the sine averages out over whole beats at these rows),
# the table is written, and bad calls exit 2 with a message naming the problem.
# Usage: post_test.sh WINGBEAT
set -euo pipefail
exe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
forces_rows() {
  awk 'BEGIN {
    mg = 175e-6 * 9.81 / (1.225 * 0.0132^4 * 152^2); pi = 3.141592653589793
    printf "%% time Fx Fy Fz Fx_unst Fy_unst Fz_unst Mx My Mz Mx_unst My_unst Mz_unst Aero_Power Inert_power\n"
    for (i = 0; i <= 200; i++) { t = i / 100
      printf "%.8e 0 0 %.15e 0 0 0 0 0 0 0 0 0 1 0\n", t, mg + mg * sin(2 * pi * t) }
  }'
}
forces_rows > forces.t
"$exe" post cycle-average forces.t > log
grep -q "2 complete beat" log || { cat log; echo "FAIL: beats"; exit 1; }
awk 'NR > 1 && ($20 < 0.999999 || $20 > 1.000001) { bad = 1 } END { exit bad }' forces_cycles.t ||
  { cat forces_cycles.t; echo "FAIL: Fz/mg is not 1"; exit 1; }
set +e
"$exe" post cycle-average missing.t > out 2>&1; code1=$?
"$exe" post cycle-average forces.t --period 5 > out2 2>&1; code2=$?
"$exe" post nothing > out3 2>&1; code3=$?
set -e
[ $code1 -eq 2 ] && grep -q "missing.t: cannot be read" out && [ $code2 -eq 2 ] && grep -q "no complete period" out2 &&
  [ $code3 -eq 2 ] && grep -q "unknown post command" out3 || { cat out out2 out3; echo "FAIL: bad calls"; exit 1; }
echo "post cycle-average: 4 passed"

# bee-units: the paper's bee as FLUSI's keys (MODEL.md §5.6: 62.11, 8.820 8.515 2.322 at 1.225; 63.20 at 1.204).
"$exe" post bee-units > units
grep -q "^mass=62.1127;" units && grep -q "^gravity=-0.0321668;" units &&
  grep -q "^J_body_yawpitchroll=8.82028 8.51472 2.3222;" units || { cat units; echo "FAIL: bee-units"; exit 1; }
"$exe" post bee-units --rho 1.204 | grep -q "^mass=63.196;" || { echo "FAIL: bee-units --rho 1.204"; exit 1; }
set +e
"$exe" post bee-units --rho 0 > out4 2>&1; code4=$?
set -e
[ $code4 -eq 2 ] && grep -q "must all be > 0" out4 || { cat out4; echo "FAIL: bee-units --rho 0"; exit 1; }
echo "post bee-units: 3 passed"
