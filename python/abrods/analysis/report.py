"""An experiment's tables and figures, made from its manifest into the docs.

Each table fills the block between <!-- MARKER --> and <!-- /MARKER --> of whichever page
under docs/ holds it with what its command prints: a CSV (abrods-thetac's table, starting
"param,") as a Markdown table, a Markdown table as printed, any other text as a code block;
with stderr = true the tool's summary lines too, quoted below. A command that reads a sweep
with no finished run yet gives "_No run of this sweep has finished yet._", and one whose
tool says its inputs do not exist yet, "_Not yet: ..._". Figures are remade by their commands
(not under check: a PNG is not compared byte for byte).
"""
from __future__ import annotations

import glob
import os
import re
import subprocess
import tempfile
from dataclasses import dataclass

from .manifest import DATA, Manifest, Output, expand, load
from .tables import atomic_write_text, markdown

NO_RUN = "_No run of this sweep has finished yet._"
# A tool's refusal that says its inputs do not exist yet: a state of the data, not a failure.
NOT_YET = [r"^\w+: no runs", r"need at least \d+ measured thresholds", r"^thetac_fit_rows: no rows",
           r"needs at least two angles"]
FIT_FAILED = [r"the fit did not converge", r"ran off to", r"do not constrain"]


class ReportError(RuntimeError):
    """A table that cannot be made: its command failed, or its marker is in no page."""


def render(command: list[str] | None, with_stderr: bool, keep: str | None, cwd: str) -> str:
    """The block's text for a command's output (see the module's rules)."""
    if command is None:
        return NO_RUN
    p = subprocess.run(command, capture_output=True, text=True, cwd=cwd)
    fit = os.path.basename(command[0]) == "thetac-predict"
    for label, pats in (("Not yet", NOT_YET), ("Fit failed", FIT_FAILED if fit else [])):
        if p.returncode != 0 and any(re.search(pat, p.stderr, re.M) for pat in pats):
            if keep and os.path.exists(os.path.join(cwd, keep)):
                os.remove(os.path.join(cwd, keep))  # an earlier state's table is not this one's
            return f"_{label}: " + p.stderr.strip().splitlines()[-1] + "_"
    if p.returncode != 0:
        raise ReportError(f"{' '.join(command)} failed ({p.returncode}): {p.stderr.strip()}")
    if keep:
        atomic_write_text(os.path.join(cwd, keep), p.stdout)
    out = p.stdout.rstrip("\n")
    if out.startswith("param,"):
        import csv
        rows = list(csv.reader(out.splitlines()))
        out = markdown(rows[0], rows[1:]).rstrip("\n")
    elif not out.startswith(("|", "_")):
        out = "```text\n" + out + "\n```"
    if with_stderr and p.stderr.strip():
        out += "\n\n" + "\n".join("> " + line for line in p.stderr.strip().splitlines())
    return out


def block_pattern(marker: str) -> re.Pattern[str]:
    return re.compile(rf"(<!-- {re.escape(marker)} -->\n)(.*?)(<!-- /{re.escape(marker)} -->)", re.S)


def page_of(marker: str, root: str) -> str:
    """The one page under docs/ that holds the marker's block."""
    pat = block_pattern(marker)
    pages = [p for p in sorted(glob.glob(os.path.join(root, "docs", "**", "*.md"), recursive=True))
             if pat.search(open(p, encoding="utf-8").read())]
    if len(pages) != 1:
        where = "no page under docs/" if not pages else "two pages (" + ", ".join(pages) + ")"
        raise ReportError(f"the block {marker} (<!-- {marker} --> ... <!-- /{marker} -->) is in {where}")
    return pages[0]


@dataclass
class Difference:
    marker: str
    page: str


def kept_tables(m: Manifest, out: str, done: set[str]) -> None:
    """Runs the commands of the tables that keep their output (the CSVs other manifests' tables
    read) of the manifests m uses, recursively, each manifest once, into out."""
    for path in m.uses:
        if path in done:
            continue
        done.add(path)
        used = load(path)
        kept_tables(used, out, done)
        for t in used.tables:
            if t.keep:
                render(expand(t.command, used, out), t.stderr, t.keep.replace("{out}", out), used.root)


def tables(m: Manifest, check: bool, only: list[str] | None = None,
           scratch: str | None = None) -> list[Difference]:
    """Makes the manifest's tables (those named in only, if given) in order, and writes them
    into their pages; with check, writes nothing (the tables' CSVs go to scratch, a temporary
    directory unless given, where the manifests it uses keep theirs first) and returns the
    blocks that differ from what their commands print now."""
    if check and scratch is None:
        with tempfile.TemporaryDirectory() as tmp:
            kept_tables(m, tmp, set())
            return tables(m, check, only, tmp)
    out = scratch if check and scratch else DATA
    differ: list[Difference] = []
    pages: dict[str, str] = {}
    for t in m.tables:
        if only and t.name not in only:
            continue
        page = page_of(t.name, m.root)
        text = pages.setdefault(page, open(page, encoding="utf-8").read())
        body = render(expand(t.command, m, out), t.stderr,
                      t.keep.replace("{out}", out) if t.keep else None, m.root)
        if check and scratch:
            body = body.replace(scratch, DATA)
        new = block_pattern(t.name).sub(lambda g: g.group(1) + body + "\n" + g.group(3), text)
        if new != text:
            differ.append(Difference(t.name, os.path.relpath(page, m.root)))
        pages[page] = new
    if not check:
        for page, text in pages.items():
            if text != open(page, encoding="utf-8").read():
                atomic_write_text(page, text)
    return differ


def figures(m: Manifest) -> list[Output]:
    """Remakes the manifest's figures by their commands; returns them."""
    for f in m.figures:
        cmd = expand(f.command, m, DATA, f.name)
        if cmd is None:
            continue
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=m.root)
        if p.returncode != 0:
            raise ReportError(f"{f.name}: {' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
    return m.figures
