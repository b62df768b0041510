"""A sweep's runs on disk: the one definition of a run's name and of the files kept beside it.

abrods-sweep keeps each finished run in its workdir under a name made of its grid parameters
and seed, in the order the grid gives them (``trap.theta=120,tau=20,seed=1``):

    NAME.csv            the run's summary, one row (made last: its presence marks the run finished)
    NAME.ts.csv.gz      its time series (with --timeseries)
    NAME.ckpt           the checkpoint of a run under way (with --checkpoint-every)
    NAME.end.ckpt       the last checkpoint of a finished run (with --keep-checkpoints)
    NAME.inputs         the files its flags name, with a hash of their content

Temporaries of a run in progress are named tmp* and are never a run. Standard library only:
abrods-sweep imports this module without pandas or the extension.
"""
from __future__ import annotations

import csv
import functools
import glob
import gzip
import os
from typing import Iterable, Mapping

SUMMARY = ".csv"
SERIES = ".ts.csv.gz"
CHECKPOINT = ".ckpt"
END_CHECKPOINT = ".end.ckpt"
INPUTS = ".inputs"


def fmt(x: float) -> str:
    """A grid value made from a range, as it appears in a run's name (10 significant digits)."""
    return f"{x:.10g}"


def grid_values(text: str) -> list[str]:
    """A grid key's values: 'a,b,c' and/or 'start:stop:step' ranges, '20:160:10,115' ->
    ['20', '30', ..., '160', '115'] (values given as text are kept as given); ValueError on a
    malformed range or no value."""
    out: list[str] = []
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        if ":" in item:
            parts = item.split(":")
            if len(parts) != 3:
                raise ValueError(f"range '{item}' must be start:stop:step")
            try:
                a, b, s = (float(p) for p in parts)
            except ValueError:
                raise ValueError(f"range '{item}' must be numbers start:stop:step") from None
            if s <= 0 or b < a:
                raise ValueError(f"range '{item}' needs step > 0 and stop >= start")
            n = int(round((b - a) / s))
            out += [fmt(a + k * s) for k in range(n + 1)]
        else:
            out.append(item)
    if not out:
        raise ValueError("no values")
    return out


def run_name(params: Mapping[str, str], seed: int | str) -> str:
    """The run's name: KEY=VALUE for each grid key in order, then seed=SEED, joined by commas."""
    return ",".join(f"{k}={v}" for k, v in params.items()) + f",seed={seed}"


def summary_path(workdir: str, params: Mapping[str, str], seed: int | str) -> str:
    """The run's summary file in workdir (NAME.csv)."""
    return os.path.join(workdir, run_name(params, seed) + SUMMARY)


def sibling(summary: str, suffix: str) -> str:
    """The file kept beside a run's summary with another suffix (SERIES, CHECKPOINT, ...)."""
    return summary[:-len(SUMMARY)] + suffix


def params_of(path: str) -> dict[str, str]:
    """A run's parameters, seed included, from its file's name (any of the suffixes above)."""
    base = os.path.basename(path)
    for suffix in (SERIES, END_CHECKPOINT, CHECKPOINT, INPUTS, SUMMARY):
        if base.endswith(suffix):
            base = base[:-len(suffix)]
            break
    pairs = [kv.split("=", 1) for kv in base.split(",")]
    if not pairs or any(len(p) != 2 for p in pairs):
        raise ValueError(f"{path}: not a run's file (KEY=VALUE,...,seed=N)")
    return dict(pairs)


def point_of(path: str) -> dict[str, str]:
    """A run's parameter point: its parameters without the seed."""
    p = params_of(path)
    p.pop("seed", None)
    return p


def is_run_file(path: str) -> bool:
    """Whether path names a run's summary (not a series, not a temporary, not a sweep's CSV)."""
    base = os.path.basename(path)
    if not base.endswith(SUMMARY) or base.endswith(".ts.csv") or base.startswith("tmp"):
        return False
    try:
        return "seed" in params_of(base)
    except ValueError:
        return False


