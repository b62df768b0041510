"""Figures: matplotlib without a display, saved whole or not at all."""
from __future__ import annotations

import os
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def new_figure(width: float = 6.0, height: float = 4.0, **kwargs: Any):
    """A figure and its axes (plt.subplots), for a file."""
    return plt.subplots(figsize=(width, height), **kwargs)


def save_figure(fig, path: str, dpi: int = 120) -> None:
    """Saves fig to path through a temporary name in the same directory (renamed when whole, so
    a reader never sees half a PNG), and closes it. The format is the path's suffix."""
    root, ext = os.path.splitext(path)
    tmp = f"{root}.tmp{ext or '.png'}"
    fig.savefig(tmp, dpi=dpi)
    plt.close(fig)
    os.replace(tmp, path)
