"""Hirai ch. 3: closed forms of :mod:`servorepro.nonlinear.deadtime` against independent
methods (characteristic roots of the delay equation, method-of-steps integration with
scipy, the stick-slip delay simulation, the exact event-driven relay simulation).

Tolerances: the trapezoidal DDE integrator is second order (dt = 1e-3: errors ~1e-5 on
O(1) signals); the relay simulation runs DOP853 at rtol 1e-10 with exact event location
(errors ~1e-9 once the transient has decayed).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, fsolve

from servorepro.nonlinear import deadtime as dt
from servorepro.nonlinear.delay_sim import (
    dde_grows,
    dwells_after,
    friction_threshold,
    friction_thresholds,
    locks_to_input,
    relay_delay_loop,
    relay_delay_response,
    reversal_extrema,
    simulate_friction_dde,
    sustains_oscillation,
    switching_frequency,
    switching_times,
)

SIM = {"rtol": 1e-10, "atol": 1e-12}


# ------------------------------------------------------------------------------ Part A
def _rightmost_root(zeta: float, L: float, s0: complex) -> complex:
    """Newton on the quasi-polynomial s^2 + 2 zeta s + exp(-L s) from s0."""
    def f(p):
        s = p[0] + 1j * p[1]
        v = s**2 + 2 * zeta * s + np.exp(-L * s)
        return [v.real, v.imag]
    re, im = fsolve(f, [s0.real, s0.imag], xtol=1e-13)
    return re + 1j * im


@pytest.mark.parametrize("zeta", [0.2, 0.4, 0.8])
def test_df_curve_is_the_hopf_crossing(zeta):
    """F = 0: the point (L_c, omega_c) of Figs 3.2-3.4 is where the characteristic root
    of the linear delay loop crosses the imaginary axis."""
    wc, Lc = dt.critical_frequency(zeta), dt.critical_delay(zeta)
    s = _rightmost_root(zeta, Lc, 1j * wc)
    assert abs(s - 1j * wc) < 1e-9
    below = _rightmost_root(zeta, 0.95 * Lc, 1j * wc)
    above = _rightmost_root(zeta, 1.05 * Lc, 1j * wc)
    assert below.real < 0 < above.real


def test_df_formulas_and_printed_forms():
    assert dt.critical_delay(0.4) == pytest.approx(0.8808, abs=5e-5)
    w = np.array([0.3, 0.5, 0.7])
    # (3.7): cos(omega L) = omega^2, sin(omega L) = (2 zeta + 4F/(pi K a)) omega
    L = dt.df_delay(w)
    f = dt.df_friction_ratio(w, 0.4)
    np.testing.assert_allclose(np.cos(w * L), w**2, atol=1e-14)
    np.testing.assert_allclose(np.sin(w * L), (0.8 + 4 / np.pi * f) * w, atol=1e-14)
    assert dt.df_delay(np.sqrt(1 / 1.64), form="printed") == pytest.approx(1.0213, abs=1e-4)
    assert np.all(dt.limit_cycle_criterion(w, 0.5, 2.0) < 0)


def test_dde_integrator_against_method_of_steps():
    """F = 0, L = 1: the ring-buffer trapezoidal integrator against scipy solve_ivp
    segment by segment (method of steps, history from the previous dense output)."""
    zeta, L, n_seg = 0.4, 1.0, 8
    hist = [lambda t: np.array([2.0 + 0 * t, 0 * t])]
    y0 = [2.0, 0.0]
    for k in range(n_seg):
        prev = hist[-1]
        sol = solve_ivp(lambda t, y, p=prev: [y[1], -2 * zeta * y[1] - p(t - L)[0]],
                        (k * L, (k + 1) * L), y0, rtol=1e-11, atol=1e-12, dense_output=True)
        hist.append(sol.sol)
        y0 = sol.y[:, -1]
    r = simulate_friction_dde(zeta, L, 0.0, 2.0, n_seg * L, dt=1e-3, record_every=100)
    ref = np.array([hist[1 + min(int(t // L), n_seg - 1)](t)[0] for t in r["tau_rec"]])
    assert np.max(np.abs(r["eps_rec"] - ref)) < 5e-5


def test_dde_stability_matches_critical_delay():
    """zeta = 0.4: decays just below L_c = 0.881, grows just above (the printed 0.75 is
    inside the stable range)."""
    res = {L: simulate_friction_dde(0.4, L, 0.0, 2.0, 60.0, dt=2e-3, record_every=50)
           for L in (0.75, 0.85, 0.91)}
    ratio = {L: np.abs(r["eps_rec"][-300:]).max() / np.abs(r["eps_rec"][:300]).max()
             for L, r in res.items()}
    assert ratio[0.75] < ratio[0.85] < 1 < ratio[0.91]


def test_stick_slip_case_of_fig3_11_converges():
    a = simulate_friction_dde(0.4, 1.0, 0.5, 2.0, 12.0, dt=1e-3)
    b = simulate_friction_dde(0.4, 1.0, 0.5, 2.0, 12.0, dt=2.5e-4)
    assert a["stuck"] and b["stuck"]
    assert abs(float(a["eps"]) - float(b["eps"])) < 1e-4
    assert float(b["eps"]) == pytest.approx(0.299, abs=1e-3)


def test_vectorised_columns_equal_single_runs():
    fk = np.array([0.05, 0.5])
    r = simulate_friction_dde(0.4, 1.0, fk, 2.0, 15.0, dt=1e-3)
    for k, f in enumerate(fk):
        s = simulate_friction_dde(0.4, 1.0, f, 2.0, 15.0, dt=1e-3)
        assert float(s["eps"]) == r["eps"][k]


def test_simulated_threshold_near_df_limit():
    """Fig 3.5 ○ point: the stick-slip threshold lies within 10 % of the DF limit."""
    w = brentq(lambda x: float(dt.df_delay(x)) - 1.0, 0.5, 0.99)
    df = float(dt.stability_limit(w, 0.4, 2.0))
    sim = friction_threshold(0.4, 1.0, 2.0, fk_max=1.0, n_grid=16, n_pass=2, tau_end=150.0)
    assert df == pytest.approx(0.1173, abs=1e-4)
    assert abs(sim - df) / df < 0.10


def test_columns_with_different_delays_equal_single_runs():
    """Delays 1.0 and 1.5 share the step 2e-3: one call integrates both, column by column
    exactly as the separate runs (recorded: no early end; unrecorded: the same verdicts,
    a run ending only once all its columns are final)."""
    cols = [(0.4, 1.0, 0.3), (0.2, 1.5, 0.1), (0.4, 2.0, 0.0)]
    z, L, f = (np.array(c) for c in zip(*cols, strict=True))
    r = simulate_friction_dde(z, L, f, 2.0, 20.0, dt=2e-3, record_every=50)
    v = simulate_friction_dde(z, L, f, 2.0, 20.0, dt=2e-3)
    for k, c in enumerate(cols):
        s = simulate_friction_dde(*c, 2.0, 20.0, dt=2e-3, record_every=50)
        assert np.array_equal(s["eps_rec"], r["eps_rec"][:, k])
        assert s["tau_stick"] == r["tau_stick"][k] or np.isnan(s["tau_stick"])
        u = simulate_friction_dde(*c, 2.0, 20.0, dt=2e-3)
        assert (u["stuck"], u["grown"]) == (v["stuck"][k], v["grown"][k])
    assert v["stuck"].tolist() == [True, False, False]


@pytest.mark.parametrize("L", [0.002, 0.5, 1.3])
def test_one_set_path_equals_the_vectorised_columns_step_by_step(L):
    """Sliding, reversals that hold or continue, sticking and break-away: the Python-float
    path of one set is every recorded step of the vectorised columns to the last bit."""
    rng = np.random.default_rng(7)
    z = np.concatenate(([0.4, 0.0, 0.4], rng.uniform(0.0, 1.0, 9)))
    f = np.concatenate(([0.0, 0.3, 1.9], rng.uniform(0.0, 1.2, 9)))
    e0 = np.concatenate(([2.0, -1.0, 2.0], rng.uniform(-3.0, 3.0, 9)))
    r = simulate_friction_dde(z, L, f, e0, 12.0, dt=2e-3, record_every=1)
    assert r["stuck"].any() and not r["stuck"].all()
    for k in range(z.size):
        s = simulate_friction_dde(z[k], L, f[k], e0[k], 12.0, dt=2e-3, record_every=1)
        for key in ("eps_rec", "v_rec"):
            assert s[key].tobytes() == r[key][:, k].tobytes(), (k, key)
        assert s["tau_stick"].tobytes() == r["tau_stick"][k].tobytes()
        assert (s["stuck"], s["grown"]) == (r["stuck"][k], r["grown"][k])


def test_delays_without_a_common_step_raise():
    with pytest.raises(ValueError, match="different steps"):
        simulate_friction_dde(0.4, [1.0, 1.0005], 0.1, 2.0, 1.0, dt=2e-3)


def test_thresholds_equal_vectorised_grid_runs():
    """The per-value runs (each stopping once its verdict is final) give the thresholds
    of one vectorised run over each grid, for several cases at once and one by one."""
    cases = [(0.4, 1.0, 2.0), (0.2, 1.5, 1.0), (0.4, 1.0005, 2.0)]
    kw = {"n_grid": 8, "n_pass": 2, "tau_end": 40.0}
    batched = friction_thresholds(cases, [1.5 * e for _, _, e in cases], **kw)
    single = [friction_threshold(z, L, e, fk_max=1.5 * e, **kw) for z, L, e in cases]
    vectorised = []
    for z, L, e in cases:
        lo, hi = 0.0, 1.5 * e
        for _ in range(2):
            grid = np.linspace(lo, hi, 8)
            r = simulate_friction_dde(z, L, grid, e, 40.0, dt=2e-3)
            i = int(np.argmax(r["stuck"] & ~r["grown"]))
            lo, hi = grid[i - 1], grid[i]
        vectorised.append(0.5 * (lo + hi))
    assert batched == single == vectorised
    assert all(0 < x < 1.5 * e for x, (_, _, e) in zip(batched, cases, strict=True))


def test_threshold_without_bracket_names_the_case():
    with pytest.raises(RuntimeError, match="zeta=0.4, L=1.0"):
        friction_thresholds([(0.4, 1.0, 2.0)], 0.01, n_grid=4, n_pass=1, tau_end=20.0)


def test_dde_grows_either_side_of_the_critical_delay():
    Lc = dt.critical_delay(0.4)
    assert not dde_grows(0.4, 0.9 * Lc, 0.0, 2.0, 60.0)
    assert dde_grows(0.4, 1.1 * Lc, 0.0, 2.0, 60.0)


def test_reversal_extrema_of_a_sampled_cosine():
    tau = np.linspace(0, 7, 7001)
    ex = reversal_extrema(tau, np.cos(tau), -np.sin(tau))
    assert [round(t, 6) for t, _ in ex] == [round(np.pi, 6), round(2 * np.pi, 6)]
    assert [x for _, x in ex] == pytest.approx([-1.0, 1.0], abs=1e-9)


@pytest.mark.parametrize("L", [0.4, 1.0])
def test_delta_method_follows_the_exact_solution(L):
    d = dt.delta_method(0.4, L, 2.0, 0.2, 8.0)
    r = simulate_friction_dde(0.4, L, 0.0, 2.0, 8.0, dt=1e-3, record_every=1)
    x_exact = np.interp(d["tau"], r["tau_rec"], r["eps_rec"])
    assert np.max(np.abs(d["x"] - x_exact)) < 0.05 * 2.0


# ------------------------------------------------------------------------------ Part B
def _steady(servo, A, omega, x0, t_end):
    loop = relay_delay_loop(servo.KM, servo.T1, servo.L, servo.alpha,
                            lambda t: A * np.sin(omega * t))
    traj = loop.simulate(x0, t_end, **SIM)
    return traj, switching_times(traj, upward=True)


def test_no_stagnation_waveform_identities():
    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.1)
    T = np.pi / 20
    t0 = float(s.t0(20))
    th, v = s.waveform(np.array([0.0, s.L - 1e-12, s.L + 1e-12, t0, T]), 20)
    assert abs(v[1] - v[2]) < 1e-8 and abs(th[1] - th[2]) < 1e-8   # continuity at L
    assert abs(v[3]) < 1e-10                                        # (3.25): theta'(t0) = 0
    assert v[4] == pytest.approx(-v[0]) and th[4] == pytest.approx(-th[0])
    # stagnation limit (3.40) is t0 = L
    assert float(s.t0(s.omega_stag() * (1 - 1e-12))) == pytest.approx(s.L, abs=1e-9)


@pytest.mark.parametrize("alpha", [0.1, 0.4])
def test_forced_waveform_against_relay_simulation(alpha):
    s = dt.RelayDeadTime(50, 0.1, 0.05, alpha)
    traj, sw = _steady(s, 10.0, 20.0, [0.0, 0.0], 8.0)
    assert np.diff(sw[-4:]) * 20 / (2 * np.pi) == pytest.approx(1.0, abs=1e-6)
    t = np.linspace(0, 2 * np.pi / 20, 200, endpoint=False)
    np.testing.assert_allclose(traj.evaluate(sw[-2] + t)[1], s.waveform(t, 20.0)[1], atol=1e-3)
    # phase phi1 of (3.28): the input phase at the upward switching
    phi_sim = np.angle(np.exp(1j * 20 * sw[-1]))
    assert phi_sim == pytest.approx(np.arcsin(50 * float(s.Q(20.0)) / 10), abs=1e-5)


def test_stagnation_waveform_and_switching_value_against_simulation():
    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.6)
    traj, sw = _steady(s, 10.0, 20.0, [0.0, 0.0], 20.0)
    t = np.linspace(0, 2 * np.pi / 20, 300, endpoint=False)
    np.testing.assert_allclose(traj.evaluate(sw[-2] + s.L + t)[1],
                               s.stagnation_waveform(t, 20.0)[1], atol=1e-4)
    st = s.stagnation(20.0)
    theta_switch = float(traj.evaluate(sw[-1])[0, 0])
    assert abs(theta_switch) == pytest.approx(abs(st["theta_s"]), abs=1e-4)   # corrected
    assert abs(abs(theta_switch) - abs(st["theta0"])) > 0.2                    # not (3.37)


@pytest.mark.parametrize("alpha, omega", [(0.1, 21.571), (0.3, 29.422)])
def test_self_oscillation_against_simulation(alpha, omega):
    s = dt.RelayDeadTime(50, 0.1, 0.05, alpha)
    w, t0 = s.self_oscillation()
    assert w == pytest.approx(omega, abs=2e-3)
    traj, sw = _steady(s, 0.0, 1.0, [0.3, 0.0], 4.0)
    assert 2 * np.pi / (sw[-1] - sw[-2]) == pytest.approx(w, rel=1e-7)
    t = np.linspace(0, 2 * np.pi / w, 100, endpoint=False)
    np.testing.assert_allclose(traj.evaluate(sw[-2] + t)[1], s.waveform(t, w)[1], atol=1e-5)


def test_high_frequency_branch_decided_by_simulation():
    """omega = 35, F/M = 0.4: the published bound (3.38) is 0.196, the corrected 0.0124;
    the response locks at A = 0.05, below the published bound."""
    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.4)
    assert s.minimum_amplitude([35.0], "published")[0] == pytest.approx(0.196, abs=1e-3)
    assert s.minimum_amplitude([35.0], "corrected")[0] == pytest.approx(0.0124, abs=1e-4)
    _, sw = _steady(s, 0.05, 35.0, [0.0, 0.0], 8.0)
    assert np.abs(np.diff(sw[-6:]) * 35 / (2 * np.pi) - 1).max() < 1e-4


def test_existence_limit_consistent_with_self_oscillation():
    """At alpha* the self-oscillation (3.41) meets the stagnation limit: its frequency
    tends to omega_s (3.44) and t0 to L."""
    a_star = dt.self_oscillation_limit_alpha(0.05, 0.1)
    assert a_star == pytest.approx(0.3493, abs=1e-4)
    below = dt.RelayDeadTime(50, 0.1, 0.05, a_star - 1e-6).self_oscillation()
    assert below is not None
    assert below[1] == pytest.approx(0.05, abs=1e-4)
    assert below[0] == pytest.approx(dt.RelayDeadTime(50, 0.1, 0.05, a_star).omega_s_limit(),
                                     rel=1e-3)
    assert dt.RelayDeadTime(50, 0.1, 0.05, a_star + 1e-3).self_oscillation() is None


def test_stagnating_self_oscillation_is_simulated():
    """The zero of the corrected stagnation branch (theta_s = 0) is the frequency of the
    autonomous relay servo's stagnating oscillation (F/M = 0.4)."""
    sv = dt.RelayDeadTime(50.0, 0.1, 0.05, 0.4)
    w = sv.stagnating_self_oscillation()
    assert sv.omega_stag() < w < np.pi / sv.L
    assert abs(sv.stagnation(w)["theta_s"]) < 1e-9
    traj, sw = relay_delay_response(sv, 0.0, 1.0, [0.1, 0.0], 6.0)
    assert switching_frequency(sw) == pytest.approx(w, rel=1e-6)
    assert dwells_after(traj, 4.0)
    with pytest.raises(RuntimeError, match="no sign change"):
        dt.RelayDeadTime(50.0, 0.1, 0.05, 0.7).stagnating_self_oscillation()


