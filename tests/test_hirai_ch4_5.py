"""Hirai chapters 4-5: relay + backlash and Coulomb friction + backlash servos.

Every closed form is checked against an independent method: the event-driven simulations
of :mod:`servorepro.nonlinear.backlash_sim` (DOP853, rtol 1e-10, events located on the
dense output: observed errors 1e-13..1e-9, so bounds of 1e-6 are safe), numerical Fourier
analysis, or the exact relay limit cycle of :mod:`servorepro.nonlinear.relay` (matrix
exponentials). Describing-function (DF) results are compared with simulated limit cycles
with tolerances that bound the DF approximation error, stated per test.
"""

from __future__ import annotations

import numpy as np
import pytest

from servorepro.nonlinear import backlash as bl
from servorepro.nonlinear import backlash_sim as sim
from servorepro.nonlinear import backlash_stability as bs
from servorepro.nonlinear import fourier
from servorepro.nonlinear import friction_backlash as fb
from servorepro.nonlinear.relay import relay_limit_cycle

KM, T1 = 50.0, 0.1
SIM_TOL = 1e-6


def _backlash_output(z: np.ndarray, b: float) -> np.ndarray:
    """Massless backlash of half-width b driven by z (theta starts engaged below)."""
    th = np.empty_like(z)
    th[0] = z[0] + b
    for i in range(1, z.size):
        th[i] = min(max(th[i - 1], z[i] - b), z[i] + b)
    return th


# ---------------------------------------------------------------- describing functions
def test_backlash_df_matches_fourier_analysis():
    # two periods of a sin(t); the second (steady) period is analysed
    t = np.linspace(0, 4 * np.pi, 400001)
    for a, b in ((2.0, 0.5), (1.3, 1.0), (5.0, 0.2)):
        th = _backlash_output(a * np.sin(t), b)
        sel = t >= 2 * np.pi
        c = np.trapezoid(th[sel] * np.exp(-1j * t[sel]), t[sel]) / np.pi  # = N * a * (-j)
        n_num = c * 1j / a
        assert abs(n_num - bl.backlash_df(b / a)) < 1e-5
    assert abs(bl.backlash_df(0.25) - (0.80450 - 0.23873j)) < 1e-5
    assert bl.backlash_df(1.0) == 0 and abs(bl.backlash_df(0.0) - 1) < 1e-15


def test_motor_fundamental_is_the_fourier_coefficient_of_the_exact_waveform():
    for w, L in ((5.0, 0.0), (8.0, 0.1), (12.0, 0.2)):
        P = 2 * np.pi / w
        t = np.linspace(0, P, 200001)
        z = bl.motor_waveform(t, w, KM, T1, L)
        # z ~ Im(phasor e^{jwt}) -> phasor = j * (2/P) int z e^{-jwt}
        c = 1j * 2 / P * np.trapezoid(z * np.exp(-1j * w * t), t)
        assert abs(c - bl.motor_fundamental(w, KM, T1, L)) < 1e-6 * abs(c)


# ---------------------------------------------------------------- Fourier analysis
def test_fourier_coefficients_of_a_trigonometric_polynomial_are_exact():
    w = 7.0
    t = fourier.period_grid(0.3, 2 * 2 * np.pi / w, 64)
    assert t.size == 64 and t[0] == 0.3 and t[-1] < 0.3 + 4 * np.pi / w
    y = 2.0 + 3.0 * np.cos(w * (t - 0.3) + 0.4) + 0.5 * np.sin(3 * w * t)
    assert abs(fourier.fundamental_coefficient(y, t, w, 0.3) - 3 * np.exp(0.4j)) < 1e-12
    P = fourier.sine_phasor(lambda t: 2 * np.sin(w * t + 0.3) + np.cos(2 * w * t), w, n=32)
    assert abs(P - 2 * np.exp(0.3j)) < 1e-12
    with pytest.raises(ValueError, match="span"):
        fourier.period_grid(0.0, 0.0, 10)
    with pytest.raises(ValueError, match="omega"):
        fourier.fundamental_coefficient(y, t, 0.0)
    with pytest.raises(ValueError, match="differ"):
        fourier.fundamental_coefficient(y[:-1], t, w)
    with pytest.raises(ValueError, match="n_periods"):
        fourier.sine_phasor(np.sin, w, n_periods=0)


