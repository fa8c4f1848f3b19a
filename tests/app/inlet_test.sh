#!/usr/bin/env bash
# The turbulent inlet end to end, at RANKS ranks (issue: turbulence):
#  1. the chain: a Rogallo HIT field (16^3) -> `post upsample` to 32^3 (the same spacing in x as in y, FLUSI's rule) -> ux_turb.h5 ...;
#  2. the tunnel (tests/app/inlet_tunnel_case.ini): the saved u_s in the layer is u_inf + u'(x - U t),
#     U t the inlet's clock, recomputed here from the field files with FLUSI's interpolation; the
#     fluid velocity there follows it to the penalization error, which falls as C_eta^(1/2) or faster
#     (C_eta = 1e-2 and 2.5e-3; the paper's order at a penalized face is 1/2);
#  3. 50 steps + restart + 50 steps == 100 steps bit for bit (the clock is in the checkpoint);
#  4. bad field files (NaN, another ny, components of different nx, a 2-D dataset): exit 2, the
#     file and what was expected named, nothing written.
# Usage: inlet_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" "$@"; }

mkdir -p "$work/hit" "$work/full" "$work/split" "$work/fine"
(cd "$work/hit" && mpi run "$here/inlet_hit_case.ini" > log)
(cd "$work/full" && mpi post upsample ../hit/ux_000000.h5 ux_turb.h5 --n 32 32 32 > up.log)
grep -q "relative change" "$work/full/up.log"
for d in split fine; do cp "$work/full"/u?_turb.h5 "$work/$d/"; done
case_ini=$here/inlet_tunnel_case.ini
(cd "$work/full" && mpi run "$case_ini" > log)
grep -q "turbulent inlet: 8 columns" "$work/full/log"
sed 's/^eps=1e-2;/eps=2.5e-3;/; s/^dt_fixed=2.5e-3;/dt_fixed=1.25e-3;/; s/^nt=100;/nt=200;/' "$case_ini" > "$work/fine/case.ini"
(cd "$work/fine" && mpi run case.ini > log)

"$python" - "$work/full" "$work/fine" <<'PY'
import sys
import h5py
import numpy as np

def load(path):
    with h5py.File(path, "r") as f:
        name = list(f.keys())[0]
        return f[name][...].transpose(2, 1, 0), dict(f[name].attrs)  # to (x, y, z)

full, fine = sys.argv[1:3]
turb = [load(f"{full}/u{c}_turb.h5")[0] * 0.2 for c in "xyz"]  # rescale = 0.2
nxt, ny, nz = turb[0].shape
u_inf, n_in, nx, L = 1.0, 8, 64, 8.0
dx, yl = L / nx, 4.0
xl_t = yl * nxt / ny  # FLUSI: the spacing of y
dxt = xl_t / nxt
errors = []
for run in (full, fine):
    u = [load(f"{run}/u{c}_000250.h5")[0] for c in "xyz"]
    us = [load(f"{run}/us{c}_000250.h5") for c in "xyz"]
    t = us[0][1]["time"][0]
    mask = load(f"{run}/mask_000250.h5")[0]
    assert np.all(mask[:n_in] == 1.0) and np.all(mask[n_in:] == 0.0), "the layer is the first 8 columns"
    worst = 0.0
    for ix in range(n_in):
        xt = (ix * dx - u_inf * t) % xl_t  # FLUSI's turbulent_inlet, written out again here
        i1 = int(np.floor(xt / dxt))
        c2 = (xt - i1 * dxt) / dxt
        i1 %= nxt
        i2 = (i1 + 1) % nxt
        for c in range(3):
            want = (1 - c2) * turb[c][i1] + c2 * turb[c][i2] + (u_inf if c == 0 else 0.0)
            worst = max(worst, np.abs(us[c][0][ix] - want).max())
    print(f"{run}: t = {t:.4f}, max |u_s - (u_inf + u'(x - U t))| in the layer = {worst:.2e}")
    assert worst < 1e-12, worst
    # The fluid in the layer follows u_s to the penalization error: rms over the layer.
    err = np.sqrt(np.mean(sum((u[c][:n_in] - us[c][0][:n_in]) ** 2 for c in range(3))))
    scale = np.sqrt(np.mean(sum(turb[c] ** 2 for c in range(3))))
    errors.append(err / scale)
    print(f"  rms |u - u_s| in the layer = {err:.3e} = {err / scale:.3e} of rms |u'|")
