#!/usr/bin/env bash
# `wingbeat post cycle-average`: on a forces.t of FLUSI's 15 columns with Fz = 2 mg + a sine,
# the beat means are Fz/mg = 1 exactly (the sine averages out over whole beats at these rows),
# the table is written, and bad calls exit 2 with a message naming the problem. `post hit-plan`:
# the parameter file it writes is one `wingbeat check` accepts, and its insect-units row has the
# asked I and Lambda; bad calls of the turbulence commands exit 2.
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
"$exe" post cycle-average forces.t --period 5 --out p5_cycles.t > out2 2>&1; code2=$?
"$exe" post nothing > out3 2>&1; code3=$?
"$exe" post cycle-average forces.t > out4 2>&1; code4=$?  # forces_cycles.t is there
set -e
[ $code1 -eq 2 ] && grep -q "missing.t: cannot be read" out && [ $code2 -eq 2 ] && grep -q "no complete period" out2 &&
  [ $code3 -eq 2 ] && grep -q "unknown post command" out3 && [ $code4 -eq 2 ] &&
  grep -q "forces_cycles.t exists (a run's output or an earlier one's): not replaced; --force" out4 ||
  { cat out out2 out3 out4; echo "FAIL: bad calls"; exit 1; }
"$exe" post cycle-average forces.t --force > /dev/null || { echo "FAIL: --force"; exit 1; }
echo "post cycle-average: 5 passed"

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

"$exe" post hit-plan --I 0.33 --Lambda 0.77 --u-inf 1.246 --nu 5.9204e-4 --n 64 --L 4 --out pre.ini > plan
grep -q "^insect units (Table I)  *0.330  *0.77 " plan || { cat plan; echo "FAIL: hit-plan row"; exit 1; }
"$exe" check pre.ini > check.log || { cat check.log; echo "FAIL: hit-plan wrote a file check refuses"; exit 1; }
grep -q "rescale=0.41118" pre.ini || { cat pre.ini; echo "FAIL: hit-plan's rescale"; exit 1; }
set +e
"$exe" post hit-plan --I 0.33 --Lambda 0.77 > p1 2>&1; c1=$?
"$exe" post upsample nothing_ux.h5 out_ux.h5 --n 8 8 8 > p2 2>&1; c2=$?
"$exe" post turbulence no_u.h5 > p3 2>&1; c3=$?
set -e
[ $c1 -eq 2 ] && grep -q "missing option --u-inf" p1 && [ $c2 -eq 2 ] && grep -q "nothing_ux.h5: missing, unreadable" p2 &&
  [ $c3 -eq 2 ] && grep -q "no_u.h5: missing, unreadable" p3 || { cat p1 p2 p3; echo "FAIL: bad turbulence calls"; exit 1; }
echo "post test passed"
