"""Reference solver: one case at a time with scipy, the hydraulic lock handled exactly.

Each segment between two lock crossings is integrated on a fixed branch ``s`` (so the
right-hand side is smooth there) with ``scipy.integrate.solve_ivp``. A *signed* event
``s X - eps |Y|`` ends the segment just before the valve passes null (an ``|X| - eps``
event is missed when a step straddles zero); :func:`.model.lock_crossing` carries the state
across and the next segment starts on the other branch. Under ``"relief_clip"`` a relief
valve open through ``X = 0`` (:func:`relief_open`) makes the right-hand side continuous
there: the segment only changes branch, ``V`` keeps its value, and the largest ``Y`` is
then also sought where ``V`` turns, on the dense output. Peaks of ``|P|`` are located by an
bounded maximisation on the dense output around each large step-point maximum, not
from step points alone: the acceleration jumps
at the lock and has sharp maxima near it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from .model import (
    SoftServo,
    initial_state,
    jacobian,
    lock_crossing,
    pressure,
    rhs,
    valve_input,
)


class SolverError(RuntimeError):
    """A solver did not finish; the message names the parameters and the solver status."""



@dataclass
class Outcome:
    """Result of one braking transient (non-dimensional).

    ``G = max |d^2Y/dT^2|``, ``delta_Y = max(0, max Y)`` (overshoot), ``T_G`` the time of
    G, ``max_abs_P = C_L G`` (``> 1``: a chamber below zero pressure, outside the report's
    assumption iv), ``valid = max_abs_P <= 1``, ``max_abs_Z`` (``> 1``: the valve
    re-saturates), ``n_locks`` lock crossings, ``T_end`` the time the amplitude fell below
    the stop level (``settled``) or the time limit.
    """

    G: float
    delta_Y: float
    T_G: float
    max_abs_P: float
    valid: bool
    max_abs_Z: float
    n_locks: int
    T_end: float
    settled: bool


@dataclass
class Trajectory:
    """Sampled time history (for figures): columns T, Y, V, X, Z, P, dV/dT."""

    T: list = field(default_factory=list)
    Y: list = field(default_factory=list)
    V: list = field(default_factory=list)
    X: list = field(default_factory=list)

    def arrays(self, servo: SoftServo) -> dict[str, np.ndarray]:
        """The samples as arrays, with the derived columns.

        Parameters
        ----------
        servo : SoftServo
            The parameters the trajectory was computed with (for Z, P and the clip).

        Returns
        -------
        dict of ndarray
            ``T, Y, V, X, Z, P, A`` (non-dimensional time, state, valve input, load
            pressure and acceleration ``A = P / C_L``); ``P`` is NaN where ``X = 0``.
        """
        T, Y, V, X = (np.concatenate(a) if a else np.empty(0)
                      for a in (self.T, self.Y, self.V, self.X))
        clip = servo.treatment == "relief_clip"
        with np.errstate(divide="ignore", invalid="ignore"):
            P = np.where(X != 0, pressure(V, X, np.sign(X), clip), np.nan)
        return {"T": T, "Y": Y, "V": V, "X": X, "Z": valve_input(Y, V, servo.R_f, clip),
                "P": P, "A": P / servo.C_L}


def solve_reference(servo: SoftServo, method: str = "BDF", rtol: float = 1e-10,
                    atol: float = 1e-12, eps_lock: float = 1e-7, amp_stop: float = 1e-7,
                    t_max: float = 2000.0, lock_handling: bool = True,
                    samples_per_segment: int = 0,
                    initial: tuple[float, float, float] | None = None
                    ) -> tuple[Outcome, Trajectory]:
    """Integrate the braking transient of eq (19) until the amplitude is below ``amp_stop``.

    Parameters
    ----------
    servo : SoftServo
        Model parameters and treatment.
    method : str
        Any ``solve_ivp`` method; BDF or Radau are the safe choices (LSODA may stall when
        restarted at a very stiff point).
    rtol, atol : float
        Tolerances of ``solve_ivp``.
    eps_lock : float
        The lock event fires at ``|X| = max(eps_lock |Y|, 1e3 atol)`` on the approaching
        side (below ``~1e3 atol`` the solver does not resolve ``V/X``).
    amp_stop : float
        Stop when ``sqrt(Y^2 + V^2 + X^2)`` falls below this (at least ``1e4 atol``); the
        rest of the transient is in the linear regime and contributes below ``amp_stop``
        to G and Delta Y.
    t_max : float
        Time limit; not settled by then gives ``settled=False``.
    lock_handling : bool
        ``False`` integrates straight through ``X = 0`` with ``s = sgn X`` (for the tests:
        this is what breaks every standard solver).
    samples_per_segment : int
        If > 0, the trajectory is sampled from the dense output at this many points per
        segment (plus the step points).
    initial : (Y, V, X), optional
        Initial state; default eq (19), the end of valve saturation. ``X`` must not be 0
        and ``V`` must not have the opposite sign of ``X``.

    Returns
    -------
    outcome : Outcome
    trajectory : Trajectory
        Empty unless ``samples_per_segment > 0``.
    """
    tau, C_L, R_f = servo.tau, servo.C_L, servo.R_f
    clip = servo.treatment == "relief_clip"
    if amp_stop < 1e4 * atol:
        raise ValueError(f"parameter amp_stop={amp_stop:g} invalid; allowed: >= 1e4 * atol "
                         f"= {1e4 * atol:g} (the lock is resolved only down to |X| ~ 1e3 atol)")
    y0, v0, x0 = ((float(a) for a in initial_state(R_f)) if initial is None
                  else (float(a) for a in initial))
    if x0 == 0.0 or v0 * x0 < 0.0:
        raise ValueError(f"parameter initial={initial!r} invalid; allowed: X != 0 and V "
                         "of the sign of X (or 0)")
    state = np.array([y0, v0, x0])
    t, s = 0.0, float(np.sign(x0))
    best_p, t_best, max_y = 0.0, 0.0, -np.inf
    max_z = abs(float(valve_input(y0, v0, R_f, False)))
    n_locks, settled = 0, False
    traj = Trajectory()

    def branch(u):
        return np.sign(u[2]) if not lock_handling else s

    def fun(_t, u):
        if not lock_handling:
            dy, dv, dx, _ = rhs(u[0], u[1], u[2], branch(u), tau, C_L, R_f, clip)
            return np.array([dy, dv, dx])
        return np.array(_rhs_scalar(*u.tolist(), s, tau, C_L, R_f, clip))

    def jac(_t, u):
        return jacobian(*u.tolist(), branch(u), tau, C_L, R_f, clip)

    # Threshold well above atol: below it V/X (hence P) is not resolved by the solver.
    x_floor = 1e3 * atol

    def lock(_t, u):
        return s * u[2] - max(eps_lock * abs(u[0]), x_floor)

    def amplitude(_t, u):
        return np.sqrt(u @ u) - amp_stop

    lock.terminal, lock.direction = True, -1
    amplitude.terminal, amplitude.direction = True, -1
    events = [amplitude] + ([lock] if lock_handling else [])

    def abs_p(ts, sol):
        u = sol(ts)
        sb = np.sign(u[2]) if not lock_handling else s
        with np.errstate(divide="ignore", invalid="ignore"):
            p = np.abs(pressure(u[1], u[2], sb, clip))
        # Where |X| is within 1e4 atol of the lock, V/X carries the solver's absolute error
        # magnified by 1/|X|; the exact one-sided limits at the crossing replace it.
        ok = np.abs(u[2]) > 1e4 * atol if lock_handling else True
        return np.where(np.isfinite(p) & ok, p, np.where(ok, np.inf, 0.0))

    kwargs = {"jac": jac} if method in ("BDF", "Radau", "LSODA") else {}
    while t < t_max:
        sol = solve_ivp(fun, (t, t_max), state, method=method, rtol=rtol, atol=atol,
                        events=events, dense_output=True, **kwargs)
        if sol.status == -1:
            raise SolverError(f"solve_ivp({method}) failed for tau={tau}, C_L={C_L}, "
                              f"R_f={R_f}, treatment={servo.treatment} at T={sol.t[-1]:.6g}: "
                              f"status {sol.status}, {sol.message}")
        # |P| at the step points, then each large local maximum refined on the dense output.
        p = abs_p(sol.t, sol.sol)
        for k in _peak_steps(p):
            lo, hi = sol.t[max(k - 1, 0)], sol.t[min(k + 1, p.size - 1)]
            res = minimize_scalar(lambda tt, f=sol.sol: -abs_p(np.atleast_1d(tt), f)[0],
                                  bounds=(lo, hi), method="bounded",
                                  options={"xatol": 1e-12 * max(1.0, hi)})
            if -res.fun > best_p:
                best_p, t_best = float(-res.fun), float(res.x)
            if p[k] > best_p:
                best_p, t_best = float(p[k]), float(sol.t[k])
        max_y = max(max_y, float(np.max(sol.y[0])))
        if clip:  # V changes sign off the lock only with the relief valve open
            max_y = max(max_y, _turning_max_y(sol.t, sol.y[1], sol.sol))
        max_z = max(max_z, float(np.max(np.abs(valve_input(sol.y[0], sol.y[1], R_f, False)))))
        if samples_per_segment > 0:
            ts = np.union1d(np.linspace(sol.t[0], sol.t[-1], samples_per_segment), sol.t)
            ys = sol.sol(ts)
            for lst, arr in zip((traj.T, traj.Y, traj.V, traj.X), (ts, *ys), strict=True):
                lst.append(arr)
        t, state = float(sol.t[-1]), sol.y[:, -1].copy()
        if sol.status == 0:
            break
        if sol.t_events[0].size:  # amplitude below the stop level
            settled = True
            break
        # Lock event: relief valve open through X = 0 (clip, see relief_open) -> the
        # right-hand side is continuous there, change branch only; otherwise cross exactly.
        y, v, x = state
        a = abs(valve_input(y, v, R_f, clip) - x) / tau
        y_n, v_n, x_n, dt, y_c, p_in, p_out = lock_crossing(y, v, x, s, tau, C_L, R_f, clip)
        if clip and relief_open(v / x, C_L * a, p_in):
            s = -s
            continue
        if a == 0.0:
            raise SolverError(f"lock approached with dX/dT = 0 for tau={tau}, C_L={C_L}, "
                              f"R_f={R_f} at T={t:.6g}")
        n_locks += 1
        max_y = max(max_y, float(y_c))
        if p_in > best_p:
            best_p, t_best = float(p_in), t + float(dt) * 0.1 / 1.1
        best_p = max(best_p, float(p_out))
        state = np.array([y_n, v_n, x_n], dtype=float)
        t += float(dt)
        s = -s
    outcome = Outcome(G=best_p / C_L, delta_Y=max(0.0, max_y), T_G=t_best, max_abs_P=best_p,
                      valid=bool(best_p <= 1.0), max_abs_Z=max_z, n_locks=n_locks,
                      T_end=t, settled=settled)
    return outcome, traj


def _rhs_scalar(y: float, v: float, x: float, s: float, tau: float, C_L: float, R_f: float,
                clip: bool) -> tuple[float, float, float]:
    """:func:`.model.rhs` for one state in Python floats (the same arithmetic, fewer
    array round trips: the solver calls it for every stage of every step)."""
    p = s - v * abs(v) / (x * x)
    z = -y - R_f * v
    if clip:
        p, z = min(max(p, -1.0), 1.0), min(max(z, -1.0), 1.0)
    return v, p / C_L, (z - x) / tau


def relief_open(u, ca, p_manifold):
    """Whether the relief valve stays open through ``X = 0`` (``"relief_clip"``), from
    ``u = V/X`` and ``C_L a`` (``a = |dX/dT|``) at the lock event, just before ``X = 0``.

    Open when the slow manifold's limit ``p_manifold = rho^2 - 1`` exceeds 1 (``V`` is
    driven above ``sqrt(2) X``, where ``|P|`` is clipped), or when ``V`` has not relaxed
    onto the manifold but still moves against the spool (``u < 0``) or at least
    ``1/(C_L a)`` times faster (``u C_L a > 1``): with ``|P| = 1``, ``V`` changes at the
    rate ``1/C_L`` and ``X`` at ``a``, so ``X`` reaches 0 before ``V`` does.

    Parameters
    ----------
    u : float or ndarray
        ``V/X`` at the lock event (non-dimensional).
    ca : float or ndarray
        ``C_L |dX/dT|`` there (non-dimensional).
    p_manifold : float or ndarray
        ``|P|`` limit of the slow manifold at the crossing, ``rho^2 - 1``.

    Returns
    -------
    bool or ndarray of bool
        Open (no lock: the state passes ``X = 0`` with ``|P| = 1``).
    """
    return (p_manifold > 1.0) | (u < 0.0) | (u * ca > 1.0)


def _turning_max_y(t: np.ndarray, v: np.ndarray, sol) -> float:
    """Largest ``Y`` where ``V`` turns from positive to not positive between two step
    points, located on the dense output ``sol`` (-inf where it does not)."""
    best = -np.inf
    for k in np.flatnonzero((v[:-1] > 0) & (v[1:] <= 0)):
        lo, hi = t[k], t[k + 1]
        res = minimize_scalar(lambda tt: -sol(tt)[0], bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-12 * max(1.0, hi)})
        best = max(best, float(-res.fun), float(sol(lo)[0]), float(sol(hi)[0]))
    return best


def _peak_steps(p: np.ndarray, keep: float = 0.5) -> np.ndarray:
    """Indices of step-point local maxima of ``p`` within ``keep`` of the largest."""
    if p.size == 0:
        return np.empty(0, dtype=int)
    left = np.r_[-np.inf, p[:-1]]
    right = np.r_[p[1:], -np.inf]
    idx = np.flatnonzero((p >= left) & (p >= right))
    return idx[p[idx] >= keep * np.max(p)]
