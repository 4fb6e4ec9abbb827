"""Reading a sphflume gauges.csv (docs/outputs.md): '#' comment lines, a header, numeric rows; nan = dry."""
import os

import numpy as np


def read_gauges(run_dir):
    """The columns of RUN_DIR/gauges.csv by header name (t, eta_<gauge>, u_<gauge>_<height>, ...)."""
    with open(os.path.join(run_dir, "gauges.csv")) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = lines[0].strip().split(",")
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}
