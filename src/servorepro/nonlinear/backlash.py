"""Relay servo with a backlash element (Hirai 1962, chapter 4).

Loop: error ``x = r - theta``, relay ``+-M`` (switching at ``x = +-h/2``, optionally with a
switching dead time ``L`` during which the output is zero, Fig 4.10), motor
``K/(s(1 + T1 s))`` with output ``z``, massless backlash of half-width ``b`` (total play 2b)
with output ``theta``. Only the product ``KM`` matters.

The relay output is a known square wave, so the motor's fundamental is a phasor
(:func:`motor_fundamental`, eqs. (4.4), (4.14)) and the backlash's fundamental follows from
its describing function (:func:`backlash_df`, (4.5)). The Tsypkin hodograph
``J(omega)`` (:func:`tsypkin_j`, (4.9), (4.17)) gives the forced fundamental-harmonic
region (:func:`forced_boundary`, :func:`no_output_frequency`) and the describing-function
self-oscillation (:func:`self_oscillation_df`, identical to the intersection of the loci of
(4.22') and (4.26'), :func:`amplitude_locus`, which also takes the relay hysteresis ``h``).
:func:`df_intersections` lists every such intersection and :func:`loeb_stability` applies
the author's stability rule to each (L2068). :func:`self_oscillation_exact` is the exact
periodic solution: backlash ``b`` plus hysteresis ``h`` is exactly a relay with hysteresis
``h + 2b``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .describing import DESCRIBING_FUNCTIONS
from .periodic import fold_antiperiodic
from .squarewave import delayed_switch_motor

__all__ = [
    "LoebVerdict",
    "amplitude_locus",
    "backlash_df",
    "df_intersections",
    "enclosed",
    "forced_boundary",
    "frequency_locus",
    "fundamental_distortion",
    "loeb_stability",
    "motor_fundamental",
    "motor_fundamental_waveform",
    "motor_waveform",
    "no_output_frequency",
    "self_oscillation_df",
    "self_oscillation_exact",
    "self_oscillation_peak",
    "semi_exact_bound",
    "tsypkin_j",
]


def _check(KM: float, T1: float, b: float = 0.0, h: float = 0.0, L: float = 0.0) -> None:
    if not KM > 0 or not T1 > 0:
        raise ValueError(f"need KM > 0 and T1 > 0; got KM={KM}, T1={T1}")
    if b < 0 or h < 0 or L < 0:
        raise ValueError(f"need b >= 0, h >= 0, L >= 0; got b={b}, h={h}, L={L}")


def backlash_df(delta: ArrayLike) -> np.ndarray:
    """Backlash describing function ``N_B = g1 + j g2`` of (4.5).

    Parameters
    ----------
    delta : array_like
        ``b/a``, backlash half-width over input amplitude (dimensionless, >= 0).

    Returns
    -------
    numpy.ndarray
        Complex ``N_B`` (dimensionless); zero for ``delta >= 1`` (the output never moves).
    """
    d = np.clip(np.asarray(delta, dtype=float), 0.0, 1.0)
    return DESCRIBING_FUNCTIONS["backlash"](1.0 / np.maximum(d, 1e-300), b=1.0) * (d < 1.0)


def motor_fundamental(omega: ArrayLike, KM: float, T1: float, L: float = 0.0) -> np.ndarray:
    """Phasor ``a_L e^{j phi_L}`` of the motor's fundamental ``z1`` for the relay square
    wave ((4.4); with dead time (4.14) in the closed form ``-pi/2 - atan(omega T1) -
    omega L/2``, which has no branch jump, correction ``ch4_c5_phiL_closed_form``).

    Parameters
    ----------
    omega : array_like
        Angular frequency of the relay square wave [rad/s] (> 0).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    numpy.ndarray
        Complex phasor [rad], ``z1(t) = Im(phasor e^{j omega t})``.
    """
    _check(KM, T1, L=L)
    w = np.asarray(omega, dtype=float)
    return (4 * KM / np.pi * np.cos(w * L / 2) * np.exp(-0.5j * w * L)
            / (1j * w * (1 + 1j * w * T1)))


def tsypkin_j(omega: ArrayLike, b: float, KM: float, T1: float, L: float = 0.0
              ) -> np.ndarray:
    """Tsypkin hodograph ``J(omega)``: the phasor of the backlash output's fundamental,
    ``J = a_L N_B(b/a_L) e^{j phi_L}`` ((4.9), (4.17)); independent of ``h``.

    Parameters
    ----------
    omega : array_like
        Angular frequency of the relay square wave [rad/s] (> 0).
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    numpy.ndarray
        Complex ``J`` [rad].
    """
    _check(KM, T1, b=b, L=L)
    P = motor_fundamental(omega, KM, T1, L)
    return P * backlash_df(b / np.abs(P))


def forced_boundary(omega: ArrayLike, b: float, h: float, KM: float, T1: float,
                    L: float = 0.0) -> np.ndarray:
    """Least input amplitude ``A_c(omega)`` for the fundamental-harmonic forced oscillation.

    The distance from ``J`` to the half-line ``{Im w = -h/2, Re w < 0}`` ((4.8), (4.11),
    (4.16), (4.18) with ``Re < 0``): the circle ``|F| = A`` about ``J`` must
    reach it. Only meaningful left of :func:`no_output_frequency`.

    Parameters
    ----------
    omega : array_like
        Angular frequency of the relay square wave [rad/s] (> 0).
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    numpy.ndarray
        ``A_c`` [rad], the shape of ``omega``.
    """
    _check(KM, T1, b, h, L)
    J = tsypkin_j(omega, b, KM, T1, L)
    return np.where(J.real < 0, np.abs(J.imag + h / 2), np.abs(J + 0.5j * h))


def no_output_frequency(b: float, KM: float, T1: float, L: float = 0.0) -> float:
    """``omega_dash`` where the motor's fundamental amplitude equals ``b`` (dashed lines of
    Figs 4.6-4.16; no output to the right).

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    float
        ``omega_dash`` [rad/s]: ``pi/L`` for ``b = 0`` with dead time (the fundamental
        vanishes there), ``inf`` for ``b = 0`` without.
    """
    _check(KM, T1, b=b, L=L)
    if L == 0:
        if b == 0:
            return float("inf")
        c = 4 * KM / (np.pi * b)
        return float(np.sqrt((-1 + np.sqrt(1 + 4 * T1**2 * c**2)) / (2 * T1**2)))
    w_max = np.pi / L
    if b == 0:
        return float(w_max)

    def f(w):
        return abs(motor_fundamental(w, KM, T1, L)) - b
    return float(brentq(f, 1e-9 * w_max, w_max * (1 - 1e-12), xtol=1e-12))


def self_oscillation_df(b: float, h: float, KM: float, T1: float, L: float = 0.0,
                        n_scan: int = 4000) -> tuple[float, float]:
    """Describing-function self-oscillation: ``Im J = -h/2`` with ``Re J < 0`` (the
    intersection P of Figs 4.20, 4.21).

    The lowest root in ``(0, omega_dash)`` is returned (scan of ``n_scan`` log-spaced
    points, then ``brentq``).

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).
    n_scan : int
        Scan points.

    Returns
    -------
    omega0 : float
        Angular frequency [rad/s]; nan when there is none (ideal relay, no backlash, no
        dead time).
    a : float
        The motor's fundamental amplitude ``a_L(omega0)`` [rad]; nan likewise.
    """
    w, J, g = _scan_j(b, h, KM, T1, L, n_scan)
    idx = np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0) & (J.real[:-1] < 0))
    if idx.size == 0:
        return float("nan"), float("nan")
    return _df_root(b, h, KM, T1, L, w[idx[0]], w[idx[0] + 1])


def _scan_j(b: float, h: float, KM: float, T1: float, L: float, n_scan: int
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``omega`` log grid on ``(0, omega_dash)``, ``J(omega)`` and ``Im J + h/2`` on it."""
    _check(KM, T1, b, h, L)
    w_hi = no_output_frequency(b, KM, T1, L)
    if not np.isfinite(w_hi):
        w_hi = 1e4 / T1
    w = np.geomspace(1e-3 / T1, w_hi * (1 - 1e-9), n_scan)
    J = tsypkin_j(w, b, KM, T1, L)
    return w, J, J.imag + h / 2


