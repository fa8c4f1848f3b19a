#!/usr/bin/python3
"""Plots kinetic energy and dissipation of a run from its energy.t (FLUSI columns: time,
E_fluid, ..., diss_fluid at column 6, integrals over the box, divided here by the box volume
from the run's params_used.ini to give means), with −dE/dt from the energy, and the 512³ Taylor–Green
reference dissipation when its CSV is given."""
import argparse
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("run", metavar="RUN_DIR", help="a run folder (its energy.t and params_used.ini)")
parser.add_argument("png", metavar="OUT.png", help="the figure to write")
parser.add_argument("reference", metavar="REF.csv", nargs="?",
                    help="a reference dissipation, e.g. verification/reference/taylor_green_re1600.csv")
cli = parser.parse_args()

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, png = cli.run, cli.png


def box_volume(params):
    """xl*yl*zl from the [Geometry] section of params_used.ini."""
    lengths, section = {}, ""
    for line in open(params):
        line = line.split(";")[0].strip()
        if line.startswith("["):
            section = line
        elif section == "[Geometry]" and "=" in line:
            key, value = (x.strip() for x in line.split("=", 1))
            if key in ("xl", "yl", "zl"):
                lengths[key] = float(value.replace("d", "e").replace("D", "e"))
    if len(lengths) != 3:
        sys.exit(f"{params}: [Geometry] xl, yl, zl not all found")
    return lengths["xl"] * lengths["yl"] * lengths["zl"]


data = np.loadtxt(f"{run}/energy.t", comments="%", ndmin=2)
volume = box_volume(f"{run}/params_used.ini")
t, energy, diss = data[:, 0], data[:, 1] / volume, data[:, 5] / volume
fig, (ax_e, ax_d) = plt.subplots(1, 2, figsize=(10, 4))
ax_e.plot(t, energy)
ax_e.set_xlabel("t")
ax_e.set_ylabel("E = ½⟨|u|²⟩")
ax_e.set_title("kinetic energy")
ax_d.plot(t, diss, label="2ν Σ|k|²E_k (energy.t)")
ax_d.plot(t[1:-1], -(energy[2:] - energy[:-2]) / (t[2:] - t[:-2]), "--", label="−dE/dt")
if cli.reference:  # a bad path is an error
    ref = np.genfromtxt([r for r in open(cli.reference) if r.strip() and r[0] != "#"], delimiter=",", names=True)
    ax_d.plot(ref["t"], ref["eps"], "ko", label="512³ reference (TGV Re=1600)")
ax_d.set_xlim(0, t[-1] * 1.02)
ax_d.set_xlabel("t")
ax_d.set_ylabel("ε")
ax_d.set_title("dissipation")
ax_d.legend(fontsize=8)
for ax in (ax_e, ax_d):
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
