"""servorepro.nonlinear: closed forms and solvers against independent methods (numerical
Fourier series, the event-driven simulator, matrix-exponential periodic solutions).

Simulation tolerances: DOP853 with rtol 1e-10 / atol 1e-12 and exact event location gives
waveform errors of 1e-14..1e-8 after the transient; the bounds below (1e-6 unless stated)
leave margin for the decay of the transient over the simulated periods.
"""

from __future__ import annotations

import dataclasses

import control
import numpy as np
import pytest
from scipy import signal
from scipy.integrate import solve_ivp

from servorepro.nonlinear import describing_function, relay_limit_cycle
from servorepro.nonlinear import friction as fr
from servorepro.nonlinear.loops import (
    coulomb_servo_loop,
    coulomb_steady_state,
    coulomb_stuck_fraction,
    half_period_jacobian,
    relay_feedback_loop,
    relay_floquet_jacobian,
    relay_forced_deviation,
    relay_period_deviation,
    relay_servo_loop,
    simulated_self_oscillation,
    stuck_fraction,
    third_order_loop,
    third_order_stuck_fraction,
    upward_crossings,
    wrap_angle,
)
from servorepro.nonlinear.periodic import fold_antiperiodic
from servorepro.nonlinear.relay import relay_limit_cycles
from servorepro.nonlinear.relay_servo import (
    RelayServo,
    characteristic_cubic,
    floquet_roots,
    graphical_j1_phase,
    graphical_j2_phase,
    graphical_self_oscillation,
    j_functions,
)
from servorepro.nonlinear.simulate import LoopMode, ServoLoop
from servorepro.nonlinear.squarewave import (
    TABLE1_ROWS,
    delayed_switch_motor,
    periodic_response,
    table1,
    table1_plant,
)

SIM = {"rtol": 1e-10, "atol": 1e-12}


# ------------------------------------------------------------------ describing functions
def _fourier_gain(y: np.ndarray, t: np.ndarray, a: float) -> complex:
    """First harmonic of y(t) over one period t in [0, 2 pi) (rectangle rule: spectrally
    accurate for periodic integrands, ~1/n for the jumps of a relay)."""
    dt = t[1] - t[0]
    b1 = np.sum(y * np.sin(t)) * dt / np.pi
    a1 = np.sum(y * np.cos(t)) * dt / np.pi
    return (b1 + 1j * a1) / a


def _hysteretic_output(x: np.ndarray, step) -> np.ndarray:
    """Run a hysteretic element over two periods and keep the second."""
    y = np.empty_like(x)
    state = None
    for _ in range(2):
        for k, xk in enumerate(x):
            state = step(xk, state)
            y[k] = state
    return y


N_F = 200_000
T_F = np.arange(N_F) * 2 * np.pi / N_F


@pytest.mark.parametrize("a", [0.7, 1.3, 4.0])
def test_memoryless_describing_functions_match_fourier(a):
    x = a * np.sin(T_F)
    cases = {
        ("relay", (("M", 2.0),)): 2.0 * np.sign(x),
        ("coulomb", (("F", 0.3),)): 0.3 * np.sign(x),
        ("saturation", (("limit", 1.0), ("k", 1.5))): 1.5 * np.clip(x, -1.0, 1.0),
        ("dead_zone", (("d", 0.5), ("k", 2.0))):
            2.0 * np.where(np.abs(x) > 0.5, x - 0.5 * np.sign(x), 0.0),
    }
    for (kind, params), y in cases.items():
        n = describing_function(kind, a, **dict(params))
        # relay jumps: rectangle-rule error ~ M/N
        assert n == pytest.approx(_fourier_gain(y, T_F, a), abs=1e-4), kind


@pytest.mark.parametrize("a", [0.6, 1.0, 3.0])
def test_relay_hysteresis_describing_function_matches_fourier(a):
    M, h = 1.5, 1.0
    x = a * np.sin(T_F)

    def step(xk, state):
        state = -M if state is None else state
        if xk >= h / 2:
            return M
        if xk <= -h / 2:
            return -M
        return state

    y = _hysteretic_output(x, step)
    assert describing_function("relay_hysteresis", a, M=M, h=h) == pytest.approx(
        _fourier_gain(y, T_F, a), abs=1e-4)
    assert describing_function("relay_hysteresis", a, M=M, h=h).imag < 0  # lagging


