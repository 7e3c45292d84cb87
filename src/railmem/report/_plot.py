"""Small plotting helpers shared by the chapter modules (matplotlib, object-oriented API, no pyplot)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

__all__ = ["SPEED_COLOURS", "PHASE_COLOURS", "axes_row", "finish", "colour"]

SPEED_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple")
PHASE_COLOURS = {"acceleration": "tab:blue", "constant": "tab:green", "deceleration": "tab:red"}


def colour(i: int) -> str:
    return SPEED_COLOURS[i % len(SPEED_COLOURS)]


def axes_row(fig: Figure, n: int, *, sharey: bool = False, titles: Sequence[str] | None = None) -> list:
    """``n`` axes side by side (panel letters (a), (b), ... when there are several)."""
    axes = np.atleast_1d(fig.subplots(1, n, sharey=sharey)).tolist()
    for i, ax in enumerate(axes):
        t = titles[i] if titles else ""
        if n > 1:
            t = f"({chr(97 + i)}) {t}".strip()
        if t:
            ax.set_title(t, fontsize=10)
    return axes


def finish(fig: Figure, axes: Sequence | None = None, *, legend: bool = True) -> None:
    """Grid, small legends, tight layout."""
    for ax in axes if axes is not None else fig.axes:
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        if legend and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, framealpha=0.85)
    fig.tight_layout()
