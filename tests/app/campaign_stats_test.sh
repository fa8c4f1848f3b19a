#!/usr/bin/env bash
# `wingbeat post campaign-stats` on a made-up campaign folder: a laminar run and three states
# (two of series A, one of series B), three realizations each, forces.t of 7 beats in FLUSI's 15
# columns with Fz = mg (c + 0.02 t + sin 2πt), so that beat k's mean is c + 0.02 (k − ½) exactly
# (the trapezoidal rule integrates the line exactly and the sine to round-off). Checks: every
# beat's Fz/mg in beats.csv; every state's box statistics in states.csv equal numpy's (percentiles
# by linear interpolation, sample σ) on those beats, with the one planted beat (+2 mg) as the
# outlier; a run cut short is left out and reported; plot_campaign.py draws both series; the
# campaign's statistics.ini gives the default beats; fewer beats (or none) do not replace the
# tables without --force; a bad state.ini is exit 2 naming the file and key.
# Usage: campaign_stats_test.sh WINGBEAT PYTHON
set -euo pipefail
exe=$1 python=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
forces() {  # forces C BEATS [BUMP_BEAT] > forces.t: BUMP_BEAT's mean raised by 2 mg (a smooth bump)
  awk -v c="$1" -v beats="$2" -v bump="${3:-0}" 'BEGIN {
    mg = 175e-6 * 9.81 / (1.225 * 0.0132^4 * 152^2); pi = 3.141592653589793
    printf "%% time Fx Fy Fz Fx_unst Fy_unst Fz_unst Mx My Mz Mx_unst My_unst Mz_unst Aero_Power Inert_power\n"
    for (i = 0; i <= 100 * beats; i++) { t = i / 100
      extra = (bump > 0 && t >= bump - 1 && t <= bump) ? 2 * (1 - cos(2 * pi * t)) : 0
      printf "%.8e %.15e 0 %.15e 0 0 0 0 0 0 0 0 0 %.15e 0\n", t, -0.5 * mg, mg * (c + 0.02 * t + sin(2 * pi * t) + extra), 13 + 0.1 * c }
  }'
}
c=$work/campaign
mkdir -p "$c/laminar"
forces 0.9 7 > "$c/laminar/forces.t"
body() {  # body C > body.t: 8 beats of a free flight with |Omega_b| = 50 C t + 30 sin 2 pi t, roll rate
  # 40 C t, pitch rate -20 C t, yaw rate 10 t, |u_b|/u_inf = 0.1 t, and a yaw of 170 + 5 t that the
  # file wraps to -180 .. 180 (as body.t does) past t = 2
  awk -v c="$1" 'BEGIN { pi = 3.141592653589793
    printf "%% time yaw pitch roll Omega_roll Omega_pitch Omega_yaw |Omega_b| |u_b| |u_b|/u_inf\n"
    for (i = 0; i <= 800; i++) { t = i / 100; yaw = 170 + 5 * t; if (yaw > 180) yaw -= 360
      printf "%.8e %.15e %.15e %.15e %.15e %.15e %.15e %.15e %.15e %.15e\n", t, yaw, -24.5 - 2 * c * t, 3 * t,
        40 * c * t, -20 * c * t, 10 * t, 50 * c * t + 30 * sin(2 * pi * t), 0.1246 * t, 0.1 * t }
  }'
}
state() {  # state NAME SERIES I LAMBDA C1 C2 C3 [BUMP_BEAT of the third]
  mkdir -p "$c/$1"
  printf '[State]\nseries=%s;\nintensity=%s;\nintegral_scale=%s;\n' "$2" "$3" "$4" > "$c/$1/state.ini"
  mkdir -p "$c/$1/r01" "$c/$1/r02" "$c/$1/r03"
  forces "$5" 7 > "$c/$1/r01/forces.t"
  forces "$6" 7 > "$c/$1/r02/forces.t"
  forces "$7" 7 "${8:-0}" > "$c/$1/r03/forces.t"
  body "$5" > "$c/$1/r01/body.t"; body "$6" > "$c/$1/r02/body.t"; body "$7" > "$c/$1/r03/body.t"
}
body 0.9 > "$c/laminar/body.t"
state A_I016 A 0.16 0.77 1.0 1.05 1.1
state A_I033 A 0.33 0.77 1.0 1.05 1.1 4  # beat 4 of r03: +2 mg, the outlier
state B_L032 B 0.33 0.32 0.95 1.0 1.02
mkdir -p "$c/A_I033/r04" && forces 1.0 4 > "$c/A_I033/r04/forces.t"  # cut short: 4 beats
"$exe" post campaign-stats "$c" > "$work/log"
grep -q "r04: beat 5 is not complete" "$work/log" && grep -q "1 run(s) left out" "$work/log" ||
  { cat "$work/log"; echo "FAIL: the run cut short"; exit 1; }
