"""Event-driven simulation of linear loops with switching nonlinearities.

The independent check of every closed form in this package. Between events the state
obeys an ODE that depends on a discrete *mode*; sign switches, relay switching (with
hysteresis) and sticking/break-away are located exactly (to the root-finding accuracy of
``solve_ivp``'s event location on the dense output) and the mode is updated there.

:func:`simulate_hybrid` is the generic driver of a :class:`HybridSystem` (an ODE per mode,
guard functions, jump maps, and delayed actions scheduled at future times, which is how a
dead time in front of the relay is simulated). :class:`ServoLoop` is the loop of Hirai's
chapters 1-2: a linear plant in state space with Coulomb friction on one velocity state and
optionally a relay (hysteresis ``h``, dead time ``delay``) in the forward path. Backlash
would be a further mode variable of the same kind (contact / free play).
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["Guard", "HybridSystem", "ServoLoop", "Trajectory", "simulate_hybrid"]


@dataclass(frozen=True)
class Guard:
    """An event function ``g(t, x)`` whose zero crossing in ``direction`` fires ``name``."""

    name: str
    fn: Callable[[float, np.ndarray], float]
    direction: float = 0.0


class HybridSystem(Protocol):
    """What :func:`simulate_hybrid` needs."""

    def rhs(self, t: float, x: np.ndarray, mode: Any) -> np.ndarray:
        """Time derivative of the state in one mode.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : Any
            Current discrete mode.

        Returns
        -------
        numpy.ndarray
            ``dx/dt``, shape (n,).
        """
        ...

    def guards(self, mode: Any) -> Sequence[Guard]:
        """The event functions active in a mode.

        Parameters
        ----------
        mode : Any
            Current discrete mode.

        Returns
        -------
        Sequence[Guard]
            The guards whose zero crossings end the current segment.
        """
        ...

    def jump(self, t: float, x: np.ndarray, mode: Any, name: str
             ) -> tuple[np.ndarray, Any, list[tuple[float, Any]]]:
        """Jump map at a fired guard.

        Parameters
        ----------
        t : float
            Event time [s].
        x : numpy.ndarray
            State at the event, shape (n,).
        mode : Any
            Mode before the event.
        name : str
            Name of the guard that fired.

        Returns
        -------
        tuple
            New state (shape (n,)), new mode, and the actions ``[(time [s], action), ...]`` to
            fire later.
        """
        ...

    def fire(self, t: float, x: np.ndarray, mode: Any, action: Any) -> tuple[np.ndarray, Any]:
        """Apply a scheduled action.

        Parameters
        ----------
        t : float
            Time of the action [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : Any
            Mode before the action.
        action : Any
            The action scheduled by :meth:`jump`.

        Returns
        -------
        tuple
            New state (shape (n,)) and new mode.
        """
        ...


@dataclass
class Trajectory:
    """Piecewise dense solution: segments ``(t0, t1, dense, mode)`` (``dense`` is None in a
    run without dense output) and the events."""

    segments: list[tuple[float, float, Any, Any]] = field(default_factory=list)
    events: list[tuple[float, str, Any, Any]] = field(default_factory=list)

    @property
    def t_end(self) -> float:
        """End time of the last segment.

        Returns
        -------
        float
            Time [s].
        """
        return self.segments[-1][1]

    def event_times(self, name: str, mode_after: Callable[[Any], bool] | None = None
                    ) -> np.ndarray:
        """Times of the events ``name`` (optionally only those leading to a mode).

        Parameters
        ----------
        name : str
            Event name (a guard name, or ``"delayed:<action>"`` for a scheduled action).
        mode_after : callable, optional
            Predicate on the mode after the event; only events where it is true are kept.

        Returns
        -------
        numpy.ndarray
            Event times [s], shape (k,), in order.
        """
        return np.array([t for t, n, _, m in self.events
                         if n == name and (mode_after is None or mode_after(m))])

    def evaluate(self, t: np.ndarray | float) -> np.ndarray:
        """State at the times ``t`` from the dense output of the segments.

        Times outside the simulated interval are clipped to its ends.

        Parameters
        ----------
        t : float or numpy.ndarray
            Times [s], scalar or shape (m,).

        Returns
        -------
        numpy.ndarray
            States, shape (n_state, m) (m = 1 for a scalar ``t``).
        """
        if any(s[2] is None for s in self.segments):
            raise ValueError("Trajectory.evaluate: simulated without dense output "
                             "(simulate_hybrid(..., dense_output=False))")
        t = np.atleast_1d(np.asarray(t, dtype=float))
        starts = np.array([s[0] for s in self.segments])
        idx = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)
        n = self.segments[0][2](self.segments[0][0]).shape[0]
        out = np.empty((n, t.size))
        for k in np.unique(idx):
            sel = idx == k
            t0, t1, dense, _ = self.segments[k]
            out[:, sel] = dense(np.clip(t[sel], t0, t1)).reshape(n, -1)
        return out

    def mode_at(self, t: float) -> Any:
        """Mode of the segment that contains the time ``t``.

        Parameters
        ----------
        t : float
            Time [s].

        Returns
        -------
        Any
            The mode (for :class:`ServoLoop`, a :class:`LoopMode`).

        Raises
        ------
        ValueError
            If ``t`` lies outside the simulated interval.
        """
        for t0, t1, _, mode in self.segments:
            if t0 <= t <= t1:
                return mode
        raise ValueError(f"t = {t} outside the simulated interval")


class _Constant:
    """Dense output of a zero-length segment."""

    def __init__(self, x: np.ndarray):
        self.x = np.asarray(x, dtype=float)

    def __call__(self, t):
        t = np.asarray(t)
        return self.x if t.ndim == 0 else np.repeat(self.x[:, None], t.size, axis=1)


def simulate_hybrid(system: HybridSystem, x0: Sequence[float], mode0: Any, t_end: float,
                    t0: float = 0.0, rtol: float = 1e-10, atol: float = 1e-12,
                    max_step: float = np.inf, method: str = "DOP853",
                    max_events: int = 100_000, dense_output: bool = True) -> Trajectory:
    """Integrate a hybrid system from ``t0`` to ``t_end``, handling every event exactly.

    Each segment is one ``solve_ivp`` call with terminal guards; at the first guard that
    fires the jump map gives the new state and mode. Scheduled actions (from jumps) end a
    segment at their time.

    Parameters
    ----------
    system : HybridSystem
        The ODE per mode, guards, jump map and scheduled actions.
    x0 : sequence of float
        Initial state, shape (n,).
    mode0 : Any
        Initial mode.
    t_end : float
        End time [s].
    t0 : float
        Start time [s].
    rtol, atol : float
        Relative and absolute tolerances of ``solve_ivp``.
    max_step : float
        Largest integrator step [s].
    method : str
        ``solve_ivp`` method (one with dense output).
    max_events : int
        Largest number of events before the run is refused.
    dense_output : bool
        Keep the dense output of every segment (needed by :meth:`Trajectory.evaluate`).
        Without it the segments hold ``None``; the steps, events and segment times are the
        same (the event location builds the interpolant of the step it needs either way).

    Returns
    -------
    Trajectory
        The dense segments and the events.

    Raises
    ------
    RuntimeError
        When the integrator fails or events accumulate (more than ``max_events``, e.g.
        relay chattering in a sliding mode), naming the time and mode.
    """
    x = np.asarray(x0, dtype=float)
    mode, t = mode0, float(t0)
    traj = Trajectory()
    pending: list[tuple[float, int, Any]] = []
    counter = 0
    while t < t_end:
        t_stop = min(t_end, pending[0][0]) if pending else t_end
        guards = list(system.guards(mode))
        events = []
        for g in guards:
            def ev(tt, xx, *_args, _g=g):
                return _g.fn(tt, xx)
            ev.terminal = True
            ev.direction = g.direction
            events.append(ev)
        if t_stop > t:
            sol = solve_ivp(system.rhs, (t, t_stop), x, method=method, rtol=rtol, atol=atol,
                            max_step=max_step, events=events or None,
                            dense_output=dense_output, args=(mode,))
            if sol.status == -1:
                raise RuntimeError(f"simulate_hybrid: solver failed at t={t:.6g} in mode "
                                   f"{mode}: {sol.message}")
            traj.segments.append((t, float(sol.t[-1]), sol.sol, mode))
            t_new, x_new = float(sol.t[-1]), sol.y[:, -1]
        else:
            sol, t_new, x_new = None, t, x
        fired = None
        if sol is not None and sol.status == 1:
            for k, te in enumerate(sol.t_events):
                if te.size:
                    fired = k
                    t_new, x_new = float(te[0]), sol.y_events[k][0]
                    break
        x, t = np.array(x_new, dtype=float), t_new
        if fired is not None:
            name = guards[fired].name
            x, new_mode, scheduled = system.jump(t, x, mode, name)
            traj.events.append((t, name, mode, new_mode))
            mode = new_mode
            for t_fire, action in scheduled:
                counter += 1
                heapq.heappush(pending, (t_fire, counter, action))
        while pending and pending[0][0] <= t + 1e-15:
            _, _, action = heapq.heappop(pending)
            x, new_mode = system.fire(t, x, mode, action)
            traj.events.append((t, f"delayed:{action}", mode, new_mode))
            mode = new_mode
        if len(traj.events) > max_events:
            raise RuntimeError(f"simulate_hybrid: more than {max_events} events by t={t:.6g} "
                               f"(mode {mode}); chattering or a sliding mode?")
    if not traj.segments:
        traj.segments.append((t, t, _Constant(x), mode))
    return traj


@dataclass(frozen=True)
class LoopMode:
    """Friction sign ``s`` (+1, -1, 0 = stuck) and relay state (logical and applied)."""

    s: int
    relay: int = 1
    applied: int = 1


class ServoLoop:
    """Linear plant with Coulomb friction on a velocity state and an optional relay.

    ``dx/dt = A x + b_r r(t) + b_u u - Ff * s * e_v`` where ``u`` is the relay output
    (+-M, switched when ``e = r(t) - c_e x`` rises through ``+h/2`` / falls through
    ``-h/2``, applied ``delay`` later) or, without relay (``b_u is None``), absent.
    Friction acts on state ``iv`` (the velocity, in its derivative's units) with magnitude
    ``Ff``; at ``v = 0`` the loop sticks while the friction-free acceleration ``g`` satisfies
    ``|g| <= Ff`` and breaks away when ``|g| = Ff`` (static = Coulomb friction).

    Parameters
    ----------
    A, b_r : array_like
        Plant matrix and input vector of the reference ``r``.
    r : callable
        Reference ``r(t)``.
    iv : int or None
        Index of the velocity state carrying the friction (None: no friction).
    Ff : float
        Friction magnitude in units of ``dv/dt`` (>= 0).
    b_u, c_e, M, h, delay : optional
        Relay: input vector of its output, output row of ``e = r - c_e x``, output level,
        hysteresis width (switching at +-h/2) and dead time between switching and output.
    """

    def __init__(self, A, b_r, r: Callable[[float], float], iv: int, Ff: float,
                 b_u=None, c_e=None, M: float = 1.0, h: float = 0.0, delay: float = 0.0):
        self.A = np.asarray(A, dtype=float)
        self.b_r = np.asarray(b_r, dtype=float)
        self.r = r
        self.iv = None if iv is None else int(iv)
        if Ff < 0:
            raise ValueError(f"ServoLoop: friction Ff must be >= 0, got {Ff}")
        self.Ff = float(Ff)
        self.has_relay = b_u is not None
        if self.has_relay:
            if c_e is None:
                raise ValueError("ServoLoop: a relay needs c_e (e = r - c_e x)")
            if h < 0 or delay < 0 or M <= 0:
                raise ValueError(f"ServoLoop: need M > 0, h >= 0, delay >= 0; got M={M}, "
                                 f"h={h}, delay={delay}")
        self.b_u = None if b_u is None else np.asarray(b_u, dtype=float)
        self.c_e = None if c_e is None else np.asarray(c_e, dtype=float)
        self.M, self.h, self.delay = float(M), float(h), float(delay)

    # -- pieces -----------------------------------------------------------------------
    def _free(self, t: float, x: np.ndarray, mode: LoopMode) -> np.ndarray:
        dx = self.A @ x + self.b_r * self.r(t)
        if self.has_relay:
            dx = dx + self.b_u * (self.M * mode.applied)
        return dx

    def drive(self, t: float, x: np.ndarray, mode: LoopMode) -> float:
        """Friction-free acceleration of the velocity state.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : LoopMode
            Current mode (its applied relay output enters the drive).

        Returns
        -------
        float
            ``dv/dt`` without friction, in the units of the velocity state per second.
        """
        return float(self._free(t, x, mode)[self.iv])

    def error(self, t: float, x: np.ndarray) -> float:
        """Relay input ``e = r(t) - c_e x``.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).

        Returns
        -------
        float
            The error, in the units of the reference ``r``.
        """
        return float(self.r(t) - self.c_e @ x)

    def rhs(self, t: float, x: np.ndarray, mode: LoopMode) -> np.ndarray:
        """Time derivative of the state: the free dynamics minus the friction of the mode
        (zero acceleration of the velocity state while stuck).

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : LoopMode
            Friction sign and relay state.

        Returns
        -------
        numpy.ndarray
            ``dx/dt``, shape (n,).
        """
        dx = self._free(t, x, mode)
        if self.iv is None:
            return dx
        if mode.s == 0:
            dx[self.iv] = 0.0  # static friction balances the drive exactly
        else:
            dx[self.iv] -= self.Ff * mode.s
        return dx

    def guards(self, mode: LoopMode) -> list[Guard]:
        """Events of a mode: velocity reversal (``v0``) while sliding, break-away
        (``break+``/``break-``) while stuck, and the relay switching (``relay+``/``relay-``) at
        ``e = +-h/2``.

        Parameters
        ----------
        mode : LoopMode
            Current mode.

        Returns
        -------
        list of Guard
            The active guards.
        """
        iv, Ff = self.iv, self.Ff
        out = []
        if iv is None:
            pass
        elif mode.s != 0:
            out.append(Guard("v0", lambda t, x: x[iv], -float(mode.s)))
        else:
            out.append(Guard("break+", lambda t, x: self.drive(t, x, mode) - Ff, 1.0))
            out.append(Guard("break-", lambda t, x: self.drive(t, x, mode) + Ff, -1.0))
        if self.has_relay:
            half = self.h / 2.0
            if mode.relay < 0:
                out.append(Guard("relay+", lambda t, x: self.error(t, x) - half, 1.0))
            else:
                out.append(Guard("relay-", lambda t, x: self.error(t, x) + half, -1.0))
        return out

    def _slip_sign(self, t: float, x: np.ndarray, mode: LoopMode) -> int:
        if self.iv is None:
            return 1
        g = self.drive(t, x, mode)
        if g > self.Ff:
            return 1
        if g < -self.Ff:
            return -1
        return 0

    def jump(self, t, x, mode: LoopMode, name: str):
        """New state and mode at the event ``name``; with a dead time the switched
        relay output is scheduled ``delay`` later.

        Parameters
        ----------
        t : float
            Event time [s].
        x : numpy.ndarray
            State at the event, shape (n,).
        mode : LoopMode
            Mode before the event.
        name : str
            One of ``v0``, ``break+``, ``break-``, ``relay+``, ``relay-``.

        Returns
        -------
        tuple
            State (shape (n,), the velocity set to exactly 0 at ``v0``), new :class:`LoopMode`
            and the scheduled ``[(time [s], relay output +-1)]``.

        Raises
        ------
        ValueError
            For an unknown event name.
        """
        x = np.array(x, dtype=float)
        scheduled: list[tuple[float, Any]] = []
        if name == "v0":
            x[self.iv] = 0.0
            mode = LoopMode(self._slip_sign(t, x, mode), mode.relay, mode.applied)
        elif name in ("break+", "break-"):
            mode = LoopMode(1 if name == "break+" else -1, mode.relay, mode.applied)
        elif name in ("relay+", "relay-"):
            new = 1 if name == "relay+" else -1
            if self.delay > 0:
                scheduled.append((t + self.delay, new))
                mode = LoopMode(mode.s, new, mode.applied)
            else:
                mode = LoopMode(mode.s, new, new)
            if mode.s == 0:  # the relay step may break a stuck output loose at once
                mode = LoopMode(self._slip_sign(t, x, mode), mode.relay, mode.applied)
        else:
            raise ValueError(f"ServoLoop.jump: unknown event {name!r}")
        return x, mode, scheduled

    def fire(self, t, x, mode: LoopMode, action: int):
        """Apply a delayed relay output; a stuck loop may break away at once.

        Parameters
        ----------
        t : float
            Time [s].
        x : numpy.ndarray
            State, shape (n,).
        mode : LoopMode
            Mode before the action.
        action : int
            The relay output that becomes applied (+1 or -1).

        Returns
        -------
        tuple
            State (a copy, shape (n,)) and new :class:`LoopMode`.
        """
        mode = LoopMode(mode.s, mode.relay, int(action))
        if mode.s == 0:
            mode = LoopMode(self._slip_sign(t, x, mode), mode.relay, mode.applied)
        return np.array(x, dtype=float), mode

    def simulate(self, x0: Sequence[float], t_end: float, s0: int = 0, relay0: int = 1,
                 **kwargs) -> Trajectory:
        """Run :func:`simulate_hybrid` from ``x0``.

        Outside the hysteresis band the initial relay state is set by the error; at rest
        (``s0 = 0`` and zero velocity) the initial friction sign is decided by the drive.

        Parameters
        ----------
        x0 : sequence of float
            Initial state, shape (n,).
        t_end : float
            End time [s].
        s0 : int
            Initial friction sign (+1, -1, 0 = at rest).
        relay0 : int
            Initial relay state (+1 or -1) inside the hysteresis band.
        **kwargs
            Passed to :func:`simulate_hybrid` (``rtol``, ``atol``, ``max_step``, ...).

        Returns
        -------
        Trajectory
            The simulated trajectory.
        """
        x0 = np.asarray(x0, dtype=float)
        if self.has_relay:
            # outside the hysteresis band the relay state is fixed by the input
            e0 = self.error(0.0, x0)
            relay0 = 1 if e0 > self.h / 2 else -1 if e0 < -self.h / 2 else relay0
        mode = LoopMode(int(s0), int(relay0), int(relay0))
        if self.iv is None:
            mode = LoopMode(1, mode.relay, mode.applied)
        elif mode.s == 0 and x0[self.iv] == 0.0:
            mode = LoopMode(self._slip_sign(0.0, x0, mode), mode.relay, mode.applied)
        elif mode.s == 0:
            mode = LoopMode(int(np.sign(x0[self.iv])), mode.relay, mode.applied)
        return simulate_hybrid(self, x0, mode, t_end, **kwargs)
