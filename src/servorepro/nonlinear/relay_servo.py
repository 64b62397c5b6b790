"""Relay servo with Coulomb friction (Hirai ch. 2): exact periodic solutions.

Loop (Fig 2.1): relay (+-M, hysteresis width h, switching at x = +-h/2) -> plant
``K/(s(1+T1 s))`` with friction ``F sgn(theta')`` subtracted at its input, ``x = r - theta``.
Parameters enter as ``KM`` (output rate), ``T1``, ``h`` and ``alpha = F/M < 1`` (then the
output can never stick). Time is dimensional (s). ``T`` is the half-period; the relay
switches -M -> +M at t = 0 and the velocity crosses zero upwards at ``t2`` (eq. 2.11).

Self-oscillation (sec. 2): ``Phi(T) = h/(2KM)``; forced fundamental-harmonic oscillation
(sec. 3): ``A sin(phi1) = h/2 - KM Phi(T)`` with ``T = pi/omega``. Stability (sec. 4):
the paper's sampled-data characteristic equation (2.55) with three readings of the
friction-switching gain. Graphical first-harmonic method (sec. 5): the J1, J2 loci (2.69).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .periodic import fold_antiperiodic

__all__ = [
    "FRICTION_GAIN_RULES",
    "ForcedOscillation",
    "RelayServo",
    "SelfOscillation",
    "characteristic_cubic",
    "floquet_roots",
    "graphical_j1_phase",
    "graphical_j2_phase",
    "graphical_self_oscillation",
    "j_functions",
]


@dataclass(frozen=True)
class RelayServo:
    """Parameters of the relay servo: ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``."""

    KM: float
    T1: float
    h: float = 0.0
    alpha: float = 0.0

    def __post_init__(self):
        if not (self.KM > 0 and self.T1 > 0):
            raise ValueError(f"RelayServo: KM and T1 must be > 0, got KM={self.KM}, "
                             f"T1={self.T1}")
        if self.h < 0:
            raise ValueError(f"RelayServo: h must be >= 0, got {self.h}")
        if not 0 <= self.alpha < 1:
            raise ValueError(f"RelayServo: alpha = F/M must satisfy 0 <= alpha < 1 "
                             f"(paper's assumption F < M), got {self.alpha}")

    # -- half-period quantities ---------------------------------------------------------
    def C(self, T: ArrayLike) -> np.ndarray:
        """``1 + tanh(T/(2 T1))``.

        Parameters
        ----------
        T : array_like
            Half period [s].

        Returns
        -------
        ndarray
            Dimensionless.
        """
        return 2.0 / (1.0 + np.exp(-np.asarray(T, dtype=float) / self.T1))

    def t2(self, T: ArrayLike) -> np.ndarray:
        """Delay of the velocity's upward zero crossing after the relay switch (2.11).

        Parameters
        ----------
        T : array_like
            Half period [s].

        Returns
        -------
        ndarray
            ``t2`` [s].
        """
        T = np.asarray(T, dtype=float)
        th = np.tanh(T / (2 * self.T1))
        return self.T1 * np.log((1 + th) / (1 + self.alpha * th))

    def Phi(self, T: ArrayLike) -> np.ndarray:
        """``theta(T)/KM`` of the antiperiodic solution (frequency equation, = (2.19)).

        Parameters
        ----------
        T : array_like
            Half period [s].

        Returns
        -------
        ndarray
            ``theta(T)/KM`` [s].
        """
        T = np.asarray(T, dtype=float)
        a, T1 = self.alpha, self.T1
        t2 = self.t2(T)
        return ((1 - a) * (T / 2 - T1) + a * t2
                + T1 * self.C(T) * np.exp(-T / T1) * (1 - a * np.exp(t2 / T1)))

    def theta(self, t: ArrayLike, T: float) -> np.ndarray:
        """Output ``theta(t)`` for half-period ``T`` (2.7)/(2.8), antiperiodic extension.

        Parameters
        ----------
        t : array_like
            Time after the relay switch [s].
        T : float
            Half period [s].

        Returns
        -------
        ndarray
            ``theta`` [rad].
        """
        return self._waveform(t, T)[0]

    def velocity(self, t: ArrayLike, T: float) -> np.ndarray:
        """Output velocity ``theta'(t)`` (2.9)/(2.21).

        Parameters
        ----------
        t : array_like
            Time after the relay switch [s].
        T : float
            Half period [s].

        Returns
        -------
        ndarray
            ``theta'`` [rad/s].
        """
        return self._waveform(t, T)[1]

    def _waveform(self, t: ArrayLike, T: float) -> tuple[np.ndarray, np.ndarray]:
        sign, s = fold_antiperiodic(t, T)
        a, T1, KM = self.alpha, self.T1, self.KM
        C, t2 = float(self.C(T)), float(self.t2(T))
        base = (s - T / 2) - T1 * (1 - C * np.exp(-s / T1))
        early = a * ((s + T / 2 - t2) - T1 * (1 - C * np.exp(-(s + T - t2) / T1)))
        late = -a * ((s - T / 2 - t2) - T1 * (1 - C * np.exp(-(s - t2) / T1)))
        th = np.where(s <= t2, base + early, base + late)
        v_early = (1 + a) - C * (1 + a * np.exp(-(T - t2) / T1)) * np.exp(-s / T1)
        v_late = (1 - a) - C * (1 - a * np.exp(t2 / T1)) * np.exp(-s / T1)
        v = np.where(s <= t2, v_early, v_late)
        return sign * KM * th, sign * KM * v

    # -- solutions ---------------------------------------------------------------------
    def self_oscillation(self, T_max: float = 100.0) -> SelfOscillation:
        """Solve ``Phi(T) = h/(2KM)`` (exact, Fig 2.5).

        Parameters
        ----------
        T_max : float
            Upper end of the half-period search [s].

        Returns
        -------
        SelfOscillation
            The exact self-oscillation (half period ``T`` [s]).

        Raises
        ------
        ValueError
            For ``h = 0`` (the ideal relay has no self-oscillation here: T -> 0) or when
            no root lies in (0, T_max].
        """
        if self.h == 0:
            raise ValueError("self_oscillation: h = 0 gives no self-oscillation of "
                             "K/(s(1+T1 s)) (the frequency equation has only T -> 0)")
        target = self.h / (2 * self.KM)
        Ts = np.geomspace(1e-6 * self.T1, T_max, 4000)
        d = self.Phi(Ts) - target
        idx = np.nonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0]
        if idx.size == 0:
            raise ValueError(f"self_oscillation: no root of Phi(T) = h/(2KM) for {self} "
                             f"with T <= {T_max}")
        k = idx[0]
        T = brentq(lambda x: float(self.Phi(x)) - target, Ts[k], Ts[k + 1], xtol=1e-15,
                   rtol=1e-14)
        return SelfOscillation(self, T)

    def forced(self, A: float, omega: float) -> ForcedOscillation:
        """Fundamental-harmonic forced oscillation at input ``A sin(omega t + phi1)``.

        Parameters
        ----------
        A : float
            Input amplitude [rad].
        omega : float
            Input frequency [rad/s].

        Returns
        -------
        ForcedOscillation
            The solution, input phase ``phi1`` [rad].

        Raises
        ------
        ValueError
            If ``A`` is below the existence threshold ``A_min(omega)`` (2.20).
        """
        T = np.pi / omega
        s = (self.h / 2 - self.KM * float(self.Phi(T))) / A
        if abs(s) > 1:
            raise ValueError(f"forced: no fundamental-harmonic oscillation at A={A}, "
                             f"omega={omega} (A_min = {float(self.A_min(omega)):.6g})")
        return ForcedOscillation(self, T, A, omega, float(np.arcsin(s)))

    def A_min(self, omega: ArrayLike) -> np.ndarray:
        """Input amplitude above which the fundamental oscillation exists (2.20).

        Parameters
        ----------
        omega : array_like
            Input frequency [rad/s], > 0.

        Returns
        -------
        ndarray
            ``A_min`` [rad].
        """
        T = np.pi / np.asarray(omega, dtype=float)
        return np.abs(self.KM * self.Phi(T) - self.h / 2)

    def region_entry(self, A: float, omega: ArrayLike) -> float:
        """Frequency where ``A_min`` first falls through the input amplitude ``A`` on the
        increasing grid ``omega`` (the fundamental harmonic exists above it): bracketed on
        the grid, refined by Brent's method to 1e-13.

        Parameters
        ----------
        A : float
            Input amplitude [rad].
        omega : array_like
            Increasing frequency grid [rad/s], shape (n,).

        Returns
        -------
        float
            The entry frequency [rad/s].

        Raises
        ------
        ValueError
            If ``A_min - A`` does not change sign from + to - on the grid.
        """
        w = np.asarray(omega, dtype=float)
        d = self.A_min(w) - A
        k = np.nonzero((d[:-1] > 0) & (d[1:] <= 0))[0]
        if k.size == 0:
            raise ValueError(f"region_entry: A_min(omega) does not fall through A={A} on "
                             f"omega in [{w[0]:.6g}, {w[-1]:.6g}] for {self}")
        return brentq(lambda x: float(self.A_min(x)) - A, w[k[0]], w[k[0] + 1], xtol=1e-13)

    def forced_phase(self, A: float, omega: ArrayLike) -> np.ndarray:
        """Velocity phase lead ``-(phi1 + phi2)`` (rad): (2.22) read as the velocity lead,
        the only reading under which the phase tends at high omega to a constant above -90
        degrees that grows with F/M, as the text says; nan below the existence boundary.

        Parameters
        ----------
        A : float
            Input amplitude [rad].
        omega : array_like
            Input frequency [rad/s].

        Returns
        -------
        ndarray
            Phase lead [rad].
        """
        w = np.asarray(omega, dtype=float)
        T = np.pi / w
        s = (self.h / 2 - self.KM * self.Phi(T)) / A
        ok = np.abs(s) <= 1
        phi1 = np.arcsin(np.clip(s, -1, 1))
        phi2 = w * self.t2(T)
        return np.where(ok, -(phi1 + phi2), np.nan)


@dataclass(frozen=True)
class SelfOscillation:
    """Exact self-oscillation: half-period ``T``; ``omega0``, ``phi2`` (rad)."""

    servo: RelayServo
    T: float

    @property
    def omega0(self) -> float:
        """Self-oscillation frequency ``pi/T``.

        Returns
        -------
        float
            ``omega0`` [rad/s].
        """
        return np.pi / self.T

    @property
    def t2(self) -> float:
        """Delay of the velocity reversal after the relay switch (2.11).

        Returns
        -------
        float
            ``t2`` [s].
        """
        return float(self.servo.t2(self.T))

    @property
    def phi2(self) -> float:
        """Phase lag ``omega0 t2`` of the output velocity behind the relay output.

        Returns
        -------
        float
            ``phi2`` [rad].
        """
        return self.omega0 * self.t2

    def theta(self, t: ArrayLike) -> np.ndarray:
        """Output ``theta(t)`` of the self-oscillation (2.7)/(2.8).

        Parameters
        ----------
        t : array_like
            Time after the relay's -/+ switch [s].

        Returns
        -------
        numpy.ndarray
            ``theta`` [rad], same shape as ``t``.
        """
        return self.servo.theta(t, self.T)

    def velocity(self, t: ArrayLike) -> np.ndarray:
        """Output velocity ``theta'(t)`` of the self-oscillation (2.9).

        Parameters
        ----------
        t : array_like
            Time after the relay's -/+ switch [s].

        Returns
        -------
        numpy.ndarray
            ``theta'`` [rad/s], same shape as ``t``.
        """
        return self.servo.velocity(t, self.T)


@dataclass(frozen=True)
class ForcedOscillation:
    """Fundamental forced oscillation: input phase ``phi1`` at the relay's -/+ switch."""

    servo: RelayServo
    T: float
    A: float
    omega: float
    phi1: float

    @property
    def t2(self) -> float:
        """Delay of the velocity reversal after the relay switch (2.11).

        Returns
        -------
        float
            ``t2`` [s].
        """
        return float(self.servo.t2(self.T))

    @property
    def phi2(self) -> float:
        """Phase lag ``omega t2`` of the output velocity behind the relay output.

        Returns
        -------
        float
            ``phi2`` [rad].
        """
        return self.omega * self.t2

    def switching_conditions_hold(self, n_points: int = 2001) -> bool:
        """The 2nd and 3rd conditions of (2.15) for this solution: the error
        ``x = r - theta`` decreases at the half period, ``x'(pi/omega) < 0``, and stays above
        ``-h/2`` on ``(0, pi/omega)``, so the relay switches only where assumed.

        Parameters
        ----------
        n_points : int
            Points of ``[0, pi/omega]``; the ``n_points - 2`` interior ones are tested.

        Returns
        -------
        bool
            True when both conditions hold.
        """
        t = np.linspace(0, self.T, n_points)[1:-1]
        x = self.input(t) - self.theta(t)
        dx_T = (self.A * self.omega * np.cos(np.pi + self.phi1)
                - float(self.velocity(self.T * (1 - 1e-12))))
        return bool(dx_T < 0 and np.all(x > -self.servo.h / 2))

    def theta(self, t: ArrayLike) -> np.ndarray:
        """Output ``theta(t)`` of the forced oscillation (2.7)/(2.8).

        Parameters
        ----------
        t : array_like
            Time after the relay's -/+ switch [s].

        Returns
        -------
        numpy.ndarray
            ``theta`` [rad], same shape as ``t``.
        """
        return self.servo.theta(t, self.T)

    def velocity(self, t: ArrayLike) -> np.ndarray:
        """Output velocity ``theta'(t)`` of the forced oscillation (2.21).

        Parameters
        ----------
        t : array_like
            Time after the relay's -/+ switch [s].

        Returns
        -------
        numpy.ndarray
            ``theta'`` [rad/s], same shape as ``t``.
        """
        return self.servo.velocity(t, self.T)

    def input(self, t: ArrayLike) -> np.ndarray:
        """Input ``r(t) = A sin(omega t + phi1)``.

        Parameters
        ----------
        t : array_like
            Time after the relay's -/+ switch [s].

        Returns
        -------
        numpy.ndarray
            ``r`` [rad], same shape as ``t``.
        """
        return self.A * np.sin(self.omega * np.asarray(t, dtype=float) + self.phi1)


