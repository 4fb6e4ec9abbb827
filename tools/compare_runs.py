#!/usr/bin/env python3
"""Compare two sphflume runs of one scene: their gauges.csv column by column and their last particle snapshot
by particle id (a run without gauges compares its snapshot only). Prints the largest differences as JSON; with the bounds given, exits 1 when one is passed.
Written for a run shared among MPI processes against the same run in one (docs/parallel.md).

Usage: compare_runs.py RUN_A RUN_B [--gauge-tolerance M] [--position-tolerance M]
"""
import argparse
import csv
import json
import math
import os
import sys

import h5py
import numpy as np


def gauges(folder):
    with open(f"{folder}/gauges.csv") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def last_snapshot(folder):
    with h5py.File(f"{folder}/particles.h5", "r") as f:
        name = sorted(f.keys(), key=lambda k: float(f[k].attrs["time"]))[-1]
        g = f[name]
        return float(g.attrs["time"]), {k: np.array(g[k]) for k in g.keys()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--gauge-tolerance", type=float, default=math.inf, help="largest |difference| of any gauge value")
    ap.add_argument("--position-tolerance", type=float, default=math.inf, help="largest |difference| of x or z [m]")
    o = ap.parse_args()
    out = {"gauge_rows": 0, "gauge_dry_mismatches": 0, "gauge_largest_difference": 0.0}
    if os.path.exists(f"{o.a}/gauges.csv") or os.path.exists(f"{o.b}/gauges.csv"):
        ha, ga = gauges(o.a)
        hb, gb = gauges(o.b)
        if ha != hb or ga.shape != gb.shape:
            sys.exit(f"the gauge files differ in their columns or rows: {ga.shape} and {gb.shape}")
        out["gauge_rows"] = int(ga.shape[0])
        out["gauge_dry_mismatches"] = int((np.isnan(ga) != np.isnan(gb)).sum())
        out["gauge_largest_difference"] = float(np.nanmax(np.abs(ga - gb))) if ga.size else 0.0
    ta, pa = last_snapshot(o.a)
    tb, pb = last_snapshot(o.b)
    if abs(ta - tb) > 1e-9 or not np.array_equal(pa["id"], pb["id"]):
        sys.exit(f"the last snapshots differ in time ({ta}, {tb}) or in their particles")
    out["snapshot_time"] = ta
    out["position_largest_difference"] = float(max(np.max(np.abs(pa["x"] - pb["x"])), np.max(np.abs(pa["z"] - pb["z"]))))
    print(json.dumps(out))
    bad = out["gauge_dry_mismatches"] > 0 or out["gauge_largest_difference"] > o.gauge_tolerance or \
        out["position_largest_difference"] > o.position_tolerance
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
