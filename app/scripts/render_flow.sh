#!/usr/bin/env bash
# Renders a flow picture with ParaView, headlessly: runs render_flow.py under pvbatch, with a
# virtual X server (Xvfb) where there is no display (Debian's ParaView renders through X). Options: see
#   bash app/scripts/render_flow.sh --help
# e.g. the bee and its vortices, coloured by u_x, with the pressure on a slice:
#   bash app/scripts/render_flow.sh bee.png --mask mask_000500.h5 --iso vorabs_000500.h5 --sigma 3 \
#     --color ux_000500.h5 --slice p_000500.h5 --camera oblique
# With --state first, writes a ParaView state file for interactive use instead (flow_state.py):
#   bash app/scripts/render_flow.sh --state bee.pvsm fields_000800.xmf --iso-value 20
# Exit 77 (and how to get ParaView) where pvbatch or Xvfb is missing or ParaView cannot start.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
script=$here/render_flow.py
if [ "${1:-}" = --state ]; then  # a ParaView state file instead of a picture: flow_state.py
  script=$here/flow_state.py
  shift
fi
if ! command -v pvbatch > /dev/null; then
  echo "render_flow: ParaView's pvbatch is not installed: bash ci/setup.sh render (Debian: paraview python3-paraview xvfb)"
  exit 77
fi
if [ -z "${DISPLAY:-}" ]; then
  # A virtual X server of our own on a display it picks itself (-displayfd): xvfb-run -a can
  # pick a display whose previous server is still shutting down ("bad X server connection").
  command -v Xvfb > /dev/null ||
    { echo "render_flow: no display and no Xvfb: bash ci/setup.sh render (Debian: xvfb)"; exit 77; }
  displayfile=$(mktemp)
  # -noreset: by default the server resets when its last client disconnects, and a connection
  # made during the reset fails.
  Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset 3> "$displayfile" 2> /dev/null &
  xvfb=$!
  for _ in $(seq 1 100); do [ -s "$displayfile" ] && break; sleep 0.05; done
  [ -s "$displayfile" ] || { echo "render_flow: Xvfb did not start"; kill "$xvfb" 2> /dev/null; exit 77; }
  export DISPLAY=":$(head -n 1 "$displayfile")"
  rm -f "$displayfile"
fi
run=(pvbatch)
log=$(mktemp)
# The X server is stopped and waited for: one still shutting down deletes its socket files, which
# can be those of the next server on the same display number ("bad X server connection").
trap 'rm -f "$log"; [ -n "${xvfb:-}" ] && kill "$xvfb" 2> /dev/null && wait "$xvfb" 2> /dev/null; true' EXIT
"${run[@]}" "$script" "$@" > "$log" 2>&1
code=$?
if [ "$code" -gt 128 ]; then
  # A crash of ParaView itself: one more try, said so.
  echo "render_flow: ParaView crashed (exit $code); trying once more. Its last words:"
  grep -E 'FATL|ERR|rror' "$log" | head -n 5
  "${run[@]}" "$script" "$@" > "$log" 2>&1
  code=$?
fi
grep -v -E '^\s*$|^\(|^Loguru|vtkXOpenGLRenderWindow|^ERR\||^Warning' "$log" | grep 'render_flow\|flow_state\|usage\|error' || true
if [ "$code" -ne 0 ]; then
  if grep -q -E 'render_flow: |flow_state: |usage:' "$log"; then exit 2; fi  # the script's own message: bad input
  cat "$log"
  echo "render_flow: ParaView could not render (exit $code): see above"
  exit 77
fi
