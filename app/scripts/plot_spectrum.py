#!/usr/bin/python3
"""Plots energy spectra (spectrum_NNNNNN.t: k, E(k) as a density, shell; written by a turbulence
run or by `wingbeat post spectrum`) on log axes with a k^(-5/3) line, and, where the folder has a
turbulence.t, marks the wavenumbers 1/Lambda, 1/lambda and 1/eta of its last row (integral,
Taylor and Kolmogorov scales; docs/guide/hit_precursor.md)."""
import argparse
import glob
import os
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("run", metavar="RUN_DIR|SPECTRUM.t", help="a run folder (its spectrum_*.t) or one spectrum file")
parser.add_argument("png", metavar="OUT.png", help="the figure to write")
parser.add_argument("title", metavar="TITLE", nargs="?", default="Energy spectra",
                    help="the figure's title (default: %(default)s)")
cli = parser.parse_args()

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, png, title = cli.run, cli.png, cli.title
files = [run] if os.path.isfile(run) else sorted(glob.glob(f"{run}/spectrum_*.t"))
if not files:
    sys.exit(f"no spectrum_*.t in {run}")
folder = os.path.dirname(run) if os.path.isfile(run) else run
fig, ax = plt.subplots(figsize=(7, 5))
colours = plt.cm.viridis(np.linspace(0, 1, len(files)))
for f, c in zip(files, colours):
    d = np.loadtxt(f, comments="%", ndmin=2)
    keep = (d[:, 0] > 0) & (d[:, 1] > 0)
    number = os.path.basename(f).rsplit("_", 1)[-1].split(".")[0]
    label = f"t = {int(number) / 1000.0:g}" if number.isdigit() else os.path.basename(f)
    ax.loglog(d[keep, 0], d[keep, 1], color=c, lw=1.0, label=label)
last = np.loadtxt(files[-1], comments="%", ndmin=2)
k = last[last[:, 0] > 0, 0]
e = last[last[:, 0] > 0, 1]
k0 = k[np.argmax(e)]
ref = np.array([k0, k[e > 1e-8 * e.max()][-1]])  # up to the last resolved shell
ax.loglog(ref, e.max() * (ref / k0) ** (-5.0 / 3.0), "k--", lw=0.8, label=r"$k^{-5/3}$")
statistics = os.path.join(folder or ".", "turbulence.t")
stats = np.loadtxt(statistics, comments="%", ndmin=2)[-1] if os.path.isfile(statistics) else None
if stats is not None:
    for value, name, style in [(stats[4], r"$1/\Lambda$", ":"), (stats[5], r"$1/\lambda$", "-."),
                               (stats[6], r"$1/\eta$", "--")]:
        if value > 0:
            ax.axvline(1.0 / value, color="gray", ls=style, lw=0.8, label=f"{name} = {1.0 / value:.3g}")
ax.set_ylim(e[e > 0].min() * 0.5, e.max() * 3)
ax.set_xlabel("k")
ax.set_ylabel("E(k)")
ax.set_title(title if stats is None else f"{title}\nRe_λ = {stats[8]:.1f}, k_max η = {stats[9]:.2f} at t = {stats[0]:g}")
ax.legend(fontsize=7, ncol=2)
ax.grid(alpha=0.3, which="both")
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"wrote {png}")
