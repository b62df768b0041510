"""An experiment is one TOML manifest (experiments/NAME.toml, read with tomllib): its question,
its sweeps (grid, flags, seeds, duration, workdir) and the tables and figures it yields, each
with the claim it supports. Paths are relative to the repository: the directory above the
manifest's experiments/ directory.

    question = "Where does the trap stop filling as the kick noise grows?"
    uses = ["kick-strength-sweep"]         # sweeps defined by other manifests, read here too

    [[sweep]]
    name = "thetac_eps0.7_19l"             # its workdir is docs/data/sweeps/NAME.d unless given
    grid = { epsilon = "0.7", "trap.theta" = "115:140:5" }   # in order: the order names runs
    seeds = 8
    duration = 2700
    shards = 8                             # shard k holds seed k + 1 of every point
    timeseries = true
    checkpoint_every = 300
    keep_checkpoints = true
    flags = ["--tau", "inf", "--kick-persistence", "friction"]

    [[table]]
    marker = "I3PTABLE"                    # <!-- I3PTABLE --> ... <!-- /I3PTABLE --> in docs/**/*.md
    claim = "theta_c at epsilon = 0.7 with 8 seeds at 5 deg steps"
    command = ["scripts/abrods-thetac", "{runs:thetac_eps0.7_19l}", "--param", "epsilon"]
    stderr = true                          # the tool's summary lines too, quoted below the table
    keep = "{out}/thetac_eps07.csv"        # where its output is kept (read by later tables)

    [[figure]]
    path = "docs/figures/eta_t_eps07.png"
    claim = "..."
    command = ["{py}", "{exp}/relaxation.py", "{workdir:thetac_eps0.7_19l}", "--plot", "{path}"]

In a command, {runs:NAME} stands for the sweep's finished runs (those of its grid and seeds,
however many other runs its workdir holds; several arguments; with
{runs:NAME:KEY=V1,V2;KEY2=V3} those at these values only),
{workdir:NAME} for its workdir, {csv:NAME} for its merged CSV, {out} for the directory
the tables' CSVs are written to (docs/data/sweeps; a scratch directory under --check),
{py} for /usr/bin/python3, {exp} for bench/experiments and {path} for a figure's path.
"""
from __future__ import annotations

import os
import re
import tomllib
from dataclasses import dataclass, field
from typing import Any

from . import runs as R

DATA = "docs/data/sweeps"
PY = "/usr/bin/python3"
EXP = "bench/experiments"


class ManifestError(ValueError):
    """A manifest that cannot be read: the message names the file and the key."""


@dataclass
class Sweep:
    name: str
    workdir: str
    grid: list[tuple[str, str]]
    seeds: int
    duration: float
    seed0: int = 1
    shards: int = 1
    flags: list[str] = field(default_factory=list)
    timeseries: bool = False
    checkpoint_every: float = 0.0
    keep_checkpoints: bool = False
    merged: str | None = None

    @property
    def csv(self) -> str:
        """The merged CSV: as given (sweeps sharing a workdir), else beside the workdir (NAME.csv
        for NAME.d)."""
        if self.merged:
            return self.merged
        return self.workdir[:-len(".d")] + ".csv" if self.workdir.endswith(".d") else self.workdir + ".csv"

    def has_run(self, path: str) -> bool:
        """Whether the run at path (its file's name) is one of this sweep's: its grid keys at
        one of the grid's values each, nothing else but the seed, a seed of the sweep's."""
        p = R.params_of(path)
        try:
            seed = int(p.pop("seed"))
        except (KeyError, ValueError):
            return False
        values = {k: set(R.grid_values(v)) for k, v in self.grid}
        return (set(p) == set(values) and all(p[k] in vs for k, vs in values.items())
                and self.seed0 <= seed < self.seed0 + self.seeds)

    def runs(self, root: str) -> list[str]:
        """This sweep's finished runs' summaries (its workdir may hold other sweeps' runs)."""
        return [f for f in R.run_summaries(os.path.join(root, self.workdir)) if self.has_run(f)]

    def sweep_args(self) -> list[str]:
        """abrods-sweep's options for this sweep, up to and including the flags after --."""
        args = [x for k, v in self.grid for x in ("--grid", f"{k}={v}")]
        args += ["--seeds", str(self.seeds), "--seed0", str(self.seed0), "--workdir", self.workdir]
        if self.timeseries:
            args.append("--timeseries")
        if self.checkpoint_every > 0:
            args += ["--checkpoint-every", f"{self.checkpoint_every:g}"]
        if self.keep_checkpoints:
            args.append("--keep-checkpoints")
        return args + ["--", *self.flags, "--duration", f"{self.duration:g}"]


