#!/usr/bin/env bash
# Output folders that cannot be written or are already in use (issue: reliability), at RANKS ranks:
#   1. a folder the run may not write: exit 1 at start-up, the folder named with the system's
#      reason, nothing written;
#   2. a folder that becomes read-only after the first checkpoint (step 200): the run stops at its
#      next file (runtime_backup1.h5.tmp at step 400) with exit != 0 and a message naming it, the
#      checkpoint stays whole, and once the folder is writable again `--restart auto` ends bit for
#      bit where an uninterrupted run ends;
#   3. a second run started in the folder of a running one: exit 1 naming the folder, nothing
#      touched (the first run's outputs equal the uninterrupted run's).
# Permissions do not bind root, so as root cases 1 and 2 run the program as user nobody
# (setpriv); the test skips them, saying so, where that is not possible.
# The case: the Taylor–Green run of the restart test at CFL 0.05 (1405 steps, 1.5 to 4 seconds),
# so that the first run of case 3 is still running when the second starts.
# Usage: unwritable_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'chmod -R u+rwx "$work"; rm -rf "$work"' EXIT
chmod 755 "$work"
run() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$@"; }
make_case() {
  mkdir -p "$1"
  sed -e 's/^it_checkpoint=0;/it_checkpoint=200;/' -e 's/^nt=20;/nt=100000;/' -e 's/^tsave=0.25;/tsave=1000;/' -e 's/^CFL=0.3;/CFL=0.05;/' \
    "$here/restart_case.ini" > "$1/case.ini"
}
final() { ls -t "$1"/runtime_backup?.h5 | head -n 1; }
# wait_for FILE PID WHAT: until FILE exists and is not empty, while PID runs; fails naming WHAT if
# PID ends first or 600 s pass. No shorter deadline: under ctest -j2 a fixed 30 s wait once ran
# out before the run's first checkpoint (step 200, 1 s into its time steps), and case 2 then
# closed the folder too early.
wait_for() {
  local start=$SECONDS
  until [ -s "$1" ]; do
    kill -0 "$2" 2> /dev/null || { echo "FAIL $3: the run ended before $1 appeared"; return 1; }
    [ $((SECONDS - start)) -lt 600 ] || { echo "FAIL $3: no $1 after 600 s"; return 1; }
    sleep 0.01
  done
  echo "($1 after $((SECONDS - start)) s)"
}

make_case "$work/reference"
(cd "$work/reference" && run case.ini > log)

unprivileged=()
if [ "$(id -u)" -eq 0 ]; then
  unprivileged=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  if ! "${unprivileged[@]}" test -x "$exe" 2> /dev/null; then
    echo "SKIP cases 1 and 2: user nobody cannot run $exe (a folder above it is closed to others)"
    unprivileged=(skip)
  fi
fi
if [ "${unprivileged[0]:-}" != skip ]; then
  # 1. Not writable from the start.
  make_case "$work/closed"
  chmod 555 "$work/closed"
  set +e
  (cd "$work/closed" && "${unprivileged[@]}" "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > "$work/log1" 2>&1)
  code=$?
  set -e
  log=$(cat "$work/log1")
  [ "$code" -eq 1 ] && grep -q "output folder '$work/closed' is not writable (Permission denied)" <<< "$log" ||
    { echo "FAIL 1: exit $code"; echo "$log"; exit 1; }
  [ "$(ls -A "$work/closed")" = case.ini ] || { echo "FAIL 1: files written: $(ls -A "$work/closed")"; exit 1; }
  echo "case 1: an unwritable folder: exit 1, the folder named, nothing written"

  # 2. Read-only after the first checkpoint.
  make_case "$work/becomes_closed"
  chmod 777 "$work/becomes_closed"
  (cd "$work/becomes_closed" && "${unprivileged[@]}" "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini \
     > "$work/log2" 2>&1) &
  pid=$!
  wait_for "$work/becomes_closed/runtime_backup0.h5" "$pid" 2 || { cat "$work/log2"; exit 1; }
  chmod 555 "$work/becomes_closed"
  set +e
  wait "$pid"
  code=$?
  set -e
  chmod 777 "$work/becomes_closed"
  [ "$code" -ne 0 ] && grep -q "runtime_backup1.h5.tmp.*Permission denied" "$work/log2" ||
    { echo "FAIL 2: exit $code"; cat "$work/log2"; exit 1; }
  (cd "$work/becomes_closed" && run case.ini --restart auto > log_resume)
  grep -q "restarting from runtime_backup0.h5 at step 200" "$work/becomes_closed/log_resume" ||
    { echo "FAIL 2: not resumed from runtime_backup0.h5 at step 200"; cat "$work/becomes_closed/log_resume"; exit 1; }
  "$python" "$here/compare_runs.py" "$(final "$work/reference")" "$(final "$work/becomes_closed")" \
    "$work/reference" "$work/becomes_closed"
  echo "case 2: a folder closed mid-run: stopped at runtime_backup1.h5.tmp, resumed bit for bit"
fi

# 3. Two runs in one folder.
make_case "$work/shared_folder"
(cd "$work/shared_folder" && run case.ini > log_first 2>&1) &
first=$!
wait_for "$work/shared_folder/ekin.t" "$first" 3 || { cat "$work/shared_folder/log_first"; exit 1; }
set +e
(cd "$work/shared_folder" && run case.ini > "$work/log_second" 2>&1)
code=$?
wait "$first"
first_code=$?
set -e
[ "$first_code" -eq 0 ] || { echo "FAIL 3: the first run failed"; cat "$work/shared_folder/log_first"; exit 1; }
[ "$code" -eq 1 ] && grep -q "another process holds output folder '$work/shared_folder'" "$work/log_second" ||
  { echo "FAIL 3: the second run (exit $code)"; cat "$work/log_second"; exit 1; }
"$python" "$here/compare_runs.py" "$(final "$work/reference")" "$(final "$work/shared_folder")" \
  "$work/reference" "$work/shared_folder"
echo "case 3: a second run in a busy folder: exit 1, the first run's outputs untouched"
echo "unwritable folder test passed at $ranks rank(s)"