def test_sine_phasor_of_the_exact_waveform_is_the_motor_fundamental():
    for w, L in ((5.0, 0.0), (12.0, 0.2)):
        P = fourier.sine_phasor(lambda t, w=w, L=L: bl.motor_waveform(t, w, KM, T1, L), w,
                                n_periods=2, n=40000)
        assert abs(P - bl.motor_fundamental(w, KM, T1, L)) < 1e-6 * abs(P)
        t = np.linspace(0, 1, 50)
        z1 = bl.motor_fundamental_waveform(t, w, KM, T1, L)
        assert np.allclose(z1, np.imag(P * np.exp(1j * w * t)), rtol=0, atol=1e-6 * abs(P))


def test_fundamental_distortion_limits():
    """Slow square wave: z is a triangle wave (distortion 1 - 8/pi^2, at the peaks); fast:
    the antiperiodic parabola th (pi - th), whose distortion is computed here directly."""
    assert bl.fundamental_distortion(0.01, KM, T1) == pytest.approx(1 - 8 / np.pi**2,
                                                                     abs=2e-3)
    th = np.linspace(0, 2 * np.pi, 200001)
    y = np.where(th < np.pi, th * (np.pi - th), -(th - np.pi) * (2 * np.pi - th))
    c = np.trapezoid(y * np.exp(-1j * th), th) / np.pi
    assert abs(c) / y.max() == pytest.approx(32 / np.pi**3, rel=1e-9)
    parabola = np.max(np.abs(y - np.real(c * np.exp(1j * th)))) / y.max()
    assert bl.fundamental_distortion(1e4, KM, T1) == pytest.approx(parabola, abs=1e-4)
    assert bl.fundamental_distortion(20.0, KM, T1) < bl.fundamental_distortion(5.0, KM, T1)
    with pytest.raises(ValueError, match="omega"):
        bl.fundamental_distortion(0.0, KM, T1)


def test_dead_time_waveform_is_continuous_and_antiperiodic():
    w, L = 8.0, 0.1
    T = np.pi / w
    eps = 1e-9
    z = lambda t: bl.motor_waveform(np.array(t), w, KM, T1, L)  # noqa: E731
    assert abs(z(L - eps) - z(L + eps)) < 1e-6
    # one-sided slopes at L: they differ by ~(|z''_left| + |z''_right|) h / 2 = 4e-5
    h = 1e-7
    v_left = (z(L) - z(L - h)) / h
    v_right = (z(L + h) - z(L)) / h
    assert abs(v_left - v_right) < 1e-3
    assert abs(z(0.0) + z(T - 1e-12)) < 1e-8


def test_square_wave_motor_simulation_matches_eq_4_3():
    t, z = sim.square_wave_motor(KM, T1, 5.0)
    assert np.max(np.abs(z - bl.motor_waveform(t, 5.0, KM, T1))) < SIM_TOL


# ---------------------------------------------------------------- the exact equivalence
@pytest.mark.parametrize("b,h,L", [(1.0, 0.0, 0.0), (0.5, 1.0, 0.0), (1.0, 0.0, 0.1)])
def test_backlash_plus_hysteresis_is_a_relay_with_hysteresis_h_plus_2b(b, h, L):
    """Spec 2.8: backlash b with hysteresis h acts exactly as hysteresis h + 2b: the
    simulated loops have the same frequency and the same motor waveform."""
    with_bl = sim.RelayBacklashLoop(KM, T1, b=b, h=h, L=L).simulate(3.0, 3.0 - b, 4.0)
    relay = sim.RelayBacklashLoop(KM, T1, b=0.0, h=h + 2 * b, L=L).simulate(3.0, 3.0, 4.0)
    w1 = sim.switch_frequency(with_bl, "relay+", 2.0)
    w2 = sim.switch_frequency(relay, "relay+", 2.0)
    assert abs(w1 - w2) < SIM_TOL * w1
    assert abs(w1 - bl.self_oscillation_exact(b, h, KM, T1, L)) < SIM_TOL * w1
    # same motor position over a period, aligned at the switch to +
    t1 = with_bl.event_times("relay+")[-3]
    t2 = relay.event_times("relay+")[-3]
    s = np.linspace(0, 2 * np.pi / w1, 200)
    z1 = with_bl.evaluate(t1 + s)[0]
    z2 = relay.evaluate(t2 + s)[0]
    assert np.max(np.abs(z1 - z2)) < 1e-5
    # and the theta of the backlash loop is z - b at the switching instants
    x = with_bl.evaluate(t1)[:, 0]
    assert abs(x[0] - x[2] + b) < 1e-6 or abs(x[0] - x[2] - b) < 1e-6


