"""Railway H-infinity suspension (004): plant, weights, loops and discretisation against
independent models (second-order equations of motion, time-domain simulation, the
separation principle), and the fast targets against their reference entries."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from servorepro import railway as rw
from servorepro.catalog import config_slice, load_catalog, load_steps
from servorepro.paths import REFERENCE_DIR
from servorepro.pipeline import build_target, output_paths, run_step
from servorepro.railway.analysis import measurement_matrix
from servorepro.reference import OK_STATUSES

P = rw.VehicleParameters()

# A0, B01, B02 of the spec (5 significant digits), derived independently by hand.
A0_SPEC = np.array([
    [0, 1, 0, 0, 0, 0],
    [-8266.67, -66.146, 600.00, 66.146, 101.40, 13.229],
    [0, 0, 0, 1, 0, 0],
    [596.03, 65.708, -596.03, -65.708, -100.73, -13.142],
    [0, 0, 0, 0, 0, 1],
    [2925.0, 381.61, -2925.0, -381.61, -902.02, -76.322]])
B01_SPEC = np.array([0, 7666.7, 0, 0, 0, 0])
B02_SPEC = np.array([0, -0.033333, 0, 0.033113, 0, 0.19231])
# The regularised Riccati variant of types 3/4 (assumption a3): y3 noise eps (1, 1, 0.1).
VARIANT_NOISE = {"y2": (1.0, 0.1), "y3": (1.0e-3, 1.0e-3, 1.0e-4)}


def _hinf_available() -> bool:
    try:
        from servorepro.hinf import riccati_synthesis  # noqa: F401
    except ImportError:
        return False
    return True


needs_hinf = pytest.mark.skipif(not _hinf_available(), reason="servorepro.hinf not available")


@pytest.fixture(scope="session")
def railway_built(config, results_dir, tmp_path_factory):
    """Build a railway target once per session with the outputs of the steps it consumes
    (each step run once, into a temp folder) and return its check table."""
    steps, catalog = load_steps(), load_catalog()
    steps_dir = tmp_path_factory.mktemp("railway_steps")
    step_files: dict = {}
    cache: dict = {}

    def step_file(name: str):
        if name not in step_files:
            out = steps_dir / steps[name]["output"].rsplit("/", 1)[-1]
            run_step(name, config_slice(config["railway"], steps[name]["config"]),
                     {"sweep": out})
            step_files[name] = out
        return step_files[name]

    def build(name: str):
        if name not in cache:
            item = catalog[name]
            inputs = {k: step_file(s) for k, s in item.build.get("steps", {}).items()}
            cache[name] = build_target(name, config_slice(config["railway"],
                                                          item.build["config"]),
                                       REFERENCE_DIR / "railway.yaml",
                                       output_paths(name, results_dir, "railway"),
                                       inputs=inputs)
        return cache[name]

    return build


# ------------------------------------------------------------------ plant
def test_state_form_matches_spec_matrices():
    ss = rw.state_space_plant(P)
    np.testing.assert_allclose(ss.A, A0_SPEC, rtol=6e-5, atol=1e-9)
    np.testing.assert_allclose(ss.B[:, 0], B01_SPEC, rtol=6e-5)
    np.testing.assert_allclose(ss.B[:, 1], B02_SPEC, rtol=6e-5)


def test_state_form_matches_second_order_model():
    """Same poles; w -> x2' equals x_R -> x2 and u -> x2' equals (p_v -> x2)/A_s."""
    ss, so = rw.state_space_plant(P), rw.second_order_model(P)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(ss.A)),
                               np.sort_complex(np.linalg.eigvals(so.A)), rtol=1e-10)
    f = np.geomspace(0.5, 50, 40)
    H1, H2 = rw.frequency_response(ss, f), rw.frequency_response(so, f)
    for i_ss, i_so in ((2, 1), (0, 0), (4, 2)):
        np.testing.assert_allclose(H1[i_ss, 0], H2[i_so, 0], rtol=1e-9)
        np.testing.assert_allclose(H1[i_ss, 1], H2[i_so, 1] / P.As, rtol=1e-9)


def test_modes_of_the_spec():
    modes = [m for m in rw.open_loop_modes(P) if m.pole.imag > 0]
    assert modes[0].pole == pytest.approx(-0.180 + 13.81j, abs=5e-3)
    assert modes[1].pole == pytest.approx(-5.65 + 73.98j, abs=5e-3)
    assert modes[0].x2_over_phi.real == pytest.approx(-0.215, abs=1e-3)
    real = sorted(m.pole.real for m in rw.open_loop_modes(P) if m.pole.imag == 0)
    np.testing.assert_allclose(real, [-187.0, -9.48], atol=0.05)  # spec: 4 digits


def _sine_amplitude(t, x, f, decay=None):
    """Least-squares amplitude of the f-Hz component of x(t) (plus a constant and, if
    given, a slow transient exp(-decay t))."""
    w = 2 * np.pi * f
    cols = [np.sin(w * t), np.cos(w * t), np.ones_like(t)]
    if decay is not None:
        cols.append(np.exp(-decay * (t - t[0])))
    M = np.column_stack(cols)
    c = np.linalg.lstsq(M, x, rcond=None)[0]
    return float(np.hypot(c[0], c[1]))


@pytest.mark.heavy
@pytest.mark.parametrize("f", [2.2, 11.7])
def test_open_loop_response_against_time_simulation(f):
    """|x2/x_R| of the state form against integrating M q'' + C q' + K q = F x_R."""
    M, C, K, F, _ = rw.plant.system_matrices(P)
    Minv = np.linalg.inv(M)
    w = 2 * np.pi * f

    def rhs(t, s):
        q, v = s[:3], s[3:]
        return np.concatenate([v, Minv @ (F[:, 0] * np.sin(w * t) - C @ v - K @ q)])

    # The lightest mode decays as exp(-0.18 t): integrate 60 s, fit the last 3 s.
    t_end = 60.0
    t = np.linspace(t_end - 3.0, t_end, 3001)
    sol = solve_ivp(rhs, (0, t_end), np.zeros(6), t_eval=t, rtol=1e-9, atol=1e-12,
                    method="DOP853")
    amp = _sine_amplitude(t, sol.y[1], f)
    exact = rw.displacement_responses(rw.open_loop(P), [f])["x2"][0]
    # Transient residue exp(-0.18*57) ~ 3.5e-5 of the initial amplitude.
    assert amp == pytest.approx(exact, rel=1e-3)


