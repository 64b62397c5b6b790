"""Simulators with a dead time in the loop (Hirai ch. 3), the independent checks.

* :func:`simulate_friction_dde`: the delay equation (3.3) with Coulomb stick-slip,
  ``eps'' + 2 zeta eps' + eps(tau - L) + fk sgn eps' = 0``, by fixed-step trapezoidal
  integration with a history (ring) buffer of ``L/dt`` samples. :mod:`.simulate` cannot
  carry a history, hence this module. It is vectorised over parameter sets (one column per
  set); one set runs the same steps on Python floats, much faster, and stops as soon as
  its verdict is final, which is how :func:`friction_thresholds` runs its grids.
* :class:`TransitRelayLoop`: the relay of Part B, whose output drops to 0 at the switching
  instant and reaches the new level a dead time later. It extends
  :class:`~.simulate.ServoLoop` (whose ``delay`` keeps the old output during the transfer)
  and runs on the exact event-driven :func:`~.simulate.simulate_hybrid`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from .deadtime import RelayDeadTime
from .simulate import LoopMode, ServoLoop, Trajectory

__all__ = ["TransitRelayLoop", "dde_grows", "dwells_after", "friction_threshold",
           "friction_thresholds", "locks_to_input", "relay_delay_loop", "relay_delay_response",
           "reversal_extrema", "simulate_friction_dde", "sustains_oscillation",
           "switching_frequency", "switching_times"]


def _delay_steps(L: np.ndarray, dt: float) -> tuple[np.ndarray, float]:
    """Ring-buffer lengths ``n = round(L/dt)`` (>= 1) and the one step ``h = L/n`` they share.

    Raises
    ------
    ValueError
        If the delays do not give one common step (``L/n`` differs between the columns).
    """
    n = np.maximum(1, np.rint(L / dt).astype(int))
    hs = np.unique(L / n)
    if hs.size != 1:
        raise ValueError(f"simulate_friction_dde: the delays L = {np.unique(L).tolist()} give "
                         f"different steps L/round(L/dt) = {hs.tolist()} at dt = {dt}; "
                         "simulate them in separate calls")
    return n, float(hs[0])


def simulate_friction_dde(zeta: ArrayLike, L: ArrayLike, fk: ArrayLike, eps0: ArrayLike,
                          tau_end: float, dt: float = 1e-3, record_every: int = 0,
                          grow_factor: float = 10.0) -> dict[str, np.ndarray]:
    """Integrate (3.3) from the constant history ``eps = eps0, eps' = 0`` on ``[-L, 0]``.

    Trapezoidal rule on ``v' = -eps(tau - L) - 2 zeta v - fk s`` (second order); when
    ``v`` changes sign inside a step the column sticks if ``|eps(tau - L)| <= fk`` (L1215)
    and otherwise continues with the friction sign switched at the (linearly located)
    crossing; a stuck column restarts with the sign of the drive when the delayed error
    leaves the band. ``zeta``, ``L``, ``fk``, ``eps0`` broadcast to one shape
    (the parameter sets, one column each, integrated together); ``dt`` is adjusted so
    that ``L/dt`` is an integer, and all columns must then share that step.

    Parameters
    ----------
    zeta : array_like
        Damping ratio of the normalised loop (dimensionless).
    L : array_like
        Dead time, normalised ``L = omega0 L'`` (dimensionless time), > 0.
    fk : array_like
        Coulomb friction over gain ``F/K`` (units of ``eps``), >= 0.
    eps0 : array_like
        Initial (constant history) error (rad, or any unit of ``eps``).
    tau_end : float
        End of the run (dimensionless time ``tau = omega0 t``), > 0.
    dt : float
        Requested step (dimensionless time), > 0.
    record_every : int
        Record ``tau, eps, eps'`` every this many steps (0: no record).
    grow_factor : float
        A column has grown once ``|eps| > grow_factor |eps0|``.

    Returns
    -------
    dict
        ``eps``, ``v`` (final), ``stuck`` (final), ``grown`` (``|eps|`` exceeded
        ``grow_factor * |eps0|``), ``tau_stick`` (last time a column stuck, nan if never),
        ``dt`` (the step used) and, with ``record_every = k > 0``, ``tau_rec``,
        ``eps_rec``, ``v_rec`` every k steps. Without a record the run ends early once
        every column has grown or has stuck for longer than its dead time (final).

    Raises
    ------
    ValueError
        If ``L``, ``tau_end`` or ``dt`` is not positive, ``fk`` is negative, or the
        columns' delays give different steps.
    """
    L_arr = np.asarray(L, dtype=float)
    if np.any(L_arr <= 0) or tau_end <= 0 or dt <= 0:
        raise ValueError(f"simulate_friction_dde: need L > 0, tau_end > 0, dt > 0; got "
                         f"L={L}, tau_end={tau_end}, dt={dt}")
    z, f, e0, L_b = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                          for a in (zeta, fk, eps0, L_arr)))
    if np.any(f < 0):
        raise ValueError("simulate_friction_dde: fk must be >= 0")
    n, h = _delay_steps(L_b, dt)
    if z.shape == ():   # one parameter set: the same steps on Python floats (faster)
        return _simulate_one(float(z), float(L_b), float(f), float(e0), int(n), h, tau_end,
                             record_every, grow_factor)
    ring = _Ring(n, -e0)   # holds -eps: the drive -eps(tau - L) is read directly
    shape = z.shape
    # loop constants (the same values the step formulas would form each step)
    damp_old, damp_new, hf = 1 - z * h, 1 + z * h, h * f
    two_hf, grow_at = 2 * h * f, grow_factor * np.abs(e0)
    e, v = e0.copy(), np.zeros(shape)
    stuck = np.abs(e0) <= f
    grown = np.zeros(shape, bool)
    tau_stick = np.where(stuck, 0.0, np.nan)
    recs: tuple[list, list, list] = ([0.0], [e.copy()], [v.copy()])
    steps = int(np.ceil(tau_end / h))
    u1 = ring.get(1)
    for k in range(steps):
        # -eps(tau - L), the sample n steps back (last step's u1: its slot is rewritten
        # only at the next put), and -eps(tau + h - L), known since h <= L
        u0, u1 = u1, ring.get(k + 2)
        moving, sv = v != 0, np.sign(v)
        s = np.where(moving, sv, np.sign(u0))
        v1 = (v * damp_old + h / 2 * (u0 + u1) - hf * s) / damp_new
        au1 = np.abs(u1)
        start = stuck & (au1 > f)                 # break-away
        reverse = (~stuck) & moving & (np.sign(v1) != sv)
        # v = 0 at the fraction th of the step: friction acts with the new sign after it
        th = np.where(reverse, v / np.where(reverse, v - v1, 1.0), 1.0)
        holds = reverse & (au1 <= f)
        v1 = np.where(holds, 0.0, np.where(reverse, v1 + two_hf * s * (1 - th), v1))
        stays = stuck & ~start
        stuck_now = stays | holds
        v1 = np.where(stays, 0.0, v1)
        tau_stick = np.where(stuck_now & ~stuck, (k + 1) * h, tau_stick)
        e = e + h / 2 * (v + v1)
        v, stuck = v1, stuck_now
        grown |= np.abs(e) > grow_at
        ring.put(k + 1, -e)
        if record_every and (k + 1) % record_every == 0:
            recs[0].append((k + 1) * h)
            recs[1].append(e.copy())
            recs[2].append(v.copy())
        elif not record_every and k % 500 == 0:
            # stuck for longer than L means the whole history is inside the band: final
            final = grown | (stuck & ((k + 1) * h - tau_stick > L_b))
            if final.all():
                break
    out = {"eps": e, "v": v, "stuck": stuck, "grown": grown, "tau_stick": tau_stick,
           "dt": np.float64(h)}
    if record_every:
        out.update(tau_rec=np.asarray(recs[0]), eps_rec=np.asarray(recs[1]),
                   v_rec=np.asarray(recs[2]))
    return out


def _sign(x: float) -> float:
    """``np.sign`` of one float (0.0 for either zero, nan for nan)."""
    return 1.0 if x > 0 else -1.0 if x < 0 else 0.0 if x == 0 else x


def _simulate_one(z: float, L: float, f: float, e0: float, n: int, h: float, tau_end: float,
                  record_every: int, grow_factor: float) -> dict[str, np.ndarray]:
    """:func:`simulate_friction_dde` of one parameter set: every step as in the
    vectorised loop (the same IEEE operations in the same order, so the same numbers),
    on Python floats. A stuck step (``v = 0``) that stays stuck computes no velocity;
    the history is a list of ``-eps`` from ``tau = -L`` on (sample ``k + 1`` is the
    delayed one of step ``k``)."""
    history = [-e0] * (n + 1)   # -eps at tau = -L .. 0, then one sample per step
    append = history.append
    damp_old, damp_new, hf = 1 - z * h, 1 + z * h, h * f
    two_hf, grow_at, half_h = 2 * h * f, grow_factor * abs(e0), h / 2
    e, v = e0, 0.0
    stuck = abs(e0) <= f
    grown = False
    tau_stick = 0.0 if stuck else float("nan")
    recs: tuple[list, list, list] = ([0.0], [e], [v])
    u1 = history[0]
    for k in range(int(np.ceil(tau_end / h))):
        # -eps(tau - L) (last step's u1) and -eps(tau + h - L)
        u0, u1 = u1, history[k + 1]
        if stuck:   # v = 0
            if abs(u1) <= f:
                v1 = 0.0
            else:   # break-away with the sign of the drive
                s = _sign(u0)
                v1 = (v * damp_old + half_h * (u0 + u1) - hf * s) / damp_new
                stuck = False
        else:
            # friction sign: the velocity's, the drive's at rest (np.sign: nan stays nan)
            s = 1.0 if v > 0 else -1.0 if v < 0 else _sign(u0) if v == 0 else v
            v1 = (v * damp_old + half_h * (u0 + u1) - hf * s) / damp_new
            if v != 0 and not v1 * s > 0:
                # v reverses (reaches 0) inside the step: it holds, or friction acts with
                # the new sign after
                if abs(u1) <= f:
                    v1 = 0.0
                    stuck = True
                    tau_stick = (k + 1) * h
                else:
                    v1 = v1 + two_hf * s * (1 - v / (v - v1))
        e = e + half_h * (v + v1)
        v = v1
        grown = grown or abs(e) > grow_at
        append(-e)
        if record_every and (k + 1) % record_every == 0:
            recs[0].append((k + 1) * h)
            recs[1].append(e)
            recs[2].append(v)
        elif not record_every and k % 500 == 0 and (grown or (stuck and (k + 1) * h
                                                              - tau_stick > L)):
            break
    out = {"eps": np.asarray(e), "v": np.asarray(v), "stuck": np.asarray(stuck),
           "grown": np.asarray(grown), "tau_stick": np.asarray(tau_stick), "dt": np.float64(h)}
    if record_every:
        out.update(tau_rec=np.asarray(recs[0]), eps_rec=np.asarray(recs[1]),
                   v_rec=np.asarray(recs[2]))
    return out


class _Ring:
    """History of the last ``n + 1`` samples (``tau - L .. tau``), one ring per column
    (one shared ring index when every column has the same ``n``), initially ``e0``."""

    def __init__(self, n: np.ndarray, e0: np.ndarray):
        self.uniform = bool(np.all(n == n.flat[0]))
        self.size = n.flat[0] + 1 if self.uniform else (n + 1).ravel()
        self.shape = e0.shape
        self.buf = np.broadcast_to(e0, (int(np.max(n)) + 1,) + e0.shape).copy()
        if not self.uniform:
            self.buf = self.buf.reshape(self.buf.shape[0], -1)
            self.cols = np.arange(self.buf.shape[1])

    def get(self, k: int) -> np.ndarray:
        if self.uniform:
            return self.buf[k % self.size]
        return self.buf[k % self.size, self.cols].reshape(self.shape)

    def put(self, k: int, e: np.ndarray) -> None:
        if self.uniform:
            self.buf[k % self.size] = e
        else:
            self.buf[k % self.size, self.cols] = e.ravel()


def friction_thresholds(cases: Sequence[tuple[float, float, float]], fk_max: ArrayLike,
                        n_grid: int = 24, n_pass: int = 2, tau_end: float = 200.0,
                        dt: float = 2e-3) -> list[float]:
    """Smallest ``F/K`` for which the step response (3.3) sticks for good, for each case
    ``(zeta, L, eps0)`` (the ○ points of Figs 3.5, 3.6): successive grids of ``n_grid``
    values on ``[0, fk_max]``, each refining the bracket between the first settling value
    and the one before it. Every grid value is integrated on its own (the one-set path of
    :func:`simulate_friction_dde`), so each run stops as soon as its verdict is final; the
    verdicts are those of one vectorised run over the grid. A pass runs its grid from the
    low end up to the first settling value only (and the top end, which must settle), and
    the bracket ends of the previous pass are not run again.

    Parameters
    ----------
    cases : sequence of (float, float, float)
        ``(zeta, L, eps0)``: damping ratio, normalised dead time, initial error.
    fk_max : array_like
        Upper end of the first grid of ``F/K`` (units of ``eps``), one or one per case.
    n_grid, n_pass : int
        Grid size and number of passes: resolution ``fk_max / (n_grid - 1)^n_pass``.
    tau_end, dt : float
        Length and step of every run (dimensionless time ``tau = omega0 t``).

    Returns
    -------
    list of float
        The threshold ``F/K`` of each case, the middle of its last bracket.

    Raises
    ------
    RuntimeError
        If a response does not settle at ``fk_max`` or already settles at the lower
        bracket end 0, naming the parameters.
    """
    hi = np.broadcast_to(np.asarray(fk_max, dtype=float), (len(cases),)).astype(float)
    return [_threshold(z, L, e0, top, n_grid, n_pass, tau_end, dt)
            for (z, L, e0), top in zip(cases, hi, strict=True)]


def _threshold(zeta: float, L: float, eps0: float, fk_max: float, n_grid: int, n_pass: int,
               tau_end: float, dt: float) -> float:
    """The grid search of :func:`friction_thresholds` for one case."""
    verdicts: dict[float, bool] = {}   # a bracket end is the same run in the next pass

    def settles(fk: float) -> bool:
        if fk not in verdicts:
            verdicts[fk] = _settles(zeta, L, fk, eps0, tau_end, dt)
        return verdicts[fk]

    lo, hi = 0.0, fk_max
    for _ in range(n_pass):
        grid = np.linspace(lo, hi, n_grid)
        if settles(float(grid[0])) or not settles(float(grid[-1])):
            raise RuntimeError(
                f"friction_threshold: no bracket on [{lo}, {hi}] for zeta={zeta}, L={L}, "
                f"eps0={eps0} (settled at ends: {settles(float(grid[0]))}, "
                f"{settles(float(grid[-1]))})")
        i = next(k for k, fk in enumerate(grid) if settles(float(fk)))
        lo, hi = grid[i - 1], grid[i]
    return 0.5 * (lo + hi)


def _settles(zeta: float, L: float, fk: float, eps0: float, tau_end: float, dt: float
             ) -> bool:
    """Whether the response (3.3) sticks for good without having grown."""
    r = simulate_friction_dde(zeta, L, fk, eps0, tau_end, dt)
    return bool(r["stuck"] and not r["grown"])


def friction_threshold(zeta: float, L: float, eps0: float, fk_max: float = 1.0,
                       n_grid: int = 24, n_pass: int = 2, tau_end: float = 200.0,
                       dt: float = 2e-3) -> float:
    """:func:`friction_thresholds` of the one case ``(zeta, L, eps0)``.

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).
    L : float
        Normalised dead time ``omega0 L'`` (dimensionless).
    eps0 : float
        Initial error (units of ``eps``).
    fk_max : float
        Upper end of the first grid of ``F/K``.
    n_grid, n_pass : int
        Grid size and number of passes.
    tau_end, dt : float
        Length and step of every run (dimensionless time).

    Returns
    -------
    float
        The threshold ``F/K`` (units of ``eps``).

    Raises
    ------
    RuntimeError
        If the response does not settle at ``fk_max`` or already settles at 0.
    """
    return friction_thresholds([(zeta, L, eps0)], fk_max, n_grid, n_pass, tau_end, dt)[0]


class TransitRelayLoop(ServoLoop):
    """:class:`ServoLoop` whose relay output is 0 while switching (Hirai Fig 3.14): at the
    zero crossing of the error the output drops to 0 and the new level is applied
    ``delay`` later; a crossing during the transfer restarts it (the stale action is
    ignored)."""

    def jump(self, t, x, mode: LoopMode, name: str):
        """At a relay switching the output drops to 0 and the new level is scheduled
        ``delay`` later (a stuck output may break away at once); other events as
        :meth:`ServoLoop.jump`.

        Parameters
        ----------
        t : float
            Event time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : LoopMode
            Mode before the event.
        name : str
            Event name.

        Returns
        -------
        tuple
            State, new :class:`LoopMode` and the scheduled ``[(time [s], relay output)]``.
        """
        if name not in ("relay+", "relay-") or self.delay <= 0:
            return super().jump(t, x, mode, name)
        new = 1 if name == "relay+" else -1
        mode = LoopMode(mode.s, new, 0)
        if mode.s == 0:
            mode = LoopMode(self._slip_sign(t, x, mode), mode.relay, mode.applied)
        return np.array(x, dtype=float), mode, [(t + self.delay, new)]

    def fire(self, t, x, mode: LoopMode, action: int):
        """Apply the scheduled relay output unless the relay has switched again meanwhile
        (the stale action is ignored).

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : LoopMode
            Mode before the action.
        action : int
            The scheduled relay output (+1 or -1).

        Returns
        -------
        tuple
            State (a copy, shape (n,)) and new :class:`LoopMode`.
        """
        if int(action) != mode.relay:
            return np.array(x, dtype=float), mode
        return super().fire(t, x, mode, action)


def relay_delay_loop(KM: float, T1: float, L: float, alpha: float,
                     r: Callable[[float], float] | None = None) -> TransitRelayLoop:
    """Relay servo of Part B (M = 1): ``T1 theta'' + theta' = KM (u - alpha sgn theta')``,
    ``x = r - theta``, relay transfer time ``L``; state ``(theta, theta')``.

    Parameters
    ----------
    KM : float
        Loop gain [rad/s].
    T1 : float
        Motor time constant [s].
    L : float
        Relay transfer dead time [s].
    alpha : float
        ``F/M`` (dimensionless).
    r : callable, optional
        Input ``r(t)`` [rad] (default 0).

    Returns
    -------
    TransitRelayLoop
        The loop, time in seconds.
    """
    return TransitRelayLoop([[0.0, 1.0], [0.0, -1.0 / T1]], [0.0, 0.0],
                            r if r is not None else (lambda t: 0.0), iv=1,
                            Ff=KM * alpha / T1, b_u=[0.0, KM / T1], c_e=[1.0, 0.0], M=1.0,
                            h=0.0, delay=L)


def switching_times(traj: Trajectory, upward: bool | None = None) -> np.ndarray:
    """Instants of the error zero crossings (relay switchings); ``upward=True`` only the
    upward ones (output -M -> 0, frame-A origins).

    Parameters
    ----------
    traj : Trajectory
        A simulated relay loop.
    upward : bool or None
        None: both directions; True: upward only; False: downward only.

    Returns
    -------
    ndarray
        Switching instants (time units of the loop).
    """
    names = {None: ("relay+", "relay-"), True: ("relay+",), False: ("relay-",)}[upward]
    return np.array([t for t, n, _, _ in traj.events if n in names])


def relay_delay_response(servo: RelayDeadTime, A: float, omega: float, x0: ArrayLike,
                         t_end: float, rtol: float = 1e-10, atol: float = 1e-12,
                         dense_output: bool = True) -> tuple[Trajectory, np.ndarray]:
    """Event-driven response of the Part B relay servo to ``r = A sin(omega t)``.

    Parameters
    ----------
    servo : RelayDeadTime
        ``KM`` [rad/s], ``T1`` [s], transfer dead time ``L`` [s], ``alpha = F/M``.
    A : float
        Input amplitude [rad] (0: the autonomous loop).
    omega : float
        Input frequency [rad/s].
    x0 : array_like
        Initial state ``(theta [rad], theta' [rad/s])``.
    t_end : float
        End of the run [s].
    rtol, atol : float
        Integrator tolerances.
    dense_output : bool
        Keep the dense output (for ``Trajectory.evaluate``); the events are the same
        without it.

    Returns
    -------
    (Trajectory, ndarray)
        The trajectory and its upward switching instants [s] (the frame-A origins).
    """
    loop = relay_delay_loop(servo.KM, servo.T1, servo.L, servo.alpha,
                            lambda t: A * np.sin(omega * t))
    traj = loop.simulate(x0, t_end, rtol=rtol, atol=atol, dense_output=dense_output)
    return traj, switching_times(traj, upward=True)


def switching_frequency(sw: np.ndarray, n: int = 3) -> float:
    """Oscillation frequency [rad/s] from the mean of the last ``n`` intervals between the
    switching instants ``sw`` [s] of one direction.

    Parameters
    ----------
    sw : ndarray
        Switching instants [s], at least ``n + 1``.
    n : int
        Number of intervals averaged.

    Returns
    -------
    float
        Frequency [rad/s].
    """
    return float(2 * np.pi / np.mean(np.diff(sw[-(n + 1):])))


def locks_to_input(servo: RelayDeadTime, A: float, omega: float, t_end: float = 10.0,
                   rel_tol: float = 1e-4) -> bool:
    """Whether the response from rest locks to the input period: the last five upward
    switching intervals equal ``2 pi/omega`` to ``rel_tol`` (unlocked responses deviate
    by 1e-2 or more, locked ones converge geometrically, 1e-5 after 10 s at 1.1 A_min).

    Parameters
    ----------
    servo : RelayDeadTime
        The relay servo with switching dead time.
    A, omega : float
        Input amplitude [rad] and frequency [rad/s].
    t_end : float
        Length of the run [s].
    rel_tol : float
        Relative tolerance on the switching intervals.

    Returns
    -------
    bool
        True when locked (False also when fewer than seven switchings occurred).
    """
    _, sw = relay_delay_response(servo, A, omega, [0.0, 0.0], t_end, dense_output=False)
    if sw.size < 7:
        return False
    return bool(np.all(np.abs(np.diff(sw[-6:]) * omega / (2 * np.pi) - 1) < rel_tol))


def sustains_oscillation(servo: RelayDeadTime, theta0: float, t_end: float, v_min: float
                         ) -> bool:
    """Whether the autonomous relay servo (``A = 0``) started at ``theta = theta0`` [rad]
    still oscillates at ``t_end`` [s]: ``max |theta'|`` over the last second is at least
    ``v_min`` [rad/s] (a decaying motion sticks: ``theta' -> 0``).

    Parameters
    ----------
    servo : RelayDeadTime
        The relay servo with switching dead time.
    theta0 : float
        Initial output [rad] (``theta' = 0``).
    t_end : float
        Length of the run [s], > 1.
    v_min : float
        Velocity threshold [rad/s].

    Returns
    -------
    bool
        True when still oscillating.
    """
    traj, _ = relay_delay_response(servo, 0.0, 1.0, [theta0, 0.0], t_end)
    v = traj.evaluate(np.linspace(t_end - 1.0, t_end, 2001))[1]
    return bool(np.max(np.abs(v)) >= v_min)


def dwells_after(traj: Trajectory, t_from: float) -> bool:
    """Whether the trajectory has a friction-stuck segment (``theta' = 0``, longer than
    1e-9 s) starting after ``t_from`` [s].

    Parameters
    ----------
    traj : Trajectory
        A simulated loop with Coulomb friction.
    t_from : float
        Only segments starting after this instant [s] count.

    Returns
    -------
    bool
        True when such a stuck segment exists.
    """
    return any(m.s == 0 and t1 - t0 > 1e-9 and t0 > t_from for t0, t1, _, m in traj.segments)


def dde_grows(zeta: float, L: float, fk: float, eps0: float, tau_end: float,
              dt: float = 1e-3) -> bool:
    """Whether the stick-slip response (3.3) from the step ``eps0`` grows: the largest
    ``|eps|`` over the last third of ``[0, tau_end]`` exceeds the largest over the first
    third (arguments as :func:`simulate_friction_dde`).

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).
    L : float
        Normalised dead time (dimensionless), > 0.
    fk : float
        ``F/K`` (units of ``eps``), >= 0.
    eps0 : float
        Step (units of ``eps``).
    tau_end : float
        Length of the run (normalised time).
    dt : float
        Integration step (normalised time).

    Returns
    -------
    bool
        True when the response grows.
    """
    r = simulate_friction_dde(zeta, L, fk, eps0, tau_end, dt, record_every=10)
    tau, x = r["tau_rec"], np.abs(r["eps_rec"])
    return bool(np.max(x[tau > 2 * tau_end / 3]) > np.max(x[tau < tau_end / 3]))


def reversal_extrema(tau: np.ndarray, x: np.ndarray, v: np.ndarray, tau_min: float = 0.5
                     ) -> list[tuple[float, float]]:
    """Extrema ``(tau, x)`` of a sampled record where the velocity ``v`` changes sign
    after ``tau_min`` (the trivial start point excluded): ``tau`` by linear
    interpolation of ``v`` between the samples, ``x`` by the parabola through the
    extremum (``x`` changes by O(h^2) there).

    Parameters
    ----------
    tau, x, v : ndarray
        Sample times, positions and velocities (any consistent units).
    tau_min : float
        Sign changes at or before this time are ignored.

    Returns
    -------
    list of (float, float)
        ``(tau, x)`` of each extremum, in time order.
    """
    i = np.nonzero((np.sign(v[:-1]) != np.sign(v[1:])) & (v[1:] != 0) & (tau[1:] > tau_min))[0]
    out = []
    for k in i:
        f = v[k] / (v[k] - v[k + 1]) if v[k] != v[k + 1] else 0.0
        h = tau[k + 1] - tau[k]
        # x(tau) ~ x_k + v_k s + a s^2/2 with a = (v_{k+1} - v_k)/h, extremum at s = f h
        a = (v[k + 1] - v[k]) / h
        out.append((float(tau[k] + f * h), float(x[k] + v[k] * f * h + 0.5 * a * (f * h) ** 2)))
    return out