def test_exact_self_oscillation_matches_the_chapter_2_relay_limit_cycle():
    """Independent algorithm (periodic state by matrix exponentials, Hamel/Tsypkin):
    the loop K/(s(1+T1 s)) with relay hysteresis h + 2b."""
    plant = ([KM], [T1, 1.0, 0.0])
    for b, h in ((1.0, 0.0), (2.0, 0.0), (0.5, 2.0)):
        cyc = relay_limit_cycle(plant, M=1.0, h=h + 2 * b)
        assert abs(cyc.frequency - bl.self_oscillation_exact(b, h, KM, T1)) < 1e-8 * cyc.frequency


def test_exact_frequency_depends_on_b_plus_h_over_2_only():
    assert bl.self_oscillation_exact(2.0, 0.0, KM, T1) == pytest.approx(
        bl.self_oscillation_exact(1.0, 2.0, KM, T1), rel=1e-12)
    assert bl.self_oscillation_exact(2.0, 0.0, KM, T1) == pytest.approx(12.589, abs=2e-3)


# ---------------------------------------------------------------- DF vs simulation (ch. 4)
@pytest.mark.parametrize("b,h,L", [(1.0, 0.0, 0.0), (1.0, 0.0, 0.1), (0.5, 2.0, 0.05)])
def test_df_intersection_is_the_tsypkin_root_and_close_to_the_simulated_cycle(b, h, L):
    w0, a0 = bl.self_oscillation_df(b, h, KM, T1, L)
    if h == 0:  # the loci intersection of (4.22') / (4.26') at the matching frequency
        assert abs(bl.frequency_locus(w0, T1) - bl.amplitude_locus(a0, b, KM, L, w0)) < 1e-9
    traj = sim.RelayBacklashLoop(KM, T1, b=b, h=h, L=L).simulate(3.0, 3.0 - b, 4.0)
    w_sim = sim.switch_frequency(traj, "relay+", 2.0)
    # the DF neglects the harmonics: DF lies 1-6 % below the exact frequency
    assert 0.0 < (w_sim - w0) / w_sim < 0.07


def test_forced_region_boundary_against_period_one_simulation():
    # b = 1, omega = 12: DF A_c = 0.950, semi-exact bound 1.225
    ac = float(bl.forced_boundary(12.0, 1.0, 0.0, KM, T1))
    semi = float(bl.semi_exact_bound(12.0, 1.0, 0.0, KM, T1))
    assert ac == pytest.approx(0.950, abs=5e-4) and semi == pytest.approx(1.225, abs=5e-4)
    assert sim.is_period_one(KM, T1, 1.0, 0.0, 0.0, 1.3 * max(ac, semi), 12.0)
    assert not sim.is_period_one(KM, T1, 1.0, 0.0, 0.0, 0.6 * min(ac, semi), 12.0)


# ---------------------------------------------------------------- stability
def _numeric_minus_inv_kn0(a: float, b: float, h: float, L: float, w: float) -> complex:
    """-1/(K N0L) by time-domain Fourier analysis, independent of the closed forms:
    z = a sin(wt) -> sampled backlash -> its fundamental theta1 (the DF hypothesis of
    Fig 4.19) -> relay +-1 switching at +-h/2, output 0 for L after each switching ->
    fundamental of the relay output over the last of three periods (K M = KM)."""
    P, n = 2 * np.pi / w, 100000
    t = np.arange(3 * n) * P / n
    th = _backlash_output(a * np.sin(w * t), b)
    last = t >= 2 * P
    c_th = 2 * np.mean(th[last] * np.exp(-1j * w * t[last]))
    x = (c_th * np.exp(1j * w * t)).real
    u = np.empty_like(t)
    s, t_sw = (1 if x[0] > 0 else -1), -np.inf
    for i, (ti, xi) in enumerate(zip(t, x, strict=True)):
        if (s < 0 and xi > h / 2) or (s > 0 and xi < -h / 2):
            s, t_sw = -s, ti
        u[i] = s if ti - t_sw >= L else 0.0
    c_u = 2 * np.mean(u[last] * np.exp(-1j * w * t[last]))
    n0 = c_u / (-1j * a)  # z = Re(-j a e^{jwt})
    return -1.0 / (KM * n0)