# ------------------------------------------------------------------ weights, generalised plant
def test_generalized_plant_structure_and_open_loop_channels():
    W = rw.Weights()
    for n, t in rw.CONTROLLER_TYPES.items():
        gp = rw.generalized_plant(P, n, 50.0, W)
        ny = len(t.outputs)
        assert gp.system.nstates == 10 and gp.nmeas == ny
        D = np.asarray(gp.system.D)
        D12, D21 = D[:-ny, -1:], D[-ny:, :-1]
        # As printed only y2 carries the fictitious disturbance (eq 9): D21 = 0 for y3.
        rank = ny if t.measured == "y2" else 0
        assert np.linalg.matrix_rank(D12) == 1 and np.linalg.matrix_rank(D21) == rank
        assert D21.shape == (ny, 1 + (ny if t.measured == "y2" else 0))
    # w -> z_L of type 2 equals W_yBL(s) * (x2''/w)(s): an independent product of TFs.
    gp = rw.generalized_plant(P, 2, 50.0, W)
    f = np.array([0.7, 2.2, 9.0])
    Hg = rw.frequency_response(gp.system, f)[0, 0]
    Hv = rw.frequency_response(rw.open_loop(P), f)[rw.STATE_NAMES.index("x2_ddot"), 0]
    np.testing.assert_allclose(Hg, np.asarray(W.body_lateral("B", 50.0)(2j * np.pi * f)) * Hv,
                               rtol=1e-9)
    Hu = rw.frequency_response(gp.system, f)[2, -1]  # z_u from u (type 2: z_L, z_R, z_u)
    np.testing.assert_allclose(Hu, np.asarray(W.control()(2j * np.pi * f)), rtol=1e-9)


@pytest.mark.parametrize("kwargs, message", [
    ({"wu_gain": -1.0}, "wu_gain"),
    ({"corner_hz": {"A": 3.0}}, "corner_hz"),
    ({"noise": {"y2": (1.0,), "y3": (1, 1, 1)}}, "noise"),
    ({"wu_order": 5}, "wu_order"),
])
def test_weights_reject_bad_values(kwargs, message):
    with pytest.raises(ValueError, match=message):
        rw.Weights(**kwargs)


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="controller type"):
        rw.generalized_plant(P, 5, 50.0, rw.Weights())
    with pytest.raises(ValueError, match="gamma"):
        rw.generalized_plant(P, 2, 0.0, rw.Weights())
    with pytest.raises(ValueError, match="m2"):
        rw.VehicleParameters(m2=-1.0)
    with pytest.raises(ValueError, match="roll_inertia"):
        P.with_body_mass(40.0, "free")
    with pytest.raises(ValueError, match="measured"):
        measurement_matrix("y4")


def test_mass_variation_roll_inertia_choice():
    assert P.with_body_mass(50.2).I == P.I
    assert P.with_body_mass(50.2, "scaled").I == pytest.approx(P.I * 50.2 / 30.2)


# ------------------------------------------------------------------ LQG and loops
def _lqg():
    return rw.lqg_controller(P, "y3", rw.LQGTuning(1e-6, 20.0, 1.0, (1e-4, 1e-4, 1e-4)))


def test_lqg_loop_obeys_separation_principle():
    """Closed-loop poles = eig(A - B2 Kc) U eig(A - L C): the loop sign convention."""
    K = _lqg()
    cl = rw.closed_loop(P, K, "y3")
    veh = rw.state_space_plant(P)
    A, B2 = np.asarray(veh.A), np.asarray(veh.B)[:, 1:]
    Cy = measurement_matrix("y3")
    Kc = -np.asarray(K.C)
    L = np.asarray(K.B)
    expected = np.concatenate([np.linalg.eigvals(A - B2 @ Kc), np.linalg.eigvals(A - L @ Cy)])
    got = np.linalg.eigvals(cl.A)
    d = np.abs(got[:, None] - expected[None, :]).min(axis=1)
    assert d.max() <= 1e-6 * np.abs(expected).max()


