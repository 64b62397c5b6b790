"""Exact symmetric limit cycle of a relay feedback loop around any strictly proper LTI plant.

Loop: ``e = -y``, relay output ``u = +-M`` switching when ``e`` rises through ``+h/2`` /
falls through ``-h/2``, applied after a dead time ``delay``; plant ``x' = A x + B u``,
``y = C x``. The symmetric (antiperiodic) periodic solution with half-period ``T`` is
computed exactly, in the spirit of Tsypkin's locus / Hamel's method: with ``u = +M`` on
``[0, T)`` the periodicity ``x(T) = -x(0)`` gives ``x(0) = -(I + e^{AT})^{-1} Gamma(T) B M``,
and the switching condition ``e(T - delay) = -h/2`` is a scalar equation in ``T``, solved by
a scan plus ``brentq``. No describing-function approximation is involved; candidate
solutions are accepted only if the relay input does not cross the other threshold earlier
in the half-period and crosses it in the right direction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq, minimize_scalar

from .periodic import fold_antiperiodic

__all__ = ["RelayLimitCycle", "as_state_space", "relay_limit_cycle", "relay_limit_cycles"]


def as_state_space(plant) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C)`` of a SISO plant given as a python-control ``TransferFunction`` /
    ``StateSpace``, a ``scipy.signal`` LTI object, a ``(num, den)`` or an ``(A, B, C[, D])``
    tuple.

    Parameters
    ----------
    plant : TransferFunction, StateSpace, scipy.signal.lti or tuple
        The plant.

    Returns
    -------
    tuple of numpy.ndarray
        ``A`` of shape (n, n), ``B`` and ``C`` of shape (n,).

    Raises
    ------
    ValueError
        If the plant is not SISO or not strictly proper (D != 0).
    """
    from scipy import signal

    try:
        import control
    except ImportError:  # pragma: no cover - control is a dependency
        control = None
    if control is not None and isinstance(plant, control.TransferFunction | control.StateSpace):
        ss = control.ss(plant)
        A, B, C, D = (np.asarray(m, dtype=float) for m in (ss.A, ss.B, ss.C, ss.D))
    elif isinstance(plant, signal.lti):
        ss = plant.to_ss()
        A, B, C, D = ss.A, ss.B, ss.C, ss.D
    elif isinstance(plant, tuple) and len(plant) == 2:
        A, B, C, D = signal.tf2ss(*plant)
    elif isinstance(plant, tuple) and len(plant) in (3, 4):
        A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in plant[:3])
        D = np.atleast_2d(plant[3]) if len(plant) == 4 else np.zeros((1, 1))
    else:
        raise ValueError("plant must be a control.TransferFunction/StateSpace, a "
                         "scipy.signal.lti, (num, den) or (A, B, C[, D])")
    A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C, D))
    if B.shape[1] != 1 or C.shape[0] != 1:
        raise ValueError(f"plant must be SISO; got B {B.shape}, C {C.shape}")
    if np.any(np.abs(D) > 0):
        raise ValueError(f"plant must be strictly proper (D = 0); got D = {D.ravel()}")
    return A, B[:, 0], C[0]