@pytest.mark.parametrize("a,b,h,L,w", [(2.0, 1.0, 0.0, 0.0, 16.0), (2.5, 1.0, 1.0, 0.0, 14.0),
                                       (3.0, 0.5, 2.0, 0.0, 12.0), (4.0, 1.0, 1.0, 0.1, 9.0),
                                       (1.5, 0.25, 0.5, 0.1, 11.0)])
def test_amplitude_locus_with_hysteresis_and_dead_time_matches_fourier_analysis(a, b, h, L, w):
    num = _numeric_minus_inv_kn0(a, b, h, L, w)
    ana = complex(bl.amplitude_locus(a, b, KM, L, w, h))
    # sampling: switching instants quantised to P/1e5 (~6e-5 of the fundamental)
    assert abs(num - ana) < 5e-4 * abs(ana)
    if h > 0:  # the hysteresis lag is visible: the h = 0 locus is far off
        assert abs(complex(bl.amplitude_locus(a, b, KM, L, w)) - ana) > 1e-2 * abs(ana)


def test_amplitude_locus_undefined_where_the_relay_never_switches():
    # relay input amplitude a rho = h/2 at the start of the locus; below it: nan
    a = np.array([1.05, 1.2, 3.0])
    N = bl.amplitude_locus(a, 1.0, KM, h=2.0)
    x = a * np.abs(bl.backlash_df(1.0 / a))
    assert np.all(np.isnan(N[x < 1.0])) and np.all(np.isfinite(N[x > 1.0]))
    assert np.array_equal(bl.amplitude_locus(a, 1.0, KM, h=0.0), bl.amplitude_locus(a, 1.0, KM))
    with pytest.raises(ValueError, match="h >= 0"):
        bl.amplitude_locus(a, 1.0, KM, h=-1.0)


@pytest.mark.parametrize("b,h,L", [(1.0, 0.0, 0.0), (0.5, 2.0, 0.0), (4.0, 1.0, 0.1),
                                   (0.25, 0.5, 0.1)])
def test_df_intersections_are_the_loci_intersections(b, h, L):
    roots = bl.df_intersections(b, h, KM, T1, L)
    assert len(roots) == 1
    w0, a0 = roots[0]
    assert (w0, a0) == pytest.approx(bl.self_oscillation_df(b, h, KM, T1, L), rel=1e-12)
    # Tsypkin root (J = P N_B) vs the locus of the relay-with-hysteresis DF
    assert abs(bl.frequency_locus(w0, T1) - bl.amplitude_locus(a0, b, KM, L, w0, h)) < 1e-9
    assert bl.df_intersections(0.0, 0.0, KM, T1) == []  # ideal relay, no backlash


def _enclosed_closed_form(p: np.ndarray) -> np.ndarray:
    """Below G(j w) = 1/(jw(1 + jw T1)) at the same real part: u^2 = -T1/Re - 1,
    Im G = -T1/(u (1 + u^2)); left of the asymptote Re = -T1: not enclosed."""
    re = p.real
    u = np.sqrt(np.maximum(-T1 / re - 1, 1e-300))
    return np.where(re <= -T1, False, p.imag < -T1 / (u * (1 + u**2)))


@pytest.mark.parametrize("b,h,L,probe,n", [(1.0, 0.0, 0.0, 0.1, 5), (2.0, 1.0, 0.0, 0.1, 5),
                                           (1.0, 2.0, 0.1, 0.1, 5), (1.0, 0.0, 0.0, 0.9, 9)])
