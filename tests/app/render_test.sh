#!/usr/bin/env bash
# app/scripts/render_flow.sh on the fields of a short tethered-bee run (48 × 32 × 32, 10 steps):
# the picture of the mask, an |omega| isosurface at 2 sigma coloured by u_x and a pressure slice
# is a PNG of the asked size that is not blank (the variance of its pixels), for each camera
# preset; the ParaView state file written from the run's XDMF snapshot loads afresh and draws
# a picture that is not blank; a missing field file is exit 2 naming it. Exit 77 (skipped) where ParaView is not
# installed or cannot start (bash ci/setup.sh render installs it).
# Usage: render_test.sh WINGBEAT MPIEXEC PYTHON
set -euo pipefail
exe=$1 mpiexec=$2 python=$3
here=$(cd "$(dirname "$0")" && pwd)
render=$here/../../app/scripts/render_flow.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here/../../app/cases/bumblebee_kinematics.ini" .
sed -e 's/^tsave=100;/tsave=0.01;\niSaveVelocity=1;\niSaveMagVorticity=1;\niSaveMask=1;\niSavePress=1;/' \
  -e 's/^nt=20;/nt=10;/' "$here/restart_insect_case.ini" > case.ini
"$mpiexec" -np 1 "$exe" run case.ini > run.log
n=$(ls mask_*.h5 | tail -n 1 | sed 's/mask_\(.*\)\.h5/\1/')
set +e
bash "$render" bee_oblique.png --mask "mask_$n.h5" --iso "vorabs_$n.h5" --sigma 2 --color "ux_$n.h5" \
  --slice "p_$n.h5" --camera oblique --size 480x320 > render.log 2>&1
code=$?
set -e
cat render.log
[ "$code" -eq 77 ] && { echo "SKIP: ParaView cannot render here"; exit 77; }
[ "$code" -eq 0 ] || { echo "FAIL: render_flow.sh exit $code"; exit 1; }
for camera in top side; do
  bash "$render" "bee_$camera.png" --mask "mask_$n.h5" --iso "vorabs_$n.h5" --camera "$camera" --size 480x320 > /dev/null
done
"$python" - bee_oblique.png bee_top.png bee_side.png <<'PY'
import sys
import matplotlib.image as image
for path in sys.argv[1:]:
    pixels = image.imread(path)[..., :3]
    assert pixels.shape[:2] == (320, 480), (path, pixels.shape)
    variance = float(pixels.var())
    # A white picture with the insect and its vortices drawn varies; an empty or one-colour one not.
    assert variance > 1e-3, f"{path} looks blank: pixel variance {variance:.2e}"
    print(f"{path}: 480 x 320, pixel variance {variance:.3e}")
PY
# The state file for interactive use: written from the run's XDMF snapshot, loaded afresh and drawn.
bash "$render" --state bee.pvsm "fields_$n.xmf" --iso-value 1 --render bee_state.png > state.log ||
  { cat state.log; echo "FAIL: the state file"; exit 1; }
grep -q "loaded bee.pvsm again" state.log && grep -q "type=\"XdmfReader\"" bee.pvsm && grep -q "fields_$n.xmf" bee.pvsm || { cat state.log; echo "FAIL: state"; exit 1; }
"$python" -c "
import matplotlib.image as image
v = float(image.imread('bee_state.png')[..., :3].var())
assert v > 1e-3, f'the state renders blank: pixel variance {v:.2e}'
print(f'bee.pvsm loads and renders: pixel variance {v:.3e}')"
set +e
bash "$render" nothing.png --mask missing_000000.h5 > missing.log 2>&1
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "missing_000000.h5: no such file" missing.log && [ ! -e nothing.png ] ||
  { cat missing.log; echo "FAIL: a missing field file (exit $code)"; exit 1; }
echo "render test passed"
