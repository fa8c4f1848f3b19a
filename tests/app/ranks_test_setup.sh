# Sourced by the app tests that take WINGBEAT RANKS MPIEXEC PYTHON: strict mode, those arguments
# (exe, ranks, mpiexec, python), the tests' folder (here), a temporary folder (work) removed at
# exit, and mpi (the program at RANKS ranks).
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4
here=$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi() { "$mpiexec" -np "$ranks" --oversubscribe "$exe" "$@"; }
