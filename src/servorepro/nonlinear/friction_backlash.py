"""Servo with Coulomb friction and backlash (Hirai 1962, chapter 5).

Section 2, inertial load (Figs 5.4, 5.5): motor and load coupled by a 1:1 gear with total
play ``theta_B``, load angle fed back, dimensionless time ``tau = omega0 t``. The motion is
piecewise analytic: *separated* (the load rests at ``theta_L0``, the motor runs alone under
a constant torque, (5.4)-(5.6)), *engaged* (one damped oscillator about the focus
``+-(theta_B/2 - F/K)``, (5.12)-(5.15) with the sign of (5.14) corrected), plastic impact
at re-engagement ((5.20)) and separation or final rest when the velocity vanishes.
:func:`phase_plane_trajectory` chains the closed forms, :func:`separation_boundary` gives
the separated -> engaged boundary (exact (5.6) and the parabolic (5.9)-(5.10)).

Section 3, massless load (Figs 5.7-5.10): amplifier K, Coulomb friction F, motor
``K1/(s(1 + T1 s))``, backlash of half-width b. With ``u = omega T1``, ``k = K K1 T1``
and ``f = F/(K A)``: the frequency locus :func:`g_df` ((5.29), corrected), the amplitude
locus :func:`minus_inv_gdb` ((5.30)), the self-oscillation gain curve
:func:`gain_curve` (a solid line of Fig 5.8), :func:`intersections` (P1, P2 of Fig 5.7),
:func:`stop_limit` ((5.37), Fig 5.10) and :func:`stability_boundary` (the black dots).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.optimize import brentq, minimize_scalar

from .backlash import backlash_df

__all__ = [
    "GainCurve",
    "InertialBacklash",
    "gain_curve",
    "g_df",
    "intersections",
    "minus_inv_gdb",
    "phase_plane_trajectory",
    "phi_527",
    "separation_boundary",
    "stability_boundary",
    "stop_limit",
    "stop_frequency",
]


# ------------------------------------------------------------------ section 2: inertial load
@dataclass(frozen=True)
class InertialBacklash:
    """Parameters of the chapter 5 section 2 servo (dimensionless, (5.3)).

    Parameters
    ----------
    zeta : float
        Damping ratio of the engaged system (0 < zeta < 1).
    m : float
        Inertia ratio ``J_L/J_M`` (>= 0).
    n : float
        Viscous-friction ratio ``B_L/B_M`` (>= 0).
    F_over_K : float
        Engaged Coulomb friction ``(F_M + F_L)/K`` (angle).
    FM_over_K : float
        Motor Coulomb friction ``F_M/K`` (angle, ``0 <= FM_over_K <= F_over_K``).
    theta_B : float
        Total backlash angle (>= 0; the load sits at the centre, ``+-theta_B/2``).
    """

    zeta: float
    m: float
    n: float
    F_over_K: float
    FM_over_K: float
    theta_B: float

    def __post_init__(self):
        if not 0 < self.zeta < 1:
            raise ValueError(f"zeta must be in (0, 1) (underdamped engaged motion); got "
                             f"{self.zeta}")
        if self.m < 0 or self.n < 0 or self.theta_B < 0:
            raise ValueError(f"need m, n, theta_B >= 0; got m={self.m}, n={self.n}, "
                             f"theta_B={self.theta_B}")
        if not 0 <= self.FM_over_K <= self.F_over_K:
            raise ValueError(f"need 0 <= FM_over_K <= F_over_K; got {self.FM_over_K}, "
                             f"{self.F_over_K}")

    @property
    def zeta_M(self) -> float:
        """Damping of the motor alone, ``zeta (1 + m)/(1 + n)`` ((5.3)).

        Returns
        -------
        float
            ``zeta_M`` (dimensionless).
        """
        return self.zeta * (1 + self.m) / (1 + self.n)

    def focus(self, direction: int) -> float:
        """Singular point of the engaged motion ((5.22a)).

        Parameters
        ----------
        direction : int
            ``sgn theta_M'`` (+1 or -1).

        Returns
        -------
        float
            ``direction (theta_B/2 - F/K)`` (dimensionless angle).
        """
        return direction * (self.theta_B / 2 - self.F_over_K)

    def separated_force(self, theta_L0: float) -> float:
        """Constant forcing of the separated motor ((5.4)).

        Parameters
        ----------
        theta_L0 : float
            Load rest angle (dimensionless).

        Returns
        -------
        float
            ``-sgn(theta_L0)(1+m)(|theta_L0| - F_M/K)`` (dimensionless).
        """
        return -np.sign(theta_L0) * (1 + self.m) * (abs(theta_L0) - self.FM_over_K)


def _separated(p: InertialBacklash, tau: np.ndarray, th0: float, v0: float, c: float):
    zm = p.zeta_M
    e = np.exp(-2 * zm * tau)
    v = c / (2 * zm) * (1 - e) + v0 * e
    th = th0 + c / (2 * zm) * tau + (v0 - c / (2 * zm)) * (1 - e) / (2 * zm)
    return th, v


def _engaged(p: InertialBacklash, tau: np.ndarray, th0: float, v0: float, fcs: float):
    z = p.zeta
    beta = np.sqrt(1 - z**2)
    y0 = th0 - fcs
    e = np.exp(-z * tau)
    y = e * (y0 * np.cos(beta * tau) + (v0 + z * y0) / beta * np.sin(beta * tau))
    v = e * (v0 * np.cos(beta * tau) - (z * v0 + y0) / beta * np.sin(beta * tau))
    return y + fcs, v


def _impact_time(p: InertialBacklash, th0: float, target: float, c: float) -> float:
    # the separated motor starts at rest and runs monotonically towards the other face
    f = lambda t: float(_separated(p, np.asarray(t), th0, 0.0, c)[0]) - target  # noqa: E731
    hi = 1.0
    while f(hi) * f(0.0) > 0:
        hi *= 2
        if hi > 1e6:
            raise RuntimeError(f"phase_plane_trajectory: separated motor never reaches the "
                               f"other face (theta_L0 forcing c={c}, parameters {p})")
    return brentq(f, 0.0, hi, xtol=1e-14)


def phase_plane_trajectory(p: InertialBacklash, theta_L0: float, tau_max: float = 200.0,
                           n_per_segment: int = 200, max_segments: int = 1000
                           ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Piecewise-analytic motion of motor and load (Figs 5.4, 5.5).

    Starts at rest with the load at ``theta_L0`` and the motor on the face it has just
    pushed, ``theta_M0 = theta_L0 + sgn(theta_L0) theta_B/2`` ((5.7)), i.e. with the
    separated phase. The motor separates only when the restoring torque exceeds its own
    friction, ``|theta_L0| > F_M/K``; otherwise the system rests for good.

    Parameters
    ----------
    p : InertialBacklash
        The dimensionless parameters.
    theta_L0 : float
        Initial load angle (dimensionless, nonzero).
    tau_max : float
        End of the dimensionless time ``tau = omega0 t``.
    n_per_segment : int
        Samples per separated or engaged segment.
    max_segments : int
        Bound on the segments (a RuntimeError beyond).

    Returns
    -------
    samples : DataFrame
        ``tau, mode, theta_M, dtheta_M, theta_L, dtheta_L`` (dimensionless; an impact
        appears as two rows at the same ``tau``).
    events : DataFrame
        ``tau, event ('impact' | 'stop' | 'rest'), theta_M, dtheta_M_before,
        dtheta_M_after, theta_L``.
    """
    if theta_L0 == 0:
        raise ValueError("theta_L0 must be nonzero (the load at the centre is at rest)")
    half = p.theta_B / 2
    tau0, thL = 0.0, float(theta_L0)
    thM = thL + np.sign(thL) * half
    rows, events = [], []
    for _ in range(max_segments):
        if abs(thL) <= p.FM_over_K or tau0 >= tau_max:
            events.append((tau0, "rest", thM, 0.0, 0.0, thL))
            break
        d = -int(np.sign(thL))  # direction of the separated motor
        c = p.separated_force(thL)
        target = thL + d * half
        t_hit = _impact_time(p, thM, target, c)
        ts = np.linspace(0, t_hit, n_per_segment)
        th, v = _separated(p, ts, thM, 0.0, c)
        rows.append(pd.DataFrame({"tau": tau0 + ts, "mode": "separated", "theta_M": th,
                                  "dtheta_M": v, "theta_L": thL, "dtheta_L": 0.0}))
        v_before = float(v[-1])
        v_after = v_before / (1 + p.m)  # plastic impact, momentum conserved ((5.20))
        tau0 += t_hit
        events.append((tau0, "impact", target, v_before, v_after, thL))
        # engaged: theta_L = theta_M - d theta_B/2 moving in direction d
        fcs = p.focus(d)
        y0 = target - fcs
        gamma = np.arctan2((p.zeta * v_after + y0) / np.sqrt(1 - p.zeta**2), v_after)
        beta = np.sqrt(1 - p.zeta**2)
        t_stop = ((np.pi / 2 - gamma) % np.pi) / beta
        if t_stop <= 1e-14:
            t_stop = np.pi / beta
        ts = np.linspace(0, t_stop, n_per_segment)
        th, v = _engaged(p, ts, target, v_after, fcs)
        rows.append(pd.DataFrame({"tau": tau0 + ts, "mode": "engaged", "theta_M": th,
                                  "dtheta_M": v, "theta_L": th - d * half, "dtheta_L": v}))
        tau0 += t_stop
        thM = float(th[-1])
        thL = thM - d * half
        events.append((tau0, "stop", thM, 0.0, 0.0, thL))
        if np.sign(thL) != d:
            # the torque pushes on in the direction of the motion but is below the engaged
            # friction: at rest for good
            events.append((tau0, "rest", thM, 0.0, 0.0, thL))
            break
    else:
        raise RuntimeError(f"phase_plane_trajectory: more than {max_segments} segments")
    ev = pd.DataFrame(events, columns=["tau", "event", "theta_M", "dtheta_M_before",
                                       "dtheta_M_after", "theta_L"])
    return pd.concat(rows, ignore_index=True), ev


