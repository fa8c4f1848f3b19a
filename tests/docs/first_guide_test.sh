#!/usr/bin/env bash
# The first guide (docs/guide/tethered_bee.md, "Step by step") runs as written: its block that
# runs the demo case and its block that averages and plots the loads are taken from the page
# and executed unchanged, in a scratch tree laid out as the repository (app/ linked, the run in
# runs/demo), with the built `wingbeat` first on PATH. Checks what the page promises: one
# complete beat in forces_cycles.t with the bee's lift in mg, and forces.png.
# Usage: first_guide_test.sh WINGBEAT SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
guide=$src/docs/guide/tethered_bee.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The page's code blocks, one file each (block_1.sh, ...), in order.
awk -v dir="$work" '/^```/ { if (inside) { inside = 0 } else { inside = 1; n++ }; next }
  inside { print > (dir "/block_" n ".sh") }' "$guide"
block_with() {  # the block holding the fixed string $1
  local f
  for f in "$work"/block_*.sh; do grep -qF -- "$1" "$f" && { echo "$f"; return; }; done
  fail "$guide: no code block holds '$1' (the page changed: update this test with it)"
}
run_block=$(block_with "wingbeat run ../../app/cases/bumblebee_tethered_demo.ini")
plot_block=$(block_with "wingbeat post cycle-average forces.t")
mkdir -p "$work/tree/build"
ln -s "$src/app" "$work/tree/app"
export PATH=$(dirname "$exe"):$PATH OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Both blocks in one shell, as a reader types them: the first one's `cd runs/demo` holds for the second.
(cd "$work/tree" && bash -euo pipefail -c "$(cat "$run_block" "$plot_block")") > "$work/log" 2>&1 ||
  { cat "$work/log"; fail "the guide's commands failed"; }
demo=$work/tree/runs/demo
[ -s "$demo/forces.png" ] || { cat "$work/log"; fail "no forces.png"; }
beats=$(grep -vc '^%' "$demo/forces_cycles.t")
[ "$beats" -eq 1 ] || { cat "$demo/forces_cycles.t"; fail "forces_cycles.t holds $beats beats, the page promises one"; }
lift=$(awk '!/^%/ { print $20 }' "$demo/forces_cycles.t")
echo "first guide: its run and plot blocks ran as written; beat 1: Fz = $lift mg, forces.png written"
