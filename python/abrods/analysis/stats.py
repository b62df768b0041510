"""The statistics of the readings, from scipy.stats: Wilson intervals, Fisher's exact test,
bootstrap percentile intervals, and the mean with its standard error over independent runs."""
from __future__ import annotations

import math
from typing import Callable, Sequence

import numpy as np
from scipy import stats


def mean_se(xs: Sequence[float]) -> tuple[float, float]:
    """The mean of independent values (seeds) and its standard error, sd / sqrt(n) with the
    n - 1 variance; nan for one value."""
    if len(xs) == 0:
        raise ValueError("mean_se: no values")
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, math.nan
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))


def wilson(k: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a binomial fraction k/n at confidence level
    (scipy.stats.binomtest(k, n).proportion_ci(method="wilson")): the fractions p whose
    score test |k/n - p| / sqrt(p (1 - p) / n) stays below the normal quantile z."""
    if n < 1 or not 0 <= k <= n:
        raise ValueError(f"wilson: need 0 <= k <= n and n >= 1 (k={k}, n={n})")
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=level, method="wilson")
    return max(0.0, float(ci.low)), min(1.0, float(ci.high))


def fisher_exact(k1: int, n1: int, k2: int, n2: int) -> float:
    """Two-sided p of Fisher's exact test of k1 of n1 against k2 of n2
    (scipy.stats.fisher_exact of the 2x2 table): with the margins fixed, the probability of
    the tables no more likely than the one seen."""
    if not (0 <= k1 <= n1 and 0 <= k2 <= n2):
        raise ValueError(f"fisher_exact: need 0 <= k <= n ({k1}/{n1}, {k2}/{n2})")
    return float(stats.fisher_exact([[k1, n1 - k1], [k2, n2 - k2]]).pvalue)


def bootstrap_groups(groups: Sequence[Sequence[float]], statistic: Callable[..., float],
                     n_resamples: int, level: float, seed: int) -> tuple[float, float, int]:
    """The percentile bootstrap interval of statistic(*groups), each group resampled with
    replacement on its own (scipy.stats.bootstrap, paired=False: seeds are drawn anew at every
    angle), with a fixed generator seed. A replicate whose statistic is undefined (nan: no
    crossing in that draw) is left out; returns (low, high, replicates kept), nan with none."""
    data = tuple(np.asarray(g, dtype=float) for g in groups)
    res = stats.bootstrap(data, statistic, n_resamples=n_resamples, vectorized=False,
                          paired=False, confidence_level=level, method="percentile",
                          random_state=np.random.default_rng(seed))
    reps = np.asarray(res.bootstrap_distribution, dtype=float)
    reps = reps[np.isfinite(reps)]
    if len(reps) == 0:
        return math.nan, math.nan, 0
    lo, hi = np.percentile(reps, [50 * (1 - level), 50 * (1 + level)])
    return float(lo), float(hi), len(reps)


def normal_quantile(level: float) -> float:
    """The two-sided normal quantile z of a confidence level (1.96 at 0.95)."""
    return float(stats.norm.ppf(0.5 + level / 2))
