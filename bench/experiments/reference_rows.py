#!/usr/bin/python3
"""A sweep's rows, picked by their swept keys, written again with one more
swept key at a constant value: so that a family of (l) can take its point at
the defaults from a sweep that already ran it, instead of running it again.

(l)'s families (box side, fill, rod-trap friction) each pass through the
paper's box at fill 1.2 and friction 0.03, which is (i2)'s epsilon = 0.7
point: the same flags and seeds give the same runs (reproducibility), so its
8 seeds stand for the family's reference point, and the family's own CSV
holds only the points away from it. The rows keep every column they had; the
new one follows `run`; a last column, filled_end, says whether each run ended filled
(abrods.analysis.events), read from its time series in the sweep's workdir where it is kept.

  bench/experiments/reference_rows.py docs/data/sweeps/kick_friction_strong_19l.csv \\
      --where epsilon=0.7 --set fill=1.2 --out docs/data/sweeps/thetac_fill_19l_reference.csv

Refuses a key that is not a column, a --set key the rows already have, and a
selection with no rows.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.events import FILLED_MIN, series_events  # noqa: E402
from abrods.analysis.runs import series_of_row  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402


def key_value(text, flag):
    key, sep, value = text.partition("=")
    if not sep or not key or not value:
        sys.exit(f"reference_rows: {flag} {text!r}: give KEY=VALUE")
    return key, value


def same(a, b):
    """Equal as numbers where both are numbers (0.70 is 0.7), else as text."""
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="an abrods-sweep CSV (one row per run)")
    ap.add_argument("--where", action="append", default=[], metavar="KEY=VALUE",
                    help="keep the rows whose KEY column is VALUE (repeatable)")
    ap.add_argument("--set", required=True, metavar="KEY=VALUE", help="the column to add, and its value")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    where = [key_value(w, "--where") for w in a.where]
    new_key, new_value = key_value(a.set, "--set")
    if not os.path.exists(a.csv):
        sys.exit(f"reference_rows: {a.csv}: no such file")
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"reference_rows: {a.csv}: no rows")
    for key, _ in where:
        if key not in rows[0]:
            sys.exit(f"reference_rows: --where {key}: no such column in {a.csv} (has {', '.join(rows[0])})")
    if new_key in rows[0]:
        sys.exit(f"reference_rows: --set {new_key}: {a.csv} has that column already")
    picked = [r for r in rows if all(same(r[k], v) for k, v in where)]
    if not picked:
        sys.exit(f"reference_rows: no row of {a.csv} has {', '.join(a.where)}")
    out = []
    for r in picked:
        # Whether the run ended filled (events: its last sample), from its kept series, so that
        # abrods-thetac's end-state reading counts the lent rows too.
        series = series_of_row(a.csv, r)
        ended = (str(series_events(series, filled_min=FILLED_MIN).filled_end).lower()
                 if series else None)
        row = {}
        for k, v in r.items():
            row[k] = v
            if k == "run":
                row[new_key] = new_value
        if new_key not in row:
            row = {new_key: new_value, **row}
        if ended is not None:
            row["filled_end"] = ended
        out.append(row)
    write_rows(a.out, out)
    print(f"reference_rows: {len(out)} rows of {a.csv} with {new_key}={new_value} -> {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
