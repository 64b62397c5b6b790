"""Steady-state responses to a unit square wave (Hirai, Appendix 1 and its Table 1).

The square wave is +1 on ``[0, T)`` and -1 on ``[T, 2T)``; the responses are antiperiodic.
:func:`table1` holds the six closed forms printed in 付第1表 (the OCR's ``T_i`` read as ``T1``);
:func:`periodic_response` computes the same for any strictly proper plant by the exact
periodic solution of its state-space model (matrix exponentials), the independent check.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from .relay import _flow, _x0, as_state_space

__all__ = ["TABLE1_ROWS", "delayed_switch_motor", "periodic_response", "table1",
           "table1_plant"]

TABLE1_ROWS = ("1/(1+T1 s)", "1/s", "1/s^2", "1/(s(1+T1 s))",
               "s/(s^2+2 zeta w0 s+w0^2)", "1/(s^2+2 zeta w0 s+w0^2)")


def table1(row: str, tau: ArrayLike, T: float, T1: float = 1.0, omega0: float = 1.0,
           zeta: float = 0.5) -> np.ndarray:
    """z(tau), 0 <= tau <= T, of 付第1表 row ``row`` (one of :data:`TABLE1_ROWS`).

    Parameters
    ----------
    row : str
        One of :data:`TABLE1_ROWS`.
    tau : array_like
        Time in the half period, ``0 <= tau <= T`` (time unit of the plant).
    T : float
        Half period of the square wave, > 0.
    T1, omega0, zeta : float
        Time constant, natural frequency and damping ratio of the rows that use them.

    Returns
    -------
    ndarray
        ``z(tau)`` (output per unit square-wave amplitude).
    """
    t = np.asarray(tau, dtype=float)
    th = np.tanh(T / (2 * T1))
    a, b = zeta * omega0, omega0 * np.sqrt(1 - zeta**2)
    ea = np.exp(-a * T)
    den = 1 + 2 * ea * np.cos(b * T) + ea**2
    forms: dict[str, Callable[[], np.ndarray]] = {
        TABLE1_ROWS[0]: lambda: 1 - (1 + th) * np.exp(-t / T1),
        TABLE1_ROWS[1]: lambda: t - T / 2,
        TABLE1_ROWS[2]: lambda: t**2 / 2 - t * T / 2,
        TABLE1_ROWS[3]: lambda: t - T / 2 - T1 * (1 - (1 + th) * np.exp(-t / T1)),
        # rows 5, 6: alpha = zeta w0, beta = w0 sqrt(1 - zeta^2) (here a, b)
        TABLE1_ROWS[4]: lambda: (2 / b) * (np.sin(b * t) - np.sin(b * (T - t)) * ea) / den
        * np.exp(-a * t),
        TABLE1_ROWS[5]: lambda: (1 / omega0**2) * (1 - (2 / b) * np.exp(-a * t) / den * (
            (a + ea * a * np.cos(b * T) + ea * b * np.sin(b * T)) * np.sin(b * t)
            + (b + ea * b * np.cos(b * T) - ea * a * np.sin(b * T)) * np.cos(b * t))),
    }
    if row not in forms:
        raise ValueError(f"table1: unknown row {row!r}; allowed: {list(TABLE1_ROWS)}")
    return forms[row]()


def table1_plant(row: str, T1: float = 1.0, omega0: float = 1.0, zeta: float = 0.5
                 ) -> tuple[list[float], list[float]]:
    """``(num, den)`` of the transfer function of a 付第1表 row.

    Parameters
    ----------
    row : str
        One of :data:`TABLE1_ROWS`.
    T1, omega0, zeta : float
        Time constant, natural frequency and damping ratio of the rows that use them.

    Returns
    -------
    (list of float, list of float)
        Numerator and denominator coefficients, highest power first.
    """
    plants = {
        TABLE1_ROWS[0]: ([1.0], [T1, 1.0]),
        TABLE1_ROWS[1]: ([1.0], [1.0, 0.0]),
        TABLE1_ROWS[2]: ([1.0], [1.0, 0.0, 0.0]),
        TABLE1_ROWS[3]: ([1.0], [T1, 1.0, 0.0]),
        TABLE1_ROWS[4]: ([1.0, 0.0], [1.0, 2 * zeta * omega0, omega0**2]),
        TABLE1_ROWS[5]: ([1.0], [1.0, 2 * zeta * omega0, omega0**2]),
    }
    if row not in plants:
        raise ValueError(f"table1_plant: unknown row {row!r}; allowed: {list(TABLE1_ROWS)}")
    return plants[row]


def delayed_switch_motor(s: ArrayLike, T: float, T1: float, L: float
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Steady state of the motor ``1/(s (1 + T1 s))`` driven by the antiperiodic relay
    output that is 0 on ``[0, L)`` and +1 on ``[L, T)`` (a relay whose switching takes
    the dead time ``L``): ``(position, velocity)`` at ``0 <= s <= T``.

    Hirai (3.19)-(3.20) (chapter 3, friction-free part) and (4.13) (chapter 4); ``L = 0``
    is row ``1/(s(1+T1 s))`` of 付第1表.

    Parameters
    ----------
    s : array_like
        Time in the half period, ``0 <= s <= T`` [s].
    T : float
        Half period [s], > ``L``.
    T1 : float
        Motor time constant [s], > 0.
    L : float
        Switching dead time [s], >= 0.

    Returns
    -------
    (ndarray, ndarray)
        Position [s] and velocity (dimensionless) of the unit-gain motor per unit
    relay output (multiply by the gain ``KM`` [rad/s] for rad and rad/s).
    """
    s = np.asarray(s, dtype=float)
    D = 1 + np.exp(-T / T1)
    first = s < L
    pos = np.where(first,
                   -(T - L) / 2 + T1 * (1 - np.exp(-(T - L) / T1)) / D * np.exp(-s / T1),
                   (s - L - (T - L) / 2)
                   - T1 * (1 - (1 + np.exp(-L / T1)) / D * np.exp(-(s - L) / T1)))
    vel = np.where(first, -(1 - np.exp(-(T - L) / T1)) / D * np.exp(-s / T1),
                   1 - (1 + np.exp(-L / T1)) / D * np.exp(-(s - L) / T1))
    return pos, vel


def periodic_response(plant, tau: ArrayLike, T: float) -> np.ndarray:
    """Antiperiodic steady-state output of a strictly proper plant driven by the unit
    square wave, at ``0 <= tau <= T`` (exact, via the periodic state ``x(0)``).

    Parameters
    ----------
    plant
        Any form :func:`~.relay.as_state_space` accepts.
    tau : array_like
        Time in the half period, ``0 <= tau <= T``.
    T : float
        Half period, > 0 (time unit of the plant).

    Returns
    -------
    ndarray
        The output at ``tau``.
    """
    A, B, C = as_state_space(plant)
    x0 = _x0(A, B, 1.0, T)[0]
    Phi, Gam = _flow(A, B, np.atleast_1d(np.asarray(tau, dtype=float)))
    return (Phi @ x0 + Gam) @ C
