#!/usr/bin/env bash
# The command line's front door, against the command tables in the source (app/main.cpp,
# app/post_commands.cpp):
#   - `wingbeat --help` lists every command of the table, `wingbeat post --help` every post command;
#   - `wingbeat help NAME`, `wingbeat NAME --help` / `-h`, `wingbeat post NAME --help` and
#     `wingbeat help post NAME` exit 0 and print the command's usage on stdout, first line
#     "usage: wingbeat [post] NAME";
#   - an unknown command, a misspelt one (`rn`), a misspelt post command and a misspelt option
#     exit 2 and name the nearest valid one;
#   - `--version` prints the version and a commit of this repository;
#   - every app/scripts/plot_*.py answers --help (exit 0, a usage line).
# Usage: help_test.sh WINGBEAT SOURCE_DIR PYTHON
set -euo pipefail
exe=$1 src=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
checked=0

# A help call: exit 0, nothing on stderr, stdout beginning with the expected usage line.
expect_help() {
  local first=$1; shift
  "$exe" "$@" > "$work/out" 2> "$work/err" || { cat "$work/out" "$work/err"; fail "wingbeat $* exited $?"; }
  [ ! -s "$work/err" ] || { cat "$work/err"; fail "wingbeat $* wrote to stderr"; }
  [ "$(wc -l < "$work/out")" -ge 2 ] || { cat "$work/out"; fail "wingbeat $* printed less than two lines"; }
  head -n 1 "$work/out" | grep -q -- "^usage: wingbeat $first" ||
    { head -n 3 "$work/out"; fail "wingbeat $*: the first line is not 'usage: wingbeat $first...'"; }
  checked=$((checked + 1))
}
# A refused call: exit 2 and stderr naming the nearest valid name.
expect_refusal() {
  local says=$1; shift
  set +e
  "$exe" "$@" > "$work/out" 2> "$work/err"
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { cat "$work/out" "$work/err"; fail "wingbeat $* exited $code, not 2"; }
  grep -qF -- "$says" "$work/err" || { cat "$work/err"; fail "wingbeat $*: stderr does not say \"$says\""; }
  checked=$((checked + 1))
}

# The tables' rows as the source writes them: {{"NAME", "OTHER NAME"}, "SYNOPSIS", ...} and
# {"NAME", "SYNOPSIS", ...} (a row's synopsis may begin on the next line).
mapfile -t commands < <(sed -nE 's/^ *\{\{"([^"]*)"(, "[^"]*")*\}, ".*/\1/p' "$src/app/main.cpp")
mapfile -t posts < <(sed -n 's/^ *{"\([a-z-]*\)", *\(".*\)\?$/\1/p' "$src/app/post_commands.cpp")
[ "${#commands[@]}" -ge 8 ] && [ "${#posts[@]}" -ge 15 ] ||
  fail "found ${#commands[@]} commands and ${#posts[@]} post commands in the source tables (a change of their layout?)"

expect_help "COMMAND" --help
cp "$work/out" "$work/top"
for name in "${commands[@]}"; do
  grep -qE -- "^  $name( |$)" "$work/top" || { cat "$work/top"; fail "wingbeat --help does not list '$name'"; }
done
[ "$(sed -n '/^commands:/,$p' "$work/top" | grep -c '^  ')" -eq "${#commands[@]}" ] ||
  { cat "$work/top"; fail "wingbeat --help lists another number of commands than the table's ${#commands[@]}"; }
expect_help "COMMAND" help
expect_help "COMMAND" -h

for name in "${commands[@]}"; do
  case $name in
    help) first="help" ;;
    *) first="$name" ;;
  esac
  expect_help "$first" help "$name"
  case $name in
    # FLUSI's forms and the meta commands: their arguments are FLUSI's or none.
    PARAMS.ini | --dry-run | --postprocess | help | --version) ;;
    *) expect_help "$name" "$name" --help; expect_help "$name" "$name" -h ;;
  esac
done

expect_help "post COMMAND" post --help
cp "$work/out" "$work/post"
for name in "${posts[@]}"; do
  grep -qE -- "^  $name +[^ ]" "$work/post" || { cat "$work/post"; fail "wingbeat post --help does not list '$name' with a line"; }
  expect_help "post $name" post "$name" --help
  cp "$work/out" "$work/one"
  expect_help "post $name" help post "$name"
  cmp -s "$work/out" "$work/one" || fail "wingbeat help post $name differs from wingbeat post $name --help"
done
[ "$(sed -n '/^commands:/,$p' "$work/post" | grep -c '^  ')" -eq "${#posts[@]}" ] ||
  { cat "$work/post"; fail "wingbeat post --help lists another number of commands than the table's ${#posts[@]}"; }

expect_refusal "unknown command 'launch'" launch x.ini
expect_refusal "unknown command 'rn' (did you mean 'run'?)" rn case.ini
expect_refusal "(did you mean 'check'?)" chekc case.ini
expect_refusal "unknown post command 'vortcity' (did you mean 'vorticity'?)" post vortcity ux.h5
expect_refusal "unknown option '--strick' (did you mean '--strict'?)" run case.ini --strick
expect_refusal "unknown option '--outt' (did you mean '--out'?)" post spectrum ux.h5 --outt s.t
expect_refusal "unknown option '--beat' (did you mean '--beats'?)" post campaign-stats dir --beat 3 6
expect_refusal "(did you mean 'run'?)" help rnu
expect_refusal "no post command given" post

version=$("$exe" --version)
if git -C "$src" rev-parse --git-dir > /dev/null 2>&1; then
  [[ "$version" =~ ^wingbeat\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ ([0-9a-f]{12})(\)|\ \+\ uncommitted\ changes\))$ ]] ||
    fail "--version printed '$version', not 'wingbeat X.Y.Z (commit HASH[ + uncommitted changes])'"
  git -C "$src" cat-file -e "${BASH_REMATCH[1]}^{commit}" 2> /dev/null ||
    fail "--version names commit ${BASH_REMATCH[1]}, which this repository does not hold"
else  # built from a copy without git: the program must say so, not invent a commit
  [[ "$version" =~ ^wingbeat\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ unknown\)$ ]] || fail "--version printed '$version'"
fi
checked=$((checked + 1))

for script in "$src"/app/scripts/plot_*.py; do
  "$python" "$script" --help > "$work/out" 2>&1 || { cat "$work/out"; fail "$(basename "$script") --help exited $?"; }
  head -n 1 "$work/out" | grep -q "^usage: $(basename "$script")" || { cat "$work/out"; fail "$(basename "$script") --help: no usage line"; }
  checked=$((checked + 1))
done
echo "help: $checked passed, 0 failed (${#commands[@]} commands, ${#posts[@]} post commands)"
