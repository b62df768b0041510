"""Plug events: fills, escapes and the time filled, read from a run's eta(t).

A run's trap is *filled* at a sample when eta >= filled_min (0.1 by default), *empty* when
eta < empty_max (0.02). An *escape* is a filled stretch followed by an empty one, a *fill*
the reverse; samples in between change nothing (hysteresis: a plug losing a few rods is no
escape). A run *ends filled* when its last sample has eta >= filled_min: the end-state count
of the theta_c readings (thetac.end_filled_crossing) is the number of such runs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

FILLED_MIN = 0.1
EMPTY_MAX = 0.02


def events(x: Sequence[float], in_trap: Sequence[float], filled_min: float = FILLED_MIN,
           empty_max: float = EMPTY_MAX):
    """Fills, escapes, the filled state per sample, the rods inside the trap (at rest or not)
    at each escape, and the highest eta of each filled spell that ended in an escape."""
    state, fills, escapes, filled_time, left, peaks, peak = None, 0, 0, [], [], [], 0.0
    for xi, ni in zip(x, in_trap):
        if xi >= filled_min:
            if state != "filled":
                peak = 0.0
            if state == "empty":
                fills += 1
            state = "filled"
            peak = max(peak, xi)
        elif xi < empty_max:
            if state == "filled":
                escapes += 1
                left.append(ni)
                peaks.append(peak)
            state = "empty"
        if state == "filled":
            peak = max(peak, xi)
        filled_time.append(state == "filled")
    return fills, escapes, filled_time, left, peaks


def changed_samples(x: Sequence[float], step: float) -> list[bool]:
    """Which samples moved eta by more than `step` from its value at the last change (from a
    reference, so that a plug draining a rod at a time counts as changing)."""
    out, ref = [False] * len(x), x[0] if x else 0.0
    for k in range(1, len(x)):
        if abs(x[k] - ref) > step:
            out[k], ref = True, x[k]
    return out


def quiet_before_escapes(t: Sequence[float], x: Sequence[float], changes: Sequence[bool],
                         filled_min: float = FILLED_MIN, empty_max: float = EMPTY_MAX) -> list[float]:
    """For each escape, the longest stretch of its filled spell in which eta did not change
    (changed_samples): a plug that had frozen and then left was not held for good."""
    out, state, quiet, since = [], None, 0.0, None
    for k in range(len(x)):
        changed = changes[k]
        if x[k] >= filled_min:
            if state != "filled":
                quiet, since = 0.0, t[k]
            state = "filled"
        elif x[k] < empty_max and state == "filled":
            out.append(max(quiet, t[k] - since if not changed else 0.0))
            state = "empty"
        if state == "filled":
            if changed:
                since = t[k]
            quiet = max(quiet, t[k] - since)
    return out


@dataclass
class RunEvents:
    """One run's plug events (see the module's definitions)."""
    duration: float
    eta_end: float
    filled_end: bool  # the last sample's eta >= filled_min
    fills: int
    escapes: int
    filled_fraction_last_third: float  # of the samples with t > 2 end / 3, the share filled
    filled_fraction_last_two_thirds: float  # of the samples with t > end / 3
    filled_s: float  # samples filled times the sampling interval
    last_change_s: float
    frozen_end: bool  # filled at the end and unchanged for `frozen` seconds
    in_trap_at_escapes: list[float] = field(default_factory=list)
    quiet_before_escapes_s: list[float] = field(default_factory=list)
    peak_eta_before_escapes: list[float] = field(default_factory=list)
    eta_max: float = 0.0


def run_events(t: Sequence[float], x: Sequence[float], n_rest: Sequence[float],
               in_trap: Sequence[float], filled_min: float = FILLED_MIN,
               empty_max: float = EMPTY_MAX, rods: float = 3.0, frozen: float = 300.0) -> RunEvents:
    """A run's events from its samples: t (s), eta, the rods at rest and inside the trap (nan
    where not recorded). A change of eta by `rods` rods' worth (eta per rod at rest, the run's
    own ratio; 0.01 when no rod rests) counts as a change."""
    fills, escapes, filled, left, peaks = events(x, in_trap, filled_min, empty_max)
    end = t[-1]
    last = [fi for ti, fi in zip(t, filled) if ti > 2 * end / 3]
    late = [fi for ti, fi in zip(t, filled) if ti > end / 3]
    per_rod = next((xi / ni for xi, ni in zip(x, n_rest) if ni > 0), math.nan)
    step = rods * per_rod if per_rod == per_rod else 0.01
    changes = changed_samples(x, step)
    last_change = max((t[k] for k in range(len(x)) if changes[k]), default=0.0)
    return RunEvents(
        duration=end, eta_end=x[-1], filled_end=x[-1] >= filled_min, fills=fills, escapes=escapes,
        filled_fraction_last_third=sum(last) / len(last),
        filled_fraction_last_two_thirds=sum(late) / len(late),
        filled_s=sum(filled) * (t[1] - t[0]) if len(t) > 1 else 0.0,
        last_change_s=last_change,
        frozen_end=x[-1] >= filled_min and end - last_change >= frozen,
        in_trap_at_escapes=list(left),
        quiet_before_escapes_s=quiet_before_escapes(t, x, changes, filled_min, empty_max),
        peak_eta_before_escapes=list(peaks), eta_max=max(x))


SERIES_COLUMNS = ("time[s]", "eta[1]")
REST, IN_TRAP = "n_rest_A[rods]", "n_trap_A[rods]"


def series_events(path: str, **kwargs) -> RunEvents:
    """run_events of a kept time series (NAME.ts.csv.gz); the rods columns nan if absent."""
    import csv
    import gzip
    with gzip.open(path, "rt", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no samples")
    nan = math.nan
    t = [float(r["time[s]"]) for r in rows]
    x = [float(r["eta[1]"]) for r in rows]
    n_rest = [float(r[REST]) if REST in r else nan for r in rows]
    in_trap = [float(r[IN_TRAP]) if IN_TRAP in r else nan for r in rows]
    return run_events(t, x, n_rest, in_trap, **kwargs)
