#!/usr/bin/python3
"""Refills the generated tables of the docs from the committed runs: each block
between <!-- NAME --> and <!-- /NAME --> in any page under docs/ (docs/*.md,
docs/experiments/*.md, docs/results.md) is replaced by what its command prints
(stdout; with "+stderr", the tool's summary lines too, as a quoted block after
the table), and the figures of the experiment pages are remade (all_figures()).
A block lives in exactly one page and may move between pages: the page is
found by its markers. A block whose markers sit on one line is a cell (the
numbers of docs/results.md): its command prints one line, kept inline. The
commands are the ones the pages show next to each table; run from the
repository's root:

  /usr/bin/python3 bench/experiments/fill_tables.py [--check]

--check changes nothing (the CSVs the commands write go to a scratch
directory) and exits 1 if a block differs from what its command prints now
(the committed tables are out of date); a block missing from the pages, or
in two of them, is an error either way.

--blocks NAME,NAME refills (or checks) only those blocks and remakes no
figure: a sweep in progress is brought up to date in seconds, not the whole
docs' minutes. A block that reads another's output is refused unless that
block is named too; the blocks run in the table's order whatever order they
are named in.

--cell KIND ARGS prints one of docs/results.md's numbers from a committed CSV
(cell(); the cells' blocks run it), --index the table of which page holds
which block (the BLOCKINDEX block of docs/experiments/README.md).
"""
import collections
import csv
import decimal
import functools
import glob
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.runs import params_of, run_summaries  # noqa: E402

PY = "/usr/bin/python3"
EXP = "bench/experiments"
SW = "docs/data/sweeps"
CONV = [f"{SW}/conv_default.d", f"{SW}/conv_substeps48.d", f"{SW}/conv_dt001.d",
        f"{SW}/conv_inertial.d"]
KICK = [f"{SW}/kick_friction_19l.d"]
LONG = [f"{SW}/long_19l.d"]
STRONG = [f"{SW}/kick_friction_strong_19l.d"]
I2Z = "0.9"  # (i2z): i2_kick_strong.sh EPSILONS=0.9 DURATION=10800, shown by itself while it runs
OUTLINE = [f"{SW}/outline_bullet_19l.d", f"{SW}/outline_rounded_19l.d"]
# (h4): one step up in each contact setting at (i3)'s all-or-nothing step, against (i3)'s runs.
H4_DIRS = {"substeps48": f"{SW}/thetac_eps0.7_substeps48_19l.d", "dt001": f"{SW}/thetac_eps0.7_dt001_19l.d"}
H4_THETAS = ["--only", "trap.theta=125,130,135"]
# (k2): the outlines at (i2)'s epsilon = 0.7, beside the taper's (i2) runs there.
K2_DIRS = [f"{SW}/outline_bullet_kick07_19l.d", f"{SW}/outline_rounded_kick07_19l.d"]
K2_LABELS = ["--label", "kick_friction_strong_19l.d=taper", "--label", "outline_bullet_kick07_19l.d=bullet",
             "--label", "outline_rounded_kick07_19l.d=disc chain"]
I3 = [f"{SW}/thetac_eps0.7_19l.d"]
# (h4) at 130 deg with seeds 9-16 in workdirs of their own, pooled with seeds 1-8 by label.
H416_EXTRA = {s: f"{SW}/thetac_eps0.7_130_seeds9-16_{s}_19l.d" for s in ("default", "dt001")}
H416 = {I3[0]: "default", H416_EXTRA["default"]: "default",
        H4_DIRS["dt001"]: "dt001", H416_EXTRA["dt001"]: "dt001"}
H416_ARGS = [*H416, "--only", "trap.theta=130",
             *[x for d, name in H416.items() for x in ("--label", f"{os.path.basename(d)}={name}")]]
# (i3)'s epsilon = 0.7 window again at 8100 s (i3_thetac_epsilon.sh LONG=1): the same seeds, whose
# first 2700 s are (i3)'s runs to the last digit; read with its own runs only, (i2)'s 2700 s
# plateau below 115 deg being another run length.
I3_LONG = f"{SW}/thetac_eps0.7_8100s_19l.d"
# (i2)'s epsilon = 0.7 runs below (i3)'s window: the trapped plateau beside (i3)'s angles.
I2_BELOW = [f"{STRONG[0]}/epsilon=0.7,trap.theta={t},seed={s}.csv" for t in (60, 80, 100)
            for s in range(1, 9)]
# (i3)'s other windows, by epsilon: the blocks' tag, and the (i2) runs that are the rest of the
# curve. At 0.8 (105-115 deg) (i2)'s runs at every angle (60-140 in 20 deg steps, 2700 s since
# (i2y)); (i2) has no 0.75 (its window, 105-130 deg, is all its curve).
I3_WINDOWS = {"0.8": ("8", [f"{STRONG[0]}/epsilon=0.8,trap.theta={t},seed={s}.csv"
                            for t in (60, 80, 100, 120, 140) for s in range(1, 9)]),
              "0.75": ("75", [])}

# (l)'s families: their workdirs, and the (i2) rows that stand for their point at
# the defaults (reference_rows.py, as l_thetac_parts.sh writes them).
L_DIRS = {"box": [f"{SW}/thetac_box12.285_19l.d", f"{SW}/thetac_box17.55_19l.d"],
          "fill": [f"{SW}/thetac_fill_19l.d"], "mu": [f"{SW}/thetac_mu_19l.d"],
          "v": [f"{SW}/thetac_v{v}_19l.d" for v in ("0.17", "0.25", "0.68")]}
L_PARAM = {"box": "box.side", "fill": "fill", "mu": "contact.rod-trap-friction", "v": "v"}
# The box family from a full trap (l_plug_start.sh), by box side: its workdir and the family's
# runs from empty (the paper's box has them under other keys, (i2) and (i3): none to pair).
L_PLUG = {side: (f"{SW}/thetac_box{side}_plug_19l.d", f"{SW}/thetac_box{side}_19l.d" if side != "8.685" else None)
          for side in ("8.685", "12.285", "17.55")}
# The v family from a full trap (l_plug_start.sh SPEED), in the paper's box, by speed: its workdir
# and the speed's runs from empty; read once its sweep is whole, as a speed's threshold is (whole()).
L_PLUG_V = {"0.17": (f"{SW}/thetac_box8.685_plug_v0.17_19l.d", f"{SW}/thetac_v0.17_19l.d")}
# The plug-size test (l_plug_start.sh RADII): plugs cut to these radii (cm), by box side, with the
# side's runs from empty (radius 0; the paper's box's are (i3)'s) and from a whole plug (inf).
PLUG_RADII = ("0.75", "1.5", "2", "2.25", "3", "3.25", "3.5", "3.75")
PLUG_SIZES = {"12.285": (f"{SW}/thetac_box12.285_19l.d", "100,120"), "8.685": (I3[0], "140")}
L_TAU = "0.216"  # the free rod's persistence at epsilon = 0.7 (docs/data/noise/kick_mapping.csv)
# A block whose inputs do not exist yet prints one of these, and is shown as not begun.
NOT_YET = [r"^\w+: no runs", r"need at least \d+ measured thresholds", r"^thetac_fit_rows: no rows",
           r"needs at least two angles"]
