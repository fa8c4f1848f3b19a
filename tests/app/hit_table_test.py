#!/usr/bin/python3
"""The project's copy of the paper's Table I (verification/reference/hit_table1.csv) against itself:
T0 = Lambda/(I u_inf) and Re_lambda = I u_inf lambda/nu recomputed from the other printed columns,
each printed value taken as the interval its digits allow (0.33 means [0.325, 0.335]). A row is
self-consistent when the printed T0 and Re_lambda intervals meet the recomputed ones; the test
asserts that the file's self_consistent column says what the numbers say, so a transcription
error or a changed flag fails.
Usage: hit_table_test.py CSV"""
import csv
import sys

U_INF, NU = 1.246, 5.9204e-4


def interval(text):
    """[lo, hi] of a printed number: half a unit of its last printed digit either side."""
    digits = len(text.split(".")[1]) if "." in text else 0
    half = 0.5 * 10.0 ** (-digits)
    v = float(text)
    return v - half, v + half


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


table = rows(sys.argv[1])
failures = 0
print(f"{'series':6s} {'I':>5s} {'Lambda':>6s} {'T0 printed':>10s} {'T0 from I, Lambda':>20s} "
      f"{'Re printed':>10s} {'Re from I, lambda':>20s}  consistent")
for r in table:
    i_lo, i_hi = interval(r["I"])
    l_lo, l_hi = interval(r["Lambda"])
    m_lo, m_hi = interval(r["lambda"])
    t0 = (l_lo / (i_hi * U_INF), l_hi / (i_lo * U_INF))
    re = (i_lo * U_INF * m_lo / NU, i_hi * U_INF * m_hi / NU)
    t0p, rep = interval(r["T0"]), interval(r["Re_lambda"])
    meets = lambda a, b: a[0] <= b[1] and b[0] <= a[1]
    consistent = meets(t0, t0p) and meets(re, rep)
    flag = r["self_consistent"] == "yes"
    print(f"{r['series']:6s} {r['I']:>5s} {r['Lambda']:>6s} {r['T0']:>10s} {t0[0]:9.3f} .. {t0[1]:7.3f} "
          f"{r['Re_lambda']:>10s} {re[0]:9.1f} .. {re[1]:7.1f}  {'yes' if consistent else 'NO'}")
    if consistent != flag:
        failures += 1
        print(f"FAIL: row {r['series']} I = {r['I']} Lambda = {r['Lambda']}: the file says self_consistent="
              f"{r['self_consistent']}, the numbers say {'yes' if consistent else 'no'}")
print(f"hit table: {len(table)} rows, {sum(r['self_consistent'] == 'yes' for r in table)} self-consistent, "
      f"{failures} failures")
sys.exit(1 if failures else 0)