def _df_root(b: float, h: float, KM: float, T1: float, L: float, w_lo: float,
             w_hi: float) -> tuple[float, float]:
    """The root of ``Im J = -h/2`` bracketed by ``[w_lo, w_hi]`` and its ``a = a_L``."""
    w0 = brentq(lambda x: float(tsypkin_j(x, b, KM, T1, L).imag) + h / 2, w_lo, w_hi,
                xtol=1e-13)
    return float(w0), float(abs(motor_fundamental(w0, KM, T1, L)))


def _zL(t: np.ndarray, T: float, KM: float, T1: float, L: float) -> np.ndarray:
    """Motor position on ``0 <= t <= T`` for the dead-time square wave, (4.13) (L = 0: (4.3))."""
    return KM * delayed_switch_motor(t, T, T1, L)[0]


def motor_waveform(t: ArrayLike, omega: float, KM: float, T1: float, L: float = 0.0
                   ) -> np.ndarray:
    """Exact steady-state motor position ``z(t)`` for the relay square wave (output 0 on
    ``[0, L)``, ``+M`` on ``[L, T)``, then antisymmetric, ``T = pi/omega``); (4.3) and (4.13)
    extended by ``z(t + T) = -z(t)``.

    Parameters
    ----------
    t : array_like
        Instants [s], any.
    omega : float
        Angular frequency of the square wave [rad/s] (> 0).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    numpy.ndarray
        ``z(t)`` [rad].
    """
    _check(KM, T1, L=L)
    T = np.pi / omega
    if L >= T:
        raise ValueError(f"dead time L={L} must be shorter than the half period {T}")
    sign, s = fold_antiperiodic(t, T)
    return sign * _zL(s, T, KM, T1, L)


