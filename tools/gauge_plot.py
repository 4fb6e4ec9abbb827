#!/usr/bin/python3
"""The gauge records of one sphflume run: eta(t) per gauge, the analysis window shaded, its wave height.

usage: gauge_plot.py RUN_DIR [--out PNG]
RUN_DIR holds gauges.csv and run.json of a `sphflume run` of a scene with [[gauge]]s. Writes one PNG
(default RUN_DIR/gauges.png): a panel per gauge, in the scene's order, with the free-surface elevation over
the whole run on one scale, the analysis window (run.json's gauge_window) shaded and its mean level dashed.
Each panel's title: the gauge's name, x, the still-water depth there, and H and T, the mean
zero-down-crossing height and period over the window (run.json's "gauges"). The depth is read from the
scene file named in run.json (fluid.level less the bed at x) when that file is found from the current
folder and is still the one that ran (its fnv1a64 matches), and left out otherwise; a --set of fluid.level
or of the bed at run time is not seen. A run driven from a record ([paddle.wave] kind = "record") also draws the
record (record.csv) on its driving gauge's panel, with run.json's "record" agreement in the title, and a last
panel with the two records' spectra up to three times the record's peak frequency.
Prints one line, "plot: PNG", on stdout and exits 0; exits 2 with a message on stderr when gauges.csv or
run.json is missing or unreadable, or gauges.csv holds no gauge record.
Needs Debian's python3-matplotlib and python3-numpy.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from gauges_csv import read_gauges  # noqa: E402


def fail(message):
    print(f"gauge_plot.py: {message}", file=sys.stderr)
    sys.exit(2)


def fnv1a64(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def bed_points(tank, scene_dir):
    """The scene's bed as [(x, z), ...]: tank.bed, tank.bed_file (relative to the scene), or flat at z = 0."""
    if "bed" in tank:
        return [(float(x), float(z)) for x, z in tank["bed"]]
    if "bed_file" in tank:
        points = []
        with open(os.path.join(scene_dir, tank["bed_file"])) as f:
            for line in f:
                line = line.split("#", 1)[0].replace(",", " ").replace(";", " ").split()
                if line:
                    points.append((float(line[0]), float(line[1])))
        return points
    return [(0.0, 0.0), (float(tank["length"]), 0.0)]


def bed_at(points, x):
    for (x0, z0), (x1, z1) in zip(points, points[1:]):
        if x0 <= x <= x1:
            return z0 + (z1 - z0) * (x - x0) / (x1 - x0)
    return points[0][1] if x < points[0][0] else points[-1][1]


def still_water_depths(report):
    """{gauge: still-water depth [m]} from the scene file that ran; {} when it cannot be read or has changed."""
    try:
        import tomllib
    except ImportError:  # Python < 3.11
        return {}
    path = report.get("scene_file", "")
    try:
        with open(path, "rb") as f:
            data = f.read()
        if "fnv1a64:" + fnv1a64(data) != report.get("scene_file_hash"):
            return {}
        scene = tomllib.loads(data.decode("utf-8"))
        level = float(scene["fluid"]["level"])
        bed = bed_points(scene["tank"], os.path.dirname(path))
        return {name: level - bed_at(bed, g["x"]) for name, g in report.get("gauges", {}).items()}
    except (OSError, KeyError, TypeError, ValueError, IndexError, ZeroDivisionError, tomllib.TOMLDecodeError):
        return {}


def title(name, g, depth):
    parts = [name]
    if g is not None:
        parts.append(f"x = {g['x']:.2f} m")
    if depth is not None and depth > 0:
        parts.append(f"d = {depth:.3f} m")
    if g is not None:
        h = g.get("wave_height", float("nan"))
        parts.append(f"H = {h:.4f} m" + (f", T = {g['wave_period']:.2f} s" if g.get("wave_period") else ""))
    return "    ".join(parts)


def read_record_csv(path):
    """{t, eta_record, eta_sph} columns of record.csv, or None when there is none."""
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        head = f.readline().strip().split(",")
        rows = [[float(v) for v in line.split(",")] for line in f if line.strip()]
    return {h: [r[i] for r in rows] for i, h in enumerate(head)}