@pytest.mark.heavy
def test_closed_loop_response_against_time_simulation():
    """Closed-loop |x2/x_R| against integrating the vehicle and controller ODEs together
    (built from the raw matrices, not from :func:`closed_loop`)."""
    K = rw.lqg_controller(P, "y3", rw.LQGTuning(1e-4, 20.0, 1.0, (1e-2, 1e-2, 1e-2)))
    veh = rw.state_space_plant(P)
    A, B = np.asarray(veh.A), np.asarray(veh.B)
    Ak, Bk, Ck = np.asarray(K.A), np.asarray(K.B), np.asarray(K.C)
    Cy = measurement_matrix("y3")
    nk = Ak.shape[0]
    J = np.block([[A, B[:, 1:] @ Ck], [Bk @ Cy, Ak]])  # u = +K y
    f = 3.0
    w = 2 * np.pi * f
    forcing = np.concatenate([B[:, 0], np.zeros(nk)])

    def rhs(t, s):
        return J @ s + forcing * w * np.cos(w * t)  # w = x_R' for x_R = sin(w t)

    cl = rw.closed_loop(P, K, "y3")
    decay = -rw.spectral_abscissa(cl)
    # The slowest pole (pinned near -0.07 by the acceleration measurement) is fitted as
    # a transient term; the others have decayed by exp(-8.8 * 20) at t = 20 s.
    t_end = 22.0
    t = np.linspace(t_end - 2.0, t_end, 2001)
    # Stiff (controller poles to 1e5 rad/s): implicit Radau with the exact Jacobian.
    sol = solve_ivp(rhs, (0, t_end), np.zeros(6 + nk), t_eval=t, rtol=1e-8, atol=1e-12,
                    method="Radau", jac=lambda t, s: J)
    amp = _sine_amplitude(t, sol.y[rw.STATE_NAMES.index("x2_dot")], f, decay) / w
    exact = rw.displacement_responses(cl, [f])["x2"][0]
    # rtol 1e-8 integration; the fitted transient leaves < 1e-4 relative.
    assert amp == pytest.approx(exact, rel=1e-3)


# ------------------------------------------------------------------ discretisation
def test_discretize_tustin_zoh_and_delay():
    K = ct.ss([[-2.0]], [[1.0]], [[3.0]], [[0.5]])
    Ts = 0.005
    zoh = rw.discretize(K, Ts, "zoh")
    assert zoh.A[0, 0] == pytest.approx(np.exp(-2 * Ts))
    tus = rw.discretize(K, Ts, "tustin")
    # Tustin maps s = (2/Ts)(z-1)/(z+1): same DC gain, pole (1 - Ts)/(1 + Ts).
    assert tus.A[0, 0] == pytest.approx((1 - Ts) / (1 + Ts))
    assert ct.dcgain(tus) == pytest.approx(ct.dcgain(K))
    dl = rw.discretize(K, Ts, "tustin", delay=True)
    z = np.exp(1j * 2 * np.pi * 7.0 * Ts)
    assert dl(z) == pytest.approx(tus(z) / z)
    with pytest.raises(ValueError, match="method"):
        rw.discretize(K, Ts, "foh")


def _simulate_sampled(vehicle, Kd, measured, f, t_end, x0=None):
    """Sample-by-sample simulation of the sampled-data loop, x_R = sin(2 pi f t): the
    continuous vehicle is integrated exactly between samples (matrix exponential of the
    vehicle, the held input and a 2-state oscillator generating x_R' = w cos(w t)), built
    from the raw matrices, not from :func:`sampled_closed_loop`. Returns the sample times
    and x2' (and the plant state history when ``x0`` starts it off zero)."""
    from scipy.linalg import expm

    Ts = float(Kd.dt)
    veh = rw.state_space_plant(vehicle)
    A, B = np.asarray(veh.A), np.asarray(veh.B)
    Cy = measurement_matrix(measured)
    w = 2 * np.pi * f
    Aa = np.zeros((9, 9))
    Aa[:6, :6] = A
    Aa[:6, 6] = B[:, 0] * w      # w*cos state
    Aa[:6, 8] = B[:, 1]          # held u
    Aa[6:8, 6:8] = [[0, -w], [w, 0]]  # [cos, sin]' = [[0,-w],[w,0]] [cos, sin]
    Phi = expm(Aa * Ts)
    Ak, Bk, Ck, Dk = (np.asarray(m) for m in (Kd.A, Kd.B, Kd.C, Kd.D))
    n_steps = int(round(t_end / Ts))
    xs = np.zeros(n_steps)
    norms = np.zeros(n_steps)
    state = np.zeros(9)
    state[6] = 1.0
    if x0 is not None:
        state[:6] = x0
    xk = np.zeros(Kd.nstates)
    i2 = rw.STATE_NAMES.index("x2_dot")
    for k in range(n_steps):
        y = Cy @ state[:6]
        u = (Ck @ xk + Dk @ y)[0]
        xk = Ak @ xk + Bk @ y
        state[8] = u
        state = Phi @ state
        xs[k] = state[i2]
        norms[k] = np.linalg.norm(np.concatenate([state[:6], xk]))
    return (np.arange(n_steps) + 1) * Ts, xs, norms


