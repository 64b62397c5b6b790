"""Steady-state forced response of servos with Coulomb friction (Hirai ch. 1).

Second-order servo, normalised (eq. 1.4 with the position term ``theta`` that the print
omits; dots = d/dtau, tau = omega0 t):
``theta'' + 2 zeta theta' + theta + (F/K) sgn theta' = A sin(omega tau + xi)``.
Third-order servo (sec. 6, in state-space form, correction ``c10_eq1_21_friction_term``):
``theta'' + 2 zeta1 theta' = u - (F/K2) sgn theta'``, ``u' = 2 zeta2 (r - theta - u)``.

All results are for the non-sticking periodic steady state: velocity antiperiodic with
half-period ``T = pi/omega``, one sign change per half-period, upward zero crossing at
tau = 0 (where the input phase is ``xi``). ``f`` denotes the friction ratio ``F/(KA)``
(``F/(K2 A)`` for the third order). Everything is vectorised over ``omega`` (and ``tau``)
and uses beta-free forms, so ``zeta >= 1`` works.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .periodic import fold_antiperiodic

__all__ = [
    "SecondOrderResponse",
    "ThirdOrderFactors",
    "limit_solution_valid",
    "max_velocity",
    "phase",
    "phase_printed_c8",
    "sticking_limit",
    "sticking_limit_phase",
    "sticking_limit_printed_c7",
    "sticking_onset",
    "third_order_factors",
    "third_order_max_velocity",
    "third_order_phase",
    "third_order_sticking_limit",
    "third_order_velocity",
    "velocity_waveform",
]


def _check_zeta(zeta: float, name: str = "zeta") -> float:
    if not zeta > 0:
        raise ValueError(f"{name} must be > 0 (damped servo), got {zeta}")
    return float(zeta)


def _sc(zeta: float, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``S(u) = e^{zeta u} * (impulse response of 1/(s^2+2 zeta s+1))`` and ``C(u)``:
    sin(beta u)/beta, cos(beta u) for zeta < 1; u, 1 at zeta = 1; sinh/cosh above."""
    u = np.asarray(u, dtype=float)
    if zeta < 1.0:
        beta = np.sqrt(1.0 - zeta**2)
        return np.sin(beta * u) / beta, np.cos(beta * u)
    if zeta == 1.0:
        return u.copy(), np.ones_like(u)
    beta = np.sqrt(zeta**2 - 1.0)
    return np.sinh(beta * u) / beta, np.cosh(beta * u)


def _linear(omega: np.ndarray, zeta: float) -> tuple[np.ndarray, np.ndarray]:
    """Gain B1 and phase psi of s/(s^2 + 2 zeta s + 1) at omega (eq. 1.5 with the
    four-quadrant arctangent, so that psi lies in (pi/2, pi) for omega > 1)."""
    b1 = omega / np.sqrt((1 - omega**2) ** 2 + 4 * zeta**2 * omega**2)
    psi = np.pi / 2 - np.arctan2(2 * zeta * omega, 1 - omega**2)
    return b1, psi


def _limit_parts(omega: np.ndarray, zeta: float):
    T = np.pi / omega
    E = np.exp(-zeta * T)
    S, C = _sc(zeta, T)
    R2 = 1 + 2 * E * C + E**2
    b1, psi = _linear(omega, zeta)
    num_sin = E * S                                  # -> sin(xi+psi) side
    num_cos = (1 + E * C + zeta * E * S) / omega     # -> cos(xi+psi) side
    return T, E, R2, b1, psi, num_sin, num_cos


def sticking_limit(omega: ArrayLike, zeta: float) -> np.ndarray:
    """Largest friction ratio ``F/(KA)`` without output sticking (eqs. 1.17, 1.18 corr.).

    Closed form of (1.17) with (1.18) corrected (the factor zeta on ``E sin(beta T)``, which
    the print omits):
    ``f_lim = (R^2/2) B1 / sqrt(E^2 S(T)^2 + (1 + E C(T) + zeta E S(T))^2 / omega^2)``.

    Parameters
    ----------
    omega : array_like
        Normalised input frequency ``omega_a/omega_0`` (> 0).
    zeta : float
        Damping ratio (> 0).

    Returns
    -------
    ndarray
        ``F/(KA)`` at the limit (dimensionless).
    """
    zeta = _check_zeta(zeta)
    w = np.asarray(omega, dtype=float)
    _, _, R2, b1, _, ns, nc = _limit_parts(w, zeta)
    return 0.5 * R2 * b1 / np.hypot(ns, nc)


