"""The loops of Hirai ch. 1-2 as :class:`~.simulate.ServoLoop` instances, and helpers that
read steady-state quantities off simulated trajectories (the independent checks)."""

from __future__ import annotations

import numpy as np

from .relay import as_state_space
from .relay_servo import RelayServo
from .simulate import LoopMode, ServoLoop, Trajectory, simulate_hybrid

__all__ = [
    "SIM_TOL",
    "coulomb_servo_loop",
    "coulomb_steady_state",
    "coulomb_stuck_fraction",
    "half_period_jacobian",
    "relay_feedback_loop",
    "relay_floquet_jacobian",
    "relay_forced_deviation",
    "relay_period_deviation",
    "relay_servo_loop",
    "simulated_self_oscillation",
    "stuck_fraction",
    "third_order_loop",
    "third_order_stuck_fraction",
    "upward_crossings",
    "wrap_angle",
]


def coulomb_servo_loop(zeta: float, f: float, omega: float) -> ServoLoop:
    """Normalised second-order servo (1.4), ``A = 1``, ``r = sin(omega tau)``; state
    ``(theta, theta_dot)``.

    Parameters
    ----------
    zeta : float
        Damping ratio (dimensionless).
    f : float
        Friction ratio ``F/(KA)`` (dimensionless).
    omega : float
        Input frequency over the natural frequency (dimensionless).

    Returns
    -------
    ServoLoop
        The loop in normalised time ``tau = omega0 t``.
    """
    return ServoLoop([[0.0, 1.0], [-1.0, -2.0 * zeta]], [0.0, 1.0],
                     lambda t: np.sin(omega * t), iv=1, Ff=f)


def third_order_loop(zeta1: float, zeta2: float, f: float, omega: float) -> ServoLoop:
    """Third-order servo of ch. 1 sec. 6, state ``(theta, theta_dot, u)``, ``r = sin(omega tau)``.

    Parameters
    ----------
    zeta1, zeta2 : float
        The two damping parameters of (1.21) (dimensionless).
    f : float
        Friction ratio ``F/(K2 A)`` (dimensionless).
    omega : float
        Input frequency over the natural frequency (dimensionless).

    Returns
    -------
    ServoLoop
        The loop in normalised time, state ``(theta, theta_dot, theta_ddot)``.
    """
    A = [[0.0, 1.0, 0.0], [0.0, -2 * zeta1, 1.0], [-2 * zeta2, 0.0, -2 * zeta2]]
    return ServoLoop(A, [0.0, 0.0, 2 * zeta2], lambda t: np.sin(omega * t), iv=1, Ff=f)


def relay_servo_loop(servo: RelayServo, A: float = 0.0, omega: float = 1.0,
                     phi1: float = 0.0) -> ServoLoop:
    """Relay servo of ch. 2 (M = 1, K = KM), input ``A sin(omega t + phi1)``; state
    ``(theta, theta')``.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], hysteresis ``h`` [rad], ``alpha = F/M``.
    A : float
        Input amplitude [rad] (0: autonomous).
    omega : float
        Input frequency [rad/s].
    phi1 : float
        Input phase at ``t = 0`` [rad].

    Returns
    -------
    ServoLoop
        The loop, time in seconds.
    """
    T1, KM = servo.T1, servo.KM
    return ServoLoop([[0.0, 1.0], [0.0, -1.0 / T1]], [0.0, 0.0],
                     lambda t: A * np.sin(omega * t + phi1), iv=1,
                     Ff=KM * servo.alpha / T1, b_u=[0.0, KM / T1], c_e=[1.0, 0.0], M=1.0,
                     h=servo.h)


def relay_feedback_loop(plant, M: float = 1.0, h: float = 0.0, delay: float = 0.0
                        ) -> ServoLoop:
    """Relay around any strictly proper plant, ``e = -y`` (no friction).

    Parameters
    ----------
    plant
        Any form :func:`~.relay.as_state_space` accepts (``(num, den)``, state space).
    M : float
        Relay output level (units of the plant input).
    h : float
        Hysteresis width (units of the plant output), >= 0.
    delay : float
        Switching dead time (time units of the plant).

    Returns
    -------
    ServoLoop
        The autonomous loop.
    """
    A, B, C = as_state_space(plant)
    return ServoLoop(A, np.zeros_like(B), lambda t: 0.0, iv=None, Ff=0.0, b_u=B, c_e=C,
                     M=M, h=h, delay=delay)


def upward_crossings(traj: Trajectory) -> np.ndarray:
    """Times at which the velocity starts to increase through zero (friction -> +).

    Parameters
    ----------
    traj : Trajectory
        A simulated loop with Coulomb friction.

    Returns
    -------
    ndarray
        The crossing times (time units of the loop).
    """
    return np.array([t for t, name, before, after in traj.events
                     if name in ("v0", "break+") and after.s == 1])


