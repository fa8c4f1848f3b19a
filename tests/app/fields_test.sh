#!/usr/bin/env bash
# Runs restart_case.ini at RANKS ranks and checks the fields and XDMF it writes.
# Usage: fields_test.sh WINGBEAT RANKS MPIEXEC PYTHON
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/restart_case.ini" "$work/case.ini"
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log)
for f in ekin.t energy.t dt.t divu.t timesteps_info.t params_used.ini; do
  [ -s "$work/$f" ] || { echo "FAIL: $f missing"; exit 1; }
done
head -1 "$work/energy.t" | grep -Eq '^% +time +E_fluid ' || { echo "FAIL: energy.t header"; exit 1; }
[ "$(awk 'NR > 1' "$work/energy.t" | head -1 | wc -w)" -eq 21 ] || { echo "FAIL: energy.t has not 21 columns"; exit 1; }
grep -q '^step        0' "$work/log" || { echo "FAIL: no progress line at step 0"; exit 1; }
grep -q 'throughput' "$work/log" || { echo "FAIL: no timer table"; exit 1; }
"$python" "$here/check_fields.py" "$work"

# inicond=infile: start a run from the t = 0 fields just written; its first energy row must be
# the first run's (the fields were written in double precision).
mkdir "$work/infile"
sed 's/^inicond=taylor_green_3d;/inicond=infile;\nfile_ux=..\/ux_000000.h5;\nfile_uy=..\/uy_000000.h5;\nfile_uz=..\/uz_000000.h5;/; s/^nt=20;/nt=1;/' \
  "$here/restart_case.ini" > "$work/infile/case.ini"
(cd "$work/infile" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run case.ini > log)
a=$(awk 'NR == 2 {print $2}' "$work/ekin.t"); b=$(awk 'NR == 2 {print $2}' "$work/infile/ekin.t")
[ "$a" = "$b" ] || { echo "FAIL: inicond=infile: E(0) = $b, the written fields had $a"; exit 1; }
echo "inicond=infile: 1 passed, 0 failed"
