"""Command-line helpers shared by the analysis tools: options that exit with one line naming
the tool and the option (exit 2), never a traceback."""
from __future__ import annotations

import argparse
import sys
from typing import Iterable

from . import runs as R


def die(tool: str, msg: str) -> None:
    """One line on stderr, `tool: msg`, and exit 2."""
    print(f"{tool}: {msg}", file=sys.stderr)
    sys.exit(2)


def only_values(items: Iterable[str], tool: str) -> dict[str, set[str]]:
    """The --only KEY=V1,V2 options (runs.only_values), or exit naming the tool."""
    try:
        return R.only_values(items)
    except ValueError as e:
        die(tool, str(e))
        raise


def workdir_labels(items: Iterable[str], tool: str) -> dict[str, str]:
    """The --label DIR=NAME options (runs.workdir_labels), or exit naming the tool."""
    try:
        return R.workdir_labels(items)
    except ValueError as e:
        die(tool, str(e))
        raise


def keyword(text: str) -> tuple[str, int | float | str]:
    """A KEY=VALUE option as an abrods.Scene keyword and its value (int, float or text)."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"'{text}': give KEY=VALUE (an abrods.Scene keyword)")
    for conv in (int, float):
        try:
            return key, conv(value)
        except ValueError:
            pass
    return key, value
