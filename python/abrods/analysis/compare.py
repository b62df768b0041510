"""Two sweeps, or two windows of one sweep, point by point: each run's mean over a window of
its time series, and the difference of two points' means with its z."""
from __future__ import annotations

import glob
import math
import os
from typing import Mapping, Sequence

from .runs import params_of, point_kept, series_of


def window_mean(path: str, t0: float, t1: float, column: str) -> float | None:
    xs = [x for t, x in series_of(path, column) if t0 < t <= t1]
    return sum(xs) / len(xs) if xs else None


def runs_of(workdir: str, only: Mapping[str, set[str]], t0: float, t1: float, column: str,
            need: tuple[float, float] | None = None,
            ignore: Sequence[str] = ()) -> dict[tuple[tuple[str, str], ...], dict[str, float]]:
    """point (its parameters but the seed and the ignored keys, as a sorted tuple) ->
    {seed: window mean}; with need = (t0, t1), only runs that also have samples in that
    window."""
    out, seen = {}, {}
    for path in sorted(glob.glob(os.path.join(workdir, "*.ts.csv.gz"))):
        if not os.path.exists(path[:-len(".ts.csv.gz")] + ".csv"):
            continue  # a run under way: its series is not final
        p = params_of(path)
        seed = p.pop("seed", None)  # the rest is the run's point, as point_of reads it
        if not point_kept(p, only):
            continue
        for k in ignore:
            if k in p:
                seen.setdefault(k, set()).add(p.pop(k))
        m = window_mean(path, t0, t1, column)
        if need is not None and window_mean(path, *need, column) is None:
            continue
        if m is not None:
            out.setdefault(tuple(sorted(p.items())), {})[seed] = m
    for k, values in seen.items():
        if len(values) > 1:
            raise ValueError(f"--ignore {k}: {workdir} has {len(values)} values of it "
                             f"({', '.join(sorted(values, key=float))}); its points would be pooled")
    return out


def z_of(d: float, se: float) -> float:
    """d / se; with no spread at all (a continuation's shared start, read seed by seed) the
    difference is exact, so 0 agrees (z 0) and anything else does not (z infinite); with one
    seed (se nan) there is no z."""
    if se > 0:
        return d / se
    if se == 0:
        return math.copysign(math.inf, d) if d else 0.0
    return math.nan