def draw_record_spectra(ax, record, fit):
    """Periodograms (Hann window) of the SPH gauge and the record over the compared window, up to 3 fp."""
    import numpy as np  # noqa: E402

    t = np.asarray(record["t"])
    dt = (t[-1] - t[0]) / (len(t) - 1)
    window = np.hanning(len(t))
    f = np.fft.rfftfreq(len(t), dt)
    scale = 2.0 * dt / np.sum(window ** 2)
    for key, style, label in (("eta_record", "C1-", "record"), ("eta_sph", "k-", "SPH")):
        x = np.asarray(record[key])
        ax.plot(f, scale * np.abs(np.fft.rfft((x - x.mean()) * window)) ** 2, style, lw=0.8, label=label)
    fp = 1.0 / fit["Tp_record"] if fit.get("Tp_record") else f[-1] / 3.0
    ax.set_xlim(0.0, 3.0 * fp)
    ax.set_yscale("log")
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("S [m^2/Hz]")
    ax.set_title(f"{fit['gauge']}: spectra over {fit['window'][0]:g}-{fit['window'][1]:g} s, to 3 fp; "
                 f"Hm0 SPH {fit['Hm0_sph']:.4f} m, record {fit['Hm0_record']:.4f} m; Tp {fit['Tp_sph']:.3f} / "
                 f"{fit['Tp_record']:.3f} s", loc="left", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def main():
    ap = argparse.ArgumentParser(description="eta(t) of every gauge of a sphflume run, one PNG.")
    ap.add_argument("run_dir", metavar="RUN_DIR", help="output folder of `sphflume run` (gauges.csv, run.json)")
    ap.add_argument("--out", metavar="PNG", default=None, help="the image to write [RUN_DIR/gauges.png]")
    a = ap.parse_args()
    for f in ("gauges.csv", "run.json"):
        if not os.path.isfile(os.path.join(a.run_dir, f)):
            fail(f"{os.path.join(a.run_dir, f)}: no such file (a run of a scene with [[gauge]]s writes it)")
    try:
        with open(os.path.join(a.run_dir, "run.json")) as f:
            report = json.load(f)
    except ValueError as e:
        fail(f"{os.path.join(a.run_dir, 'run.json')}: unreadable ({e})")
    try:
        cols = read_gauges(a.run_dir)
    except IndexError:  # a header and no rows
        fail(f"{os.path.join(a.run_dir, 'gauges.csv')}: no rows")
    except ValueError as e:
        fail(f"{os.path.join(a.run_dir, 'gauges.csv')}: unreadable ({e})")
    names = [c[4:] for c in cols if c.startswith("eta_")]
    if not names or "t" not in cols or len(cols["t"]) == 0:
        fail(f"{os.path.join(a.run_dir, 'gauges.csv')}: no gauge record (eta_<name> columns and rows)")
    stats = report.get("gauges", {})
    depths = still_water_depths(report)
    window = report.get("gauge_window")
    t = cols["t"]
    # A run driven from a record ([paddle.wave] kind = "record") compares its driving gauge with it.
    record_fit = report.get("record", {})
    record = read_record_csv(os.path.join(a.run_dir, "record.csv")) if record_fit else None

    rows = len(names) + (1 if record else 0)
    fig = plt.figure(figsize=(10, 1.2 + 1.75 * rows), layout="constrained")
    grid = fig.add_gridspec(rows, 1)
    first = fig.add_subplot(grid[0, 0])
    axes = [[first]] + [[fig.add_subplot(grid[i, 0], sharex=first, sharey=first)] for i in range(1, len(names))]
    import numpy as np  # noqa: E402  (only here: the gauge panels need no numpy)
    axes = np.array(axes, dtype=object)
    for ax, name in zip(axes[:, 0], names):
        g = stats.get(name)
        if window:
            ax.axvspan(window[0], window[1], color="C0", alpha=0.12, lw=0)
        ax.plot(t, cols["eta_" + name], "k-", lw=0.8)
        if record and record_fit.get("gauge") == name:
            ax.plot(record["t"], record["eta_record"], "-", color="C1", lw=0.8, alpha=0.9)
        if window and g and g.get("samples", 0) > 0 and math.isfinite(g["mean"]):
            ax.plot(window, [g["mean"], g["mean"]], "--", color="C3", lw=1.0)
        ax.axhline(0.0, color="0.5", lw=0.5)
        label = title(name, g, depths.get(name))
        if record and record_fit.get("gauge") == name:
            label += (f"; orange: the record (correlation {record_fit['correlation']:.3f}, "
                      f"RMS error / std {record_fit['rms_error_over_std']:.3f}, Hm0 {100 * record_fit['Hm0_error']:+.1f}%)")
        ax.set_title(label, loc="left", fontsize=9)
        ax.set_ylabel("eta [m]")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 0].set_xlim(t[0], t[-1])
    if record:
        draw_record_spectra(fig.add_subplot(grid[rows - 1, 0]), record, record_fit)
    scene = report.get("scene", os.path.basename(os.path.abspath(a.run_dir)))
    head = f"{scene}: free-surface elevation at the gauges"
    if window:
        head += (f"\nshaded: analysis window {window[0]:g}-{window[1]:g} s, its mean level dashed;"
                 " H, T: the mean zero-down-crossing height and period over it")
    if report.get("stability", "ok") != "ok":
        head += f"\nstopped: {report['stability']}"
    fig.suptitle(head, fontsize=10)
    out = a.out or os.path.join(a.run_dir, "gauges.png")
    if os.path.dirname(out):
        os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
