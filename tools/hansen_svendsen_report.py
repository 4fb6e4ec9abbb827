#!/usr/bin/python3
"""Wave height and setup along the slope against Hansen & Svendsen (1979), from a sphflume run.

usage: hansen_svendsen_report.py [--toe 2.0] [--data FILE] [--png OUT.png] [--height period|zero_crossing] RUN_DIR
RUN_DIR holds the run.json of cases/hansen_svendsen_031041.toml or _061071.toml (its gauges' statistics;
--data the matching cases/data/hansen_svendsen_*.txt). The data's x is
measured from the toe of the slope (docs/cases.md); the tank's is from the
paddle, so x_data = x_tank - toe. SPH values are interpolated linearly between gauges to the data's x. --height period (the default) uses the mean max - min
over whole wave periods (run.json's period_height, or computed from gauges.csv over the analysis window for
runs that predate it); zero_crossing the mean zero-down-crossing height.
Prints the RMS error of H and of the mean water level, each normalised by the offshore (first) measured H,
over the data points the gauges cover, and the largest measured and SPH heights with their positions; for a
run with [breaking], where its model began to break waves (run.json's "breaking"), or the largest rate of
rise it saw against its onset when it never did.
"""
import argparse
import json
import math
import os

import numpy as np

from gauges_csv import read_gauges

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "cases", "data", "hansen_svendsen_031041.txt")


def period_heights_from_csv(run, names, window, period):
    """Mean max - min over whole periods of each gauge's eta inside the analysis window."""
    cols = read_gauges(run)
    t = cols["t"]
    sel = (t >= window[0]) & (t <= window[1])
    n = int(round(period / (t[1] - t[0])))
    out = []
    for name in names:
        e = cols["eta_" + name][sel]
        e = e[np.isfinite(e)]
        w = [e[b:b + n].max() - e[b:b + n].min() for b in range(0, len(e) - n + 1, n)]
        out.append(np.mean(w) if w else np.nan)
    return np.array(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--toe", type=float, default=2.0, help="x of the toe of the slope in the tank [m]")
    ap.add_argument("--data", default=DEFAULT_DATA)
    ap.add_argument("--png", default=None)
    ap.add_argument("--height", choices=["period", "zero_crossing"], default="period")
    ap.add_argument("--period", type=float, default=3.33, help="wave period [s] for --height period")
    ap.add_argument("--bounds", action="store_true",
                    help="exit 1 unless RMS(H) / H0 <= 0.10, RMS(setup) / H0 <= 0.05 and the largest H is within 5%% "
                         "of the measured one and within 0.25 m of its position")
    ap.add_argument("run")
    a = ap.parse_args()
    data = np.loadtxt(a.data)
    xd, hd, sd = data[:, 0], data[:, 1], data[:, 2]
    with open(os.path.join(a.run, "run.json")) as f:
        j = json.load(f)
    g = sorted(j["gauges"].values(), key=lambda v: v["x"])
    xs = np.array([v["x"] for v in g]) - a.toe
    if a.height == "zero_crossing":
        hs = np.array([v["wave_height"] for v in g])
    elif all("period_height" in v for v in g):
        hs = np.array([v["period_height"] for v in g])
    else:
        hs = period_heights_from_csv(a.run, [n for n, _ in sorted(j["gauges"].items(), key=lambda kv: kv[1]["x"])],
                                     j["gauge_window"], a.period)
    ms = np.array([v["mean"] for v in g])
    inside = (xd >= xs.min()) & (xd <= xs.max())
    h_i = np.interp(xd[inside], xs, hs)
    m_i = np.interp(xd[inside], xs, ms)
    h0 = hd[0]
    rms_h = math.sqrt(np.mean((h_i - hd[inside]) ** 2)) / h0
    rms_s = math.sqrt(np.mean((m_i - sd[inside]) ** 2)) / h0
    kb, ks = int(np.argmax(hd)), int(np.argmax(hs))
    print(f"run {j['scene']}: {j['wall_seconds']:.0f} s wall, {j['particle_steps_per_second']:.3g} particle-steps/s, "
          f"{j['particles']['fluid']} fluid particles")
    print(f"points compared: {int(inside.sum())} of {len(xd)} (x from the toe {xd[inside].min():.2f} to {xd[inside].max():.2f} m)")
    print(f"wave height: {a.height}")
    print(f"RMS(H) / H0 = {rms_h:.3f}   RMS(setup) / H0 = {rms_s:.4f}   (H0 = {h0:.4f} m, measured at x = {xd[0]:.2f} m)")
    print(f"largest H: measured {hd[kb]:.4f} m at x = {xd[kb]:.2f} m; SPH {hs[ks]:.4f} m at x = {xs[ks]:.2f} m")
    b = j.get("breaking")
    if b:
        rise = (f"the largest eta_t / sqrt(g h) {b['largest_rise_over_celerity']:.2f} at x = "
                f"{b['largest_rise_x'] - a.toe:.2f} m (onset {b['onset']:.2f})")
        where = f"waves broke from x = {b['break_x'] - a.toe:.2f} m" if b["broke"] else "no column broke"
        print(f"breaking model, t in [{b['window'][0]:.1f}, {b['window'][1]:.1f}] s: {where}; {rise}")
    print("| x from toe [m] | H data [m] | H SPH [m] | setup data [mm] | setup SPH [mm] |")
    print("|---|---|---|---|---|")
    for x, h, s, hh, mm in zip(xd[inside], hd[inside], sd[inside], h_i, m_i):
        print(f"| {x:.2f} | {h:.4f} | {hh:.4f} | {1000 * s:+.2f} | {1000 * mm:+.2f} |")
    if a.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        case = os.path.splitext(os.path.basename(a.data))[0].replace("ht_setup_", "").replace("hansen_svendsen_", "")
        ax1.plot(xd, hd, "ro", ms=4, label=f"Hansen & Svendsen (1979) {case}")
        ax1.plot(xs, hs, "b.-", label=f"sphflume {j['scene']}")
        ax1.set_ylabel("H [m]")
        ax1.legend(fontsize=8)
        ax1.grid(alpha=0.3)
        ax2.plot(xd, 1000 * sd, "ro", ms=4)
        ax2.plot(xs, 1000 * ms, "b.-")
        ax2.set_ylabel("mean water level [mm]")
        ax2.set_xlabel("x from the toe of the slope [m]")
        ax2.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
    if a.bounds:
        missed = []
        if not rms_h <= 0.10:
            missed.append(f"RMS(H) / H0 = {rms_h:.3f} > 0.10")
        if not rms_s <= 0.05:
            missed.append(f"RMS(setup) / H0 = {rms_s:.4f} > 0.05")
        if not abs(hs[ks] - hd[kb]) <= 0.05 * hd[kb]:
            missed.append(f"largest H {hs[ks]:.4f} m not within 5% of the measured {hd[kb]:.4f} m")
        if not abs(xs[ks] - xd[kb]) <= 0.25:
            missed.append(f"largest H at x = {xs[ks]:.2f} m, not within 0.25 m of the measured {xd[kb]:.2f} m")
        for m in missed:
            print("bound missed: " + m)
        if missed:
            raise SystemExit(1)
        print("bounds: all met")


if __name__ == "__main__":
    main()
