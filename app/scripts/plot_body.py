#!/usr/bin/python3
"""Plots a free flight from its body.t (Wingbeat's columns: time, yaw, pitch, roll in degrees,
the body-frame angular velocity Omega_b about the roll, pitch and yaw axes and |Omega_b| in
deg/s, |u_b|, |u_b|/u_inf): |Omega_b| and its components with the paper's laminar peak of about
470 deg/s (Engels et al. 2019, 1152 x 768 x 768), and the body angles."""
import argparse

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("run", metavar="RUN_DIR", help="a free-flight run folder (its body.t)")
parser.add_argument("png", metavar="OUT.png", help="the figure to write")
parser.add_argument("title", metavar="TITLE", nargs="?", default="Free-flying bumblebee, laminar inflow",
                    help="the figure's title (default: %(default)s)")
cli = parser.parse_args()

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, png, title = cli.run, cli.png, cli.title
d = np.loadtxt(f"{run}/body.t", comments="%", ndmin=2)
t = d[:, 0]
fig, (ax_w, ax_a) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
ax_w.plot(t, d[:, 7], "k", label=r"$|\Omega_b|$")
for col, name in [(4, "roll"), (5, "pitch"), (6, "yaw")]:
    ax_w.plot(t, d[:, col], lw=0.8, label=rf"$\Omega_{{b}}$ {name}")
ax_w.axhline(470.0, color="gray", ls="--", lw=0.8, label="paper, laminar peak ≈ 470 °/s")
ax_w.set_ylabel("body angular velocity [°/s]")
ax_w.legend(fontsize=8, ncol=3)
ax_w.grid(alpha=0.3)
for col, name in [(1, "yaw"), (2, "pitch"), (3, "roll")]:
    angle = np.degrees(np.unwrap(np.radians(d[:, col])))  # yaw 180° must not jump to −180°
    ax_a.plot(t, angle - angle[0], label=f"{name} − {d[0, col]:.1f}°")
ax_a.set_ylabel("body angle change [°]")
ax_a.set_xlabel("t [wing beats]")
ax_a.legend(fontsize=8)
ax_a.grid(alpha=0.3)
fig.suptitle(title)
fig.tight_layout()
fig.savefig(png, dpi=110)
print("wrote", png)
