#!/usr/bin/python3
"""After a SIGKILL: every snapshot particles.xdmf lists opens in particles.h5 with whole arrays, and
gauges.csv holds only whole rows at increasing times (the row being written at the kill may be cut off).
With --complete END INTERVAL (after the resumed run finished): gauges.csv holds one row every INTERVAL from 0
to END, none missing and none twice. usage: killed_run_check.py [--complete END INTERVAL] RUN_DIR. Exit 1
with the fault on stderr; prints the snapshots and rows found."""
import re
import sys

import h5py

args = sys.argv[1:]
complete = None
if args[0] == "--complete":
    complete = (float(args[1]), float(args[2]))
    args = args[3:]
run = args[0]
with open(f"{run}/particles.xdmf") as f:
    listed = re.findall(r"particles\.h5:/?(snapshot_\d+)/position", f.read())
if not listed:
    sys.exit("particles.xdmf lists no snapshot")
with h5py.File(f"{run}/particles.h5", "r") as h:
    for g in listed:
        n = h[g]["x"].shape[0]
        for field in ("z", "u", "w", "rho", "p", "id", "kind"):
            if h[g][field].shape[0] != n:
                sys.exit(f"{g}/{field}: {h[g][field].shape[0]} values, x has {n}")
with open(f"{run}/gauges.csv") as f:
    lines = [l for l in f if not l.startswith("#")]
header = lines[0].rstrip("\n").split(",")
last = -1.0
for k, line in enumerate(lines[1:], start=2):
    if not line.endswith("\n"):
        break  # the row being written when the process was killed: not a completed row
    cells = line.rstrip("\n").split(",")
    if len(cells) != len(header):
        sys.exit(f"gauges.csv line {k}: {len(cells)} cells, the header has {len(header)}")
    t = float(cells[0])
    if not t > last:
        sys.exit(f"gauges.csv line {k}: t = {t} after {last}")
    last = t
rows = [float(l.split(",")[0]) for l in lines[1:] if l.endswith("\n")]
if complete:
    end, dt = complete
    want = int(round(end / dt)) + 1
    if len(rows) != want or any(abs(t - k * dt) > 1e-6 for k, t in enumerate(rows)):
        sys.exit(f"gauges.csv: {len(rows)} rows, expected {want} at t = k * {dt} from 0 to {end}")
print(f"{len(listed)} snapshots, gauges.csv {len(rows)} rows to t = {last}")