"$python" - "$c/stats" <<'PY'
import csv
import sys
import numpy as np
out = sys.argv[1]
beats = list(csv.DictReader(open(f"{out}/beats.csv")))
c = {"laminar": [0.9], "A_I016": [1.0, 1.05, 1.1], "A_I033": [1.0, 1.05, 1.1], "B_L032": [0.95, 1.0, 1.02]}
for row in beats:
    r = 0 if row["state"] == "laminar" else int(row["realization"][1:]) - 1
    k = int(row["beat"])
    expected = c[row["state"]][r] + 0.02 * (k - 0.5) + (2 if (row["state"], r, k) == ("A_I033", 2, 4) else 0)
    assert abs(float(row["Fz/mg"]) - expected) < 1e-9, (row, expected)
assert sorted({int(r["beat"]) for r in beats}) == [3, 4, 5, 6]
states = list(csv.DictReader(open(f"{out}/states.csv")))
checked = 0
for s in states:
    v = np.array([float(r[s["quantity"]]) for r in beats if r["state"] == s["state"]])
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    inside = v[(v >= q1 - 1.5 * (q3 - q1)) & (v <= q3 + 1.5 * (q3 - q1))]
    outliers = sorted(v[(v < q1 - 1.5 * (q3 - q1)) | (v > q3 + 1.5 * (q3 - q1))])
    mine = [float(x) for x in s["outliers"].split(";") if x]
    for name, value in [("median", med), ("q1", q1), ("q3", q3), ("mean", v.mean()),
                        ("std", v.std(ddof=1) if len(v) > 1 else 0.0), ("whisker_low", inside.min()),
                        ("whisker_high", inside.max())]:
        assert abs(float(s[name]) - value) <= 1e-8 * max(1.0, abs(value)), (s["state"], s["quantity"], name, s[name], value)
    assert int(s["N"]) == len(v) and np.allclose(mine, outliers, rtol=1e-5), (s, outliers)
    checked += 1
planted = [s for s in states if s["state"] == "A_I033" and s["quantity"] == "Fz/mg"][0]
assert planted["outliers"] and abs(float(planted["outliers"]) - (1.1 + 0.07 + 2)) < 1e-5, planted  # r03's beat 4
print(f"campaign-stats: {len(beats)} beats and {checked} state statistics as numpy; "
      f"A_I033 Fz: median {float(planted['median']):.4f}, the planted outlier {planted['outliers']}")
