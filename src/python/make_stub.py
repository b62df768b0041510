"""Writes abrods/__init__.pyi, the type stub of the built module, from the module itself.

Run by the build (src/CMakeLists.txt) after the module is linked, so the stub
cannot drift from it: the Scene keywords come from abrods.keys() (the same key
tables as the command line and docs/keys.md) and every other name from the
module's own docstrings. Editors and type checkers read the stub beside the
.so; Python itself never does.

    PYTHONPATH=build python3 src/python/make_stub.py build/abrods/__init__.pyi
"""
import inspect
import os
import re
import sys

import abrods

# Any keyword's value as settings_of() in module.cpp takes it: written out as
# text and checked by the key's own parser (species keys, whose names depend
# on the species, come in through **keys typed so).
VALUE = "float | bool | str | Sequence[str]"


def value_type(key):
    """A scene key's type from its range text (docs/keys.md): a choice of
    words is a Literal, true | false a bool, anything numeric a float or the
    words its range allows ("inf", "auto", "off"), as text."""
    rng = key["range"]
    if key["keyword"] == "species":
        return "str | Sequence[str]"
    if rng == "true | false":
        return "bool | str"
    if re.fullmatch(r"[a-z-]+( \| [a-z-]+)+", rng):
        return "Literal[" + ", ".join(f'"{w}"' for w in rng.split(" | ")) + "]"
    if rng == "":
        return "str"
    return "float | str"

# The members' types: pybind11's docstrings carry no annotations worth
# parsing for lambdas, so they are stated here once; the test checks that
# this table and the module name the same members.
SIGNATURES = {
    "Scene": {
        "rods_per_species": "dict[str, int | None]",
        "species": "list[str]",
        "ini": "str",
        "dt": "float",
        "duration": "float",
        "seed": "int",
    },
    "Simulation": {
        "__init__": "(self, scene: Scene) -> None",
        "run": "(self, seconds: float) -> None",
        "finish": "(self) -> None",
        "checkpoint": "(self, path: str) -> None",
        "__enter__": "(self) -> Simulation",
        "__exit__": "(self, type: object, value: object, traceback: object) -> None",
        "__getattr__": "(self, name: str) -> NDArray[np.float64]",
        "time": "float",
        "step_count": "int",
        "dt": "float",
        "rod_count": "int",
        "positions": "NDArray[np.float64]",
        "unwrapped_positions": "NDArray[np.float64]",
        "angles": "NDArray[np.float64]",
        "velocities": "NDArray[np.float64]",
        "species": "NDArray[np.int32]",
        "species_names": "list[str]",
        "rod_areas": "list[float]",
        "rod_outlines": "list[tuple[list[NDArray[np.float64]], float]]",
        "trap": "Trap | None",
        "add_callback": "(self, fn: Callable[[Simulation], object], *, every: float, "
                        "at_end: Callable[[Simulation], object] | None = None) -> Callback",
        "remove_callback": "(self, callback: Callback) -> None",
        "callbacks": "list[Callback]",
        "columns": "list[str]",
        "timeseries": "dict[str, NDArray[np.float64]]",
        "overlap": "dict[str, float]",
    },
    "Trap": {
        "apex": "tuple[float, float]",
        "axis": "tuple[float, float]",
        "half_angle": "float",
        "arm": "float",
        "area": "float",
        "rest_speed": "float",
        "tips": "NDArray[np.float64]",
        "contains": "(self, xy: ArrayLike) -> NDArray[np.bool_] | bool",
        "distance_outside": "(self, xy: ArrayLike) -> NDArray[np.float64] | float",
        "keys": "(self) -> list[str]",
        "__getitem__": "(self, name: str) -> object",
    },
    "Callback": {
        "fn": "Callable[[Simulation], object]",
        "at_end": "Callable[[Simulation], object] | None",
        "every": "float",
        "every_steps": "int",
        "attached": "bool",
    },
}
# In the order the stub declares them (a name is used before it is declared only in annotations,
# which type checkers read whole).
CLASSES = (abrods.Scene, abrods.Simulation, abrods.Trap, abrods.Callback)
SETTABLE = {("Simulation", "positions"), ("Simulation", "angles")}


