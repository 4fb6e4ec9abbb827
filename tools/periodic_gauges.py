#!/usr/bin/python3
"""A regular-wave run's gauges against measured records of a few periods each (such as the Luth et al. 1994
submerged-bar records), harmonic by harmonic.

usage: periodic_gauges.py --data DIR --period T [--offset X0] [--harmonics 4] [--bounds] [--png OUT.png]
                          [--json OUT.json] RUN_DIR

RUN_DIR holds gauges.csv and run.json of a run (its gauge_window the analysis window); DIR holds one file per gauge named Exp_<x>m.txt (two columns,
time [s] and elevation [m], no header), x in the data's coordinates, x_data = x_tank + X0. For each gauge with
a data file at its x (within 5 cm):
  - the SPH series over the whole periods of T that end at the analysis window's end is fitted with
    the mean and `--harmonics` harmonics of 1/T by least squares: amplitudes a1, a2, a3;
  - the data's points (digitised from a figure, at uneven times) are fitted the same way at the period they
    repeat with best within T (1 +- 3%): the scale error of a digitised time axis (sphflume's
    paddle.wave.period_search does the same to the driving record);
  - the wave height H is max - min of each fitted period; the shape correlation is the largest correlation of
    the two fitted periods over all phase shifts (the data's time origin is not the run's), with that shift.
Prints a table; --json writes it; --png draws each gauge's period (data points folded onto it) and the
harmonic amplitudes along the flume. --bounds exits 1 unless: H within 10% of the data at every gauge up to the
bar crest's end (x_data <= 34 m), the shape correlation at least 0.9 everywhere, and the second harmonic's
amplitude within 25% of the data at the gauges behind the bar (x_data 35.7 and 37.3 m), where the free second
harmonic released on the bar's lee dominates.
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np

from gauges_csv import read_gauges


def fit(t, x, period, harmonics):
    """Mean and complex amplitudes A_n of x ~ mean + Re(sum A_n e^{i n w t}), and the rms residual."""
    w = 2.0 * math.pi / period
    cols = [np.ones_like(t)]
    for n in range(1, harmonics + 1):
        cols += [np.cos(n * w * t), np.sin(n * w * t)]
    a = np.column_stack(cols)
    c, *_ = np.linalg.lstsq(a, x, rcond=None)
    amps = np.array([complex(c[2 * n - 1], -c[2 * n]) for n in range(1, harmonics + 1)])
    return c[0], amps, float(np.sqrt(np.mean((a @ c - x) ** 2)))


def best_period(t, x, period, harmonics, search=0.03):
    trial = np.linspace(period * (1 - search), period * (1 + search), 601)
    return float(trial[np.argmin([fit(t, x, T, harmonics)[2] for T in trial])])


def one_period(amps, period, samples=200):
    """The fitted wave over one period, mean removed, at phase 0..1."""
    s = np.arange(samples) / samples
    return s, sum(np.real(a * np.exp(1j * 2.0 * math.pi * (n + 1) * s)) for n, a in enumerate(amps))


def shape_agreement(sph, data):
    """Largest correlation of two periodic series over circular shifts, and the shift (fraction of a period)."""
    best = (-2.0, 0)
    for k in range(len(sph)):
        r = np.corrcoef(sph, np.roll(data, k))[0, 1]
        if r > best[0]:
            best = (r, k)
    return best[0], best[1] / len(sph)


def data_files(folder):
    out = {}
    for p in glob.glob(os.path.join(folder, "Exp_*m.txt")):
        m = re.match(r"Exp_([0-9.]+)m\.txt", os.path.basename(p))
        if m:
            out[float(m.group(1))] = p
    return out


def compare(run, data_dir, period, offset, harmonics):
    with open(os.path.join(run, "run.json")) as f:
        j = json.load(f)
    window = j["gauge_window"]
    cols = read_gauges(run)
    t = cols["t"]
    files = data_files(data_dir)
    rows = []
    for name, g in sorted(j["gauges"].items(), key=lambda kv: kv[1]["x"]):
        xd = g["x"] + offset
        match = [k for k in files if abs(k - xd) < 0.05]
        if not match:
            continue
        # Whole periods ending at the window's end.
        n_per = math.floor((window[1] - window[0]) / period)
        sel = (t > window[1] - n_per * period) & (t <= window[1]) & np.isfinite(cols["eta_" + name])
        _, a_sph, _ = fit(t[sel], cols["eta_" + name][sel], period, harmonics)
        d = np.loadtxt(files[match[0]])
        td, ed = d[:, 0], d[:, 1]
        Td = best_period(td, ed, period, harmonics)
        _, a_dat, res = fit(td, ed, Td, harmonics)
        s, w_sph = one_period(a_sph, period)
        _, w_dat = one_period(a_dat, Td)
        r, shift = shape_agreement(w_sph, w_dat)
        rows.append({"gauge": name, "x_data": xd, "periods": n_per,
                     "H_sph": float(w_sph.max() - w_sph.min()), "H_data": float(w_dat.max() - w_dat.min()),
                     "a_sph": [float(abs(a)) for a in a_sph[:3]], "a_data": [float(abs(a)) for a in a_dat[:3]],
                     "data_period": Td, "data_residual": res, "correlation": float(r), "shift": float(shift),
                     "_fold": (td, ed, Td, a_dat, w_sph)})
    return rows, window


def within(rows):
    """The --bounds verdicts, one line each."""
    out = []
    for r in rows:
        if r["x_data"] <= 34.0 + 1e-9:
            e = r["H_sph"] / r["H_data"] - 1.0
            out.append((abs(e) <= 0.10, "%s: H %+.1f%% (bound 10%%)" % (r["gauge"], 100 * e)))
        out.append((r["correlation"] >= 0.9, "%s: shape correlation %.3f (bound 0.9)" % (r["gauge"], r["correlation"])))
        if any(abs(r["x_data"] - x) < 0.05 for x in (35.7, 37.3)):
            e = r["a_sph"][1] / r["a_data"][1] - 1.0
            out.append((abs(e) <= 0.25, "%s: second harmonic %+.1f%% (bound 25%%)" % (r["gauge"], 100 * e)))
    return out


def draw(rows, period, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(rows)
    fig, ax = plt.subplots(n + 1, 1, figsize=(7, 1.6 * (n + 1)), constrained_layout=True)
    for a, r in zip(ax, rows):
        td, ed, Td, a_dat, w_sph = r["_fold"]
        s = np.arange(len(w_sph)) / len(w_sph)
        # The data folded onto one period and shifted by the best shift, in the run's phase.
        ph = ((td / Td) + r["shift"]) % 1.0
        a.plot(ph * period, ed - np.mean(ed), ".", color="k", ms=3, label="data")
        a.plot(s * period, w_sph, "-", color="C0", label="SPH")
        a.set_ylabel("%s\neta [m]" % r["gauge"], fontsize=8)
        a.text(0.01, 0.8, "x = %.1f m: H %.4f / %.4f m, r %.3f" % (r["x_data"], r["H_sph"], r["H_data"], r["correlation"]),
               transform=a.transAxes, fontsize=7)
    ax[0].legend(fontsize=7, loc="upper right")
    ax[-2].set_xlabel("t within one period [s]")
    x = [r["x_data"] for r in rows]
    for h, c in zip(range(3), ("C0", "C1", "C2")):
        ax[-1].plot(x, [r["a_sph"][h] for r in rows], "-", color=c, label="SPH a%d" % (h + 1))
        ax[-1].plot(x, [r["a_data"][h] for r in rows], "o", color=c, ms=4, label="data a%d" % (h + 1))
    ax[-1].set_xlabel("x [m]")
    ax[-1].set_ylabel("harmonic amplitude [m]", fontsize=8)
    ax[-1].legend(fontsize=6, ncol=3)
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--period", type=float, required=True)
    ap.add_argument("--offset", type=float, default=0.0, help="x_data - x_tank [m]")
    ap.add_argument("--harmonics", type=int, default=4)
    ap.add_argument("--bounds", action="store_true")
    ap.add_argument("--png")
    ap.add_argument("--json")
    ap.add_argument("run")
    a = ap.parse_args()
    if not os.path.isdir(a.data):
        print("skipped: no data folder %s" % a.data)
        return 0
    rows, window = compare(a.run, a.data, a.period, a.offset, a.harmonics)
    if not rows:
        print("no gauge of %s has a data file in %s" % (a.run, a.data))
        return 1
    print("window %.1f-%.1f s, T = %g s, %d harmonics" % (window[0], window[1], a.period, a.harmonics))
    print("| gauge | x [m] | H SPH / data [m] | a1 SPH / data [mm] | a2 SPH / data [mm] | a3 SPH / data [mm] | shape correlation | data's period |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.1f | %.4f / %.4f (%+.1f%%) | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.3f | %.4f s |" % (
            r["gauge"], r["x_data"], r["H_sph"], r["H_data"], 100 * (r["H_sph"] / r["H_data"] - 1),
            1e3 * r["a_sph"][0], 1e3 * r["a_data"][0], 1e3 * r["a_sph"][1], 1e3 * r["a_data"][1],
            1e3 * r["a_sph"][2], 1e3 * r["a_data"][2], r["correlation"], r["data_period"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump([{k: v for k, v in r.items() if not k.startswith("_")} for r in rows], f, indent=1)
    if a.png:
        draw(rows, a.period, a.png)
    if a.bounds:
        verdicts = within(rows)
        for ok, line in verdicts:
            print(("ok   " if ok else "FAIL ") + line)
        return 0 if all(ok for ok, _ in verdicts) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
