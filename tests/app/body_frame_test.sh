#!/usr/bin/env bash
# `wingbeat post to-body-frame` at RANKS ranks, on masks (dry runs, dx = 1/16): the tethered bee
# of the restart test (yaw 180°, pitch −24.5° at x_c = (2, 2, 2) in the 6 × 4 × 4 tunnel) at
# t = 0.25, resampled into its body frame on a 4 × 4 × 4 box about x_c, against the same bee drawn
# directly upright (angles 0) at the centre of a 4 × 4 × 4 box: the two masks differ by a few
# per cent of the mask's volume (trilinear interpolation of a step smoothed over 1.5 dx), while
# the unrotated tunnel mask cut out about x_c (what a frame that forgot the rotation gives)
# differs by far more; the mask volume is kept. A free bee without a checkpoint is refused.
# Usage: body_frame_test.sh WINGBEAT RANKS MPIEXEC PYTHON
source "$(dirname "$0")/ranks_test_setup.sh" "$@"
mkdir "$work/tunnel" "$work/upright"
for d in tunnel upright; do cp "$here/../../app/cases/bumblebee_kinematics.ini" "$work/$d/"; done
masks='s/^tsave=100;/tsave=0.25;\niSaveMask=1;\nfield_precision=double;/'
sed -e "$masks" -e 's/^Tmax=100;/Tmax=0.25;/' -e 's/^nx=48;/nx=96;/' -e 's/^ny=32;/ny=64;/' -e 's/^nz=32;/nz=64;/' \
  "$here/restart_insect_case.ini" > "$work/tunnel/case.ini"
sed -e "$masks" -e 's/^Tmax=100;/Tmax=0.25;/' -e 's/^nx=48;/nx=64;/' -e 's/^ny=32;/ny=64;/' -e 's/^nz=32;/nz=64;/' \
  -e 's/^xl=6.0;/xl=4.0;/' -e 's/^yawpitchroll_0=180.0 -24.5 0.0;/yawpitchroll_0=0.0 0.0 0.0;/' \
  "$here/restart_insect_case.ini" > "$work/upright/case.ini"
for d in tunnel upright; do (cd "$work/$d" && mpi run case.ini --dry-run > log); done
(cd "$work/tunnel" && mpi post to-body-frame params_used.ini mask_000250.h5 --L 4 4 4 --n 64 64 64 > frame.log)
"$python" - "$work" <<'PY'
import sys
import h5py
import numpy as np
work = sys.argv[1]
def read(path):
    with h5py.File(path) as f:
        return f["mask"][...].astype(np.float64)
body = read(f"{work}/tunnel/mask_body_000250.h5")
upright = read(f"{work}/upright/mask_000250.h5")
tunnel = read(f"{work}/tunnel/mask_000250.h5")
assert body.shape == upright.shape == (64, 64, 64), (body.shape, upright.shape)
# The tunnel's points x = 1/16 i, i = 0..95; the box about x_c = (2, 2, 2) is x in [0, 4).
unrotated = tunnel[:, :, 0:64]
volume = upright.sum()
resampled = np.abs(body - upright).sum() / volume
forgot_rotation = np.abs(unrotated - upright).sum() / volume
kept = body.sum() / volume - 1
print(f"body frame vs upright bee: L1 difference {resampled:.3f} of the mask volume "
      f"(unrotated cut-out: {forgot_rotation:.3f}); volume change {kept:+.4f}")
# The mask's centroid and second moments in the body frame: where the body and wings are.
x = (np.arange(64) / 16.0) - 2.0
Z, Y, X = np.meshgrid(x, x, x, indexing="ij")
def moments(m):
    w = m / m.sum()
    c = np.array([(w * X).sum(), (w * Y).sum(), (w * Z).sum()])
    d = [X - c[0], Y - c[1], Z - c[2]]
    return c, np.array([[(w * a * b).sum() for b in d] for a in d])
(c_body, j_body), (c_up, j_up) = moments(body), moments(upright)
centroid = np.linalg.norm(c_body - c_up)
spread = np.abs(j_body - j_up).max() / np.abs(j_up).max()
print(f"centroid {c_body.round(4)} vs {c_up.round(4)} (distance {centroid:.2e} R); "
      f"second moments differ by {spread:.2e} of the largest")
assert resampled < 0.15, resampled
assert forgot_rotation > 5 * resampled, (forgot_rotation, resampled)
assert abs(kept) < 0.02, kept
assert centroid < 0.01, centroid
assert spread < 0.02, spread
PY
set +e
sed -e 's/^BodyMotion=tethered;/BodyMotion=free_flight;/' -e 's/^intelligent_dt=yes;/intelligent_dt=yes;\niTimeMethodFluid=AB2_rigid_solid;/' \
  "$work/tunnel/case.ini" > "$work/tunnel/free.ini"
(cd "$work/tunnel" && mpi post to-body-frame free.ini mask_000250.h5 > refused.log 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "a free-flying insect has a state the field files do not hold" "$work/tunnel/refused.log" ||
  { cat "$work/tunnel/refused.log"; echo "FAIL: a free bee without a checkpoint (exit $code)"; exit 1; }
echo "body frame test passed at $ranks rank(s)"
