"""How far a point's runs are from their stationary state: a single exponential approach
eta(t) = eta_inf - b exp(-t / T) fitted to the seeds' mean series, with errors from a bootstrap
over the seeds (runs drawn with replacement, each draw's mean refitted; standard errors scaled
by sqrt(n / (n - 1)), T's as its 16-84 % range). The exponential is an assumption, not a law:
the fit says how long the relaxation is and how far the last third still is from where the
curve is heading, not what eta is at t = inf. Verdicts: undecided (fewer than MIN_RUNS runs),
flat, no plateau in sight, T unresolved, relaxed, still relaxing (analyse())."""
from __future__ import annotations

import math
import random
from typing import Any, Sequence

import numpy as np

from .runs import series_of
from .stats import mean_se as stat


# A relaxation time is resolved when half the bootstrap's 68 % interval of
# it is below this fraction of it, and at most this share of the resamples'
# fits end at the grid's edge.
T_RESOLVED = 0.5


EDGE_SHARE = 0.1


MIN_RUNS = 3  # fewer seeds give a bootstrap of a handful of distinct draws


def approach(s: np.ndarray, eta_inf: float, b: float, T: float) -> np.ndarray:
    """s is the time since the fit window's start, b the amplitude there."""
    return eta_inf - b * np.exp(-s / T)


def linear_part(s: np.ndarray, y: np.ndarray, T: float) -> tuple[float, float, float]:
    """For a fixed T the model is linear in (eta_inf, b): their least-squares
    values and the residual sum of squares."""
    A = np.column_stack([np.ones_like(s), -np.exp(-s / T)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ coef
    return float(coef[0]), float(coef[1]), float(r @ r)


def fit(s: np.ndarray, y: np.ndarray) -> tuple[float, float, float, str | None]:
    """(eta_inf, b, T, edge) of the exponential approach by least squares over
    s = t - t0 (so that b is the amplitude at the window's start and a late
    window stays well conditioned), T found by minimising the residual over a
    log grid from span / 100 to 100 span and refined by golden section (the
    other two are linear given T). edge is "high" when T is at the grid's top
    (the curve is a line: no plateau in sight), "low" at its bottom (a step:
    T is below span / 100), else None."""
    span = s[-1] - s[0]
    logs = np.linspace(math.log(span / 100), math.log(100 * span), 241)
    rss = [linear_part(s, y, math.exp(g))[2] for g in logs]
    k = int(np.argmin(rss))
    edge = "low" if k == 0 else "high" if k == len(logs) - 1 else None
    lo, hi = logs[max(k - 1, 0)], logs[min(k + 1, len(logs) - 1)]
    golden = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
        if linear_part(s, y, math.exp(a))[2] < linear_part(s, y, math.exp(b))[2]:
            hi = b
        else:
            lo = a
    T = math.exp((lo + hi) / 2)
    eta_inf, amp, _ = linear_part(s, y, T)
    return eta_inf, amp, T, edge


def point_series(paths: Sequence[str], column: str,
                 t_from: float) -> tuple[np.ndarray, np.ndarray, float, int]:
    """The runs' samples from t_from to the shortest run's end, on the first
    run's time grid (a run sampled on another grid is interpolated onto it),
    and the number of runs cut short."""
    runs = [series_of(p, column) for p in paths]  # a column the run lacks: KeyError
    end = min(r[-1][0] for r in runs)
    grid = np.array([t for t, _ in runs[0] if t_from <= t <= end])
    table = []
    for r in runs:
        t, x = np.array([u for u, _ in r]), np.array([v for _, v in r])
        table.append(np.interp(grid, t, x))
    cut = sum(r[-1][0] > end for r in runs)
    return grid, np.array(table), end, cut


def readings(s: np.ndarray, table: np.ndarray, last_mask: np.ndarray):
    """One fit of the runs' mean, and what it says: eta_inf, T, the fitted
    change over the window, the gap from the last third, the grid edge, and
    the amplitude b at the window's start."""
    eta_inf, b, T, edge = fit(s, table.mean(axis=0))
    change = b * (1 - math.exp(-(s[-1] - s[0]) / T))
    gap = eta_inf - float(table[:, last_mask].mean())
    return eta_inf, T, change, gap, edge, b


def analyse(t: np.ndarray, table: np.ndarray, end: float, boots: int, rng: random.Random,
            noise_floor: float) -> tuple[dict[str, Any], tuple[float, float, float] | None]:
    """The point's row, and its fit (eta_inf, b, T) where the row reports one
    (else None), unrounded, for the plot."""
    n = table.shape[0]
    last_mask = t > 2 * end / 3
    last = [float(np.mean(row[last_mask])) for row in table]
    last_m, last_se = stat(last)
    row = {"runs": n, "end_s": f"{end:g}", "eta_last_third": f"{last_m:.4g}",
           "eta_last_third_se": f"{last_se:.3g}"}
    s = t - t[0]
    eta_inf, T, change, gap, edge, b = readings(s, table, last_mask)
    row["change"] = f"{change:.3g}"
    if n < MIN_RUNS:
        row["verdict"] = f"undecided ({n} runs)"
        return row, None
    draws = [readings(s, table[[rng.randrange(n) for _ in range(n)]], last_mask)
             for _ in range(boots)]
    # The bootstrap's spread underestimates the error of a mean of n runs by
    # sqrt((n - 1) / n); scaled back, as the jackknife would.
    scale = math.sqrt(n / (n - 1))

    def se(k):
        return scale * float(np.std([d[k] for d in draws], ddof=1))

    change_se = se(2)
    row["change_se"] = f"{change_se:.3g}"
    if abs(change) < max(2 * change_se, noise_floor):
        row["verdict"] = "flat"  # no change over the window beyond the seeds' scatter
        return row, None
    high = sum(d[4] == "high" for d in draws) / boots
    if edge == "high" or high > 0.5:
        row.update({"verdict": "no plateau in sight"})
        return row, None
    logT = np.log([d[1] for d in draws])
    T_lo, T_hi = (math.exp(v) for v in np.percentile(logT, [16, 84]))
    gap_se = se(3)
    row.update({"eta_inf": f"{eta_inf:.4g}", "eta_inf_se": f"{se(0):.3g}",
                "T_s": f"{T:.4g}", "T_lo_s": f"{T_lo:.4g}", "T_hi_s": f"{T_hi:.4g}",
                "T_edge": edge or "", "end_over_T": f"{end / T:.3g}",
                "gap": f"{gap:.3g}", "gap_se": f"{gap_se:.3g}"})
    edges = sum(d[4] is not None for d in draws) / boots
    if edge != "low" and (edges > EDGE_SHARE or (T_hi - T_lo) / 2 > T_RESOLVED * T):
        # The seeds do not pin the curve down: no gap read from it is evidence.
        row["verdict"] = "T unresolved"
    elif abs(gap) + 2 * gap_se < last_se:
        # What is left to relax is, at 95 %, smaller than the last third's own
        # error bar: the result would not move by running on.
        row["verdict"] = "relaxed"
    else:
        row["verdict"] = "still relaxing"
    return row, (eta_inf, b, T)