@pytest.mark.parametrize("a", [0.6, 1.0, 2.5, 10.0])
def test_backlash_describing_function_matches_fourier(a):
    b, k = 0.4, 1.2
    x = a * np.sin(T_F)

    def step(xk, state):
        state = 0.0 if state is None else state
        return min(max(state, k * (xk - b)), k * (xk + b))

    y = _hysteretic_output(x, step)
    assert describing_function("backlash", a, b=b, k=k) == pytest.approx(
        _fourier_gain(y, T_F, a), abs=1e-4)


def test_describing_function_limits_and_vectorisation():
    a = np.array([0.5, 1.0, 2.0])
    np.testing.assert_allclose(describing_function("relay", a, M=1.0), 4 / (np.pi * a))
    assert np.isnan(describing_function("relay_hysteresis", 0.2, M=1, h=1.0))
    assert describing_function("saturation", 0.5, limit=1.0) == pytest.approx(1.0)
    assert describing_function("dead_zone", 0.5, d=1.0) == pytest.approx(0.0)
    assert describing_function("backlash", 0.3, b=0.5) == pytest.approx(0.0)
    assert describing_function("backlash", 1e6, b=0.5) == pytest.approx(1.0, abs=1e-5)


@pytest.mark.parametrize("kind, a, params, match", [
    ("spring", 1.0, {}, "unknown kind"),
    ("relay", -1.0, {}, "amplitude"),
    ("relay", 1.0, {"Q": 1}, "bad parameters"),
    ("relay_hysteresis", 1.0, {"h": -1}, "h must be"),
    ("saturation", 1.0, {"limit": 0}, "limit"),
])
def test_describing_function_errors(kind, a, params, match):
    with pytest.raises(ValueError, match=match):
        describing_function(kind, a, **params)


# ------------------------------------------------------------------ exact relay limit cycle
def _simulated_cycle(plant, M=1.0, h=0.0, delay=0.0, t_end=80.0, x0=None):
    loop = relay_feedback_loop(plant, M=M, h=h, delay=delay)
    n = loop.A.shape[0]
    x0 = np.full(n, 0.1) if x0 is None else x0
    traj = loop.simulate(x0, t_end, max_step=0.05, **SIM)
    name = "delayed:1" if delay > 0 else "relay+"
    sw = traj.event_times(name) if delay > 0 else np.array(
        [t for t, nm, _, m in traj.events if nm == "relay+"])
    period = sw[-1] - sw[-2]
    tt = np.linspace(sw[-2], sw[-1], 4001)
    e = -(loop.c_e @ traj.evaluate(tt))
    return 2 * np.pi / period, float(np.max(np.abs(e)))


@pytest.mark.heavy
def test_relay_limit_cycle_matches_relay_servo_closed_form():
    cyc = relay_limit_cycle(control.tf([50.0], [0.1, 1.0, 0.0]), M=1.0, h=10.0)
    exact = RelayServo(50.0, 0.1, 10.0, 0.0).self_oscillation()
    assert cyc.frequency == pytest.approx(exact.omega0, rel=1e-10)
    # the relay input is -theta: its peak is |theta| at the velocity reversal
    assert cyc.amplitude == pytest.approx(abs(float(exact.theta(exact.t2))), rel=1e-8)


@pytest.mark.parametrize("plant, kw", [
    (([1.0], [1.0, 3.0, 3.0, 1.0]), {}),                          # ideal relay, 1/(s+1)^3
    (([1.0], [1.0, 1.0, 0.0]), {"delay": 0.5}),                   # dead time
    (([2.0, 1.0], [1.0, 2.0, 2.0, 0.0]), {"h": 0.2, "M": 0.5}),   # zero + hysteresis
])
def test_relay_limit_cycle_matches_simulation(plant, kw):
    cyc = relay_limit_cycle(plant, **kw)
    w_sim, amp_sim = _simulated_cycle(plant, **kw)
    assert cyc.frequency == pytest.approx(w_sim, rel=1e-6)
    # simulated peak read on a 4001-point grid: relative error <= (pi/4000)^2 / 2
    assert cyc.amplitude == pytest.approx(amp_sim, rel=1e-6)


def test_relay_limit_cycle_is_not_the_describing_function_answer():
    # DF: 1/(s+1)^3 crosses -180 deg at sqrt(3); the exact cycle is slower
    cyc = relay_limit_cycle(([1.0], [1.0, 3.0, 3.0, 1.0]))
    assert cyc.frequency < np.sqrt(3) - 0.01
    assert cyc.frequency == pytest.approx(np.sqrt(3), rel=0.05)


