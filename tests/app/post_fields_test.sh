#!/usr/bin/env bash
# The field post commands on a Taylor–Green run (32³, fields in double precision) at RANKS ranks:
#   - vorticity and vorabs of the saved velocity equal the run's own vorx/vory/vorz/vorabs, and
#     at t = 0 the closed form, to round-off; q-criterion equals Q = cos²z (sin²x sin²y − cos²x
#     cos²y) and divergence is zero, to round-off;
#   - stats prints the mean and σ numpy finds; difference and time-average equal numpy's;
#   - spectrum holds the energy 1/8 in the shell of |k| = √3; plot_spectrum.py draws it;
#   - keyvalues equals the Python key values (tests/regression/flusi_keys.py) to the key file's
#     9 digits; compare-keys and compare-timeseries pass on equal files and exit 1 on a value
#     changed by 2e-4;
#   - bad input (a missing file, a field of another grid, an HDF5 file without the one field
#     dataset, a file that is not HDF5, an output that exists without --force) exits 2 naming
#     the file, writing nothing.
# Usage: post_fields_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
bad_log=$(mktemp)  # outside the folder whose listing must not change
trap 'rm -rf "$work" "$bad_log"' EXIT
cd "$work"
post() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" post "$@"; }
sed -e 's/^nt=20;/nt=8;/' -e 's/^tsave=0.25;/tsave=0.2;/' "$here/restart_case.ini" > case.ini
"$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > run.log
last=$(ls ux_*.h5 | tail -n 1)
mkdir post
for ux in ux_000000.h5 "$last"; do
  n=${ux#ux_}
  post vorticity "$ux" --out "post/vorx_$n" > /dev/null
  post vorabs "$ux" --out "post/vorabs_$n" > /dev/null
done
post q-criterion ux_000000.h5 --out post/Q_000000.h5 > /dev/null
post divergence ux_000000.h5 --out post/divu_000000.h5 > /dev/null
post stats post/Q_000000.h5 ux_000000.h5 > stats.log
post difference "$last" ux_000000.h5 post/du.h5 > /dev/null
post time-average ux_000000.h5 "$last" --out post/ux_mean.h5 > /dev/null
post spectrum ux_000000.h5 --out post/spectrum_000000.t > /dev/null
cp ux_000000.h5 post/ux_copy_000000.h5
post keyvalues post/ux_copy_000000.h5 > /dev/null
"$python" - "$last" "$here/../regression" <<'PY'
import sys
import h5py
import numpy as np
sys.dont_write_bytecode = True
sys.path.insert(0, sys.argv[2])
from flusi_keys import key_values
last = sys.argv[1]
def read(path, name=None):
    with h5py.File(path) as f:
        return f[name or list(f.keys())[0]][...].astype(np.float64)
n = 32
x = np.arange(n) * 2 * np.pi / n
Z, Y, X = np.meshgrid(x, x, x, indexing="ij")  # files are (nz, ny, nx)
worst = {}
def check(name, mine, expected, tol):
    err = float(np.max(np.abs(mine - expected)))
    worst[name] = err
    assert err < tol, f"{name}: max error {err:.3e} above {tol}"
for number in ["000000", last[3:9]]:
    for c in "xyz":
        check(f"vor{c} {number} vs the run's", read(f"post/vor{c}_{number}.h5"), read(f"vor{c}_{number}.h5"), 1e-13)
    check(f"vorabs {number} vs the run's", read(f"post/vorabs_{number}.h5"), read(f"vorabs_{number}.h5"), 1e-13)
check("vorz closed form", read("post/vorz_000000.h5"), 2 * np.sin(X) * np.sin(Y) * np.cos(Z), 1e-13)
s, c = np.sin(X) * np.sin(Y), np.cos(X) * np.cos(Y)
q = np.cos(Z) ** 2 * (s * s - c * c)
check("Q closed form", read("post/Q_000000.h5"), q, 1e-13)
check("divergence", read("post/divu_000000.h5"), 0.0, 1e-13)
check("difference", read("post/du.h5"), read(last) - read("ux_000000.h5"), 1e-15)
check("time-average", read("post/ux_mean.h5"), 0.5 * (read(last) + read("ux_000000.h5")), 1e-15)
rows = [line.split() for line in open("stats.log") if line.startswith("post/Q_000000.h5")]
mean, std = float(rows[0][3]), float(rows[0][4])
assert abs(mean - q.mean()) < 1e-12 and abs(std - q.std()) < 1e-6 * q.std(), (mean, std, q.mean(), q.std())
spectrum = np.loadtxt("post/spectrum_000000.t", comments="%", ndmin=2)
dk = spectrum[1, 0] - spectrum[0, 0]
energy = spectrum[:, 1] * dk
assert abs(energy.sum() - 0.125) < 1e-13 and abs(energy[2] - 0.125) < 1e-13, energy[:4]
key = np.loadtxt("post/ux_copy_000000.key")
python = key_values("post/ux_copy_000000.h5", "ux")
rel = np.abs(key[1:] - python) / np.maximum(np.abs(python), 1e-7)
assert rel.max() < 1e-8, (key, python)
print("post fields: " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
print(f"post stats, spectrum and keyvalues as numpy (key values to {rel.max():.1e})")
PY
"$python" "$here/../../app/scripts/plot_spectrum.py" post/spectrum_000000.t post/spectrum.png > /dev/null
[ -s post/spectrum.png ] || { echo "FAIL: plot_spectrum.py wrote no PNG"; exit 1; }

# The comparisons: equal files pass, one value changed by 2e-4 (relative) fails with exit 1.
post compare-keys post/ux_copy_000000.key post/ux_copy_000000.key > /dev/null
awk '{ $5 = sprintf("%.8e", $5 * (1 + 2e-4)); print }' post/ux_copy_000000.key > post/changed.key
post compare-timeseries ekin.t ekin.t > /dev/null
awk 'NR == 3 { $2 = sprintf("%.8e", $2 * (1 + 2e-4)) } { print }' ekin.t > post/changed_ekin.t
set +e
post compare-keys post/changed.key post/ux_copy_000000.key > keys.log; keys=$?
post compare-timeseries post/changed_ekin.t ekin.t > series.log; series=$?
set -e
[ "$keys" -eq 1 ] && grep -q DIFFERENT keys.log || { cat keys.log; echo "FAIL: compare-keys passed a changed key"; exit 1; }
[ "$series" -eq 1 ] && grep -q "DIFFERENT" series.log && grep -q "row 2 " series.log ||
  { cat series.log; echo "FAIL: compare-timeseries passed a changed row"; exit 1; }
echo "compare-keys and compare-timeseries: equal files pass, a 2e-4 change fails"

# Bad input: exit 2, the file named, nothing written.
mkdir bad
sed -e 's/^nx=32;/nx=16;/' -e 's/^ny=32;/ny=16;/' -e 's/^nz=32;/nz=16;/' -e 's/^nt=20;/nt=1;/' "$here/restart_case.ini" > small.ini
mkdir small && (cd small && "$mpiexec" -np 1 "$exe" run ../small.ini > /dev/null)
echo "not hdf5" > bad/not_hdf5.h5
expect_bad() {  # expect_bad WHAT NEEDLE ARGS...
  local what=$1 needle=$2
  shift 2
  local before
  before=$(ls -R | md5sum)
  set +e
  post "$@" > "$bad_log" 2>&1
  local code=$?
  set -e
  [ "$code" -eq 2 ] && grep -qF "$needle" "$bad_log" || { cat "$bad_log"; echo "FAIL $what: exit $code, or no '$needle'"; exit 1; }
  [ "$(ls -R | md5sum)" = "$before" ] || { echo "FAIL $what: files were written"; exit 1; }
}
expect_bad "missing file" "missing_000000.h5" vorticity missing_000000.h5
expect_bad "another grid" "small/ux_000000.h5" difference ux_000000.h5 small/ux_000000.h5 post/nothing.h5
expect_bad "no single dataset" "runtime_backup0.h5" stats runtime_backup0.h5
expect_bad "not HDF5" "bad/not_hdf5.h5" keyvalues bad/not_hdf5.h5
expect_bad "missing key file" "missing.key" compare-keys missing.key post/ux_copy_000000.key
# A post command does not replace a run's own output (nor an earlier post's) unasked.
expect_bad "the run's own vorabs" "vorabs_000000.h5 exists" vorabs ux_000000.h5
expect_bad "an earlier output" "post/du.h5 exists" difference "$last" ux_000000.h5 post/du.h5
post vorabs ux_000000.h5 --out post/vorabs_000000.h5 --force > /dev/null
echo "post field commands passed at $ranks rank(s)"
