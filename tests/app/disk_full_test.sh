#!/usr/bin/env bash
# A full disk (issue: reliability), at RANKS ranks: after its first checkpoint (step 5) the run
# can write no file beyond 4 KiB (the test hook WINGBEAT_TEST_FULL_DISK_AFTER_CHECKPOINT=1 sets
# RLIMIT_FSIZE, which fails writes with EFBIG as a full disk or a quota would). The run must stop
# with exit != 0 and a message naming the file it could not write, leave runtime_backup0.h5 whole,
# and `--restart auto` from it (disk space back) must end bit for bit where an uninterrupted run
# ends. A parameter file in a folder that does not exist, and an output folder where a file
# stands in the way of a checkpoint, are clear errors too.
# Usage: disk_full_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$@"; }
mkdir -p "$work/full" "$work/full_disk"
for d in full full_disk; do sed 's/^it_checkpoint=0;/it_checkpoint=5;/' "$here/restart_case.ini" > "$work/$d/case.ini"; done
(cd "$work/full" && run case.ini > log)
set +e
(cd "$work/full_disk" && WINGBEAT_TEST_FULL_DISK_AFTER_CHECKPOINT=1 run case.ini > log1 2>&1)
code=$?
set -e
[ "$code" -ne 0 ] || { echo "FAIL: the run with a full disk exited 0"; cat "$work/full_disk/log1"; exit 1; }
# The message names the file; the system's reason ("File too large") where MPI-IO leaves it in
# errno (at 2 ranks here, not at 1).
grep -E "^wingbeat: .*(_[0-9]{6}\.h5|\.t'|runtime_backup[01]\.h5)" "$work/full_disk/log1" ||
  { echo "FAIL: no message naming the file"; cat "$work/full_disk/log1"; exit 1; }
"$python" - "$work/full_disk/runtime_backup0.h5" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["complete"][0] == 1 and f.attrs["step"][0] == 5, dict(f.attrs)
print("runtime_backup0.h5 is whole (step 5)")
PY
(cd "$work/full_disk" && run case.ini --restart auto > log2)
grep -q "restarting from runtime_backup0.h5 at step 5" "$work/full_disk/log2"
final() { ls -t "$1"/runtime_backup?.h5 | head -n 1; }
"$python" "$here/compare_runs.py" "$(final "$work/full")" "$(final "$work/full_disk")" "$work/full" "$work/full_disk"

# A checkpoint that cannot be created (a folder stands where its temporary file goes).
mkdir -p "$work/blocked/runtime_backup0.h5.tmp"
cp "$work/full/case.ini" "$work/blocked/"
set +e
(cd "$work/blocked" && run case.ini > log 2>&1)
code=$?
set -e
[ "$code" -ne 0 ] && grep -q "runtime_backup0.h5.tmp" "$work/blocked/log" ||
  { echo "FAIL: a checkpoint that cannot be created (exit $code)"; cat "$work/blocked/log"; exit 1; }
echo "disk full test passed at $ranks rank(s)"
