#!/usr/bin/env bash
# Free fall in the running solver, at RANKS ranks: the coin of free_fall_case.ini with the
# fluid's loads off must follow x0 + v0 t + g t²/2 (x wrapped into [0, 2)), to round-off plus
# AB2's known start error: the Euler first step of length dt0 misses g dt0²/2 in z, which the
# exact-for-linear-velocity AB2 steps that follow carry along unchanged; the velocity is exact,
# and the attitude (no moment, Ω = 0) stays the initial quaternion. Every row of
# rigidsolidsolver.t (one per step, FLUSI's labels; 9 printed digits, so to 1e-8 relative) and the final STATE
# in the checkpoint (layers/free_flight, double precision, to 1e-13).
# Usage: free_fall_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$here/free_fall_case.ini" > log 2>&1) ||
  { cat "$work/log"; exit 1; }
grep -q "fluid loads OFF" "$work/log"
"$python" - "$work/rigidsolidsolver.t" "$work/runtime_backup0.h5" <<'PY'
import sys
import h5py
import numpy as np
s = np.loadtxt(sys.argv[1], comments="%", ndmin=2)
with h5py.File(sys.argv[2]) as f:
    layer = f["layers"].attrs["free_flight"]  # STATE(13), its AB2 history(13), time, step, last dt
final, t_final = layer[:13], layer[26]
x0, v0, g, L = np.array([1.9, 1.0, 1.2]), np.array([0.5, -0.1, 0.3]), np.array([0.0, 0.0, -1.0]), 2.0
dt0 = s[1, 0] - s[0, 0]


def exact(t):  # positions (wrapped), velocities, with the Euler start's missing g dt0²/2
    t = np.atleast_1d(t)
    x = x0 + np.outer(t, v0) + 0.5 * np.outer(t * t, g) - np.outer(t > 0, 0.5 * g * dt0 * dt0)
    return np.mod(x, L), v0 + np.outer(t, g)


def errors(t, state):
    x, v = exact(t)
    return {"position": np.abs(state[:, 0:3] - x).max(), "velocity": np.abs(state[:, 3:6] - v).max(),
            "quaternion": np.abs(state[:, 6:10] - s[0, 7:11]).max(), "omega": np.abs(state[:, 10:13]).max()}


# FLUSI's labels: the row labelled t_n holds STATE(t_n+1), the next row's label (the last: t_final).
state_time = np.append(s[1:, 0], t_final)
rows, last = errors(state_time, s[:, 1:14]), errors(t_final, final[None, :])
for k in rows:
    print(f"free fall {k:10s} max error: rows (9 digits) {rows[k]:.3e}, final STATE (double) {last[k]:.3e}")
wrapped, steps = bool((s[:, 1] < 0.5).any()), len(s)
print(f"{steps} steps to t = {t_final:.3f}, first dt {dt0:.3e} (Euler start offset {0.5 * dt0 * dt0:.3e}), "
      f"wrapped across x = 2: {wrapped}")
# The final quaternion is judged against row 0's 9 printed digits; Ω = 0 exactly keeps it unchanged.
ok = (wrapped and steps > 20 and all(e <= 1e-8 for e in rows.values()) and last["quaternion"] <= 1e-8 and
      all(last[k] <= 1e-13 for k in ("position", "velocity", "omega")))
sys.exit(0 if ok else 1)
PY
