"""Sample grids written in the config as ``{start, stop, num}`` (one helper for all).

The config loader has already refused grids that are not finite, not increasing or too
large (:func:`servorepro.fileio.validate_grids`), so these only build the arrays.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def linear(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` evenly spaced points from ``start`` to ``stop`` (both included)."""
    return np.linspace(grid["start"], grid["stop"], grid["num"])


def geometric(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` points evenly spaced in log from ``start`` to ``stop`` (both > 0)."""
    return np.geomspace(grid["start"], grid["stop"], grid["num"])


def log10(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``10**log10_min`` to ``10**log10_max`` (a frequency axis)."""
    return np.logspace(grid["log10_min"], grid["log10_max"], grid["num"])