def doc_of(obj):
    """The docstring without pybind11's signature lines (name(args) -> type)."""
    text = inspect.getdoc(obj) or ""
    signature = re.compile(r"[A-Za-z_]\w*\(.*\)( -> .*)?")
    lines = [ln for ln in text.splitlines() if not signature.fullmatch(ln) and not ln.startswith("Overloaded")]
    return " ".join(ln.strip() for ln in lines if ln.strip() and not ln.strip()[0].isdigit())


def quoted(text, indent):
    text = text.replace("\\", "\\\\").replace('"""', "'''")
    if text.endswith('"'):
        text += " "  # a closing quote would merge with the docstring's own
    return f'{indent}"""{text}"""\n' if text else ""


def members(cls):
    return [n for n in vars(cls) if not n.startswith("__") or n in SIGNATURES[cls.__name__]]


def scene_init(keys):
    """Scene.__init__ with one keyword per scene key; species keys (A_tau, B_count, ...)
    depend on the species' names, so they come in through **keys."""
    lines = ["    def __init__(\n", "        self,\n", "        path: str | None = None,\n",
             "        *,\n"]
    for k in keys:
        if k["scope"] == "scene":
            lines.append(f"        {k['keyword']}: {value_type(k)} = ...,\n")
    lines.append(f"        **keys: {VALUE},\n")
    lines.append("    ) -> None:\n")
    doc = doc_of(abrods.Scene.__init__) + "\n\n        Keys (keyword: unit; range; help):\n"
    for k in keys:
        unit = f" [{k['unit']}]" if k["unit"] else ""
        default = "" if k["default"] is None else f"; default {k['default']}"
        name = k["keyword"] if k["scope"] == "scene" else "<species>_" + k["keyword"]
        doc += f"        {name}{unit}: {k['range']}{default}. {k['help']}\n"
    lines.append(quoted(doc + "        ", "        "))
    lines.append("        ...\n")
    return "".join(lines)


def write(path):
    keys = abrods.keys()
    out = [quoted(abrods.__doc__, ""),
           "# Generated by src/python/make_stub.py from the built module: do not edit.\n",
           "from collections.abc import Callable, Sequence\n", "from typing import Literal\n\n",
           "import numpy as np\n", "from numpy.typing import ArrayLike, NDArray\n\n"]
    for cls in CLASSES:
        sig = SIGNATURES[cls.__name__]
        out.append(f"class {cls.__name__}:\n" + quoted(doc_of(cls), "    "))
        if cls is abrods.Scene:
            out.append(scene_init(keys))
        for name in members(cls):
            if name == "__init__" and cls is abrods.Scene:
                continue
            if name not in sig:
                sys.exit(f"make_stub: {cls.__name__}.{name} has no entry in SIGNATURES")
            attr = vars(cls)[name]
            doc = doc_of(attr)
            if sig[name].startswith("("):
                out.append(f"    def {name}{sig[name]}:\n")
                out.append(quoted(doc, "        ") + "        ...\n")
            else:
                out.append(f"    @property\n    def {name}(self) -> {sig[name]}:\n")
                out.append(quoted(doc, "        ") + "        ...\n")
                if (cls.__name__, name) in SETTABLE:
                    out.append(f"    @{name}.setter\n    def {name}(self, value: NDArray[np.float64]) "
                               "-> None: ...\n")
        out.append("\n")
    out.append("def keys() -> list[dict[str, str | None]]:\n" + quoted(doc_of(abrods.keys), "    ")
               + "    ...\n\n")
    out.append(f"def resume(path: str, **keys: {VALUE}) -> Simulation:\n"
               + quoted(doc_of(abrods.resume), "    ") + "    ...\n")
    with open(path + ".tmp", "w") as f:
        f.writelines(out)
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_stub.py OUT.pyi")
    write(sys.argv[1])
