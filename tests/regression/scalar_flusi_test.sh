#!/usr/bin/env bash
# FLUSI's passive scalar test case (the suite's passive_scalar/scalar.ini, read from ../shared),
# at RANKS ranks, with one Wingbeat key added: [PassiveScalar] diffusivity_gradient=flusi, FLUSI's
# form of grad D (docs/flusi.md, Kept deviations). Then every field FLUSI's scalar.sh checks
# (ux uy uz mask scalar1 at t = 0 .. 1) must pass FLUSI's compare-keys against FLUSI's .ref, and
# scalar1.t FLUSI's compare-timeseries. The same run writes a checkpoint at step 600 (the next, at the end, goes to the other file); a second run
# continues from it, and its scalar1 at t = 1 must equal the first run's bit for bit (the
# scalars and their AB2 history travel in the checkpoint). Exit 77: data absent.
# Usage: scalar_flusi_test.sh WINGBEAT RANKS MPIEXEC PYTHON SHARED_DIR
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 shared=$5
case_dir="$shared/data/flusi_suite/passive_scalar"
[ -d "$case_dir" ] || { echo "no $case_dir: shared data absent, test skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$work"
mkdir full && sed -e 's/^use_passive_scalar=1;.*/use_passive_scalar=1;\ndiffusivity_gradient=flusi;/' \
  -e 's/^iDoBackup=0;/iDoBackup=1;\nit_checkpoint=600;/' "$case_dir/scalar.ini" > full/scalar.ini
grep -q diffusivity_gradient full/scalar.ini && grep -q it_checkpoint full/scalar.ini || fail "the case file changed"
(cd full && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run scalar.ini > run.log 2>&1) || { cat full/run.log; fail "run"; }
checks=0
for p in ux uy uz mask scalar1; do
  for t in 000000 000250 000501 000750 001000; do
    (cd full && "$mpiexec" -np 1 "$exe" post keyvalues "${p}_$t.h5" > /dev/null &&
      "$mpiexec" -np 1 "$exe" post compare-keys "${p}_$t.key" "$case_dir/${p}_$t.ref" > cmp.log) ||
      { cat full/cmp.log 2>/dev/null; fail "${p}_$t against FLUSI's"; }
    checks=$((checks + 1))
  done
done
(cd full && "$mpiexec" -np 1 "$exe" post compare-timeseries scalar1.t "$case_dir/scalar1.t" > cmp.log) ||
  { cat full/cmp.log; fail "scalar1.t against FLUSI's"; }
echo "FLUSI's scalar case with diffusivity_gradient=flusi: $checks key files and scalar1.t as FLUSI's"
grep -q "checkpoint runtime_backup0.h5 (every it_checkpoint steps) at step 600" full/run.log || fail "no checkpoint at step 600"
mkdir again && cp full/scalar.ini full/runtime_backup0.h5 again/
(cd again && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run scalar.ini --restart runtime_backup0.h5 > run.log 2>&1) ||
  { cat again/run.log; fail "restart"; }
"$python" - full/scalar1_001000.h5 again/scalar1_001000.h5 <<'PY' || fail "the continued scalar differs"
import sys
import h5py
import numpy as np
a, b = (np.asarray(h5py.File(f, "r")["scalar1"]) for f in sys.argv[1:3])
d = float(np.max(np.abs(a - b)))
print(f"scalar1 at t = 1, continued from step 600 against the uninterrupted run: max |diff| = {d:.3e}")
sys.exit(0 if d == 0.0 else 1)
PY