order = np.log(errors[0] / errors[1]) / np.log(4.0)
print(f"penalization error, C_eta = 1e-2 -> 2.5e-3: order {order:.3f} (volume penalization: 1/2 at the layer's faces)")
assert errors[0] < 0.1, errors
assert 0.4 < order < 1.2, order
PY

# 3. Restart: 50 steps, then 50 more from the checkpoint.
sed "s/^nt=100;/nt=50;/" "$case_ini" > "$work/split/case.ini"
(cd "$work/split" && mpi run case.ini > log1 && cp "$case_ini" case.ini && mpi run case.ini --restart auto > log2)
grep -q "restarting from runtime_backup.\.h5 at step 50" "$work/split/log2"
final() { ls -t "$1"/runtime_backup?.h5 | head -n 1; }
"$python" "$here/compare_runs.py" "$(final "$work/full")" "$(final "$work/split")" "$work/full" "$work/split"
"$python" - "$(final "$work/full")" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    shift, t = f["layers"].attrs["turbulent_inlet"]
print(f"inlet clock in the checkpoint: shift {shift:.6f} at t = {t:.6f}")
assert abs(shift - 1.0 * t) < 1e-12 and t > 0.24
PY

# 4. Bad field files: each an InputError (exit 2) naming the file, with nothing written.
"$python" - "$work/full" "$work" <<'PY'
import sys
import h5py
import numpy as np
src, work = sys.argv[1:3]
with h5py.File(f"{src}/ux_turb.h5", "r") as f:
    good = f["ux"][...]
def write(name, data, dataset="ux"):
    with h5py.File(f"{work}/{name}", "w") as f:
        f[dataset] = data
nan = good.copy()
nan[5, 3, 7] = np.nan  # (iz, iy, ix) = (5, 3, 7)
write("nan.h5", nan)
write("other_ny.h5", good[:, :16, :])
write("other_nx.h5", good[:, :, :24], "uy")
write("flat.h5", good[0])
PY
bad() {  # name, key=file lines, expected message fragment
  local name=$1 keys=$2 expect=$3 dir=$work/bad_$1
  mkdir -p "$dir/out"
  { cat "$case_ini"; printf '%b' "$keys"; } | sed "s|@W@|$work|g" > "$dir/case.ini"
  set +e
  (cd "$dir/out" && mpi run ../case.ini > ../log 2>&1)
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "FAIL $name: exit $code, expected 2"; cat "$dir/log"; exit 1; }
  grep -qF -- "$expect" "$dir/log" || { echo "FAIL $name: message lacks '$expect'"; cat "$dir/log"; exit 1; }
  [ -z "$(ls -A "$dir/out")" ] || { echo "FAIL $name: files written: $(ls "$dir/out")"; exit 1; }
  echo "bad inlet file $name: exit 2, '$expect'"
}
all_good="[TurbulentInlet]\nfile_ux=$work/full/ux_turb.h5;\nfile_uy=$work/full/uy_turb.h5;\nfile_uz=$work/full/uz_turb.h5;\n"
bad nan "${all_good/full\/ux_turb.h5/nan.h5}" "nan.h5: dataset 'ux' holds a value that is not finite (NaN or inf) at ix iy iz = 7 3 5"
bad other_ny "${all_good/full\/ux_turb.h5/other_ny.h5}" "other_ny.h5: the frozen field has ny nz = 16 32 but the run has 32 32"
bad other_nx "${all_good/full\/uy_turb.h5/other_nx.h5}" "other_nx.h5: nx = 24 differs from"
bad flat "${all_good/full\/ux_turb.h5/flat.h5}" "flat.h5: dataset 'ux' has 2 dimensions"
bad missing "" "ux_turb.h5: missing, unreadable or not an HDF5 file"
echo "inlet test passed at $ranks rank(s)"