def _check_sampled_response(vehicle, Kd, measured, f, t_end):
    t, xs, _ = _simulate_sampled(vehicle, Kd, measured, f, t_end)
    keep = t > t_end - 3.0
    amp = _sine_amplitude(t[keep], xs[keep], f) / (2 * np.pi * f)
    approx = rw.sampled_response(vehicle, Kd, measured, [f])["x2"][0]
    # Aliased components are attenuated by the plant; 1 % covers them at 1-5 ms.
    assert amp == pytest.approx(approx, rel=1e-2)


def test_sampled_loop_against_simulation():
    """Spectral radius and the fundamental response of the sampled-data loop against a
    sample-by-sample simulation with the continuous vehicle integrated between samples."""
    # A moderate tuning: the cheap-control LQG has poles near -7.7e5 rad/s, beyond 1 ms.
    K = rw.lqg_controller(P, "y3", rw.LQGTuning(1e-4, 20.0, 1.0, (1e-2, 1e-2, 1e-2)))
    Kd = rw.discretize(K, 0.001, "tustin", delay=True)
    assert rw.spectral_radius(rw.sampled_closed_loop(P, Kd, "y3")) < 1
    _check_sampled_response(P, Kd, "y3", 2.0, 30.0)


@needs_hinf
@pytest.mark.parametrize("ctype, gamma, ts_ms, m_design, m_plant, f", [
    (1, 150.0, 5.0, 30.2, 30.2, 5.0),   # Fig. 6 (a), 5 ms
    (4, 40.0, 5.0, 30.2, 30.2, 5.0),    # Fig. 6 (b), 5 ms
    (4, 10.0, 1.0, 30.2, 50.2, 2.0),    # Fig. 8 (a), 1 ms, mass increased
    (4, 10.0, 1.0, 50.2, 30.2, 2.0),    # Fig. 8 (b), 1 ms, mass decreased
])
def test_hinf_sampled_loops_of_figs_6_8_against_simulation(ctype, gamma, ts_ms, m_design,
                                                           m_plant, f):
    """The sampled-data responses drawn in Figs 6 and 8 (Riccati controller, Tustin +
    one-sample delay) against the sample-by-sample simulation."""
    W = rw.Weights(wu_gain=1.661e-4, noise=VARIANT_NOISE)
    measured = "y2" if ctype <= 2 else "y3"
    d = rw.design_hinf(P.with_body_mass(m_design), ctype, gamma, W)
    Kd = rw.discretize(d.controller, ts_ms * 1e-3, "tustin", delay=True)
    plant = P.with_body_mass(m_plant)
    moduli = np.sort(np.abs(np.linalg.eigvals(rw.sampled_closed_loop(plant, Kd, measured).A)))
    assert moduli[-1] < 1
    # The largest modulus is the pinned pole (1 - 7e-7 per step: a constant in the fit);
    # simulate 12 time constants of the next one.
    tau = -ts_ms * 1e-3 / np.log(moduli[-2])
    _check_sampled_response(plant, Kd, measured, f, max(30.0, 12 * tau))


@needs_hinf
def test_type2_sampled_loop_instability_against_simulation():
    """Fig. 6's type 2 at gamma = 95 sampled at 5 ms is unstable: the simulated loop grows
    per sample at the spectral radius of :func:`sampled_closed_loop`."""
    W = rw.Weights(wu_gain=1.661e-4)
    d = rw.design_hinf(P, 2, 95.0, W)
    Kd = rw.discretize(d.controller, 0.005, "tustin", delay=True)
    rho = rw.spectral_radius(rw.sampled_closed_loop(P, Kd, "y2"))
    assert rho > 1
    _, _, norms = _simulate_sampled(P, Kd, "y2", 5.0, 0.5)
    k = np.arange(norms.size)
    late = k >= 40
    slope = np.polyfit(k[late], np.log(norms[late]), 1)[0]
    # A complex dominant pair makes the norm oscillate about the exponential: 2 %.
    assert np.exp(slope) == pytest.approx(rho, rel=2e-2)


# ------------------------------------------------------------------ controller zeros
def _two_channel_controller():
    """K(s) = [(s + 1), 2 (s + 5)] / ((s + 2)(s + 3)), observable canonical form."""
    A = np.array([[-5.0, 1.0], [-6.0, 0.0]])
    B = np.array([[1.0, 2.0], [1.0, 10.0]])
    return ct.ss(A, B, [[1.0, 0.0]], [[0.0, 0.0]])


def _tustin(s, Ts):
    return (1 + s * Ts / 2) / (1 - s * Ts / 2)