def motor_fundamental_waveform(t: ArrayLike, omega: float, KM: float, T1: float,
                               L: float = 0.0) -> np.ndarray:
    """The fundamental ``z1(t) = a_L sin(omega t + phi_L)`` of (4.4), (4.14).

    Parameters
    ----------
    t : array_like
        Instants [s].
    omega : float
        Relay square-wave angular frequency [rad/s] (> 0).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0).

    Returns
    -------
    numpy.ndarray
        ``z1(t)`` [rad], the shape of ``t``.
    """
    P = motor_fundamental(omega, KM, T1, L)
    return np.abs(P) * np.sin(omega * np.asarray(t, dtype=float) + np.angle(P))


def fundamental_distortion(omega: float, KM: float, T1: float, L: float = 0.0,
                           n: int = 4001) -> float:
    """How far the fundamental (4.4) is from the exact waveform (4.3):
    ``max |z - z1| / max |z|`` over one period (L1736, "small omega").

    Parameters
    ----------
    omega : float
        Relay square-wave angular frequency [rad/s] (> 0).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0, shorter than the half period).
    n : int
        Samples over the period, both ends included (>= 2).

    Returns
    -------
    float
        The relative distortion (dimensionless).
    """
    if not omega > 0 or n < 2:
        raise ValueError(f"fundamental_distortion: need omega > 0 and n >= 2; got "
                         f"omega={omega}, n={n}")
    t = np.linspace(0, 2 * np.pi / omega, n)
    z = motor_waveform(t, omega, KM, T1, L)
    return float(np.max(np.abs(z - motor_fundamental_waveform(t, omega, KM, T1, L)))
                 / np.max(np.abs(z)))


def semi_exact_bound(omega: ArrayLike, b: float, h: float, KM: float, T1: float,
                     L: float = 0.0) -> np.ndarray:
    """Necessary input amplitude ``|z(T) - b - h/2|`` of the exact forced-oscillation
    conditions (a cross-check, not the author's method).

    Parameters
    ----------
    omega : array_like
        Angular frequency of the relay square wave [rad/s] (> 0).
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    numpy.ndarray
        The bound [rad], the shape of ``omega``.
    """
    _check(KM, T1, b, h, L)
    w = np.asarray(omega, dtype=float)
    T = np.pi / w
    return np.abs(_zL(T, T, KM, T1, L) - b - h / 2)


def self_oscillation_exact(b: float, h: float, KM: float, T1: float, L: float = 0.0
                           ) -> float:
    """Exact self-oscillation frequency: ``z_L(T) = b + h/2`` with ``omega0 = pi/T``.

    At the switching instant the backlash is engaged (``theta = z - b``), so the loop is
    exactly a backlash-free relay servo with hysteresis ``h + 2b``.

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    float
        ``omega0`` [rad/s]; ``inf`` for ``b = h = L = 0`` (infinitely fast chattering).

    Raises
    ------
    RuntimeError
        When no root is bracketed, naming the parameters.
    """
    _check(KM, T1, b, h, L)
    level = b + h / 2

    def g(T):
        return float(_zL(np.asarray(T), T, KM, T1, L)) - level
    if level == 0 and L == 0:
        return float("inf")
    # g(L) <= 0 and g grows like KM T/2; the root wanted is the first sign change beyond
    # the trivial T = L (g < 0 just above L when dead time is present).
    T_grid = L + np.geomspace(1e-6 * T1, 1e3 * T1 + 2 * level / KM, 4000)
    vals = _zL(T_grid, T_grid, KM, T1, L) - level
    idx = np.flatnonzero((vals[:-1] < 0) & (vals[1:] >= 0))
    if idx.size == 0:
        raise RuntimeError(f"self_oscillation_exact: no root for b={b}, h={h}, L={L}, "
                           f"KM={KM}, T1={T1}")
    T = brentq(g, T_grid[idx[0]], T_grid[idx[0] + 1], xtol=1e-14)
    return float(np.pi / T)