def test_loeb_stability_counts_against_the_closed_form_contour(b, h, L, probe, n):
    (v,) = bl.loeb_stability(b, h, KM, T1, L, probe=probe, n_probe=n)
    k = np.arange(1, n + 1) * probe / n
    below = _enclosed_closed_form(bl.amplitude_locus(v.a * (1 - k), b, KM, L, v.omega, h))
    above = _enclosed_closed_form(bl.amplitude_locus(v.a * (1 + k), b, KM, L, v.omega, h))
    assert (v.below_enclosed, v.above_free) == (int(below.sum()), int((~above).sum()))
    assert v.stable == bool(below.all() and not above.any())
    if probe > 0.5:  # probes with a < b: the backlash passes nothing, nothing is enclosed
        assert 0 < v.below_enclosed < n and not v.stable


def test_loeb_stability_fails_on_undefined_probes():
    # a_P (1 - 0.99) < b: the backlash passes nothing, the hysteresis relay never switches
    (v,) = bl.loeb_stability(1.0, 2.0, KM, T1, probe=0.99, n_probe=1)
    assert v.below_enclosed == 0 and not v.stable
    with pytest.raises(ValueError, match="probe"):
        bl.loeb_stability(1.0, 0.0, KM, T1, probe=1.5)


@pytest.mark.parametrize("b,h,L", [(1.0, 0.0, 0.0), (0.5, 2.0, 0.0), (2.0, 1.0, 0.1)])
def test_self_oscillation_peak_against_the_waveform_and_simulation(b, h, L):
    w0 = bl.self_oscillation_exact(b, h, KM, T1, L)
    peak = bl.self_oscillation_peak(b, h, KM, T1, L)
    t = np.linspace(0, 2 * np.pi / w0, 400001)
    assert peak == pytest.approx(np.max(np.abs(bl.motor_waveform(t, w0, KM, T1, L))), rel=1e-9)
    for start in (0.1 * peak, 3.0 * peak):
        run = sim.cycle_approach(KM, T1, b, h, L, start, 10 * 2 * np.pi / w0)
        w_s, p_s = run.settled(2)
        assert w_s == pytest.approx(w0, rel=SIM_TOL) and p_s == pytest.approx(peak, rel=SIM_TOL)
        assert run.deviation(2, w0, peak) < SIM_TOL
        assert run.deviation(2, 1.01 * w0, peak) > 5e-3  # a wrong cycle is detected
        assert run.peaks[0] == pytest.approx(max(start, b + h / 2), rel=1e-6)


def test_cycle_approach_evaluator_is_the_trajectory_evaluation():
    traj = sim.RelayBacklashLoop(KM, T1, 1.0, 0.5, 0.05).simulate(2.0, 2.0, 1.5)
    t = np.concatenate([np.random.default_rng(1).uniform(-0.1, 1.6, 500),
                        [s[0] for s in traj.segments]])
    assert np.array_equal(sim._evaluator(traj)(t), traj.evaluate(t))
    assert np.array_equal(sim._evaluator(traj)(0.7), traj.evaluate(0.7))


def test_stability_case_both_verdicts_for_the_printed_case():
    probes = bs.StabilityProbes(0.1, 5, (0.1, 3.0), 10, 2, 1e-4)
    c = bs.stability_case(1.0, 0.0, KM, T1, 0.0, probes)
    w_df, a_df = bl.self_oscillation_df(1.0, 0.0, KM, T1)
    assert c["n_intersections"] == 1 and c["omega_P"] == w_df and c["a_P"] == a_df
    assert c["loeb_stable"] and c["loeb_below_enclosed"] == c["loeb_above_free"] == 5
    assert c["omega_exact"] == bl.self_oscillation_exact(1.0, 0.0, KM, T1)
    assert c["first_peak_below"] < 1 < c["first_peak_above"]
    assert c["sim_attracting"] and c["sim_deviation"] < 1e-4 and c["gap_P"] < 1e-9
    fam = bs.stability_family(KM, T1, 0.0, [1.0], [2.0], probes)
    assert list(zip(fam.b, fam.h, strict=True)) == [(1.0, 0.0), (1.0, 2.0)]


@pytest.mark.parametrize("change, match", [({"sim_start": (2.0, 3.0)}, "sim_start"),
                                           ({"sim_start": (0.1,)}, "sim_start"),
                                           ({"sim_last": 10}, "sim_last")])
