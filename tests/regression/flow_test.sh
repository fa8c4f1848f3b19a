#!/usr/bin/env bash
# FLUSI flow regression: `wingbeat run` on FLUSI's own insects_flow_BB_tethered_AB2 and
# insects_flow_BB_tethered_AB2_periodic parameter files (read from ../shared; copied to a
# scratch folder with one added key, [Insects] body_redraw=flusi, because FLUSI's tethered
# redraw loses the body points a wing once covered and its references carry that), at RANKS
# ranks, against FLUSI's references: forces.t, forces_part1..3.t, energy.t, meanflow.t column
# by column, and the key values of mask, usx, usy, usz, vorabs at t = 0 and 0.25.
# (kinematics.t: FLUSI's flow rows hold the state of the step before their time; the
# regression test_flusi_regression compares them at that time.)
#
# Two measures per quantity, both written to the JSON:
#  - FLUSI's own rule (compare_timeseries.f90 / compare_key.f90): the relative error of every
#    value where |ref| > 1e-4 and |diff| > 1e-7 (key values: absolute where |ref| < 1e-7); its
#    maximum over everything is `flusi_max_rel_error`. Values near a zero crossing (a column
#    changing sign, the min of vorabs) make this large when the absolute difference is tiny.
#  - the normwise error relative to the quantity's scale: per vector (F, F_unst, M, M_unst; E,
#    dissipation, penalization power as (tot, x, y, z); the mean flow) max |diff| / max |ref|
#    over the rows and its components, per scalar column (the powers) the same over the column,
#    per field max |diff| of its key values / max |field|; a quantity whose scale is below
#    1e-10 (zero on both sides) is left out. A component that is small by near-symmetry (Fy
#    of the whole insect, the difference of ±7.6 from the two wings) is then judged against
#    the force it comes from. Its maximum is `flusi_max_scaled_error`; this test
#    fails if it exceeds 1e-4, if a row time differs (the dt sequence must be FLUSI's), or if
#    a file or row is missing.
# Usage: flow_test.sh WINGBEAT RANKS MPIEXEC PYTHON SHARED_DIR JSON
# Exit 77: shared data absent.
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 shared=$5 json=$6
root="$shared/data/bumblebee/flusi_tests"
[ -d "$root/insects_flow_BB_tethered_AB2" ] || { echo "no $root: shared data absent, test skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases="insects_flow_BB_tethered_AB2 insects_flow_BB_tethered_AB2_periodic"
for case in $cases; do
  mkdir "$work/$case"
  cp "$root/$case/insect_test.ini" "$root/$case/kinematics.ini" "$work/$case/"
  sed -i 's/^\[Insects\]/[Insects]\nbody_redraw=flusi;/' "$work/$case/insect_test.ini"
  start=$(date +%s)
  (cd "$work/$case" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run insect_test.ini > log 2>&1) ||
    { cat "$work/$case/log"; exit 1; }
  echo "$case: run in $(($(date +%s) - start)) s"
done
"$python" - "$(cd "$(dirname "$0")" && pwd)" "$work" "$root" "$json" "$ranks" $cases <<'PY'
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[1])
from flusi_keys import field_errors, finish, key_values, reference, series_errors

work, root, out, ranks, cases = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]), sys.argv[6:]
summary = {"ranks": ranks, "rule": "FLUSI: rel. error where |ref| > 1e-4 and |diff| > 1e-7", "cases": {}}
flusi_max, scaled_max, problems = 0.0, 0.0, []


# Column groups (1-based, time is column 0) judged together by the scaled measure.
GROUPS = {15: [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12], [13], [14]],
          21: [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16], [17, 18, 19, 20]],
          4: [[1, 2, 3]]}


for case in cases:
    run, ref_dir, result = f"{work}/{case}", f"{root}/{case}", {}
    for name in ["forces.t", "forces_part1.t", "forces_part2.t", "forces_part3.t", "energy.t", "meanflow.t"]:
        mine = np.loadtxt(f"{run}/{name}", comments="%", ndmin=2)
        ref = np.loadtxt(f"{ref_dir}/{name}", comments="%", ndmin=2)
        if mine.shape != ref.shape:
            problems.append(f"{case}/{name}: {mine.shape} rows x columns vs FLUSI's {ref.shape}")
            continue
        if np.abs(mine[:, 0] - ref[:, 0]).max() > 1e-9:
            problems.append(f"{case}/{name}: row times differ from FLUSI's")
        result[name] = series_errors(mine, ref, GROUPS[ref.shape[1]])
    for t in ["000000", "000250"]:
        for name in ["mask", "usx", "usy", "usz", "vorabs"]:
            mine, ref = key_values(f"{run}/{name}_{t}.h5", name), reference(f"{ref_dir}/{name}_{t}.ref")
            result[f"{name}_{t}"] = field_errors(mine, ref)
    for name, r in result.items():
        flusi_max = max(flusi_max, r["flusi_rule_max_rel_error"])
        scaled_max = max(scaled_max, r["scaled_error"])
        print(f"{case} {name:16s} FLUSI rule {r['flusi_rule_max_rel_error']:.2e} "
              f"({r['values_over_1e-4']} of {r['values_judged']} values > 1e-4), scaled {r['scaled_error']:.2e}")
    summary["cases"][case] = result
summary["flusi_max_rel_error"] = flusi_max
summary["flusi_max_scaled_error"] = scaled_max
sys.exit(finish(summary, out, problems, scaled_max,
                f"flusi_max_rel_error (FLUSI's rule) {flusi_max:.3e}; flusi_max_scaled_error {scaled_max:.3e}"))
PY
