#!/usr/bin/python3
"""Wall pressure of a dam-break case against the digitised experiment, from sphflume runs.

usage: dam_break_pressure_report.py [--case lobovsky|buchner] [--data DIR] [--png OUT.png] RUN_DIR [RUN_DIR ...]
lobovsky: cases/dam_break_lobovsky.toml (H = 0.3 m; gauges.csv columns p_P1, p_P3, p_P4) against Lobovsky et
al. (2014) as digitised by pysph (folder dambreak_lobovsky_2014_pressure). buchner: cases/dam_break_buchner.toml
(H = 0.6 m; p_P1_020H, p_P1_027H) against Buchner (2002) as digitised by pysph (sensor at 0.2 H) and by
TrixiParticles (0.267 H) (folder dambreak_buchner_2002_pressure). The sources: docs/cases.md. --data DIR
gives the folder; by default it is looked for in the reference-data directory beside the repository
(../shared/data/<folder>), which is not part of it. Time is scaled to t sqrt(g/H) and pressure to
p / (rho g H), as the records are. Prints per sensor and run: the arrival (first reading above a threshold:
0.1 for Lobovsky, 0.2 for Buchner, over each record's noise before the impact), the largest reading, and the means over t sqrt(g/H) in [2.6, 3.2] (after the impact) and [3.5, 5.5] (the
quasi-static stage); with --png, plots the records over the data.
"""
import argparse
import os

import numpy as np

from gauges_csv import read_gauges

G, RHO = 9.81, 1000.0
# case: column height H [m], data folder under ../shared/data, (gauges.csv column, data file) per sensor, and
# the arrival threshold in rho g H: above the record's own noise before the impact (Lobovsky's baseline stays
# under 0.025, pysph's digitisation of Buchner's swings to +-0.16 there)
CASES = {
    "lobovsky": (0.3, "dambreak_lobovsky_2014_pressure",
                 [("p_P1", "pysph_lobovsky_p1.csv"), ("p_P3", "pysph_lobovsky_p3.csv"), ("p_P4", "pysph_lobovsky_p4.csv")], 0.1),
    "buchner": (0.6, "dambreak_buchner_2002_pressure",
                [("p_P1_020H", "pysph_buchner_exp_pressure.csv"), ("p_P1_027H", "trixi_exp_pressure_sensor_P1.csv")], 0.2),
}
WINDOWS = ((2.6, 3.2), (3.5, 5.5))


def arrival(t, p, threshold):
    wet = np.nonzero(p > threshold)[0]
    return t[wet[0]] if wet.size else float("nan")


def window_mean(t, p, t0, t1):
    inside = (t >= t0) & (t <= t1)
    return p[inside].mean() if inside.any() else float("nan")


def describe(label, t, p, threshold):
    means = " ".join(f"mean[{a}, {b}] {window_mean(t, p, a, b):.3f}" for a, b in WINDOWS)
    return f"  {label:28s} arrival {arrival(t, p, threshold):.3f}  peak {p.max():6.2f} at {t[np.argmax(p)]:.3f}  {means}"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--case", choices=sorted(CASES), default="lobovsky")
    ap.add_argument("--data", help="the data folder [../shared/data/<the case's>]")
    ap.add_argument("--png")
    a = ap.parse_args()
    H, folder, sensors, threshold = CASES[a.case]
    data_dir = a.data or os.path.join(here, "..", "..", "shared", "data", folder)
    records = [(run, read_gauges(run)) for run in a.runs]
    scale = np.sqrt(G / H)
    panels = []
    for column, data_file in sensors:
        name = column[2:]
        data = np.loadtxt(os.path.join(data_dir, data_file), delimiter=",", skiprows=1)
        data = data[np.argsort(data[:, 0], kind="stable")]
        print(f"{name} ({data_file})")
        print(describe("experiment (digitised)", data[:, 0], data[:, 1], threshold))
        runs = []
        for run, g in records:
            t, p = g["t"] * scale, g[column] / (RHO * G * H)
            print(describe(os.path.basename(os.path.normpath(run)), t, p, threshold))
            runs.append((run, t, p))
        panels.append((name, data, runs))
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(panels), 1, figsize=(8, 9), sharex=True)
        for ax, (name, data, runs) in zip(axes, panels):
            for run, t, p in runs:
                ax.plot(t, p, lw=0.6, label=os.path.basename(os.path.normpath(run)))
            ax.plot(data[:, 0], data[:, 1], "k.", ms=3, label="experiment (digitised)")
            ax.set_ylim(-0.5, 3.0)
            ax.set_ylabel(f"{name}: p / (rho g H)")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7, loc="upper left")
        axes[-1].set_xlabel("t sqrt(g / H)")
        axes[-1].set_xlim(2.0, 7.2)
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
        print("wrote", a.png)


if __name__ == "__main__":
    main()
