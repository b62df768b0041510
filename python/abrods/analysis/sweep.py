"""A sweep's runs as pandas tables: one row per run, its workdir (or label), its parameters
(text, as in its name), its seed, then its summary or its plug events."""
from __future__ import annotations

import dataclasses
import os
from typing import Iterable, Mapping

import pandas as pd

from . import runs as R
from .events import series_events


def _dirs(workdirs: str | Iterable[str]) -> list[str]:
    return [workdirs] if isinstance(workdirs, str) else list(workdirs)


def _selected(files: Iterable[str], only: Mapping[str, set[str]] | None) -> list[str]:
    return [f for f in files if not only or R.point_kept(R.point_of(f), only)]


def summaries(workdirs: str | Iterable[str], only: Mapping[str, set[str]] | None = None,
              labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Every finished run's summary (NAME.csv) of the workdirs: columns workdir, the run's
    parameters and seed (from its name), then its summary's columns as numbers where they
    are numbers. --only-style selection by point; labels rename workdirs (by base name)."""
    rows = []
    for d in _dirs(workdirs):
        name = R.workdir_name(d)
        for f in _selected(R.run_summaries(d), only):
            row = {"workdir": (labels or {}).get(name, name), **R.params_of(f)}
            summary = R.read_summary(f)
            row.update({k: v for k, v in summary.items() if k not in row and k != "run"})
            rows.append(row)
    frame = pd.DataFrame(rows)
    return _numeric(frame, keep=["workdir"])


def events(workdirs: str | Iterable[str], only: Mapping[str, set[str]] | None = None,
           labels: Mapping[str, str] | None = None, **kwargs) -> pd.DataFrame:
    """Every kept time series' plug events (events.run_events, kwargs its thresholds), one row
    per run: workdir, parameters, seed, then RunEvents' fields."""
    rows = []
    for d in _dirs(workdirs):
        name = R.workdir_name(d)
        for f in _selected(R.run_series(d), only):
            row = {"workdir": (labels or {}).get(name, name), **R.params_of(f)}
            row.update(dataclasses.asdict(series_events(f, **kwargs)))
            rows.append(row)
    return pd.DataFrame(rows)


def _numeric(frame: pd.DataFrame, keep: list[str]) -> pd.DataFrame:
    """Columns that are numbers throughout, as numbers (parameters stay text: "inf", "off")."""
    for c in frame.columns:
        if c in keep:
            continue
        converted = pd.to_numeric(frame[c], errors="coerce")
        if converted.notna().all() and c not in _param_columns(frame):
            frame[c] = converted
    return frame


def _param_columns(frame: pd.DataFrame) -> set[str]:
    cols = list(frame.columns)
    return set(cols[1:cols.index("seed") + 1]) if "seed" in cols else set()


def curve(frame: pd.DataFrame, value: str, theta: str = "trap.theta") -> dict[float, list[float]]:
    """A table's value per angle, one entry per run (seed order): the input of the thetac
    readings."""
    out: dict[float, list[float]] = {}
    for t, v in zip(frame[theta], frame[value]):
        out.setdefault(float(t), []).append(float(v))
    return dict(sorted(out.items()))


def label_of(path: str) -> str:
    """How a run's workdir is named in tables (its base name)."""
    return R.workdir_name(os.path.dirname(path))
