#!/usr/bin/env bash
# `wingbeat case`: the demo's tunnel (R/16) at R/32, R/48 and R/192 is the hand-made case of that
# grid (bumblebee_tethered_coarse, _medium, _paper.ini) in every key the rules set: nx ny nz, C_eta
# (2.5e-4 (1152/nx)^2), the sponge's points (and Tmax with --beats 3); so are the named cases
# (bumblebee-free at R/32, bumblebee-four at R/192); --turbulent adds the inlet; the written file is a valid case (wingbeat check); case and check print the
# memory per rank and the time step, and warn about a bee too coarse to mean anything (R/4); an
# existing file is kept without --force; a box that holds no whole number of points (2 pi) is
# refused with exit 2.
# Usage: case_test.sh WINGBEAT CASES_DIR
set -euo pipefail
exe=$1 cases=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$exe" case "$cases/bumblebee_tethered_demo.ini" --resolution 32 > case.log || { cat case.log; fail "wingbeat case"; }
[ -f bumblebee_tethered_demo_r32.ini ] || fail "no bumblebee_tethered_demo_r32.ini"
value() { grep -E "^$2 *=" "$1" | head -1 | sed -E 's/^[^=]*= *([^;]*);.*/\1/'; }
same_values() {  # same_values MADE.ini HAND_MADE.ini KEY...: each KEY equal to 1e-12
  local made=$1 hand=$2 key a b
  shift 2
  for key in "$@"; do
    a=$(value "$made" "$key") b=$(value "$hand" "$key")
    /usr/bin/python3 -c "import sys; sys.exit(0 if abs(float('$a') - float('$b')) <= 1e-12 * abs(float('$b')) else 1)" ||
      fail "$made: $key = $a, the hand-made $hand has $b"
  done
}
same_values bumblebee_tethered_demo_r32.ini "$cases/bumblebee_tethered_coarse.ini" nx ny nz eps sponge_thickness
"$exe" check bumblebee_tethered_demo_r32.ini > check.log 2>&1 || { cat check.log; fail "the written case does not check"; }
# The other hand-made grids: R/48 (_medium) and the paper's R/192 (_paper), with their 3 beats.
for pair in "48 medium" "192 paper"; do
  set -- $pair
  "$exe" case "$cases/bumblebee_tethered_demo.ini" --resolution "$1" --beats 3 > "r$1.log" || { cat "r$1.log"; fail "R/$1"; }
  same_values "bumblebee_tethered_demo_r$1.ini" "$cases/bumblebee_tethered_$2.ini" nx ny nz eps sponge_thickness Tmax
done
# Named cases: the free bee at R/32 is bumblebee_free_coarse.ini, the four-bee tunnel at R/192 the
# hand-made paper grid; --turbulent adds the paper's inlet (0.25 R: 8 columns at R/32).
"$exe" case bumblebee-tunnel --free --dx R/32 > free.log || { cat free.log; fail "bumblebee-tunnel --free"; }
"$exe" case bumblebee-tunnel --insects 4 --dx R/192 --beats 3 > four.log || { cat four.log; fail "--insects 4"; }
same_values bumblebee_free_demo_r32.ini "$cases/bumblebee_free_coarse.ini" nx ny nz eps sponge_thickness Tmax
same_values bumblebee_four_tethered_coarse_r192.ini "$cases/bumblebee_four_tethered_paper.ini" nx ny nz eps sponge_thickness Tmax
"$exe" case bumblebee-tunnel --dx R/32 --turbulent "$PWD/ux_turb.h5" --out turbulent.ini > turbulent.log || { cat turbulent.log; fail "--turbulent"; }
[ "$(value turbulent.ini inlet_thickness)" = 8 ] && [ "$(value turbulent.ini file_uz)" = "$PWD/uz_turb.h5" ] &&
  [ "$(value turbulent.ini use_turbulent_inlet)" = yes ] || { cat turbulent.ini; fail "--turbulent: the inlet keys"; }
code=0
"$exe" case bumblebee-tunel --dx R/32 > named.log 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "did you mean 'bumblebee-tunnel'" named.log || { cat named.log; fail "a misspelt name: exit $code"; }
# The memory per rank (the largest slab: 128 z planes at 1 rank, 64 at 2) and the time step are printed.
grep -q "^; memory: .* MB per rank at 1 rank(s) (the largest slab: 128 z planes" case.log &&
  grep -q "^; memory: .* MB per rank at 2 rank(s) (the largest slab: 64 z planes" case.log &&
  grep -q "^; time step: dt = .* steps per unit time" case.log || { cat case.log; fail "no estimate from case"; }
! grep -q "^warning" case.log || { cat case.log; fail "R/32 warned as too coarse"; }
# A bee at R/4 (wing 1 R thick) runs, but says what its numbers are worth; check at 3 ranks: 6 planes.
"$exe" case "$cases/bumblebee_tethered_demo.ini" --resolution 4 --out r4.ini > r4.log 2>&1 || { cat r4.log; fail "R/4"; }
"$exe" check r4.ini --ranks 3 > r4_check.log 2>&1 || { cat r4_check.log; fail "check R/4"; }
for log in r4.log r4_check.log; do
  grep -q "warning: insect 1: its wing is 1 R thick" $log && grep -q "warning: dx = R/4 is coarser than" $log ||
    { cat $log; fail "no warning for the R/4 bee in $log"; }
done
grep -q "MB per rank at 3 rank(s) (the largest slab: 6 z planes" r4_check.log || { cat r4_check.log; fail "check --ranks 3"; }
code=0
"$exe" case "$cases/bumblebee_tethered_demo.ini" --resolution 32 > again.log 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "exists (--force replaces it)" again.log || { cat again.log; fail "an existing file: exit $code"; }
code=0
"$exe" case "$cases/taylor_green_64.ini" --resolution 16 --out tg.ini > tg.log 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "does not hold an even number of points" tg.log && [ ! -f tg.ini ] ||
  { cat tg.log; fail "a 2 pi box at R/16: exit $code"; }
echo "case: R/16 -> R/32 equals the hand-made R/32 case (nx ny nz eps sponge_thickness); refusals exit 2"