# free flight: beats 7-8 of a + b t average a + 7 b; the sine's beat means vanish
free = {(r["state"], r["quantity"]): r for r in csv.DictReader(open(f"{out}/free_flight_states.csv"))}
end = {(r["state"], r["quantity"]): r for r in csv.DictReader(open(f"{out}/free_flight_end.csv"))}
omega = list(csv.DictReader(open(f"{out}/free_flight_omega.csv")))
n_checked = 0
for state, cs in c.items():
    cs = np.array(cs)
    for q, values in [("Omega_abs_deg/s", 50 * 7 * cs), ("Omega_roll_deg/s", 40 * 7 * cs),
                      ("Omega_pitch_deg/s", -20 * 7 * cs), ("Omega_yaw_deg/s", 70 + 0 * cs), ("u_b/u_inf", 0.7 + 0 * cs)]:
        row = free[(state, q)]
        sd = values.std(ddof=1) if len(values) > 1 else 0.0
        assert int(row["N"]) == len(values), row
        for name, value in [("mean", values.mean()), ("std", sd), ("median", np.median(values))]:
            assert abs(float(row[name]) - value) <= 1e-9 * max(1.0, abs(value)), (state, q, name, row[name], value)
        n_checked += 1
    for q, value in [("delta_yaw_deg", 40.0), ("delta_pitch_deg", -16 * cs.mean()), ("delta_roll_deg", 24.0)]:
        assert abs(float(end[(state, q)]["mean"]) - value) < 1e-9, (state, q, end[(state, q)], value)
    at4 = [r for r in omega if r["state"] == state and abs(float(r["t"]) - 4.0) < 1e-12][0]
    assert abs(float(at4["mean_abs"]) - 200 * cs.mean()) < 1e-9, at4
    assert abs(float(at4["std_abs"]) - (200 * cs.std(ddof=1) if len(cs) > 1 else 0)) < 1e-9, at4
print(f"free flight: {n_checked} last-cycle statistics, the unwrapped end angles and the ensemble mean and "
      f"std of |Omega_b| at t = 4 as expected")
PY
"$python" "$here/../../app/scripts/plot_campaign.py" "$c/stats" > /dev/null
[ -s "$c/stats/campaign_A.png" ] && [ -s "$c/stats/campaign_B.png" ] && [ -s "$c/stats/states.md" ] &&
  [ -s "$c/stats/free_flight_omega.png" ] && [ -s "$c/stats/free_flight_last_cycles.png" ] && [ -s "$c/stats/free_flight.md" ] ||
  { ls "$c/stats"; echo "FAIL: figures or Markdown table missing"; exit 1; }
# The campaign's own beats (statistics.ini, written by `wingbeat campaign`) are the default, and
# tables with fewer beats never replace the ones there unasked (the data loss of issue 31).
before=$(wc -l < "$c/stats/beats.csv")
printf '[Statistics]\nbeats=1 2;\nlast_cycles=7 8;\n' > "$c/statistics.ini"
"$exe" post campaign-stats "$c" --out "$work/own" > "$work/own.log"
grep -q "beats 1-2, last cycles 7-8 (from $c/statistics.ini" "$work/own.log" &&
  [ "$(cut -d, -f3 "$work/own/beats.csv" | sort -u | tr '\n' ' ')" = "1 2 beat " ] ||
  { cat "$work/own.log"; head -3 "$work/own/beats.csv"; echo "FAIL: the campaign's stats_beats"; exit 1; }
set +e
"$exe" post campaign-stats "$c" > "$work/fewer.log" 2>&1; fewer=$?
"$exe" post campaign-stats "$c" --beats 9 10 > "$work/none.log" 2>&1; none=$?
set -e
[ "$fewer" -eq 2 ] && grep -q "holds $((before - 1)) beat rows, these statistics only" "$work/fewer.log" &&
  [ "$(wc -l < "$c/stats/beats.csv")" -eq "$before" ] ||
  { cat "$work/fewer.log"; echo "FAIL: fewer beats replaced the tables (exit $fewer)"; exit 1; }
[ "$none" -eq 2 ] && grep -q "no run has beats 9-10" "$work/none.log" && [ "$(wc -l < "$c/stats/beats.csv")" -eq "$before" ] ||
  { cat "$work/none.log"; echo "FAIL: no beat at all (exit $none)"; exit 1; }
"$exe" post campaign-stats "$c" --force > /dev/null
[ "$(wc -l < "$c/stats/beats.csv")" -lt "$before" ] || { echo "FAIL: --force did not replace the tables"; exit 1; }
rm "$c/statistics.ini"
sed -i 's/^intensity=0.16;/intensity=abc;/' "$c/A_I016/state.ini"
set +e
"$exe" post campaign-stats "$c" > "$work/bad.log" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "A_I016/state.ini:3: \[State\] intensity = 'abc'" "$work/bad.log" ||
  { cat "$work/bad.log"; echo "FAIL: a bad state.ini (exit $code)"; exit 1; }
echo "campaign-stats test passed"
