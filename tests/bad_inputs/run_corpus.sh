#!/usr/bin/env bash
# The bad-input corpus: every *.ini here must make `wingbeat check` and `wingbeat run` (both at
# 2 ranks, or at the `; ranks: N` its header names) exit with code 2, print the message fragment
# of its `; expect:` line, and write no file at all. `; flags:` adds options (e.g. --strict).
# Usage: run_corpus.sh WINGBEAT MPIEXEC
set -uo pipefail
exe=$1 mpiexec=$2
corpus=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/params" "$work/out"
passed=0 failed=0

fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }

check_one() {  # name, expected fragment, log file, exit code
  local name=$1 expect=$2 log=$3 code=$4
  if [ "$code" -ne 2 ]; then fail "$name" "exit code $code, expected 2"; sed 's/^/    /' "$log"; return; fi
  if ! grep -qF -- "$expect" "$log"; then fail "$name" "message lacks '$expect'"; sed 's/^/    /' "$log"; return; fi
  if [ -n "$(ls -A "$work/out")" ]; then fail "$name" "files were written: $(ls "$work/out" | head -3)"; rm -rf "$work/out"/*; return; fi
  passed=$((passed + 1))
}

for file in "$corpus"/*.ini; do
  name=$(basename "$file")
  sed "s|@CORPUS@|$work/params|g" "$file" > "$work/params/$name"
  expect=$(sed -n 's/^; expect: //p' "$file")
  ranks=$(sed -n 's/^; ranks: //p' "$file"); ranks=${ranks:-2}
  flags=$(sed -n 's/^; flags: //p' "$file")
  [ -n "$expect" ] || { fail "$name" "no '; expect:' line"; continue; }
  (cd "$work/out" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" check "$work/params/$name" $flags) > "$work/check.log" 2>&1
  check_one "$name (check, $ranks ranks)" "$expect" "$work/check.log" $?
  (cd "$work/out" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$work/params/$name" $flags) > "$work/run.log" 2>&1
  check_one "$name (run, $ranks ranks)" "$expect" "$work/run.log" $?
done

# A parameter file that does not exist, and bad command lines.
(cd "$work/out" && "$exe" run "$work/nonexistent.ini") > "$work/x.log" 2>&1
check_one "nonexistent file" "cannot open the parameter file" "$work/x.log" $?
(cd "$work/out" && "$exe" launch x.ini) > "$work/x.log" 2>&1
check_one "unknown command" "unknown command 'launch'" "$work/x.log" $?

echo "bad inputs: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
