"""The loops of Hirai ch. 1-2 as :class:`~.simulate.ServoLoop` instances, and helpers that
read steady-state quantities off simulated trajectories (the independent checks)."""

from __future__ import annotations

import numpy as np

from .relay import as_state_space
from .relay_servo import RelayServo
from .simulate import LoopMode, ServoLoop, Trajectory, simulate_hybrid

__all__ = [
    "coulomb_servo_loop",
    "half_period_jacobian",
    "relay_feedback_loop",
    "relay_servo_loop",
    "stuck_fraction",
    "third_order_loop",
    "upward_crossings",
]


def coulomb_servo_loop(zeta: float, f: float, omega: float) -> ServoLoop:
    """Normalised second-order servo (1.4), ``A = 1``, ``r = sin(omega tau)``; state
    ``(theta, theta_dot)``."""
    return ServoLoop([[0.0, 1.0], [-1.0, -2.0 * zeta]], [0.0, 1.0],
                     lambda t: np.sin(omega * t), iv=1, Ff=f)


def third_order_loop(zeta1: float, zeta2: float, f: float, omega: float) -> ServoLoop:
    """Third-order servo (spec 3.1), state ``(theta, theta_dot, u)``, ``r = sin(omega tau)``."""
    A = [[0.0, 1.0, 0.0], [0.0, -2 * zeta1, 1.0], [-2 * zeta2, 0.0, -2 * zeta2]]
    return ServoLoop(A, [0.0, 0.0, 2 * zeta2], lambda t: np.sin(omega * t), iv=1, Ff=f)


def relay_servo_loop(servo: RelayServo, A: float = 0.0, omega: float = 1.0,
                     phi1: float = 0.0) -> ServoLoop:
    """Relay servo of ch. 2 (M = 1, K = KM), input ``A sin(omega t + phi1)``; state
    ``(theta, theta')``."""
    T1, KM = servo.T1, servo.KM
    return ServoLoop([[0.0, 1.0], [0.0, -1.0 / T1]], [0.0, 0.0],
                     lambda t: A * np.sin(omega * t + phi1), iv=1,
                     Ff=KM * servo.alpha / T1, b_u=[0.0, KM / T1], c_e=[1.0, 0.0], M=1.0,
                     h=servo.h)


def relay_feedback_loop(plant, M: float = 1.0, h: float = 0.0, delay: float = 0.0
                        ) -> ServoLoop:
    """Relay around any strictly proper plant, ``e = -y`` (no friction)."""
    A, B, C = as_state_space(plant)
    return ServoLoop(A, np.zeros_like(B), lambda t: 0.0, iv=None, Ff=0.0, b_u=B, c_e=C,
                     M=M, h=h, delay=delay)


def upward_crossings(traj: Trajectory) -> np.ndarray:
    """Times at which the velocity starts to increase through zero (friction -> +)."""
    return np.array([t for t, name, before, after in traj.events
                     if name in ("v0", "break+") and after.s == 1])


def stuck_fraction(traj: Trajectory, t_from: float) -> float:
    """Fraction of ``[t_from, t_end]`` spent stuck (friction mode 0)."""
    stuck = sum(max(0.0, t1 - max(t0, t_from)) for t0, t1, _, mode in traj.segments
                if mode.s == 0 and t1 > t_from)
    return stuck / (traj.t_end - t_from)


def half_period_jacobian(loop: ServoLoop, x_star: np.ndarray, mode: LoopMode, t0: float,
                         T: float, eps: float = 1e-6, **kwargs) -> np.ndarray:
    """Central finite-difference Jacobian of the map ``x(t0) -> x(t0 + T)`` of the hybrid
    loop (events included); its eigenvalues are the sampled-data roots Z = e^{sT}.
    ``t0`` must lie away from switching instants."""
    x_star = np.asarray(x_star, dtype=float)
    n = x_star.size
    J = np.empty((n, n))
    for k in range(n):
        dx = np.zeros(n)
        dx[k] = eps * max(1.0, abs(x_star[k]))
        ends = [simulate_hybrid(loop, x_star + sgn * dx, mode, t0 + T, t0=t0, **kwargs)
                .evaluate(t0 + T)[:, 0] for sgn in (1, -1)]
        J[:, k] = (ends[0] - ends[1]) / (2 * dx[k])
    return J