def test_stability_probes_reject_inconsistent_settings(change, match):
    good = {"probe": 0.1, "n_probe": 5, "sim_start": (0.1, 3.0), "sim_periods": 10,
            "sim_last": 2, "sim_rtol": 1e-4}
    with pytest.raises(ValueError, match=match):
        bs.StabilityProbes(**{**good, **change})


def test_cycle_approach_bad_arguments():
    with pytest.raises(ValueError, match="t_end"):
        sim.cycle_approach(KM, T1, 1.0, 0.0, 0.0, 1.0, 0.0)
    short = sim.cycle_approach(KM, T1, 1.0, 0.0, 0.0, 1.0, 0.05)
    assert short.deviation(2, 16.87, 1.9) == np.inf and np.isnan(short.settled(2)[0])


def test_no_output_frequency():
    for L in (0.0, 0.1):
        w = bl.no_output_frequency(1.0, KM, T1, L)
        assert abs(bl.motor_fundamental(w, KM, T1, L)) == pytest.approx(1.0, rel=1e-10)
    assert bl.no_output_frequency(0.0, KM, T1, 0.2) == pytest.approx(np.pi / 0.2)
    assert bl.no_output_frequency(0.0, KM, T1) == np.inf


def test_bad_parameters_are_named():
    with pytest.raises(ValueError, match="KM"):
        bl.tsypkin_j(10.0, 1.0, -1.0, T1)
    with pytest.raises(ValueError, match="b >= 0"):
        bl.forced_boundary(10.0, -1.0, 0.0, KM, T1)
    with pytest.raises(ValueError, match="dead time"):
        bl.motor_waveform(0.1, 20.0, KM, T1, L=0.2)
    with pytest.raises(ValueError, match="zeta"):
        fb.InertialBacklash(1.2, 1, 1, 0.2, 0.1, 0.5)
    with pytest.raises(ValueError, match="delta"):
        fb.minus_inv_gdb(1.0)
    with pytest.raises(ValueError, match="F/KA"):
        fb.stop_frequency(0.6)


# ---------------------------------------------------------------- chapter 5 section 2
@pytest.mark.parametrize("theta_B,tau", [(0.5, 30.0), (2.5, 40.0)])
def test_piecewise_analytic_phase_plane_matches_numerical_integration(theta_B, tau):
    p = fb.InertialBacklash(0.1, 1.0, 1.0, 0.2, 0.1, theta_B)
    samples, events = fb.phase_plane_trajectory(p, 2.0, tau)
    traj = sim.InertialBacklashLoop(p).simulate(2.0, tau)
    for name in ("impact", "stop"):
        t_ref = events[events.event == name].tau.to_numpy()
        t_sim = traj.event_times(name)
        n = min(t_ref.size, t_sim.size)
        assert n >= 3 and np.max(np.abs(t_ref[:n] - t_sim[:n])) < SIM_TOL
    # the sampled closed forms against the integrated states (before the final rest)
    t = samples.tau.to_numpy()
    keep = (t < min(tau, traj.t_end) - 1e-6) & (np.diff(t, append=np.inf) > 0) & (
        np.diff(t, prepend=-np.inf) > 0)
    x = traj.evaluate(t[keep])
    assert np.max(np.abs(x[0] - samples.theta_M.to_numpy()[keep])) < SIM_TOL
    assert np.max(np.abs(x[2] - samples.theta_L.to_numpy()[keep])) < SIM_TOL


def test_separation_boundary_exact_and_parabolic():
    p = fb.InertialBacklash(0.1, 1.0, 1.0, 0.2, 0.1, 2.5)
    x, v = fb.separation_boundary(p, [1.12, -1.12])
    assert x == pytest.approx([-0.13, 0.13]) and v[0] < 0 < v[1]
    # the limit cycle's impact speed (2.870) lies on the exact boundary
    assert abs(v[0]) == pytest.approx(2.870, abs=2e-3)
    # the parabola (5.10) overestimates the speed when (5.8) is not small (by ~11 %)
    _, vp = fb.separation_boundary(p, [1.12], exact=False)
    assert 1.05 < abs(vp[0] / v[0]) < 1.2


