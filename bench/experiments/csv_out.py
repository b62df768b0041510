"""Writing result CSVs for the experiment scripts: every column any row has,
in first-seen order, to a temporary file renamed when complete (no reader
ever sees half a file)."""
import csv
import os
import sys


def columns_of(rows):
    """Every key any row has, in first-seen order."""
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    return fields


def write_rows(path, rows):
    """Writes rows (dicts) to path, or to stdout when path is None."""
    fields = columns_of(rows)
    if path is None:
        w = csv.DictWriter(sys.stdout, fieldnames=fields, restval="")
        w.writeheader()
        w.writerows(rows)
        return
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
