#!/usr/bin/env bash
# One test of FLUSI's own suite, run as FLUSI's tests/unittest.sh runs it: FLUSI's script,
# unchanged, in a scratch folder that holds a copy of the suite's data folders and a `flusi`
# link to wingbeat, with mpi_command = 2 ranks and mpi_serial = 1 rank. FLUSI's judges are
# Wingbeat's (`wingbeat --postprocess --keyvalues | --compare-keys | --compare-timeseries`,
# which write FLUSI's `return` file).
#
# EXPECT says what this test must show:
#   pass             the script exits 0: every check happy.
#   refused:KEY      Wingbeat does not support a feature the case switches on; the simulation
#                    must be refused (exit 2) with a message naming KEY, never run with other
#                    physics. When the feature arrives, the
#                    expectation becomes pass (this test fails if the case is no longer refused).
#   sad:A,B,...      the case runs, and exactly the checks named are sad (a key file such as
#                    p_001001.key, a series such as forces.t, or "missing" for an output FLUSI's
#                    script did not find): each is a known difference from FLUSI, listed in
#                    docs/flusi.md with its measured error. Any other sad check fails the test,
#                    and so does a named check that turns happy (the list must then shrink).
# Prints the happy and sad counts and the time; writes JSON_DIR/NAME.json.
# Usage: run_suite_test.sh NAME EXPECT WINGBEAT MPIEXEC SHARED_DIR JSON_DIR
# Exit 77: FLUSI's suite is absent (no ../shared beside the clone).
set -uo pipefail
name=$1 expect=$2 exe=$3 mpiexec=$4 shared=$5 json_dir=$6
suite="$shared/data/flusi_suite"
script="$suite/scripts/$name.sh"
[ -f "$script" ] || { echo "no $script: FLUSI's suite (shared data) absent, test skipped"; exit 77; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for d in "$suite"/*/; do
  [ "$(basename "$d")" = scripts ] || cp -r "$d" "$work/"
done
chmod -R u+w "$work"  # the shared folder may be read-only; FLUSI's scripts write beside their data
cp "$script" "$work/"
ln -s "$exe" "$work/flusi"

start=$(date +%s%N)
(cd "$work" && mpi_command="$mpiexec -n 2 --oversubscribe" mpi_serial="$mpiexec -n 1 --oversubscribe" \
  bash "./$name.sh") > "$work/suite.log" 2>&1
code=$?
seconds=$(( ($(date +%s%N) - start) / 1000000 ))e-3
happy=$(sed -n 's/^[[:space:]]*happy tests:[[:space:]]*//p' "$work/suite.log" | tail -n 1)
sad=$(sed -n 's/^[[:space:]]*sad tests:[[:space:]]*//p' "$work/suite.log" | tail -n 1)
happy=${happy:-0} sad=${sad:-0}
refusal=$(grep -m 1 -A 1 'error in input' "$work/suite.log" | tail -n 1)
# The sad checks by name, in the script's order: FLUSI's scripts print the key file or the
# series after "failed!", and no name where an output or reference file was missing.
sad_checks=$(sed -n -e 's/^:\[ Sad, this is failed! *\([^ ]*\).*/\1/p' \
  -e 's/^:\[ Sad, time series: this is failed! *\([^ ]*\).*/\1/p' \
  -e 's/^:\[ Sad: .*not found.*/missing/p' "$work/suite.log" | sort | tr '\n' ',' | sed 's/,$//')
# What the judge measured for each sad check: the errors of the six key values (time, max, min,
# mean, mean of squares, Q), or the largest error of a series and where.
sad_details=$(awk '/^error  /{d=$0} /^compared /{d=$0} /^DIFFERENT: /{d=$0}
  /Happy/{d=""} /^:\[ Sad, this is failed!/{print $6 ": " d; d=""}
  /^:\[ Sad, time series: this is failed!/{print $NF ": " (d == "" ? "not written" : d); d=""}' \
  "$work/suite.log")

verdict=fail why=""
case "$expect" in
  pass)
    if [ "$code" -eq 0 ] && [ "$sad" -eq 0 ] && [ "$happy" -gt 0 ]; then verdict=pass
    else why="expected every check happy: $happy happy, $sad sad, script exit $code"; fi ;;
  refused:*)
    key=${expect#refused:}
    # (That a refused run writes nothing is the bad-input corpus' check; here a script may run
    # a first case that Wingbeat supports, as sphere_restart does, before the refused one.)
    if grep -q 'error in input' "$work/suite.log" && grep -q -- "$key" <<< "$refusal"; then
      verdict=refused
    else
      why="expected a run refused naming '$key'; none was (or it named something else): $refusal"
    fi ;;
  sad:*)
    listed=$(tr ',' '\n' <<< "${expect#sad:}" | sort | tr '\n' ',' | sed 's/,$//')
    # Some check must have been judged: a happy one, or a listed sad one with a name (not only
    # "missing" outputs, which a run that wrote nothing also gives).
    judged=$happy
    grep -q '\.\(key\|t\)\b' <<< "$listed" && judged=$((judged + 1))
    if [ "$judged" -gt 0 ] && [ "$sad_checks" = "$listed" ]; then verdict=known-sad
    else why="expected exactly these sad checks: $listed; sad now: ${sad_checks:-none} ($happy happy)"; fi ;;
  *) echo "bad EXPECT '$expect' (allowed: pass, refused:KEY, sad:CHECKS)"; exit 2 ;;
esac

if [ "$verdict" = fail ]; then
  echo "---- FLUSI's script output ----"
  cat "$work/suite.log"
  echo "-------------------------------"
fi
printf 'flusi_suite %s: %s happy, %s sad, %.1f s, expected %s: %s\n' "$name" "$happy" "$sad" "$seconds" "$expect" \
  "${verdict}${why:+ ($why)}"
[ "$verdict" = refused ] && echo "  refused as expected: $refusal"
[ "$verdict" != refused ] && [ -n "$sad_details" ] && sed 's/^/  sad: /' <<< "$sad_details"
mkdir -p "$json_dir"
/usr/bin/python3 - "$json_dir/$name.json" "$name" "$expect" "$verdict" "$happy" "$sad" "$seconds" "$code" "$refusal" "$sad_checks" "$sad_details" <<'PY'
import json, sys
out, name, expect, verdict, happy, sad, seconds, code, refusal, sad_checks, details = sys.argv[1:]
json.dump({"test": name, "expected": expect, "verdict": verdict, "happy": int(happy), "sad": int(sad),
           "seconds": round(float(seconds), 1), "script_exit": int(code), "refusal": refusal,
           "sad_checks": [c for c in sad_checks.split(",") if c], "sad_details": details.splitlines()},
          open(out, "w"), indent=1)
PY
[ "$verdict" != fail ]
