#!/usr/bin/env bash
# `wingbeat post pressure` against the pressure the run itself saves (iSavePress), at RANKS ranks:
#   - Taylor–Green (32³): from ux files at t = 0 and at the last snapshot, equal to the run's p to
#     round-off, and at t = 0 equal to the closed form p = (cos 2x + cos 2y)(cos 2z + 2)/16 up
#     to its mean (Wingbeat's p = Π − |u|²/2 with Π̂(0) = 0 has mean −E = −1/8);
#   - the tethered bee (48 × 32 × 32, mask drawn at the field's time): equal to the run's p;
#   - the free bee: from a checkpoint written at a snapshot's step, equal to the run's p; from ux
#     files it is refused (exit 2: the body's state is not in them).
# Usage: post_pressure_test.sh WINGBEAT RANKS MPIEXEC PYTHON
source "$(dirname "$0")/ranks_test_setup.sh" "$@"
kinematics=$here/../../app/cases/bumblebee_kinematics.ini
saving='s/^tsave=100;/tsave=0.01;\niSaveVelocity=1;\niSavePress=1;\nfield_precision=double;/'
mkdir "$work/tg" "$work/tethered" "$work/free"
sed -e 's/^nt=20;/nt=8;/' -e 's/^tsave=0.25;/tsave=0.2;\niSavePress=1;/' "$here/restart_case.ini" > "$work/tg/case.ini"
sed -e "$saving" "$here/restart_insect_case.ini" > "$work/tethered/case.ini"
# A fixed dt, so that the checkpoint of step 10 and the snapshot of t = 0.01 are one state.
sed -e "$saving" -e 's/^it_checkpoint=0;/it_checkpoint=10;/' -e 's/^intelligent_dt=yes;/intelligent_dt=no;\ndt_fixed=1e-3;/' \
  "$here/restart_free_case.ini" > "$work/free/case.ini"
cp "$kinematics" "$work/tethered/"
cp "$kinematics" "$work/free/"
for d in tg tethered free; do (cd "$work/$d" && mpi run case.ini > run.log); done
(cd "$work/tg" && mpi post pressure params_used.ini ux_000000.h5 --out post_p_000000.h5 > /dev/null &&
  last=$(ls ux_*.h5 | tail -n 1) && mpi post pressure params_used.ini "$last" --out "post_p_${last#ux_}" > /dev/null)
(cd "$work/tethered" && mpi post pressure params_used.ini ux_000050.h5 --out post_p_000050.h5 > /dev/null)
(cd "$work/free" && mpi post pressure params_used.ini --checkpoint runtime_backup0.h5 --out post_p_000010.h5 > /dev/null)
set +e
(cd "$work/free" && mpi post pressure params_used.ini ux_000010.h5 > refused.log 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "a free-flying insect has a state the field files do not hold" "$work/free/refused.log" ||
  { cat "$work/free/refused.log"; echo "FAIL: pressure of a free bee from ux files (exit $code)"; exit 1; }
"$python" - "$work" <<'PY'
import glob
import os
import sys
import h5py
import numpy as np
work = sys.argv[1]
def read(path):
    with h5py.File(path) as f:
        return f[list(f.keys())[0]][...].astype(np.float64)
results = []
for case in ["tg", "tethered", "free"]:
    for mine in sorted(glob.glob(f"{work}/{case}/post_p_*.h5")):
        run = read(mine.replace("post_p_", "p_"))
        err = np.abs(read(mine) - run).max() / np.abs(run).max()
        results.append(f"{case} {os.path.basename(mine)[7:13]} {err:.1e}")
        assert err < 1e-13, f"{mine}: relative max error {err:.3e} against the run's p"
n = 32
x = np.arange(n) * 2 * np.pi / n
Z, Y, X = np.meshgrid(x, x, x, indexing="ij")
exact = (np.cos(2 * X) + np.cos(2 * Y)) * (np.cos(2 * Z) + 2) / 16
d = read(f"{work}/tg/post_p_000000.h5") - exact
assert abs(d.mean() + 0.125) < 1e-14 and np.abs(d - d.mean()).max() < 1e-14, (d.mean(), np.abs(d - d.mean()).max())
print("post pressure vs the run's p (relative max error): " + ", ".join(results))
print(f"Taylor-Green closed form: max error {np.abs(d - d.mean()).max():.1e} after the mean {d.mean():.6f}")
PY
echo "post pressure test passed at $ranks rank(s)"