def stuck_fraction(traj: Trajectory, t_from: float) -> float:
    """Fraction of ``[t_from, t_end]`` spent stuck (friction mode 0).

    Parameters
    ----------
    traj : Trajectory
        A simulated loop with Coulomb friction.
    t_from : float
        Start of the window (time units of the loop), before ``traj.t_end``.

    Returns
    -------
    float
        Fraction in [0, 1].
    """
    stuck = sum(max(0.0, t1 - max(t0, t_from)) for t0, t1, _, mode in traj.segments
                if mode.s == 0 and t1 > t_from)
    return stuck / (traj.t_end - t_from)


def half_period_jacobian(loop: ServoLoop, x_star: np.ndarray, mode: LoopMode, t0: float,
                         T: float, eps: float = 1e-6, **kwargs) -> np.ndarray:
    """Central finite-difference Jacobian of the map ``x(t0) -> x(t0 + T)`` of the hybrid
    loop (events included); its eigenvalues are the sampled-data roots Z = e^{sT}.
    ``t0`` must lie away from switching instants.

    Parameters
    ----------
    loop : ServoLoop
        The hybrid loop.
    x_star : ndarray
        State on the periodic orbit at ``t0``.
    mode : LoopMode
        Discrete mode at ``t0``.
    t0, T : float
        Sample instant and half period (time units of the loop).
    eps : float
        Relative finite-difference step.
    **kwargs
        Passed to :func:`~.simulate.simulate_hybrid` (tolerances, ``max_step``).

    Returns
    -------
    ndarray
        ``n x n`` Jacobian.
    """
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


# -- steady-state read-outs of simulated runs (tolerances of every cross-check) --------
SIM_TOL = {"rtol": 1e-10, "atol": 1e-12}


def wrap_angle(angle: float) -> float:
    """``angle`` [rad] wrapped to (-pi, pi].

    Parameters
    ----------
    angle : float
        Any angle [rad].

    Returns
    -------
    float
        The same angle in (-pi, pi] [rad].
    """
    return float(np.angle(np.exp(1j * angle)))


def coulomb_steady_state(omega: float, zeta: float, f: float, n_periods: int = 40
                         ) -> tuple[Trajectory, float]:
    """Run (1.4) from rest for ``n_periods`` input periods.

    Parameters
    ----------
    omega : float
        Input frequency over the natural frequency, ``omega_a/omega0`` (dimensionless).
    zeta : float
        Damping ratio (dimensionless).
    f : float
        Friction ratio ``F/(KA)`` (dimensionless).
    n_periods : int
        Length of the run in input periods.

    Returns
    -------
    (Trajectory, float)
        The trajectory (time ``tau = omega0 t``) and the last upward velocity zero
        crossing that still leaves one full period before the end.
    """
    traj = coulomb_servo_loop(zeta, f, omega).simulate(
        [0.0, 0.0], n_periods * 2 * np.pi / omega, max_step=np.pi / omega / 25, **SIM_TOL)
    up = upward_crossings(traj)
    return traj, up[up <= traj.t_end - 2 * np.pi / omega][-1]


def coulomb_stuck_fraction(omega: float, zeta: float, f: float, n_periods: int = 40,
                           n_last: int = 10) -> float:
    """Fraction of the last ``n_last`` of ``n_periods`` input periods that (1.4), run from
    rest, spends stuck.

    Parameters
    ----------
    omega : float
        Input frequency over the natural frequency (dimensionless).
    zeta : float
        Damping ratio (dimensionless).
    f : float
        Friction ratio ``F/(KA)`` (dimensionless).
    n_periods : int
        Length of the run in input periods.
    n_last : int
        Final periods over which the fraction is taken.

    Returns
    -------
    float
        Stuck fraction in [0, 1].
    """
    traj = coulomb_servo_loop(zeta, f, omega).simulate(
        [0.0, 0.0], n_periods * 2 * np.pi / omega, max_step=np.pi / omega / 25,
        dense_output=False, **SIM_TOL)
    return stuck_fraction(traj, traj.t_end - n_last * 2 * np.pi / omega)


def third_order_stuck_fraction(zeta1: float, zeta2: float, f: float, omega: float,
                               n_periods: int = 30, n_last: int = 10) -> float:
    """Fraction of the last ``n_last`` of ``n_periods`` input periods that the third-order
    loop (1.21), run from rest, spends stuck; ``f = F/(K2 A)``, ``omega`` normalised.

    Parameters
    ----------
    zeta1, zeta2 : float
        Damping parameters of (1.21) (dimensionless).
    f : float
        Friction ratio ``F/(K2 A)`` (dimensionless).
    omega : float
        Input frequency over the natural frequency (dimensionless).
    n_periods, n_last : int
        Length of the run and of the window, in input periods.

    Returns
    -------
    float
        Stuck fraction in [0, 1].
    """
    traj = third_order_loop(zeta1, zeta2, f, omega).simulate(
        [0.0, 0.0, 0.0], n_periods * 2 * np.pi / omega, max_step=np.pi / omega / 25,
        dense_output=False, **SIM_TOL)
    return stuck_fraction(traj, traj.t_end - n_last * 2 * np.pi / omega)


