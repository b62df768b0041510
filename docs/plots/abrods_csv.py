"""Reads the CSVs abrods writes: columns by name without their [unit]."""
import csv

import numpy as np


def read(path):
    """Returns {name: np.array} with units stripped from the header: eta[1] -> eta."""
    with open(path, newline="") as f:
        rows = list(csv.reader(row for row in f if not row.startswith("#")))
    names = [h.split("[")[0].strip() for h in rows[0]]
    cols = {}
    for k, n in enumerate(names):
        vals = [r[k] for r in rows[1:]]
        try:
            cols[n] = np.array([float(v) for v in vals])
        except ValueError:
            cols[n] = np.array(vals)
    # abrods-sweep names a swept key as its flag: trap.theta is the angle.
    if "theta_deg" not in cols and "trap.theta" in cols:
        cols["theta_deg"] = cols["trap.theta"]
    return cols


def require(cols, names, path):
    missing = [n for n in names if n not in cols]
    if missing:
        raise SystemExit(f"{path}: no column {', '.join(missing)} (has {', '.join(cols)})")
