#!/usr/bin/env bash
# `wingbeat campaign` end to end on the tiny bee (tests/app/campaign/): 2 states x 2
# realizations with their own 16^3 precursors (fields upsampled to 32^3) and the laminar
# reference, 1 rank per run and two runs at a time (the damaged-field case: 2 ranks).
#  1. --dry-run: the plan with its core-hours, nothing written.
#  2. The campaign uninterrupted; run again, it starts nothing.
#  3. The same campaign in another folder, SIGKILLed as a whole process group in the middle of a
#     realization (after its first checkpoint), then started again: it reruns nothing finished,
#     resumes that run from its checkpoint, and its statistics and that run's forces.t equal the
#     uninterrupted campaign's byte for byte.
#  4. A run that fails (a damaged inflow field) is reported with its log; the other runs and the
#     statistics still happen; exit 1.
#  5. Bad campaign files: exit 2 naming the key, before anything is written.
# Usage: campaign_test.sh WINGBEAT MPIEXEC
set -euo pipefail
exe=$1 mpiexec=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

campaign_file() {  # campaign_file NAME [extra sed expression]: NAME.ini running in $work/NAME
  sed -e "s|^base=.*|base=$here/campaign/tiny_bee.ini;|" \
      -e "s|^type=local;|type=local;\nmpirun=$mpiexec -np {ranks} --oversubscribe;|" \
      -e "s|^\[Campaign\]|[Campaign]\nfolder=$1;|" ${2:+-e "$2"} "$here/campaign/tiny.ini" > "$work/$1.ini"
}

# 1. the plan
campaign_file ref
"$exe" campaign "$work/ref.ini" --dry-run > "$work/dry.log"
grep -q '7 task(s), 0 finished' "$work/dry.log" || { cat "$work/dry.log"; fail "dry run: no plan of 7 tasks"; }
grep -q 'core-hours for the whole campaign' <(tr -s ' ' < "$work/dry.log") || grep -q 'core-hours' "$work/dry.log" || fail "dry run: no core-hours"
[ ! -e "$work/ref" ] || fail "dry run wrote the campaign folder"
echo "dry run: $(grep 'task(s)' "$work/dry.log")"
# The reproduction's campaign files (docs/results/reproduction.md) stay valid.
for f in campaign_reduced_tethered:17 campaign_reduced_free:5 campaign_r32_tethered:17; do
  "$exe" campaign "$here/../../app/cases/${f%:*}.ini" --dry-run > "$work/${f%:*}.log" 2>&1 ||
    { cat "$work/${f%:*}.log"; fail "app/cases/${f%:*}.ini does not plan"; }
  grep -q "^${f#*:} task(s)" "$work/${f%:*}.log" || { cat "$work/${f%:*}.log"; fail "${f%:*}: not ${f#*:} tasks"; }
done

# 2. uninterrupted, then again
"$exe" campaign "$work/ref.ini" > "$work/ref.log" 2>&1 || { cat "$work/ref.log"; fail "the uninterrupted campaign failed"; }
for t in laminar A_I033/precursor A_I033/r01 A_I033/r02 B_L032/precursor B_L032/r01 B_L032/r02; do
  [ -f "$work/ref/$t/campaign_done.txt" ] || fail "ref: task $t is not done"
done
# The campaign's statistics settings stay with its folder, for a later `post campaign-stats` by hand.
grep -q "^beats=$(sed -n 's/^stats_beats=\([0-9]* [0-9]*\).*/\1/p' "$work/ref.ini");" "$work/ref/statistics.ini" ||
  { cat "$work/ref/statistics.ini"; fail "statistics.ini does not hold the campaign's stats_beats"; }
[ "$(grep -c '^laminar\|^A_I033\|^B_L032' "$work/ref/stats/beats.csv")" -eq 5 ] || fail "ref: beats.csv should hold 5 beats"
"$exe" campaign "$work/ref.ini" > "$work/again.log" 2>&1 || fail "the finished campaign, started again, failed"
! grep -q 'starting\|resuming' "$work/again.log" || fail "a finished campaign started a run again"
echo "uninterrupted: 7 tasks done; started again: nothing rerun"

# 3. killed in the middle of a realization, then resumed
campaign_file kill
setsid "$exe" campaign "$work/kill.ini" > "$work/kill_1.log" 2>&1 &
group=$!
for _ in $(seq 1 1200); do
  [ -f "$work/kill/A_I033/r02/runtime_backup0.h5" ] && break
  kill -0 "$group" 2>/dev/null || break
  sleep 0.05
