"""Sample grids written in the config as ``{start, stop, num}`` (one helper for all).

The config loader has already refused grids that are not finite, not increasing or too
large (:func:`servorepro.config_checks.check_config`), so these only build the arrays.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def linear(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` evenly spaced points from ``start`` to ``stop`` (both included).

    Parameters
    ----------
    grid : Mapping
        ``{start, stop, num}``, in the units of the axis.

    Returns
    -------
    numpy.ndarray
        The points, shape (num,).
    """
    return np.linspace(grid["start"], grid["stop"], grid["num"])


def geometric(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` points evenly spaced in log from ``start`` to ``stop`` (both > 0, both included).

    Parameters
    ----------
    grid : Mapping
        ``{start, stop, num}``, in the units of the axis.

    Returns
    -------
    numpy.ndarray
        The points, shape (num,).
    """
    return np.geomspace(grid["start"], grid["stop"], grid["num"])


def log10(grid: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``10**log10_min`` to ``10**log10_max`` (a frequency axis).

    Parameters
    ----------
    grid : Mapping
        ``{log10_min, log10_max, num}`` (decimal exponents of the axis' units).

    Returns
    -------
    numpy.ndarray
        The points, shape (num,).
    """
    return np.logspace(grid["log10_min"], grid["log10_max"], grid["num"])
