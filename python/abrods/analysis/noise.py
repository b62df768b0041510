"""The noise models' mapping onto the theory's persistence time."""
from __future__ import annotations

import csv
import math
from typing import Callable


def persistence_of(mapping: str) -> Callable[[float], float]:
    """epsilon -> tau (s) for kick-persistence = friction, log-interpolated between the points
    of the measured mapping (a CSV with epsilon_per_cm, tau_s, kick_persistence; nan outside)."""
    with open(mapping) as f:
        pts = sorted((float(r["epsilon_per_cm"]), float(r["tau_s"])) for r in csv.DictReader(f)
                     if r["kick_persistence"] == "friction")

    def tau(eps):
        for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
            if e0 <= eps <= e1:
                w = (eps - e0) / (e1 - e0)
                return math.exp((1 - w) * math.log(t0) + w * math.log(t1))
        return float("nan")
    return tau

# The measured mapping of the kick noise onto a persistence time, relative to the repository.
KICK_MAPPING = "docs/data/noise/kick_mapping.csv"
