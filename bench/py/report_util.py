"""Helpers every part of the report shares: reading a part's CSV, Markdown
tables, and the notes on the effect table."""
import os

from common import read_csv


def load(data, name):
    path = os.path.join(data, name + ".csv")
    return read_csv(path) if os.path.exists(path) else None


def table(rows, cols, heads):
    out = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for r in rows:
        out.append("| " + " | ".join(str(c(r) if callable(c) else r[c]) for c in cols) + " |")
    return "\n".join(out)


def spread_note(ef):
    """What the effect table resolves, from its own min/max columns: a cost is
    resolved when every round falls on the same side of the base."""
    base = [r for r in ef if r["variant"] != "base"]
    big = [f"{r['variant']} {float(r['time_vs_base']):.2f}x" for r in base
           if float(r["min"]) > 1 or float(r["max"]) < 1]
    small = [r["variant"] for r in base if not (float(r["min"]) > 1 or float(r["max"]) < 1)]
    return ("Resolved (every round on the same side of the base): " + "; ".join(big) +
            ". Within the rounds' spread, so not told apart from the base: " + "; ".join(small) + ".")


def absent_note(ef):
    r = pick(ef, variant="translational diffusion D=0")
    return (f"--diffusion 0 {100 * (float(r['time_vs_base']) - 1):+.1f} % "
            f"(rounds {100 * (float(r['min']) - 1):+.0f} to {100 * (float(r['max']) - 1):+.0f} %)") if r else "-"


def pick(rows, **kw):
    for r in rows:
        if all(str(r[k]) == str(v) for k, v in kw.items()):
            return r
    return None
