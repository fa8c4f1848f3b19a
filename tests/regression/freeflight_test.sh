#!/usr/bin/env bash
# FLUSI free-flight regression: `wingbeat run` on FLUSI's own insects_flow_COIN_freeflight
# parameter file (a flat coin free in 6 DoF under gravity, 48³, AB2_rigid_solid; read in place
# from ../shared and run unchanged) at RANKS ranks, against FLUSI's references:
# rigidsolidsolver.t, insect_state.t, forces.t, forces_part1.t, ekin.t, energy.t, and the key
# values of mask, usx, usy, usz, ux, uy, uz at t = 0, 0.2, ..., 2.
#
# Rows are matched by their labels: both write the body's STATE(t_n+1) under the label t_n in
# rigidsolidsolver.t and insect_state.t (FLUSI's rigid_solid_time_step writes after its update;
# Wingbeat follows that file convention); loads, energies and fields carry their own time on
# both sides. Every FLUSI state and force row must find its Wingbeat row (both write one per
# step), ekin.t (every step on both sides) and energy.t are compared where both have a row. FLUSI's forces_part2/3.t
# (the coin has no wings) must be zero, and so must Wingbeat's (FLUSI's files, written for
# a colour the coin lacks).
# energy.t's penalization power (columns 18-21): FLUSI's AB2_rigid_solid computes the loads
# after the fluid step from the old level and writes the last of them, so its row at t_n+1
# holds the power at t_n; Wingbeat's row holds the power at its own time. A second run of the
# same file with itdrag=1 (energy.t every step) checks exactly that relation. Its "fluid"
# columns (2-9, u and ω weighted by 1 − χ) are measured but not asserted: FLUSI's
# AB2_rigid_solid does not redraw the mask for them, so it weights u(t_n+1) with χ drawn at
# STATE(t_n), one step behind Wingbeat's (the coin moves ~0.07 dx per step); the totals
# (columns 10-17) carry no mask and are asserted.
# Measures as in flow_test.sh (flusi_keys.py): FLUSI's rule, maximum `flusi_freeflight_max_rel_error`
# (target 1e-4), and the scaled error per vector, maximum `flusi_freeflight_max_scaled_error`
# (asserted <= 1e-4). Usage: freeflight_test.sh WINGBEAT RANKS MPIEXEC PYTHON SHARED_DIR JSON.
# Exit 77: shared data absent.
set -euo pipefail
exe=$1 ranks=$2 mpiexec=$3 python=$4 shared=$5 json=$6
case_dir="$shared/data/bumblebee/flusi_tests/insects_flow_COIN_freeflight"
[ -d "$case_dir" ] || { echo "no $case_dir: shared data absent, test skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
(cd "$work" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run "$case_dir/sphere_fall.ini" > log 2>&1) ||
  { cat "$work/log"; exit 1; }
echo "insects_flow_COIN_freeflight: run in $(($(date +%s) - start)) s"
mkdir "$work/every_step"
sed 's/^itdrag=.*/itdrag=1;/' "$case_dir/sphere_fall.ini" > "$work/every_step/sphere_fall.ini"
(cd "$work/every_step" && "$mpiexec" -np "$ranks" --oversubscribe "$exe" run sphere_fall.ini > log 2>&1) ||
  { cat "$work/every_step/log"; exit 1; }
"$python" - "$(cd "$(dirname "$0")" && pwd)" "$work" "$case_dir" "$json" "$ranks" <<'PY'
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[1])
from flusi_keys import field_errors, finish, key_values, reference, series_errors

run, ref_dir, out, ranks = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
load = lambda path: np.loadtxt(path, comments="%", ndmin=2)
# Column groups (1-based; time is column 0) judged together by the scaled measure.
STATE = [[1, 2, 3], [4, 5, 6], [7, 8, 9, 10], [11, 12, 13]]
GROUPS = {"rigidsolidsolver.t": STATE, "insect_state.t": STATE,
          "forces.t": [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12], [13], [14]],
          "forces_part1.t": [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12], [13], [14]],
          "ekin.t": [[1]], "energy.t": [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]]}
