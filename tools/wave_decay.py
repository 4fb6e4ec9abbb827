#!/usr/bin/python3
"""How fast a regular wave loses height along a flat bed in a run, as a decay rate and as the kinematic
viscosity that would cause it (the numerics' dissipation in one number).

usage: wave_decay.py --period T --depth d [--from X] [--to X] [--json OUT.json] RUN_DIR [RUN_DIR ...]

RUN_DIR holds run.json of a run whose gauges stand along a flat bed (such as cases/flat_wave_retention.toml);
each gauge's period height over the run's analysis window (run.json "gauges": x, period_height). Per run:
  - the spatial decay rate kappa [1/m] of H(x) = H(x0) exp(-kappa (x - x0)), fitted to ln H by least squares
    over the gauges between --from and --to, and its standard error;
  - the height lost per wavelength, 1 - exp(-kappa L);
  - the equivalent kinematic viscosity nu_eq = kappa c_g / (2 k^2): a linear wave in a fluid of viscosity nu
    over a free-slip bed loses amplitude at 2 nu k^2 in time, at any depth (the interior dissipation of the
    potential flow, Lamb 1932 section 348), and travels at the group velocity c_g (k and c_g from the linear
    dispersion relation at T and d).
Water's nu is 1e-6 m^2/s: a few 1e-4 is the numerics'.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from shoaling_report import group_speed, wavenumber


def decay(run_dir, period, depth, x_from, x_to):
    with open(os.path.join(run_dir, "run.json")) as f:
        run = json.load(f)
    pts = sorted((g["x"], g["period_height"]) for g in run["gauges"].values()
                 if x_from <= g["x"] <= x_to and g["period_height"] > 0.0)
    if len(pts) < 3:
        sys.exit(f"{run_dir}: {len(pts)} gauges with a period height between {x_from} and {x_to} m; at least 3 needed")
    x = np.array([p[0] for p in pts])
    lnh = np.log([p[1] for p in pts])
    A = np.vstack([np.ones_like(x), x]).T
    coef, res, *_ = np.linalg.lstsq(A, lnh, rcond=None)
    kappa = -coef[1]
    resid = lnh - A @ coef
    se = math.sqrt(float(resid @ resid) / (len(x) - 2) / float(((x - x.mean()) ** 2).sum()))
    k = wavenumber(2.0 * math.pi / period, depth)
    cg = group_speed(period, depth)
    L = 2.0 * math.pi / k
    return {"run": run_dir, "gauges": len(pts), "H_first": pts[0][1], "H_last": pts[-1][1],
            "kappa_per_m": kappa, "kappa_standard_error": se, "loss_per_wavelength": 1.0 - math.exp(-kappa * L),
            "nu_equivalent": kappa * cg / (2.0 * k * k), "wavelength": L, "group_velocity": cg,
            "wall_seconds": run.get("wall_seconds"), "particles": run.get("particles")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--period", type=float, required=True, help="wave period T [s]")
    ap.add_argument("--depth", type=float, required=True, help="still-water depth d [m]")
    ap.add_argument("--from", dest="x_from", type=float, default=-math.inf, help="first gauge's x to use [m]")
    ap.add_argument("--to", dest="x_to", type=float, default=math.inf, help="last gauge's x to use [m]")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("runs", nargs="+")
    o = ap.parse_args()
    rows = [decay(r, o.period, o.depth, o.x_from, o.x_to) for r in o.runs]
    print(f"T = {o.period} s, d = {o.depth} m: L = {rows[0]['wavelength']:.3f} m, c_g = {rows[0]['group_velocity']:.3f} m/s\n")
    print("| run | gauges | H first / last [m] | kappa [1/m] | loss per wavelength | nu_eq [m^2/s] | wall [s] |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        wall = f"{r['wall_seconds']:.0f}" if r["wall_seconds"] is not None else ""
        print(f"| {r['run']} | {r['gauges']} | {r['H_first']:.4f} / {r['H_last']:.4f} | {r['kappa_per_m']:.4f} "
              f"+- {r['kappa_standard_error']:.4f} | {100 * r['loss_per_wavelength']:.2f}% | {r['nu_equivalent']:.2e} | {wall} |")
    if o.json:
        with open(o.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
