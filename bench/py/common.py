"""Running the bench programs and abrods, and reading/writing result CSVs."""
import csv
import math
import os
import resource
import subprocess
import sys

ROD_AREA_CM2 = 0.032625  # tapered type-A rod: 0.45 cm x (0.11 + 0.035) / 2


def side_for(n, phi):
    """Periodic/square box side (cm) for n rods at area fraction phi."""
    return math.sqrt(n * ROD_AREA_CM2 / phi)


def children_cpu():
    """CPU seconds (user + system) of this process's finished children. From getrusage,
    not os.times: os.times counts clock ticks (10 ms), so a quick run reads 0 s."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, log=None):
    """Runs cmd, returns stdout; the exact command goes to the log."""
    if log is not None:
        log.append(" ".join(cmd))
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out.stdout


def summary_wall(text):
    """Wall time of the steps, from abrods' summary line ("... s simulated in W s")."""
    return float(text.split(" s simulated in ")[1].split(" s")[0])


def csv_rows(text):
    return list(csv.DictReader(text.strip().splitlines()))


def write_csv(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    # Every row's columns, first seen first: rows written before a column was added leave it empty.
    keys = list(dict.fromkeys(k for r in rows for k in r))
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, keys, restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def say(*a):
    print(*a, file=sys.stderr, flush=True)
