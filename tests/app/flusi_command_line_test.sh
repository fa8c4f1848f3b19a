#!/usr/bin/env bash
# FLUSI's command line through a `flusi` link to wingbeat, at RANKS ranks, on a small sphere
# written as FLUSI's sphere files are: an [Insects] section of another case (FLUSI reads it only
# for iMask=Insect), FLUSI's older mean-flow switch iMeanFlow=1 with ux alone given (uy, uz take
# FLUSI's default 1). Checks:
#   - `flusi CASE.ini` runs (exit 0, `return` = 0), says it did not read [Insects], and holds the
#     mean flow at (0.5, 1, 1) (meanflow.t);
#   - the .t rows are FLUSI's (N(es15.8,1x)): one blank before a positive first value;
#   - `flusi -p --keyvalues`, `--compare-keys`, `--compare-timeseries` write FLUSI's key file and
#     `return` (0 on equal files, 1 and exit 1 on a changed value or FLUSI's column count);
#   - FLUSI's field modes --vorticity, --vor-abs, --divergence, --time-avg write FLUSI's files
#     (dataset named after the output, float32, the input's time, time-avg's 0) with the values of
#     wingbeat post's commands, and --second-order (finite differences) is refused;
#   - an unknown --postprocess mode and use_passive_scalar=1 with RK2 (FLUSI aborts) exit 2, naming
#     mode or key, and the refused run writes no field.
# Usage: flusi_command_line_test.sh WINGBEAT RANKS MPIEXEC
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
ln -s "$exe" flusi
cat > sphere.ini <<'INI'
[Resolution]
nx=16;
ny=16;
nz=16;
[Geometry]
xl=2.0;
yl=2.0;
zl=2.0;
x0=1.0;
y0=1.0;
z0=1.0;
Size=0.5;
[Time]
Tmax=0.05;
CFL=0.1;
[ReynoldsNumber]
nu=1e-2;
[InitialCondition]
inicond=quiescent;
[Penalization]
iPenalization=1;
iMoving=0;
iMask=sphere;
eps=1e-3;
[Insects]
WingShape=TwoEllipses;
BodyType=ellipsoid;
BodyMotion=fixed;
[MeanFlow]
iMeanFlow=1;
ux=0.5;
[Saving]
tsave=0.05;
tintegral=0.01;
iSaveVelocity=1;
iDoBackup=0;
[FFT]
planner=estimate;
INI
fail() { echo "FAIL: $*"; exit 1; }
"$mpiexec" -np "$ranks" --oversubscribe ./flusi sphere.ini > run.log 2>&1 || { cat run.log; fail "flusi sphere.ini failed"; }
[ "$(cat return)" = 0 ] || fail "return after a run holds '$(cat return)', not 0"
grep -q "\[Insects\]: 3 key(s) not used, as in FLUSI (iMask=sphere is not Insect)" run.log ||
  { cat run.log; fail "the [Insects] section of a sphere case was not reported as not read"; }
grep -q "mean flow x fixed, y fixed, z fixed (values 0.5 1 1" run.log ||
  { cat run.log; fail "iMeanFlow=1 did not fix the mean flow in x, y and z"; }
last=$(tail -n 1 meanflow.t)
/usr/bin/python3 - "$last" <<'PY' || fail "meanflow.t's last row is not (0.5, 1, 1): $last"
import sys
v = [float(x) for x in sys.argv[1].split()]
sys.exit(0 if max(abs(a - b) for a, b in zip(v[1:4], [0.5, 1.0, 1.0])) < 1e-12 else 1)
PY
row=$(sed -n 2p ekin.t)
[[ "$row" =~ ^\ [0-9] ]] || fail "ekin.t's first row does not start with one blank and a digit: '$row'"
echo "run: exit 0, return 0, [Insects] not read, mean flow (0.5, 1, 1), FLUSI's row format"

"$mpiexec" -np 1 ./flusi -p --keyvalues ux_000050.h5 > kv.log 2>&1 || { cat kv.log; fail "--keyvalues"; }
[ -f ux_000050.key ] && [ "$(cat return)" = 0 ] || fail "--keyvalues wrote no ux_000050.key or return 0"
"$mpiexec" -np 1 ./flusi --postprocess --compare-keys ux_000050.key ux_000050.key > ck.log 2>&1 &&
  [ "$(cat return)" = 0 ] || { cat ck.log; fail "--compare-keys of equal files"; }
awk '{ $2 = $2 * 1.001; print }' ux_000050.key > changed.key
if "$mpiexec" -np 1 ./flusi -p --compare-keys changed.key ux_000050.key > ck2.log 2>&1; then fail "--compare-keys passed a changed max"; fi
[ "$(cat return)" = 1 ] || fail "--compare-keys of a changed key: return holds '$(cat return)', not 1"
"$mpiexec" -np 1 ./flusi -p --compare-timeseries ekin.t ekin.t > ct.log 2>&1 && [ "$(cat return)" = 0 ] ||
  { cat ct.log; fail "--compare-timeseries of equal files"; }
sed '2,$s/^/ /' ekin.t > two_blanks.t  # the same numbers, rows starting with two blanks
if "$mpiexec" -np 1 ./flusi -p --compare-timeseries two_blanks.t ekin.t > ct2.log 2>&1; then
  fail "--compare-timeseries passed rows whose first value FLUSI counts as one column more"
