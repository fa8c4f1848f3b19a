#!/usr/bin/env bash
# Mask regions that overlap, end to end at RANKS ranks (issue 29, item 5): FLUSI's tethered bee
# behind an 8-column turbulent inlet at 96 x 64 x 64 (app/cases/bumblebee_tethered_r16.ini with
# the bee at x0 = 2 R, where Wingbeat used to refuse "mask region 'insect' overlaps region
# 'inlet'"), 3 steps, against the same bee without the inlet:
#  1. x0 = 2 R: the regions' boxes overlap, their chi > 0 points do not (the log says so). The
#     mask and u_s outside the layer are the bee's alone, bit for bit (double-precision fields at
#     t = 0); in the layer chi = 1 and u_s = u_inf + u' (FLUSI's turbulent_inlet at t = 0); the
#     bee's loads at t = 0 (forces.t and forces_part1..3.t, first row) and every row's
#     mask-only columns (the unsteady corrections, the inertial power) are the bee's alone.
#  2. x0 = 1 R: the bee reaches into the layer. FLUSI's rule: the inlet's chi = 1 takes those
#     points (chi, u_s and colour 0, so they leave the bee's loads). Outside the layer the mask
#     is the bee's alone; the bee's force at t = 0 is the lone bee's minus what the lone bee
#     had on the points the inlet took, sum chi (u_inf - u_s) / C_eta dV, from its snapshot.
# The inlet's field is a small smooth one written here (32 x 64 x 64, its spacing the grid's).
# Usage: mask_overlap_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" "$@"; }

"$python" - "$work" <<'PY'
import sys
import h5py
import numpy as np
nx, ny, nz = 32, 64, 64
x, y, z = (np.arange(n) / n * 2 * np.pi for n in (nx, ny, nz))
Z, Y, X = np.meshgrid(z, y, x, indexing="ij")  # FLUSI's files: (z, y, x)
fields = {"ux": np.sin(X + 2 * Y) * np.cos(Z), "uy": np.cos(X - Z) * np.sin(2 * Y), "uz": np.sin(3 * X) * np.cos(Y + Z)}
for name, v in fields.items():
    with h5py.File(f"{sys.argv[1]}/{name}_turb.h5", "w") as f:
        f[name] = v
PY
base=$root/app/cases/bumblebee_tethered_r16.ini
grep -q '^x0=2.25 2.0 2.0;' "$base" || { echo "the case file's bee position changed"; exit 1; }
for x in 2.0 1.0; do
  for inlet in with without; do
    dir=$work/x$x-$inlet
    mkdir "$dir"
    cp "$root/app/cases/bumblebee_kinematics.ini" "$dir/"
    sed -e "s/^x0=2.25 2.0 2.0;/x0=$x 2.0 2.0;/" -e 's/^Tmax=6.0;/Tmax=6.0;\nnt=3;/' \
        -e 's/^iSaveMask=0;/iSaveMask=1;\niSaveSolidVelocity=1;\niDoBackup=0;/' \
        -e 's/^field_precision=single;/field_precision=double;/' "$base" > "$dir/case.ini"
    if [ $inlet = with ]; then
      cp "$work"/u?_turb.h5 "$dir/"
      printf '\n[TurbulentInlet]\nuse_turbulent_inlet=yes;\nrescale=0.41118;\ninlet_thickness=8;\n' >> "$dir/case.ini"
    fi
    (cd "$dir" && mpi run case.ini > log 2>&1) || { echo "FAIL: x0 = $x, $inlet inlet"; cat "$dir/log"; exit 1; }
  done
  grep "mask regions 'inlet' and 'insect' share" "$work/x$x-with/log"
done
grep -q "share [1-9][0-9]* points, 0 with chi > 0 in both" "$work/x2.0-with/log"
grep -q "share [1-9][0-9]* points, [1-9][0-9]* with chi > 0 in both" "$work/x1.0-with/log"