def sticking_limit_printed_c7(omega: ArrayLike, zeta: float) -> np.ndarray:
    """The sticking limit with (1.18) *as printed* (``E sin(beta T)`` without the factor
    zeta), for drawing beside the corrected curve; ``zeta < 1`` only.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.

    Returns
    -------
    ndarray
        ``F/(KA)`` (dimensionless).
    """
    zeta = _check_zeta(zeta)
    if zeta >= 1:
        raise ValueError(f"sticking_limit_printed_c7: needs zeta < 1, got {zeta}")
    w = np.asarray(omega, dtype=float)
    T = np.pi / w
    beta = np.sqrt(1 - zeta**2)
    E = np.exp(-zeta * T)
    R = np.sqrt(1 + 2 * E * np.cos(beta * T) + E**2)
    sin_p1 = E * np.sin(beta * T) / R
    cos_p12 = (beta * (1 + E * np.cos(beta * T)) + E * np.sin(beta * T)) / R
    b1, _ = _linear(w, zeta)
    # (1.17) with B2 = f (2/beta)/R solved for f
    return b1 * beta * R / (2 * np.sqrt(sin_p1**2 + cos_p12**2 / w**2))


def sticking_limit_phase(omega: ArrayLike, zeta: float) -> np.ndarray:
    """Input phase ``xi`` (rad) at the sticking limit (dashed locus of Fig 1.9).

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.

    Returns
    -------
    ndarray
        ``xi`` [rad].
    """
    zeta = _check_zeta(zeta)
    w = np.asarray(omega, dtype=float)
    _, _, _, _, psi, ns, nc = _limit_parts(w, zeta)
    return -psi + np.arctan2(-ns, nc)


def phase(omega: ArrayLike, zeta: float, f: float) -> np.ndarray:
    """Input phase ``xi`` (rad) at the velocity's upward zero crossing (eq. 1.10/1.20 corr.).

    ``xi = -psi + arcsin(-f 2 E S(T) / (B1 R^2))`` (principal branch); ``nan`` where the
    output sticks (``f > sticking_limit``). ``f = 0`` gives the linear phase ``-psi``.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.
    f : float
        Friction ratio ``F/(KA)`` (dimensionless), >= 0.

    Returns
    -------
    ndarray
        ``xi`` [rad], nan where the output sticks.
    """
    zeta = _check_zeta(zeta)
    if f < 0:
        raise ValueError(f"friction ratio f = F/KA must be >= 0, got {f}")
    w = np.asarray(omega, dtype=float)
    T, E, R2, b1, psi, ns, _ = _limit_parts(w, zeta)
    xi = -psi + np.arcsin(np.clip(-f * 2 * ns / (b1 * R2), -1, 1))
    return np.where(f <= sticking_limit(w, zeta), xi, np.nan)


def phase_printed_c8(omega: ArrayLike, zeta: float, f: float) -> np.ndarray:
    """xi (rad) from (1.20) *as printed*, with ``B1`` instead of ``1/B1`` in the arcsin,
    for drawing beside the corrected curve; ``zeta < 1``; nan where the arcsin argument
    leaves [-1, 1] or the output sticks.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.
    f : float
        Friction ratio ``F/(KA)`` (dimensionless), >= 0.

    Returns
    -------
    ndarray
        ``xi`` [rad].
    """
    zeta = _check_zeta(zeta)
    if zeta >= 1:
        raise ValueError(f"phase_printed_c8: needs zeta < 1, got {zeta}")
    w = np.asarray(omega, dtype=float)
    T = np.pi / w
    beta = np.sqrt(1 - zeta**2)
    E = np.exp(-zeta * T)
    b1, _ = _linear(w, zeta)
    arg = f * (2 / beta) * b1 * E * np.sin(beta * T) / (1 + 2 * E * np.cos(beta * T) + E**2)
    with np.errstate(invalid="ignore"):
        xi = np.arctan2(2 * zeta * w, 1 - w**2) - np.pi / 2 - np.arcsin(arg)
    return np.where(f <= sticking_limit(w, zeta), xi, np.nan)


