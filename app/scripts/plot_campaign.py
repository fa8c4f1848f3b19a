#!/usr/bin/python3
"""Box plots of a campaign's statistics as the paper draws them (Engels et al. 2019, Figs. 6 and 8):
the seven per-beat quantities (Fx, Fy, Fz in mg; Mx, My, Mz in mgR; P_aero in W/kg) against the
turbulence intensity I for series A and against the integral scale Lambda for series B, the
laminar reference's mean as a dashed line, outliers as diamonds. The boxes are those
`wingbeat post campaign-stats` computed (states.csv: median, quartiles, whiskers at 1.5 IQR,
outliers), drawn with matplotlib's bxp, not recomputed.
Usage: plot_campaign.py STATS_DIR   (writes STATS_DIR/campaign_A.png and/or campaign_B.png)"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

QUANTITIES = ["Fx/mg", "Fy/mg", "Fz/mg", "Mx/mgR", "My/mgR", "Mz/mgR", "P_aero_W/kg"]
LABELS = ["$F_x$ [mg]", "$F_y$ [mg]", "$F_z$ [mg]", "$M_x$ [mgR]", "$M_y$ [mgR]", "$M_z$ [mgR]", "$P_{aero}$ [W/kg]"]

if len(sys.argv) != 2:
    sys.exit(__doc__)
folder = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(folder, "states.csv"))))
if not rows:
    sys.exit(f"plot_campaign: {folder}/states.csv holds no state")
laminar = {r["quantity"]: float(r["mean"]) for r in rows if r["state"] == "laminar"}
wrote = []
for series, key, xlabel in [("A", "I", "turbulence intensity $I$"), ("B", "Lambda", r"integral scale $\Lambda$ [R]")]:
    chosen = [r for r in rows if r["series"] == series]
    if not chosen:
        continue
    positions = sorted({float(r[key]) for r in chosen})
    width = 0.35 * (min(b - a for a, b in zip(positions, positions[1:])) if len(positions) > 1 else 0.2)
    fig, axes = plt.subplots(2, 4, figsize=(14, 6.5))
    for ax, quantity, label in zip(axes.flat, QUANTITIES, LABELS):
        boxes, where = [], []
        for r in chosen:
            if r["quantity"] != quantity:
                continue
            fliers = [float(v) for v in r["outliers"].split(";") if v]
            boxes.append({"med": float(r["median"]), "q1": float(r["q1"]), "q3": float(r["q3"]),
                          "whislo": float(r["whisker_low"]), "whishi": float(r["whisker_high"]), "fliers": fliers,
                          "mean": float(r["mean"]), "label": r["state"]})
            where.append(float(r[key]))
        ax.bxp(boxes, positions=where, widths=width, showmeans=True, manage_ticks=False,
               flierprops={"marker": "D", "markersize": 4, "markerfacecolor": "none"},
               meanprops={"marker": "+", "markeredgecolor": "k"})
        if quantity in laminar:
            ax.axhline(laminar[quantity], color="k", ls="--", lw=0.9, label="laminar")
        ax.set_ylabel(label)
        ax.set_xlabel(xlabel)
        ax.set_xlim(positions[0] - 2 * width, positions[-1] + 2 * width)
        ax.grid(alpha=0.3)
    axes.flat[-1].axis("off")
    n = {r["state"]: r["N"] for r in chosen}
    axes.flat[-1].text(0.0, 0.5, f"series {series}\n" + "\n".join(f"{s}: N = {v}" for s, v in sorted(n.items())) +
                       "\n\nbox: quartiles, line: median, +: mean\nwhiskers: 1.5 IQR, ◇: outliers\n-- laminar",
                       va="center", fontsize=9)
    fig.tight_layout()
    png = os.path.join(folder, f"campaign_{series}.png")
    fig.savefig(png, dpi=110)
    wrote.append(png)
print("wrote " + ", ".join(wrote) if wrote else "plot_campaign: no state of series A or B")