def simulated_self_oscillation(servo: RelayServo, n_periods: int = 12) -> tuple[float, float]:
    """Self-oscillation of the relay servo read off an event-driven run from
    ``theta = -h/2`` over ``n_periods`` periods of the closed-form solution.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    n_periods : int
        Length of the run in closed-form periods.

    Returns
    -------
    (float, float)
        ``omega0`` [rad/s] from the last relay period and ``phi2`` [rad], the phase delay
        of the next upward velocity reversal after the relay switching.
    """
    guess = servo.self_oscillation()
    traj = relay_servo_loop(servo).simulate([-servo.h / 2, 0.0], n_periods * 2 * guess.T,
                                            relay0=1, max_step=guess.T / 25,
                                            dense_output=False, **SIM_TOL)
    sw = traj.event_times("relay+")
    up = upward_crossings(traj)
    t_up = up[up > sw[-2]][0]
    w0 = 2 * np.pi / (sw[-1] - sw[-2])
    return float(w0), float(w0 * (t_up - sw[-2]))


def relay_period_deviation(servo: RelayServo, A: float, omega: float, n_periods: int = 60
                           ) -> float:
    """Forced relay servo (input ``A sin(omega t)``, ``A`` [rad], ``omega`` [rad/s]) run
    from rest for ``n_periods`` input periods: the largest deviation
    ``|omega dt - 2 pi|`` [rad] of the relay's +switching intervals (second half) from the
    input period (a fundamental-harmonic oscillation gives ~1e-9; inf: no periodic
    switching).

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    A : float
        Input amplitude [rad].
    omega : float
        Input frequency [rad/s].
    n_periods : int
        Length of the run in input periods.

    Returns
    -------
    float
        The deviation [rad], ``inf`` without periodic switching.
    """
    loop = relay_servo_loop(servo, A, omega, 0.0)
    traj = loop.simulate([0.0, 0.0], n_periods * 2 * np.pi / omega, relay0=1,
                         max_step=np.pi / omega / 25, dense_output=False, **SIM_TOL)
    sw = traj.event_times("relay+")
    sw = sw[sw > traj.t_end / 2]
    if sw.size < 2:   # no periodic switching at all in the second half
        return float(np.inf)
    return float(np.max(np.abs(omega * np.diff(sw) - 2 * np.pi)))


def relay_forced_deviation(servo: RelayServo, A: float, omega: float, n_half: int = 30,
                           perturb: float = 1.02) -> float:
    """Forced relay servo started from the closed-form state with ``theta`` scaled by
    ``perturb``, run ``n_half`` half periods: the largest deviation [rad] of the relay
    switching phase and period from the fundamental-harmonic solution (``A`` [rad],
    ``omega`` [rad/s]).

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    A : float
        Input amplitude [rad], at least ``A_min(omega)``.
    omega : float
        Input frequency [rad/s].
    n_half : int
        Length of the run in half periods.
    perturb : float
        Factor on the initial ``theta``.

    Returns
    -------
    float
        The deviation [rad].
    """
    fo = servo.forced(A, omega)
    loop = relay_servo_loop(servo, A, omega, fo.phi1)
    x0 = [float(fo.theta(0.0)) * perturb, float(fo.velocity(0.0))]
    traj = loop.simulate(x0, n_half * fo.T, relay0=1, max_step=fo.T / 25,
                         dense_output=False, **SIM_TOL)
    sw = traj.event_times("relay+")
    phase_err = abs(wrap_angle(omega * sw[-1]))
    period_err = abs(omega * (sw[-1] - sw[-2]) - 2 * np.pi)
    return float(max(phase_err, period_err))


def relay_floquet_jacobian(servo: RelayServo, sol, A: float = 0.0, omega: float = 1.0,
                           phi1: float = 0.0) -> np.ndarray:
    """Half-period map Jacobian of the simulated relay servo around the closed-form
    oscillation ``sol`` (a :class:`~.relay_servo.SelfOscillation` or
    :class:`~.relay_servo.ForcedOscillation`), sampled midway between ``t2`` and ``T``
    (away from both switching instants); input ``A sin(omega t + phi1)``.

    Parameters
    ----------
    servo : RelayServo
        ``KM`` [rad/s], ``T1`` [s], ``h`` [rad], ``alpha``.
    sol : SelfOscillation or ForcedOscillation
        The closed-form periodic solution (half period ``sol.T`` [s]).
    A : float
        Input amplitude [rad] (0 for a self-oscillation).
    omega : float
        Input frequency [rad/s].
    phi1 : float
        Input phase [rad].

    Returns
    -------
    ndarray
        2 x 2 Jacobian; its eigenvalues are the Floquet multipliers of the half period.
    """
    T = sol.T
    ts = (sol.t2 + T) / 2
    loop = relay_servo_loop(servo, A, omega, phi1)
    return half_period_jacobian(loop, [float(sol.theta(ts)), float(sol.velocity(ts))],
                                LoopMode(1, 1, 1), ts, T, max_step=T / 25, **SIM_TOL)