def test_locking_and_sustained_oscillation_read_outs():
    sv = dt.RelayDeadTime(50.0, 0.1, 0.05, 0.1)
    A_min = float(sv.minimum_amplitude([10.0])[0])
    assert locks_to_input(sv, 1.1 * A_min, 10.0)
    assert not locks_to_input(sv, 0.5 * A_min, 10.0)
    assert sustains_oscillation(sv, 0.3, 4.0, 1.0)                  # self-oscillates
    # F/M > 1/2: the motion comes to rest (no stagnating oscillation either)
    assert not sustains_oscillation(dt.RelayDeadTime(50.0, 0.1, 0.05, 0.6), 0.3, 4.0, 1.0)


def test_invalid_parameters_name_the_parameter():
    with pytest.raises(ValueError, match="alpha"):
        dt.RelayDeadTime(50, 0.1, 0.05, 1.2)
    with pytest.raises(ValueError, match="omega"):
        dt.RelayDeadTime(50, 0.1, 0.05, 0.1).Q(70.0)
    with pytest.raises(ValueError, match="form"):
        dt.df_delay(0.5, form="ocr")
    with pytest.raises(ValueError, match="branch"):
        dt.RelayDeadTime(50, 0.1, 0.05, 0.1).minimum_amplitude([10.0], "other")
    with pytest.raises(ValueError, match="fk"):
        simulate_friction_dde(0.4, 1.0, -0.1, 2.0, 1.0)
    with pytest.raises(ValueError, match="omega"):
        dt.df_friction_ratio(1.5, 0.4)


