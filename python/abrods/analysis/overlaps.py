"""How deep contacts went: the tail of the samples' deepest overlap (overlap_max[mm], measured
at the exact poses of each sample with --output.overlaps true) and the median of their 90th
percentiles (overlap_p90[mm]), against docs/model.md's target (90 % of touching points within
0.05 mm, none deeper than 0.2 mm)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence


@dataclass
class OverlapTail:
    samples: int
    worst_mm: float  # the deepest overlap of any sample
    deeper_than_02: float  # the share of samples whose deepest overlap exceeds 0.2 mm
    deeper_than_03: float  # ... 0.3 mm
    median_p90_mm: float  # the median of the samples' 90th percentiles (the upper one of two)


def overlap_tail(max_mm: Sequence[float], p90_mm: Sequence[float]) -> OverlapTail:
    """The tail of a set of samples (seeds and times pooled); ValueError with none."""
    if not max_mm:
        raise ValueError("overlap_tail: no samples")
    p90 = sorted(p90_mm)
    n = len(max_mm)
    return OverlapTail(n, max(max_mm), sum(x > 0.2 for x in max_mm) / n,
                       sum(x > 0.3 for x in max_mm) / n, p90[len(p90) // 2])
