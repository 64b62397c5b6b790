"""Event-driven simulation of the hybrid systems of Hirai's chapters 4-5, on
:func:`~servorepro.nonlinear.simulate.simulate_hybrid` (the independent check of
:mod:`.backlash` and :mod:`.friction_backlash`).

* :class:`RelayBacklashLoop` - relay (hysteresis ``h``, switching dead time ``L`` with zero
  output during the transfer, Fig 4.10) + motor ``K/(s(1+T1 s))`` + massless backlash.
* :class:`FrictionBacklashLoop` - chapter 5 section 3 normalised (``T1 = b = 1``):
  ``z'' + z' = k(x - c sgn z')`` with stiction, ``x = r - theta``, massless backlash.
* :class:`InertialBacklashLoop` - chapter 5 section 2: motor and load with plastic impact,
  integrated numerically instead of by the closed forms.

The backlash is a mode: in contact on the upper face (``theta = z - b``, ``+1``), on the
lower face (``theta = z + b``, ``-1``) or free (``0``, ``theta`` held). Contact is lost
when the driving velocity reverses and regained when the play is used up.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .fourier import fundamental_coefficient, period_grid
from .simulate import Guard, Trajectory, simulate_hybrid

__all__ = ["CycleApproach", "FrictionBacklashLoop", "InertialBacklashLoop",
           "RelayBacklashLoop", "cycle_approach", "fundamental", "is_period_one",
           "square_wave_motor", "stop_onset", "switch_frequency"]

SIM = {"rtol": 1e-10, "atol": 1e-12}


@dataclass(frozen=True)
class _Mode:
    relay: int = -1      # last commanded relay sign (relay loops) / friction sign (ch. 5)
    applied: int = -1    # relay output actually applied (0 during the dead time)
    contact: int = 0     # backlash: +1 upper face, -1 lower face, 0 free


def _contact_guards(b: float, contact: int, iz: int, iv: int, ith: int) -> list[Guard]:
    if b == 0:
        return []
    if contact == 1:
        return [Guard("release", lambda t, x: x[iv], -1.0)]
    if contact == -1:
        return [Guard("release", lambda t, x: x[iv], 1.0)]
    return [Guard("engage+", lambda t, x: x[iz] - x[ith] - b, 1.0),
            Guard("engage-", lambda t, x: x[iz] - x[ith] + b, -1.0)]


def _contact_jump(name: str, mode: _Mode) -> _Mode:
    if name == "release":
        return replace(mode, contact=0)
    return replace(mode, contact=1 if name == "engage+" else -1)


class RelayBacklashLoop:
    """Relay servo with backlash (Fig 4.1); state ``[z, z', theta]``.

    Parameters
    ----------
    KM, T1 : float
        Motor gain times relay level [rad/s], and motor time constant [s] (> 0).
    b, h, L : float
        Backlash half-width [rad], relay hysteresis [rad] (switching at ``x = +-h/2``)
        and switching dead time [s] (output 0 for ``L`` after each switching), all >= 0.
    r : callable, optional
        Input ``r(t)`` [rad] of ``t`` [s] (default 0: self-oscillation).
    """

    def __init__(self, KM: float, T1: float, b: float = 0.0, h: float = 0.0,
                 L: float = 0.0, r: Callable[[float], float] | None = None):
        if not KM > 0 or not T1 > 0 or b < 0 or h < 0 or L < 0:
            raise ValueError(f"RelayBacklashLoop: need KM, T1 > 0 and b, h, L >= 0; got "
                             f"KM={KM}, T1={T1}, b={b}, h={h}, L={L}")
        self.KM, self.T1, self.b, self.h, self.L = KM, T1, b, h, L
        self.r = r or (lambda t: 0.0)

    def error(self, t: float, x: np.ndarray) -> float:
        """Relay input ``x = r(t) - theta``.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,).

        Returns
        -------
        float
            The error [rad].
        """
        return self.r(t) - x[2]

    def rhs(self, t, x, mode: _Mode):
        """Motor ``T1 z'' + z' = KM u`` with the applied relay output ``u``; the load
        follows the motor while the backlash is in contact and is held while it is free.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,).
        mode : _Mode
            Relay (or friction sign), applied output and backlash contact.

        Returns
        -------
        numpy.ndarray
            ``dx/dt``, same shape as ``x``.
        """
        v = x[1]
        engaged = self.b == 0 or mode.contact != 0
        return np.array([v, (self.KM * mode.applied - v) / self.T1, v if engaged else 0.0])

    def guards(self, mode: _Mode):
        """Backlash contact events and the next relay switching at ``x = +-h/2``.

        Parameters
        ----------
        mode : _Mode
            Current mode.

        Returns
        -------
        list of Guard
            The active guards.
        """
        half = self.h / 2
        out = _contact_guards(self.b, mode.contact, 0, 1, 2)
        if mode.relay < 0:
            out.append(Guard("relay+", lambda t, x: self.error(t, x) - half, 1.0))
        else:
            out.append(Guard("relay-", lambda t, x: self.error(t, x) + half, -1.0))
        return out

    def jump(self, t, x, mode: _Mode, name: str):
        """Relay switching (with a dead time the output is 0 until ``L`` later) or a change
        of the backlash contact.

        Parameters
        ----------
        t : float
            Event time [s].
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,).
        mode : _Mode
            Mode before the event.
        name : str
            ``relay+``, ``relay-``, ``release``, ``engage+`` or ``engage-``.

        Returns
        -------
        tuple
            State, new mode and the scheduled actions ``[(time, action)]``.
        """
        if name in ("relay+", "relay-"):
            new = 1 if name == "relay+" else -1
            if self.L > 0:  # contact transfer: output zero for L (Fig 4.10)
                return x, replace(mode, relay=new, applied=0), [(t + self.L, new)]
            return x, replace(mode, relay=new, applied=new), []
        return x, _contact_jump(name, mode), []

    def fire(self, t, x, mode: _Mode, action: int):
        """Apply the relay output switched ``L`` earlier, unless the relay has switched back
        meanwhile.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,).
        mode : _Mode
            Mode before the action.
        action : int
            The scheduled action.

        Returns
        -------
        tuple
            State and new mode.
        """
        return x, replace(mode, applied=int(action) if action == mode.relay else mode.applied)

    def simulate(self, z0: float, theta0: float, t_end: float, v0: float = 0.0,
                 **kwargs: Any) -> Trajectory:
        """Simulate from ``z0, z'0 = v0, theta0``; the relay state follows the initial
        error, the backlash starts free unless ``b = 0``.

        Parameters
        ----------
        z0, theta0 : float
            Initial motor and load positions [rad], ``|z0 - theta0| <= b``.
        t_end : float
            End time [s].
        v0 : float
            Initial motor velocity [rad/s].
        **kwargs
            Passed to :func:`~servorepro.nonlinear.simulate.simulate_hybrid` (tolerances
            default to rtol 1e-10, atol 1e-12, max_step ``min(T1, 0.05)`` s).

        Returns
        -------
        Trajectory
            States ``[z, z', theta]`` and the events (``relay+``, ``relay-``, contact).
        """
        if abs(z0 - theta0) > self.b + 1e-12:
            raise ValueError(f"|z0 - theta0| = {abs(z0 - theta0)} exceeds the play b={self.b}")
        s = 1 if self.error(0.0, np.array([z0, v0, theta0])) > 0 else -1
        mode = _Mode(s, s, 0)
        opts = {**SIM, "max_step": min(self.T1, 0.05), **kwargs}
        return simulate_hybrid(self, [z0, v0, theta0], mode, t_end, **opts)


class FrictionBacklashLoop:
    """Chapter 5 section 3 loop (Fig 5.6) normalised by ``T1 = 1``, ``b = 1``; state
    ``[z, z', theta]``; ``k = K K1 T1``, ``c = F/(K b)``.

    ``z'' + z' = k (x - c s)`` with ``s = sgn z'``; at ``z' = 0`` the motor sticks while
    ``|x| <= c`` (static = Coulomb friction) and breaks away when ``|x| = c``.

    Parameters
    ----------
    k : float
        Loop gain ``K K1 T1`` (dimensionless, > 0).
    c : float
        Friction ``F/(K b)`` (dimensionless, >= 0).
    r : callable, optional
        Input ``r(t)`` in units of ``b`` (default 0: self-oscillation).
    """

    def __init__(self, k: float, c: float, r: Callable[[float], float] | None = None):
        if not k > 0 or c < 0:
            raise ValueError(f"FrictionBacklashLoop: need k > 0, c >= 0; got k={k}, c={c}")
        self.k, self.c, self.b = k, c, 1.0
        self.r = r or (lambda t: 0.0)

    def error(self, t, x) -> float:
        """Input of the loop ``x = r(t) - theta``.

        Parameters
        ----------
        t : float
            Time (units of ``T1``).
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,) (units of ``b``).

        Returns
        -------
        float
            The error (units of ``b``).
        """
        return self.r(t) - x[2]

    def rhs(self, t, x, mode: _Mode):
        """``z'' + z' = k (x - c s)`` while sliding (``s = mode.relay``), zero acceleration
        while stuck; the load follows the motor in contact.

        Parameters
        ----------
        t : float
            Time (units of ``T1``).
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,) (units of ``b``).
        mode : _Mode
            Relay (or friction sign), applied output and backlash contact.

        Returns
        -------
        numpy.ndarray
            ``dx/dt``, same shape as ``x``.
        """
        v = x[1]
        acc = 0.0 if mode.relay == 0 else self.k * (self.error(t, x) - self.c * mode.relay) - v
        return np.array([v, acc, v if mode.contact != 0 else 0.0])

    def guards(self, mode: _Mode):
        # the velocity reversal (v0) also releases the backlash: one event for both
        """Engagement of the free backlash, and the velocity reversal (``v0``, which also
        releases the backlash) while sliding or the break-away while stuck.

        Parameters
        ----------
        mode : _Mode
            Current mode.

        Returns
        -------
        list of Guard
            The active guards.
        """
        out = _contact_guards(self.b, 0, 0, 1, 2) if mode.contact == 0 else []
        if mode.relay == 0:
            out.append(Guard("break+", lambda t, x: self.error(t, x) - self.c, 1.0))
            out.append(Guard("break-", lambda t, x: self.error(t, x) + self.c, -1.0))
        else:
            out.append(Guard("v0", lambda t, x: x[1], -float(mode.relay)))
        return out

    def _slip(self, t, x) -> int:
        e = self.error(t, x)
        return 1 if e > self.c else -1 if e < -self.c else 0

    def jump(self, t, x, mode: _Mode, name: str):
        """Velocity reversal (stick or slide on, backlash free), break-away or engagement.

        Parameters
        ----------
        t : float
            Event time (units of ``T1``).
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,) (units of ``b``).
        mode : _Mode
            Mode before the event.
        name : str
            ``v0``, ``break+``, ``break-``, ``engage+`` or ``engage-``.

        Returns
        -------
        tuple
            State, new mode and the scheduled actions ``[(time, action)]``.
        """
        x = np.array(x, dtype=float)
        if name == "v0":
            x[1] = 0.0
            mode = replace(mode, relay=self._slip(t, x), contact=0)
            return x, mode, []
        if name in ("break+", "break-"):
            return x, replace(mode, relay=1 if name == "break+" else -1), []
        return x, _contact_jump(name, mode), []

    def fire(self, t, x, mode, action):  # pragma: no cover - no delayed actions
        """No delayed actions: state and mode unchanged.

        Parameters
        ----------
        t : float
            Time (units of ``T1``).
        x : numpy.ndarray
            State ``[z, z', theta]``, shape (3,) (units of ``b``).
        mode : _Mode
            Mode before the action.
        action : int
            The scheduled action.

        Returns
        -------
        tuple
            State and new mode.
        """
        return x, mode

    def simulate(self, z0: float, theta0: float, t_end: float, **kwargs: Any) -> Trajectory:
        """Simulate from rest at ``z0`` with the backlash free at ``theta0``.

        Parameters
        ----------
        z0, theta0 : float
            Initial motor and load positions (units of ``b = 1``).
        t_end : float
            End time (units of ``T1 = 1``).
        **kwargs
            Passed to :func:`~servorepro.nonlinear.simulate.simulate_hybrid`.

        Returns
        -------
        Trajectory
            States ``[z, z', theta]`` and the events.
        """
        x0 = np.array([z0, 0.0, theta0])
        mode = _Mode(self._slip(0.0, x0), 0, 0)
        opts = {**SIM, "max_step": 0.2, **kwargs}
        return simulate_hybrid(self, x0, mode, t_end, **opts)


class InertialBacklashLoop:
    """Chapter 5 section 2 (Fig 5.1), dimensionless, integrated numerically; state
    ``[theta_M, theta_M', theta_L, theta_L']``. Mode ``relay`` = motion direction
    (0 at rest), ``contact`` = engaged (+-1, the face) or separated (0).

    Parameters
    ----------
    p : InertialBacklash
        The dimensionless parameters
        (:class:`~servorepro.nonlinear.friction_backlash.InertialBacklash`).
    """

    def __init__(self, p):
        self.p = p

    def rhs(self, t, x, mode: _Mode):
        """Motor alone while separated ((5.4), the load at rest); motor and load as one
        body while engaged ((5.12)); nothing moves at rest.

        Parameters
        ----------
        t : float
            Dimensionless time ``tau``.
        x : numpy.ndarray
            State ``[theta_M, theta_M', theta_L, theta_L']``, shape (4,).
        mode : _Mode
            Relay (or friction sign), applied output and backlash contact.

        Returns
        -------
        numpy.ndarray
            ``dx/dt``, same shape as ``x``.
        """
        p = self.p
        if mode.relay == 0:
            return np.zeros(4)
        if mode.contact == 0:  # separated: the load rests, the motor runs alone ((5.4))
            c = p.separated_force(x[2])
            return np.array([x[1], c - 2 * p.zeta_M * x[1], 0.0, 0.0])
        d = mode.relay  # engaged ((5.12)): theta_L = theta_M - d theta_B/2
        acc = -x[0] - 2 * p.zeta * x[1] + d * (p.theta_B / 2 - p.F_over_K)
        return np.array([x[1], acc, x[1], acc])

    def guards(self, mode: _Mode):
        """The impact on the backlash face while separated, the motor stop while engaged;
        none at rest.

        Parameters
        ----------
        mode : _Mode
            Current mode.

        Returns
        -------
        list of Guard
            The active guards.
        """
        p = self.p
        if mode.relay == 0:
            return []
        if mode.contact == 0:
            d = mode.relay
            return [Guard("impact", lambda t, x: (x[0] - x[2] - d * p.theta_B / 2) * d, 1.0)]
        return [Guard("stop", lambda t, x: x[1], -float(mode.relay))]

    def jump(self, t, x, mode: _Mode, name: str):
        """Plastic impact ((5.20): common velocity ``theta_M' / (1 + m)``) or stop (rest, or
        a reversal when the load is past the static-friction limit).

        Parameters
        ----------
        t : float
            Event time (dimensionless).
        x : numpy.ndarray
            State ``[theta_M, theta_M', theta_L, theta_L']``, shape (4,).
        mode : _Mode
            Mode before the event.
        name : str
            ``impact`` or ``stop``.

        Returns
        -------
        tuple
            State, new mode and the scheduled actions ``[(time, action)]``.
        """
        p = self.p
        x = np.array(x, dtype=float)
        if name == "impact":  # plastic impact, (5.20)
            v = x[1] / (1 + p.m)
            x[1] = x[3] = v
            return x, replace(mode, contact=mode.relay), []
        d = mode.relay
        x[1] = x[3] = 0.0
        thL = x[2]
        if np.sign(thL) == d and abs(thL) > p.FM_over_K:
            return x, _Mode(-d, 0, 0), []
        return x, _Mode(0, 0, 0), []

    def fire(self, t, x, mode, action):  # pragma: no cover - no delayed actions
        """No delayed actions: state and mode unchanged.

        Parameters
        ----------
        t : float
            Dimensionless time.
        x : numpy.ndarray
            State ``[theta_M, theta_M', theta_L, theta_L']``, shape (4,).
        mode : _Mode
            Mode before the action.
        action : int
            The scheduled action.

        Returns
        -------
        tuple
            State and new mode.
        """
        return x, mode

    def simulate(self, theta_L0: float, t_end: float, **kwargs: Any) -> Trajectory:
        """Simulate from rest, load at ``theta_L0``, motor on the face it has just pushed.

        Parameters
        ----------
        theta_L0 : float
            Initial load angle (dimensionless, as ``theta_B``).
        t_end : float
            End of the dimensionless time ``tau``.
        **kwargs
            Passed to :func:`~servorepro.nonlinear.simulate.simulate_hybrid`.

        Returns
        -------
        Trajectory
            States ``[theta_M, theta_M', theta_L, theta_L']`` and the events (``impact``,
            ``stop``).
        """
        p = self.p
        x0 = [theta_L0 + np.sign(theta_L0) * p.theta_B / 2, 0.0, theta_L0, 0.0]
        moving = abs(theta_L0) > p.FM_over_K
        mode = _Mode(-int(np.sign(theta_L0)) if moving else 0, 0, 0)
        opts = {**SIM, "max_step": 0.1, **kwargs}
        return simulate_hybrid(self, x0, mode, t_end, **opts)


def switch_frequency(traj: Trajectory, name: str, t_from: float) -> float:
    """Angular frequency from the mean interval between events ``name`` after ``t_from``.

    Parameters
    ----------
    traj : Trajectory
        A simulated trajectory.
    name : str
        Event name (e.g. ``"relay+"``).
    t_from : float
        Events before this time are discarded (the transient) [s].

    Returns
    -------
    float
        ``2 pi / mean interval`` [rad/s].

    Raises
    ------
    RuntimeError
        With fewer than 3 such events (no sustained oscillation).
    """
    t = traj.event_times(name)
    t = t[t >= t_from]
    if t.size < 3:
        raise RuntimeError(f"switch_frequency: fewer than 3 '{name}' events after "
                           f"t={t_from}; no sustained oscillation")
    return float(2 * np.pi / np.mean(np.diff(t)))


def fundamental(traj: Trajectory, index: int, t0: float, period: float,
                n_periods: int = 1, n: int = 4096) -> complex:
    """Complex amplitude ``c`` of the fundamental of state ``index`` over whole periods
    from ``t0`` (signal ``~ Re(c e^{j w (t - t0)})``), by the trapezoidal rule on the
    dense output (:func:`servorepro.nonlinear.fourier.fundamental_coefficient`).

    Parameters
    ----------
    traj : Trajectory
        A simulated trajectory covering ``[t0, t0 + n_periods period]``.
    index : int
        State index.
    t0 : float
        Start and phase origin [s].
    period : float
        Period [s] (> 0).
    n_periods : int
        Whole periods analysed.
    n : int
        Samples per period.

    Returns
    -------
    complex
        ``c`` in the unit of the state.
    """
    t = period_grid(t0, n_periods * period, n * n_periods)
    return fundamental_coefficient(traj.evaluate(t)[index], t, 2 * np.pi / period, t0)


def is_period_one(KM: float, T1: float, b: float, h: float, L: float, A: float,
                  omega: float, n_transient: int = 40, n_check: int = 10) -> bool:
    """Does ``r = A sin(omega t)`` force a period-1 (fundamental-harmonic) response?

    Simulates :class:`RelayBacklashLoop` from rest for ``n_transient`` input periods and
    tests the next ``n_check``: exactly two relay switchings per period, their phases
    modulo the period in two clusters of spread < 0.01 period.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    b : float
        Backlash half-width [rad] (>= 0).
    h : float
        Relay hysteresis width [rad] (>= 0).
    L : float
        Switching dead time [s] (>= 0).
    A : float
        Input amplitude [rad].
    omega : float
        Input angular frequency [rad/s] (> 0).
    n_transient : int
        Input periods discarded.
    n_check : int
        Input periods tested.

    Returns
    -------
    bool
        True for a period-1 response.
    """
    P = 2 * np.pi / omega
    loop = RelayBacklashLoop(KM, T1, b, h, L, r=lambda t: A * np.sin(omega * t))
    t_end = (n_transient + n_check) * P
    traj = loop.simulate(0.0, 0.0, t_end, dense_output=False)
    t = np.array([te for te, name, _, _ in traj.events if name.startswith("relay")])
    t = t[t >= n_transient * P]
    if t.size != 2 * n_check:
        return False
    phase = (t / P) % 1.0
    for cluster in (phase[0::2], phase[1::2]):
        spread = np.angle(np.exp(2j * np.pi * (cluster - cluster[0]))) / (2 * np.pi)
        if np.ptp(spread) >= 0.01:
            return False
    return True


@dataclass(frozen=True)
class CycleApproach:
    """Self-oscillation of :class:`RelayBacklashLoop` from rest at ``z = theta = start``.

    ``peaks[k]`` is ``max |z|`` between the ``k``-th and ``(k+1)``-th relay switchings
    (``peaks[0]``: from ``t = 0`` to the first switching, i.e. the initial swing);
    ``periods[k]`` the interval between consecutive same-direction switchings.
    """

    start: float
    peaks: np.ndarray
    periods: np.ndarray

    def settled(self, n_last: int) -> tuple[float, float]:
        """Mean ``(omega, peak)`` over the last ``n_last`` periods.

        Parameters
        ----------
        n_last : int
            Periods averaged.

        Returns
        -------
        tuple of float
            ``omega`` [rad/s] and ``peak`` [rad]; nan if fewer periods were simulated.
        """
        if self.periods.size < n_last or self.peaks.size < 2 * n_last + 1:
            return float("nan"), float("nan")
        return (float(2 * np.pi / np.mean(self.periods[-n_last:])),
                float(np.mean(self.peaks[-2 * n_last:])))

    def deviation(self, n_last: int, omega: float, peak: float) -> float:
        """Largest relative deviation of the last ``n_last`` periods (and their ``2 n_last``
        half-cycle peaks) from a cycle ``(omega, peak)``.

        Parameters
        ----------
        n_last : int
            Periods compared.
        omega : float
            Angular frequency of the cycle [rad/s].
        peak : float
            Peak ``max |z|`` of the cycle [rad].

        Returns
        -------
        float
            Dimensionless deviation; ``inf`` if not sustained.
        """
        if self.periods.size < n_last or self.peaks.size < 2 * n_last + 1:
            return float("inf")
        dw = np.abs(2 * np.pi / self.periods[-n_last:] - omega) / omega
        dp = np.abs(self.peaks[-2 * n_last:] - peak) / peak
        return float(max(dw.max(), dp.max()))


def _evaluator(traj: Trajectory) -> Callable[[np.ndarray | float], np.ndarray]:
    """``traj.evaluate`` with the segment starts and the state size found once (the same
    values: one dense-output call per segment touched, on the clipped times)."""
    segments = traj.segments
    starts = np.array([s[0] for s in segments])
    n = segments[0][2](segments[0][0]).shape[0]

    def evaluate(t: np.ndarray | float) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        idx = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)
        out = np.empty((n, t.size))
        for k in np.unique(idx):
            sel = idx == k
            t0, t1, dense, _ = segments[k]
            out[:, sel] = dense(np.clip(t[sel], t0, t1)).reshape(n, -1)
        return out

    return evaluate


def _abs_position(traj: Trajectory) -> Callable[[float], float]:
    """``|z(t)|`` at one time: the segment and the dense-output call of
    :func:`_evaluator` without its array handling (the same value, less overhead)."""
    segments = traj.segments
    starts = [s[0] for s in segments]
    last = len(segments) - 1

    def absz(t: float) -> float:
        t0, t1, dense, _ = segments[min(max(bisect_right(starts, t) - 1, 0), last)]
        return abs(float(dense(min(max(t, t0), t1))[0]))

    return absz


def cycle_approach(KM: float, T1: float, b: float, h: float, L: float, start: float,
                   t_end: float, n_grid: int = 200) -> CycleApproach:
    """Simulate the self-oscillating loop (``r = 0``) from rest at ``z = theta = start``
    (backlash centred) to ``t_end`` and record the swing peaks and periods.

    Each peak is the maximum of ``|z|`` on ``n_grid`` points of the dense output per half
    cycle, refined by a bounded scalar search. Runs started inside and outside a limit cycle
    show whether it attracts them.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    b : float
        Backlash half-width [rad] (>= 0).
    h : float
        Relay hysteresis width [rad] (>= 0).
    L : float
        Switching dead time [s] (>= 0).
    start : float
        Initial position of motor and load [rad].
    t_end : float
        Simulated time [s] (> 0).
    n_grid : int
        Grid points per half cycle (>= 10).

    Returns
    -------
    CycleApproach
        The peaks [rad] and periods [s].
    """
    if not t_end > 0 or n_grid < 10:
        raise ValueError(f"cycle_approach: need t_end > 0, n_grid >= 10; got t_end={t_end}, "
                         f"n_grid={n_grid}")
    from scipy.optimize import minimize_scalar

    traj = RelayBacklashLoop(KM, T1, b, h, L).simulate(start, start, t_end)
    t_sw = np.array([t for t, name, _, _ in traj.events if name.startswith("relay")])
    edges = np.concatenate([[0.0], t_sw, [traj.t_end]])
    absz = _abs_position(traj)
    # the grids of all half cycles in one dense-output pass (values point by point)
    grids = np.linspace(edges[:-2], edges[1:-1], n_grid, axis=1)
    z_grids = np.abs(_evaluator(traj)(grids.ravel())[0]).reshape(grids.shape)
    peaks = []
    for tg, zg in zip(grids, z_grids, strict=True):
        i = int(np.argmax(zg))
        if 0 < i < n_grid - 1:  # refine the interior maximum on the dense output
            opt = minimize_scalar(lambda t: -absz(t), bounds=(tg[i - 1], tg[i + 1]),
                                  method="bounded", options={"xatol": 1e-12})
            peaks.append(max(float(zg[i]), -float(opt.fun)))
        else:
            peaks.append(float(zg[i]))
    up = traj.event_times("relay+")
    return CycleApproach(float(start), np.array(peaks), np.diff(up) if up.size else
                         np.zeros(0))


def square_wave_motor(KM: float, T1: float, omega: float, n_periods: int = 20,
                      n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    """Motor position ``T1 z'' + z' = KM u`` driven from rest by the square wave
    ``u = +1`` on ``[0, T)``, ``-1`` on ``[T, 2T)``; the last period, by ``solve_ivp``
    half-period by half-period.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    omega : float
        Square-wave angular frequency [rad/s], ``T = pi/omega``.
    n_periods : int
        Periods simulated from rest.
    n : int
        Output samples per half period.

    Returns
    -------
    t : numpy.ndarray
        Instants in ``[0, 2T]`` [s].
    z : numpy.ndarray
        Position [rad], made zero-mean (the start-up leaves a constant offset).
    """
    from scipy.integrate import solve_ivp

    T = np.pi / omega
    x = np.zeros(2)
    for k in range(2 * n_periods - 2):
        u = 1.0 if k % 2 == 0 else -1.0
        x = solve_ivp(lambda t, y, u=u: [y[1], (KM * u - y[1]) / T1], (0, T), x,
                      method="DOP853", **SIM).y[:, -1]
    t_out, z_out = [], []
    for k, u in enumerate((1.0, -1.0)):
        ts = np.linspace(0, T, n)
        sol = solve_ivp(lambda t, y, u=u: [y[1], (KM * u - y[1]) / T1], (0, T), x,
                        method="DOP853", t_eval=ts, **SIM)
        t_out.append(ts + k * T)
        z_out.append(sol.y[0])
        x = sol.y[:, -1]
    # zero-mean: the integrator's drift from the start-up is a constant offset
    z = np.concatenate(z_out)
    return np.concatenate(t_out), z - 0.5 * (z.max() + z.min())


def stop_onset(u: float, f_lo: float, f_hi: float, n_bisect: int = 8,
               n_periods: int = 30) -> tuple[float, float]:
    """Bracket of the friction ``F/KA`` at which the motor alone, ``z'' + z' = sin(u t) -
    f sgn z'`` (``T1 = 1``, stiction), starts to stick in steady state.

    Parameters
    ----------
    u : float
        Normalised angular frequency ``omega T1`` (dimensionless, > 0).
    f_lo, f_hi : float
        Initial bracket of ``F/KA`` (dimensionless): no sticking at ``f_lo``, sticking at
        ``f_hi``.
    n_bisect : int
        Bisection steps.
    n_periods : int
        Simulated input periods per trial (the last 4 are inspected).

    Returns
    -------
    tuple of float
        The final bracket ``(f_lo, f_hi)``.

    Raises
    ------
    RuntimeError
        When the initial bracket does not bracket the onset.
    """
    from .loops import stuck_fraction
    from .simulate import ServoLoop

    P = 2 * np.pi / u

    def sticks(f: float) -> bool:
        loop = ServoLoop([[0.0, 1.0], [0.0, -1.0]], [0.0, 1.0], lambda t: np.sin(u * t),
                         iv=1, Ff=f)
        traj = loop.simulate([0.0, 0.0], n_periods * P, max_step=P / 20, dense_output=False,
                             **SIM)
        return stuck_fraction(traj, (n_periods - 4) * P) > 1e-9

    if sticks(f_lo) or not sticks(f_hi):
        raise RuntimeError(f"stop_onset: [{f_lo}, {f_hi}] does not bracket the onset at "
                           f"u={u}")
    for _ in range(n_bisect):
        mid = 0.5 * (f_lo + f_hi)
        if sticks(mid):
            f_hi = mid
        else:
            f_lo = mid
    return f_lo, f_hi