# ------------------------------------------------------------------ sec. 3.3 (sampled)
def test_sampled_roots_equal_simulated_floquet_multipliers():
    """Fig 3.17(b): the corrected 2x2 roots are the eigenvalues of the Jacobian of the
    simulated half-period map (an independent linearisation of the hybrid orbit); the
    author's 3x3 underestimates the slowest mode (0.626 vs 0.749)."""
    from servorepro.nonlinear import sampled
    from servorepro.nonlinear.loops import half_period_jacobian
    from servorepro.nonlinear.simulate import LoopMode

    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.4)
    case = sampled.PeriodicCase(s, 10.0, 20.0)
    coef, d = sampled.corrected_polynomial(case)
    res = sampled.stability_roots(coef, d, self_oscillation=False)
    traj, sw = _steady(s, 10.0, 20.0, [0.0, 0.0], 8.0)
    T = np.pi / 20
    t_mid = sw[-2] + (float(s.t0(20.0)) + T) / 2
    loop = relay_delay_loop(50, 0.1, 0.05, 0.4, lambda t: 10 * np.sin(20 * t))
    J = half_period_jacobian(loop, traj.evaluate(t_mid)[:, 0], LoopMode(1, 1, 1), t_mid, T,
                             rtol=1e-11, atol=1e-13)
    eig = np.sort(np.abs(np.linalg.eigvals(J)))
    modes = np.sort(np.abs(res["modes"]))
    assert eig[-1] == pytest.approx(modes[-1], abs=1e-6)
    assert eig[0] == pytest.approx(modes[0], abs=1e-6)
    author = sampled.stability_roots(*sampled.author_polynomial(case), self_oscillation=False)
    assert author["stable"] and author["max_modulus"] == pytest.approx(0.626, abs=1e-3)
    literal = sampled.stability_roots(*sampled.author_polynomial(case, sigma=-1.0),
                                      self_oscillation=False)
    assert not literal["stable"]


