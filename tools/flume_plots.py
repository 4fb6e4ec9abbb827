#!/usr/bin/python3
"""Plots of sphflume gauge records: eta(t), u(t), w(t) per section, and std and skewness along the flume.

usage: flume_plots.py --out DIR [--from T0] [--to T1] [--labels A,B,...] RUN_DIR [RUN_DIR ...]
Each RUN_DIR holds gauges.csv and run.json of a run with [[gauge]]s (the runs are drawn side by side, named
by their scene or by --labels). Writes DIR/timeseries_<scene>.png (one row per gauge: eta, and u and w of its probes) and
DIR/std_skewness.png (std and skewness of eta against x, from run.json's analysis window).
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from gauges_csv import read_gauges  # noqa: E402


def timeseries(run, cols, scene, t0, t1, out):
    t = cols["t"]
    sel = (t >= t0) & (t <= t1)
    names = [c[4:] for c in cols if c.startswith("eta_")]
    fig, axes = plt.subplots(len(names), 3, figsize=(12, 1.9 * len(names)), sharex=True, squeeze=False)
    for r, name in enumerate(names):
        axes[r, 0].plot(t[sel], cols["eta_" + name][sel], "k-", lw=0.8)
        axes[r, 0].set_ylabel(f"{name}\neta [m]")
        for c, comp in ((1, "u"), (2, "w")):
            for key in (k for k in cols if k.startswith(f"{comp}_{name}_")):
                axes[r, c].plot(t[sel], cols[key][sel], lw=0.8, label=f"z_b + {key.rsplit('_', 1)[1]} m")
            axes[r, c].set_ylabel(f"{comp} [m/s]")
            if axes[r, c].lines:
                axes[r, c].legend(fontsize=7, loc="upper right")
            else:  # an elevation-only gauge
                axes[r, c].set_visible(False)
    for a in axes.flat:
        a.grid(alpha=0.3)
    for c in range(3):
        axes[-1, c].set_xlabel("t [s]")
    fig.suptitle(f"{scene}: gauges {t0:g}-{t1:g} s")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"timeseries_{scene}.png"), dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--from", dest="t0", type=float, default=None, help="default: the run's analysis window")
    ap.add_argument("--to", dest="t1", type=float, default=None)
    ap.add_argument("--labels", default=None, help="comma-separated names for the runs (default: their scenes)")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [None] * len(a.runs)
    if len(labels) != len(a.runs):
        ap.error(f"--labels names {len(labels)} runs, {len(a.runs)} given")
    os.makedirs(a.out, exist_ok=True)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for run, label in zip(a.runs, labels):
        with open(os.path.join(run, "run.json")) as f:
            j = json.load(f)
        label = label or j["scene"]
        win = j.get("gauge_window", [0.0, 1e9])  # [start, end] of the analysis window
        t0 = a.t0 if a.t0 is not None else win[0]
        t1 = a.t1 if a.t1 is not None else win[1]
        timeseries(run, read_gauges(run), label, t0, t1, a.out)
        g = sorted(j["gauges"].values(), key=lambda v: v["x"])
        x = [v["x"] for v in g]
        ax1.plot(x, [v["std"] for v in g], "o-", label=label)
        ax2.plot(x, [v["skewness"] for v in g], "o-", label=label)
    ax1.set_ylabel("std of eta [m]")
    ax2.set_ylabel("skewness of eta")
    ax2.set_xlabel("x from the paddle [m]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "std_skewness.png"), dpi=110)


if __name__ == "__main__":
    main()
