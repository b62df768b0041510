"""Is a run stationary? Its last third against its middle third, per run and per point."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

from .stats import mean_se


def batch_mean_se(xs: Sequence[float], batches: int) -> tuple[float, float]:
    """The mean of correlated samples and its batch-means standard error: the samples cut into
    `batches` equal consecutive blocks (the remainder left out of the error, not of the mean),
    the error the blocks' means' standard error; nan with fewer samples than blocks."""
    n = len(xs) // batches
    if n < 1 or batches < 2:
        return sum(xs) / len(xs), math.nan
    means = [sum(xs[k * n:(k + 1) * n]) / n for k in range(batches)]
    m = sum(means) / batches
    var = sum((x - m) ** 2 for x in means) / (batches - 1)
    return sum(xs) / len(xs), math.sqrt(var / batches)


@dataclass
class RunStationarity:
    """A run's middle third (end/3 < t <= 2 end/3) against its last third (t > 2 end/3)."""
    duration: float
    mid_mean: float
    mid_se: float
    last_mean: float
    last_se: float
    z: float  # (last - mid) / hypot(se_mid, se_last)

    def stationary(self, z_max: float = 2.0) -> bool:
        return abs(self.z) < z_max


def thirds(t: Sequence[float], x: Sequence[float]) -> tuple[list[float], list[float]]:
    """The samples of the middle and of the last third of a run ending at t[-1]."""
    end = t[-1]
    mid = [xi for ti, xi in zip(t, x) if end / 3 < ti <= 2 * end / 3]
    last = [xi for ti, xi in zip(t, x) if ti > 2 * end / 3]
    return mid, last


def run_stationarity(t: Sequence[float], x: Sequence[float], batches: int = 5) -> RunStationarity:
    """The last third's mean against the middle third's, each with a batch-means error, and
    z = (last - middle) / sqrt(se_mid^2 + se_last^2); z is 0 for two equal means with no
    error, inf for different ones."""
    mid, last = thirds(t, x)
    m1, s1 = batch_mean_se(mid, batches)
    m2, s2 = batch_mean_se(last, batches)
    se = math.hypot(s1, s2)
    z = (m2 - m1) / se if se > 0 else (0.0 if m1 == m2 else math.inf)
    return RunStationarity(t[-1], m1, s1, m2, s2, z)


@dataclass
class PointStationarity:
    """Seeds pooled: the paired difference d = last - middle of each independent run."""
    runs: int
    mid_mean: float
    last_mean: float
    last_se: float  # over seeds: the error bar the point's result carries
    diff_mean: float
    diff_se: float
    z: float  # mean(d) / se(d)

    def verdict(self, z_max: float = 2.0) -> str:
        """"true"/"false" for |z| < z_max, "undecided" with one run."""
        return "undecided" if self.runs < 2 else str(abs(self.z) < z_max).lower()

    def drift_within_error(self) -> str:
        """Whether |mean(d)| is below the standard error over seeds of the last third's mean."""
        return "undecided" if self.runs < 2 else str(abs(self.diff_mean) < self.last_se).lower()


def point_stationarity(runs: Sequence[RunStationarity]) -> PointStationarity:
    """The point's runs' paired differences: their mean with the standard error of their
    spread over seeds, and z = mean / se (0 for no difference and no spread, inf for a
    difference with none; nan with one run)."""
    d = [r.last_mean - r.mid_mean for r in runs]
    n = len(d)
    mean, se = mean_se(d)
    if n < 2:
        z = math.nan
    elif se > 0:
        z = mean / se
    else:
        z = 0.0 if mean == 0 else math.inf
    last_mean, last_se = mean_se([r.last_mean for r in runs])
    mid = sum(r.mid_mean for r in runs) / n
    return PointStationarity(n, mid, last_mean, last_se, mean, se, z)
