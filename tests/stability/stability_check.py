#!/usr/bin/python3
"""The verdict of one stability case from its run folder.

usage: stability_check.py --case NAME --expect finish|stop [--cause REGEX] [--closed] [--level-drift MM] RUN_DIR

finish: the run reached its end (status ok) with no particle taken out, its density within the watch's
band, and its energy bounded: the fluid's mechanical energy per unit mass, mean over the fluid of
|u|^2 / 2 + g z, never above its start by more than 1% of g times the tank height for a closed tank
(--closed: nothing does work on the water, so the energy may only fall), and its kinetic part never above
g times the tank height (no particle on average faster than a fall from the wall tops) for any tank.
stop: the stability watch stopped the run (status unstable) with a cause matching REGEX.
Either way no snapshot holds a non-finite value. --level-drift: the gauges' mean level over the last tenth
of the run within MM millimetres of that over the first tenth after 10% of the run.
Writes RUN_DIR/verdict.json (case, outcome, steps, simulated time, cause, wall time, largest density
deviations, energy growth, the faults found); prints one line; exits 1 when the expectation is not met.
"""
import argparse
import json
import math
import re
import sys

import h5py
import numpy as np


def energy(run, g, height):
    """Per snapshot: time, mean mechanical and kinetic energy per unit mass of the fluid; any non-finite."""
    out, nonfinite = [], []
    with h5py.File(f"{run}/particles.h5", "r") as h:
        for name in sorted(k for k in h.keys() if k.startswith("snapshot_")):
            s = h[name]
            fluid = s["kind"][:] == 0
            u, w, z = s["u"][:][fluid], s["w"][:][fluid], s["z"][:][fluid]
            for field in ("x", "z", "u", "w", "rho", "p"):
                if not np.all(np.isfinite(s[field][:])):
                    nonfinite.append(f"{name}/{field}")
            ek = float(np.mean(0.5 * (u * u + w * w)))
            out.append((float(s.attrs["time"]), ek + g * float(np.mean(z)), ek))
    return out, nonfinite


def level_drift(run, t_end):
    """Mean over the gauges of the mean level over [0.9, 1] t_end less that over [0.1, 0.2] t_end [m]."""
    with open(f"{run}/gauges.csv") as f:
        rows = [l for l in f if not l.startswith("#")]
    head = rows[0].strip().split(",")
    cols = [i for i, c in enumerate(head) if c.startswith("eta_")]
    data = np.array([[float(v) for v in r.strip().split(",")] for r in rows[1:]])
    t = data[:, 0]
    early = (t >= 0.1 * t_end) & (t <= 0.2 * t_end)
    late = t >= 0.9 * t_end
    return float(np.nanmean(data[late][:, cols]) - np.nanmean(data[early][:, cols]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", required=True)
    ap.add_argument("--expect", choices=["finish", "stop"], required=True)
    ap.add_argument("--cause", default="")
    ap.add_argument("--closed", action="store_true")
    ap.add_argument("--level-drift", type=float, default=None)
    ap.add_argument("--gravity", type=float, default=9.81)
    ap.add_argument("--height", type=float, required=True, help="the tank's height [m]")
    ap.add_argument("run")
    a = ap.parse_args()
    with open(f"{a.run}/run.json") as f:
        j = json.load(f)
    faults = []
    e, nonfinite = energy(a.run, a.gravity, a.height)
    faults += [f"non-finite {n}" for n in nonfinite]
    scale = a.gravity * a.height
    growth = max(x[1] for x in e) - e[0][1]
    kinetic = max(x[2] for x in e)
    verdict = {
        "case": a.case, "expected": a.expect, "status": j["status"], "steps": j["steps"],
        "simulated_time": j["simulated_time"], "cause": j["stability"], "wall_seconds": j["wall_seconds"],
        "particles": j["particles"]["total"], "density_fluid": j["density"]["fluid"]["max_deviation"],
        "density_walls": j["density"]["walls"]["max_deviation"], "removed": j["particles_removed"],
        "energy_growth": growth / scale, "kinetic_max": kinetic / scale, "snapshots": len(e),
    }
    if a.expect == "finish":
        if j["status"] != "ok":
            faults.append(f"did not finish: {j['stability']}")
        if j["particles_removed"]:
            faults.append(f"{j['particles_removed']} particles taken out")
        if a.closed and growth > 0.01 * scale:
            faults.append(f"the closed tank's energy grew by {growth / scale:.3g} g H")
        if kinetic > scale:
            faults.append(f"mean kinetic energy {kinetic / scale:.3g} g H")
        if a.level_drift is not None:
            drift = level_drift(a.run, j["simulated_time"])
            verdict["level_drift_mm"] = 1000 * drift
            if not abs(drift) * 1000 <= a.level_drift:
                faults.append(f"mean level drifted {1000 * drift:+.2f} mm")
    else:
        if j["status"] != "unstable":
            faults.append(f"expected the watch to stop it, status {j['status']}")
        elif not re.search(a.cause, j["stability"]):
            faults.append(f"stopped for another cause: {j['stability']}")
    verdict["outcome"] = "finished" if j["status"] == "ok" else "stopped"
    verdict["faults"] = faults
    with open(f"{a.run}/verdict.json", "w") as f:
        json.dump(verdict, f, indent=1)
    print(f"{a.case}: {verdict['outcome']} ({j['stability']}), {j['steps']} steps, {j['simulated_time']:.3g} s, "
          f"{j['wall_seconds']:.1f} s wall; energy growth {verdict['energy_growth']:+.2e} g H; "
          + ("; ".join(faults) if faults else "as expected"))
    if faults:
        sys.exit(1)


if __name__ == "__main__":
    main()
