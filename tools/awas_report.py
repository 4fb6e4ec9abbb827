#!/usr/bin/python3
"""Is the wave field of cases/awas_check.toml steady once the reflection is back? (active absorption in SPH)

usage: awas_report.py RUN_DIR [RUN_DIR ...]
For each run (its gauges.csv), the standard deviation of eta at every gauge over 6-11 s (the incident wave
before the reflection returns), 12-20 s and 22-30 s (after the wave reflected from the far wall has
reached the paddle once and twice), and the change between the last two windows: with absorption at the
paddle the standing wave in front of the wall is steady and the change small.
"""
import sys

import numpy as np

from gauges_csv import read_gauges

WINDOWS = [(6.0, 11.0), (12.0, 20.0), (22.0, 30.0)]


def main(runs):
    if not runs:
        sys.exit(__doc__)
    for run in runs:
        cols = read_gauges(run)
        t = cols["t"]
        for name in (c[4:] for c in cols if c.startswith("eta_")):
            e = cols["eta_" + name]
            s = [np.std(e[(t >= a) & (t < b)]) for a, b in WINDOWS]
            print(f"{run} {name}: std {s[0]:.4f} / {s[1]:.4f} / {s[2]:.4f} m over 6-11 / 12-20 / 22-30 s, "
                  f"change {100 * (s[2] / s[1] - 1):+.0f}%")


if __name__ == "__main__":
    main(sys.argv[1:])
