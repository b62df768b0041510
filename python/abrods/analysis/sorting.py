"""A mixture's sorting: the purity of the trap (the share of one species among the rods at rest
in it), per run and its drift between two windows."""
from __future__ import annotations

import csv
import gzip
import os
from typing import Any, Mapping, Sequence

from .runs import params_of
from .stats import mean_se as stat


def species_of(row: Mapping[str, Any]) -> list[str]:
    """The species a summary row has rods at rest of (its n_rest_NAME_mean columns)."""
    names = [k[len("n_rest_"):-len("_mean")] for k in row
             if k.startswith("n_rest_") and k.endswith("_mean")]
    return names


def run_params(path: str) -> dict[str, str] | None:
    """A run's parameters from its file name, or None for a file that is not
    a run's summary (a note, abrods-sweep's temporary file)."""
    try:
        p = params_of(path)
    except ValueError:
        return None
    return p if "seed" in p else None


def window_purity(path: str, first: str, second: str) -> list[float | None]:
    """A run's purity over the middle and the last third of its time series
    (rods at rest summed over each third's samples), or None where a third
    held no rod at rest."""
    with gzip.open(path, "rt") as f:
        series = [(float(r["time[s]"]), float(r[f"n_rest_{first}[rods]"]),
                   float(r[f"n_rest_{second}[rods]"])) for r in csv.DictReader(f)]
    end = series[-1][0]
    out = []
    for lo, hi in ((end / 3, 2 * end / 3), (2 * end / 3, end)):
        a = sum(x for t, x, _ in series if lo < t <= hi)
        b = sum(y for t, _, y in series if lo < t <= hi)
        out.append(a / (a + b) if a + b > 0 else None)
    return out


def purity_drift(runs: Sequence[Mapping[str, Any]], first: str, second: str) -> dict[str, str]:
    """The purity's stationarity over the runs that kept their time series:
    the paired difference last third minus middle third, mean and SE over
    runs, and whether it is within the purity's own error bar."""
    diffs, lasts = [], []
    for r in runs:
        ts = r["_path"][:-len(".csv")] + ".ts.csv.gz"
        if not os.path.exists(ts):
            continue
        mid, last = window_purity(ts, first, second)
        if mid is not None and last is not None:
            diffs.append(last - mid)
            lasts.append(last)
    if len(diffs) < 2:
        return {}
    d, d_se = stat(diffs)
    _, last_se = stat(lasts)
    return {"purity_drift": f"{d:.3g}", "purity_drift_se": f"{d_se:.3g}",
            "purity_drift_within_error": str(abs(d) < last_se).lower()}
