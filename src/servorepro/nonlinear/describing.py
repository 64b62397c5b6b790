"""Describing functions (first-harmonic complex gains) of memoryless and hysteretic
nonlinearities driven by ``x = a sin(wt)``.

The describing function is ``N(a) = (b1 + j a1) / a`` where ``b1``/``a1`` are the sine/cosine
Fourier coefficients of the output's fundamental; a lagging (hysteretic) element has
``Im N < 0``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["DESCRIBING_FUNCTIONS", "describing_function"]


def _relay(a: np.ndarray, M: float = 1.0) -> np.ndarray:
    return 4.0 * M / (np.pi * a) + 0j


def _relay_hysteresis(a: np.ndarray, M: float = 1.0, h: float = 0.0) -> np.ndarray:
    # switching at +-h/2 (total hysteresis width h, Hirai Fig 2.2(a)); undefined (nan)
    # below a = h/2, where the relay never switches.
    if h < 0:
        raise ValueError(f"relay_hysteresis: h must be >= 0, got {h}")
    r = np.divide(h / 2.0, a)
    ok = r <= 1.0
    rr = np.where(ok, r, 0.0)
    n = 4.0 * M / (np.pi * a) * (np.sqrt(1.0 - rr**2) - 1j * rr)
    return np.where(ok, n, np.nan + 0j)


def _coulomb(a: np.ndarray, F: float = 1.0) -> np.ndarray:
    # friction F sgn(v) as a function of the velocity amplitude a
    return 4.0 * F / (np.pi * a) + 0j


def _saturation(a: np.ndarray, limit: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Unit-slope (``k``) linear zone up to ``|x| = limit``, then constant ``k*limit``."""
    if limit <= 0:
        raise ValueError(f"saturation: limit must be > 0, got {limit}")
    r = np.minimum(limit / a, 1.0)
    return (2.0 * k / np.pi) * (np.arcsin(r) + r * np.sqrt(1.0 - r**2)) + 0j


def _dead_zone(a: np.ndarray, d: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Zero output for ``|x| <= d``, slope ``k`` outside (``k (x - d sgn x)``)."""
    if d < 0:
        raise ValueError(f"dead_zone: d must be >= 0, got {d}")
    if d == 0:
        return np.full_like(a, k, dtype=complex)
    return k - _saturation(a, limit=d, k=k)


def _backlash(a: np.ndarray, b: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Backlash of half-width ``b`` and slope ``k`` (gear play 2b); zero for a <= b."""
    if b < 0:
        raise ValueError(f"backlash: b must be >= 0, got {b}")
    d = np.minimum(b / a, 1.0)
    re = (k / np.pi) * (np.pi / 2 + np.arcsin(1 - 2 * d) + 2 * (1 - 2 * d) * np.sqrt(d * (1 - d)))
    im = -(4.0 * k / np.pi) * d * (1 - d)
    return re + 1j * im


DESCRIBING_FUNCTIONS: dict[str, Callable[..., np.ndarray]] = {
    "relay": _relay,
    "relay_hysteresis": _relay_hysteresis,
    "coulomb": _coulomb,
    "saturation": _saturation,
    "dead_zone": _dead_zone,
    "backlash": _backlash,
}


def describing_function(kind: str, a: ArrayLike, **params: float) -> np.ndarray | complex:
    """Describing function ``N(a)`` of a standard nonlinearity.

    Parameters
    ----------
    kind : str
        ``"relay"`` (output +-M; ``M``), ``"relay_hysteresis"`` (+-M, switching at
        ``x = +-h/2``; ``M``, ``h``), ``"coulomb"`` (``F sgn v`` against velocity amplitude;
        ``F``), ``"saturation"`` (``limit``, slope ``k``), ``"dead_zone"`` (half-width
        ``d``, slope ``k``), ``"backlash"`` (half-width ``b``, slope ``k``).
    a : array_like
        Input amplitude(s), > 0.
    **params : float
        Parameters of the element (defaults 1, ``h`` defaults 0).

    Returns
    -------
    complex or ndarray of complex
        The complex gain; ``nan`` where it is undefined (relay with hysteresis for
        ``a < h/2``).

    Examples
    --------
    >>> abs(describing_function("relay", 2.0, M=1.0))  # 4M/(pi a)
    0.6366197723675814
    """
    if kind not in DESCRIBING_FUNCTIONS:
        raise ValueError(f"describing_function: unknown kind {kind!r}; allowed: "
                         f"{sorted(DESCRIBING_FUNCTIONS)}")
    arr = np.asarray(a, dtype=float)
    if np.any(~(arr > 0)):
        raise ValueError("describing_function: amplitude a must be > 0")
    try:
        out = DESCRIBING_FUNCTIONS[kind](arr, **params)
    except TypeError as exc:
        raise ValueError(f"describing_function({kind!r}): bad parameters {sorted(params)}: "
                         f"{exc}") from exc
    return complex(out) if out.ndim == 0 else out
