#!/usr/bin/python3
"""Plots ε(t) = −dE/dt and 2νZ of the Re = 1600 Taylor–Green runs (tgv1600_N.t, written by the
taylor_green verification program) against the 512³ reference rows.
Usage: plot_tgv1600.py REFERENCE_CSV PNG tgv1600_64.t [tgv1600_128.t ...]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

reference, png, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
fig, ax = plt.subplots(figsize=(6, 4))
for run in runs:
    t, _, eps, eps_z = np.loadtxt(run, comments="%", unpack=True)
    label = run.rsplit("_", 1)[-1].removesuffix(".t") + "³"
    line, = ax.plot(t, eps, label=f"{label}: −dE/dt")
    ax.plot(t, eps_z, "--", color=line.get_color(), label=f"{label}: 2νZ")
# The project's own reference rows: '#' comments, then the header t,E,eps,Z.
ref = np.genfromtxt([r for r in open(reference) if r.strip() and r[0] != "#"], delimiter=",", names=True)
ax.plot(ref["t"], ref["eps"], "ko", label="512³ reference")
ax.set_xlim(0, max(np.loadtxt(r, comments="%")[-1, 0] for r in runs) + 0.5)
ax.set_xlabel("t")
ax.set_ylabel("ε")
ax.set_title("Taylor–Green vortex, Re = 1600")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