"$python" - "$work" <<'PY'
import sys
import h5py
import numpy as np
work = sys.argv[1]
n_in, u_inf, rescale, c_eta, dv = 8, 1.246, 0.41118, 3.614e-2, (4.0 / 64) ** 3

def load(path):
    with h5py.File(path, "r") as f:
        return f[list(f.keys())[0]][...].transpose(2, 1, 0)  # to (x, y, z)

def rows(path):
    return [line for line in open(path) if not line.startswith("%")]

turb = [rescale * load(f"{work}/u{c}_turb.h5") for c in "xyz"]
for x in ("2.0", "1.0"):
    w, wo = f"{work}/x{x}-with", f"{work}/x{x}-without"
    fields = {q: (load(f"{w}/{q}_000000.h5"), load(f"{wo}/{q}_000000.h5")) for q in ("mask", "usx", "usy", "usz")}
    for q, (a, b) in fields.items():
        assert np.array_equal(a[n_in:], b[n_in:]), f"x0 = {x}: {q} outside the layer is not the bee's alone"
    mask, alone = fields["mask"]
    assert np.all(mask[:n_in] == 1.0), f"x0 = {x}: chi in the layer"
    for c, q in enumerate(("usx", "usy", "usz")):
        want = turb[c][:n_in] + (u_inf if c == 0 else 0.0)  # FLUSI's inlet at t = 0: the field's first columns
        err = np.abs(fields[q][0][:n_in] - want).max()
        assert err < 1e-12, f"x0 = {x}: u_s in the layer off by {err}"
    taken = alone[:n_in] > 0
    print(f"x0 = {x} R: the lone bee has chi > 0 on {taken.sum()} points of the layer (max chi {alone[:n_in].max():.3g}); "
          f"outside the layer mask and u_s equal the lone bee's, in it chi = 1 and u_s = u_inf + u'")
    if x == "2.0":
        assert not taken.any()
        for name in ("forces.t", "forces_part1.t", "forces_part2.t", "forces_part3.t"):
            a, b = rows(f"{w}/{name}"), rows(f"{wo}/{name}")
            assert len(a) == len(b) == 4, (name, len(a))
            assert a[0] == b[0], f"{name} at t = 0: {a[0]} vs {b[0]}"
            for ra, rb in zip(a, b):  # Fx..Fz_unst, Mx..Mz_unst, Inert_power: the mask's alone
                fa, fb = ra.split(), rb.split()
                for col in (4, 5, 6, 10, 11, 12, 14):
                    assert fa[col] == fb[col], f"{name} column {col}: {fa[col]} vs {fb[col]}"
        print("x0 = 2 R: the bee's loads at t = 0 and its mask-only columns on every row equal the lone bee's")
    else:
        assert taken.sum() > 0
        # What the lone bee had on the points the inlet took, at t = 0 (u = u_inf everywhere).
        us_alone = [fields[q][1][:n_in] for q in ("usx", "usy", "usz")]
        lost = [np.sum(alone[:n_in] * ((u_inf if c == 0 else 0.0) - us_alone[c])) / c_eta * dv for c in range(3)]
        fa = [float(v) for v in rows(f"{w}/forces.t")[0].split()[1:4]]
        fb = [float(v) for v in rows(f"{wo}/forces.t")[0].split()[1:4]]
        scale = max(abs(v) for v in fb)
        for c in range(3):
            diff = fb[c] - fa[c]
            print(f"  F{'xyz'[c]}(t = 0): lone bee {fb[c]:.9g}, behind the inlet {fa[c]:.9g}, "
                  f"difference {diff:.9g}, the taken points' {lost[c]:.9g} (apart {abs(diff - lost[c]):.2g})")
            assert abs(diff - lost[c]) <= 2e-8 * scale, (c, diff, lost[c])
        assert abs(lost[0]) > 1e-4 * scale, "the taken points were meant to carry a visible load"
PY
echo "mask overlap test passed at $ranks rank(s)"
