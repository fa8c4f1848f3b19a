#!/usr/bin/env bash
# `wingbeat run --dry-run` on FLUSI's own insects_mask_BB_tethered parameter file (read in place
# from ../shared, unchanged), at RANKS ranks: the fields it writes, reduced to FLUSI's key values,
# against FLUSI's .ref files at t = 0, and kinematics.dry-run.t (FLUSI's name for a dry run's
# series) against FLUSI's at every time, with FLUSI's 1e-4 rules. (At t > 0 FLUSI's tethered redraw loses the body points wings covered
# before, which Wingbeat does not: test_flusi_mask checks both drawings.) Then the same with the
# program's own FLUSI checks: `post keyvalues` (whose key files must equal the Python key values
# above to the 9 digits of their es15.8 format, 1e-8), `post compare-keys` against each .ref and `post compare-timeseries` on
# kinematics.dry-run.t must pass. Exit 77: data absent.
# Usage: dry_run_test.sh WINGBEAT RANKS MPIEXEC PYTHON SHARED_DIR
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 shared=$5
case_dir="$shared/data/bumblebee/flusi_tests/insects_mask_BB_tethered"
[ -d "$case_dir" ] || { echo "no $case_dir: shared data absent, test skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$case_dir/insect_test.ini" --dry-run > log 2>&1) ||
  { cat "$work/log"; exit 1; }
"$python" - "$work" "$case_dir" "$(cd "$(dirname "$0")" && pwd)" <<'PY'
import sys
import numpy as np
run, ref_dir = sys.argv[1], sys.argv[2]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[3])
from flusi_keys import key_errors, key_values, reference
fails = checked = 0
worst = 0.0
for name in ["mask", "usx", "usy", "usz"]:
    mine, ref = key_values(f"{run}/{name}_000000.h5", name), reference(f"{ref_dir}/{name}_000000.ref")
    for m, r, err in zip(mine, ref, key_errors(mine, ref)):
        worst = max(worst, err)
        checked += 1
        if err >= 1e-4:
            fails += 1
            print(f"FAIL {name}: {m} vs {r}")
mine = np.loadtxt(f"{run}/kinematics.dry-run.t", comments="%", ndmin=2)
ref = np.loadtxt(f"{ref_dir}/kinematics.t", comments="%", ndmin=2)
if mine.shape != ref.shape:
    fails += 1
    print(f"FAIL kinematics.t shape {mine.shape} vs {ref.shape}")
else:
    diff = np.abs(mine - ref)
    bad = (np.abs(ref) > 1e-4) & (diff > 1e-7) & (diff > 1e-4 * np.abs(ref))
    checked += ref.size
    fails += int(bad.sum())
    for i, j in zip(*np.nonzero(bad)):
        print(f"FAIL kinematics.t row {i} column {j + 1}: {mine[i, j]} vs {ref[i, j]}")
print(f"dry run vs FLUSI: {checked - fails} passed, {fails} failed (max key-value error at t = 0: {worst:.2e})")
sys.exit(1 if fails else 0)
PY
post() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" post "$@"; }
for name in mask usx usy usz; do
  post keyvalues "$work/${name}_000000.h5" > /dev/null
  post compare-keys "$work/${name}_000000.key" "$case_dir/${name}_000000.ref" > "$work/compare_$name.log" ||
    { cat "$work/compare_$name.log"; echo "FAIL: wingbeat post compare-keys $name"; exit 1; }
  echo "post compare-keys $name vs FLUSI: $(tail -n 2 "$work/compare_$name.log" | head -n 1)"
done
post compare-timeseries "$work/kinematics.dry-run.t" "$case_dir/kinematics.dry-run.t" ||
  { echo "FAIL: wingbeat post compare-timeseries kinematics.dry-run.t"; exit 1; }
"$python" - "$work" "$(cd "$(dirname "$0")" && pwd)" <<'PY'
import sys
import numpy as np
sys.dont_write_bytecode = True
sys.path.insert(0, sys.argv[2])
from flusi_keys import key_values
worst = 0.0
for name in ["mask", "usx", "usy", "usz"]:
    mine = np.loadtxt(f"{sys.argv[1]}/{name}_000000.key")[1:]
    python = key_values(f"{sys.argv[1]}/{name}_000000.h5", name)
    worst = max(worst, float(np.max(np.abs(mine - python) / np.maximum(np.abs(python), 1e-300))))
print(f"post keyvalues vs the Python key values: max relative difference {worst:.2e}")
sys.exit(0 if worst < 1e-8 else 1)  # the key file keeps es15.8: 9 digits
PY
