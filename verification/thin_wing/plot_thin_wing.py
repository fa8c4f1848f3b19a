#!/usr/bin/python3
"""Plots the thin-wing study from the files `thin_wing --data PREFIX` writes: the wing's force
(F + F_unst) against time for every grid, and the window-mean errors against dx with a slope
1.5 guide (the paper's order). Usage: plot_thin_wing.py PREFIX OUT.png"""
import glob
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

prefix, png = sys.argv[1], sys.argv[2]
fig, axes = plt.subplots(1, 4, figsize=(17, 4))
runs = sorted(glob.glob(f"{prefix}_n*.t"), key=lambda f: int(re.search(r"_n(\d+)\.t$", f).group(1)))
for f in runs:
    n = int(re.search(r"_n(\d+)\.t$", f).group(1))
    d = np.loadtxt(f, comments="%", ndmin=2)
    for c in range(3):
        axes[c].plot(d[:, 0], d[:, 1 + c], label=f"{n}³")
for c, name in enumerate("xyz"):
    axes[c].set_xlabel("t / T")
    axes[c].set_title(f"wing force F_{name} (F + F_unst)")
    axes[c].grid(alpha=0.3)
axes[0].legend(fontsize=8)
e = np.loadtxt(f"{prefix}_errors.t", comments="%", ndmin=2)
for c, name in enumerate("xyz"):
    axes[3].loglog(e[:, 0], e[:, 2 + c], "o-", label=f"ε_{name}")
axes[3].loglog(e[:, 0], e[-1, 3:].max() * (e[:, 0] / e[-1, 0]) ** 1.5, "k--", lw=0.8, label="slope 1.5")
axes[3].set_xlabel("dx / R")
axes[3].set_title("window-mean error vs finest grid")
axes[3].legend(fontsize=8)
axes[3].grid(alpha=0.3, which="both")
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