def test_sampled_self_oscillation_neutral_mode():
    from servorepro.nonlinear import sampled

    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.1)
    w, _ = s.self_oscillation()
    v = sampled.verdicts(sampled.PeriodicCase(s, 0.0, w))
    assert abs(v["author_kf_after"]["neutral"][0] + 1) < 1e-8
    assert v["author_kf_after"]["stable"] and v["corrected"]["stable"]
    assert not v["author"]["stable"]          # the displaced neutral root −1.017
    # B0 = sum of the quintic's coefficients = N(1) = 0 (spurious z = 1)
    coef, _ = sampled.author_polynomial(sampled.PeriodicCase(s, 0.0, w))
    assert abs(np.polyval(coef, 1.0)) < 1e-10 * np.abs(coef).max()


def test_stagnating_self_oscillation_at_the_corrected_branch_zero():
    """F/M = 0.4 (beyond alpha*): the corrected stagnation branch reaches A = 0 at the
    frequency of the small stagnating self-oscillation that the simulation finds (B7)."""
    s = dt.RelayDeadTime(50, 0.1, 0.05, 0.4)
    w = brentq(lambda x: s.stagnation(x)["theta_s"], 30.0, 60.0)
    assert w == pytest.approx(39.867, abs=1e-3)
    _, sw = _steady(s, 0.0, 1.0, [0.1, 0.0], 6.0)
    assert 2 * np.pi / (sw[-1] - sw[-2]) == pytest.approx(w, rel=1e-6)


