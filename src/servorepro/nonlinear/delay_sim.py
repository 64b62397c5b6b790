"""Simulators with a dead time in the loop (Hirai ch. 3), the independent checks.

* :func:`simulate_friction_dde`: the delay equation (3.3) with Coulomb stick-slip,
  ``eps'' + 2 zeta eps' + eps(tau - L) + fk sgn eps' = 0``, by fixed-step trapezoidal
  integration with a history (ring) buffer of ``L/dt`` samples. :mod:`.simulate` cannot
  carry a history, hence this module. It is vectorised over parameter sets (one column per
  set), so a threshold search runs a whole grid of ``fk`` in one pass.
* :class:`TransitRelayLoop`: the relay of Part B, whose output drops to 0 at the switching
  instant and reaches the new level a dead time later. It extends
  :class:`~.simulate.ServoLoop` (whose ``delay`` keeps the old output during the transfer)
  and runs on the exact event-driven :func:`~.simulate.simulate_hybrid`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from .simulate import LoopMode, ServoLoop, Trajectory

__all__ = ["TransitRelayLoop", "friction_threshold", "relay_delay_loop", "simulate_friction_dde",
           "switching_times"]


def simulate_friction_dde(zeta: ArrayLike, L: float, fk: ArrayLike, eps0: ArrayLike,
                          tau_end: float, dt: float = 1e-3, record_every: int = 0,
                          grow_factor: float = 10.0) -> dict[str, np.ndarray]:
    """Integrate (3.3) from the constant history ``eps = eps0, eps' = 0`` on ``[-L, 0]``.

    Trapezoidal rule on ``v' = -eps(tau - L) - 2 zeta v - fk s`` (second order); when
    ``v`` changes sign inside a step the column sticks if ``|eps(tau - L)| <= fk`` (L1215)
    and otherwise continues with the friction sign switched at the (linearly located)
    crossing; a stuck column restarts with the sign of the drive when the delayed error
    leaves the band (spec A7). ``zeta``, ``fk``, ``eps0``
    broadcast to one shape (the parameter sets); ``dt`` is adjusted so ``L/dt`` is an
    integer.

    Returns
    -------
    dict
        ``eps``, ``v`` (final), ``stuck`` (final), ``grown`` (``|eps|`` exceeded
        ``grow_factor * |eps0|``), ``tau_stick`` (last time a column stuck, nan if never)
        and, with ``record_every = k > 0``, ``tau_rec``, ``eps_rec``, ``v_rec`` every k steps.
    """
    if L <= 0 or tau_end <= 0 or dt <= 0:
        raise ValueError(f"simulate_friction_dde: need L > 0, tau_end > 0, dt > 0; got L={L}, "
                         f"tau_end={tau_end}, dt={dt}")
    z, f, e0 = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (zeta, fk, eps0)))
    if np.any(f < 0):
        raise ValueError("simulate_friction_dde: fk must be >= 0")
    n = max(1, int(round(L / dt)))
    h = L / n
    shape = z.shape
    buf = np.broadcast_to(e0, (n + 1,) + shape).copy()  # eps at tau-L .. tau (ring)
    e, v = e0.copy(), np.zeros(shape)
    stuck = np.abs(e0) <= f
    grown = np.zeros(shape, bool)
    tau_stick = np.where(stuck, 0.0, np.nan)
    recs: tuple[list, list, list] = ([0.0], [e.copy()], [v.copy()])
    steps = int(np.ceil(tau_end / h))
    for k in range(steps):
        u0 = -buf[(k + 1) % (n + 1)]    # -eps(tau - L): the sample n steps back
        u1 = -buf[(k + 2) % (n + 1)]    # -eps(tau + h - L), known since h <= L
        s = np.where(v != 0, np.sign(v), np.sign(u0))
        v1 = (v * (1 - z * h) + h / 2 * (u0 + u1) - h * f * s) / (1 + z * h)
        start = stuck & (np.abs(u1) > f)          # break-away
        reverse = (~stuck) & (v != 0) & (np.sign(v1) != np.sign(v))
        # v = 0 at the fraction th of the step: friction acts with the new sign after it
        th = np.where(reverse, v / np.where(reverse, v - v1, 1.0), 1.0)
        holds = reverse & (np.abs(u1) <= f)
        v1 = np.where(holds, 0.0, np.where(reverse, v1 + 2 * h * f * s * (1 - th), v1))
        stuck_now = (stuck & ~start) | holds
        v1 = np.where(stuck & ~start, 0.0, v1)
        tau_stick = np.where(stuck_now & ~stuck, (k + 1) * h, tau_stick)
        e = e + h / 2 * (v + v1)
        v, stuck = v1, stuck_now
        grown |= np.abs(e) > grow_factor * np.abs(e0)
        buf[(k + 1) % (n + 1)] = e
        if record_every and (k + 1) % record_every == 0:
            recs[0].append((k + 1) * h)
            recs[1].append(e.copy())
            recs[2].append(v.copy())
        elif not record_every and k % 500 == 0:
            # stuck for longer than L means the whole history is inside the band: final
            final = grown | (stuck & ((k + 1) * h - tau_stick > L))
            if final.all():
                break
    out = {"eps": e, "v": v, "stuck": stuck, "grown": grown, "tau_stick": tau_stick,
           "dt": np.float64(h)}
    if record_every:
        out.update(tau_rec=np.asarray(recs[0]), eps_rec=np.asarray(recs[1]),
                   v_rec=np.asarray(recs[2]))
    return out


def friction_threshold(zeta: float, L: float, eps0: float, fk_max: float = 1.0,
                       n_grid: int = 24, n_pass: int = 2, tau_end: float = 200.0,
                       dt: float = 2e-3) -> float:
    """Smallest ``F/K`` for which the step response (3.3) from ``eps0`` sticks for good
    (the ○ points of Figs 3.5, 3.6): successive grids of ``n_grid`` values (one vectorised
    run per pass), each refining the bracket between the last growing and first settling
    value. Resolution ``fk_max / (n_grid - 1)^n_pass``.

    Raises
    ------
    RuntimeError
        If the response does not settle at ``fk_max`` or already settles at the lower
        bracket end 0, naming the parameters.
    """
    lo, hi = 0.0, float(fk_max)
    for _ in range(n_pass):
        grid = np.linspace(lo, hi, n_grid)
        res = simulate_friction_dde(zeta, L, grid, eps0, tau_end, dt)
        settled = res["stuck"] & ~res["grown"]
        if not settled[-1] or settled[0]:
            raise RuntimeError(f"friction_threshold: no bracket on [{lo}, {hi}] for zeta={zeta}, "
                               f"L={L}, eps0={eps0} (settled at ends: {settled[0]}, "
                               f"{settled[-1]})")
        i = int(np.argmax(settled))
        lo, hi = grid[i - 1], grid[i]
    return 0.5 * (lo + hi)


class TransitRelayLoop(ServoLoop):
    """:class:`ServoLoop` whose relay output is 0 while switching (Hirai Fig 3.14): at the
    zero crossing of the error the output drops to 0 and the new level is applied
    ``delay`` later; a crossing during the transfer restarts it (the stale action is
    ignored)."""

    def jump(self, t, x, mode: LoopMode, name: str):
        if name not in ("relay+", "relay-") or self.delay <= 0:
            return super().jump(t, x, mode, name)
        new = 1 if name == "relay+" else -1
        mode = LoopMode(mode.s, new, 0)
        if mode.s == 0:
            mode = LoopMode(self._slip_sign(t, x, mode), mode.relay, mode.applied)
        return np.array(x, dtype=float), mode, [(t + self.delay, new)]

    def fire(self, t, x, mode: LoopMode, action: int):
        if int(action) != mode.relay:
            return np.array(x, dtype=float), mode
        return super().fire(t, x, mode, action)


def relay_delay_loop(KM: float, T1: float, L: float, alpha: float,
                     r: Callable[[float], float] | None = None) -> TransitRelayLoop:
    """Relay servo of Part B (M = 1): ``T1 theta'' + theta' = KM (u - alpha sgn theta')``,
    ``x = r - theta``, relay transfer time ``L``; state ``(theta, theta')``."""
    return TransitRelayLoop([[0.0, 1.0], [0.0, -1.0 / T1]], [0.0, 0.0],
                            r if r is not None else (lambda t: 0.0), iv=1,
                            Ff=KM * alpha / T1, b_u=[0.0, KM / T1], c_e=[1.0, 0.0], M=1.0,
                            h=0.0, delay=L)


def switching_times(traj: Trajectory, upward: bool | None = None) -> np.ndarray:
    """Instants of the error zero crossings (relay switchings); ``upward=True`` only the
    upward ones (output -M -> 0, frame-A origins)."""
    names = {None: ("relay+", "relay-"), True: ("relay+",), False: ("relay-",)}[upward]
    return np.array([t for t, n, _, _ in traj.events if n in names])