def run_summaries(workdir: str) -> list[str]:
    """A workdir's finished runs' summaries (NAME.csv), sorted by name: every CSV but the time
    series and the temporaries of a run in progress (a stray CSV is the reader's to refuse)."""
    return [f for f in sorted(glob.glob(os.path.join(glob.escape(workdir), "*" + SUMMARY)))
            if not f.endswith(".ts.csv") and not os.path.basename(f).startswith("tmp")]


def run_series(workdir: str) -> list[str]:
    """A workdir's kept time series (NAME.ts.csv.gz), sorted by name."""
    return sorted(glob.glob(os.path.join(glob.escape(workdir), "*" + SERIES)))


def read_summary(path: str) -> dict[str, str]:
    """A run's summary row, as text."""
    with open(path, newline="") as f:
        row = next(csv.DictReader(f), None)
    if row is None:
        raise ValueError(f"{path}: no summary row")
    return row


def read_series_columns(path: str, columns: Iterable[str]) -> dict[str, list[float]]:
    """Columns of a run's gzipped time series as floats (a column the run lacks: KeyError)."""
    cols = list(columns)
    out: dict[str, list[float]] = {c: [] for c in cols}
    with gzip.open(path, "rt", newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in cols if c not in (reader.fieldnames or [])]
        if missing:
            raise KeyError(f"{path}: no column {', '.join(missing)} (has {', '.join(reader.fieldnames or [])})")
        for r in reader:
            for c in cols:
                out[c].append(float(r[c]))
    return out


def series_of_row(path: str, row: Mapping[str, str]) -> str | None:
    """Where the time series of the run that a row of the CSV at path describes is kept, if it
    is: beside a run's own summary, or, for a row of a merged sweep CSV (its parameters the
    columns between run and seed), in the sweep's workdir (NAME.d beside NAME.csv, or
    abrods-sweep's default NAME.csv.d)."""
    if os.path.basename(path).startswith("tmp") or "seed" not in row:
        return None
    try:
        if params_of(path).get("seed") == row["seed"]:
            return sibling(path, SERIES)
    except ValueError:
        pass
    cols = list(row)
    if "run" not in cols or cols.index("run") > cols.index("seed"):
        return None
    params = {k: row[k] for k in cols[cols.index("run") + 1:cols.index("seed")]}
    for workdir in (path[:-len(SUMMARY)] + ".d", path + ".d"):
        series = sibling(summary_path(workdir, params, row["seed"]), SERIES)
        if os.path.isfile(series):
            return series
    return None


def workdir_name(workdir: str) -> str:
    """How tables name a workdir: its base name."""
    return os.path.basename(os.path.normpath(workdir))


def only_values(items: Iterable[str]) -> dict[str, set[str]]:
    """--only KEY=V1,V2 options (repeatable) as {key: {values}}; ValueError on a malformed one."""
    only: dict[str, set[str]] = {}
    for item in items:
        k, sep, v = item.partition("=")
        if not sep or not k or not v or "" in v.split(","):
            raise ValueError(f"--only {item!r}: give KEY=V1,V2")
        only[k] = set(v.split(","))
    return only


def point_kept(point: Mapping[str, str], only: Mapping[str, set[str]]) -> bool:
    """Whether a point has the values --only asks for (every key named)."""
    return all(point.get(k) in vs for k, vs in only.items())


def workdir_labels(items: Iterable[str]) -> dict[str, str]:
    """--label DIR=NAME options (repeatable) as {DIR's base name: NAME}; ValueError on a malformed one."""
    labels: dict[str, str] = {}
    for item in items:
        d, sep, name = item.partition("=")
        if not (sep and d and name):
            raise ValueError(f"--label {item!r}: give DIR=NAME")
        labels[workdir_name(d)] = name
    return labels


def value_order(value: str) -> tuple[int, float, str]:
    """A parameter's value as a sort key: numbers by value, then words ("inf", "off")."""
    try:
        return (0, float(value), "")
    except ValueError:
        return (1, 0.0, value)


@functools.lru_cache(maxsize=None)
def series_of(path: str, column: str) -> tuple[tuple[float, float], ...]:
    """A run's (time, value) samples of one column of its series, read once however many
    windows and sweeps ask."""
    with gzip.open(path, "rt", newline="") as f:
        return tuple((float(r["time[s]"]), float(r[column])) for r in csv.DictReader(f))