@pytest.mark.parametrize("name", ["hirai_fig3_4", "hirai_text_ch3_s0", "hirai_text_ch3_s1"])
def test_verdict_targets_meet_their_reference_entries(target_ok, name):
    target_ok(name)


def test_zero_dead_time_limit_is_the_chapter2_curve():
    """L -> 0: the minimum amplitude (3.28) tends to the ideal-relay curve of Fig 2.9
    (A_min(omega = 10, F/M = 0) = 3.268), against which L1328 compares;
    with L = 0.05 it lies below it (the printed 'region shrinks' fails pointwise)."""
    a0 = float(dt.RelayDeadTime(50, 0.1, 1e-6, 0.0).minimum_amplitude([10.0])[0])
    assert a0 == pytest.approx(3.268, abs=5e-4)
    assert float(dt.RelayDeadTime(50, 0.1, 0.05, 0.0).minimum_amplitude([10.0])[0]) < a0


def test_boundary_of_fig3_21_bounds_only_the_no_stagnation_oscillation():
    """Just above alpha*(0.05) (3.41) has no root, yet the relay servo (A = 0) keeps a
    stagnating self-oscillation with dwells (entry ch3_fig3_21_above_no_selfosc)."""
    a = 1.1 * dt.self_oscillation_limit_alpha(0.05, 0.1)
    s = dt.RelayDeadTime(50, 0.1, 0.05, a)
    assert s.self_oscillation() is None
    traj, _ = _steady(s, 0.0, 1.0, [0.1, 0.0], 6.0)
    v = traj.evaluate(np.linspace(5.0, 6.0, 2001))[1]
    assert np.max(np.abs(v)) > 5.0
    assert any(m.s == 0 and t1 - t0 > 1e-6 and t0 > 4.0 for t0, t1, _, m in traj.segments)