def separation_boundary(p: InertialBacklash, theta_L0: ArrayLike, exact: bool = True
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Separated -> engaged boundary: the re-engagement point ``(theta_MP, dtheta_MP)``
    over the load rest position ``theta_L0``.

    Parameters
    ----------
    p : InertialBacklash
        The dimensionless parameters.
    theta_L0 : array_like
        Load rest angles (dimensionless), ``|theta_L0| > F_M/K``.
    exact : bool
        The exact (5.6); False gives the parabolic approximation (5.9)-(5.10), valid when
        (5.8) holds.

    Returns
    -------
    theta_MP, dtheta_MP : numpy.ndarray
        Motor angle and velocity at re-engagement (dimensionless, ``d/dtau``).
    """
    thL = np.atleast_1d(np.asarray(theta_L0, dtype=float))
    if np.any(np.abs(thL) <= p.FM_over_K):
        raise ValueError(f"theta_L0 must exceed F_M/K = {p.FM_over_K} in magnitude")
    d = -np.sign(thL)
    thP = thL + d * p.theta_B / 2
    if not exact:
        return thP, d * np.sqrt(2 * p.theta_B * (1 + p.m) * (np.abs(thL) - p.FM_over_K))
    vP = np.empty_like(thL)
    for i, x in enumerate(thL):
        c = p.separated_force(x)
        t = _impact_time(p, x - d[i] * p.theta_B / 2, thP[i], c)
        vP[i] = float(_separated(p, np.asarray(t), 0.0, 0.0, c)[1])
    return thP, vP


# ------------------------------------------------------------------ section 3: massless load
def _check_u(u: np.ndarray) -> None:
    if np.any(~(u > 0)):
        raise ValueError("omega T1 (u) must be > 0")


def phi_527(u: ArrayLike, f: float) -> np.ndarray:
    """Phase ``phi`` of the error at the motor's velocity reversal, (5.27) with ``sin^-1``
    (correction ``ch5_c20_eq5_27_arcsin``): ``atan(u) - asin(f sqrt(1+u^2) tanh(pi/(2u)))``.

    Parameters
    ----------
    u : array_like
        Normalised angular frequency ``omega T1`` (dimensionless, > 0).
    f : float
        Friction ratio ``F/KA`` (dimensionless, >= 0).

    Returns
    -------
    numpy.ndarray
        ``phi`` [rad]; nan where no such phase exists.
    """
    u = np.asarray(u, dtype=float)
    _check_u(u)
    if f < 0:
        raise ValueError(f"F/KA must be >= 0; got {f}")
    arg = f * np.sqrt(1 + u**2) * np.tanh(np.pi / (2 * u))
    with np.errstate(invalid="ignore"):
        return np.arctan(u) - np.arcsin(np.where(arg <= 1, arg, np.nan))


def g_df(u: ArrayLike, k: float, f: float) -> np.ndarray:
    """Frequency locus ``G_DF = k/(ju(1+ju)) (1 - (4/pi) f e^{-j phi})`` ((5.29)).

    Parameters
    ----------
    u : array_like
        Normalised angular frequency ``omega T1`` (dimensionless, > 0).
    k : float
        Loop gain ``K K1 T1`` (dimensionless).
    f : float
        Friction ratio ``F/KA`` (dimensionless, >= 0).

    Returns
    -------
    numpy.ndarray
        Complex ``G_DF`` (dimensionless, ``Z_p/A`` in magnitude).
    """
    u = np.asarray(u, dtype=float)
    phi = phi_527(u, f)
    return k / (1j * u * (1 + 1j * u)) * (1 - 4 / np.pi * f * np.exp(-1j * phi))


def minus_inv_gdb(delta: ArrayLike) -> np.ndarray:
    """Amplitude locus ``-1/G_DB(b/Z_p)`` ((5.30), same describing function as (4.5)).

    Parameters
    ----------
    delta : array_like
        ``b/Z_p`` (dimensionless, in ``[0, 1)``).

    Returns
    -------
    numpy.ndarray
        Complex locus points (dimensionless).
    """
    d = np.asarray(delta, dtype=float)
    if np.any((d < 0) | (d >= 1)):
        raise ValueError("b/Z_p (delta) must be in [0, 1)")
    return -1.0 / backlash_df(d)


def _delta_for_phase(target: np.ndarray, n_iter: int = 60) -> np.ndarray:
    """delta in (0, 1) with ``arg(-1/N_B(delta)) = target`` (vectorised bisection; the
    phase ``-pi - psi(delta)`` rises monotonically from -pi to -pi/2)."""
    lo = np.zeros_like(target)
    hi = np.full_like(target, 1 - 1e-12)
    for _ in range(n_iter):
        mid = 0.5 * (lo + hi)
        ph = -np.pi - np.angle(backlash_df(mid))
        up = ph < target
        lo = np.where(up, mid, lo)
        hi = np.where(up, hi, mid)
    ok = (target > -np.pi) & (target < -np.pi / 2)
    return np.where(ok, 0.5 * (lo + hi), np.nan)


@dataclass(frozen=True)
class GainCurve:
    """Self-oscillation solutions of (5.31) at fixed ``F/KA`` along ``u = omega T1``
    (all dimensionless; nan where there is none).

    Attributes
    ----------
    u : numpy.ndarray
        ``omega T1``.
    k : numpy.ndarray
        Gain ``K K1 T1``.
    delta : numpy.ndarray
        ``b/Z_p``.
    zp_over_a : numpy.ndarray
        ``Z_p/A``.
    a_over_b : numpy.ndarray
        ``A/b``.
    """

    u: np.ndarray
    k: np.ndarray
    delta: np.ndarray
    zp_over_a: np.ndarray
    a_over_b: np.ndarray


def gain_curve(u: ArrayLike, f: float) -> GainCurve:
    """Solid line of Fig 5.8: for each ``u`` the phase balance of (5.31) fixes ``delta``,
    the magnitude balance the gain ``k = |1/N_B(delta)| / |G_DF(u)/k|``.

    Parameters
    ----------
    u : array_like
        Normalised angular frequency ``omega T1`` (dimensionless, > 0).
    f : float
        Friction ratio ``F/KA`` (dimensionless, >= 0).

    Returns
    -------
    GainCurve
        ``k``, ``delta``, ``Z_p/A``, ``A/b`` per ``u`` (dimensionless; nan where there is no
        solution).
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    g1 = g_df(u, 1.0, f)
    ang = np.angle(g1)
    ang = np.where(ang > 0, ang - 2 * np.pi, ang)  # G_DF lies in the lower half-plane
    delta = _delta_for_phase(ang)
    k = 1 / np.abs(backlash_df(delta)) / np.abs(g1)
    zp_a = k * np.abs(g1)
    return GainCurve(u, k, delta, zp_a, 1 / (delta * zp_a))


def stop_limit(u: ArrayLike) -> np.ndarray:
    """Motor stop limit ``F/KA`` against ``u = omega T1``, (5.37); the motor sticks for
    larger friction (Fig 5.10).

    Parameters
    ----------
    u : array_like
        Normalised angular frequency ``omega T1`` (dimensionless, > 0).

    Returns
    -------
    numpy.ndarray
        ``F/KA`` (dimensionless).
    """
    u = np.asarray(u, dtype=float)
    _check_u(u)
    th = np.tanh(np.pi / (2 * u))
    return 1 / np.sqrt(1 + u**2) / np.sqrt(th**2 + (1 + th) ** 2 / u**2)


def stop_frequency(f: float) -> float:
    """``u_stop`` with ``stop_limit(u_stop) = f`` (the stop mark on a Fig 5.8 line);
    (5.37) rises monotonically from 0 to ``1/sqrt(1 + pi^2/4)``.

    Parameters
    ----------
    f : float
        Friction ratio ``F/KA`` (dimensionless, in ``(0, 1/sqrt(1 + pi^2/4))``).

    Returns
    -------
    float
        ``u_stop = omega T1`` (dimensionless).
    """
    f_max = 1 / np.sqrt(1 + np.pi**2 / 4)
    if not 0 < f < f_max:
        raise ValueError(f"F/KA must be in (0, {f_max:.4f}); got {f}")
    return float(brentq(lambda x: float(stop_limit(x)) - f, 1e-6, 1e6, xtol=1e-13))


def intersections(k: float, f: float, u_grid: ArrayLike | None = None
                  ) -> list[dict[str, float]]:
    """Intersections of ``G_DF`` with ``-1/G_DB`` at gain ``k`` (P1, P2 of Fig 5.7): roots
    of ``gain_curve(u).k = k`` above the stop limit.

    Parameters
    ----------
    k : float
        Loop gain ``K K1 T1`` (dimensionless).
    f : float
        Friction ratio ``F/KA`` (dimensionless, >= 0).
    u_grid : array_like, optional
        Scan grid of ``u = omega T1`` (default 4000 log-spaced points on [0.05, 20]).

    Returns
    -------
    list of dict
        ``u``, ``delta = b/Z_p``, ``zp_over_a``, ``a_over_b`` (dimensionless) per
        intersection, largest ``u`` first.
    """
    u = np.geomspace(0.05, 20, 4000) if u_grid is None else np.asarray(u_grid, dtype=float)
    u_min = stop_frequency(f) if f > 0 else 0.0
    u = u[u > u_min]
    g = gain_curve(u, f).k - k
    out = []
    for i in np.flatnonzero(np.isfinite(g[:-1]) & np.isfinite(g[1:])
                            & (np.sign(g[:-1]) != np.sign(g[1:]))):
        r = brentq(lambda x: float(gain_curve(x, f).k[0]) - k, u[i], u[i + 1], xtol=1e-13)
        c = gain_curve(r, f)
        out.append({"u": r, "delta": float(c.delta[0]), "zp_over_a": float(c.zp_over_a[0]),
                    "a_over_b": float(c.a_over_b[0])})
    return sorted(out, key=lambda s: -s["u"])


def stability_boundary(f: float, u_max: float = 5.0) -> dict[str, float] | None:
    """Black dot of Fig 5.8: the minimum of ``k(u)`` above the stop limit (tangency of the
    loci; larger ``u`` stable, smaller unstable).

    Parameters
    ----------
    f : float
        Friction ratio ``F/KA`` (dimensionless, >= 0).
    u_max : float
        Upper end of the search in ``u = omega T1``.

    Returns
    -------
    dict or None
        ``u``, ``k``, ``delta``, ``a_over_b`` (dimensionless) at the minimum; None when
        ``k(u)`` is monotone there.
    """
    u_min = stop_frequency(f) if f > 0 else 1e-3
    u = np.geomspace(u_min * (1 + 1e-9), u_max, 2000)
    k = gain_curve(u, f).k
    i = int(np.nanargmin(k))
    if i == 0 or i == u.size - 1:
        return None
    res = minimize_scalar(lambda x: float(gain_curve(x, f).k[0]),
                          bracket=(u[i - 1], u[i], u[i + 1]), tol=1e-12)
    c = gain_curve(res.x, f)
    return {"u": float(res.x), "k": float(c.k[0]), "delta": float(c.delta[0]),
            "a_over_b": float(c.a_over_b[0])}
