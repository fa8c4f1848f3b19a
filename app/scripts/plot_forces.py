#!/usr/bin/python3
"""Plots the aerodynamic loads of a tethered insect run from its forces.t (FLUSI's 15
columns): lift F_z, thrust −F_x (the bee faces −x, into the mean flow +x), side force F_y, and
the aerodynamic power; forces include the unsteady corrections when the run computed them.
Usage: plot_forces.py RUN_DIR OUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, png = sys.argv[1], sys.argv[2]
d = np.loadtxt(f"{run}/forces.t", comments="%", ndmin=2)
t = d[:, 0]
F = d[:, 1:4] + d[:, 4:7]  # penalization force + unsteady correction
power = d[:, 13]
fig, (ax_f, ax_p) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
ax_f.plot(t, F[:, 2], label="lift $F_z$")
ax_f.plot(t, -F[:, 0], label="thrust $-F_x$")
ax_f.plot(t, F[:, 1], label="side force $F_y$")
ax_f.set_ylabel("force [ρ R⁴ f²]")
ax_f.legend(fontsize=8)
ax_f.grid(alpha=0.3)
ax_p.plot(t, power, color="k")
ax_p.set_ylabel("aerodynamic power [ρ R⁵ f³]")
ax_p.set_xlabel("t [wing beats]")
ax_p.grid(alpha=0.3)
fig.suptitle("Tethered bumblebee, laminar inflow")
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