ALL_ROWS = {"rigidsolidsolver.t", "insect_state.t", "forces.t", "forces_part1.t"}
result, problems = {}, []
for name, groups in GROUPS.items():
    mine, ref = load(f"{run}/{name}"), load(f"{ref_dir}/{name}")
    if mine.shape[1] != ref.shape[1]:
        problems.append(f"{name}: {mine.shape[1]} columns vs FLUSI's {ref.shape[1]}")
        continue
    times = ref[:, 0].copy()
    row_of = {round(t, 9): i for i, t in enumerate(mine[:, 0])}
    pairs = [(row_of[round(t, 9)], i) for i, t in enumerate(times) if round(t, 9) in row_of]
    if name in ALL_ROWS and len(pairs) != len(times):
        problems.append(f"{name}: {len(times) - len(pairs)} of FLUSI's {len(times)} rows have no Wingbeat row")
    if len(pairs) < 10:
        problems.append(f"{name}: only {len(pairs)} rows in common")
        continue
    mine_rows = mine[[p[0] for p in pairs]]
    ref_rows = ref[[p[1] for p in pairs]].copy()
    ref_rows[:, 0] = mine_rows[:, 0]
    if name == "energy.t":  # fluid columns apart (not asserted), penalization power below
        fluid = series_errors(mine_rows[:, :9], ref_rows[:, :9], [[1, 2, 3, 4], [5, 6, 7, 8]])
        mine_rows = np.column_stack([mine_rows[:, 0], mine_rows[:, 9:17]])
        ref_rows = np.column_stack([ref_rows[:, 0], ref_rows[:, 9:17]])
        groups = [[1, 2, 3, 4], [5, 6, 7, 8]]
    result[name] = series_errors(mine_rows, ref_rows, groups)
    result[name]["rows_compared"] = len(pairs)
every, ref = load(f"{run}/every_step/energy.t"), load(f"{ref_dir}/energy.t")
row_of = {round(t, 9): i for i, t in enumerate(every[:, 0])}
pairs = [(row_of[round(t, 9)] - 1, i) for i, t in enumerate(ref[:, 0]) if i > 0 and round(t, 9) in row_of]
if len(pairs) != len(ref) - 1:
    problems.append(f"energy.t (itdrag=1): {len(ref) - 1 - len(pairs)} FLUSI rows without a Wingbeat row")
power = lambda a, rows: np.column_stack([a[rows, 0], a[rows][:, 17:21]])
result["energy.t penal_power, FLUSI's one step later"] = series_errors(
    power(every, [p[0] for p in pairs]), power(ref, [p[1] for p in pairs]), [[1, 2, 3, 4]])
for name in ("forces_part2.t", "forces_part3.t"):
    if np.abs(load(f"{ref_dir}/{name}")[:, 1:]).max() != 0.0:
        problems.append(f"FLUSI's {name} is not zero: a wing colour the coin should not have")
    mine = load(f"{run}/{name}")
    if np.abs(mine[:, 1:]).max() != 0.0 or len(mine) != len(load(f"{run}/forces_part1.t")):
        problems.append(f"Wingbeat's {name} is not zero on every row of forces_part1.t")
saves = [f"{int(round(1000 * t)):06d}" for t in np.arange(0.0, 2.0001, 0.2)]
for t in saves:
    for name in ["mask", "usx", "usy", "usz", "ux", "uy", "uz"]:
        result[f"{name}_{t}"] = field_errors(key_values(f"{run}/{name}_{t}.h5", name),
                                             reference(f"{ref_dir}/{name}_{t}.ref"))
print(f"energy.t fluid columns (FLUSI's mask one step old; not asserted): FLUSI rule "
      f"{fluid['flusi_rule_max_rel_error']:.2e}, scaled {fluid['scaled_error']:.2e}")
flusi_max = max(r["flusi_rule_max_rel_error"] for r in result.values())
scaled_max = max(r["scaled_error"] for r in result.values())
for name, r in result.items():
    print(f"{name:20s} FLUSI rule {r['flusi_rule_max_rel_error']:.2e} ({r['values_over_1e-4']} of "
          f"{r['values_judged']} values > 1e-4), scaled {r['scaled_error']:.2e}")
summary = {"ranks": ranks, "case": "insects_flow_COIN_freeflight", "quantities": result,
           "flusi_freeflight_max_rel_error": flusi_max, "flusi_freeflight_max_scaled_error": scaled_max,
           "energy_fluid_columns_not_asserted": fluid}
sys.exit(finish(summary, out, problems, scaled_max,
                f"flusi_freeflight_max_rel_error (FLUSI's rule) {flusi_max:.3e}; scaled {scaled_max:.3e}"))
PY
