"""Numerical Fourier analysis of periodic signals: the fundamental's complex amplitude by the
trapezoidal rule over whole periods (exact for trigonometric polynomials of low order,
spectrally accurate for smooth periodic signals, second order at kinks).

Two phasor conventions are used in the chapters: the *cosine* amplitude ``c`` with
``y(t) ~ Re(c e^{j omega (t - t0)})`` (:func:`fundamental_coefficient`) and the *sine*
phasor ``P`` with ``y(t) ~ Im(P e^{j omega t})`` (:func:`sine_phasor`, the convention of
:func:`servorepro.nonlinear.backlash.motor_fundamental`); ``P = j c``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["fundamental_coefficient", "period_grid", "sine_phasor"]


def period_grid(t0: float, span: float, n: int) -> np.ndarray:
    """``n`` evenly spaced instants on ``[t0, t0 + span)`` (the end excluded).

    Parameters
    ----------
    t0 : float
        First instant [s].
    span : float
        Length of the window [s], a whole number of periods for Fourier analysis (> 0).
    n : int
        Number of instants (>= 2).

    Returns
    -------
    numpy.ndarray
        The instants [s], shape ``(n,)``.
    """
    if not span > 0 or n < 2:
        raise ValueError(f"period_grid: need span > 0 and n >= 2; got span={span}, n={n}")
    return t0 + np.linspace(0, span, n, endpoint=False)


def fundamental_coefficient(y: ArrayLike, t: ArrayLike, omega: float, t0: float = 0.0
                            ) -> complex:
    """Cosine amplitude ``c`` of the component at ``omega`` of samples on a
    :func:`period_grid` over whole periods: ``y(t) ~ Re(c e^{j omega (t - t0)})``.

    Parameters
    ----------
    y : array_like
        Signal samples (any unit), same shape as ``t``.
    t : array_like
        Sample instants [s], evenly spaced over a whole number of periods, end excluded.
    omega : float
        Angular frequency of the component [rad/s] (> 0).
    t0 : float
        Phase origin [s].

    Returns
    -------
    complex
        ``2 mean(y e^{-j omega (t - t0)})``, in the unit of ``y``.
    """
    if not omega > 0:
        raise ValueError(f"fundamental_coefficient: need omega > 0; got {omega}")
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    if y.shape != t.shape:
        raise ValueError(f"fundamental_coefficient: y {y.shape} and t {t.shape} differ")
    return complex(2 * np.mean(y * np.exp(-1j * omega * (t - t0))))


def sine_phasor(signal: Callable[[np.ndarray], np.ndarray], omega: float,
                n_periods: int = 1, n: int = 20000) -> complex:
    """Sine phasor ``P`` of the fundamental of a periodic ``signal``:
    ``signal(t) ~ Im(P e^{j omega t})``, from ``n`` samples over ``n_periods`` periods
    starting at ``t = 0``.

    Parameters
    ----------
    signal : callable
        ``t [s] -> y`` on an array of instants.
    omega : float
        Fundamental angular frequency [rad/s] (> 0).
    n_periods : int
        Whole periods analysed (>= 1).
    n : int
        Number of samples over the window (>= 2).

    Returns
    -------
    complex
        ``P = j c`` with ``c`` of :func:`fundamental_coefficient`, in the unit of ``y``.
    """
    if not omega > 0 or n_periods < 1:
        raise ValueError(f"sine_phasor: need omega > 0 and n_periods >= 1; got omega={omega}, "
                         f"n_periods={n_periods}")
    t = period_grid(0.0, n_periods * 2 * np.pi / omega, n)
    return complex(fundamental_coefficient(signal(t), t, omega) * 1j)