fi
[ "$(cat return)" = 1 ] && grep -q "different numbers of columns" ct2.log || { cat ct2.log; fail "two leading blanks"; }
echo "judges: key file, equal files pass (return 0), a changed value and FLUSI's column count fail (return 1)"

# FLUSI's field modes: components named one by one, datasets named after the output, single
# precision, the input's time (time-avg: 0); the numbers are Wingbeat's post commands'.
"$mpiexec" -np "$ranks" --oversubscribe ./flusi -p --vor-abs ux_000050.h5 uy_000050.h5 uz_000050.h5 wabs_000050 > va.log 2>&1 &&
  [ "$(cat return)" = 0 ] || { cat va.log; fail "--vor-abs"; }
"$mpiexec" -np "$ranks" --oversubscribe ./flusi -p --vorticity ux_000050.h5 uy_000050.h5 uz_000050.h5 \
  wx_000050.h5 wy_000050.h5 wz_000050.h5 > vo.log 2>&1 || { cat vo.log; fail "--vorticity"; }
"$mpiexec" -np "$ranks" --oversubscribe ./flusi -p --divergence ux_000050.h5 uy_000050.h5 uz_000050.h5 div_000050.h5 > dv.log 2>&1 ||
  { cat dv.log; fail "--divergence"; }
printf 'ux_000050.h5\n  ux_000050.h5\n' > list.txt
"$mpiexec" -np 1 ./flusi -p --time-avg list.txt avgx_0000.h5 > ta.log 2>&1 || { cat ta.log; fail "--time-avg"; }
"$exe" post vorabs ux_000050.h5 --out ref_vorabs_000050.h5 > /dev/null 2>&1 || fail "post vorabs"
"$exe" post vorticity ux_000050.h5 --out ref_vorx_000050.h5 > /dev/null 2>&1 || fail "post vorticity"
"$exe" post divergence ux_000050.h5 --out ref_divu_000050.h5 > /dev/null 2>&1 || fail "post divergence"
/usr/bin/python3 - <<'PY' || fail "FLUSI's field modes: datasets, precision, time or values differ"
import h5py, numpy as np
def one(f):
    with h5py.File(f, "r") as h:
        (name,) = list(h.keys())
        d = h[name]
        return name, d.dtype, d[...], float(np.ravel(d.attrs["time"])[0])
checks = [("wabs_000050.h5", "wabs", "ref_vorabs_000050.h5", 0.05), ("wx_000050.h5", "wx", "ref_vorx_000050.h5", 0.05),
          ("wy_000050.h5", "wy", "vory_000050.h5", 0.05), ("wz_000050.h5", "wz", "vorz_000050.h5", 0.05),
          ("avgx_0000.h5", "avgx", "ux_000050.h5", 0.0), ("div_000050.h5", "div", "ref_divu_000050.h5", 0.05)]
for out, dataset, ref, time in checks:
    name, dtype, v, t = one(out)
    r = one(ref)[2]
    assert name == dataset, (out, name)
    assert dtype == np.float32, (out, dtype)
    assert abs(t - time) < 1e-12, (out, t)
    err = np.max(np.abs(v - r)) / max(np.max(np.abs(r)), 1e-300)
    assert err < 1e-6, (out, err)  # float32 of the same doubles
print("field modes: datasets named after the outputs, float32, times, values as wingbeat post's")
PY
if "$mpiexec" -np 1 ./flusi -p --vor-abs ux_000050.h5 uy_000050.h5 uz_000050.h5 wabs.h5 --second-order > so.log 2>&1; then
  fail "--vor-abs --second-order (FLUSI's finite differences) was not refused"
fi
grep -q "second-order" so.log && [ "$(cat return)" = 1 ] || { cat so.log; fail "--second-order not named"; }
echo "FLUSI's --vorticity, --vor-abs, --divergence, --time-avg: as FLUSI writes them; --second-order refused"

if "$mpiexec" -np 1 ./flusi -p --magnitude ux_000050.h5 uy_000050.h5 uz_000050.h5 m.h5 > pp.log 2>&1; then fail "an unknown --postprocess mode exited 0"; fi
grep -q -- "mode '--magnitude' is not provided" pp.log || { cat pp.log; fail "unknown mode not named"; }
# FLUSI's RK2 and RK4 abort with a passive scalar: refused, naming the scheme's key.
mkdir scalar && sed -e 's/^\[Saving\]/[PassiveScalar]\nuse_passive_scalar=1;\nn_scalars=1;\n[Saving]/' \
  -e 's/^CFL=0.1;/CFL=0.1;\niTimeMethodFluid=RK2;/' sphere.ini > scalar/sphere.ini
code=0
(cd scalar && "$mpiexec" -np "$ranks" --oversubscribe ../flusi sphere.ini > run.log 2>&1) || code=$?
[ "$code" = 2 ] && grep -q "iTimeMethodFluid = 'RK2': use_passive_scalar=1 needs FLUSI's AB2" scalar/run.log ||
  { cat scalar/run.log; fail "use_passive_scalar=1 with RK2: exit $code"; }
! ls scalar/*.h5 > /dev/null 2>&1 || fail "the refused scalar run wrote fields"
[ "$(cat scalar/return)" = 1 ] || fail "the refused run's return is not 1"
echo "refusals: unknown --postprocess mode and a passive scalar with RK2 exit 2, naming them, nothing written"