@pytest.mark.parametrize("delay", [False, True])
def test_channel_zeros_are_tustin_images_of_the_continuous_zeros(delay):
    Ts = 1e-3
    zs = rw.channel_zeros(rw.discretize(_two_channel_controller(), Ts, "tustin", delay))
    for cz, s0 in zip(zs, (-1.0, -5.0), strict=True):
        # Relative degree 1: Tustin adds a zero at z = -1; the delay only a pole at 0.
        np.testing.assert_allclose(np.sort(cz.zeros.real), [-1.0, _tustin(s0, Ts)],
                                   rtol=1e-10, atol=1e-12)
        assert np.abs(cz.zeros.imag).max() < 1e-12
        assert cz.nearest_real_zero == pytest.approx(_tustin(s0, Ts), rel=1e-12)
        # |1 - z| = |s0| Ts / (1 + |s0| Ts / 2), exactly.
        assert cz.zero_distance == pytest.approx(-s0 * Ts / (1 - s0 * Ts / 2), rel=1e-8)
        nearest = min((_tustin(-2.0, Ts), _tustin(-3.0, Ts)), key=lambda p: abs(p - _tustin(
            s0, Ts)))
        assert cz.nearest_pole == pytest.approx(nearest, rel=1e-12)
        assert cz.pole_gap == pytest.approx(abs(nearest - _tustin(s0, Ts)), rel=1e-6)
        assert rw.tustin_to_s(cz.nearest_real_zero, Ts) == pytest.approx(s0, rel=1e-6)


def test_channel_zeros_zoh_near_exp_sT():
    """ZOH: the zero of a slow continuous zero lies near e^{s0 T} (to O(T^2))."""
    Ts = 1e-3
    zs = rw.channel_zeros(rw.discretize(_two_channel_controller(), Ts, "zoh"))
    for cz, s0 in zip(zs, (-1.0, -5.0), strict=True):
        assert cz.zero_distance == pytest.approx(1 - np.exp(s0 * Ts), rel=1e-2)


def test_channel_zeros_decoupling_zero_cancels_a_pole():
    """A mode not driven by a channel appears as a zero that cancels it exactly."""
    K = ct.ss(np.diag([-2.0, -3.0]), [[1.0, 1.0], [0.0, 1.0]], [[1.0, 1.0]], [[0.0, 0.0]])
    cz = rw.channel_zeros(rw.discretize(K, 1e-3, "tustin"))[0]  # 1/(s + 2): mode -3 hidden
    assert cz.nearest_real_zero == pytest.approx(_tustin(-3.0, 1e-3), rel=1e-12)
    assert cz.pole_gap < 1e-12


def test_channel_zeros_reject_bad_input():
    K = _two_channel_controller()
    with pytest.raises(ValueError, match="discrete"):
        rw.channel_zeros(K)
    with pytest.raises(ValueError, match="one output"):
        rw.channel_zeros(ct.ss(K.A, K.B, np.eye(2), np.zeros((2, 2)), 1e-3))
    with pytest.raises(ValueError, match="real_tol"):
        rw.channel_zeros(rw.discretize(K, 1e-3), real_tol=1.0)


@needs_hinf
def test_channel_zeros_of_type2_controller_against_continuous_zeros():
    """Type 2 at gamma = 95: the nearest real zero of each discretised channel is the
    Tustin image of a zero of the continuous channel (control.zeros of the continuous
    system), at 1 and 5 ms."""
    W = rw.Weights(wu_gain=1.661e-4)
    K = rw.design_hinf(P, 2, 95.0, W).controller
    for Ts in (1e-3, 5e-3):
        for cz in rw.channel_zeros(rw.discretize(K, Ts, "tustin", delay=True)):
            s_cont = np.asarray(K[0, cz.channel].zeros(), dtype=complex)
            real = s_cont[np.abs(s_cont.imag) < 1e-9].real
            images = _tustin(real, Ts)
            expected = images[np.argmin(np.abs(1 - images))]
            assert cz.nearest_real_zero == pytest.approx(expected, abs=1e-9 * Ts)
            assert cz.zero_distance == pytest.approx(abs(1 - expected), rel=1e-5)


def test_min_stable_level():
    assert rw.min_stable_level([1, 2, 4, 8], [False, True, True, True]) == 2
    assert rw.min_stable_level([1, 2, 4, 8], [True, False, True, True]) == 4
    assert np.isnan(rw.min_stable_level([1, 2], [True, False]))


# ------------------------------------------------------------------ H-infinity designs
@needs_hinf
def test_hinf_design_type4_loop_and_pinned_pole():
    from servorepro.hinf import closed_loop, hinf_norm

    W = rw.Weights(wu_gain=1.661e-4, noise=VARIANT_NOISE)
    d = rw.design_hinf(P, 4, 40.0, W)
    gp = rw.generalized_plant(P, 4, 40.0, W)
    lft = closed_loop(gp.system, d.controller, gp.nmeas, gp.ncon)  # servorepro.hinf's LFT
    # The achieved norm is below the level and recomputed independently here.
    assert hinf_norm(lft) == pytest.approx(d.gamma_achieved, rel=1e-5)
    assert d.gamma_achieved <= 1.01 * d.gamma_opt * (1 + 1e-6)
    # Every pole of our vehicle loop is a pole of the generalised-plant loop (sign check).
    ours = np.linalg.eigvals(rw.closed_loop(P, d.controller, "y3").A)
    theirs = np.linalg.eigvals(lft.A)
    assert np.abs(ours[:, None] - theirs[None, :]).min(axis=1).max() < 1e-6 * np.abs(
        theirs).max()
    # alpha_cm is the pole pinned at -d_x2/sqrt(2) (acceleration measurement zeros at s=0).
    assert rw.spectral_abscissa(rw.closed_loop(P, d.controller, "y3")) == pytest.approx(
        -1e-3 / np.sqrt(2), rel=1e-6)


