#!/usr/bin/env bash
# Several insects in one tunnel, at RANKS ranks: the four-bee case (app/cases/
# bumblebee_four_tethered_coarse.ini) coarsened to dx = R/12 in a 6 x 9 x 8 box, the bees at
# y = 4.5 -+ 25/12 and z = 2, 6, to t = 0.4. The box's mirror plane y = 4.5 maps bee 1 onto
# bee 2 (and 3 onto 4) with left and right wings exchanged, and each bee's neighbours are 4.17 R
# away on one side and 4.83 R on the other, so a bee's own symmetry does not make the check
# trivial: its side force is not zero. Checked, from the .t files (9 significant digits):
#  - mirror-image bees have mirror-image loads: (Fx, -Fy, Fz, -Mx, My, -Mz, powers), per insect
#    and per part (left wing of one = right wing of the other);
#  - bees 4 R apart in z (half the periodic box) have equal loads;
#  - forces.t is the sum of the four forces_insectK.t;
#  - every insect has its own files, and bee 1's side force is well above round-off.
# Then the case itself (bees 4 R apart, y, z = 2 and 6 in 8 R x 8 R) at dx = R/12 against one
# bee in the 4 R x 4 R tunnel, both without dealiasing: the four bees are then the single bee's
# periodic images on the same discrete modes, and each bee's loads must equal the single bee's
# to round-off. (With FLUSI's 2/3 cutoff, (2/3)(n/2 - 1) per axis, the two grids keep slightly
# different corner modes and the loads differ by up to 0.7 % at t = 0.4.)
# Usage: four_bees_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root/app/cases/bumblebee_kinematics.ini" "$work/"
# The four-bee case at dx = R/12 (72 x 96 x 96), to t = 0.4, every step's loads.
sed -e 's/^nx=192;/nx=72;/' -e 's/^ny=256;/ny=96;/' -e 's/^nz=256;/nz=96;/' \
    -e 's/^eps=9.0e-3;/eps=6.4e-2;/' -e 's/^sponge_thickness=24;/sponge_thickness=9;/' -e 's/^Tmax=3.0;/Tmax=0.4;/' \
    -e 's/^iSaveMagVorticity=1;/iSaveMagVorticity=0;/' -e 's/^iSaveMask=1;/iSaveMask=0;/' -e 's/^itdrag=5;/itdrag=1;/' \
    -e 's/^\[Saving\]/[Saving]\niDoBackup=0;/' "$root/app/cases/bumblebee_four_tethered_coarse.ini" > "$work/four.ini"
[ "$(grep -c '^x0=2.0 [26].0 [26].0;' "$work/four.ini")" = 4 ] || { echo "the case file's bee positions changed"; exit 1; }
# Mirror: the box widened to 9 R and the bees moved to y = 4.5 -+ 25/12.
sed -e 's/^ny=96;/ny=108;/' -e 's/^yl=8.0;/yl=9.0;/' \
    -e 's/^x0=2.0 2.0 \(.*\);/x0=2.0 2.4166666666666667 \1;/' -e 's/^x0=2.0 6.0 \(.*\);/x0=2.0 6.583333333333333 \1;/' \
    "$work/four.ini" > "$work/case.ini"
# Translates: the case and the single bee of its 4 R x 4 R cell, without dealiasing.
sed -e 's/^\[Saving\]/[Dealiasing]\niDealias=0;\n\n[Saving]/' "$work/four.ini" > "$work/images.ini"
sed -e 's/^ny=96;/ny=48;/' -e 's/^nz=96;/nz=48;/' -e 's/^yl=8.0;/yl=4.0;/' -e 's/^zl=8.0;/zl=4.0;/' \
    -e '/^\[Insects[234]\]/,/^x0=/d' "$work/images.ini" > "$work/single.ini"
for name in case images single; do
  mkdir "$work/$name"
  cp "$root/app/cases/bumblebee_kinematics.ini" "$work/$name/"
  (cd "$work/$name" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run ../$name.ini > log 2>&1) || { cat "$work/$name/log"; exit 1; }
done
"$python" - "$work/case" "$work/images" "$work/single" <<'PY'
import os, sys
import numpy as np
run, images, single = sys.argv[1:4]
load = lambda name, folder=run: np.loadtxt(os.path.join(folder, name), comments="%")
for k in range(1, 5):
    for f in [f"forces_insect{k}.t", f"kinematics_insect{k}.t"] + [f"forces_insect{k}_part{p}.t" for p in (1, 2, 3)]:
        if not os.path.exists(os.path.join(run, f)):
            sys.exit(f"missing {f}")
if os.path.exists(os.path.join(run, "forces_part1.t")) or os.path.exists(os.path.join(run, "kinematics.t")):
    sys.exit("several insects write per-insect files, not the single insect's names")
F = [load(f"forces_insect{k}.t") for k in range(1, 5)]
total = load("forces.t")
# Columns: time, F(3), F_unst(3), M(3), M_unst(3), aero power, inertial power. The y mirror
# flips Fy and the moments about x and z.
mirror = np.array([1, 1, -1, 1, 1, -1, 1, -1, 1, -1, -1, 1, -1, 1, 1])
groups = [list(range(1, 7)), list(range(7, 13)), [13], [14]]

def error(a, b):  # max difference, relative to the largest value of its group (forces, moments, powers)
    e = 0.0
    for g in groups:
        scale = max(abs(a[:, g]).max(), abs(b[:, g]).max())
        if scale > 0:
            e = max(e, abs(a[:, g] - b[:, g]).max() / scale)
    return e

swap = {1: 1, 2: 3, 3: 2}  # body, left wing, right wing -> the mirror image's
measured = {
    "mirror 1-2": error(F[0] * mirror, F[1]), "mirror 3-4": error(F[2] * mirror, F[3]),
    "translate 1-3": error(F[0], F[2]), "translate 2-4": error(F[1], F[3]),
    "sum of insects": error(total, sum(F)),
}
for p in (1, 2, 3):
    measured[f"mirror part {p}"] = error(load(f"forces_insect1_part{p}.t") * mirror, load(f"forces_insect2_part{swap[p]}.t"))
one = load("forces.t", single)
for k in range(1, 5):
    measured[f"image {k} = single"] = error(load(f"forces_insect{k}.t", images), one)
side = abs(F[0][:, 2]).max() / abs(F[0][:, 1:4]).max()
for k, v in measured.items():
    print(f"{k:18s} {v:.3e}")
print(f"bee 1: max|Fy|/max|F| = {side:.3e} over {len(total)} rows to t = {total[-1, 0]:.2f}")
# The .t files print 9 significant digits: agreement is judged at 2e-8 of each group's largest value.
ok = len(total) > 50 and len(one) > 50 and side > 1e-6 and all(v <= 2e-8 for v in measured.values())
sys.exit(0 if ok else 1)
PY