@dataclass
class Output:
    """A table (filled into its marker's block) or a figure (written to its path)."""
    kind: str
    name: str  # the marker of a table, the path of a figure
    claim: str
    command: list[str]
    stderr: bool = False
    keep: str | None = None


@dataclass
class Manifest:
    path: str
    root: str
    question: str
    sweeps: dict[str, Sweep]  # its own and those of the manifests it uses
    tables: list[Output]
    figures: list[Output]
    own: list[str] = field(default_factory=list)  # the sweeps it defines (and runs)
    uses: list[str] = field(default_factory=list)  # the paths of the manifests it uses

    @property
    def name(self) -> str:
        return os.path.splitext(os.path.basename(self.path))[0]


def _get(table: dict[str, Any], key: str, kind: type | tuple[type, ...], where: str, default: Any = ...):
    if key not in table:
        if default is ...:
            raise ManifestError(f"{where}: no '{key}'")
        return default
    value = table[key]
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        names = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise ManifestError(f"{where}: '{key}' must be {names}, not {value!r}")
    return value


def _values(v: Any, where: str) -> str:
    """A grid key's values as abrods-sweep reads them: "a,b" and/or "start:stop:step"."""
    if isinstance(v, bool):
        raise ManifestError(f"{where}: a grid value must be a number, a string or a list")
    if isinstance(v, (int, float)):
        return f"{v:g}"
    if isinstance(v, str) and v.strip():
        return v
    if isinstance(v, list) and v:
        return ",".join(_values(x, where) for x in v)
    raise ManifestError(f"{where}: a grid value must be a number, a string or a list, not {v!r}")


KNOWN_TOP = {"question", "uses", "sweep", "table", "figure"}
KNOWN_SWEEP = {"name", "workdir", "csv", "grid", "seeds", "seed0", "duration", "shards", "flags",
               "timeseries", "checkpoint_every", "keep_checkpoints"}
KNOWN_OUTPUT = {"marker", "path", "claim", "command", "stderr", "keep"}


def _unknown(table: dict[str, Any], known: set[str], where: str) -> None:
    extra = sorted(set(table) - known)
    if extra:
        raise ManifestError(f"{where}: unknown key {', '.join(extra)} (known: {', '.join(sorted(known))})")