# ------------------------------------------------------------------ fast targets
@pytest.mark.parametrize("name", ["railway_table1", "railway_fig4"])
def test_fast_targets_check(built, name):
    checks = built(name)
    assert set(checks["status"]) <= OK_STATUSES, checks[~checks["status"].isin(OK_STATUSES)]


@pytest.mark.heavy
@needs_hinf
@pytest.mark.parametrize("name", ["railway_table2", "railway_fig6", "railway_fig8",
                                  "railway_fig9", "railway_fig10"])
def test_synthesis_targets_check(railway_built, name):
    checks = railway_built(name)
    assert set(checks["status"]) <= OK_STATUSES, checks[~checks["status"].isin(OK_STATUSES)]


@needs_hinf
def test_controller_depends_only_on_gamma_times_cu():
    """Scaling every performance output by gamma leaves the H-infinity controller
    unchanged: the design at (gamma, cu) equals that at (2 gamma, cu/2). The calibration
    of cu (threshold exactly proportional to 1/cu) rests on this."""
    W1 = rw.Weights(wu_gain=2e-4)
    W2 = rw.Weights(wu_gain=1e-4)
    d1 = rw.design_hinf(P, 2, 60.0, W1)
    d2 = rw.design_hinf(P, 2, 120.0, W2)
    # Optimal levels scale by 1/2 (z scaled by 1/2) within the bisection tolerance.
    assert d2.gamma_opt == pytest.approx(d1.gamma_opt / 2, rel=3e-4)
    f = np.array([1.0, 5.0, 20.0])
    K1 = rw.frequency_response(d1.controller, f)
    K2 = rw.frequency_response(d2.controller, f)
    np.testing.assert_allclose(K1, K2, rtol=5e-2)  # central controllers at slightly
    # different relative levels (bisection rtol 1e-4): close, not identical.


@needs_hinf
def test_lmi_and_riccati_optimal_levels_agree_on_railway_plant():
    pytest.importorskip("cvxpy")
    from servorepro.hinf import lmi_synthesis

    W = rw.Weights(wu_gain=1.661e-4, noise=VARIANT_NOISE)
    d = rw.design_hinf(P, 4, 40.0, W)
    gp = rw.generalized_plant(P, 4, 40.0, W)
    res = lmi_synthesis(gp.system, gp.nmeas, gp.ncon)
    assert res.info["gamma_opt"] == pytest.approx(d.gamma_opt, rel=1e-3)


@needs_hinf
def test_as_printed_type4_is_singular_riccati_refuses_lmi_solves():
    """Types 3/4 as printed (no y3 noise, D21 = 0): the Riccati method is refused with a
    clear message; the LMI gives a stabilising controller whose level is the eps -> 0
    limit of the regularised Riccati variant."""
    pytest.importorskip("cvxpy")
    W = rw.Weights(wu_gain=1.661e-4)
    with pytest.raises(ValueError, match="D21"):
        rw.design_hinf(P, 4, 40.0, W)
    d = rw.design_hinf(P, 4, 40.0, W, method="lmi")
    assert rw.spectral_abscissa(rw.closed_loop(P, d.controller, "y3")) < 0
    v = rw.design_hinf(P, 4, 40.0, rw.Weights(wu_gain=1.661e-4, noise={
        "y2": (1.0, 0.1), "y3": (1e-4, 1e-4, 1e-5)}))
    assert v.gamma_opt == pytest.approx(d.gamma_opt, rel=1e-3)


# ------------------------------------------------------------------ levels of nearby designs
W_CAL = rw.Weights(wu_gain=1.661e-4)


@needs_hinf
def test_check_level_accepts_above_and_rejects_below_the_optimum():
    from servorepro.hinf import riccati_synthesis

    gp = rw.generalized_plant(P, 2, 95.0, W_CAL)
    opt = riccati_synthesis(gp.system, gp.nmeas, gp.ncon).gamma_certified
    above = rw.check_level(gp, 1.05 * opt)
    assert above.accepted and above.achieved <= 1.05 * opt
    assert np.isfinite(above.omega_peak)
    for level in (0.999 * opt, 0.9 * opt, 0.3 * opt):
        t = rw.check_level(gp, level, probes=(0.0, above.omega_peak))
        assert not t.accepted, t


@needs_hinf
@pytest.mark.parametrize("factor", [1 / 3, 0.999, 1.0, 1.3, 5.0])
def test_bracketed_level_agrees_with_the_full_bisection(factor):
    """From any guess, good or far off, the bracketed bisection ends within its rtol of
    the full bisection's level, at a level the full check accepts."""
    from servorepro.hinf import riccati_synthesis

    gp = rw.generalized_plant(P, 2, 95.0, W_CAL)
    opt = riccati_synthesis(gp.system, gp.nmeas, gp.ncon, rtol=1e-4).gamma_certified
    level, trials = rw.bracketed_level(gp, factor * opt, rtol=1e-4)
    assert level == pytest.approx(opt, rel=2e-4)
    assert rw.check_level(gp, level).accepted
    if abs(factor - 1.0) < 1e-2:  # a good guess: a short bracket, not a full bisection
        assert len(trials) < 12