@pytest.mark.heavy
def test_relay_limit_cycle_accepts_plant_forms():
    tf = control.tf([50.0], [0.1, 1.0, 0.0])
    forms = [tf, control.ss(tf), signal.lti([50.0], [0.1, 1.0, 0.0]),
             ([50.0], [0.1, 1.0, 0.0])]
    w = [relay_limit_cycle(p, h=10.0).frequency for p in forms]
    np.testing.assert_allclose(w, w[0], rtol=1e-10)
    assert len(relay_limit_cycles(tf, h=10.0)) >= 1


def test_relay_limit_cycle_errors():
    with pytest.raises(ValueError, match="strictly proper"):
        relay_limit_cycle(([1.0, 1.0], [1.0, 2.0]))
    with pytest.raises(ValueError, match="no symmetric limit cycle"):
        relay_limit_cycle(([1.0], [1.0, 1.0, 0.0]))      # ideal relay chatters: T -> 0
    with pytest.raises(ValueError, match="M > 0"):
        relay_limit_cycle(([1.0], [1.0, 1.0, 0.0]), M=0.0)


# ------------------------------------------------------------------ Coulomb-friction servo
def _steady(omega, zeta, f, periods=40):
    traj = coulomb_servo_loop(zeta, f, omega).simulate(
        [0.0, 0.0], periods * 2 * np.pi / omega, max_step=np.pi / omega / 25, **SIM)
    up = upward_crossings(traj)
    return traj, up[up <= traj.t_end - 2 * np.pi / omega][-1]


@pytest.mark.parametrize("omega, zeta, frac", [(2.0, 0.6, 0.5), (0.7, 0.3, 0.8),
                                               (1.5, 1.0, 0.7), (3.0, 1.5, 0.6)])
def test_second_order_waveform_and_phase_match_simulation(omega, zeta, frac):
    f = frac * float(fr.sticking_limit(omega, zeta))
    resp = fr.velocity_waveform(omega, zeta, f)
    traj, t_up = _steady(omega, zeta, f, periods=40 if zeta >= 0.5 else 60)
    tau = np.linspace(0, 2 * resp.half_period, 400)
    x = traj.evaluate(t_up + tau)
    assert np.max(np.abs(x[1] - resp.velocity(tau))) < 1e-6
    assert abs(np.angle(np.exp(1j * (omega * t_up - resp.xi)))) < 1e-6
    # acceleration (1.11, C5) against the simulated right-hand side
    loop = coulomb_servo_loop(zeta, f, omega)
    acc = np.array([loop.rhs(t_up + s, x[:, k], LoopMode(1 if resp.velocity(s) > 0 else -1))[1]
                    for k, s in enumerate(tau[1:-1], start=1)])
    assert np.max(np.abs(acc - resp.acceleration(tau[1:-1]))) < 1e-5
    # max on a 20001-point grid: error <= max|acc'| (T/20000)^2 / 8 < 1e-8
    fine = traj.evaluate(t_up + np.linspace(0, resp.half_period, 20001))[1]
    assert float(fr.max_velocity(omega, zeta, f)) == pytest.approx(float(np.max(fine)),
                                                                   abs=1e-7)


@pytest.mark.parametrize("omega, zeta", [(0.5, 0.4), (1.0, 0.2), (3.0, 0.6)])
def test_sticking_limit_matches_simulated_onset(omega, zeta):
    lim = float(fr.sticking_limit(omega, zeta))
    for factor, sticks in ((0.97, False), (1.03, True)):
        traj = coulomb_servo_loop(zeta, factor * lim, omega).simulate(
            [0.0, 0.0], 50 * 2 * np.pi / omega, max_step=np.pi / omega / 25, **SIM)
        frac = stuck_fraction(traj, traj.t_end - 10 * 2 * np.pi / omega)
        assert (frac > 0) == sticks, (factor, frac)


def test_sticking_limit_asymptotes_and_onset():
    assert float(fr.sticking_limit(1e5, 0.5)) == pytest.approx(2 / np.sqrt(4 + np.pi**2),
                                                               abs=1e-4)
    assert float(fr.sticking_limit(1e-2, 0.5)) / (1e-4 / 2) == pytest.approx(1, abs=1e-3)
    wc = fr.sticking_onset(0.2, 0.6)
    assert float(fr.sticking_limit(wc, 0.6)) == pytest.approx(0.2, abs=1e-12)
    assert np.isnan(fr.phase(0.5, 0.6, 0.3))        # sticking region
    assert np.isnan(fr.sticking_onset(0.6, 0.6))     # above the asymptote 0.537


