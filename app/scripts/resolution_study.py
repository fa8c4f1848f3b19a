#!/usr/bin/python3
"""The laminar resolution study (docs/results/reproduction.md): cycle-averaged thrust, lift, pitch moment and
aerodynamic power of the tethered bee at several grids, their change with dx, and an extrapolation
to dx -> 0. Each RUN_DIR holds a finished run's params_used.ini and forces_cycles.t (written by
`wingbeat post cycle-average forces.t`); the beats BEATS (default 2 3: the first beat holds the
impulsive start) are averaged.

The model is f(dx) = f0 + C dx^p. With the three finest grids it is solved exactly (p and f0 from
the three values); with all grids (four or more) it is fitted by least squares with p free. The
extrapolation is the three-grid f0; its uncertainty is the larger of |f0(3 grids) - f0(all grids)|
and Roache's grid convergence index on the two finest grids (safety factor 1.25).
The grids come from one base by `wingbeat case BASE.ini --resolution N --beats 3` (the rules the
study's runs follow: C_eta ~ dx^2, the sponge at its thickness in R, wing 4 dx), each run in its folder.
Usage: resolution_study.py [--beats FIRST LAST] RUN_DIR... > table.md
import math
import os
import sys

import numpy as np

args = sys.argv[1:]
first, last = 2, 3
if args[:1] == ["--beats"]:
    first, last, args = int(args[1]), int(args[2]), args[3:]
if len(args) < 3:
    sys.exit(__doc__)

QUANTITIES = [("Fx/mg", "thrust −Fx [mg]", -1.0), ("Fz/mg", "lift Fz [mg]", 1.0), ("My/mgR", "My [mgR]", 1.0),
              ("P_aero_W/kg", "P_aero [W/kg]", 1.0)]


def params(run):
    values = {}
    for line in open(os.path.join(run, "params_used.ini")):
        line = line.split(";")[0].strip()
        if "=" in line and not line.startswith("["):
            key, value = line.split("=", 1)
            values[key.strip()] = value.strip()
    return values


runs = []
for run in args:
    p = params(run)
    dx = float(p["xl"]) / int(p["nx"])
    head = open(os.path.join(run, "forces_cycles.t")).readline().lstrip("%").split()
    rows = np.loadtxt(os.path.join(run, "forces_cycles.t"), comments="%", ndmin=2)
    chosen = rows[(rows[:, 0] >= first) & (rows[:, 0] <= last)]
    if len(chosen) != last - first + 1:
        sys.exit(f"{run}: forces_cycles.t lacks beats {first}-{last}")
    runs.append((dx, int(p["nx"]), float(p["eps"]), {q: sign * chosen[:, head.index(q)].mean() for q, _, sign in QUANTITIES}))
runs.sort(key=lambda r: -r[0])  # coarse to fine


def three_grid(h, f):
    """f0, C, p of f = f0 + C h^p through three points (h descending), by bisection on p."""
    def residual(p):
        c = (f[0] - f[1]) / (h[0] ** p - h[1] ** p)
        return (f[1] - f[2]) - c * (h[1] ** p - h[2] ** p)
    lo, hi = 0.05, 8.0
    if residual(lo) * residual(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(lo) * residual(mid) <= 0:
            hi = mid
        else:
            lo = mid
    p = 0.5 * (lo + hi)
    c = (f[0] - f[1]) / (h[0] ** p - h[1] ** p)
    return f[2] - c * h[2] ** p, c, p


def least_squares(h, f):
    """f0, C, p minimising the squared misfit, p on a fine grid (f0, C linear for each p)."""
    best = None
    for p in np.linspace(0.1, 6.0, 5901):
        a = np.vstack([np.ones_like(h), h ** p]).T
        coef, res, *_ = np.linalg.lstsq(a, f, rcond=None)
        misfit = float(np.sum((a @ coef - f) ** 2))
        if best is None or misfit < best[3]:
            best = (coef[0], coef[1], p, misfit)
    return best


print("| grid | dx [R] | C_eta | " + " | ".join(label for _, label, _ in QUANTITIES) + " |")
print("|---|---|---|" + "---|" * len(QUANTITIES))
for dx, nx, eps, v in runs:
    print(f"| {nx} x {nx * 2 // 3} x {nx * 2 // 3} | 1/{round(1 / dx)} | {eps:g} | " +
          " | ".join(f"{v[q]:.4f}" for q, _, _ in QUANTITIES) + " |")
h = np.array([r[0] for r in runs])
rows = {"extrapolated (three finest grids)": [], "observed order p": [], "uncertainty": []}
for q, _, _ in QUANTITIES:
    f = np.array([r[3][q] for r in runs])
    exact = three_grid(h[-3:], f[-3:])
    fit = least_squares(h, f) if len(h) >= 4 else None
    if exact is None:
        # The changes shrink slower than any dx^p (p > 0.05): not in the asymptotic range.
        rows["extrapolated (three finest grids)"].append("none: no dx^p fits")
        rows["observed order p"].append("–")
        rows["uncertainty"].append("–")
        continue
    f0, c, p = exact
    r = h[-2] / h[-1]
    gci = 1.25 * abs(f[-1] - f[-2]) / (r ** p - 1)
    spread = abs(f0 - fit[0]) if fit else 0.0
    rows["extrapolated (three finest grids)"].append(f"{f0:.4f}" + (f" (all grids: {fit[0]:.4f}, p {fit[2]:.2f})" if fit else ""))
    rows["observed order p"].append(f"{p:.2f}")
    rows["uncertainty"].append(f"± {max(gci, spread):.4f}")
for name, cells in rows.items():
    print(f"| {name} | | | " + " | ".join(cells) + " |")
