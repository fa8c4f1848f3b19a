#!/usr/bin/env bash
# A symmetric bee stays symmetric in free flight, at RANKS ranks: the free demo
# (app/cases/bumblebee_free_demo.ini: 96 x 64 x 64, the bee on the box's mirror plane y = 2, laminar
# inflow) to t = 0.3, past the phase (t ≈ 0.1) where the two wings' smoothing layers meet on the
# mirror plane. The side force Fy, the roll and yaw moments Mx, Mz (unsteady corrections
# included), the roll and yaw rates and the lateral position must stay at round-off while the
# bee pitches (the paper: in laminar flow only the pitch component of Ω is nonzero).
# (Before the wings shared tied points, FLUSI's tie rule put |Fy| at 1e-7 here at t = 0.1 and
# at 7 % of |Fz| by t = 1.1: docs/results/free_flight.md.) Usage: free_symmetry_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root/app/cases/bumblebee_kinematics.ini" "$work/"
sed -e 's/^Tmax=8.0;/Tmax=0.3;/' -e 's/^iSaveMagVorticity=1;/iSaveMagVorticity=0;/' -e 's/^iSaveMask=1;/iSaveMask=0;/' \
    -e 's/^\[Saving\]/[Saving]\niDoBackup=0;/' "$root/app/cases/bumblebee_free_demo.ini" > "$work/case.ini"
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log 2>&1) || { cat "$work/log"; exit 1; }
"$python" - "$work" <<'PY'
import sys
import numpy as np
run = sys.argv[1]
f, b = np.loadtxt(f"{run}/forces.t", comments="%"), np.loadtxt(f"{run}/body.t", comments="%")
s = np.loadtxt(f"{run}/rigidsolidsolver.t", comments="%")
F, M = f[:, 1:4] + f[:, 4:7], f[:, 7:10] + f[:, 10:13]
measured = {"Fy/max|F|": abs(F[:, 1]).max() / abs(F).max(), "Mx/max|M|": abs(M[:, 0]).max() / abs(M).max(),
            "Mz/max|M|": abs(M[:, 2]).max() / abs(M).max(),
            "Omega_roll/max|Omega|": abs(b[:, 4]).max() / abs(b[:, 7]).max(),
            "Omega_yaw/max|Omega|": abs(b[:, 6]).max() / abs(b[:, 7]).max(), "|y - 2|": abs(s[:, 2] - 2.0).max()}
pitch = abs(b[:, 5]).max()
for k, v in measured.items():
    print(f"{k:24s} {v:.3e}")
print(f"max |Omega_pitch| {pitch:.1f} deg/s to t = {b[-1, 0]:.2f}")
sys.exit(0 if pitch > 10.0 and all(v <= 1e-10 for v in measured.values()) else 1)
PY
