#!/usr/bin/env bash
# Stopping a run, at RANKS ranks: (1) CFL above 1 stops with a message naming step and time,
# exit code 3 and a checkpoint of the last good state; (2) the runtime_control file
# (save_stop) and (3) SIGUSR1 stop cleanly: checkpoint, exit 0, and the run continues from it;
# (4) a NaN on one rank stops every rank (exit 3, last good state checkpointed, resumable).
# Usage: stop_test.sh WINGBEAT RANKS MPIEXEC
set -uo pipefail
exe=$1 ranks=$2 mpiexec=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
ok() { passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
run() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$@"; }

# (1) dt_fixed = 1 on 32^3: CFL = 1 * max|u| / (2 pi / 32) = 5.1 at the first step.
mkdir "$work/cfl" && sed 's/^CFL=0.3;/dt_fixed=1.0;/' "$here/restart_case.ini" > "$work/cfl/case.ini"
(cd "$work/cfl" && run case.ini > log 2>&1); code=$?
[ "$code" -eq 3 ] && ok || fail "CFL > 1: exit code $code, expected 3"
grep -q "error: CFL number above 1 at step 1, t = 0 " "$work/cfl/log" && ok || fail "CFL > 1: message: $(grep error "$work/cfl/log")"
grep -q "checkpoint runtime_backup0.h5 (last good state before the failure) at step 0" "$work/cfl/log" && ok ||
  fail "CFL > 1: no checkpoint of the last good state"

# (2) runtime_control=save_stop, present before the start: stops at the first poll.
mkdir "$work/control" && sed 's/^nt=20;/nt=0;/' "$here/restart_case.ini" > "$work/control/case.ini"
echo "runtime_control=save_stop;" > "$work/control/runtime_control"
(cd "$work/control" && run case.ini > log 2>&1); code=$?
[ "$code" -eq 0 ] && ok || fail "save_stop: exit code $code"
grep -q "stop requested: runtime_control=save_stop" "$work/control/log" && ok || fail "save_stop: no checkpoint message"
grep -q "runtime_control=nothing" "$work/control/runtime_control" && ok || fail "save_stop: control file not reset"

# (3) SIGUSR1 to the launcher (mpirun forwards it to every rank) during a long run.
mkdir "$work/signal" && sed 's/^nt=20;/nt=0;/; s/^it_log=5;/it_log=1;/' "$here/restart_case.ini" > "$work/signal/case.ini"
(cd "$work/signal" && exec "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log 2>&1) &
pid=$!
for _ in $(seq 1 300); do grep -q "^step       20" "$work/signal/log" 2>/dev/null && break; sleep 0.1; done
kill -USR1 "$pid"
wait "$pid"; code=$?
[ "$code" -eq 0 ] && ok || fail "SIGUSR1: exit code $code"
grep -q "stop requested: signal" "$work/signal/log" && ok || fail "SIGUSR1: no clean stop: $(tail -3 "$work/signal/log")"
stopped=$(sed -n 's/.*(stop requested: signal.*) at step \([0-9]*\),.*/\1/p' "$work/signal/log")
target=$((${stopped:-0} + 5))
sed -i "s/^nt=0;/nt=$target;/" "$work/signal/case.ini"
(cd "$work/signal" && run case.ini --restart auto > log2 2>&1); code=$?
[ "$code" -eq 0 ] && grep -q "restarting from runtime_backup0.h5 at step $stopped" "$work/signal/log2" &&
  grep -qE "^step +$target " "$work/signal/log2" && ok || fail "SIGUSR1: restart from step $stopped did not reach $target"

# (4) wtimemax: a limit of 2e-4 hours (0.72 s) stops a run that would go on forever.
mkdir "$work/wall" && sed 's/^nt=20;/nt=0;/; s/^it_log=5;/it_log=1000;\n[Saving]\nwtimemax=2e-4;/' "$here/restart_case.ini" > "$work/wall/case.ini"
(cd "$work/wall" && run case.ini > log 2>&1); code=$?
[ "$code" -eq 0 ] && grep -q "stop requested: wall-time limit wtimemax" "$work/wall/log" && ok ||
  fail "wtimemax: exit $code, $(tail -2 "$work/wall/log")"

# (4) A NaN that only the last rank meets (the test term of WINGBEAT_TEST_NAN_AT_STEP, in the
# right-hand side of step 8): every rank stops with exit 3, the step named, the state of step 7
# checkpointed; resumed from it (no fault) the run ends where an uninterrupted one does, to the
# 9 digits of ekin.t (the good state is rebuilt from u(t), a transform pair away from the lost û).
mkdir "$work/nan" "$work/clean" && cp "$here/restart_case.ini" "$work/nan/case.ini" && cp "$here/restart_case.ini" "$work/clean/case.ini"
(cd "$work/clean" && run case.ini > log 2>&1) || fail "NaN: the uninterrupted run failed"
(cd "$work/nan" && WINGBEAT_TEST_NAN_AT_STEP=7 run case.ini > log 2>&1); code=$?
[ "$code" -eq 3 ] && ok || fail "NaN on one rank: exit code $code, expected 3"
grep -q "error: non-finite velocity at step 8, t = " "$work/nan/log" && ok || fail "NaN: message: $(grep error "$work/nan/log")"
grep -q "checkpoint runtime_backup0.h5 (last good state before the failure) at step 7" "$work/nan/log" && ok ||
  fail "NaN: no checkpoint of the last good state"
(cd "$work/nan" && run case.ini --restart auto > log2 2>&1) && ok || fail "NaN: the resumed run failed: $(tail -3 "$work/nan/log2")"
last_energy() { awk '!/^%/ { e = $2 } END { print e }' "$1/ekin.t"; }
awk -v a="$(last_energy "$work/clean")" -v b="$(last_energy "$work/nan")" \
  'BEGIN { d = (a - b) / a; if (d < 0) d = -d; printf "NaN: resumed energy %s vs %s (relative %.1e)\n", b, a, d; exit !(d < 1e-10) }' &&
  ok || fail "NaN: the resumed run does not end where the uninterrupted one does"

echo "stop test at $ranks ranks: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