# ------------------------------------------------------------------ stability (sec. 4)
# k2/T1 (friction-switching sampler gain) under three readings:
FRICTION_GAIN_RULES = {
    "exact": lambda a: 2 * a / (1 - a),              # exact switching-time linearisation
    "harmonic_mean": lambda a: 2 * a / (1 - a**2),   # (2.28) with (2.53) corrected
    "printed": lambda a: 4 * a / (1 - a**2),         # (2.53) as printed
}


def characteristic_cubic(servo: RelayServo, T: float, rule: str = "printed",
                         A: float = 0.0, omega: float | None = None,
                         phi1: float = 0.0) -> np.ndarray:
    """Coefficients ``a0..a3`` of the characteristic equation (2.55) in ``Z = e^{sT}``.

    ``k1 = 2KM/|x'(T)|`` with ``|x'(T)|`` from (2.52) (``A = 0`` for the
    self-oscillation); ``k2/T1`` from :data:`FRICTION_GAIN_RULES`.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    T : float
        Half period [s].
    rule : str
        A key of :data:`FRICTION_GAIN_RULES`.
    A : float
        Input amplitude [rad] (0: self-oscillation).
    omega : float or None
        Input frequency [rad/s] (None: self-oscillation).
    phi1 : float
        Input phase [rad].

    Returns
    -------
    ndarray
        ``[a0, a1, a2, a3]`` (dimensionless).
    """
    if rule not in FRICTION_GAIN_RULES:
        raise ValueError(f"characteristic_cubic: rule must be one of "
                         f"{sorted(FRICTION_GAIN_RULES)}, got {rule!r}")
    a, KM, T1 = servo.alpha, servo.KM, servo.T1
    d = np.exp(-T / T1)
    b = 2 / ((1 + a) + (1 - a) * d)
    w = np.pi / T if omega is None else omega
    xdot = abs(A * w * np.cos(phi1) + KM * ((1 - a) - 2 * d / (1 + d) * (1 - a * b)))
    k1 = 2 * KM / xdot
    q = FRICTION_GAIN_RULES[rule](a)          # k2/T1
    P = np.polynomial.polynomial
    left = P.polymul(P.polyadd(P.polymul([-1, 1], [-d, 1]), [0, k1 * (1 - d)]), [-d, 1 + q])
    right = k1 * q / b * P.polymul([0, 1], P.polysub([-d, 1], [-d * b, d * b]))
    low_first = P.polysub(left, right)
    return np.asarray(low_first[::-1], dtype=float)