# A fit that the data do not pin (thetac-predict fit's refusals) is shown as such, not as a crash:
# with few thresholds it is a state of the data, as NOT_YET is.
FIT_FAILED = [r"the fit did not converge", r"ran off to", r"do not constrain"]


def plug_sizes(side, extra, tag=""):
    """plug_growth.py over a side's plugs of every size that has runs, or None. With a RUN_TAG
    (l_plug_start.sh), the plugs run again with other outputs: those runs alone (the empty trap
    has no tagged runs)."""
    empty, thetas = PLUG_SIZES[side]
    cut = {f"{SW}/thetac_box{side}_plug_r{r}{tag}_19l.d": r for r in PLUG_RADII}
    whole = {f"{SW}/thetac_box{side}_plug{tag}_19l.d": "inf"}
    dirs = {**cut, **whole} if tag else {empty: "0", **cut, **whole}
    have = [d for d in dirs if glob.glob(f"{d}/*.ts.csv.gz")]
    if not any(d in cut for d in have):
        return None
    return [PY, f"{EXP}/plug_growth.py", *have, *(f"--radius={d}={dirs[d]}" for d in have), "--only",
            f"trap.theta={thetas}", "--by", "trap.theta", "--window", "1800", *extra]


def flux_balance(extra):
    """flux_balance.py over the 140 deg cut plugs run with the 0.45 cm margin, or None (the
    whole plug's runs, thetac_box8.685_plug_m0.45_19l.d, are not pooled in yet)."""
    dirs = [d for d in (f"{SW}/thetac_box8.685_plug_r{r}_m0.45_19l.d" for r in PLUG_RADII)
            if glob.glob(f"{d}/*.ts.csv.gz")]
    return [PY, f"{EXP}/flux_balance.py", *dirs, "--only", "trap.theta=140", *extra] if dirs else None


def block(cmd):
    """A block that runs `cmd` (its table's order kept), or None when it has no inputs yet."""
    return (cmd, True) if cmd else None


def started(dirs):
    return [d for d in dirs if os.path.isdir(d)]


def l_table(family, out):
    """abrods-thetac over a family's runs and its reference rows, or None before the family
    has a finished sweep. A workdir counts while its sweep is whole (merged into NAME.csv, with
    a row for each of its finished runs): a threshold from the angles or seeds finished so far
    would be read as the point's."""
    files = [f for d in started(L_DIRS[family]) if whole(d) for f in runs(d)]
    if not files:
        return None
    return (["scripts/abrods-thetac", *files, f"{SW}/thetac_{family}_19l_reference.csv", "--param", L_PARAM[family],
             "--skip-short-groups"], True, f"{out}/thetac_{family}_19l_table.csv")


def whole(workdir):
    """Whether a workdir's sweep merged every run it has finished (none begun since)."""
    merged = workdir[:-len(".d")] + ".csv"
    if not os.path.exists(merged):
        return False
    with open(merged) as f:
        return sum(1 for _ in csv.DictReader(f)) == len(runs(workdir))


def run_length(workdir):
    """The longest of a workdir's finished runs (s), from their summaries."""
    def length(path):
        with open(path) as f:
            return float(next(csv.DictReader(f))["time_s"])
    return max(length(f) for f in runs(workdir))


def last_third(workdir):
    end = run_length(workdir)
    return [f"{end * 2 / 3:g}", f"{end:g}"]


def both_sides(full, empty):
    """Whether the runs from full and from empty both have finished runs."""
    return all(d and os.path.isdir(d) and runs(d) for d in (full, empty))


def i3_window(eps, out):
    """The blocks of (i3)'s window at epsilon EPS: its runs' filled counts, the threshold with
    (i2)'s runs at that epsilon, and stationarity; None each before the window has a run."""
    tag, below = I3_WINDOWS[eps]
    workdir = f"{SW}/thetac_eps{eps}_19l.d"
    stem = f"{out}/thetac_eps{eps.replace('.', '')}"
    names = [f"I3{tag}{kind}TABLE" for kind in ("", "P", "S")]
    if not runs(workdir):
        return dict.fromkeys(names)
    return dict(zip(names, [
        ([PY, f"{EXP}/plug_events.py", workdir, "--out", f"{stem}_events.csv"], True),
        (["scripts/abrods-thetac", *below, *runs(workdir), "--param", "epsilon"], True, f"{stem}.csv"),
        ([PY, f"{EXP}/stationarity.py", workdir, "--out", f"{stem}_stationarity.csv", "--by-point",
          f"{stem}_stationarity_points.csv"], True)]))