def _flow(A: np.ndarray, B: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``e^{At}`` and ``Gamma(t) B = int_0^t e^{As} ds B`` for an array of ``t``
    (batched matrix exponential of the augmented matrix; integrators are fine)."""
    n = A.shape[0]
    aug = np.zeros((n + 1, n + 1))
    aug[:n, :n], aug[:n, n] = A, B
    E = expm(np.asarray(t, dtype=float)[:, None, None] * aug)
    return E[:, :n, :n], E[:, :n, n]


@dataclass(frozen=True)
class RelayLimitCycle:
    """A symmetric relay limit cycle.

    ``frequency`` [rad/s], ``amplitude`` = peak of the relay input |e|, ``half_period``,
    ``x0`` = plant state at the relay's switch to +M (t = 0).
    """

    frequency: float
    amplitude: float
    half_period: float
    x0: np.ndarray
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    M: float

    @property
    def period(self) -> float:
        """Period of the cycle.

        Returns
        -------
        float
            ``2 half_period`` [s].
        """
        return 2 * self.half_period

    def relay_input(self, t) -> np.ndarray:
        """``e(t) = -y(t)`` on the cycle (antiperiodic extension), ``t`` from the switch to +M.

        Parameters
        ----------
        t : float or array_like
            Time [s], scalar or shape (m,).

        Returns
        -------
        numpy.ndarray
            The relay input, shape (m,) (m = 1 for a scalar), in the units of ``y``.
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        sign, s = fold_antiperiodic(t, self.half_period)
        Phi, Gam = _flow(self.A, self.B, s)
        x = Phi @ self.x0 + Gam * self.M
        return -sign * (x @ self.C)


def _x0(A, B, M, T):
    n = A.shape[0]
    Phi, Gam = _flow(A, B, np.atleast_1d(T))
    lhs = np.eye(n)[None] + Phi
    return -np.linalg.solve(lhs, (Gam * M)[..., None])[..., 0]


def _switch_residual(A, B, C, M, h, delay, T: np.ndarray) -> np.ndarray:
    """``y(T - delay) - h/2`` for each half-period ``T`` (zero on a cycle)."""
    T = np.atleast_1d(T)
    x0 = _x0(A, B, M, T)
    Phi, Gam = _flow(A, B, T - delay)
    x = np.einsum("kij,kj->ki", Phi, x0) + Gam * M
    return x @ C - h / 2


def relay_limit_cycles(plant, M: float = 1.0, h: float = 0.0, delay: float = 0.0,
                       T_range: tuple[float, float] | None = None, n_scan: int = 600,
                       n_check: int = 400) -> list[RelayLimitCycle]:
    """All symmetric limit cycles found on a half-period scan (fastest first).

    Sign changes of the switching residual on ``n_scan`` log-spaced half-periods are
    refined by Brent's method; a root is kept when the relay input stays above ``-h/2``
    from its last crossing until the next one, where it crosses downward (tested on
    ``n_check`` points).

    Parameters
    ----------
    plant : TransferFunction, StateSpace, scipy.signal.lti or tuple
        The linear part in the loop ``e = -y``, ``u = relay(e)``.
    M : float
        Relay output level (+-M), > 0.
    h : float
        Hysteresis width (switching at ``e = +-h/2``), >= 0.
    delay : float
        Dead time between switching and output [s], >= 0.
    T_range : tuple of float, optional
        Scanned half-periods [s]; default from the plant's eigenvalues and the delay.
    n_scan, n_check : int
        Points of the scan and of the validity test.

    Returns
    -------
    list of RelayLimitCycle
        The valid cycles, by increasing half-period; empty when there is none.

    Raises
    ------
    ValueError
        If ``M <= 0``, ``h < 0`` or ``delay < 0``, or the plant is not SISO strictly proper.
    """
    if M <= 0 or h < 0 or delay < 0:
        raise ValueError(f"relay_limit_cycle: need M > 0, h >= 0, delay >= 0; got M={M}, "
                         f"h={h}, delay={delay}")
    A, B, C = as_state_space(plant)
    if T_range is None:
        lam = np.abs(np.linalg.eigvals(A))
        lam = lam[lam > 0]
        scale = 1.0 / lam.max() if lam.size else 1.0
        slow = 1.0 / lam.min() if lam.size else 1.0
        T_range = (max(delay, 0.0) + 1e-4 * scale, 50 * max(slow, delay, 1.0))
    Ts = np.geomspace(*T_range, n_scan)
    with np.errstate(all="ignore"):
        res = _switch_residual(A, B, C, M, h, delay, Ts)
    cycles = []
    for k in np.nonzero(np.isfinite(res[:-1]) & np.isfinite(res[1:])
                        & (np.sign(res[:-1]) != np.sign(res[1:])))[0]:
        T = brentq(lambda x: float(_switch_residual(A, B, C, M, h, delay, x)[0]), Ts[k],
                   Ts[k + 1], xtol=1e-14, rtol=1e-13)
        x0 = _x0(A, B, M, T)[0]
        cyc = RelayLimitCycle(np.pi / T, np.nan, T, x0, A, B, C, M)
        # validity: from the last crossing (t = -delay) the input stays above -h/2 until
        # t = T - delay, where it crosses downward
        t = np.linspace(-delay, T - delay, n_check + 2)[1:-1]
        e = cyc.relay_input(np.mod(t, 2 * T))
        eps = 1e-7 * T
        e_after = cyc.relay_input(np.mod(T - delay + eps, 2 * T))[0]
        if np.any(e < -h / 2 - 1e-12) or not e_after < -h / 2:
            continue
        grid = np.linspace(0, T, 2 * n_check)
        v = np.abs(cyc.relay_input(grid))
        j = int(np.argmax(v))
        lo, hi = grid[max(j - 1, 0)], grid[min(j + 1, grid.size - 1)]
        opt = minimize_scalar(lambda s, c=cyc: -abs(c.relay_input(s)[0]), bounds=(lo, hi),
                              method="bounded", options={"xatol": 1e-12})
        amp = max(v[j], -opt.fun)
        cycles.append(RelayLimitCycle(np.pi / T, float(amp), T, x0, A, B, C, M))
    return sorted(cycles, key=lambda c: c.half_period)


def relay_limit_cycle(plant, M: float = 1.0, h: float = 0.0, delay: float = 0.0
                      ) -> RelayLimitCycle:
    """Exact symmetric relay limit cycle of a strictly proper LTI plant.

    Parameters
    ----------
    plant : TransferFunction, StateSpace, scipy.signal.lti or tuple
        The linear part in the loop ``e = -y``, ``u = relay(e)``.
    M : float
        Relay output level (+-M).
    h : float
        Hysteresis width: the relay switches at ``e = +h/2`` (rising) and ``-h/2``.
    delay : float
        Dead time between the switching of the relay and its output; the solver looks
        for cycles whose half-period exceeds it (each switch acts within the next
        half-period).

    Returns
    -------
    RelayLimitCycle
        ``frequency`` (rad/s) and ``amplitude`` (peak |e|) of the fastest valid cycle.

    Raises
    ------
    ValueError
        If no symmetric limit cycle exists (e.g. an ideal relay around a second-order
        plant, which chatters with T -> 0).

    Examples
    --------
    >>> import control
    >>> cyc = relay_limit_cycle(control.tf([50], [0.1, 1, 0]), M=1.0, h=10.0)
    >>> round(cyc.frequency, 4)
    8.0094
    """
    cycles = relay_limit_cycles(plant, M=M, h=h, delay=delay)
    if not cycles:
        raise ValueError(f"relay_limit_cycle: no symmetric limit cycle for M={M}, h={h}, "
                         f"delay={delay}")
    return cycles[0]
