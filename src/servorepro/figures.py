"""Figure conventions: Japanese-capable font, caption block, PNG+SVG output."""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import matplotlib
import matplotlib_fontja  # noqa: F401  (registers IPAexGothic for the Japanese captions)
from matplotlib.figure import Figure

from .catalog import Item
from .fileio import atomic_path

# Figures are made with matplotlib.figure.Figure directly (no pyplot: no GUI backend, no
# global figure manager, and a shorter start-up of every job); savefig renders with Agg.
matplotlib.rcParams.update({
    "font.family": ["IPAexGothic", "DejaVu Sans"],
    "svg.hashsalt": "servorepro",  # deterministic SVG ids
    "svg.fonttype": "none",
    "axes.grid": True,
    "grid.alpha": 0.3,
    "figure.dpi": 100,
})
# Deterministic PNG/SVG metadata: no creation dates.
_METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


def new_figure(nrows: int = 1, ncols: int = 1, width: float = 7.0, height: float = 4.5,
               **kwargs) -> tuple[Figure, object]:
    """A figure with ``nrows x ncols`` axes (returned as ``plt.subplots`` does).

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes.
    width, height : float
        Figure size [inch].
    **kwargs
        Passed to :meth:`matplotlib.figure.Figure.subplots` (``sharex``, ...).

    Returns
    -------
    tuple
        The :class:`~matplotlib.figure.Figure` and its axes (one ``Axes`` or an array of
        them, squeezed).
    """
    fig = Figure(figsize=(width, height))
    axes = fig.subplots(nrows, ncols, squeeze=True, **kwargs)
    return fig, axes


def display_width(text: str) -> int:
    """Width in columns: full-width (CJK) characters count twice.

    Parameters
    ----------
    text : str
        The text.

    Returns
    -------
    int
        Display width in columns.
    """
    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


def wrap(text: str, width: int) -> list[str]:
    """Greedy line wrapping by display width; words longer than a line (Japanese text has
    no spaces) are broken between characters.

    Parameters
    ----------
    text : str
        The text.
    width : int
        Line width in display columns.

    Returns
    -------
    list of str
        The lines, without trailing spaces.
    """
    lines: list[str] = []
    line = ""
    for word in re.findall(r"\S+\s*", text):
        for piece in ([word] if display_width(word) <= width else list(word)):
            if line.strip() and display_width(line + piece.rstrip()) > width:
                lines.append(line.rstrip())
                line = piece.lstrip()
            else:
                line += piece
    if line.strip():
        lines.append(line.rstrip())
    return lines


def add_caption(fig: Figure, item: Item, parameters: str = "", status_hint: str = "") -> None:
    """Write the caption (original number, Japanese, English), the parameters and the
    status hint below the axes, leaving room for them.

    Parameters
    ----------
    fig : Figure
        The figure.
    item : Item
        Its catalog item (gives the caption).
    parameters : str
        The parameters line (empty: none).
    status_hint : str
        The check verdict and notes (empty: none).
    """
    width = int(fig.get_figwidth() * 15)  # characters per line at 8 pt
    lines = wrap(item.caption, width)
    if parameters:
        lines += wrap("Parameters: " + parameters, width)
    if status_hint:
        lines += wrap(status_hint, width)
    height = fig.get_figheight()
    pad = (0.15 * len(lines) + 0.12) / height
    fig.tight_layout(rect=(0, pad, 1, 1))
    fig.text(0.01, 0.01, "\n".join(lines), fontsize=8, va="bottom", ha="left")


def save_figure(fig: Figure, png: str | Path, svg: str | Path) -> None:
    """Save ``fig`` to PNG (130 dpi) and SVG atomically, without creation dates.

    Parameters
    ----------
    fig : Figure
        The figure.
    png, svg : str or Path
        Output files.
    """
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=130, metadata=_METADATA["png"])
    with atomic_path(svg) as tmp:
        fig.savefig(tmp, format="svg", metadata=_METADATA["svg"])