def test_friction_input_errors():
    with pytest.raises(ValueError, match="zeta"):
        fr.sticking_limit(1.0, 0.0)
    with pytest.raises(ValueError, match="sticks"):
        fr.velocity_waveform(0.5, 0.6, 0.3)
    with pytest.raises(ValueError, match="f = F/KA"):
        fr.phase(1.0, 0.6, -0.1)
    with pytest.raises(ValueError, match="zeta < 1"):
        fr.sticking_limit_printed_c7(1.0, 1.2)


def test_third_order_waveform_and_onset_match_simulation():
    w, z1, z2 = 1.0, 0.4, 1.5
    lim = float(fr.third_order_sticking_limit(w, z1, z2))
    f = 0.5 * lim
    traj = third_order_loop(z1, z2, f, w).simulate([0, 0, 0], 80 * np.pi,
                                                   max_step=np.pi / 25, **SIM)
    up = upward_crossings(traj)
    t_up = up[up <= traj.t_end - 2 * np.pi][-1]
    tau = np.linspace(0, 2 * np.pi, 300)
    v = traj.evaluate(t_up + tau)[1]
    assert np.max(np.abs(v - fr.third_order_velocity(tau, w, z1, z2, f))) < 1e-6
    assert abs(np.angle(np.exp(1j * (w * t_up))) - fr.third_order_phase(w, z1, z2, f)) < 1e-6
    fine = traj.evaluate(t_up + np.linspace(0, np.pi, 20001))[1]
    assert float(fr.third_order_max_velocity(w, z1, z2, f)) == pytest.approx(
        float(np.max(fine)), abs=1e-7)
    for factor, sticks in ((0.97, False), (1.03, True)):
        traj = third_order_loop(z1, 0.5, factor * float(fr.third_order_sticking_limit(2.0, z1,
                                                                                     0.5)),
                                2.0).simulate([0, 0, 0], 40 * np.pi, max_step=np.pi / 50, **SIM)
        assert (stuck_fraction(traj, traj.t_end - 10 * np.pi) > 0) == sticks


def test_third_order_reduces_to_second_order():
    # zeta2 -> infinity: the torque lag vanishes (0.4367 vs 0.4360 at zeta2 = 200)
    lim3 = float(fr.third_order_sticking_limit(1.0, 0.4, 2000.0))
    assert lim3 == pytest.approx(float(fr.sticking_limit(1.0, 0.4)), abs=2e-4)
    fac = fr.third_order_factors(0.4, 0.5)
    np.testing.assert_allclose(np.polymul([1, fac.a], [1, fac.b, fac.c]),
                               [1, 1.8, 0.8, 1.0], atol=1e-12)
    with pytest.raises(ValueError, match="only real roots"):
        fr.third_order_factors(3.0, 3.0)


# ------------------------------------------------------------------ relay servo (ch. 2)
@pytest.mark.parametrize("alpha", [0.0, 0.3, 0.8])
def test_self_oscillation_matches_simulation(alpha):
    servo = RelayServo(50.0, 0.1, 10.0, alpha)
    so = servo.self_oscillation()
    traj = relay_servo_loop(servo).simulate([-5.0, 0.0], 24 * so.T, relay0=1,
                                            max_step=so.T / 25, **SIM)
    sw = traj.event_times("relay+")
    assert 2 * np.pi / (sw[-1] - sw[-2]) == pytest.approx(so.omega0, rel=1e-7)
    t = np.linspace(0, 2 * so.T, 300)
    assert np.max(np.abs(traj.evaluate(sw[-2] + t)[0] - so.theta(t))) < 1e-6
    up = upward_crossings(traj)
    assert (up[up > sw[-2]][0] - sw[-2]) == pytest.approx(so.t2, abs=1e-8)


@pytest.mark.parametrize("h, alpha, A, omega", [(0.0, 0.1, 10.0, 20.0), (10.0, 0.2, 10.0, 5.0),
                                                (0.0, 0.6, 10.0, 4.0)])
