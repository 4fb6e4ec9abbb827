#!/usr/bin/env python3
"""Particles of a stretch of the flume at a few times, from a run's particles.h5: fluid coloured by its
horizontal velocity, walls in black, the still-water level and the gauges' positions as lines. For looking
at where and how a wave breaks.

usage: particle_snapshots.py RUN_DIR --times 22,22.25,22.5 --x 11.8,15.6 --z 0.45,0.85 --png OUT.png
       [--level 0.7] [--marks 12.38,13.26]
"""
import argparse
import os

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def floats(text):
    return [float(v) for v in text.split(",") if v]


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("run")
    a.add_argument("--times", type=floats, required=True, help="simulated times [s]; the nearest snapshot each")
    a.add_argument("--x", type=floats, required=True, help="x range [m]")
    a.add_argument("--z", type=floats, required=True, help="z range [m]")
    a.add_argument("--level", type=float, help="still-water level [m], drawn as a line")
    a.add_argument("--marks", type=floats, default=[], help="x of vertical lines (gauges) [m]")
    a.add_argument("--png", required=True)
    o = a.parse_args()
    f = h5py.File(os.path.join(o.run, "particles.h5"), "r")
    keys = sorted(f.keys())
    snap_t = [float(f[k].attrs["time"]) for k in keys]
    fig, axs = plt.subplots(len(o.times), 1, figsize=(12, 2.2 * len(o.times)), squeeze=False)
    for ax, t in zip(axs[:, 0], o.times):
        k = min(range(len(keys)), key=lambda i: abs(snap_t[i] - t))
        g = f[keys[k]]
        x, z, kind, u = g["x"][:], g["z"][:], g["kind"][:], g["u"][:]
        m = (x > o.x[0]) & (x < o.x[1])
        fl, wa = m & (kind == 0), m & (kind != 0)
        sc = ax.scatter(x[fl], z[fl], s=1, c=u[fl], cmap="coolwarm", vmin=-1, vmax=1)
        ax.scatter(x[wa], z[wa], s=1, c="k")
        for xm in o.marks:
            ax.axvline(xm, lw=0.4, c="g")
        if o.level is not None:
            ax.axhline(o.level, lw=0.4, c="b")
        ax.set_xlim(*o.x)
        ax.set_ylim(*o.z)
        ax.set_aspect("equal")
        ax.set_title(f"t = {snap_t[k]:.2f} s", fontsize=8)
    fig.colorbar(sc, ax=axs[:, 0].tolist(), shrink=0.6, label="u [m/s]")
    fig.savefig(o.png, dpi=90)
    print(o.png)


if __name__ == "__main__":
    main()
