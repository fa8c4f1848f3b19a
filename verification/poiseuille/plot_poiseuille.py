#!/usr/bin/python3
"""Plots the three Poiseuille penalization studies with reference slopes, from the data files
the poiseuille program writes (columns: study ny C_eta K_eta err_penalized err_noslip steps).
Usage: plot_poiseuille.py OUT.png poiseuille_penalized.dat poiseuille_dx.dat poiseuille_ceta.dat"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

png, files = sys.argv[1], sys.argv[2:]
rows = np.vstack([np.loadtxt(f, comments="%", ndmin=2) for f in files])
fig, axes = plt.subplots(1, 3, figsize=(13, 4))


def slope(ax, x, y, p, label):
    ax.loglog(x, y[0] * (x / x[0]) ** p, "k--", lw=0.8, label=label)


pen = rows[rows[:, 0] == 0]
if len(pen):
    h = 1 / pen[:, 1]
    axes[0].loglog(h, pen[:, 4], "o-", label="vs exact penalized solution")
    slope(axes[0], h, pen[:, 4], 2, "slope 2")
    axes[0].set_title("C_η = 1e-2 fixed")
    axes[0].set_xlabel("dy")
dx = rows[rows[:, 0] == 1]
for k in sorted(set(dx[:, 3])):
    sel = dx[dx[:, 3] == k]
    h = 1 / sel[:, 1]
    axes[1].loglog(h, sel[:, 5], "o-", label=f"K_η = {k:g}")
if len(dx):
    sel = dx[dx[:, 3] == dx[0, 3]]
    slope(axes[1], 1 / sel[:, 1], sel[:, 5], 1, "slope 1")
    axes[1].set_title("C_η = (K_η dy)²/ν, vs no-slip")
    axes[1].set_xlabel("dy")
ce = rows[rows[:, 0] == 2]
if len(ce):
    axes[2].loglog(ce[:, 2], ce[:, 5], "o-", label="vs no-slip")
    slope(axes[2], ce[:, 2], ce[:, 5], 0.5, "slope 1/2")
    axes[2].set_title(f"ny = {int(ce[0, 1])} fixed")
    axes[2].set_xlabel("C_η")
for ax in axes:
    ax.set_ylabel("max relative error")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("Poiseuille flow between penalized walls (exponential AB2, sharp walls midway between points)")
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
