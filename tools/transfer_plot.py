#!/usr/bin/env python3
"""Plot a `sphflume transfer` study: Biesel's piston H/S against kd with the SPH points.

usage: transfer_plot.py transfer.csv transfer.png
Needs Debian's python3-matplotlib and python3-numpy.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def biesel_piston(kd):
    """Piston H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) (Biesel & Suquet 1951)."""
    return 2.0 * (np.cosh(2 * kd) - 1.0) / (np.sinh(2 * kd) + 2 * kd)


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return [r for r in rows if r["order"] == "1"]


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    rows = read(argv[1])
    kd = np.array([float(r["kd"]) for r in rows])
    s = np.array([float(r["S"]) for r in rows])
    h = np.array([float(r["H_sph"]) for r in rows])
    hp = np.array([float(r["H_paddle"]) for r in rows])
    grid = np.linspace(0.05, max(3.0, kd.max() * 1.1 if len(kd) else 3.0), 300)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(grid, biesel_piston(grid), "k-", label="Biesel piston H/S")
    ax.fill_between(grid, 0.95 * biesel_piston(grid), 1.05 * biesel_piston(grid), color="0.85", label="$\\pm$5 %")
    ax.plot(kd, h / s, "o", color="C0", label="SPH, mean over the gauge row")
    ax.plot(kd, hp / s, "s", mfc="none", color="C1", label="SPH, row fit extrapolated to the paddle")
    ax.set_xlabel("kd")
    ax.set_ylabel("H / S")
    ax.set_xlim(0, grid[-1])
    ax.set_ylim(0, 2.1)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)


if __name__ == "__main__":
    main(sys.argv)