def load(path: str, _using: tuple[str, ...] = ()) -> Manifest:
    """Reads and checks a manifest, and the sweeps of the manifests it uses (experiments/NAME.toml
    beside it); ManifestError names the file and the key at fault."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise ManifestError(f"{path}: {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise ManifestError(f"{path}: not TOML: {e}") from None
    _unknown(data, KNOWN_TOP, path)
    root = os.path.dirname(os.path.dirname(os.path.abspath(path)))
    question = _get(data, "question", str, path)
    used: dict[str, Sweep] = {}
    uses: list[str] = []
    for name in _get(data, "uses", list, path, []):
        other = os.path.join(os.path.dirname(os.path.abspath(path)), f"{name}.toml")
        uses.append(other)
        if os.path.abspath(other) in _using + (os.path.abspath(path),):
            raise ManifestError(f"{path}: uses {name}, which uses it back")
        if not os.path.isfile(other):
            raise ManifestError(f"{path}: uses {name}, but {other} does not exist")
        for sw in load(other, _using + (os.path.abspath(path),)).sweeps.values():
            used.setdefault(sw.name, sw)
    sweeps: dict[str, Sweep] = {}
    for k, s in enumerate(_get(data, "sweep", list, path, [])):
        where = f"{path}: sweep {k + 1}"
        _unknown(s, KNOWN_SWEEP, where)
        name = _get(s, "name", str, where)
        where = f"{path}: sweep {name}"
        if name in sweeps or name in used:
            raise ManifestError(f"{where}: a second sweep of that name (here or in a manifest it uses)")
        grid = _get(s, "grid", dict, where)
        if not grid:
            raise ManifestError(f"{where}: 'grid' names no key")
        sw = Sweep(name=name, workdir=_get(s, "workdir", str, where, f"{DATA}/{name}.d"),
                   grid=[(key, _values(v, f"{where}: grid {key}")) for key, v in grid.items()],
                   seeds=_get(s, "seeds", int, where), duration=float(_get(s, "duration", (int, float), where)),
                   seed0=_get(s, "seed0", int, where, 1), shards=_get(s, "shards", int, where, 1),
                   flags=[str(x) for x in _get(s, "flags", list, where, [])],
                   timeseries=_get(s, "timeseries", bool, where, False),
                   checkpoint_every=float(_get(s, "checkpoint_every", (int, float), where, 0)),
                   keep_checkpoints=_get(s, "keep_checkpoints", bool, where, False),
                   merged=_get(s, "csv", str, where, None))
        for key, v in sw.grid:
            try:
                R.grid_values(v)
            except ValueError as e:
                raise ManifestError(f"{where}: grid {key}: {e}") from None
        if sw.seeds < 1 or sw.shards < 1 or sw.duration <= 0:
            raise ManifestError(f"{where}: seeds and shards must be >= 1 and duration > 0")
        sweeps[name] = sw
    own = list(sweeps)
    sweeps.update(used)
    outputs: dict[str, list[Output]] = {"table": [], "figure": []}
    for kind, key in (("table", "marker"), ("figure", "path")):
        for k, t in enumerate(_get(data, kind, list, path, [])):
            where = f"{path}: {kind} {k + 1}"
            _unknown(t, KNOWN_OUTPUT, where)
            name = _get(t, key, str, where)
            where = f"{path}: {kind} {name}"
            command = _get(t, "command", list, where)
            if not command or not all(isinstance(c, str) for c in command):
                raise ManifestError(f"{where}: 'command' must be a list of strings")
            for ref in re.findall(r"\{(?:runs|workdir|csv):([^{}:]+)(?::[^{}]*)?\}", " ".join(command)):
                if ref not in sweeps:
                    raise ManifestError(f"{where}: the command names sweep '{ref}', which the "
                                        f"manifest has not ({', '.join(sweeps) or 'none'})")
            outputs[kind].append(Output(kind, name, _get(t, "claim", str, where), command,
                                        _get(t, "stderr", bool, where, False),
                                        _get(t, "keep", str, where, None)))
    names = [t.name for t in outputs["table"]]
    if len(names) != len(set(names)):
        raise ManifestError(f"{path}: a marker is given to two tables")
    return Manifest(path, root, question, sweeps, outputs["table"], outputs["figure"], own, uses)


def in_order(manifests: list[Manifest]) -> list[Manifest]:
    """The manifests, each after those it uses (whose tables may keep CSVs it reads)."""
    by = {os.path.abspath(m.path): m for m in manifests}
    done: list[Manifest] = []

    def visit(m: Manifest) -> None:
        if m in done:
            return
        for u in m.uses:
            if u in by:
                visit(by[u])
        done.append(m)
    for m in manifests:
        visit(m)
    return done


def expand(command: list[str], m: Manifest, out: str, path: str = "") -> list[str] | None:
    """A command with its templates filled, a sweep with no finished run yet left out ({runs:}
    and {workdir:} of it give no argument: a table over several sweeps shows those begun);
    None if no sweep it names has a finished run."""
    refs = re.findall(r"\{(?:runs|workdir|csv):([^{}:]+)(?::[^{}]*)?\}", " ".join(command))
    begun = {ref for ref in refs if m.sweeps[ref].runs(m.root)}
    if refs and not begun:
        return None
    args: list[str] = []
    for tok in command:
        empty = re.fullmatch(r"\{(?:runs|workdir):([^{}:]+)(?::[^{}]*)?\}", tok)
        if empty and empty.group(1) not in begun:
            continue
        whole = re.fullmatch(r"\{runs:([^{}:]+)(?::([^{}]+))?\}", tok)
        if whole:
            only = R.only_values(whole.group(2).split(";")) if whole.group(2) else {}
            found = [f for f in m.sweeps[whole.group(1)].runs(m.root)
                     if R.point_kept(R.params_of(f), only)]
            if not found:
                return None
            args += [os.path.relpath(f, m.root) for f in found]
            continue

        def one(match: re.Match[str]) -> str:
            kind, _, ref = match.group(1).partition(":")
            if kind == "workdir":
                return m.sweeps[ref].workdir
            if kind == "csv":
                return m.sweeps[ref].csv
            return {"out": out, "py": PY, "exp": EXP, "path": path}.get(kind, match.group(0))
        args.append(re.sub(r"\{([a-z]+(?::[^{}]+)?)\}", one, tok))
    return args
