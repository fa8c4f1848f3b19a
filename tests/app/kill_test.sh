#!/usr/bin/env bash
# Runs that survive SIGKILL (issue: reliability), at RANKS ranks: the tethered bee and the free
# bee of the restart tests, each killed KILLS times (default 5: 10 per rank count, 20 in CI over
# 1 and 2 ranks; the slow soak app_kill_soak 25 each) at seeded random moments (random steps and
# start-ups: wait_for_kill_moment), every third kill
# inside a checkpoint write (the test hook of io/checkpoint), and resumed with `--restart auto`
# each time (from scratch while no checkpoint exists). The last state (û, the AB2 history, every
# term's state) and every .t file must equal an uninterrupted run bit for bit (no torn or
# duplicated rows), and a leftover temporary file of an interrupted write must be named in the
# log of the run that resumes after it.
# Usage: kill_test.sh WINGBEAT RANKS MPIEXEC PYTHON [KILLS] [SEED]
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 kills_wanted=${5:-5} seed=${6:-2026}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=$seed
total_kills=0

# wait_for_kill_moment LOG PID LEFT NT: returns at a random moment of the run PID, while it runs.
# One time in four a moment of its start-up (0 to 300 ms after the launch: mpirun, MPI, planning,
# reading the checkpoint); else a random step of the next 3/4 of its remaining steps divided by
# the LEFT kills still wanted, read from its progress lines, and 0 to 40 ms into it. Counted in
# steps, not seconds, so that no kill can come after the run's end however fast the machine is
# (a time-based delay once let a run finish first under changing load, and the count fell short).
wait_for_kill_moment() {
  local log=$1 pid=$2 left=$3 nt=$4
  if [ $((RANDOM % 4)) -eq 0 ]; then
    sleep "0.$(printf '%03d' $((RANDOM % 300)))"
    return
  fi
  local first="" target="" now
  while kill -0 "$pid" 2> /dev/null; do
    now=$(awk '$1 == "step" && $2 ~ /^[0-9]+$/ && $3 ~ /^t=/ { s = $2 } END { print s }' "$log" 2> /dev/null)
    if [ -n "$now" ]; then
      if [ -z "$first" ]; then
        first=$now target=$((now + RANDOM % ((nt - now) * 3 / (4 * left) + 1)))
      fi
      if [ "$now" -ge "$target" ]; then
        sleep "0.0$(printf '%02d' $((RANDOM % 40)))"
        return
      fi
    fi
    sleep 0.01
  done
}

# One case: $1 name, $2 case file. Checkpoints every 3 steps, 24 steps per kill wanted (120 for
# CI's 5), so that the kills come before the run can finish.
survive() {
  local name=$1 case_file=$2 full=$work/$1_full killed=$work/$1_killed
  mkdir -p "$full" "$killed"
  for d in "$full" "$killed"; do
    cp "$here/../../app/cases/bumblebee_kinematics.ini" "$d/"
    sed -e 's/^nt=20;/nt='"$((24 * kills_wanted))"';/' -e 's/^it_checkpoint=0;/it_checkpoint=3;/' -e 's/^tsave=.*/tsave=1000;/' "$case_file" > "$d/case.ini"
    grep -q '^it_checkpoint=' "$d/case.ini" || sed -i 's/^\[Saving\]/[Saving]\nit_checkpoint=3;/' "$d/case.ini"
  done
  (cd "$full" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log 2>&1)
  local nt=$((24 * kills_wanted)) kills=0 attempt=0 in_write=0 must_name=0
  while :; do
    attempt=$((attempt + 1))
    local args=()
    ls "$killed"/runtime_backup?.h5 > /dev/null 2>&1 && args=(--restart auto)
    local hook=0
    [ "$kills" -lt "$kills_wanted" ] && [ $((attempt % 3)) -eq 0 ] && hook=$((1 + RANDOM % 3))
    (cd "$killed" && exec setsid env WINGBEAT_TEST_KILL_IN_CHECKPOINT=$hook \
      "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini "${args[@]}" > "log_$attempt" 2>&1) &
    local pid=$!
    if [ "$kills" -lt "$kills_wanted" ] && [ "$hook" -eq 0 ]; then
      wait_for_kill_moment "$killed/log_$attempt" "$pid" $((kills_wanted - kills)) "$nt"
      if kill -0 "$pid" 2> /dev/null; then
        # mpirun's ranks have process groups of their own but stay in its session: kill the
        # session, and wait until none of it is left (an orphaned rank would go on writing).
        pkill -KILL -s "$pid" 2> /dev/null || true
        wait "$pid" 2> /dev/null || true
        while pgrep -s "$pid" > /dev/null; do sleep 0.05; done
        kills=$((kills + 1))
        continue
      fi
    fi
    set +e
    wait "$pid"
    local code=$?
    set -e
    while pgrep -s "$pid" > /dev/null; do sleep 0.05; done
    if [ "$hook" -ne 0 ] && [ "$code" -ne 0 ]; then  # died inside a checkpoint write, as meant
      kills=$((kills + 1)) in_write=$((in_write + 1))
      # The next start resumes (a checkpoint exists) and must name the leftover temporary file.
      ls "$killed"/runtime_backup?.h5 > /dev/null 2>&1 && must_name=$((must_name + 1))
      continue
    fi
    [ "$code" -eq 0 ] || { echo "FAIL $name: attempt $attempt exited $code"; cat "$killed/log_$attempt"; exit 1; }
    grep -q "^done:" "$killed/log_$attempt" && break
  done
  final() { ls -t "$1"/runtime_backup?.h5 | head -n 1; }
  "$python" "$here/compare_runs.py" "$(final "$full")" "$(final "$killed")" "$full" "$killed"
  if [ "$must_name" -gt 0 ] && ! grep -qh "an interrupted checkpoint write" "$killed"/log_*; then
    echo "FAIL $name: no resumed run named the interrupted write's temporary file"; exit 1
  fi
  echo "$name: $kills kills ($in_write inside a checkpoint write) in $attempt starts, final state identical"
  total_kills=$((total_kills + kills))
}

survive tethered "$here/restart_insect_case.ini"
survive free "$here/restart_free_case.ini"
[ "$total_kills" -ge $((2 * kills_wanted)) ] || { echo "FAIL: only $total_kills kills"; exit 1; }
echo "kill test passed at $ranks rank(s): $total_kills kills survived"