# ---------------------------------------------------------------- chapter 5 section 3
def test_gain_curve_solves_the_loci_equation():
    for f in (0.0, 0.2):
        c = fb.gain_curve(np.array([0.8, 1.2, 2.0]), f)
        lhs = fb.g_df(c.u, c.k, f)
        assert np.max(np.abs(lhs - fb.minus_inv_gdb(c.delta))) < 1e-9
    pts = fb.intersections(7.0, 0.2)
    assert [round(s["u"], 4) for s in pts] == [1.0447, 0.5621]  # Fig 5.7 (computed here)


def test_stop_limit_closed_form_equals_ka_sin_phi():
    u = np.array([0.2, 0.5, 1.0, 3.0])
    f = fb.stop_limit(u)
    for ui, fi in zip(u, f, strict=True):
        assert np.sin(fb.phi_527(ui, fi)) == pytest.approx(fi, rel=1e-9)
    assert fb.stop_limit(1e6) == pytest.approx(1 / np.sqrt(1 + np.pi**2 / 4), rel=1e-6)


def test_stop_limit_against_simulated_sticking_onset():
    f0 = float(fb.stop_limit(0.5))
    lo, hi = sim.stop_onset(0.5, 0.93 * f0, 1.05 * f0, n_bisect=6)
    assert lo <= f0 <= hi


def test_df_self_oscillation_against_simulated_limit_cycle_without_friction():
    """F = 0, k = 7: DF (u, A/b) vs the simulated cycle; the DF error (harmonics) is a few
    per cent (DF 2.118 / 1.823 against simulation 2.100 / 1.755)."""
    dfp = fb.intersections(7.0, 0.0)[0]
    traj = sim.FrictionBacklashLoop(7.0, 0.0).simulate(4.0, 3.0, 120.0)
    w = sim.switch_frequency(traj, "v0", 60.0) / 2  # two velocity reversals per period
    t0 = traj.event_times("v0")
    t0 = t0[t0 > 60.0][0]
    A1 = abs(sim.fundamental(traj, 2, t0, 2 * np.pi / w))
    assert w == pytest.approx(2.0987, abs=2e-3)
    assert abs(dfp["u"] - w) / w < 0.02
    assert abs(dfp["a_over_b"] - A1) / A1 < 0.06


def test_df_threshold_is_optimistic_against_simulation():
    """Below the DF minimum gain 3.417 the F = 0 loop still oscillates."""
    dot = fb.stability_boundary(0.0)
    assert dot["k"] == pytest.approx(3.417, abs=5e-4)
    traj = sim.FrictionBacklashLoop(3.3, 0.0).simulate(4.0, 3.0, 200.0)
    late = traj.evaluate(np.linspace(150.0, 200.0, 500))[2]
    assert np.ptp(late) > 0.1


def test_friction_df_at_fixed_friction_against_simulation():
    """With friction the simulation holds F (c = F/(Kb)) fixed, not F/KA: the DF solution at
    the same c satisfies (F/KA)(A/b) = c. k = 7, c = 0.0698: DF
    (u 1.93, A/b 1.30) against the simulated cycle (1.893, 1.227)."""
    from scipy.optimize import brentq

    k, c = 7.0, 0.0698

    def mismatch(f):
        return f * fb.intersections(k, f)[0]["a_over_b"] - c
    f = brentq(mismatch, 0.02, 0.1, xtol=1e-10)
    dfp = fb.intersections(k, f)[0]
    traj = sim.FrictionBacklashLoop(k, c).simulate(4.0, 3.0, 150.0)
    w = sim.switch_frequency(traj, "v0", 90.0) / 2
    t0 = traj.event_times("v0")
    t0 = t0[t0 > 90.0][0]
    A1 = abs(sim.fundamental(traj, 2, t0, 2 * np.pi / w))
    assert w == pytest.approx(1.893, abs=3e-3) and A1 == pytest.approx(1.227, abs=6e-3)
    # DF error with friction: a few per cent, as without it (2 % in u, 6 % in A/b)
    assert abs(dfp["u"] - w) / w < 0.03
    assert abs(dfp["a_over_b"] - A1) / A1 < 0.08
