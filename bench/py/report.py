"""Writes docs/performance.md from the CSVs (placeholder; filled in below)."""


def write(data, out, quick=False):
    open(out, "w").write("# Performance\n")
