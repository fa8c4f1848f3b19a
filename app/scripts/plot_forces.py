#!/usr/bin/python3
"""Plots the aerodynamic loads of tethered insect runs from their forces.t (FLUSI's 15 columns):
lift F_z, thrust −F_x (the bee faces −x, into the mean flow +x), side force F_y in units of the
bee's weight mg (the paper's bee: 175 mg, R = 13.2 mm, f = 152 Hz, air 1.225 kg/m³, the
normalization of `wingbeat post cycle-average`), with the mg line, and the aerodynamic power in
W/kg; forces include the unsteady corrections when the run computed them. Where a folder holds
forces_cycles.t (`wingbeat post cycle-average forces.t`), each beat's mean is drawn as a bar
across the beat with a marker at its middle. Several runs (e.g.
turbulent and laminar inflow) share the axes; a label may follow the folder after '='.
"""
import argparse

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("runs", metavar="RUN_DIR[=LABEL]", nargs="+", help="a run folder (its forces.t), with a label")
parser.add_argument("png", metavar="OUT.png", help="the figure to write")
parser.add_argument("--title", default="Tethered bumblebee", help="the figure's title (default: %(default)s)")
cli = parser.parse_intermixed_args()

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

runs, png, title = cli.runs, cli.png, cli.title
mass, R, f, rho, g = 175e-6, 13.2e-3, 152.0, 1.225, 9.81
mg = mass * g / (rho * R**4 * f**2)  # in ρ R⁴ f²
w_per_kg = rho * R**5 * f**3 / mass  # 1 ρ R⁵ f³ of power, in W/kg
fig, (ax_l, ax_t, ax_p) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
for k, spec in enumerate(runs):
    folder, _, label = spec.partition("=")
    d = np.loadtxt(f"{folder}/forces.t", comments="%", ndmin=2)
    t = d[:, 0]
    F = (d[:, 1:4] + d[:, 4:7]) / mg  # penalization force + unsteady correction
    style = dict(color=f"C{k}", lw=1.0 if k else 1.3, label=label or folder)
    ax_l.plot(t, F[:, 2], **style)
    ax_t.plot(t, -F[:, 0], **style)
    ax_t.plot(t, F[:, 1], color=f"C{k}", lw=0.7, ls=":")
    ax_p.plot(t, d[:, 13] * w_per_kg, **style)
    # Each complete beat's mean, from `wingbeat post cycle-average forces.t` (forces_cycles.t,
    # already in mg and W/kg), as a bar across the beat with a marker at its middle.
    try:
        cycles = np.loadtxt(f"{folder}/forces_cycles.t", comments="%", ndmin=2)
    except OSError:
        cycles = np.empty((0, 25))
    for row in cycles:
        mid = 0.5 * (row[1] + row[2])
        for ax, value in ((ax_l, row[19]), (ax_t, -row[17]), (ax_p, row[23])):
            ax.hlines(value, row[1], row[2], color=f"C{k}", lw=2.2, alpha=0.6)
            ax.plot(mid, value, "o", color=f"C{k}", ms=4)
# The impulsive start's first instants (a spike of tens of mg) would squash the beats: the
# y ranges are those of t >= 0.05.
for ax in (ax_l, ax_t, ax_p):
    lo, hi = np.inf, -np.inf
    for line in ax.get_lines():
        x, y = line.get_data()
        keep = np.asarray(x) >= 0.05
        if keep.any():
            lo, hi = min(lo, np.min(np.asarray(y)[keep])), max(hi, np.max(np.asarray(y)[keep]))
    if np.isfinite(lo):
        pad = 0.05 * (hi - lo)
        ax.set_ylim(lo - pad, hi + pad)
ax_l.axhline(1.0, color="k", ls="--", lw=0.8, label="mg")
ax_l.set_ylabel("lift $F_z$ / mg")
ax_t.set_ylabel("thrust $-F_x$ (—), side $F_y$ (···) / mg")
ax_p.set_ylabel("aerodynamic power [W/kg]")
ax_p.set_xlabel("t [wing beats]")
for ax in (ax_l, ax_t, ax_p):
    ax.grid(alpha=0.3)
ax_l.legend(fontsize=8)
fig.suptitle(title)
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"wrote {png}")