def test_forced_oscillation_matches_simulation(h, alpha, A, omega):
    servo = RelayServo(50.0, 0.1, h, alpha)
    fo = servo.forced(A, omega)
    traj = relay_servo_loop(servo, A, omega, fo.phi1).simulate(
        [0.0, 0.0], 40 * fo.T, relay0=1, max_step=fo.T / 25, **SIM)
    sw = traj.event_times("relay+")
    assert abs(np.angle(np.exp(1j * omega * sw[-1]))) < 1e-6     # switch at input phase phi1
    t = np.linspace(0, 2 * fo.T, 300)
    assert np.max(np.abs(traj.evaluate(sw[-1] - 2 * fo.T + t)[1] - fo.velocity(t))) < 1e-5


def test_below_the_region_no_fundamental_harmonic():
    # h = 10: hysteresis keeps the relay from chattering (with h = 0 the loop slides)
    servo = RelayServo(50.0, 0.1, 10.0, 0.2)
    omega = 20.0
    A = 0.7 * float(servo.A_min(omega))
    with pytest.raises(ValueError, match="no fundamental"):
        servo.forced(A, omega)
    traj = relay_servo_loop(servo, A, omega).simulate([0.0, 0.0], 60 * np.pi / omega,
                                                      relay0=1, max_step=0.01,
                                                      max_events=5000, **SIM)
    sw = traj.event_times("relay+")
    periods = np.diff(sw[len(sw) // 2:])
    assert np.max(np.abs(periods - 2 * np.pi / omega)) > 1e-3   # not synchronous


def test_floquet_exact_rule_matches_simulated_jacobian():
    for servo, A, omega in [(RelayServo(50, 0.1, 0.0, 0.1), 10.0, 20.0),
                            (RelayServo(50, 0.1, 0.0, 0.4), 10.0, 8.0)]:
        fo = servo.forced(A, omega)
        ts = (fo.t2 + fo.T) / 2
        loop = relay_servo_loop(servo, A, omega, fo.phi1)
        J = half_period_jacobian(loop, [float(fo.theta(ts)), float(fo.velocity(ts))],
                                 LoopMode(1, 1, 1), ts, fo.T, max_step=fo.T / 25, **SIM)
        z_sim = np.sort_complex(np.linalg.eigvals(J))
        z_ex = np.sort_complex(floquet_roots(servo, fo.T, "exact", A=A, omega=omega,
                                             phi1=fo.phi1))
        np.testing.assert_allclose(z_sim, z_ex, atol=1e-5)
    so = RelayServo(50, 0.1, 10.0, 0.2).self_oscillation()
    z = floquet_roots(so.servo, so.T, "exact")
    assert np.min(np.abs(z + 1)) < 1e-9


def test_characteristic_cubic_without_friction():
    servo = RelayServo(50, 0.1, 10.0, 0.0)
    T = servo.self_oscillation().T
    d = np.exp(-T / 0.1)
    z = np.sort(floquet_roots(servo, T, "printed").real)
    np.testing.assert_allclose(z, np.sort([-1.0, -d]), atol=1e-10)
    with pytest.raises(ValueError, match="rule"):
        characteristic_cubic(servo, T, "median")


def test_graphical_loci_solve_the_j_equations():
    servo = RelayServo(50, 0.1, 10.0, 0.3)
    w = np.linspace(5.5, 9.0, 7)
    j1, _ = j_functions(servo, w, graphical_j1_phase(servo, w))
    _, j2 = j_functions(servo, w, graphical_j2_phase(servo, w))
    ok = ~np.isnan(j1)
    np.testing.assert_allclose(j1.imag[ok], -5.0, atol=1e-10)
    np.testing.assert_allclose(j2.imag, 0.0, atol=1e-10)
    assert np.all(j2.real < 0) and np.all(j1.real[ok] < 0)
    w0, p2 = graphical_self_oscillation(servo)
    assert float(graphical_j1_phase(servo, w0)) == pytest.approx(p2, abs=1e-10)
    # generic plant argument reproduces the default 1/(s(1+T1 s))
    j1g, _ = j_functions(servo, w0, p2, G=lambda s: 1 / (s * (1 + 0.1 * s)))
    j1d, _ = j_functions(servo, w0, p2)
    assert j1g == pytest.approx(j1d)


def test_relay_servo_errors():
    with pytest.raises(ValueError, match="alpha"):
        RelayServo(50, 0.1, 10, 1.0)
    with pytest.raises(ValueError, match="KM and T1"):
        RelayServo(-1, 0.1)
    with pytest.raises(ValueError, match="h = 0"):
        RelayServo(50, 0.1, 0.0, 0.2).self_oscillation()


# ------------------------------------------------------------------ appendix 1, simulator
def test_table1_matches_periodic_solution_and_brute_force():
    T, T1, w0, z = 1.3, 0.4, 1.7, 0.3
    tau = np.linspace(0, T, 50)
    for row in TABLE1_ROWS:
        plant = table1_plant(row, T1, w0, z)
        np.testing.assert_allclose(table1(row, tau, T, T1, w0, z),
                                   periodic_response(plant, tau, T), atol=1e-12)
    # brute force for a stable row: integrate 40 half-periods of the square wave from rest
    A, B, C, _ = signal.tf2ss(*table1_plant(TABLE1_ROWS[5], T1, w0, z))
    x = np.zeros(A.shape[0])
    for k in range(40):
        u = 1.0 if k % 2 == 0 else -1.0
        x = solve_ivp(lambda t, s, u=u: A @ s + B[:, 0] * u, (0, T), x, rtol=1e-11,
                      atol=1e-13).y[:, -1]
    assert float((C @ x)[0]) == pytest.approx(float(table1(TABLE1_ROWS[5], 0.0, T, T1, w0, z)),
                                         abs=1e-7)
    with pytest.raises(ValueError, match="unknown row"):
        table1("1/s^3", tau, T)


def test_simulator_stick_slip_and_errors():
    # pure stick: drive below friction never breaks away
    loop = ServoLoop([[0, 1], [-1, -1]], [0, 1], lambda t: 0.1 * np.sin(t), iv=1, Ff=0.5)
    traj = loop.simulate([0.0, 0.0], 10.0)
    assert stuck_fraction(traj, 0.0) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="Ff"):
        ServoLoop([[0, 1], [0, 0]], [0, 1], lambda t: 0.0, iv=1, Ff=-1)
    with pytest.raises(ValueError, match="c_e"):
        ServoLoop([[0, 1], [0, 0]], [0, 0], lambda t: 0.0, iv=1, Ff=0, b_u=[0, 1])
    # an ideal relay on a double-integrator-with-lag chatters: the driver reports it
    chatter = relay_feedback_loop(([1.0], [1.0, 1.0, 0.0]))
    with pytest.raises(RuntimeError, match="events"):
        chatter.simulate([0.1, 0.0], 50.0, max_events=200, **SIM)


def test_graphical_method_equals_describing_function_balance_without_friction():
    # n = 1 graphical solution at F = 0 is the describing-function balance N(a) K G(jw) = -1
    from scipy.optimize import fsolve

    servo = RelayServo(50.0, 0.1, 10.0, 0.0)
    w_graph, _ = graphical_self_oscillation(servo)

    def balance(v):
        a, w = v
        n = describing_function("relay_hysteresis", a, M=1.0, h=10.0)
        g = 50.0 / (1j * w * (1 + 0.1j * w))
        r = n * g + 1
        return [r.real, r.imag]

    a, w = fsolve(balance, [6.0, 7.5], xtol=1e-13)
    assert w == pytest.approx(w_graph, rel=1e-9)
    # and it differs from the exact cycle (8.0094) by the first-harmonic error
    assert relay_limit_cycle(([50.0], [0.1, 1.0, 0.0]), h=10.0).frequency > w + 0.1


def test_fold_antiperiodic() -> None:
    sign, s = fold_antiperiodic([-0.5, 0.0, 0.5, 1.0, 1.5, 2.5], 1.0)
    assert np.array_equal(sign, [-1, 1, 1, -1, -1, 1])
    assert np.allclose(s, [0.5, 0.0, 0.5, 0.0, 0.5, 0.5])


@pytest.mark.parametrize("L", [0.0, 0.03, 0.1])
def test_delayed_switch_motor(L: float) -> None:
    T, T1 = 0.3, 0.1
    s = np.linspace(0.0, T, 601)
    pos, vel = delayed_switch_motor(s, T, T1, L)
    if L == 0.0:  # the plain square wave: 付第1表 row 4 and the exact periodic solution
        row = "1/(s(1+T1 s))"
        assert np.allclose(pos, table1(row, s, T, T1=T1), atol=1e-12)
        assert np.allclose(pos, periodic_response(table1_plant(row, T1=T1), s, T), atol=1e-10)
    # antiperiodic (z(T) = -z(0)), continuous at the switch and vel = d pos / ds
    p0, v0 = delayed_switch_motor(np.array([0.0, T]), T, T1, L)
    assert p0[1] == pytest.approx(-p0[0], abs=1e-12) and v0[1] == pytest.approx(-v0[0], abs=1e-12)
    assert np.allclose(np.gradient(pos, s)[1:-1], vel[1:-1], atol=2e-3)
    # independent: integrate x'' = (u - x')/T1 from the closed-form state at s = 0
    sol = solve_ivp(lambda t, y: [y[1], ((0.0 if t < L else 1.0) - y[1]) / T1], (0.0, T),
                    [p0[0], v0[0]], max_step=1e-4, rtol=1e-10, atol=1e-12, t_eval=s)
    assert np.allclose(sol.y[0], pos, atol=1e-8) and np.allclose(sol.y[1], vel, atol=1e-7)


# ------------------------------------------------------------ read-outs of simulated runs
def test_region_entry_is_on_the_boundary():
    servo = RelayServo(50.0, 0.1, 10.0, 0.2)
    w = np.geomspace(0.5, 100, 200)
    wc = servo.region_entry(10.0, w)
    assert float(servo.A_min(wc)) == pytest.approx(10.0, abs=1e-9)
    assert float(servo.A_min(0.99 * wc)) > 10.0 > float(servo.A_min(1.01 * wc))
    with pytest.raises(ValueError, match="does not fall through"):
        servo.region_entry(1e-6, w)


def test_limit_solution_valid_and_its_failure():
    w = np.geomspace(0.05, 20, 30)
    assert fr.limit_solution_valid(w, 0.6)
    assert not fr.limit_solution_valid(w, 0.6, tol=-1.0)  # asks for velocity > 1 throughout


@pytest.mark.parametrize("factor, stuck", [(0.97, False), (1.03, True)])
def test_stuck_fractions_either_side_of_the_limits(factor, stuck):
    f2 = factor * float(fr.sticking_limit(1.0, 0.6))
    f3 = factor * float(fr.third_order_sticking_limit(1.0, 0.4, 0.5))
    assert (coulomb_stuck_fraction(1.0, 0.6, f2) > 1e-3) is stuck
    assert (third_order_stuck_fraction(0.4, 0.5, f3, 1.0) > 1e-3) is stuck


def test_coulomb_steady_state_phase():
    traj, t_up = coulomb_steady_state(3.0, 0.6, 0.3)
    assert t_up <= traj.t_end - 2 * np.pi / 3.0
    assert abs(wrap_angle(3.0 * t_up) - float(fr.phase(3.0, 0.6, 0.3))) < 1e-6
    assert wrap_angle(3 * np.pi) == pytest.approx(np.pi)


def test_relay_read_outs_match_the_closed_forms():
    servo = RelayServo(50.0, 0.1, 10.0, 0.2)
    so = servo.self_oscillation()
    w0, phi2 = simulated_self_oscillation(servo)
    assert w0 == pytest.approx(so.omega0, rel=1e-7)
    assert phi2 == pytest.approx(so.phi2, abs=1e-6)
    A = 1.1 * float(servo.A_min(10.0))
    assert relay_forced_deviation(servo, A, 10.0) < 1e-6
    assert relay_period_deviation(servo, A, 10.0) < 1e-6
    assert relay_period_deviation(servo, 0.7 * float(servo.A_min(20.0)), 20.0) > 1e-3
    servo = RelayServo(50, 0.1, 0.0, 0.1)
    fo = servo.forced(10.0, 20.0)
    z = np.sort_complex(np.linalg.eigvals(relay_floquet_jacobian(servo, fo, 10.0, 20.0,
                                                                 fo.phi1)))
    z_ex = np.sort_complex(floquet_roots(servo, fo.T, "exact", A=10.0, omega=20.0,
                                         phi1=fo.phi1))
    np.testing.assert_allclose(z, z_ex, atol=1e-5)


def test_switching_conditions_hold_on_the_solution_only():
    servo = RelayServo(50.0, 0.1, 10.0, 0.2)
    fo = servo.forced(1.3 * float(servo.A_min(10.0)), 10.0)
    assert fo.switching_conditions_hold()
    # the same waveform with the input phase shifted by 1 rad switches elsewhere
    assert not dataclasses.replace(fo, phi1=fo.phi1 + 1.0).switching_conditions_hold()