def self_oscillation_peak(b: float, h: float, KM: float, T1: float, L: float = 0.0
                          ) -> float:
    """Peak ``max |z|`` of the motor position in the exact self-oscillation.

    On the half period ``[0, T]`` of (4.13) the velocity is negative up to
    ``t* = L + T1 ln((1 + e^{-L/T1}) / (1 + e^{-T/T1}))`` and positive after, so the peak
    is ``-z_L(t*)`` with ``T = pi / omega0`` of :func:`self_oscillation_exact`.

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).

    Returns
    -------
    float
        The peak [rad]; 0 when ``omega0`` is infinite.
    """
    w0 = self_oscillation_exact(b, h, KM, T1, L)
    if not np.isfinite(w0):
        return 0.0
    T = np.pi / w0
    t_star = L + T1 * np.log((1 + np.exp(-L / T1)) / (1 + np.exp(-T / T1)))
    return float(-_zL(np.asarray(t_star), T, KM, T1, L))


def frequency_locus(omega: ArrayLike, T1: float) -> np.ndarray:
    """``G(j omega) = 1/(j omega (1 + j omega T1))`` (Figs 4.20, 4.21).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s] (> 0).
    T1 : float
        Motor time constant [s].

    Returns
    -------
    numpy.ndarray
        Complex ``G`` [s], the gain K taken out.
    """
    w = np.asarray(omega, dtype=float)
    return 1.0 / (1j * w * (1 + 1j * w * T1))


def amplitude_locus(a: ArrayLike, b: float, KM: float, L: float = 0.0,
                    omega_p: float = 0.0, h: float = 0.0) -> np.ndarray:
    """Amplitude locus ``-1/(K N0L(a, omega_p))`` of (4.22') / (4.26') (K dropped from
    (4.24), correction ``ch4_c9_MK_to_M``), with relay hysteresis ``h`` (switching at ``+-h/2``):

    ``pi a / (4KM cos(omega_p L/2)) e^{j(pi - psi(b/a) + omega_p L/2 + alpha)}``,
    ``alpha = asin(h / (2 a rho(b/a)))``: the relay's input is the backlash fundamental of
    amplitude ``a rho`` and its DF lags by ``alpha``. ``h = 0`` is the author's (4.22'),
    (4.26').

    Parameters
    ----------
    a : array_like
        Motor fundamental amplitude [rad] (> 0).
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).
    omega_p : float
        Frequency of the dead-time phase lag [rad/s].
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).

    Returns
    -------
    numpy.ndarray
        Complex locus points [s] (same scale as :func:`frequency_locus`); nan where
        ``a rho < h/2`` (the relay never switches).
    """
    if not KM > 0 or b < 0 or L < 0 or h < 0:
        raise ValueError(f"need KM > 0, b >= 0, L >= 0, h >= 0; got KM={KM}, b={b}, L={L}, "
                         f"h={h}")
    a = np.asarray(a, dtype=float)
    nb = backlash_df(b / a)
    psi = np.angle(nb)
    if h > 0:
        x = a * np.abs(nb)  # relay input amplitude
        ratio = np.divide(h / 2, x, out=np.full_like(x, np.inf), where=x > 0)
        alpha = np.where(ratio <= 1, np.arcsin(np.minimum(ratio, 1.0)), np.nan)
    else:
        alpha = 0.0
    return (np.pi * a / (4 * KM * np.cos(omega_p * L / 2))
            * np.exp(1j * (np.pi - psi + omega_p * L / 2 + alpha)))


