#!/usr/bin/env bash
# Restart tests of `wingbeat run` (issue: checkpoint/restart), at RANKS ranks:
#  1. 20 steps in one go  ==  10 steps + restart + 10 steps, bit for bit (û, history, .t files);
#  2. a run killed by SIGKILL while writing its 2nd checkpoint restarts from the other file
#     (--restart auto) and still ends bit for bit equal to the uninterrupted run;
#  3. 1. with the tethered bumblebee, forces.t and forces_partN.t included;
#  4. 1. with the bumblebee in free flight (the body's state and AB2 history in the checkpoint);
#  5. 4. with two free bees in one tunnel (each insect's state under its own name).
#  6. a second run in a finished run's folder is exit 2 without --force, its outputs untouched.
# Usage: restart_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$@"; }
with_nt() { sed "s/^nt=20;/nt=$1;/; s/^it_checkpoint=0;/it_checkpoint=${2:-0};/" "$here/restart_case.ini"; }

mkdir -p "$work/full" "$work/split" "$work/killed"
cp "$here/restart_case.ini" "$work/full/case.ini"
(cd "$work/full" && run case.ini > log)

(cd "$work/split" && with_nt 10 > case.ini && run case.ini > log1 &&
 cp "$here/restart_case.ini" case.ini && run case.ini --restart auto > log2)
grep -q "restarting from runtime_backup0.h5 at step 10" "$work/split/log2"

# Checkpoints every 5 steps; the 2nd write (step 10) dies half-way: runtime_backup0 (step 5) stays.
set +e
(cd "$work/killed" && with_nt 20 5 > case.ini && WINGBEAT_TEST_KILL_IN_CHECKPOINT=2 run case.ini > log1 2>&1)
killed=$?
set -e
[ "$killed" -ne 0 ] || { echo "FAIL: the run with the kill hook did not die"; exit 1; }
ls "$work/killed"/runtime_backup1.h5.tmp >/dev/null
(cd "$work/killed" && run case.ini --restart auto > log2)
grep -q "restarting from runtime_backup0.h5 at step 5" "$work/killed/log2"

# The final checkpoint of each continued run is its last write: compare with the full run's.
final() { ls -t "$1"/runtime_backup?.h5 | head -n 1; }
"$python" "$here/compare_runs.py" "$(final "$work/full")" "$(final "$work/split")" "$work/full" "$work/split"
"$python" "$here/compare_runs.py" "$(final "$work/full")" "$(final "$work/killed")" "$work/full" "$work/killed"

# 3. The same with the tethered bumblebee (moving mask, unsteady corrections, intelligent dt):
#    forces.t and forces_partN.t must continue identically too.
bee_case=$here/restart_insect_case.ini
bee() { sed "s/^nt=20;/nt=$1;/" "$bee_case"; }
split_and_compare() {  # full and split runs of $bee_case in $work/$1_full and $work/$1_split
  local full=$work/$1_full split=$work/$1_split
  mkdir -p "$full" "$split"
  for d in "$full" "$split"; do cp "$here/../../app/cases/bumblebee_kinematics.ini" "$d/"; done
  (cd "$full" && bee 20 > case.ini && run case.ini > log)
  (cd "$split" && bee 10 > case.ini && run case.ini > log1 && bee 20 > case.ini && run case.ini --restart auto > log2)
  "$python" "$here/compare_runs.py" "$(final "$full")" "$(final "$split")" "$full" "$split"
}
split_and_compare bee
# 4. Free flight: the body moves, so its state must continue exactly as well.
bee_case=$here/restart_free_case.ini
split_and_compare free
grep -q "free flight" "$work/free_full/log"
"$python" - "$work/free_full/rigidsolidsolver.t" <<'PY'  # the body must have moved for 4. to mean anything
import sys
import numpy as np
s = np.loadtxt(sys.argv[1], comments="%")
moved = np.abs(s[-1, 1:] - s[0, 1:]).max()
print(f"free body: largest change of STATE over the run {moved:.3e}")
sys.exit(0 if moved > 1e-8 else 1)
PY
# 5. Two free bees, 5 R apart in a box 10 R wide, the second one launched upwards.
sed -e 's/^ny=32;/ny=80;/' -e 's/^yl=4.0;/yl=10.0;/' -e 's/^x0=2.0 2.0 2.0;/x0=2.0 2.5 2.0;/' \
    "$here/restart_free_case.ini" > "$work/two_free_case.ini"
printf '[Insects2]\nx0=2.0 7.5 2.0;\nv0=0.0 0.0 0.5;\n' >> "$work/two_free_case.ini"
bee_case=$work/two_free_case.ini
split_and_compare two_free
for k in 1 2; do [ -s "$work/two_free_full/body_insect$k.t" ] || { echo "FAIL: no body_insect$k.t"; exit 1; }; done
"$python" - "$work/two_free_full" <<'PY'  # both bodies moved, differently, and both states were checkpointed
import sys
import h5py
import numpy as np
run = sys.argv[1]
s = [np.loadtxt(f"{run}/rigidsolidsolver_insect{k}.t", comments="%") for k in (1, 2)]
moved = [np.abs(x[-1, 1:] - x[0, 1:]).max() for x in s]
print(f"two free bodies: largest change of STATE {moved[0]:.3e}, {moved[1]:.3e}")
with h5py.File(f"{run}/runtime_backup0.h5") as f:
    layers = sorted(f["layers"].attrs.keys())
print("checkpoint layers:", layers)
sys.exit(0 if min(moved) > 1e-8 and {"free_flight", "free_flight_insect2"} <= set(layers) else 1)
PY
# 6. A second run in a run's folder does not replace its outputs unasked: exit 2 naming the way on.
before=$(md5sum "$work/full/forces.t" 2>/dev/null || md5sum "$work/full/energy.t")
code=0
(cd "$work/full" && run case.ini > again.log 2>&1) || code=$?
[ "$code" -eq 2 ] && grep -q "params_used.ini: this folder holds an earlier run's outputs" "$work/full/again.log" &&
  grep -q -- "--force replaces its outputs" "$work/full/again.log" &&
  [ "$(md5sum "$work/full/forces.t" 2>/dev/null || md5sum "$work/full/energy.t")" = "$before" ] ||
  { cat "$work/full/again.log"; echo "FAIL: a second run in the folder (exit $code)"; exit 1; }
(cd "$work/full" && run case.ini --force > forced.log 2>&1) && grep -q "note: replacing the outputs of an earlier run" "$work/full/forced.log" ||
  { cat "$work/full/forced.log"; echo "FAIL: --force"; exit 1; }
echo "restart test at $ranks ranks: 6 passed, 0 failed"
