#!/usr/bin/python3
"""The stability suite's verdict table (docs/stability.md) from the verdict.json its cases leave.

usage: stability_table.py BUILD/tests/stability
Prints a markdown table: case, outcome (as expected or not), steps, simulated time, cause, wall time,
largest density deviations (fluid, walls), energy growth and largest mean kinetic energy (both over g times
the tank height), and the faults when there are any.
"""
import glob
import json
import os
import sys


def main():
    rows = []
    for path in sorted(glob.glob(os.path.join(sys.argv[1], "*", "verdict.json"))):
        with open(path) as f:
            rows.append(json.load(f))
    print("| case | outcome | steps | simulated [s] | cause | wall [s] | max abs(rho - rho0) / rho0 fluid, walls | "
          "energy growth / g H | max mean kinetic / g H | faults |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for v in rows:
        expected = "as expected" if not v["faults"] else "NOT as expected"
        drift = f", level drift {v['level_drift_mm']:+.2f} mm" if "level_drift_mm" in v else ""
        print(f"| {v['case']} | {v['outcome']} ({expected}{drift}) | {v['steps']} | {v['simulated_time']:.4g} | "
              f"{v['cause']} | {v['wall_seconds']:.1f} | {100 * v['density_fluid']:.2f}%, {100 * v['density_walls']:.2f}% | "
              f"{v['energy_growth']:+.2e} | {v['kinetic_max']:.2e} | {'; '.join(v['faults'])} |")


if __name__ == "__main__":
    main()
