#!/usr/bin/env bash
# A small sphere with a sponge and a fixed mean flow, at RANKS ranks: the outputs of the
# penalization (forces.t and forces_part1.t with FLUSI's 13 columns of a solid that is not an insect, u_residual.t,
# mask_volume.t, mask / us / p fields) exist and hold what they must; and the same run with
# [FFT] prune = 0 (every line transformed) writes byte-identical forces and fields.
# Usage: penalization_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/sphere_case.ini" "$work/case.ini"
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log)
grep -q "penalization -chi/C_eta" "$work/log" && grep -q "vorticity sponge outlet_x" "$work/log" &&
  grep -q "mean flow x fixed" "$work/log" || { echo "FAIL: term list"; cat "$work/log"; exit 1; }
grep -q "FFT: pruned 2/3-rule transforms" "$work/log" || { echo "FAIL: pruned transforms not used"; exit 1; }
mkdir "$work/unpruned"
sed 's/^planner=estimate;/planner=estimate;\nprune=0;/' "$here/sphere_case.ini" > "$work/unpruned/case.ini"
(cd "$work/unpruned" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log)
grep -q "FFT: unpruned" "$work/unpruned/log" || { echo "FAIL: prune = 0 not applied"; exit 1; }
for f in forces.t u_residual.t; do
  cmp "$work/$f" "$work/unpruned/$f" || { echo "FAIL: $f differs between pruned and unpruned transforms"; exit 1; }
done
"$python" - "$work" <<'PY'
import sys, math
import h5py
import numpy as np
run = sys.argv[1]
fails = 0
def expect(ok, what):
    global fails
    if not ok:
        fails += 1
        print("FAIL:", what)
forces = np.loadtxt(f"{run}/forces.t", comments="%", ndmin=2)
part1 = np.loadtxt(f"{run}/forces_part1.t", comments="%", ndmin=2)
expect(forces.shape[1] == 13, f"forces.t has {forces.shape[1]} columns (FLUSI: 13 without an insect)")
expect(forces.shape[0] == 10, f"forces.t has {forces.shape[0]} rows (one per step)")
expect(np.array_equal(forces, part1), "one solid colour: forces.t = forces_part1.t")
# At t = 0 the fluid moves at u = 1 through a sphere at rest: F_x = V u / C_eta, the smoothed volume.
vol = np.loadtxt(f"{run}/mask_volume.t", comments="%", ndmin=2)
expect(abs(forces[0, 1] - vol[0, 1] / 1e-2) < 1e-9 * forces[0, 1], f"F_x(0) {forces[0,1]} = V/C_eta {vol[0,1] / 1e-2}")
# The smoothed sphere's volume: ∫ step(r, R, h) 4πr² dr with R = 0.3, h = 1.5 dx = 0.1875.
R, h = 0.3, 1.5 * 4.0 / 32
r = np.linspace(0, R + h, 200001)
step = np.where(r <= R - h, 1.0, np.where(r >= R + h, 0.0, 0.5 * (1 + np.cos((r - R + h) * np.pi / (2 * h)))))
exact = np.sum(step * 4 * np.pi * r**2) * (r[1] - r[0])
expect(abs(vol[0, 1] - exact) < 0.02 * exact, f"mask volume {vol[0,1]} vs smoothed sphere {exact}")
expect(np.all(np.abs(forces[:, 2:4]) < 1e-8 * forces[0, 1]), "no side force on a symmetric body")
expect(forces[-1, 1] < forces[0, 1], "drag relaxes from the impulsive start")
res = np.loadtxt(f"{run}/u_residual.t", comments="%", ndmin=2)
expect(res.shape[1] == 7 and res[0, 2] > 0, "u_residual.t: 7 columns, colour 1 present")
with h5py.File(f"{run}/mask_000000.h5") as f:
    m = f["mask"][...]
    expect(m.max() == 1.0 and m.min() == 0.0, "mask in [0, 1]")
    expect(abs(f["mask"].attrs["epsi"][0] - 1e-2) < 1e-15, "epsi attribute = C_eta")
with h5py.File(f"{run}/usx_000000.h5") as f:
    expect(np.all(f["usx"][...] == 0.0), "sphere at rest: u_s = 0")
with h5py.File(f"{run}/p_000000.h5") as f:
    expect(np.all(np.isfinite(f["p"][...])) and np.ptp(f["p"][...]) > 0.1, "pressure field")
import glob, os, re
for name in sorted(n for n in glob.glob(f"{run}/*.h5") if re.fullmatch(r"[a-z]+_\d{6}\.h5", os.path.basename(n))):
    key = os.path.basename(name).split("_")[0]
    with h5py.File(name) as a, h5py.File(f"{run}/unpruned/" + os.path.basename(name)) as b:
        expect(np.array_equal(a[key][...], b[key][...]), f"{os.path.basename(name)}: pruned = unpruned, bit for bit")
print(f"penalization outputs: {'0 failed' if not fails else str(fails) + ' failed'}")
sys.exit(1 if fails else 0)
PY
