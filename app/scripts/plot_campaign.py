#!/usr/bin/python3
"""Box plots of a campaign's statistics as the paper draws them (Engels et al. 2019, Figs. 6 and 8):
the seven per-beat quantities (Fx, Fy, Fz in mg; Mx, My, Mz in mgR; P_aero in W/kg) against the
turbulence intensity I for series A and against the integral scale Lambda for series B, the
laminar reference's mean as a dashed line, outliers as diamonds. The boxes are those
`wingbeat post campaign-stats` computed (states.csv: median, quartiles, whiskers at 1.5 IQR,
outliers), drawn with matplotlib's bxp, not recomputed.
In free flight (free_flight_*.csv present), also as the paper's Fig. 9: |Omega_b|(t) per state with
the realizations as thin grey lines, the ensemble mean thick, +-std shaded and the laminar run dashed
(free_flight_omega.png), and the last cycles' mean Omega_b components as box plots against I
(free_flight_last_cycles.png).
Writes STATS_DIR/campaign_A.png and/or campaign_B.png (and the free-flight figures)."""
import argparse
import csv
import os
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("folder", metavar="STATS_DIR", help="the statistics folder of `wingbeat post campaign-stats`")
cli = parser.parse_args()

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

QUANTITIES = ["Fx/mg", "Fy/mg", "Fz/mg", "Mx/mgR", "My/mgR", "Mz/mgR", "P_aero_W/kg"]
LABELS = ["$F_x$ [mg]", "$F_y$ [mg]", "$F_z$ [mg]", "$M_x$ [mgR]", "$M_y$ [mgR]", "$M_z$ [mgR]", "$P_{aero}$ [W/kg]"]

folder = cli.folder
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


def free_flight(folder):
    """The free-flight figures; returns the files written."""
    path = os.path.join(folder, "free_flight_omega.csv")
    if not os.path.exists(path):
        return []
    mean = list(csv.DictReader(open(path)))
    each = list(csv.DictReader(open(os.path.join(folder, "free_flight_realizations.csv"))))
    boxes = list(csv.DictReader(open(os.path.join(folder, "free_flight_states.csv"))))
    names = [s for s in dict.fromkeys(r["state"] for r in mean) if s != "laminar"]
    lam = [(float(r["t"]), float(r["mean_abs"])) for r in mean if r["state"] == "laminar"]
    out = []
    if names:
        fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.6 * len(names)), sharex=True, squeeze=False)
        for ax, name in zip(axes[:, 0], names):
            for run in dict.fromkeys(r["realization"] for r in each if r["state"] == name):
                pts = [(float(r["t"]), float(r["abs"])) for r in each if r["state"] == name and r["realization"] == run]
                ax.plot(*zip(*pts), color="0.6", lw=0.6)
            rows = [r for r in mean if r["state"] == name]
            t = [float(r["t"]) for r in rows]
            m = [float(r["mean_abs"]) for r in rows]
            sd = [float(r["std_abs"]) for r in rows]
            ax.fill_between(t, [a - b for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)], color="C0", alpha=0.25,
                            label="mean ± σ")
            ax.plot(t, m, color="C0", lw=2.2, label=f"ensemble mean (N = {rows[0]['N']})")
            if lam:
                ax.plot(*zip(*lam), "k--", lw=1.0, label="laminar")
            ax.set_ylabel(r"$|\Omega_b|$ [°/s]")
            ax.set_title(f"{name}: I = {rows[0]['I']}, Λ = {rows[0]['Lambda']} R", fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="upper left")
        axes[-1, 0].set_xlabel("t [T]")
        fig.tight_layout()
        out.append(os.path.join(folder, "free_flight_omega.png"))
        fig.savefig(out[-1], dpi=110)
    series_a = [r for r in boxes if r["series"] == "A"]
    if series_a:
        quantities = [("Omega_roll_deg/s", "roll"), ("Omega_pitch_deg/s", "pitch"), ("Omega_yaw_deg/s", "yaw"),
                      ("Omega_abs_deg/s", r"$|\Omega_b|$")]
        positions = sorted({float(r["I"]) for r in series_a})
        width = 0.35 * (min(b - a for a, b in zip(positions, positions[1:])) if len(positions) > 1 else 0.2)
        fig, axes = plt.subplots(1, 4, figsize=(14, 3.6))
        laminar_last = {r["quantity"]: float(r["mean"]) for r in boxes if r["state"] == "laminar"}
        for ax, (q, label) in zip(axes, quantities):
            chosen = [r for r in series_a if r["quantity"] == q]
            ax.bxp([{"med": float(r["median"]), "q1": float(r["q1"]), "q3": float(r["q3"]),
                     "whislo": float(r["whisker_low"]), "whishi": float(r["whisker_high"]),
                     "fliers": [float(v) for v in r["outliers"].split(";") if v], "mean": float(r["mean"])}
                    for r in chosen], positions=[float(r["I"]) for r in chosen], widths=width, showmeans=True,
                   manage_ticks=False, flierprops={"marker": "D", "markersize": 4, "markerfacecolor": "none"},
                   meanprops={"marker": "+", "markeredgecolor": "k"})
            if q in laminar_last:
                ax.axhline(laminar_last[q], color="k", ls="--", lw=0.9)
            ax.set_xlim(positions[0] - 2 * width, positions[-1] + 2 * width)
            ax.set_xlabel("turbulence intensity $I$")
            ax.set_ylabel(f"{label}, last cycles [°/s]")
            ax.grid(alpha=0.3)
        fig.tight_layout()
        out.append(os.path.join(folder, "free_flight_last_cycles.png"))
        fig.savefig(out[-1], dpi=110)
    return out


wrote += free_flight(folder)
print("wrote " + ", ".join(wrote) if wrote else "plot_campaign: no state of series A or B")