def test_fig3_4_and_fig3_5_evaluate_their_entries_at_their_at_points(config) -> None:
    """Fig 3.4 follows an entry's at.zeta; Fig 3.5 refuses a sim entry whose point was not
    simulated, naming the entry and the simulated cases."""
    import copy

    from servorepro.catalog import config_slice, load_catalog
    from servorepro.fileio import InputError
    from servorepro.paths import REFERENCE_DIR
    from servorepro.pipeline import builders
    from servorepro.reference import load_reference
    from servorepro.targets.hirai_ch3 import _fig3_4_value, _fig3_5_value

    assert _fig3_4_value("ch3_fig3_4_lc_z02", {"zeta": 0.2}) == dt.critical_delay(0.2)
    assert _fig3_4_value("ch3_fig3_4_lc_z02", {"zeta": 0.3}) == dt.critical_delay(0.3)
    with pytest.raises(InputError, match="ch3_fig3_4_other"):
        _fig3_4_value("ch3_fig3_4_other", {"zeta": 0.4})
    w = np.linspace(0.01, 0.99, 99)
    with pytest.raises(InputError, match=r"ch3_fig3_5_sim_x.*allowed: \[\(0.4, 1.0, 2.0\)\]"):
        _fig3_5_value("ch3_fig3_5_sim_x", {"zeta": 0.4, "L": 1.5, "eps0": 2.0}, w,
                      {(0.4, 1.0, 2.0): 0.5})
    # a Fig 3.10 entry whose dead time was not simulated is refused by the builder
    item = load_catalog()["hirai_fig3_10"]
    settings = config_slice(config["hirai"], item.build["config"])
    settings["ch3"]["fig3_10"] = {**settings["ch3"]["fig3_10"], "L": [0.4]}
    ref = load_reference(REFERENCE_DIR / "hirai.yaml")
    entries = {e["id"]: copy.deepcopy(e) for e in ref.for_target("hirai_fig3_10")}
    with pytest.raises(InputError, match="at.L = 1.0"):
        builders("hirai")["hirai_fig3_10"].fn(settings, entries=entries)