@needs_hinf
def test_bracketed_level_rejects_bad_arguments():
    gp = rw.generalized_plant(P, 2, 95.0, W_CAL)
    with pytest.raises(ValueError, match="guess"):
        rw.bracketed_level(gp, -1.0)
    with pytest.raises(ValueError, match="spread"):
        rw.bracketed_level(gp, 100.0, spread=2.0)


@needs_hinf
def test_design_family_first_design_is_design_hinf_and_later_ones_agree():
    fam = rw.DesignFamily(P, 2, W_CAL, backoff=1.01)
    first = fam.design(95.0)
    ref = rw.design_hinf(P, 2, 95.0, W_CAL)
    assert first.gamma_opt == ref.gamma_opt  # the same bisection from scratch
    np.testing.assert_array_equal(first.controller.A, ref.controller.A)
    for g in (80.0, 120.0, 101.0):
        d = fam.design(g)
        assert d.n_solves < 15  # bracketed, not bisected from scratch
        assert d.gamma_opt == pytest.approx(rw.design_hinf(P, 2, g, W_CAL).gamma_opt,
                                            rel=2e-4)
        assert d.gamma_achieved <= 1.01 * d.gamma_opt * (1 + 1e-6)
    assert fam.design(101.0) is fam.design(101.0)
    # Another back-off reuses the level and builds its own controller.
    d2 = fam.design(101.0, backoff=1.1)
    assert d2.n_solves == 0 and d2.gamma_opt == fam.design(101.0).gamma_opt
    assert d2.gamma_achieved > fam.design(101.0).gamma_achieved


def test_family_key_and_refusals():
    noisy = rw.Weights(wu_gain=1.661e-4, noise=VARIANT_NOISE)
    other = rw.Weights(wu_gain=1.661e-4, noise={"y2": (1.0, 0.1), "y3": (1.0, 1.0, 0.1)})
    assert rw.family_key(2, noisy) == rw.family_key(2, other)  # y3 noise: not in type 2
    assert rw.family_key(4, noisy) != rw.family_key(4, other)
    assert rw.family_key(2, noisy) != rw.family_key(1, noisy)
    with pytest.raises(ValueError, match="D21"):
        rw.DesignFamily(P, 4, W_CAL)
    with pytest.raises(ValueError, match="backoff"):
        rw.DesignFamily(P, 2, W_CAL, backoff=0.9)


@pytest.mark.heavy
@needs_hinf
def test_stability_threshold_with_a_family_agrees_with_full_bisections():
    grid = np.array([50.0, 200.0])
    full = rw.design.stability_threshold(P, 2, W_CAL, grid, 1.01, xtol=0.01)
    fam = rw.DesignFamily(P, 2, W_CAL, backoff=1.01)
    warm = rw.design.stability_threshold(P, 2, W_CAL, grid, 1.01, xtol=0.01, family=fam)
    assert warm == pytest.approx(full, rel=0.03)
    assert 80.0 < warm < 110.0  # the calibrated type-2 threshold (about 95)
    with pytest.raises(ValueError, match="family"):
        rw.design.stability_threshold(P, 4, VARIANT_W, grid, 1.01, family=fam)


@needs_hinf
def test_instability_threshold_with_a_family_agrees_with_full_bisections():
    """Brent's method on alpha_Km with bracketed levels finds the threshold of the full
    bisections to within the bisection tolerance (levels within rtol 1e-4)."""
    full = rw.design.controller_instability_threshold(P, 2, W_CAL, 80.0, 120.0, xtol=1e-3)
    fam = rw.DesignFamily(P, 2, W_CAL, backoff=1.01)
    warm = rw.design.controller_instability_threshold(P, 2, W_CAL, 80.0, 120.0, xtol=1e-3,
                                                      family=fam)
    assert warm == pytest.approx(full, rel=2e-3)
    assert len(fam.levels) >= 3  # the designs were made (and kept) by the family
    with pytest.raises(ValueError, match="family"):
        rw.design.controller_instability_threshold(P, 4, VARIANT_W, 80.0, 120.0, family=fam)


VARIANT_W = rw.Weights(wu_gain=1.661e-4, noise=VARIANT_NOISE)


def test_zoh_vehicle_is_the_sampled_plant_and_shared():
    from servorepro.railway.analysis import zoh_vehicle

    A, B = zoh_vehicle(P, 1e-3)
    ref = ct.sample_system(rw.state_space_plant(P), 1e-3, method="zoh")
    np.testing.assert_array_equal(A, ref.A)
    np.testing.assert_array_equal(B, ref.B)
    assert zoh_vehicle(P, 1e-3)[0] is A and not A.flags.writeable


