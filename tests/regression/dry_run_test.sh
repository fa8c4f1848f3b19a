#!/usr/bin/env bash
# `wingbeat run --dry-run` on FLUSI's own insects_mask_BB_tethered parameter file (read in place
# from ../shared, unchanged), at RANKS ranks: the fields it writes, reduced to FLUSI's key values,
# against FLUSI's .ref files at t = 0, and kinematics.t against FLUSI's at every time, with
# FLUSI's 1e-4 rules. (At t > 0 FLUSI's tethered redraw loses the body points wings covered
# before, which Wingbeat does not: test_flusi_mask checks both drawings.) Exit 77: data absent.
# Usage: dry_run_test.sh WINGBEAT RANKS MPIEXEC PYTHON SHARED_DIR
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 shared=$5
case_dir="$shared/data/bumblebee/flusi_tests/insects_mask_BB_tethered"
[ -d "$case_dir" ] || { echo "no $case_dir: shared data absent, test skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$case_dir/insect_test.ini" --dry-run > log 2>&1) ||
  { cat "$work/log"; exit 1; }
"$python" - "$work" "$case_dir" <<'PY'
import sys
import h5py
import numpy as np
run, ref_dir = sys.argv[1], sys.argv[2]
fails = checked = 0
worst = 0.0
for name in ["mask", "usx", "usy", "usz"]:
    with h5py.File(f"{run}/{name}_000000.h5") as f:
        d = f[name][...].astype(np.float64)  # (nz, ny, nx)
        L = f[name].attrs["domain_size"]
    nz, ny, nx = d.shape
    z, y, x = np.meshgrid(np.arange(nz) * L[2] / nz, np.arange(ny) * L[1] / ny, np.arange(nx) * L[0] / nx, indexing="ij")
    mine = [d.max(), d.min(), d.mean(), (d * d).mean(), ((x + y + z) * d).mean()]
    ref = np.loadtxt(f"{ref_dir}/{name}_000000.ref")[1:]
    for m, r in zip(mine, ref):
        err = abs(m - r) if abs(r) < 1e-7 else abs(m - r) / abs(r)
        worst = max(worst, err)
        checked += 1
        if err >= 1e-4:
            fails += 1
            print(f"FAIL {name}: {m} vs {r}")
mine = np.loadtxt(f"{run}/kinematics.t", comments="%", ndmin=2)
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
