#!/usr/bin/env bash
# `wingbeat case`: the demo's tunnel (R/16) at R/32 is the hand-made R/32 case
# (bumblebee_tethered_coarse.ini) in every key the rules set: nx ny nz, C_eta (2.5e-4 (1152/nx)^2),
# the sponge's points; the written file is a valid case (wingbeat check); an existing file is kept
# without --force; a box that holds no whole number of points (2 pi) is refused with exit 2.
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
for key in nx ny nz eps sponge_thickness; do
  a=$(value bumblebee_tethered_demo_r32.ini "$key") b=$(value "$cases/bumblebee_tethered_coarse.ini" "$key")
  /usr/bin/python3 -c "import sys; sys.exit(0 if abs(float('$a') - float('$b')) <= 1e-12 * abs(float('$b')) else 1)" ||
    fail "$key = $a, the hand-made R/32 case has $b"
done
"$exe" check bumblebee_tethered_demo_r32.ini > check.log 2>&1 || { cat check.log; fail "the written case does not check"; }
code=0
"$exe" case "$cases/bumblebee_tethered_demo.ini" --resolution 32 > again.log 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "exists (--force replaces it)" again.log || { cat again.log; fail "an existing file: exit $code"; }
code=0
"$exe" case "$cases/taylor_green_64.ini" --resolution 16 --out tg.ini > tg.log 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "does not hold an even number of points" tg.log && [ ! -f tg.ini ] ||
  { cat tg.log; fail "a 2 pi box at R/16: exit $code"; }
echo "case: R/16 -> R/32 equals the hand-made R/32 case (nx ny nz eps sponge_thickness); refusals exit 2"
