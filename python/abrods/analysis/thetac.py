"""The critical angle theta_c, each reading named for what it computes.

plateau_reading     where the seed-mean of a per-run value (eta's last-third mean, or the
                    time filled) crosses halfway between its trapped and free plateaus;
                    interval over seeds (bootstrap) and over the angle grid (the bracketing
                    angles).
end_filled_reading  where half the runs END filled (events.RunEvents.filled_end: the last
                    sample's eta >= 0.1), linear between the sampled angles; interval where
                    the Wilson interval of the filled fraction crosses one half.
time_filled_reading the plateau reading of the fraction of the last two thirds each run spent
                    filled (events.RunEvents.filled_fraction_last_two_thirds).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

from .stats import bootstrap_groups, wilson

Curve = Mapping[float, Sequence[float]]  # angle (deg) -> one value per seed


def plateaus(values: Sequence[float]) -> tuple[float, float]:
    """Trapped plateau: the largest value; free plateau: the smallest at wider angles than
    that (narrow traps hold few rods, so their value is no free state)."""
    k0 = values.index(max(values))
    return values[k0], min(values[k0:])


def bracket(thetas: Sequence[float], values: Sequence[float],
            min_contrast: float) -> tuple[float, float] | None:
    """The two sampled angles between which the curve falls through halfway, or None."""
    hi, lo = plateaus(values)
    if hi - lo < min_contrast:
        return None
    half = 0.5 * (hi + lo)
    for k in range(values.index(hi), len(thetas) - 1):
        if values[k] >= half > values[k + 1]:
            return thetas[k], thetas[k + 1]
    return None


def crossing(thetas: Sequence[float], values: Sequence[float], min_contrast: float) -> float | None:
    """The angle where the curve first falls through halfway between its plateaus (linear
    between the two sampled angles that bracket it), or None (plateaus closer than
    min_contrast, or no fall through halfway)."""
    hi, lo = plateaus(values)
    if hi - lo < min_contrast:
        return None
    half = 0.5 * (hi + lo)
    for k in range(values.index(hi), len(thetas) - 1):
        a, b = values[k], values[k + 1]
        if a >= half > b:
            return thetas[k] + (a - half) / (a - b) * (thetas[k + 1] - thetas[k])
    return None


@dataclass
class PlateauReading:
    """theta_c where the seed-mean curve crosses halfway between its plateaus."""
    thetac: float | None
    seeds_lo: float | None  # the bootstrap interval over seeds alone
    seeds_hi: float | None
    lo: float | None  # over seeds and the angle grid
    hi: float | None
    trapped: float
    free: float
    seeds: int


def plateau_reading(curve: Curve, min_contrast: float = 0.1, level: float = 0.95,
                    n_resamples: int = 2000, seed: int = 12345) -> PlateauReading:
    """The plateau reading. theta_c: crossing() of the seed-mean curve. Its interval over seeds:
    the percentile bootstrap of crossing() with the seeds at every angle resampled with
    replacement (stats.bootstrap_groups; replicates with no crossing left out); with one seed,
    none. Over seeds and the angle grid: the hull of that interval and the two sampled angles
    that bracket the mean curve's crossing, since the curve between sampled angles is not
    measured (a straight line is assumed), so the threshold is known no better than its
    bracket however many seeds there are."""
    thetas = sorted(curve)
    means = [sum(curve[t]) / len(curve[t]) for t in thetas]
    trapped, free = plateaus(means)
    seeds = min(len(v) for v in curve.values())
    tc = crossing(thetas, means, min_contrast)
    if tc is None:
        return PlateauReading(None, None, None, None, None, trapped, free, seeds)
    b = bracket(thetas, means, min_contrast)
    s_lo = s_hi = None
    if seeds >= 2 and n_resamples > 0:
        def statistic(*groups):
            c = crossing(thetas, [float(g.mean()) for g in groups], min_contrast)
            return math.nan if c is None else c
        lo, hi, kept = bootstrap_groups([curve[t] for t in thetas], statistic, n_resamples, level, seed)
        if kept:
            s_lo, s_hi = lo, hi
    lo = b[0] if s_lo is None else min(s_lo, b[0])
    hi = b[1] if s_hi is None else max(s_hi, b[1])
    return PlateauReading(tc, s_lo, s_hi, lo, hi, trapped, free, seeds)


def falls_through_half(thetas: Sequence[float], fractions: Sequence[float]) -> float | None:
    """The angle where a fraction first falls through 1/2 (linear between sampled angles)."""
    for k in range(len(thetas) - 1):
        a, b = fractions[k], fractions[k + 1]
        if a >= 0.5 > b:
            return thetas[k] + (a - 0.5) / (a - b) * (thetas[k + 1] - thetas[k])
    return None


@dataclass
class EndFilledReading:
    """theta_c where half the runs end filled."""
    thetac: float | None
    lo: float | None  # where the Wilson band's lower bound falls through 1/2
    hi: float | None  # where its upper bound does
    counts: dict[float, tuple[int, int]]  # angle -> (runs ending filled, runs)


def end_filled_reading(ended_filled: Mapping[float, Sequence[bool]],
                       level: float = 0.95) -> EndFilledReading:
    """The end-state reading: at each angle k of n runs end filled (events: the last sample's
    eta >= filled_min); theta_c is where k/n first falls through 1/2 (linear between the
    sampled angles), its interval where the Wilson interval's bounds (at level) do."""
    thetas = sorted(ended_filled)
    counts = {t: (sum(bool(f) for f in ended_filled[t]), len(ended_filled[t])) for t in thetas}
    frac = [k / n for k, n in counts.values()]
    band = [wilson(k, n, level) for k, n in counts.values()]
    return EndFilledReading(falls_through_half(thetas, frac),
                            falls_through_half(thetas, [b[0] for b in band]),
                            falls_through_half(thetas, [b[1] for b in band]), counts)


def time_filled_reading(time_filled: Curve, **kwargs) -> PlateauReading:
    """The time-filled reading: plateau_reading of each run's fraction of its last two thirds
    spent filled (events.RunEvents.filled_fraction_last_two_thirds)."""
    return plateau_reading(time_filled, **kwargs)