done
[ -f "$work/kill/A_I033/r02/runtime_backup0.h5" ] || { cat "$work/kill_1.log"; fail "no checkpoint of A_I033/r02 to kill after"; }
kill -KILL -- "-$group"
wait "$group" 2>/dev/null || true
[ ! -f "$work/kill/A_I033/r02/campaign_done.txt" ] || fail "A_I033/r02 finished before the kill: the test killed nothing"
"$exe" campaign "$work/kill.ini" > "$work/kill_2.log" 2>&1 || { cat "$work/kill_2.log"; fail "the resumed campaign failed"; }
grep -q 'task A_I033/r02: resuming from its checkpoint' "$work/kill_2.log" || { cat "$work/kill_2.log"; fail "A_I033/r02 was not resumed"; }
for t in laminar A_I033/precursor B_L032/precursor A_I033/r01; do
  ! grep -q "task $t: \(starting\|resuming\)" "$work/kill_2.log" || fail "finished task $t was run again"
done
for f in stats/beats.csv stats/states.csv stats/states.md A_I033/r02/forces.t B_L032/r02/forces.t; do
  cmp -s "$work/ref/$f" "$work/kill/$f" || fail "$f differs between the killed+resumed and the uninterrupted campaign"
done
echo "killed after A_I033/r02's first checkpoint and resumed: statistics and forces.t identical"

# 4. a run that fails does not stop the others
mkdir -p "$work/fields"
cp "$work/ref/A_I033/precursor/"u?_0{13,26}000.h5 "$work/fields/"
head -c 1000 "$work/ref/A_I033/precursor/uz_026000.h5" > "$work/fields/uz_026000.h5"
cat > "$work/broken.ini" <<INI
[Campaign]
base=$here/campaign/tiny_bee.ini;
folder=broken;
realizations=2;
beats=2;
ranks_per_run=2;
stats_beats=2 2;
laminar=no;
[Launcher]
mpirun=$mpiexec -np {ranks} --oversubscribe;
[State C]
series=A;
intensity=0.33;
integral_scale=0.77;
fields=fields;
INI
code=0
"$exe" campaign "$work/broken.ini" > "$work/broken.log" 2>&1 || code=$?
[ "$code" -eq 1 ] || { cat "$work/broken.log"; fail "a campaign with a failed run: exit $code, want 1"; }
grep -q 'task C/r02: FAILED' "$work/broken.log" || fail "the failed run is not reported"
grep -q "cannot open HDF5 file '.*uz_026000.h5'" "$work/broken.log" || { cat "$work/broken.log"; fail "the report lacks the run's own message"; }
grep -q 'failed: C/r02 (log .*/C/r02/run.log)' "$work/broken.log" || fail "the failed run's log is not named"
[ -f "$work/broken/C/r01/campaign_done.txt" ] || fail "the good realization did not run"
grep -q '^C,r01,2' "$work/broken/stats/beats.csv" || fail "the statistics lack the good realization"
echo "a failed run: reported with its log, the others ran, exit 1"

# 5. bad campaign files
bad() {  # bad NAME SED EXPECTED
  campaign_file "$1" "$2"
  local c=0
  "$exe" campaign "$work/$1.ini" > "$work/$1.log" 2>&1 || c=$?
  [ "$c" -eq 2 ] || { cat "$work/$1.log"; fail "$1: exit $c, want 2"; }
  grep -q "$3" "$work/$1.log" || { cat "$work/$1.log"; fail "$1: no message '$3'"; }
  [ ! -e "$work/$1" ] || fail "$1: the campaign folder was written"
  echo "bad $1: $(grep -m1 "$3" "$work/$1.log")"
}
bad unknown_key 's|^series=A;|serie=A;|' "\[State A_I033\] serie = 'A': unknown key"
bad no_realizations 's|^realizations=2;|realizations=0;|' "\[Campaign\] realizations = '0': allowed: an integer in \[1, 99\]"
bad missing_field 's|^\[State B_L032\]|[State B_L032]\nfields=no_such_precursor;|' "a missing HIT field"
bad cannot_split 's|^ranks_per_run=1;|ranks_per_run=64;|' "the launcher cannot split the grid 48 x 32 x 32"
echo "campaign test passed"
