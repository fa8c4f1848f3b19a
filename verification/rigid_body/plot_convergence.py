#!/usr/bin/python3
"""Plots the rigid-body AB2 convergence (rigid_body_convergence.dat, written by the rigid_body
verification program) with a reference slope of 2. Usage: plot_convergence.py DAT PNG"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

data = np.loadtxt(sys.argv[1], comments="%")
dt, top, forced = data[:, 0], data[:, 1], data[:, 2]
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.loglog(dt, top, "o-", label="torque-free top vs Jacobi, |Ω(20) − Ω_exact|")
ax.loglog(dt, forced, "s-", label="forced body vs dopri5, max over 13 components")
ax.loglog(dt, top[0] * (dt / dt[0]) ** 2, "k--", label="slope 2")
ax.set_xlabel("dt")
ax.set_ylabel("error")
ax.set_title("Rigid body: variable-step AB2 (shared with the fluid)")
ax.legend(fontsize=8)
ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