def df_intersections(b: float, h: float, KM: float, T1: float, L: float = 0.0,
                     n_scan: int = 4000) -> list[tuple[float, float]]:
    """Every describing-function self-oscillation: the roots of ``Im J = -h/2`` with
    ``Re J < 0`` in ``(0, omega_dash)`` (both crossing directions; :func:`self_oscillation_df`
    returns the lowest upward one).

    Each is an intersection of ``G(j omega)`` with the ``omega_p = omega`` amplitude locus
    (:func:`amplitude_locus`). Scan of ``n_scan`` log-spaced points, then
    ``brentq``.

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).
    n_scan : int
        Scan points.

    Returns
    -------
    list of (float, float)
        ``(omega [rad/s], a [rad])`` per intersection, ``a = a_L(omega)``.
    """
    w, J, g = _scan_j(b, h, KM, T1, L, n_scan)
    idx = np.flatnonzero((np.sign(g[:-1]) != np.sign(g[1:])) & (J.real[:-1] < 0)
                         & (J.real[1:] < 0))
    return [_df_root(b, h, KM, T1, L, w[k], w[k + 1]) for k in idx]


@dataclass(frozen=True)
class LoebVerdict:
    """Loeb's rule at one intersection P: ``n_probe`` amplitudes below and above ``a_P``."""

    omega: float
    a: float
    below_enclosed: int   # probes a < a_P enclosed by G(j omega) (amplitude grows)
    above_free: int       # probes a > a_P not enclosed (amplitude decays)
    n_probe: int

    @property
    def stable(self) -> bool:
        """Stable limit cycle: the locus leaves the enclosed region as ``a`` grows.

        Returns
        -------
        bool
            True when every probe below ``a_P`` is enclosed and every probe above is not.
        """
        return self.below_enclosed == self.n_probe and self.above_free == self.n_probe


def loeb_stability(b: float, h: float, KM: float, T1: float, L: float = 0.0,
                   probe: float = 0.1, n_probe: int = 5) -> list[LoebVerdict]:
    """The author's stability rule (L2068-2070, Loeb) at every DF intersection.

    At each :func:`df_intersections` point ``(omega_P, a_P)`` the ``omega_p = omega_P``
    amplitude locus is probed at ``a_P (1 -+ probe k/n_probe)``, ``k = 1..n_probe``:
    enclosed by the Nyquist contour of ``G`` (:func:`enclosed`) means a growing
    amplitude. A probe on an undefined part of the locus (``a rho < h/2``) or outside the
    sampled contour counts as failing.

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0; total play 2b).
    h : float
        Relay hysteresis width [rad] (>= 0; switching at ``x = +-h/2``).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0; output zero during it, Fig 4.10).
    probe : float
        Largest relative probe offset (0 < probe < 1).
    n_probe : int
        Probes on each side (>= 1).

    Returns
    -------
    list of LoebVerdict
        One per intersection; empty: no self-oscillation.
    """
    if not 0 < probe < 1 or n_probe < 1:
        raise ValueError(f"loeb_stability: need 0 < probe < 1, n_probe >= 1; got "
                         f"probe={probe}, n_probe={n_probe}")
    G = frequency_locus(np.geomspace(1e-4 / T1, 1e4 / T1, 40000), T1)
    k = np.arange(1, n_probe + 1) * probe / n_probe
    out = []
    for w0, a0 in df_intersections(b, h, KM, T1, L):
        below = enclosed(amplitude_locus(a0 * (1 - k), b, KM, L, w0, h), G)
        above = enclosed(amplitude_locus(a0 * (1 + k), b, KM, L, w0, h), G)
        out.append(LoebVerdict(w0, a0, int(np.sum(below == 1)), int(np.sum(above == 0)),
                               n_probe))
    return out


def enclosed(points: ArrayLike, locus: ArrayLike) -> np.ndarray:
    """Loeb's test of Figs 4.20, 4.21, 5.7: is a point of an amplitude locus enclosed by a
    third-quadrant frequency locus (Nyquist contour closed to the right)?

    The locus is a dense sample whose real part is monotone; a point is enclosed when it
    lies below the locus at the same real part.

    Parameters
    ----------
    points : array_like
        Complex points of an amplitude locus (the unit of ``locus``).
    locus : array_like
        Complex dense sample of the frequency locus, strictly monotone real part after
        sorting (non-finite points dropped).

    Returns
    -------
    numpy.ndarray
        1.0 enclosed, 0.0 not, nan outside the sampled real range.
    """
    pts = np.asarray(points, dtype=complex)
    loc = np.asarray(locus, dtype=complex)
    loc = loc[np.isfinite(loc)]
    order = np.argsort(loc.real)
    re, im = loc.real[order], loc.imag[order]
    if np.any(np.diff(re) <= 0):
        raise ValueError("enclosed: the locus's real part must be strictly monotone")
    im_at = np.interp(pts.real, re, im, left=np.nan, right=np.nan)
    return np.where(np.isnan(im_at), np.nan, pts.imag < im_at)