def floquet_roots(servo: RelayServo, T: float, rule: str = "exact", **kwargs) -> np.ndarray:
    """Physical roots of (2.55): the cubic without its spurious root ``Z = d``.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    T : float
        Half period [s].
    rule : str
        A key of :data:`FRICTION_GAIN_RULES`.
    **kwargs
        ``A``, ``omega``, ``phi1`` as in :func:`characteristic_cubic`.

    Returns
    -------
    ndarray
        The two physical roots ``Z`` (complex, dimensionless).
    """
    coeffs = characteristic_cubic(servo, T, rule, **kwargs)
    d = np.exp(-T / servo.T1)
    quad, rem = np.polydiv(coeffs, [1.0, -d])
    if abs(rem[-1]) > 1e-8 * np.max(np.abs(coeffs)):
        raise RuntimeError(f"floquet_roots: Z = d is not a root (remainder {rem[-1]:.3g})")
    return np.roots(quad)


# ------------------------------------------------------- graphical method (sec. 5, n = 1)
def j_functions(servo: RelayServo, omega0: ArrayLike, phi2: ArrayLike, G=None,
                K: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """First-harmonic J1, J2 of (2.69) for the plant ``K G(s)`` (default
    ``G = 1/(s(1+T1 s))``, ``K M = servo.KM``, M = 1).

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    omega0 : array_like
        Oscillation frequency [rad/s].
    phi2 : array_like
        Phase of the velocity reversal [rad].
    G : callable, optional
        Plant frequency response ``G(j omega)`` (default ``1/(s(1+T1 s))``).
    K : float, optional
        Plant gain [rad/s per unit relay output] (default ``servo.KM``).

    Returns
    -------
    (ndarray, ndarray)
        ``J1``, ``J2`` (complex) [rad].
    """
    w = np.asarray(omega0, dtype=float)
    p = np.asarray(phi2, dtype=float)
    if G is None:
        Gj = 1.0 / (1j * w * (1 + 1j * w * servo.T1))
    else:
        Gj = G(1j * w)
    KM = servo.KM if K is None else K
    mag, arg = np.abs(Gj), np.angle(Gj)       # 4-quadrant arg: in (-pi, -pi/2) for 1/(s(1+T1 s))
    a = servo.alpha
    c = 4 * KM / np.pi
    J1 = c * (Gj - a * mag * np.exp(-1j * (p - arg)))
    J2 = (c * (-a * Gj + mag * np.exp(1j * (p + arg)))) / 1j
    return J1, J2


def graphical_j2_phase(servo: RelayServo, omega0: ArrayLike) -> np.ndarray:
    """phi2 on the J2 locus (Im J2 = 0, Re J2 < 0) for ``G = 1/(s(1+T1 s))``.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    omega0 : array_like
        Oscillation frequency [rad/s].

    Returns
    -------
    ndarray
        ``phi2`` [rad].
    """
    th = np.arctan(np.asarray(omega0, dtype=float) * servo.T1)
    return th - np.pi / 2 + np.arccos(servo.alpha * np.sin(th))


def graphical_j1_phase(servo: RelayServo, omega0: ArrayLike) -> np.ndarray:
    """phi2 on the J1 locus (Im J1 = -h/2); nan where it does not exist (and for
    alpha = 0, where the locus is the vertical line omega0 (1 + omega0^2 T1^2) = 8KM/(h pi)).

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    omega0 : array_like
        Oscillation frequency [rad/s].

    Returns
    -------
    ndarray
        ``phi2`` [rad], nan where the locus does not exist.
    """
    w = np.asarray(omega0, dtype=float)
    th = np.arctan(w * servo.T1)
    if servo.alpha == 0:
        return np.full_like(w, np.nan)
    arg = (np.cos(th) - servo.h * np.pi / (8 * servo.KM) * w * np.sqrt(1 + (w * servo.T1) ** 2)
           ) / servo.alpha
    return np.where(np.abs(arg) <= 1, np.arccos(np.clip(arg, -1, 1)) - th, np.nan)


def graphical_self_oscillation(servo: RelayServo, omega_max: float = 100.0
                               ) -> tuple[float, float]:
    """Intersection ``(omega0, phi2)`` of the J1 and J2 loci (the n = 1 graphical solution,
    Fig 2.14 dotted).

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    omega_max : float
        Upper end of the search [rad/s].

    Returns
    -------
    (float, float)
        ``omega0`` [rad/s] and ``phi2`` [rad].
    """
    if servo.alpha == 0:
        # vertical J1 line: omega0 (1 + omega0^2 T1^2) = 8 KM / (h pi)
        rhs = 8 * servo.KM / (servo.h * np.pi)
        w = brentq(lambda x: x * (1 + (x * servo.T1) ** 2) - rhs, 1e-9, omega_max)
        return float(w), float(graphical_j2_phase(servo, w))
    ws = np.geomspace(1e-3, omega_max, 4000)
    diff = graphical_j1_phase(servo, ws) - graphical_j2_phase(servo, ws)
    ok = ~np.isnan(diff)
    idx = np.nonzero(ok[:-1] & ok[1:] & (np.sign(diff[:-1]) != np.sign(diff[1:])))[0]
    if idx.size == 0:
        raise ValueError(f"graphical_self_oscillation: the J1 and J2 loci of {servo} do "
                         "not intersect")
    k = idx[0]
    w = brentq(lambda x: float(graphical_j1_phase(servo, x) - graphical_j2_phase(servo, x)),
               ws[k], ws[k + 1], xtol=1e-13)
    return float(w), float(graphical_j2_phase(servo, w))
