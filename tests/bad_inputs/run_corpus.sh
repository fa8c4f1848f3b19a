#!/usr/bin/env bash
# The bad-input corpus: every *.ini here must make `wingbeat check` (1 rank) and `wingbeat run`
# (2 ranks, or the `; ranks: N` its header names) exit with code 2, print the message fragment
# of its `; expect:` line, and write no file at all. `; flags:` adds options (e.g. --strict).
# Each case runs in a folder of its own; four cases at a time (they mostly wait for MPI's start).
# Usage: run_corpus.sh WINGBEAT MPIEXEC
set -uo pipefail
exe=$1 mpiexec=$2
corpus=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/params" "$work/results"

# One verdict: name, expected fragment, log file, exit code, output folder. Writes a result file.
verdict() {
  local name=$1 expect=$2 log=$3 code=$4 out=$5 result=$work/results/$(echo "$1" | tr ' /(),' '_____')
  if [ "$code" -ne 2 ]; then
    { echo "FAIL $name: exit code $code, expected 2"; sed 's/^/    /' "$log"; } > "$result.fail"
  elif ! grep -qF -- "$expect" "$log"; then
    { echo "FAIL $name: message lacks '$expect'"; sed 's/^/    /' "$log"; } > "$result.fail"
  elif [ -n "$(ls -A "$out")" ]; then
    echo "FAIL $name: files were written: $(ls "$out" | head -3)" > "$result.fail"
  else
    touch "$result.pass"
  fi
}

one_case() {  # the corpus file
  local file=$1 name expect ranks flags dir
  name=$(basename "$file")
  dir=$work/cases/$name
  mkdir -p "$dir/check" "$dir/run"
  sed "s|@CORPUS@|$work/params|g" "$file" > "$work/params/$name"
  expect=$(sed -n 's/^; expect: //p' "$file")
  ranks=$(sed -n 's/^; ranks: //p' "$file"); ranks=${ranks:-2}
  flags=$(sed -n 's/^; flags: //p' "$file")
  if [ -z "$expect" ]; then echo "FAIL $name: no '; expect:' line" > "$work/results/$name.fail"; return; fi
  # `check` as a single process (MPI's singleton start), `run` at the header's ranks: both code
  # paths at 1 and 2 ranks. A case about the decomposition (`; ranks:`) checks at those ranks too.
  if grep -q '^; ranks: ' "$file"; then
    (cd "$dir/check" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" check "$work/params/$name" $flags) > "$dir/check.log" 2>&1
    verdict "$name (check, $ranks ranks)" "$expect" "$dir/check.log" $? "$dir/check"
  else
    (cd "$dir/check" && "$exe" check "$work/params/$name" $flags) > "$dir/check.log" 2>&1
    verdict "$name (check, 1 rank)" "$expect" "$dir/check.log" $? "$dir/check"
  fi
  (cd "$dir/run" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$work/params/$name" $flags) > "$dir/run.log" 2>&1
  verdict "$name (run, $ranks ranks)" "$expect" "$dir/run.log" $? "$dir/run"
}

for file in "$corpus"/*.ini; do
  while [ "$(jobs -rp | wc -l)" -ge 4 ]; do wait -n; done
  one_case "$file" &
done
wait

# A parameter file that does not exist, and bad command lines.
mkdir -p "$work/misc"
(cd "$work/misc" && "$exe" run "$work/nonexistent.ini") > "$work/x.log" 2>&1
verdict "nonexistent file" "cannot open the parameter file" "$work/x.log" $? "$work/misc"
(cd "$work/misc" && "$exe" launch x.ini) > "$work/y.log" 2>&1
verdict "unknown command" "unknown command 'launch'" "$work/y.log" $? "$work/misc"

passed=$(find "$work/results" -name '*.pass' | wc -l)
failed=$(find "$work/results" -name '*.fail' | wc -l)
[ "$failed" -eq 0 ] || cat "$work/results"/*.fail
echo "bad inputs: $passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -eq $((2 * $(ls "$corpus"/*.ini | wc -l) + 2)) ]
