"""Antiperiodic waveforms: ``f(t + T) = -f(t)`` (relay limit cycles, forced oscillations).

The closed forms of Hirai's chapters hold on one half period ``0 <= s < T``; every other
time is folded onto it by :func:`fold_antiperiodic`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["fold_antiperiodic"]


def fold_antiperiodic(t: ArrayLike, T: float) -> tuple[np.ndarray, np.ndarray]:
    """``(sign, s)`` with ``t = k T + s``, ``0 <= s < T`` and ``sign = (-1)^k``, so that
    an antiperiodic waveform is ``f(t) = sign * f(s)``.

    Parameters
    ----------
    t : array_like
        Times (any unit).
    T : float
        Half period (same unit), > 0.

    Returns
    -------
    (ndarray, ndarray)
        ``sign`` (+1 or -1) and the folded time ``s`` (unit of ``t``).
    """
    t = np.asarray(t, dtype=float)
    k = np.floor(t / T)
    return np.where(k % 2 == 0, 1.0, -1.0), t - k * T
