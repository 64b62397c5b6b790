"""Servos with Coulomb friction and dead time (Hirai ch. 3): closed forms.

Part A (sec. 2): dead time ``L`` (normalised, ``L = omega0 L'``) in the electrical part of
the second-order friction servo, eq. (3.3)
``eps'' + 2 zeta eps' + eps(tau - L) + (F/K) sgn eps' = 0``. Describing-function (DF)
self-oscillation (3.7)-(3.9) corrected (``sqrt(1 - omega^4)``, ``a = eps0 omega``), the
stability-limit curves, the DF limit-cycle stability criterion (3.11) and the graphical
phase-plane delta method (3.13)-(3.16).

Part B (sec. 3): ideal relay whose switching takes a dead time ``L`` [s] (output 0 during
the transfer), plant ``K/(s(1 + T1 s))`` with friction ``F sgn theta'``, ``alpha = F/M``.
Frame A: t = 0 when the error crosses zero upwards (output -M -> 0); output +M on
``[L, T]``. No-stagnation periodic solution (3.19)-(3.28), stagnation (3.29)-(3.38) as
published and corrected (the output at the switching instant), the stagnation
limit (3.40), the self-oscillation (3.41) and its existence limit (3.43), (3.44).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .periodic import fold_antiperiodic
from .squarewave import delayed_switch_motor

__all__ = [
    "DF_FORMS",
    "RelayDeadTime",
    "critical_delay",
    "critical_frequency",
    "delta_method",
    "df_delay",
    "df_friction_ratio",
    "limit_cycle_criterion",
    "self_oscillation_limit_alpha",
    "stability_limit",
]

DF_FORMS = ("corrected", "printed")


def _form(form: str) -> str:
    if form not in DF_FORMS:
        raise ValueError(f"form must be one of {DF_FORMS}, got {form!r}")
    return form


def _unit_omega(omega: ArrayLike) -> np.ndarray:
    w = np.asarray(omega, dtype=float)
    if np.any((w <= 0) | (w >= 1)):
        raise ValueError("omega (normalised DF frequency) must lie in (0, 1)")
    return w


# ------------------------------------------------------------------------------ Part A
def df_delay(omega: ArrayLike, form: str = "corrected") -> np.ndarray:
    """Dead time ``L`` of the DF self-oscillation at frequency ``omega``, eq. (3.8).

    Corrected: ``cos(omega L) = omega^2`` on the principal branch, i.e.
    ``L = arccos(omega^2)/omega``. ``form="printed"`` evaluates the OCR'd (3.8),
    ``tan(omega L) = sqrt(1 - omega^2)/omega^2``.

    Parameters
    ----------
    omega : array_like
        Oscillation frequency over ``omega0`` (dimensionless), in (0, 1).
    form : str
        ``"corrected"`` or ``"printed"``.

    Returns
    -------
    ndarray
        Normalised dead time ``L = omega0 L'`` (dimensionless).
    """
    w = _unit_omega(omega)
    if _form(form) == "corrected":
        return np.arccos(w**2) / w
    return np.arctan2(np.sqrt(1 - w**2), w**2) / w


def df_friction_ratio(omega: ArrayLike, zeta: float, form: str = "corrected") -> np.ndarray:
    """``F/(K a)`` on the DF self-oscillation, eq. (3.9) (``a`` = amplitude of eps').

    Corrected ``pi/4 (sqrt(1 - omega^4)/omega - 2 zeta)``; ``form="printed"`` uses the
    OCR'd ``sqrt(1 - omega^2)``. Negative values mean no oscillation exists.

    Parameters
    ----------
    omega : array_like
        Oscillation frequency over ``omega0`` (dimensionless), in (0, 1).
    zeta : float
        Damping ratio (dimensionless).
    form : str
        ``"corrected"`` or ``"printed"``.

    Returns
    -------
    ndarray
        ``F/(K a)`` (dimensionless).
    """
    w = _unit_omega(omega)
    if zeta < 0:
        raise ValueError(f"zeta must be >= 0, got {zeta}")
    p = 4 if _form(form) == "corrected" else 2
    return np.pi / 4 * (np.sqrt(1 - w**p) / w - 2 * zeta)


def critical_frequency(zeta: float) -> float:
    """Frequency where ``F/(Ka)`` of (3.9) vanishes: ``omega_c^2 = -2 zeta^2 +
    sqrt(4 zeta^4 + 1)`` (the Hopf frequency of the friction-free delay loop).

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).

    Returns
    -------
    float
        ``omega_c`` over ``omega0`` (dimensionless).
    """
    if zeta < 0:
        raise ValueError(f"zeta must be >= 0, got {zeta}")
    return float(np.sqrt(-2 * zeta**2 + np.sqrt(4 * zeta**4 + 1)))


def critical_delay(zeta: float) -> float:
    """Stability limit ``L_c(zeta)`` of ``x'' + 2 zeta x' + x(tau - L) = 0`` (F = 0).

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).

    Returns
    -------
    float
        Normalised critical dead time ``L_c = omega0 L'_c`` (dimensionless).
    """
    return float(df_delay(critical_frequency(zeta)))


def stability_limit(omega: ArrayLike, zeta: float, eps0: float) -> np.ndarray:
    """``F/K`` on the stability limit for a step ``eps0``: ``(F/Ka) eps0 omega``
    (``a = eps0 omega``: the printed ``eps0 = a omega`` read as ``eps0 = a / omega``,
    correction ch3_c_amplitude_a_over_omega); parametric in ``omega`` with ``L = df_delay``.

    Parameters
    ----------
    omega : array_like
        Oscillation frequency over ``omega0`` (dimensionless), in (0, 1).
    zeta : float
        Damping ratio (dimensionless).
    eps0 : float
        Step of the error (units of ``eps``).

    Returns
    -------
    ndarray
        ``F/K`` on the limit (units of ``eps``).
    """
    if eps0 <= 0:
        raise ValueError(f"eps0 must be > 0, got {eps0}")
    w = _unit_omega(omega)
    return df_friction_ratio(w, zeta) * eps0 * w


def limit_cycle_criterion(omega: ArrayLike, fk: float, a: float) -> np.ndarray:
    """Value of the DF stability criterion (3.10)-(3.11) corrected,
    ``-(2 omega + L sin(omega L)) (4/pi) (F/K) omega / a^2``; > 0 would mean a stable
    limit cycle.

    Parameters
    ----------
    omega : array_like
        Oscillation frequency over ``omega0`` (dimensionless), in (0, 1).
    fk : float
        Friction over gain ``F/K`` (units of ``eps``).
    a : float
        Amplitude of ``eps'`` (units of ``eps`` per normalised time).

    Returns
    -------
    ndarray
        The criterion (its sign is the verdict).
    """
    w = _unit_omega(omega)
    L = df_delay(w)
    return -(2 * w + L * np.sin(w * L)) * 4 / np.pi * fk * w / a**2


def delta_method(zeta: float, L: float, x0: float, h: float, tau_end: float,
                 fk: float = 0.0, n_iter: int = 3) -> dict[str, np.ndarray]:
    """Graphical delta method (Figs 3.8-3.11) emulated: ``x'' + x + delta = 0`` on arcs.

    Each step of ``h`` is a clockwise circular arc about ``(-delta, 0)``; ``delta =
    2 zeta v_M + x(tau_M - L) + fk sgn v_M - x_M`` is evaluated at the arc midpoint M
    (eq. (3.14)/(3.16) corrected) and refined ``n_iter`` times (the author's 2-3 trials).
    The delayed value is interpolated in the points drawn so far (history ``x0`` on
    ``[-L, 0]``). With friction a step is cut where ``v = 0``; the motion then sticks if
    ``|x(tau - L)| <= fk`` (L1215) and restarts when the delayed value leaves the band.

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).
    L : float
        Normalised dead time ``omega0 L'`` (dimensionless), > 0.
    x0 : float
        Constant history of ``x`` on ``[-L, 0]`` (units of ``x``).
    h : float
        Arc step ``Delta tau`` (normalised time).
    tau_end : float
        End of the construction (normalised time).
    fk : float
        Friction over gain ``F/K`` (units of ``x``), >= 0.
    n_iter : int
        Refinements of ``delta`` per step.

    Returns
    -------
    dict
        ``tau``, ``x``, ``v`` at the step ends and ``stuck`` (bool per point).
    """
    if h <= 0 or L < 0 or tau_end <= 0 or fk < 0:
        raise ValueError(f"delta_method: need h > 0, L >= 0, tau_end > 0, fk >= 0; got "
                         f"h={h}, L={L}, tau_end={tau_end}, fk={fk}")
    ts, xs = [0.0], [float(x0)]  # every drawn point (ends and midpoints), for x(tau - L)

    def delayed(t: float) -> float:
        return x0 if t <= 0 else float(np.interp(t, ts, xs))

    tau, x, v, stuck = 0.0, float(x0), 0.0, fk > 0 and abs(x0) <= fk
    out = {"tau": [tau], "x": [x], "v": [v], "stuck": [stuck]}
    delta = 0.0
    while tau < tau_end - 1e-12:
        if stuck:
            tau += h
            ts.append(tau)
            xs.append(x)
            stuck = abs(delayed(tau - L)) <= fk
        else:
            s_rest = -np.sign(delayed(tau - L)) if v == 0 else np.sign(v)
            for _ in range(n_iter):
                c, d = np.cos(h / 2), np.sin(h / 2)
                xm, vm = (x + delta) * c + v * d - delta, -(x + delta) * d + v * c
                s = np.sign(vm) if vm != 0 else s_rest
                delta = 2 * zeta * vm + delayed(tau + h / 2 - L) + fk * s - xm
            step = h
            x1, v1 = (x + delta) * np.cos(h) + v * np.sin(h) - delta, \
                -(x + delta) * np.sin(h) + v * np.cos(h)
            if fk > 0 and v != 0 and np.sign(v1) != np.sign(v):
                # cut the arc where v = 0: tan(phi) = v/(x + delta)
                step = float(np.arctan2(v, x + delta) % np.pi) or h
                x1, v1 = (x + delta) * np.cos(step) + v * np.sin(step) - delta, 0.0
            ts += [tau + step / 2, tau + step]
            xs += [xm, x1]
            tau, x, v = tau + step, float(x1), float(v1)
            if fk > 0 and v == 0:
                stuck = abs(delayed(tau - L)) <= fk
        out["tau"].append(tau)
        out["x"].append(x)
        out["v"].append(v)
        out["stuck"].append(stuck)
    return {k: np.asarray(a) for k, a in out.items()}


# ------------------------------------------------------------------------------ Part B
@dataclass(frozen=True)
class RelayDeadTime:
    """Relay servo with switching dead time: ``KM`` [rad/s], ``T1`` [s], ``L`` [s] and
    ``alpha = F/M`` (0 <= alpha < 1, the paper's F < M). Frequencies in rad/s."""

    KM: float
    T1: float
    L: float
    alpha: float = 0.0

    def __post_init__(self):
        if not (self.KM > 0 and self.T1 > 0 and self.L > 0):
            raise ValueError(f"RelayDeadTime: KM, T1, L must be > 0, got KM={self.KM}, "
                             f"T1={self.T1}, L={self.L}")
        if not 0 <= self.alpha < 1:
            raise ValueError(f"RelayDeadTime: alpha = F/M must satisfy 0 <= alpha < 1, got "
                             f"{self.alpha}")

    def _T(self, omega: ArrayLike) -> np.ndarray:
        w = np.asarray(omega, dtype=float)
        if np.any((w <= 0) | (w >= np.pi / self.L)):
            raise ValueError(f"omega must lie in (0, pi/L) = (0, {np.pi / self.L:.6g}) "
                             "(half-period longer than the dead time)")
        return np.pi / w

    # -- no stagnation ----------------------------------------------------------------
    def t0(self, omega: ArrayLike) -> np.ndarray:
        """Velocity zero crossing ``t0 = phi2/omega`` after the error crossing, (3.25).

        Parameters
        ----------
        omega : array_like
            Angular frequency [rad/s], in ``(0, pi/L)``.

        Returns
        -------
        numpy.ndarray
            ``t0`` [s], shape of ``omega``.

        Raises
        ------
        ValueError
            If ``omega`` lies outside ``(0, pi/L)`` (half-period not longer than the dead time).
        """
        T, T1, a = self._T(omega), self.T1, self.alpha
        u = np.tanh(T / (2 * T1))
        return self.L + T1 * np.log(0.5 * (1 + np.exp(-self.L / T1)) * (1 + u) / (1 + a * u))

    def Q(self, omega: ArrayLike) -> np.ndarray:
        """``(A/KM) sin(phi1)`` of the periodic solution, (3.28); ``A_min = KM |Q|``.

        Parameters
        ----------
        omega : array_like
            Angular frequency [rad/s], in ``(0, pi/L)``.

        Returns
        -------
        numpy.ndarray
            ``Q`` [s], shape of ``omega``.

        Raises
        ------
        ValueError
            If ``omega`` lies outside ``(0, pi/L)`` (half-period not longer than the dead time).
        """
        T, T1, a, L = self._T(omega), self.T1, self.alpha, self.L
        t0 = self.t0(omega)
        return (-a * t0 - (1 - a) * (T / 2 - T1) + L / 2
                - T1 * (1 - a) * np.exp(-(T - t0) / T1))

    def omega_stag(self) -> float:
        """Stagnation limit (3.40) (``t0 = L``): stagnation for ``omega > omega_stag``.

        Returns
        -------
        float
            ``omega_stag`` [rad/s]; 0 when ``alpha >= exp(-L/T1)`` (stagnation at every
            frequency).
        """
        e = np.exp(-self.L / self.T1)
        if self.alpha >= e:
            return 0.0
        return float(np.pi / (self.T1 * np.log((1 - self.alpha) / (e - self.alpha))))

    def waveform(self, t: ArrayLike, omega: float) -> tuple[np.ndarray, np.ndarray]:
        """``(theta, theta')`` of the no-stagnation solution at frame-A times ``t``
        ((3.19)-(3.24) on [0, T], antisymmetric extension to any real ``t``).

        Parameters
        ----------
        t : array_like
            Frame-A time [s] (0 at the upward error crossing).
        omega : float
            Angular frequency [rad/s], ``<= omega_stag``.

        Returns
        -------
        tuple of numpy.ndarray
            ``theta`` [rad] and ``theta'`` [rad/s], shape of ``t``.

        Raises
        ------
        ValueError
            If ``t0 < L`` (the solution stagnates: ``omega > omega_stag``) or ``omega`` lies
            outside ``(0, pi/L)``.
        """
        T, T1, L, a = float(self._T(omega)), self.T1, self.L, self.alpha
        t0 = float(self.t0(omega))
        if t0 < L:
            raise ValueError(f"no-stagnation solution needs t0 >= L (omega <= omega_stag = "
                             f"{self.omega_stag():.6g}); got omega={omega}")
        sign, tt = fold_antiperiodic(t, T)
        u = np.tanh(T / (2 * T1))
        thM, vM = delayed_switch_motor(tt, T, T1, L)  # the relay's part, (3.19)-(3.20)
        before = tt <= t0
        thF = a * np.where(before,
                           -(tt + T / 2 - t0) + T1 * (1 - (1 + u) * np.exp(-(tt + T - t0) / T1)),
                           (tt - T / 2 - t0) - T1 * (1 - (1 + u) * np.exp(-(tt - t0) / T1)))
        vF = a * np.where(before, -1 + (1 + u) * np.exp(-(tt + T - t0) / T1),
                          1 - (1 + u) * np.exp(-(tt - t0) / T1))
        return sign * self.KM * (thM - thF), sign * self.KM * (vM - vF)

    # -- stagnation (frame B: t = 0 when the output goes 0 -> +M) ---------------------
    def stagnation(self, omega: float) -> dict[str, float]:
        """Constants of the stagnation solution (3.29)-(3.36), corrected to the output at the
        switching instant (correction ``ch3_c_stagnation_bound_theta_s``).

        Parameters
        ----------
        omega : float
            Angular frequency [rad/s], in ``(0, pi/L)``.

        Returns
        -------
        dict of str to float
            ``C1`` (dimensionless), stop time ``T_stop`` [s] (T' of (3.35), from the relay
            opening at T - L), dwell value ``theta0`` [rad] (3.36), output at the switching
            instant ``theta_s`` [rad] and ``half_period`` [s].

        Raises
        ------
        ValueError
            If ``alpha = 0`` (no stagnation) or ``omega`` lies outside ``(0, pi/L)``.
        """
        T, T1, L, a, KM = float(self._T(omega)), self.T1, self.L, self.alpha, self.KM
        if a == 0:
            raise ValueError("stagnation needs alpha > 0")
        C1 = (1 - a) * (1 - np.exp(-(T - L) / T1)) + a
        Ts = T1 * np.log(C1 / a)
        th0 = 0.5 * (a * Ts - (1 - a) * (T - L))
        ths = th0 + (1 - a) * (T - L - T1 + T1 * np.exp(-(T - L) / T1))
        return {"C1": float(C1), "T_stop": float(Ts), "theta0": float(KM * th0),
                "theta_s": float(KM * ths), "half_period": T}

    def stagnation_waveform(self, t: ArrayLike, omega: float) -> tuple[np.ndarray, np.ndarray]:
        """``(theta, theta')`` of the stagnation solution at frame-B times ``t`` (0 when
        the output goes 0 -> +M; antisymmetric extension).

        Parameters
        ----------
        t : array_like
            Frame-B time [s].
        omega : float
            Angular frequency [rad/s], in ``(0, pi/L)``.

        Returns
        -------
        tuple of numpy.ndarray
            ``theta`` [rad] and ``theta'`` [rad/s], shape of ``t``.

        Raises
        ------
        ValueError
            If the stop time ``T'`` exceeds ``L`` (the motor would not stop before the next
            switching), ``alpha = 0`` or ``omega`` lies outside ``(0, pi/L)``.
        """
        st = self.stagnation(omega)
        T, T1, L, a, KM = st["half_period"], self.T1, self.L, self.alpha, self.KM
        if st["T_stop"] > L:
            raise ValueError(f"stagnation solution needs T' <= L; got T'={st['T_stop']:.6g} "
                             f"at omega={omega}")
        sign, tt = fold_antiperiodic(t, T)
        th0 = st["theta0"] / KM
        C1, Ts = st["C1"], st["T_stop"]
        C2 = (1 - a) * (T - L) + T1 * a
        s = np.clip(tt - (T - L), 0.0, Ts)  # local time after the relay opens
        move = tt <= T - L
        v = np.where(move, (1 - a) * (1 - np.exp(-tt / T1)),
                     np.where(tt - (T - L) <= Ts, C1 * np.exp(-s / T1) - a, 0.0))
        th = np.where(move, (1 - a) * (tt - T1 + T1 * np.exp(-tt / T1)) + th0,
                      th0 - a * s + C2 - C1 * T1 * np.exp(-s / T1))
        return sign * KM * th, sign * KM * v

    # -- Fig 3.16 -----------------------------------------------------------------------
    def minimum_amplitude(self, omega: ArrayLike, branch: str = "corrected") -> np.ndarray:
        """``A_min(omega)`` for the fundamental-harmonic response: ``KM |Q|`` up to
        ``omega_stag``; above it ``|theta0|`` (``branch="published"``, (3.38)) or ``|theta_s|``
        (``"corrected"``, correction ``ch3_c_stagnation_bound_theta_s``).

        Parameters
        ----------
        omega : array_like
            Angular frequency [rad/s], in ``(0, pi/L)``; shape (n,) (a scalar gives (1,)).
        branch : str
            ``"corrected"`` or ``"published"``.

        Returns
        -------
        numpy.ndarray
            ``A_min`` [rad], shape (n,).

        Raises
        ------
        ValueError
            For another ``branch`` or ``omega`` outside ``(0, pi/L)``.
        """
        if branch not in ("published", "corrected"):
            raise ValueError(f"branch must be 'published' or 'corrected', got {branch!r}")
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        self._T(w)
        ws = self.omega_stag()
        out = np.empty_like(w)
        low = w <= ws
        out[low] = self.KM * np.abs(self.Q(w[low]))
        key = "theta0" if branch == "published" else "theta_s"
        out[~low] = [abs(self.stagnation(x)[key]) for x in w[~low]]
        return out

    # -- self-oscillation -------------------------------------------------------------
    def self_oscillation(self) -> tuple[float, float] | None:
        """``(omega, t0)`` of the no-stagnation self-oscillation, ``Q(omega) = 0``
        (3.41), on ``(0, min(omega_stag, pi/L))``: first sign change on a 400-point grid,
        refined by Brent's method.

        Returns
        -------
        tuple of float or None
            ``omega`` [rad/s] and ``t0`` [s]; None when no root exists there.
        """
        w_hi = min(self.omega_stag(), np.pi / self.L) * (1 - 1e-12)
        if w_hi <= 0:
            return None
        grid = np.linspace(w_hi * 1e-3, w_hi, 400)
        q = self.Q(grid)
        idx = np.nonzero(np.sign(q[:-1]) != np.sign(q[1:]))[0]
        if idx.size == 0:
            return None
        w = brentq(lambda x: float(self.Q(x)), grid[idx[0]], grid[idx[0] + 1], xtol=1e-13)
        return float(w), float(self.t0(w))

    def stagnating_self_oscillation(self) -> float:
        """Frequency [rad/s] where the corrected stagnation branch reaches ``A = 0``
        (``theta_s = 0``): a self-oscillation with stagnation. Searched on
        ``(1.001 omega_stag, 0.999 pi/L)``.

        Returns
        -------
        float
            The root ``omega`` [rad/s] of ``theta_s(omega) = 0``.

        Raises
        ------
        RuntimeError
            If ``theta_s`` does not change sign on that interval, naming the servo.
        """
        lo, hi = self.omega_stag() * 1.001, np.pi / self.L * 0.999
        if not 0 < lo < hi or (np.sign(self.stagnation(lo)["theta_s"])
                               == np.sign(self.stagnation(hi)["theta_s"])):
            raise RuntimeError(f"stagnating_self_oscillation: theta_s has no sign change on "
                               f"[{lo:.6g}, {hi:.6g}] rad/s for {self}")
        return float(brentq(lambda x: self.stagnation(x)["theta_s"], lo, hi))

    def omega_s_limit(self) -> float:
        """Self-oscillation frequency at its existence limit (3.44).

        Returns
        -------
        float
            The frequency [rad/s].
        """
        a, L, T1 = self.alpha, self.L, self.T1
        return float((1 - a) * np.pi / 2 / ((1 - 2 * a) * L / 2 - T1 * a * (1 - np.exp(L / T1))))


def self_oscillation_limit_alpha(L: float, T1: float, n_scan: int = 2000) -> float:
    """Existence limit ``alpha*(L)`` of the self-oscillation (Fig 3.21): the non-trivial
    root of ``omega_stag(alpha) = omega_s(alpha)``, (3.43) = (3.44). ``alpha = 0`` is a
    trivial root (both are ``pi/L``), so the scan starts away from it.

    Parameters
    ----------
    L : float
        Relay transfer dead time [s], > 0.
    T1 : float
        Motor time constant [s], > 0.
    n_scan : int
        Points of the sign-change scan on ``(0, exp(-L/T1))``.

    Returns
    -------
    float
        ``alpha* = F/M`` at the limit (dimensionless).

    Raises
    ------
    RuntimeError
        If no sign change is found, naming ``L`` and ``T1``.
    """
    if L <= 0 or T1 <= 0:
        raise ValueError(f"L and T1 must be > 0, got L={L}, T1={T1}")
    e = np.exp(-L / T1)

    def diff(a: float) -> float:
        s = RelayDeadTime(1.0, T1, L, a)
        return np.log(s.omega_stag()) - np.log(s.omega_s_limit())

    grid = np.linspace(e * 1e-3, e * (1 - 1e-9), n_scan)
    vals = np.array([diff(a) for a in grid])
    idx = np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]
    if idx.size == 0:
        raise RuntimeError(f"self_oscillation_limit_alpha: no sign change of "
                           f"omega_stag - omega_s on (0, exp(-L/T1)) for L={L}, T1={T1}")
    return float(brentq(diff, grid[idx[0]], grid[idx[0] + 1], xtol=1e-14))