@dataclass(frozen=True)
class SecondOrderResponse:
    """Closed-form steady state at one (omega, zeta, f); ``A = 1``."""

    omega: float
    zeta: float
    f: float
    xi: float

    @property
    def half_period(self) -> float:
        """Half period of the input, ``pi/omega``.

        Returns
        -------
        float
            Half period in the normalised time ``tau = omega0 t``.
        """
        return np.pi / self.omega

    def _z(self, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Friction-induced velocity z and its derivative on 0 <= tau <= T (eq. 1.8)."""
        T, zeta = self.half_period, self.zeta
        E = np.exp(-zeta * T)
        S, C = _sc(zeta, tau)
        Sm, Cm = _sc(zeta, T - tau)
        ST, CT = _sc(zeta, np.asarray(T))
        k = self.f * 2 * np.exp(-zeta * tau) / (1 + 2 * E * CT + E**2)
        return k * (S - E * Sm), k * (C - zeta * S + E * (Cm + zeta * Sm))

    def velocity(self, tau: ArrayLike) -> np.ndarray:
        """``theta_dot/A`` at any tau (antiperiodic extension of eq. 1.9).

        Parameters
        ----------
        tau : array_like
            Normalised time ``tau = omega0 t`` (any real value).

        Returns
        -------
        ndarray
            ``theta_dot/A`` (per normalised time).
        """
        return self._both(tau)[0]

    def acceleration(self, tau: ArrayLike) -> np.ndarray:
        """``theta_ddot/A`` (eq. 1.11 with the decay ``exp(-zeta tau)``, where the print has
        ``exp(-zeta T)``).

        Parameters
        ----------
        tau : array_like
            Normalised time ``tau = omega0 t`` (any real value).

        Returns
        -------
        ndarray
            ``theta_ddot/A`` (per normalised time squared).
        """
        return self._both(tau)[1]

    def _both(self, tau: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        sign, t = fold_antiperiodic(tau, self.half_period)
        b1, psi = _linear(np.asarray(self.omega), self.zeta)
        z, zd = self._z(t)
        ph = self.omega * t + self.xi + psi
        return (sign * (b1 * np.sin(ph) - z),
                sign * (b1 * self.omega * np.cos(ph) - zd))

    def input(self, tau: ArrayLike) -> np.ndarray:
        """``r/A = sin(omega tau + xi)``.

        Parameters
        ----------
        tau : array_like
            Normalised time ``tau = omega0 t`` (any real value).

        Returns
        -------
        ndarray
            ``r/A`` (dimensionless).
        """
        return np.sin(self.omega * np.asarray(tau, dtype=float) + self.xi)


def limit_solution_valid(omega: ArrayLike, zeta: float, n_points: int = 400,
                         tol: float = 1e-12) -> bool:
    """Whether the non-sticking solution on the sticking limit is consistent (the paper
    does not check it): its velocity stays positive (above ``-tol``) inside the half period
    at every ``omega``.

    Parameters
    ----------
    omega : array_like
        Input frequencies over the natural frequency, ``omega_a/omega0`` (dimensionless).
    zeta : float
        Damping ratio (dimensionless).
    n_points : int
        Interior sample points of the half period ``(0, pi/omega)``.
    tol : float
        Allowed undershoot of the normalised velocity ``theta_dot/A``.

    Returns
    -------
    bool
        True when the velocity is positive at every sample of every ``omega``.
    """
    for x in np.atleast_1d(np.asarray(omega, dtype=float)):
        r = SecondOrderResponse(float(x), float(zeta), float(sticking_limit(x, zeta)),
                                float(sticking_limit_phase(x, zeta)))
        tt = np.linspace(0, r.half_period, n_points + 2)[1:-1]
        if not np.all(r.velocity(tt) > -tol):
            return False
    return True


def velocity_waveform(omega: float, zeta: float, f: float) -> SecondOrderResponse:
    """The closed-form steady state (eqs. 1.8-1.10) at one operating point.

    Parameters
    ----------
    omega : float
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.
    f : float
        Friction ratio ``F/(KA)`` (dimensionless), >= 0.

    Returns
    -------
    SecondOrderResponse
        The steady state, phase ``xi`` [rad] included.

    Raises
    ------
    ValueError
        If the output sticks (``f`` above :func:`sticking_limit`): no non-sticking
        periodic solution exists.
    """
    xi = float(phase(omega, zeta, f))
    if np.isnan(xi):
        raise ValueError(f"velocity_waveform: the output sticks at omega={omega}, "
                         f"zeta={zeta}, F/KA={f} (limit {float(sticking_limit(omega, zeta)):.6g})")
    return SecondOrderResponse(float(omega), float(zeta), float(f), xi)


def max_velocity(omega: ArrayLike, zeta: float, f: float, n_grid: int = 801) -> np.ndarray:
    """``|theta_dot_max/A|`` (Fig 1.8): global max of eq. (1.9) over the half-period,
    refined on (1.19) (``theta_ddot = 0``); ``nan`` where the output sticks.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta : float
        Damping ratio (dimensionless), > 0.
    f : float
        Friction ratio ``F/(KA)`` (dimensionless), >= 0.
    n_grid : int
        Samples of the half period before the refinement.

    Returns
    -------
    ndarray
        ``|theta_dot_max/A|`` (per normalised time).
    """
    out = []
    for w in np.atleast_1d(np.asarray(omega, dtype=float)):
        xi = float(phase(w, zeta, f))
        if np.isnan(xi):
            out.append(np.nan)
            continue
        resp = SecondOrderResponse(float(w), zeta, f, xi)
        T = resp.half_period
        tau = np.linspace(0, T, n_grid)
        v = resp.velocity(tau)
        k = int(np.argmax(v))
        best = v[k]
        lo, hi = tau[max(k - 1, 0)], tau[min(k + 1, n_grid - 1)]
        acc = resp.acceleration
        if 0 < k < n_grid - 1 and acc(lo) * acc(hi) < 0:
            t_star = brentq(lambda s, a=acc: float(a(s)), lo, hi, xtol=1e-14)
            best = max(best, float(resp.velocity(t_star)))
        out.append(best)
    arr = np.array(out)
    return arr if np.ndim(omega) else arr[0]


def sticking_onset(f: float, zeta: float, omega_min: float = 1e-3, omega_max: float = 1e4,
                   n_grid: int = 4000) -> float:
    """Lowest omega above which ``sticking_limit(omega) >= f`` starts (Fig 1.9 circles):
    the first upward crossing on a log grid, refined with ``brentq``; ``nan`` if none.

    Parameters
    ----------
    f : float
        Friction ratio ``F/(KA)`` (dimensionless), >= 0.
    zeta : float
        Damping ratio (dimensionless), > 0.
    omega_min, omega_max : float
        Normalised frequency range of the search.
    n_grid : int
        Points of the log grid.

    Returns
    -------
    float
        The normalised onset frequency ``omega_a/omega0``, nan if none.
    """
    w = np.geomspace(omega_min, omega_max, n_grid)
    d = sticking_limit(w, zeta) - f
    idx = np.nonzero((d[:-1] < 0) & (d[1:] >= 0))[0]
    if idx.size == 0:
        return float("nan")
    k = idx[0]
    return float(brentq(lambda x: float(sticking_limit(x, zeta)) - f, w[k], w[k + 1],
                        xtol=1e-13))


# --------------------------------------------------------------------------- third order
@dataclass(frozen=True)
class ThirdOrderFactors:
    """Factorisation ``s^3 + 2(z1+z2)s^2 + 4 z1 z2 s + 2 z2 = (s+a)(s^2+bs+c)`` and the
    partial-fraction constants of (1.24) (``h1 = h/c``, where the print has
    ``h/sqrt(c)``)."""

    zeta1: float
    zeta2: float
    a: float
    b: float
    c: float
    d: float
    g: float
    h: float

    @property
    def gamma(self) -> float:
        """Imaginary part of the complex root pair, ``sqrt(c - (b/2)^2)``.

        Returns
        -------
        float
            ``gamma`` (normalised frequency, dimensionless).
        """
        return float(np.sqrt(self.c - (self.b / 2) ** 2))

    h1_rule: str = "corrected"

    @property
    def h1(self) -> float:
        """``h' = h/c`` (correction ``c11_h_prime``); ``h/sqrt(c)`` with
        ``h1_rule="printed"``.

        Returns
        -------
        float
            ``h'`` (dimensionless).
        """
        return self.h / (self.c if self.h1_rule == "corrected" else np.sqrt(self.c))


def third_order_factors(zeta1: float, zeta2: float, h1_rule: str = "corrected"
                        ) -> ThirdOrderFactors:
    """Factor the characteristic cubic of (1.23) (real root ``-a`` and a complex pair).

    Parameters
    ----------
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    h1_rule : str
        ``"corrected"`` (``h' = h/c``) or ``"printed"`` (``h' = h/sqrt(c)``).

    Returns
    -------
    ThirdOrderFactors
        The real root and the quadratic factor (dimensionless).

    Raises
    ------
    ValueError
        If the quadratic factor has real roots (no oscillatory pair; not covered by the
        paper's formulas).
    """
    z1, z2 = _check_zeta(zeta1, "zeta1"), _check_zeta(zeta2, "zeta2")
    if h1_rule not in ("corrected", "printed"):
        raise ValueError(f"h1_rule must be 'corrected' or 'printed', got {h1_rule!r}")
    roots = np.roots([1.0, 2 * (z1 + z2), 4 * z1 * z2, 2 * z2])
    if np.all(np.abs(roots.imag) < 1e-12):
        raise ValueError(f"third_order_factors: the cubic for zeta1={z1}, zeta2={z2} has "
                         f"only real roots {np.sort(roots.real)}; (1.25) needs a complex pair")
    real = roots[np.argmin(np.abs(roots.imag))].real
    pair = roots[np.argmax(roots.imag)]
    a, b, c = -real, -2 * pair.real, abs(pair) ** 2
    d = (2 * z2 - a) / (b - c / a - a)
    g = (2 * z2 - b + c / a) / (b - c / a - a)
    return ThirdOrderFactors(z1, z2, a, b, c, d, g, c * d / a, h1_rule)


def _third_parts(omega: np.ndarray, fac: ThirdOrderFactors):
    a, b, c, d, g, h1, gam = fac.a, fac.b, fac.c, fac.d, fac.g, fac.h1, fac.gamma
    T = np.pi / omega
    eb = np.exp(-b * T / 2)
    D = 1 + eb * np.cos(gam * T)
    E = -eb * np.sin(gam * T)
    N = (2 / gam) / (1 + 2 * eb * np.cos(gam * T) + eb**2)
    th = 1 + np.tanh(a * T / 2)
    P = -h1 * gam * D + (g - b * h1 / 2) * E
    Q = (g - b * h1 / 2) * D + h1 * gam * E
    U = (d / a - h1) - (d / a) * th - N * P
    V = d * th + N * (b / 2 * P - gam * Q)
    Mg = 2 * fac.zeta2 * omega / (np.sqrt(a**2 + omega**2)
                                  * np.sqrt((c - omega**2) ** 2 + b**2 * omega**2))
    phi = np.pi / 2 - (np.arctan2(omega, a) + np.arctan2(b * omega, c - omega**2))
    return T, D, E, N, th, U, V, Mg, phi


def third_order_sticking_limit(omega: ArrayLike, zeta1: float, zeta2: float,
                               h1_rule: str = "corrected") -> np.ndarray:
    """Largest ``F/(K2 A)`` without sticking, third-order servo (eqs. 1.28-1.29 with
    ``h' = h/c`` and with P, Q re-derived from (1.27), whose print confuses g and gamma):
    ``M / sqrt(U^2 + V^2/omega^2)``. ``h1_rule="printed"`` uses the printed
    ``h' = h/sqrt(c)`` (to show the effect of that correction).

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    h1_rule : str
        ``"corrected"`` or ``"printed"``.

    Returns
    -------
    ndarray
        ``F/(K2 A)`` at the limit (dimensionless).
    """
    fac = third_order_factors(zeta1, zeta2, h1_rule)
    w = np.asarray(omega, dtype=float)
    *_, U, V, Mg, _ = _third_parts(w, fac)
    return Mg / np.hypot(U, V / w)


def third_order_phase(omega: ArrayLike, zeta1: float, zeta2: float, f: float) -> np.ndarray:
    """``xi = -phi + arcsin(f U / M)`` (rad); ``nan`` where the output sticks.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    f : float
        Friction ratio ``F/(K2 A)`` (dimensionless), >= 0.

    Returns
    -------
    ndarray
        ``xi`` [rad].
    """
    fac = third_order_factors(zeta1, zeta2)
    w = np.asarray(omega, dtype=float)
    *_, U, V, Mg, phi = _third_parts(w, fac)
    lim = Mg / np.hypot(U, V / w)
    xi = -phi + np.arcsin(np.clip(f * U / Mg, -1, 1))
    return np.where(f <= lim, xi, np.nan)


def third_order_max_velocity(omega: ArrayLike, zeta1: float, zeta2: float, f: float,
                             n_grid: int = 801) -> np.ndarray:
    """``|theta_dot_max/A|`` of the third-order servo (grid maximum of (1.27) refined by a
    bounded scalar search); ``nan`` where the output sticks.

    Parameters
    ----------
    omega : array_like
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    f : float
        Friction ratio ``F/(K2 A)`` (dimensionless), >= 0.
    n_grid : int
        Samples of the half period before the refinement.

    Returns
    -------
    ndarray
        ``|theta_dot_max/A|`` (per normalised time).
    """
    from scipy.optimize import minimize_scalar

    out = []
    for w in np.atleast_1d(np.asarray(omega, dtype=float)):
        if np.isnan(third_order_phase(w, zeta1, zeta2, f)):
            out.append(np.nan)
            continue
        T = np.pi / w
        tau = np.linspace(0, T, n_grid)
        v = third_order_velocity(tau, w, zeta1, zeta2, f)
        k = int(np.argmax(v))
        lo, hi = tau[max(k - 1, 0)], tau[min(k + 1, n_grid - 1)]
        opt = minimize_scalar(lambda s, w=w: -float(third_order_velocity(s, w, zeta1, zeta2, f)),
                              bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
        out.append(max(float(v[k]), -opt.fun))
    arr = np.array(out)
    return arr if np.ndim(omega) else arr[0]


def third_order_velocity(tau: ArrayLike, omega: float, zeta1: float, zeta2: float,
                         f: float) -> np.ndarray:
    """``theta_dot/A`` of the third-order servo (eq. 1.27 with ``g D``,
    ``g E`` in the g-term, where the print has ``gamma D``, ``gamma E``), any tau.

    Parameters
    ----------
    tau : array_like
        Normalised time ``tau = omega0 t`` (any real value).
    omega : float
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless), > 0.
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    f : float
        Friction ratio ``F/(K2 A)`` (dimensionless), >= 0.

    Returns
    -------
    ndarray
        ``theta_dot/A`` (per normalised time).
    """
    fac = third_order_factors(zeta1, zeta2)
    xi = float(third_order_phase(omega, zeta1, zeta2, f))
    if np.isnan(xi):
        raise ValueError(f"third_order_velocity: the output sticks at omega={omega}, "
                         f"zeta1={zeta1}, zeta2={zeta2}, F/K2A={f}")
    T, D, E, N, th, U, V, Mg, phi = _third_parts(np.asarray(float(omega)), fac)
    sign, t = fold_antiperiodic(tau, T)
    a, b, d, g, h1, gam = fac.a, fac.b, fac.d, fac.g, fac.h1, fac.gamma
    brace = ((g * D + h1 * (gam * E - b / 2 * D)) * np.sin(gam * t)
             + (g * E - h1 * (gam * D + b / 2 * E)) * np.cos(gam * t))
    zf = (d / a - h1) - (d / a) * th * np.exp(-a * t) - N * np.exp(-b * t / 2) * brace
    return sign * (Mg * np.sin(omega * t + xi + phi) - f * zf)