# ------------------------------------------------------------------ sampled-loop analysis
def test_band_mean_db():
    f = np.geomspace(1.0, 40.0, 50)
    assert rw.band_mean_db(f, np.full_like(f, 10.0), (3.0, 10.0)) == pytest.approx(20.0)
    mag = np.where(f < 5.0, 1.0, 100.0)
    sel = (f >= 3.0) & (f <= 10.0)
    expected = 40.0 * np.count_nonzero(sel & (f >= 5.0)) / np.count_nonzero(sel)
    assert rw.band_mean_db(f, mag, (3.0, 10.0)) == pytest.approx(expected)
    with pytest.raises(ValueError, match="band"):
        rw.band_mean_db(f, mag, (50.0, 60.0))


def test_sampled_loop_stable_lqg_matches_its_parts():
    tuning = rw.LQGTuning(1e-6, 20.0, 1.0, (1e-4, 1e-4, 1e-4))
    Kd = rw.discretize(rw.lqg_controller(P, "y3", tuning), 2e-4, "tustin", True)
    f = np.geomspace(1.0, 40.0, 30)
    sl = rw.sampled_loop(P, Kd, "y3", f)
    assert sl.stable and sl.unstable_hz == ()
    assert sl.rho == rw.spectral_radius(rw.sampled_closed_loop(P, Kd, "y3"))
    np.testing.assert_array_equal(sl.x2, rw.sampled_response(P, Kd, "y3", f)["x2"])
    assert sl.band_mean_db((3.0, 10.0)) == rw.band_mean_db(f, sl.x2, (3.0, 10.0))
    assert sl.describe().startswith(f"{sl.rho:.7f}")


def test_sampled_loop_unstable_has_no_response_and_names_its_modes():
    Ts = 1e-3
    Kd = ct.ss([[0.5]], [[1.0, 0.0]], [[5e4]], [[0.0, 0.0]], Ts)  # large positive feedback
    f = np.geomspace(1.0, 40.0, 10)
    sl = rw.sampled_loop(P, Kd, "y2", f)
    ev = np.linalg.eigvals(rw.sampled_closed_loop(P, Kd, "y2").A)
    assert not sl.stable and sl.rho == pytest.approx(np.abs(ev).max())
    expected = sorted({round(abs(np.angle(e)) / (2 * np.pi * Ts), 1) for e in ev
                       if abs(e) >= 1})
    assert list(sl.unstable_hz) == expected and expected
    assert np.isnan(sl.x2).all() and np.isnan(sl.phi).all()
    assert np.isnan(sl.band_mean_db((3.0, 10.0)))
    assert "UNSTABLE" in sl.describe()


def test_design_family_prediction_is_exact_on_a_power_law():
    fam = rw.DesignFamily(P, 2, W_CAL)
    fam.levels.update({g: 50.0 * g**-0.8 for g in (10.0, 20.0, 40.0)})
    guess, spread = fam.predict(30.0)
    assert guess == pytest.approx(50.0 * 30.0**-0.8, rel=1e-12)
    assert spread == 2 * fam.rtol
    assert rw.DesignFamily(P, 2, W_CAL).predict(30.0) is None


# ------------------------------------------------------------------ figure labels
def test_math_label_writes_symbols_in_mathtext():
    from servorepro.targets.railway_common import _math_label

    assert _math_label("Riccati, ε = 0.001 on y3 (variant)") == (
        "Riccati, ε = 0.001 on $y_3$ (variant)")
    assert _math_label("W_u shape (zero, pole) [Hz]: (1, 2)") == (
        "$W_{u}$ shape (zero, pole) [Hz]: (1, 2)")
    assert _math_label("W_yBL, W_yBR = 1·W_yBL") == "$W_{yBL}$, $W_{yBR}$ = 1·$W_{yBL}$"
    assert _math_label("x1_ddot x2_ddot phi_ddot") == (
        r"$\ddot{x}_1$ $\ddot{x}_2$ $\ddot{\varphi}$")
    assert _math_label("corner fB [Hz]: 3") == "corner $f_B$ [Hz]: 3"
    assert _math_label("type 3, y23x") == "type 3, y23x"


def test_plot_fig9_renders_its_mathtext():
    """The plot is a thin use of its data: synthetic data, every label parsed on drawing."""
    from servorepro.targets.railway_mass import Fig9Curve, Fig9Data, plot_fig9

    ratios = np.geomspace(0.5, 2.0, 9)
    curves = [Fig9Curve(30.2, "lmi", "LMI, as printed", "C0", -1e-3 * ratios, (0.4, 2.5),
                        (0.4, 2.4)),
              Fig9Curve(30.2, "riccati", "Riccati, ε = 0.001 on y3 (variant)", "C0",
                        -7e-4 * np.ones_like(ratios), (0.4, 3.0), (0.4, 2.9))]
    fig = plot_fig9(Fig9Data(ratios, "lmi", curves, -7.07e-4))
    fig.canvas.draw()  # a mathtext parse error raises here
    texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert texts[1] == "design $m_2$ = 30.2 kg (Riccati, ε = 0.001 on $y_3$ (variant))"
    assert texts[2].startswith(r"$-d_{x_2}/\sqrt{2}$ = -7.07e-04")
    assert fig.axes[0].get_ylabel().startswith(r"$\alpha_{cm}$")
