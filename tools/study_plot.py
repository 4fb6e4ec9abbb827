#!/usr/bin/python3
"""Error against cost, and error against resolution, of a `sphflume study`.

usage: study_plot.py [--metric COLUMN ...] [--png-prefix PREFIX] STUDY_DIR

Reads STUDY_DIR/study.json (one row per run: the varied values, the run's cost, each reference's metrics as
"<reference>.<metric>") and writes:
  study_cost.png        |error| against wall seconds, log-log, one panel per metric; the Pareto front (the
                        runs no other run beats on both) joined and marked
  study_convergence.png (when particles.dx is varied) |error| against dx, log-log, with the observed order
                        of convergence: the slope of a least-squares line through log |error| against log dx
Prints, per metric, the Pareto front and the observed orders (the fit's and each successive pair's) as
markdown tables. The metrics by default: every column ending in rms_error_over_normal, rms_error_over_std,
height_error, wave_height_error, mean_error or arrival_relative_error (absolute values); --metric names
columns instead.
"""
import argparse
import json
import math
import os

DEFAULT_ENDINGS = (
    "rms_error_over_normal", "rms_error_over_std", "height_error", "wave_height_error", "mean_error",
    "arrival_relative_error",
)


def pareto(points):
    """The points (cost, error, label) no other point beats on both, by cost."""
    front, best = [], math.inf
    for c, e, lab in sorted(points):
        if e < best:
            front.append((c, e, lab))
            best = e
    return front


def fit_order(hs, es):
    """Least-squares slope of log e against log h, and the order of each successive pair (by h)."""
    pts = sorted((h, e) for h, e in zip(hs, es) if h > 0 and e > 0)
    if len(pts) < 2:
        return None, []
    xs = [math.log(h) for h, _ in pts]
    ys = [math.log(e) for _, e in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else None
    pairs = [((pts[i][0], pts[i + 1][0]), (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i])) for i in range(len(pts) - 1)]
    return slope, pairs


def plain_ticks(ax):
    """Log axes spanning less than a decade: a few plain tick labels instead of overlapping powers of ten."""
    from matplotlib.ticker import MaxNLocator, NullLocator, ScalarFormatter

    for axis, lims in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        if lims[0] > 0 and lims[1] / lims[0] < 10.0:
            axis.set_major_locator(MaxNLocator(4))
            axis.set_major_formatter(ScalarFormatter())
            axis.set_minor_locator(NullLocator())


def label(row, keys):
    return ", ".join(f"{k}={row[k]}" for k in keys)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--metric", action="append", default=None, help="a study.csv column to plot (repeatable)")
    ap.add_argument("--png-prefix", default=None, help="write PREFIX_cost.png and PREFIX_convergence.png instead")
    ap.add_argument("study")
    a = ap.parse_args()
    with open(os.path.join(a.study, "study.json")) as f:
        study = json.load(f)
    keys = [v["key"] for v in study["vary"]]
    rows = [r for r in study["runs"] if r.get("status") == "ok"]
    if not rows:
        print("no finished run in the study: nothing to plot")
        return
    columns = []
    for r in rows:
        for k in r:
            if k not in columns and isinstance(r[k], (int, float)):
                columns.append(k)
    metrics = a.metric or [c for c in columns if c.endswith(DEFAULT_ENDINGS)]
    metrics = [m for m in metrics if any(m in r for r in rows)]
    if not metrics:
        print("the study's runs have no error metrics (no [[reference]] in the scene): nothing to plot")
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    prefix = a.png_prefix or os.path.join(a.study, "study")
    n = len(metrics)
    ncol = min(n, 3)
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.4 * nrow), squeeze=False)
    for i, m in enumerate(metrics):
        ax = axes[i // ncol][i % ncol]
        pts = [(r["wall_seconds"], abs(r[m]), label(r, keys)) for r in rows if m in r and r["wall_seconds"] > 0]
        pts = [p for p in pts if p[1] > 0]
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o", color="0.6", ms=4)
        front = pareto(pts)
        ax.loglog([p[0] for p in front], [p[1] for p in front], "o-", color="C3", ms=5, label="Pareto front")
        # each run named by its varied values, the keys' last parts (dx=0.02, alpha=0.045)
        for c, e, lab in pts:
            short = ", ".join(part.split("=")[0].split(".")[-1] + "=" + part.split("=")[1] for part in lab.split(", ") if "=" in part)
            ax.annotate(short or lab, (c, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
        plain_ticks(ax)
        ax.set_title(m, fontsize=8)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("|error|")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        print(f"\n{m}: Pareto front (wall time, |error|)\n\n| run | wall [s] | abs error |\n|---|---|---|")
        for c, e, lab in front:
            print(f"| {lab} | {c:.1f} | {e:.4g} |")
    for j in range(n, nrow * ncol):
        axes[j // ncol][j % ncol].axis("off")
    fig.tight_layout()
    fig.savefig(prefix + "_cost.png", dpi=110)
    print(f"\nwrote {prefix}_cost.png")
    if "particles.dx" in keys:
        fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.4 * nrow), squeeze=False)
        others = [k for k in keys if k != "particles.dx"]
        for i, m in enumerate(metrics):
            ax = axes[i // ncol][i % ncol]
            groups = {}
            for r in rows:
                if m in r:
                    groups.setdefault(label(r, others), []).append((r["particles.dx"], abs(r[m])))
            for g, pts in sorted(groups.items()):
                pts.sort()
                slope, pairs = fit_order([p[0] for p in pts], [p[1] for p in pts])
                name = (g + ": " if g else "") + (f"order {slope:.2f}" if slope is not None else "")
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label=name)
                print(f"\n{m}{' (' + g + ')' if g else ''}: observed order " +
                      (f"{slope:.2f}" if slope is not None else "n/a") + " (least squares); successive pairs: " +
                      ", ".join(f"dx {h0:g}-{h1:g}: {o:.2f}" for (h0, h1), o in pairs))
            ax.set_title(m, fontsize=8)
            ax.set_xlabel("dx [m]")
            ax.set_ylabel("|error|")
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=7)
        for j in range(n, nrow * ncol):
            axes[j // ncol][j % ncol].axis("off")
        fig.tight_layout()
        fig.savefig(prefix + "_convergence.png", dpi=110)
        print(f"wrote {prefix}_convergence.png")


if __name__ == "__main__":
    main()
