#!/usr/bin/env bash
# Bad checkpoints (issue: reliability), at RANKS ranks: `--restart FILE` with a truncated file, a
# text file, another format version, no format version, the `complete` mark missing, another
# grid, a NaN in û, a dataset missing — each exit 2 with the file and what is wrong named, and
# nothing written; `--restart auto` with both checkpoints damaged names each one it passed over.
# Usage: bad_checkpoint_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$@"; }
mkdir -p "$work/good" "$work/bad"
sed 's/^nt=20;/nt=4;/' "$here/restart_case.ini" > "$work/good/case.ini"
(cd "$work/good" && run case.ini > log)
good=$work/good/runtime_backup0.h5
head -c 100000 "$good" > "$work/bad/truncated.h5"
cp "$work/good/case.ini" "$work/bad/text.h5"
"$python" - "$good" "$work/bad" <<'PY'
import shutil
import sys
import h5py
import numpy as np
good, out = sys.argv[1:3]
def damaged(name, change):
    shutil.copy(good, f"{out}/{name}.h5")
    with h5py.File(f"{out}/{name}.h5", "r+") as f:
        change(f)
damaged("version", lambda f: f.attrs.modify("format_version", np.array([99], dtype=np.int32)))
damaged("no_version", lambda f: f.attrs.__delitem__("format_version"))
damaged("incomplete", lambda f: f.attrs.__delitem__("complete"))
damaged("grid", lambda f: f.attrs.modify("nxyz", np.array([64, 32, 32], dtype=np.int32)))
def nan(f):
    d = f["uhat_y"][...]
    d[1, 2, 3, 0] = np.nan
    f["uhat_y"][...] = d
damaged("nan", nan)
damaged("no_history", lambda f: f.__delitem__("nhat_prev_z"))
damaged("no_time", lambda f: f.attrs.__delitem__("time"))
PY
expect() {  # checkpoint name, message fragment
  local dir=$work/bad/run_$1
  mkdir -p "$dir"
  cp "$work/good/case.ini" "$work/bad/case_$1.ini"
  set +e
  (cd "$dir" && run ../case_$1.ini --restart "$work/bad/$1.h5" > ../log_$1 2>&1)
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "FAIL $1: exit $code, expected 2"; cat "$work/bad/log_$1"; exit 1; }
  grep -qF -- "$2" "$work/bad/log_$1" || { echo "FAIL $1: message lacks '$2'"; cat "$work/bad/log_$1"; exit 1; }
  [ -z "$(ls -A "$dir")" ] || { echo "FAIL $1: files written: $(ls "$dir")"; exit 1; }
  echo "bad checkpoint $1: exit 2, '$2'"
}
expect truncated "truncated.h5: cannot open HDF5 file"
expect text "text.h5: missing, unreadable or not an HDF5 checkpoint"
expect version "version.h5: checkpoint format version 99, this Wingbeat reads version 1"
expect no_version "no_version.h5: checkpoint format version missing"
expect incomplete "incomplete.h5: incomplete checkpoint"
expect grid "grid.h5: checkpoint of another grid"
expect nan "nan.h5: dataset 'uhat_y' holds values that are not finite"
expect no_history "no_history.h5: checkpoint has no dataset 'nhat_prev_z'"
expect no_time "no_time.h5: HDF5 error: attribute time (not a checkpoint this Wingbeat can read)"

# --restart auto with both names damaged: exit 2, each one named.
mkdir -p "$work/auto"
cp "$work/good/case.ini" "$work/auto/"
cp "$work/bad/incomplete.h5" "$work/auto/runtime_backup0.h5"
cp "$work/bad/text.h5" "$work/auto/runtime_backup1.h5"
set +e
(cd "$work/auto" && run case.ini --restart auto > log 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "runtime_backup0.h5: not marked complete" "$work/auto/log" &&
  grep -q "runtime_backup1.h5: not a readable HDF5 file" "$work/auto/log" && grep -q "no complete checkpoint" "$work/auto/log" ||
  { echo "FAIL auto: exit $code"; cat "$work/auto/log"; exit 1; }
echo "bad checkpoint test passed at $ranks rank(s)"