def i3_long(out):
    """The blocks of (i3)'s 8100 s window: filled counts, both thresholds, stationarity,
    relaxation, its 1800-2700 s against the 2700 s runs' (the same runs, so equal), its last
    third against theirs (both seed by seed) and its runs' cost (None each before a run has finished). Shown with
    the seeds finished so far: the tables give each angle's runs."""
    names = [f"I3L{kind}TABLE" for kind in ("", "P", "K", "S", "R", "I", "X", "C")]
    if not runs(I3_LONG):
        return dict.fromkeys(names)
    stem = f"{out}/thetac_eps07_8100s"
    return dict(zip(names, [
        ([PY, f"{EXP}/plug_events.py", I3_LONG, "--out", f"{stem}_events.csv"], True),
        (["scripts/abrods-thetac", *runs(I3_LONG), "--param", "epsilon"], True, f"{stem}.csv"),
        (["scripts/abrods-thetac", f"{stem}_events.csv", "--param", "epsilon", "--eta-column",
          "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True),
        ([PY, f"{EXP}/stationarity.py", I3_LONG, "--out", f"{stem}_stationarity.csv", "--by-point",
          f"{stem}_stationarity_points.csv"], True),
        ([PY, f"{EXP}/relaxation.py", I3_LONG, "--out", f"{stem}_relaxation.csv"], True),
        ([PY, f"{EXP}/compare_points.py", *I3, I3_LONG, "--window", "1800", "2700", "--paired"], False),
        ([PY, f"{EXP}/compare_points.py", *I3, I3_LONG, "--window", "1800", "2700", "--other-window",
          "5400", "8100", "--paired"], False),
        ([PY, f"{EXP}/summarize_points.py", I3_LONG, "--columns", "wall_s"], False)]))


def collected(workdir, key):
    """The values of KEY that a workdir's merged CSV holds at every point and seed (as many rows
    as the value with most): a sweep grown by a value (i2_kick_strong.sh EPSILONS) enters the
    blocks that read the whole workdir once all its runs are collected, not with the angles or
    seeds finished so far."""
    with open(workdir[:-len(".d")] + ".csv") as f:
        counts = collections.Counter(r[key] for r in csv.DictReader(f))
    return sorted((v for v, n in counts.items() if n == max(counts.values())), key=float)


def kept(files, key, values):
    """The runs (per-run summaries) whose KEY is one of VALUES."""
    return [f for f in files if params_of(f).get(key) in values]


@functools.lru_cache(maxsize=None)
def k2_whole():
    """(k2)'s sweeps once merged whole (their seeds are run a few at a time); read once, as the
    table and the figure both ask and fill_tables merges no sweep."""
    return tuple(d for d in K2_DIRS if whole(d))


def k2_points(extra):
    """summarize_points.py over the taper's epsilon = 0.7 runs of (i2) and (k2)'s outlines, or None
    before (k2) has a whole sweep."""
    k2 = k2_whole()
    return [PY, f"{EXP}/summarize_points.py", *STRONG, *k2, "--only", "epsilon=0.7", *K2_LABELS, *extra] if k2 else None


def v2tau(out, extra):
    """thetac_v2tau.py over the epsilon sweeps at v = 0.34 cm/s and the v family at epsilon = 0.7 (the
    threshold tables in `out`, as CSV:fixed=value), the theory through epsilon = 0.7's 5 deg steps;
    None until every table exists."""
    inputs = [f"{out}/thetac_kick_strong.csv:v=0.34", f"{out}/thetac_eps07.csv:v=0.34",
              f"{out}/thetac_eps08.csv:v=0.34", f"{out}/thetac_v_19l_table.csv:epsilon=0.7"]
    if not all(os.path.exists(spec.rpartition(":")[0]) for spec in inputs):
        return None
    return [PY, f"{EXP}/thetac_v2tau.py", *inputs, "--through", "thetac_eps07.csv=0.7", *extra]


def runs(workdir):
    """A workdir's per-run summaries (NAME.csv), which abrods-thetac pools."""
    return run_summaries(workdir)


def blocks(out):
    """Each block's command, whether its summary lines are shown and, for some,
    a file its output is also kept in (a table a figure draws); the CSVs the
    commands write (and the ones later blocks read back) go to `out`: the
    committed docs/data/sweeps, or a scratch directory for --check."""
    L_STARTED = started([d for dirs in L_DIRS.values() for d in dirs] + [p for p, _ in L_PLUG.values()] +
                        [full for full, _ in L_PLUG_V.values() if whole(full)])
    plugs = started([p for p, _ in L_PLUG.values()])
    # (l)'s fits: abrods-thetac's bounds are 95 % intervals.
    l_fit = ["build/theory/thetac-predict", "fit", "--csv", f"{out}/thetac_fit_rows.csv", "--tau", L_TAU,
             "--v", "0.34", "--level", "0.95"]
    l_fit_half = [*l_fit[:3], f"{out}/thetac_fit_rows_half.csv", *l_fit[4:]]
    i2_eps = collected(STRONG[0], "epsilon")
    i2_only = ["--only", "epsilon=" + ",".join(i2_eps)]
    i2z_only = ["--only", f"epsilon={I2Z}"]
    # (k2)'s and (h4)'s sweeps once merged whole.
    k2 = k2_whole()
    h4 = {k: d for k, d in H4_DIRS.items() if whole(d)}

    def l_tables():
        """The family tables the blocks above wrote (evaluated when rendered)."""
        return [t for t in (f"{out}/thetac_{k}_19l_table.csv" for k in L_DIRS) if os.path.exists(t)]

    return {
        "HPTABLE": (["scripts/abrods-thetac", *runs(f"{SW}/conv_default.d")], True),
        "IPTABLE": (["scripts/abrods-thetac", *runs(f"{SW}/kick_friction_19l.d"), "--param",
                     "epsilon"], True),
        "HTABLE": ([PY, f"{EXP}/summarize_convergence.py"], False),
        "ETABLE": ([PY, f"{EXP}/plug_events.py", *CONV, "--out", f"{out}/conv_events.csv"], True),
        "HSTABLE": ([PY, f"{EXP}/stationarity.py", *CONV, "--out", f"{out}/conv_stationarity.csv",
                     "--by-point", f"{out}/conv_stationarity_points.csv"], True),
        "HKTABLE": (["scripts/abrods-thetac", f"{out}/conv_events.csv", "--param", "workdir",
                     "--eta-column", "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True),
        "ITABLE": ([PY, f"{EXP}/plug_events.py", *KICK, "--out", f"{out}/kick_friction_events.csv"],
                   True),
        "ISTABLE": ([PY, f"{EXP}/stationarity.py", *KICK, "--out",
                     f"{out}/kick_friction_stationarity.csv", "--by-point",
                     f"{out}/kick_friction_stationarity_points.csv"], True),
        "BTABLE": ([PY, f"{EXP}/plug_events.py", *LONG, "--out", f"{out}/long_events.csv"], True),
        "BSTABLE": ([PY, f"{EXP}/stationarity.py", *LONG, "--out", f"{out}/long_stationarity.csv", "--by-point",
                     f"{out}/long_stationarity_points.csv"], True),
        "PKTABLE": ([PY, f"{EXP}/plug_events.py", *CONV, *KICK, *LONG, "--peaks"], False),
        "I2TABLE": ([PY, f"{EXP}/plug_events.py", *STRONG, *i2_only, "--out", f"{out}/kick_strong_events.csv"],
                    True),
        "I2PTABLE": (["scripts/abrods-thetac", *kept(runs(STRONG[0]), "epsilon", i2_eps), "--param", "epsilon"], True,
                     f"{out}/thetac_kick_strong.csv"),
        "PACKTABLE": ([PY, f"{EXP}/trap_packing.py", "--table", "docs/data/trap_packing.csv"], False),
        "ROSTABLE": ([PY, f"{EXP}/trap_rosettes.py", "--table", "docs/data/trap_rosettes.csv"], False),
        "PACKVTABLE": ([PY, f"{EXP}/trap_packing.py", "--table", "docs/data/trap_packing_v.csv"], False),
        "ISPLITTABLE": ([PY, f"{EXP}/compare_points.py", *KICK, *STRONG, "--only", "epsilon=0.5,0.6", "--window",
                         "600", "900"], False),
        "I2OTABLE": ([PY, f"{EXP}/overlap_tails.py", *STRONG, *i2_only, "--by", "epsilon"], False),
        "I2STABLE": ([PY, f"{EXP}/stationarity.py", *STRONG, *i2_only, "--out",
                      f"{out}/kick_strong_stationarity.csv", "--by-point",
                      f"{out}/kick_strong_stationarity_points.csv"], True),
        # (i2z) by itself, its seeds as they finish.
        "I2ZTABLE": ([PY, f"{EXP}/plug_events.py", *STRONG, *i2z_only], True),
        "I2ZSTABLE": ([PY, f"{EXP}/stationarity.py", *STRONG, *i2z_only, "--out",
                       f"{out}/kick_strong_eps09_stationarity.csv", "--by-point",
                       f"{out}/kick_strong_eps09_stationarity_points.csv"], True),
        "I2ZRTABLE": ([PY, f"{EXP}/relaxation.py", *STRONG, *i2z_only], True),
        "H3FTABLE": ([PY, f"{EXP}/h3_flags.py", "--table", f"{SW}/h3_flags.csv"], True),
        "H3TABLE": ([PY, f"{EXP}/compare_points.py", *STRONG, f"{SW}/kick_strong_sweep035_19l.d",
                     "--only", "epsilon=0.7,0.8", "--window", "600", "900"], False),
        "H3STABLE": ([PY, f"{EXP}/stationarity.py", f"{SW}/kick_strong_sweep035_19l.d", "--out",
                      f"{out}/kick_strong_sweep035_stationarity.csv", "--by-point",
                      f"{out}/kick_strong_sweep035_stationarity_points.csv"], True),
        "I2XTABLE": ([PY, f"{EXP}/compare_points.py", *STRONG, *STRONG, "--only", "epsilon=0.7",
                      "--window", "600", "900", "--other-window", "1800", "2700", "--paired"], False),
        "I2X8TABLE": ([PY, f"{EXP}/compare_points.py", *STRONG, *STRONG, "--only", "epsilon=0.8",
                       "--window", "600", "900", "--other-window", "1800", "2700", "--paired"], False),
        "H3OTABLE": ([PY, f"{EXP}/overlap_tails.py", *STRONG, f"{SW}/kick_strong_sweep035_19l.d", *i2_only,
                      "--until", "900"], False),
        "JTABLE": ([PY, f"{EXP}/sorting_purity.py", f"{SW}/sorting_AA_19.d", "--counts", "A=150,B=225",
                    "--out", f"{out}/sorting_AA_purity.csv"], False),
        "JRTABLE": ([PY, f"{EXP}/sorting_purity.py", f"{SW}/sorting_A_RT.d", "--counts",
                     "A=150,RT=225", "--out", f"{out}/sorting_A_RT_purity.csv"], False),
        "JSTABLE": ([PY, f"{EXP}/stationarity.py", f"{SW}/sorting_AA_19.d", f"{SW}/sorting_A_RT.d",
                     "--out", f"{out}/sorting_stationarity.csv", "--by-point",
                     f"{out}/sorting_stationarity_points.csv"], True),
        "KTABLE": ([PY, f"{EXP}/summarize_points.py", f"{SW}/conv_default.d", *OUTLINE, "--columns",
                    "eta_mean,trap_smectic_mean,trap_tilt_mean,rods"], False),
        "KSTABLE": ([PY, f"{EXP}/stationarity.py", *OUTLINE, "--out", f"{out}/outline_stationarity.csv",
                     "--by-point", f"{out}/outline_stationarity_points.csv"], True),
        "KPTABLE": (["scripts/abrods-thetac", f"{out}/outline_stationarity.csv", "--param", "workdir",
                     "--eta-column", "last_mean"], True),
        "H4TABLE": ([PY, f"{EXP}/plug_events.py", *I3, *h4.values(), *H4_THETAS], True) if h4 else None,
        "H4FTABLE": ([PY, f"{EXP}/plug_events.py", *I3, H4_DIRS["dt001"], *H4_THETAS, "--fisher",
                      f"{os.path.basename(I3[0])},{os.path.basename(H4_DIRS['dt001'])}"], False)
        if "dt001" in h4 else None,
        **({"H416TABLE": ([PY, f"{EXP}/plug_events.py", *H416_ARGS], False),
            "H416FTABLE": ([PY, f"{EXP}/plug_events.py", *H416_ARGS, "--fisher", "default,dt001"], False),
            "H416ETABLE": ([PY, f"{EXP}/summarize_points.py", *H416_ARGS, "--columns", "eta_mean,wall_s"], False)}
           if all(whole(d) for d in H416_EXTRA.values()) else dict.fromkeys(["H416TABLE", "H416FTABLE", "H416ETABLE"])),
        "H4STABLE": ([PY, f"{EXP}/stationarity.py", *h4.values(), "--out", f"{out}/thetac_eps07_h4_stationarity.csv",
                      "--by-point", f"{out}/thetac_eps07_h4_stationarity_points.csv"], True) if h4 else None,
        **{f"H4X{'S' if setting.startswith('substeps') else 'D'}TABLE":
           ([PY, f"{EXP}/compare_points.py", *I3, H4_DIRS[setting], *H4_THETAS, "--window", "1800", "2700"], False)
           if setting in h4 else None for setting in H4_DIRS},
        "K2TABLE": block(k2_points(["--columns", "eta_mean,trap_smectic_mean,trap_tilt_mean,rods"])),
        "K2STABLE": ([PY, f"{EXP}/stationarity.py", *k2, "--out", f"{out}/outline_kick07_stationarity.csv",
                      "--by-point", f"{out}/outline_kick07_stationarity_points.csv"], True) if k2 else None,
        "K2PTABLE": (["scripts/abrods-thetac", f"{out}/outline_kick07_stationarity.csv", "--param", "workdir",
                      "--eta-column", "last_mean"], True) if k2 else None,
        "K2ETABLE": ([PY, f"{EXP}/plug_events.py", *k2, "--out", f"{out}/outline_kick07_events.csv"], True)
        if k2 else None,
        "K2KTABLE": (["scripts/abrods-thetac", f"{out}/outline_kick07_events.csv", "--param", "workdir",
                      "--eta-column", "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True)
        if k2 else None,
        "I2RTABLE": ([PY, f"{EXP}/relaxation.py", *STRONG, "--only", "epsilon=0.7", "--out",
                      f"{out}/kick_strong_relaxation.csv"], True),
        "I2KTABLE": (["scripts/abrods-thetac", f"{out}/kick_strong_events.csv", "--param",
                      "epsilon", "--eta-column", "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True),
        "I3TABLE": ([PY, f"{EXP}/plug_events.py", *I3, "--out", f"{out}/thetac_eps07_events.csv"], True),
        "I3PTABLE": (["scripts/abrods-thetac", *I2_BELOW, *runs(I3[0]), "--param", "epsilon"], True,
                     f"{out}/thetac_eps07.csv"),
        "I3KTABLE": (["scripts/abrods-thetac", f"{out}/thetac_eps07_events.csv", "--param", "epsilon",
                      "--eta-column", "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True),
        "I3STABLE": ([PY, f"{EXP}/stationarity.py", *I3, "--out", f"{out}/thetac_eps07_stationarity.csv",
                      "--by-point", f"{out}/thetac_eps07_stationarity_points.csv"], True),
        "I3RTABLE": ([PY, f"{EXP}/relaxation.py", *I3, "--out", f"{out}/thetac_eps07_relaxation.csv"], True),
        **{k: v for eps in I3_WINDOWS for k, v in i3_window(eps, out).items()},
        **i3_long(out),
        "I3XTABLE": ([PY, f"{EXP}/compare_points.py", *STRONG, *I3, "--only", "epsilon=0.7", "--only",
                      "trap.theta=120,140", "--window", "1800", "2700"], False),
        "LBTABLE": l_table("box", out),
        "LFTABLE": l_table("fill", out),
        "LMTABLE": l_table("mu", out),
        "LVTABLE": l_table("v", out),
        # The v family and the epsilon sweeps on one axis, v^2 tau (evaluated when rendered: it reads
        # the threshold tables the blocks above wrote).
        "V2TAUTABLE": lambda: block(v2tau(out, ["--out", f"{out}/thetac_v2tau.csv"])),
        "LPTABLE": (["scripts/abrods-thetac", *(f for d in plugs for f in runs(d)), "--param", "box.side",
                     "--skip-short-groups"], True, f"{out}/thetac_box_plug_19l_table.csv") if plugs else None,
        # The thresholds from full, as the theory's rows: where half the runs stay filled.
        "LPROWSTABLE": lambda: ([PY, f"{EXP}/thetac_fit_rows.py", f"{out}/thetac_box_plug_19l_table.csv",
                                 "--tau", L_TAU, "--estimator", "half"], True, f"{out}/thetac_fit_rows_plug.csv")
        if os.path.exists(f"{out}/thetac_box_plug_19l_table.csv") else None,
        "LPFITTABLE": lambda: ([*l_fit[:3], f"{out}/thetac_fit_rows_plug.csv", *l_fit[4:], "--fit-alpha"],
                               False) if os.path.exists(f"{out}/thetac_fit_rows_plug.csv") else None,
        # Each side's runs from empty against its runs from full, each over the last third of
        # its runs' length (runs extended since are read at their new length).
        **{f"LPX{side.split('.')[0]}TABLE": ([PY, f"{EXP}/compare_points.py", empty, full, "--window",
                                               *last_third(empty), "--other-window", *last_third(full)],
                                              False) if both_sides(full, empty) else None
           for side, (full, empty) in L_PLUG.items() if empty},
        # A speed's runs from empty against its runs from full (box.side is a grid key only in the
        # latter, at the paper's box, the side the runs from empty have).
        **{f"LPXV{v.replace('.', '')}TABLE": ([PY, f"{EXP}/compare_points.py", empty, full, "--ignore", "box.side",
                                               "--window", *last_third(empty), "--other-window",
                                               *last_third(full)], False) if whole(full) and whole(empty) else None
           for v, (full, empty) in L_PLUG_V.items()},
        **{f"PG{side.split('.')[0]}TABLE":
           block(plug_sizes(side, ["--out", f"{out}/plug_growth_box{side}.csv"])) for side in PLUG_SIZES},
        # The 140 deg cut plugs again, each held rod let go only 0.45 cm (a rod length) outside the
        # trap: influx and expulsion without the edge's flicker (the same trajectories as PG8TABLE's).
        "PG8MTABLE": block(plug_sizes("8.685", ["--out", f"{out}/plug_growth_box8.685_m0.45.csv"], "_m0.45")),
        "FBTABLE": block(flux_balance(["--out", f"{out}/flux_balance_box8.685_140.csv"])),
        "LETABLE": ([PY, f"{EXP}/plug_events.py", *L_STARTED], True) if L_STARTED else None,
        "LSTABLE": ([PY, f"{EXP}/stationarity.py", *L_STARTED, "--out", f"{out}/thetac_l_stationarity.csv",
                     "--by-point", f"{out}/thetac_l_stationarity_points.csv"], True) if L_STARTED else None,
        "LRTABLE": ([PY, f"{EXP}/relaxation.py", *L_STARTED], True) if L_STARTED else None,
        # Evaluated when rendered: the family tables that the blocks above wrote.
        "LROWSTABLE": lambda: ([PY, f"{EXP}/thetac_fit_rows.py", *l_tables(), "--tau", L_TAU], True,
                               f"{out}/thetac_fit_rows.csv"),
        "LFITTABLE": ([*l_fit, "--fit-alpha"], False),
        "LFITATABLE": ([*l_fit, "--fit-alpha", "--errors", "asymmetric"], False),
        **{f"LFIT{alpha}TABLE": ([*l_fit, "--alpha", alpha], False) for alpha in ("2", "3")},
        # The same thresholds where half the runs end filled: binomial intervals as wide as the
        # angle grid, which the plateau bootstrap (over seeds at fixed angles) does not count.
        "LHROWSTABLE": lambda: ([PY, f"{EXP}/thetac_fit_rows.py", *l_tables(), "--tau", L_TAU,
                                 "--estimator", "half"], True, f"{out}/thetac_fit_rows_half.csv"),
        "LHFITTABLE": ([*l_fit_half, "--fit-alpha"], False),
        **{f"LHFIT{alpha}TABLE": ([*l_fit_half, "--alpha", alpha], False) for alpha in ("2", "3")},
        # The same joint fit with the epsilon route's threshold at epsilon = 0.8 (5 deg steps) in, as a
        # persistence time (the mapping's tau): phi, v and tau at once.
        "LEROWSTABLE": lambda: ([PY, f"{EXP}/thetac_fit_rows.py", *l_tables(), f"{out}/thetac_eps08.csv", "--tau",
                                 L_TAU], True, f"{out}/thetac_fit_rows_eps.csv"),
        "LEFITTABLE": ([*l_fit[:3], f"{out}/thetac_fit_rows_eps.csv", *l_fit[4:], "--fit-alpha"], False),
        "LEHROWSTABLE": lambda: ([PY, f"{EXP}/thetac_fit_rows.py", *l_tables(), f"{out}/thetac_eps08.csv", "--tau",
                                  L_TAU, "--estimator", "half"], True, f"{out}/thetac_fit_rows_eps_half.csv"),
        "LEHFITTABLE": ([*l_fit[:3], f"{out}/thetac_fit_rows_eps_half.csv", *l_fit[4:], "--fit-alpha"], False),
        "IKTABLE": (["scripts/abrods-thetac", f"{out}/kick_friction_events.csv", "--param",
                     "epsilon", "--eta-column", "filled_fraction_last_two_thirds", "--trapped-min", "0.5"], True),
        **result_cells(out),
        "BLOCKINDEX": ([PY, f"{EXP}/fill_tables.py", "--index"], False),
    }


def result_cells(out):
    """docs/results.md's numbers, each a cell (cell()) over a CSV a block above writes to OUT (so
    they run after it) or a committed one. R prefixes them; the rest of the name says the row."""
    c = [PY, f"{EXP}/fill_tables.py", "--cell"]
    long, e7, e8 = f"{out}/thetac_eps07_8100s", f"{out}/thetac_eps07", f"{out}/thetac_eps08"
    ros = "docs/data/trap_rosettes.csv"
    cells = {
        # theta_c: the 8100 s runs at epsilon = 0.7, 5 deg steps; the 2700 s runs beside them.
        "RTC": ["thetac", f"{long}.csv", "0.7", "plateau"],
        "RTCI": ["thetac", f"{long}.csv", "0.7", "plateau", "interval"],
        "RTCSEEDS": ["seeds", f"{long}.csv", "0.7"],
        "RTCSTEP": ["step", f"{long}_events.csv"],
        "RTCST": ["stationary", f"{long}_stationarity_points.csv"],
        "RTCETACOUNT": ["eta01", I3_LONG],
        "RTC27": ["thetac", f"{e7}.csv", "0.7", "plateau"],
        "RTC27I": ["thetac", f"{e7}.csv", "0.7", "plateau", "interval"],
        "RTC27END": ["ended", f"{e7}_events.csv"],
        "RTC27ETACOUNT": ["eta01", I3[0]],
        # The fall with noise: epsilon = 0.8 at 5 deg steps; epsilon = 0.9's 40 runs.
        "RNOISE": ["thetac", f"{e8}.csv", "0.8", "plateau"],
        "RNOISEI": ["thetac", f"{e8}.csv", "0.8", "plateau", "interval"],
        "RNOISESEEDS": ["seeds", f"{e8}.csv", "0.8"],
        "RNOISEST": ["stationary", f"{e8}_stationarity_points.csv"],
        "RNOISE09": ["ended-pooled", f"{out}/kick_strong_events.csv", "epsilon=0.9"],
        # All or nothing: (i2)'s epsilon = 0.7 runs, 20 deg steps, 2700 s.
        "RAON": ["ended", f"{out}/kick_strong_events.csv", "epsilon=0.7"],
        "RAONP": ["plateaus", f"{e7}.csv", "0.7"],
        "RAONST": ["stationary", f"{out}/kick_strong_stationarity_points.csv", "epsilon=0.7"],
        # Long runs: the 8100 s runs; tau = 20 s's 2700 s runs.
        "RLONG": ["ended", f"{long}_events.csv"],
        "RLONGF": ["fills", f"{long}_events.csv"],
        "RLONGB2": ["ended-pooled", f"{out}/long_events.csv"],
        # Smectic order: the end states of (k2) and of the taper's plug sources.
        "RSMB": ["order", ros, "outline_bullet_kick07_19l.d", "60,80,100"],
        "RSMT": ["order", ros, "plug_sources_19l.d", "80,100,120"],
        "RSMD": ["order", ros, "outline_rounded_kick07_19l.d", "60,80,100,120"],
        # Sorting: (j)'s purities.
        "RSORTRT": ["purity", f"{out}/sorting_A_RT_purity.csv", "RT.run-time", "0.5"],
        "RSORTAA": ["purity", f"{out}/sorting_AA_purity.csv", "B.tau", "0.2"],
        "RSORTAA20": ["purity", f"{out}/sorting_AA_purity.csv", "B.tau", "1"],
        "RSORTSH": ["purity", f"{out}/sorting_A_RT_purity.csv", "RT.run-time", "inf"],
        # The theory's parts: speed and rod count (20 deg steps, 4 seeds).
        "RV25": ["thetac", f"{out}/thetac_v_19l_table.csv", "0.25", "plateau"],
        "RV25I": ["thetac", f"{out}/thetac_v_19l_table.csv", "0.25", "plateau", "interval"],
        "RFILL06": ["thetac", f"{out}/thetac_fill_19l_table.csv", "0.6", "plateau"],
        "RFILL06I": ["thetac", f"{out}/thetac_fill_19l_table.csv", "0.6", "plateau", "interval"],
    }
    return {name: ([*c, *args], False) for name, args in cells.items()}


def figures():
    """The figures of (h) and (i), remade with the tables: built after the blocks ran, so that
    a figure reads the CSVs this refill wrote (thetac_eps08.csv is one of them)."""
    return [
        [PY, f"{EXP}/summarize_points.py", *CONV, "--label", "conv_default.d=default (24 substeps, dt 0.02 s)",
         "--label", "conv_substeps48.d=48 substeps", "--label", "conv_dt001.d=dt 0.01 s",
         "--label", "conv_inertial.d=inertial", "--plot", "docs/figures/conv_eta_theta.png"],
        [PY, f"{EXP}/summarize_points.py", *KICK, "--label", "kick_friction_19l.d=kick, friction",
         "--plot", "docs/figures/kick_friction_eta_theta.png"],
        [PY, f"{EXP}/relaxation.py", *STRONG, "--only", "epsilon=0.7", "--plot",
         "docs/figures/eta_t_kick07.png"],
        [PY, f"{EXP}/summarize_points.py", f"{SW}/conv_default.d", *OUTLINE, "--label",
         "conv_default.d=taper", "--label", "outline_bullet_19l.d=bullet", "--label",
         "outline_rounded_19l.d=disc chain", "--plot", "docs/figures/outline_eta_theta.png"],
        *[c for c in [v2tau(SW, ["--range", "60", "140", "--plot", "docs/figures/thetac_v2tau.png"])] if c],
        [PY, f"{EXP}/thetac_eps_plot.py", f"{SW}/thetac_kick_strong.csv", f"{SW}/thetac_eps07.csv",
         *[f for f in (f"{SW}/thetac_eps075.csv", f"{SW}/thetac_eps08.csv") if os.path.exists(f)],
         "--range", "60", "140",
         "--out", "docs/figures/thetac_epsilon.png"],
    ]


def all_figures():
    """figures(), and those of the runs from both sides, the plug sizes, the flux balance, the
    outlines at epsilon = 0.7 and (i3)'s 8100 s runs once their runs exist."""
    both = [[PY, f"{EXP}/relaxation.py", empty, full, "--plot", f"docs/figures/eta_t_box{side}_both_sides.png"]
            for side, (full, empty) in L_PLUG.items() if both_sides(full, empty)]
    both += [[PY, f"{EXP}/relaxation.py", empty, full, "--plot", f"docs/figures/eta_t_v{v}_both_sides.png"]
             for v, (full, empty) in L_PLUG_V.items() if whole(full) and whole(empty)]
    sizes = [c for c in (plug_sizes(side, ["--plot", f"docs/figures/plug_growth_box{side}.png"])
                         for side in PLUG_SIZES) if c]
    balance = [c for c in [flux_balance(["--plot", "docs/figures/flux_balance_box8.685_140.png"])] if c]
    outlines = [c for c in [k2_points(["--plot", "docs/figures/outline_eta_theta_kick07.png"])] if c]
    long = [[PY, f"{EXP}/relaxation.py", I3_LONG, "--plot", "docs/figures/eta_t_eps07_8100s.png"]] if runs(I3_LONG) else []
    return figures() + both + sizes + balance + outlines + long


def written(block):
    """The files a block's command writes: its --out and --by-point, and the file its output is kept in."""
    cmd, _, *keep = block
    return {cmd[k + 1] for k in range(len(cmd) - 1) if cmd[k] in ("--out", "--by-point")} | set(keep)


def independent(table):
    """The blocks that read no file another block writes (and are not evaluated late): their
    commands can run at once, before the others, which run after in the document's order. A
    late block's outputs are those of the command it would give now (its files' paths do not
    depend on what exists)."""
    outputs = {}
    for n, b in table.items():
        b = b() if callable(b) else b
        if b is not None:
            outputs[n] = written(b)
    return [n for n, b in table.items() if b is not None and not callable(b)
            if not any(arg in outputs[m] for m in outputs if m != n for arg in b[0])]


def render(name, table, done=None):
    block = table[name]() if callable(table[name]) else table[name]
    if block is None:
        return "_No run of this sweep has finished yet._"
    cmd, with_stderr, *keep = block
    p = done[name] if done and name in done else subprocess.run(cmd, capture_output=True, text=True)
    fit = os.path.basename(cmd[0]) == "thetac-predict"  # only the fit's refusals are "Fit failed"
    for label, pats in (("Not yet", NOT_YET), ("Fit failed", FIT_FAILED if fit else [])):
        if p.returncode != 0 and any(re.search(pat, p.stderr, re.M) for pat in pats):
            if keep and os.path.exists(keep[0]):
                os.remove(keep[0])  # an earlier state's table is not this one's
            return f"_{label}: " + p.stderr.strip().splitlines()[-1] + "_"
    if p.returncode != 0:
        sys.exit(f"fill_tables: {name}: {' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    if keep:
        with open(keep[0] + ".tmp", "w") as f:
            f.write(p.stdout)
        os.replace(keep[0] + ".tmp", keep[0])
    out = p.stdout.rstrip("\n")
    if "--cell" in cmd:  # one of docs/results.md's numbers: kept inline, as printed
        return out
    if out.startswith("param,"):  # abrods-thetac's CSV: shown as a table
        rows = list(csv.reader(out.splitlines()))
        out = "\n".join(["| " + " | ".join(rows[0]) + " |", "|" + " --- |" * len(rows[0])] +
                        ["| " + " | ".join(r) + " |" for r in rows[1:]])
    elif not out.startswith(("|", "_")):  # a tool's text report: kept as printed
        out = "```text\n" + out + "\n```"
    if with_stderr and p.stderr.strip():
        out += "\n\n" + "\n".join("> " + line for line in p.stderr.strip().splitlines())
    return out


def rounded(x, places):
    """X (a number or its CSV text) to PLACES decimals, halves up: 131.25 reads 131.3."""
    q = decimal.Decimal(1).scaleb(-places)
    return str(decimal.Decimal(str(x)).quantize(q, rounding=decimal.ROUND_HALF_UP))


def rows_of(path, only=()):
    """A CSV's rows, those whose KEY=VALUE filters (KEY=V1,V2) all hold."""
    keep = [o.split("=", 1) for o in only]
    with open(path) as f:
        return [r for r in csv.DictReader(f) if all(r.get(k) in v.split(",") for k, v in keep)]


def by_angle(rows):
    """Rows grouped by trap.theta, in angle order."""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[r["trap.theta"]].append(r)
    return dict(sorted(groups.items(), key=lambda kv: float(kv[0])))


def angles(groups):
    ts = list(groups)
    return f"{ts[0]}°" if len(ts) == 1 else f"{ts[0]}–{ts[-1]}°"


def counted(groups, hit):
    """Per angle, the runs for which HIT holds, as k/n, and the angles."""
    return ", ".join(f"{sum(map(hit, rs))}/{len(rs)}" for rs in groups.values()) + f" at {angles(groups)}"


def wilson(k, n):
    """The 95 % Wilson score interval of k successes in n (scipy's binomtest)."""
    from scipy import stats  # only here: the other cells and blocks need no scipy
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    return f"[{rounded(ci.low, 2)}, {rounded(ci.high, 2)}]"


def ended_filled(r):
    return r["filled_end"] == "true"


def threshold_row(path, value):
    rows = [r for r in rows_of(path) if r["value"] == value]
    if len(rows) != 1:
        sys.exit(f"fill_tables: --cell: {path} has {len(rows)} rows with value {value}, not one")
    return rows[0]


def cell(args):
    """One number of docs/results.md, from a committed CSV (each kind's definition below):

    thetac FILE VALUE plateau|eta01|end [interval]: abrods-thetac's threshold for VALUE, the
      plateau crossing (thetac_deg), the angle where half the runs' last-third mean eta exceeds 0.1
      (thetac_half_deg, the "half filled" column of abrods-thetac as of c553049) or where half the
      runs end filled (thetac_end_filled_deg); with `interval`, its 95 % bounds;
    plateaus FILE VALUE: that row's trapped and free plateaus of eta;
    seeds FILE VALUE: the fewest seeds at an angle of that row;
    ended FILE [K=V ...]: per angle, the runs of a plug_events CSV that end filled (filled_end);
    ended-pooled FILE [K=V ...]: the same pooled over angles, with its Wilson interval;
    fills FILE [K=V ...]: per angle, the fills and escapes of a plug_events CSV;
    step FILE [K=V ...]: the two angles between which the share of runs ending filled falls
      through one half;
    eta01 WORKDIR: per angle, the runs whose last-third mean eta (eta_mean) exceeds 0.1;
    stationary FILE [K=V ...]: of a stationarity.py --by-point CSV, how many angles have their
      middle and last thirds agreeing (z within ±2), and the others' z;
    purity FILE KEY VALUE: sorting_purity.py's purity ± SE for KEY = VALUE, and whether its drift
      is within its error;
    order FILE WORKDIR THETAS: of trap_rosettes.csv, the range over THETAS (comma-separated) of
      the per-angle means of in_rosettes (%) and polar_apex for WORKDIR's end states."""
    kind, rest = args[0], args[1:]
    if kind == "thetac":
        r = threshold_row(rest[0], rest[1])
        col = {"plateau": "thetac", "eta01": "thetac_half", "end": "thetac_end_filled"}[rest[2]]
        if f"{col}_deg" not in r:
            sys.exit(f"fill_tables: --cell thetac: {rest[0]} has no column {col}_deg (give plateau, or eta01 "
                     "for a table with thetac_half, end for one with thetac_end_filled)")
        if not r[f"{col}_deg"]:
            return "none in range (" + r["note"] + ")"
        if rest[3:] == ["interval"]:
            return f"[{rounded(r[f'{col}_lo_deg'], 1)}, {rounded(r[f'{col}_hi_deg'], 1)}]"
        return f"{rounded(r[f'{col}_deg'], 1)}°"
    if kind == "plateaus":
        r = threshold_row(rest[0], rest[1])
        return f"trapped {rounded(r['eta_trapped'], 3)}, free {rounded(r['eta_free'], 4)}"
    if kind == "seeds":
        return threshold_row(rest[0], rest[1])["seeds"]
    if kind in ("ended", "ended-pooled", "fills", "step"):
        groups = by_angle(rows_of(rest[0], rest[1:]))
        if kind == "ended":
            return counted(groups, ended_filled)
        if kind == "ended-pooled":
            rs = [r for g in groups.values() for r in g]
            k = sum(map(ended_filled, rs))
            return f"{k}/{len(rs)} {wilson(k, len(rs))} at {angles(groups)}"
        if kind == "fills":
            return (", ".join(str(sum(int(r["fills"]) for r in g)) for g in groups.values()) + " fills; " +
                    ", ".join(str(sum(int(r["escapes"]) for r in g)) for g in groups.values()) +
                    f" escapes at {angles(groups)}")
        share = [(t, sum(map(ended_filled, g)) / len(g)) for t, g in groups.items()]
        steps = [(a, b) for (a, x), (b, y) in zip(share, share[1:]) if x >= 0.5 > y]
        return ", ".join(f"{a}–{b}°" for a, b in steps) or "none in range"
    if kind == "eta01":
        groups = by_angle([{**params_of(p), **next(csv.DictReader(open(p)))} for p in runs(rest[0])])
        return counted(groups, lambda r: float(r["eta_mean"]) > 0.1)
    if kind == "stationary":
        groups = by_angle(rows_of(rest[0], rest[1:]))
        still = [t for t, g in groups.items() if g[0]["stationary"] == "true"]
        moving = [f"{t}° (z {g[0]['z']})" for t, g in groups.items() if g[0]["stationary"] != "true"]
        return f"{len(still)} of {len(groups)}" + (f"; not {', '.join(moving)}" if moving else "")
    if kind == "purity":
        r = [r for r in rows_of(rest[0]) if r[rest[1]] == rest[2]][0]
        drift = "drift within error" if r["purity_drift_within_error"] == "true" else (
            f"still falling ({rounded(r['purity_drift'], 3)} ± {rounded(r['purity_drift_se'], 3)})")
        return f"{rounded(r['purity'], 3)} ± {rounded(r['purity_se'], 3)}, {drift}"
    if kind == "order":
        thetas = rest[2].split(",")
        groups = collections.defaultdict(list)
        for r in rows_of(rest[0]):
            if r["checkpoint"].startswith(rest[1] + "/") and f"{float(r['trap_theta_deg']):g}" in thetas:
                groups[r["trap_theta_deg"]].append(r)
        if not groups:
            sys.exit(f"fill_tables: --cell order: {rest[0]} has no end state of {rest[1]} at {rest[2]}")
        def span(col, scale, places):
            means = [scale * sum(float(r[col]) for r in g) / len(g) for g in groups.values()]
            return f"{rounded(min(means), places)}–{rounded(max(means), places)}"
        return f"{span('in_rosettes', 100, 1)} % of rods in fans, polar order {span('polar_apex', 1, 2)}"
    sys.exit(f"fill_tables: --cell: no kind {kind} (give thetac, plateaus, seeds, ended, ended-pooled, "
             "fills, step, eta01, stationary, purity or order)")


def chosen(args, table):
    """The blocks --blocks NAME,NAME names (all without it); exits on a name the table lacks."""
    if "--blocks" not in args:
        return list(table)
    k = args.index("--blocks")
    names = args[k + 1].split(",") if k + 1 < len(args) else []
    unknown = [n for n in names if n not in table] or ([] if names else ["(none given)"])
    if unknown:
        sys.exit(f"fill_tables: --blocks: no block {', '.join(unknown)}; give names of blocks in "
                 f"the pages under docs/, comma-separated (e.g. I2ZTABLE,I2ZSTABLE)")
    # A block that reads another's output needs that block chosen too: left out, it would not
    # write it (late blocks are judged by the command they would give now).
    evaluated = {n: (b() if callable(b) else b) for n, b in table.items()}
    outputs = {n: written(b) for n, b in evaluated.items() if b is not None}
    for n in names:
        if evaluated[n] is None:
            continue
        missing = [m for m in outputs if m != n and m not in names
                   if any(arg in outputs[m] for arg in evaluated[n][0])]
        if missing:
            sys.exit(f"fill_tables: --blocks: {n} reads what {', '.join(missing)} write(s); "
                     "add them to --blocks")
    return names


def pages():
    """The pages that may hold blocks: every Markdown file under docs/ but the data's."""
    return sorted(p for p in glob.glob("docs/**/*.md", recursive=True) if not p.startswith("docs/data/"))


def pattern(name):
    """A block's markers and body: on lines of their own (a table), or on one line (a cell)."""
    return re.compile(rf"(<!-- {name} -->\n?)(.*?)(<!-- /{name} -->)", re.S)


def located(names, texts):
    """The page that holds each block; exits on a block in no page or in two."""
    where = {}
    for name in names:
        holders = [p for p, text in texts.items() if pattern(name).search(text)]
        if len(holders) != 1:
            sys.exit(f"fill_tables: block {name} (<!-- {name} --> ... <!-- /{name} -->) is in "
                     f"{len(holders)} pages under docs/ ({', '.join(holders) or 'none'}); it must be in one")
        where[name] = holders[0]
    return where


def filled(text, name, body):
    """TEXT with block NAME's body replaced: a table's on lines of its own, a cell's inline."""
    def sub(m):
        if m.group(1).endswith("\n"):
            return m.group(1) + body + "\n" + m.group(3)
        if "\n" in body:
            sys.exit(f"fill_tables: {name} is a cell (its markers on one line) but its command "
                     f"printed more than one line:\n{body}")
        return m.group(1) + body + m.group(3)
    return pattern(name).sub(sub, text)


def block_index(texts):
    """The BLOCKINDEX table: each block's name and the page that holds it, by page."""
    rows = []
    for page, text in sorted(texts.items()):
        names = [n for n in dict.fromkeys(m.group(1) for m in re.finditer(r"<!-- ([A-Z0-9_]+) -->.*?<!-- /\1 -->", text, re.S))
                 if n != "BLOCKINDEX"]
        if names:
            link = os.path.relpath(page, "docs/experiments")
            rows.append(f"| [{os.path.basename(page)}]({link}) | {', '.join(names)} |")
    return "\n".join(["| page | blocks |", "| --- | --- |", *rows])


def main():
    args = sys.argv[1:]
    if args[:1] in (["--help"], ["-h"]):  # before anything runs: --help must not refill the docs
        print(__doc__)
        return 0
    if args[:1] == ["--cell"]:
        print(cell(args[1:]))
        return 0
    if args[:1] == ["--index"]:
        print(block_index({p: open(p).read() for p in pages()}))
        return 0
    check = "--check" in args
    texts = {p: open(p).read() for p in pages()}
    new = dict(texts)
    with tempfile.TemporaryDirectory() as scratch:
        table = blocks(scratch if check else SW)
        names = chosen(args, table)
        if len(names) < len(table):
            table = {n: b for n, b in table.items() if n in names}
        where = located(table, texts)
        # The blocks that depend on no other run first, two at a time (the tools are single-threaded).
        first = independent(table)
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            futures = {n: pool.submit(subprocess.run, table[n][0], capture_output=True, text=True)
                       for n in first}
            done = {n: f.result() for n, f in futures.items()}
        for name in table:  # in order: a block that reads a CSV comes after the one writing it
            # A command that names the file it reads (thetac-predict fit) names the scratch copy.
            body = render(name, table, done).replace(scratch, SW)
            new[where[name]] = filled(new[where[name]], name, body)
    changed = [p for p in texts if new[p] != texts[p]]
    if check:
        for p in changed:
            print(f"fill_tables: {p} differs from its commands' output", file=sys.stderr)
        return 1 if changed else 0
    for cmd in [] if "--blocks" in args else all_figures():
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"fill_tables: {' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    for path in changed:
        with open(path + ".tmp", "w") as f:
            f.write(new[path])
        os.replace(path + ".tmp", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
