"""Tables: CSV written whole or not at all, and Markdown, each from one helper."""
from __future__ import annotations

import csv
import io
import os
import sys
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

if TYPE_CHECKING:  # pandas is loaded by the tables' readers, not by abrods-sweep
    import pandas as pd


def columns_of(rows: Iterable[Mapping[str, Any]]) -> list[str]:
    """Every key any row has, in first-seen order."""
    fields: list[str] = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    return fields


def atomic_write_text(path: str, text: str) -> None:
    """Writes text to a temporary name beside path and renames it: no reader sees half a file."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def csv_text(rows: Sequence[Mapping[str, Any]], fields: Sequence[str] | None = None,
             line_end: str = "\r\n") -> str:
    """Rows (dicts) as CSV text: every column any row has, in first-seen order, empty where a
    row has none; lines end as the csv module's do (CRLF) unless line_end says otherwise."""
    out = io.StringIO()
    w = csv.DictWriter(out, fieldnames=list(fields or columns_of(rows)), restval="",
                       lineterminator=line_end)
    w.writeheader()
    w.writerows(rows)
    return out.getvalue()


def write_rows(path: str | None, rows: Sequence[Mapping[str, Any]]) -> None:
    """Rows to a CSV at path (atomically), or to stdout when path is None."""
    text = csv_text(rows)
    if path is None:
        sys.stdout.write(text)
    else:
        atomic_write_text(path, text)


def read_rows(path: str) -> list[dict[str, str]]:
    """A CSV's rows as dicts of text."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def markdown(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A Markdown table: the header, its rule, one line per row (cells as given, str())."""
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def frame_markdown(frame: "pd.DataFrame") -> str:
    """A DataFrame as a Markdown table (its columns, then its rows; no index)."""
    return markdown([str(c) for c in frame.columns], frame.astype(str).itertuples(index=False))


def fmt(x: float | None, spec: str = ".6g") -> str:
    """A number as text; None or nan as an empty cell."""
    if x is None or x != x:
        return ""
    return format(x, spec)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None
