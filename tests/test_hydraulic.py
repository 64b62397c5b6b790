"""Hydraulic soft servo (000): model, lock handling, solvers against each other, tail limit,
conversion. Tolerances come from the integration accuracy (rtol 1e-9..1e-10 for the
reference, the splitting error for the fast solver), not from the paper."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

from servorepro.fileio import InputError
from servorepro.hydraulic import (
    DimensionalServo,
    SoftServo,
    SolverError,
    from_nondimensional,
    lock_ratio,
    solve_fast,
    solve_reference,
    to_nondimensional,
)
from servorepro.hydraulic.analysis import (
    OUTCOME_COLUMNS,
    _bisection_tree,
    _walk_tree,
    any_overshoot_rf,
    bracket_rf,
    critical_rf,
    critical_tau,
    cube,
    monotone_violations,
    pair_ratio,
    read_sweep,
    sweep,
    threshold_scan,
)
from servorepro.hydraulic.fast import _u_split_saturated
from servorepro.hydraulic.model import lock_crossing, rhs

METHODS = ["BDF", "Radau", "LSODA", "DOP853", "RK45"]
OVERSHOOT_CASE = SoftServo(tau=0.6, C_L=0.25, R_f=0.0)  # Delta Y = 0.133 (§5.2)
FAST = {"h_rel": 2.5e-3, "eta": 5e-2, "lock_resolution": 0.05, "amp_stop": 1e-6}


def g_every_method(servo: SoftServo, lock_handling: bool) -> dict[str, float]:
    out = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # overflow without lock handling
        for m in METHODS:
            o, _ = solve_reference(servo, method=m, rtol=1e-9, atol=1e-12, amp_stop=1e-3,
                                   lock_handling=lock_handling)
            out[m] = o.G
    return out


# ------------------------------------------------------------------ model
def test_parameters_are_validated_with_names():
    with pytest.raises(ValueError, match="tau"):
        SoftServo(tau=0.0, C_L=1.0, R_f=0.0)
    with pytest.raises(ValueError, match="C_L"):
        SoftServo(tau=1.0, C_L=-1.0, R_f=0.0)
    with pytest.raises(ValueError, match="R_f"):
        SoftServo(tau=1.0, C_L=1.0, R_f=-0.1)
    with pytest.raises(ValueError, match="treatment.*as_written"):
        SoftServo(tau=1.0, C_L=1.0, R_f=0.0, treatment="squared")
    with pytest.raises(ValueError, match="treatment.*relief_clip"):
        solve_fast(1.0, 1.0, 0.0, treatment="squared")


def test_initial_state_is_the_saturation_equilibrium():
    # eq (19): X = V = 1, Y = -1 - R_f gives Z = 1, dX/dT = 0 and dV/dT = 0
    for r in (0.0, 0.7):
        dy, dv, dx, p = rhs(-1.0 - r, 1.0, 1.0, 1.0, 0.5, 2.0, r)
        assert (dy, dv, dx, p) == (1.0, 0.0, 0.0, 0.0)


def test_orifice_law_is_eq17_with_the_acceleration():
    # The explicit form must satisfy V = X sqrt(1 - C_L dV/dT sgn X) (corrected eq 17).
    rng = np.random.default_rng(1)
    x = rng.uniform(0.05, 1.0, 50) * rng.choice([-1, 1], 50)
    v = x * rng.uniform(0.1, 1.3, 50)
    C_L = 0.7
    _, dv, _, _ = rhs(0.0, v, x, np.sign(x), 1.0, C_L, 0.0)
    np.testing.assert_allclose(v, x * np.sqrt(1.0 - C_L * dv * np.sign(x)), rtol=1e-12)


def test_lock_ratio_and_crossing_are_the_exact_local_solution():
    C_L, a = np.array([0.25, 1.0, 10.0]), np.array([0.1, 0.5, 0.3])
    rho = lock_ratio(C_L, a)
    np.testing.assert_allclose(rho * rho - C_L * a * rho - 1.0, 0.0, atol=1e-12)
    # V = rho X with dX/dT = -a satisfies C_L dV/dT = 1 - V^2/X^2 (approach) and 1/rho
    # the mirrored equation (leave): the acceleration jumps from rho a to a/rho.
    np.testing.assert_allclose(-C_L * rho * a, 1.0 - rho ** 2, rtol=1e-12)
    np.testing.assert_allclose(-C_L * a / rho, -1.0 + 1.0 / rho ** 2, rtol=1e-12)
    tau, Y = 0.5, 0.2
    xi = 1e-8
    y, v, x, dt, yc, p_in, p_out = lock_crossing(Y, lock_ratio(1.0, Y / tau) * xi, xi, 1.0,
                                                 tau, 1.0, 0.0, False)
    assert x < 0 and v < 0 and dt > 0 and abs(yc - Y) < 1e-12
    assert p_in == pytest.approx(lock_ratio(1.0, Y / tau) ** 2 - 1, rel=1e-6)


# ------------------------------------------------------------------ lock handling
def test_lock_handled_gives_the_same_G_with_every_scipy_method():
    g = g_every_method(OVERSHOOT_CASE, lock_handling=True)
    ref = g["BDF"]
    for m, val in g.items():
        assert val == pytest.approx(ref, rel=1e-6), m
    o, _ = solve_reference(OVERSHOOT_CASE)
    assert o.n_locks >= 1 and o.delta_Y == pytest.approx(0.1329, abs=1e-4)


def test_without_lock_handling_the_method_comparison_fails_loudly():
    # Stepping straight through X = 0 (s = sgn X) breaks Radau, DOP853 and RK45 here
    # (LSODA and BDF may survive a given case: that is why every method is run).
    with pytest.raises(SolverError, match="tau=0.6.*C_L=0.25"):
        g_every_method(OVERSHOOT_CASE, lock_handling=False)


def test_reference_methods_agree_where_g_is_set_at_a_lock():
    # C_L = 10, tau = 10: max |P| sits just before the first crossing (|X| ~ 1e-3)
    sv = SoftServo(10.0, 10.0, 0.0)
    a, _ = solve_reference(sv, method="BDF", rtol=1e-10, amp_stop=1e-2)
    b, _ = solve_reference(sv, method="Radau", rtol=1e-10, amp_stop=1e-2)
    assert a.G == pytest.approx(b.G, rel=1e-7)
    assert a.n_locks >= 1


# ------------------------------------------------------------------ tail limit
def _linear_response(tau, R_f, y0, v0, t):
    """tau Y'' + (1 + R_f) Y' + Y = 0, integrated by scipy at tight tolerance."""
    sol = solve_ivp(lambda _t, u: [u[1], -(u[0] + (1 + R_f) * u[1]) / tau], (0, t[-1]),
                    [y0, v0], t_eval=t, rtol=1e-12, atol=1e-18)
    return sol.y[0]


@pytest.mark.parametrize("tau, R_f", [(0.6, 0.0), (2.0, 0.4)])
def test_small_amplitude_limit_is_the_linear_second_order_system(tau, R_f):
    amp = 1e-5
    y0, v0 = -amp, amp  # X = V at small amplitude
    sv = SoftServo(tau, 0.5, R_f)
    _, tr = solve_reference(sv, initial=(y0, v0, v0), amp_stop=1e-3 * amp, atol=1e-11 * amp,
                            rtol=1e-10, samples_per_segment=200)
    a = tr.arrays(sv)
    lin = _linear_response(tau, R_f, y0, v0, a["T"])
    # the nonlinearity is O(C_L * amplitude / tau) relative
    assert np.max(np.abs(a["Y"] - lin)) <= 1e-3 * amp


def test_successive_overshoot_ratio_approaches_the_linear_value():
    # spec trap 2: at tau = 0.6 the tail peaks shrink by exp(-pi zeta / sqrt(1 - zeta^2))
    tau = 0.6
    sv = SoftServo(tau, 0.25, 0.0)
    _, tr = solve_reference(sv, samples_per_segment=400)
    a = tr.arrays(sv)
    cross = np.flatnonzero(np.diff(np.sign(a["X"])) != 0)
    peaks = np.abs(a["Y"][cross])  # Y extremes sit at the locks (V = 0 only there)
    zeta = 1.0 / (2.0 * np.sqrt(tau))
    linear = np.exp(-np.pi * zeta / np.sqrt(1 - zeta ** 2))
    ratios = peaks[1:] / peaks[:-1]
    assert abs(ratios[0] - linear) > abs(ratios[-1] - linear)  # nonlinear at first
    assert ratios[-1] == pytest.approx(linear, rel=5e-3)


# ------------------------------------------------------------------ fast vs reference
SAMPLE = [(0.1, 0.25, 0.0), (0.1, 10.0, 2.0), (0.15, 0.25, 2.0), (0.3, 0.25, 0.0),
          (0.3, 0.25, 1.0), (0.3, 1.0, 0.0), (0.6, 1.0, 0.0), (0.8, 0.25, 0.0),
          (1.5, 3.0, 0.6), (2.0, 4.0, 0.4), (4.0, 7.0, 1.2), (10.0, 10.0, 0.0)]


@pytest.fixture(scope="module")
def fast_and_reference():
    tau, C_L, R_f = (np.array(c) for c in zip(*SAMPLE, strict=True))
    fast = solve_fast(tau, C_L, R_f, **FAST)
    ref = [solve_reference(SoftServo(*c), rtol=1e-10)[0] for c in SAMPLE]
    return fast, ref


@pytest.mark.heavy  # reference solves of a grid sample
def test_fast_solver_meets_the_error_bound_on_a_grid_sample(fast_and_reference):
    fast, ref = fast_and_reference
    g_ref = np.array([o.G for o in ref])
    worst = np.max(np.abs(fast["G"] / g_ref - 1.0))
    assert worst <= 1e-4, f"worst relative G error {worst:.3g}"
    dy = np.max(np.abs(fast["delta_Y"] - np.array([o.delta_Y for o in ref])))
    assert dy <= 1e-4
    assert np.array_equal(fast["valid"], np.array([o.valid for o in ref]))
    assert np.all(fast["settled"])


def test_fast_error_is_second_order_in_the_step():
    # halving h_rel must divide the error by ~4 (Strang splitting of exact sub-flows)
    case = (0.8, 0.25, 0.0)
    ref = solve_reference(SoftServo(*case), rtol=1e-11, atol=1e-13)[0].G
    e1 = abs(solve_fast(*case, h_rel=8e-3)["G"][0] / ref - 1)
    e2 = abs(solve_fast(*case, h_rel=4e-3)["G"][0] / ref - 1)
    assert 3.0 < e1 / e2 < 5.0


# ------------------------------------------------------------------ relief clip
def test_relief_clip_keeps_pressure_within_supply():
    sv = SoftServo(0.3, 4.0, 0.0, treatment="relief_clip")
    o, _ = solve_reference(sv, amp_stop=1e-5)
    as_written, _ = solve_reference(SoftServo(0.3, 4.0, 0.0), amp_stop=1e-5)
    assert as_written.max_abs_P > 1.0  # cavitates as written
    assert o.max_abs_P <= 1.0 + 1e-9 and o.valid and o.settled


def test_reference_carries_the_velocity_through_an_open_relief_valve():
    # At (3, 2, 0) the relief valve is open (P = -1) as X reaches 0 with V > 0: V keeps
    # its sign through X = 0 and, with |P| = 1, falls at the rate 1/C_L, so the largest Y
    # is Y(X = 0) + C_L V(X = 0)^2 / 2 (no lock: V does not jump to the slow manifold).
    sv = SoftServo(3.0, 2.0, 0.0, treatment="relief_clip")
    o, traj = solve_reference(sv, amp_stop=1e-5, t_max=4.0, samples_per_segment=400)
    a = traj.arrays(sv)
    k = np.flatnonzero((a["X"][:-1] > 0) & (a["X"][1:] <= 0))[0]
    f = a["X"][k] / (a["X"][k] - a["X"][k + 1])
    y_c, v_c = (a[c][k] + f * (a[c][k + 1] - a[c][k]) for c in ("Y", "V"))
    assert v_c > 0.05 and np.any((a["X"] < 0) & (a["V"] > 0))
    assert o.delta_Y == pytest.approx(y_c + 0.5 * sv.C_L * v_c ** 2, abs=1e-8)


def test_saturated_ratio_splitting_is_second_order_near_the_lock():
    # the step in u = V/X with the valve input frozen at Z = -1: X exact, V to O(h^3)
    tau, C_L, R_f, y0, x0 = 4.0, 2.0, 0.3, 1.28, 0.01
    v0 = 1.3 * x0
    errors = []
    for h in (4e-3, 2e-3, 1e-3):
        ref = solve_ivp(lambda _t, u: rhs(*u, 1.0, tau, C_L, R_f, True)[:3], (0.0, h),
                        [y0, v0, x0], method="Radau", rtol=1e-13, atol=1e-16).y[:, -1]
        _, y1, x1, v1 = _u_split_saturated(*(np.array([c]) for c in (y0, v0, x0, tau, C_L,
                                                                     -1.0, h)))
        assert x1[0] == pytest.approx(ref[2], abs=1e-14)
        errors.append(abs(v1[0] - ref[1]))
    assert 6.0 < errors[0] / errors[1] < 10.0 and 6.0 < errors[1] / errors[2] < 10.0


# cavitating as written (|P| clipped at once), re-saturating valve, overshoot with locks;
# the hard cases: the valve input saturated at a lock (4, 2, 0.3), the relief valve open
# through X = 0 (3, 2, 0), max|P| grazing 1 (C_L within 1e-3 of the clip's onset)
CLIP_SAMPLE = [(0.3, 4.0, 0.0), (0.8, 0.25, 0.0), (0.6, 1.0, 0.0), (2.0, 4.0, 0.4),
               (1.5, 3.0, 0.6), (0.3, 1.0, 1.0), (4.0, 2.0, 0.3), (3.0, 2.0, 0.0),
               (3.0, 1.7901092, 0.3)]


@pytest.mark.heavy
def test_fast_relief_clip_meets_the_error_bound_against_the_reference():
    tau, C_L, R_f = (np.array(c) for c in zip(*CLIP_SAMPLE, strict=True))
    fast = solve_fast(tau, C_L, R_f, treatment="relief_clip", **FAST)
    ref = [solve_reference(SoftServo(*c, treatment="relief_clip"))[0] for c in CLIP_SAMPLE]
    g_ref = np.array([o.G for o in ref])
    assert np.max(np.abs(fast["G"] / g_ref - 1.0)) <= 1e-4
    assert np.max(np.abs(fast["delta_Y"] - np.array([o.delta_Y for o in ref]))) <= 1e-4
    assert np.all(fast["max_abs_P"] <= 1.0) and np.all(fast["valid"]) and np.all(fast["settled"])
    np.testing.assert_allclose(fast["max_abs_Z"], [o.max_abs_Z for o in ref], rtol=1e-4)
    assert fast["max_abs_Z"][0] > 1.0  # the valve re-saturates: the Z clip is exercised


def test_sweep_labels_treatment_and_solver():
    df = sweep([0.3], [0.25], [0.0, 1.0], fast=FAST)
    assert set(df["treatment"]) == {"as_written"} and set(df["solver"]) == {"fast"}
    assert len(df) == 2
    clip = sweep([0.3], [4.0], [0.0], "relief_clip", fast=FAST)
    assert list(clip["solver"]) == ["fast"] and clip["max_abs_P"].iloc[0] <= 1.0
    ref = sweep([0.3], [4.0], [0.0], "relief_clip", reference={"amp_stop": 1e-5},
                solver="reference")
    assert list(ref["solver"]) == ["reference"]
    assert ref["G"].iloc[0] == pytest.approx(clip["G"].iloc[0], rel=1e-4)
    with pytest.raises(ValueError, match="solver.*'fast', 'reference'"):
        sweep([0.3], [4.0], [0.0], solver="exact")


def test_sweep_reports_progress(caplog):
    with caplog.at_level("INFO", logger="servorepro.hydraulic.analysis"):
        sweep([0.3], [0.25], [0.0, 1.0], fast=FAST)
    text = caplog.text
    assert "hydraulic sweep (as_written): 2 cases" in text and "2/2 cases in" in text


# ------------------------------------------------------------------ table 2 helpers
def test_overshoot_decreases_with_rf_and_vanishes_beyond_the_linear_bound():
    taus = np.repeat([0.3, 0.4, 0.6, 0.8], 4)
    cls = np.tile([0.25, 0.5, 0.75, 1.0], 4)
    rf = np.round(np.arange(0.0, 1.01, 0.2), 10)
    dy = solve_fast(np.tile(taus, rf.size), np.tile(cls, rf.size), np.repeat(rf, taus.size),
                    **FAST)["delta_Y"].reshape(rf.size, taus.size)
    positive = dy > 1e-6
    d = np.diff(np.where(positive, dy, 0.0), axis=0)
    assert np.all(d[positive[1:]] < 0)
    bound = any_overshoot_rf(taus)
    assert np.all(dy[rf[:, None] > bound[None, :] + 0.05] == 0.0)


def test_delta_y_stop_decides_the_threshold_as_the_whole_run():
    tau, C_L, R_f = 0.6, 0.25, np.array([0.0, 0.2, 0.3, 0.4, 0.6, 1.0])
    whole = solve_fast(tau, C_L, R_f, **FAST)
    cut = solve_fast(tau, C_L, R_f, delta_y_stop=0.03, **FAST)
    over = whole["delta_Y"] > 0.03
    assert over.any() and not over.all()
    np.testing.assert_array_equal(cut["delta_Y"] > 0.03, over)
    np.testing.assert_array_equal(cut["delta_Y"][~over], whole["delta_Y"][~over])
    assert np.all(cut["n_steps"][over] < whole["n_steps"][over])
    assert not np.any(cut["settled"][over])


def test_critical_rf_brackets_the_threshold():
    r = critical_rf([0.6], [0.25], 0.03, [0.2], [0.3], iterations=6, **FAST)[0]
    lo, hi = solve_fast(0.6, 0.25, [r - 2e-3, r + 2e-3], **FAST)["delta_Y"]
    assert lo > 0.03 >= hi  # the bracket after 6 halvings is 0.1/64 < 2e-3
    df = pd.DataFrame({"tau": 0.6, "C_L": 0.25, "R_f": [0.0, 0.2, 0.4],
                       "delta_Y": [0.13, 0.045, 0.003]})
    assert bracket_rf(df, 0.6, 0.25, 0.03) == (0.2, 0.4)


def test_table2_cell_on_the_table1_grid_is_met_at_rf_01():
    # Table 1 prints R_f in 0.1 steps up to 0.4: at tau 0.4, C_L 0.25 the criterion
    # delta_Y <= 0.03 is already met at R_f = 0.1 (printed 0.2), and R_f = 0 misses it
    dy = solve_fast(0.4, 0.25, [0.0, 0.1], **FAST)["delta_Y"]
    assert dy[0] > 0.03 >= dy[1]
    assert dy[1] == pytest.approx(0.0092, abs=2e-4)


def test_monotone_violations_count_only_moves_beyond_the_tolerance():
    v = np.array([[1.0, 0.99995, 0.9, 0.95]])  # a 5e-5 relative rise is noise, 0.05 is not
    bad = monotone_violations(v, axis=1, increasing=False, tol_rel=1e-4)
    assert bad.tolist() == [[False, False, True]]
    dy = np.array([[0.0, 0.0, 0.02, 0.01]])
    assert monotone_violations(dy, 1, True, tol_abs=1e-4, positive_only=True).tolist() == [
        [False, False, True]]
    # the mask keeps the axis order of the input (pair k along ``axis``)
    c = np.zeros((2, 3, 4))
    c[1, 2, 0] = 1.0
    assert np.argwhere(monotone_violations(c, 0, True, positive_only=True)).size == 0
    assert np.argwhere(monotone_violations(c, 0, False, positive_only=True)).tolist() == [
        [0, 2, 0]]


def test_cube_needs_the_full_product_grid():
    df = pd.DataFrame({"tau": [0.3, 0.3, 0.4, 0.4], "C_L": 0.25, "R_f": [0.0, 0.1] * 2,
                       "G": [1.0, 0.9, 0.8, 0.7]})
    t, c, r, g = cube(df, "G")
    assert g.shape == (2, 1, 2) and g[1, 0, 1] == 0.7
    with pytest.raises(ValueError, match="product grid"):
        cube(df.iloc[:3], "G")


def test_threshold_scan_counts_the_cells_of_every_single_threshold():
    rf = [0.0, 0.1, 0.2]
    dy = np.array([[0.05, 0.02, 0.0],   # printed 0.1: needs 0.02 <= t < 0.05
                   [0.01, 0.0, 0.0]])   # printed 0.0: needs t >= 0.01
    scan = threshold_scan(dy, rf, np.array([0.1, 0.0]))
    assert [(lo, m) for lo, _, m in scan] == [(0.0, 0), (0.01, 1), (0.02, 2), (0.05, 1)]


def test_critical_tau_brackets_the_threshold():
    t = critical_tau([0.25, 1.0], 0.0, 0.03, [0.3, 0.3], [0.4, 0.4], iterations=8, **FAST)
    lo = solve_fast(t - 1e-3, [0.25, 1.0], 0.0, **FAST)["delta_Y"]
    hi = solve_fast(t + 1e-3, [0.25, 1.0], 0.0, **FAST)["delta_Y"]
    assert np.all(lo <= 0.03) and np.all(hi > 0.03)
    assert t[1] < t[0]  # the larger load overshoots at a smaller tau


@pytest.mark.parametrize("levels", [1, 2, 3, 5])
def test_bisection_tree_walk_is_sequential_bisection(levels):
    # the tree of midpoints walked level by level gives the very floats of halving one at a
    # time (mid = (lo + hi) / 2), whatever the number of levels per round
    roots = np.array([0.1234567, 0.5, 0.999, 0.0001])
    lo0, hi0 = np.array([0.0, 0.2, 0.3, 0.0]), np.array([0.3, 0.9, 1.0, 0.1])
    lo, hi = lo0.copy(), hi0.copy()
    for _ in range(11):
        mid = 0.5 * (lo + hi)
        up = roots > mid
        lo, hi = np.where(up, mid, lo), np.where(up, hi, mid)
    a, b, left = lo0.copy(), hi0.copy(), 11
    while left:
        mids, depth = _bisection_tree(a, b, min(levels, left))
        a, b = _walk_tree(mids, roots[:, None] > mids, a, b, depth)
        left -= depth
    assert np.array_equal(a, lo) and np.array_equal(b, hi)


def test_pair_ratio_is_the_ratio_at_every_point():
    taus, cls, rfs = np.array([0.3, 0.8]), np.array([0.25, 1.0]), np.array([0.0, 0.5, 1.0])
    vals = np.arange(1.0, 13.0).reshape(2, 2, 3)
    r = pair_ratio((taus, cls, rfs, vals), 2, (0.0, 1.0))
    assert r.shape == vals.shape
    assert r[1, 0, 1] == vals[1, 0, 2] / vals[1, 0, 0]
    assert pair_ratio((taus, cls, rfs, vals), 0, (0.3, 0.7)) is None  # 0.7 not on the grid


# ------------------------------------------------------------------ complete inputs
GRID_SMALL = {"tau": [0.3, 0.8], "C_L": [0.25], "R_f": [0.0, 0.5]}


def _sweep_csv(path, n_rows=None):
    rows = [{"case": i, "treatment": "as_written", "solver": "fast", "tau": t, "C_L": c,
             "R_f": r, **dict.fromkeys(OUTCOME_COLUMNS, 1.0)}
            for i, (t, c, r) in enumerate((t, c, r) for t in GRID_SMALL["tau"]
                                          for c in GRID_SMALL["C_L"] for r in GRID_SMALL["R_f"])]
    pd.DataFrame(rows[:n_rows]).to_csv(path, index=False)
    return path


def test_complete_sweep_is_read(tmp_path):
    df = read_sweep(_sweep_csv(tmp_path / "s.csv"), GRID_SMALL)
    assert len(df) == 4


def test_truncated_sweep_is_refused_with_the_counts(tmp_path):
    path = _sweep_csv(tmp_path / "s.csv", n_rows=3)
    with pytest.raises(InputError, match=r"s\.csv.*expected 4 rows.*found 3"):
        read_sweep(path, GRID_SMALL)


def test_sweep_cut_within_its_last_row_is_refused(tmp_path):
    path = _sweep_csv(tmp_path / "s.csv")
    text = path.read_text()
    path.write_text(text[:text.rstrip().rfind(",") - 3])  # last row cut mid-line: NaNs
    assert len(pd.read_csv(path)) == 4
    with pytest.raises(InputError, match=r"expected 4 rows.*found 3 complete of 4"):
        read_sweep(path, GRID_SMALL)


@pytest.mark.parametrize("name", ["table1", "table2", "fig7", "fig8", "fig9", "text_values"])
def test_every_sweep_consumer_refuses_a_truncated_sweep(config, tmp_path, name):
    from servorepro.targets import hydraulic as targets

    settings = config["hydraulic"]
    n = len(settings["grid"]["tau"]) * len(settings["grid"]["C_L"]) * len(settings["grid"]["R_f"])
    path = tmp_path / "hydraulic_sweep.csv"
    cases = [(t, c, r) for t in settings["grid"]["tau"] for c in settings["grid"]["C_L"]
             for r in settings["grid"]["R_f"]][: n - 7]
    pd.DataFrame([{"case": i, "treatment": "as_written", "solver": "fast", "tau": t,
                   "C_L": c, "R_f": r, **dict.fromkeys(OUTCOME_COLUMNS, 0.5)}
                  for i, (t, c, r) in enumerate(cases)]).to_csv(path, index=False)
    builder = getattr(targets, name)
    kwargs = {"entries": {}} if name not in ("table1", "fig7") else {}
    if name in ("fig7", "fig9"):
        kwargs["trajectories"] = tmp_path / "trajectories.csv"  # not reached
    with pytest.raises(InputError, match=f"hydraulic_sweep.csv.*expected {n} rows.*found {n - 7}"):
        builder(settings, path, **kwargs)


def test_trajectory_step_solves_each_case_once_and_reads_back_exactly(tmp_path):
    from servorepro.targets import hydraulic as targets

    reference = {"method": "BDF", "rtol": 1e-8, "atol": 1e-11, "amp_stop": 1e-3}
    settings = {"treatment": "as_written", "reference": reference,
                "fig7": {"C_L": 0.25, "tau": [0.3], "R_f": [0.0, 0.4]},
                "fig9": {"C_L": [0.25, 1.0], "tau": [0.3], "R_f": [0.4]}}
    path = tmp_path / "trajectories.csv"
    targets.run_trajectories(settings, {"sweep": path})
    df = pd.read_csv(path)
    assert len(df.groupby(["C_L", "tau", "R_f"])) == 3  # (0.25, 0.3, 0.4) is in both figures
    runs = targets.read_trajectories(path, targets.fig9_cases(settings["fig9"]), "as_written")
    servo = SoftServo(0.3, 1.0, 0.4)
    out, traj = solve_reference(servo, samples_per_segment=400, **reference)
    run = runs[(1.0, 0.3, 0.4)]
    assert (run.G, run.delta_Y, run.settled) == (out.G, out.delta_Y, out.settled)
    for k, a in traj.arrays(servo).items():
        np.testing.assert_array_equal(run.arrays[k], a)
    with pytest.raises(InputError, match="no run at C_L = 0.5, tau = 0.3, R_f = 0.4"):
        targets.read_trajectories(path, [(0.5, 0.3, 0.4)], "as_written")


# ------------------------------------------------------------------ conversion
BASE = DimensionalServo(a=20.0, k_v=0.6, w=2.0, x_0=0.05, p_S=70.0, z_0=10.0, k_a=0.2,
                        k_fy=50.0, k_fv=1.0, tau_valve=0.004, m=0.02)


def test_conversion_round_trip():
    params, sc = to_nondimensional(BASE)
    back = from_nondimensional(params, BASE)
    for f in ("tau_valve", "m", "k_fv"):
        assert getattr(back, f) == pytest.approx(getattr(BASE, f), rel=1e-12)
    again, _ = to_nondimensional(from_nondimensional(SoftServo(0.3, 0.25, 1.0), BASE))
    assert (again.tau, again.C_L, again.R_f) == pytest.approx((0.3, 0.25, 1.0), rel=1e-12)
    # y_bar / t_bar is the valve gain k_S (eq 12), acc_bar = k_S / t_bar
    assert sc.y_bar / sc.t_bar == pytest.approx(sc.k_S, rel=1e-12)
    assert sc.acc_bar == pytest.approx(sc.k_S ** 2 * BASE.k_a * BASE.k_fy / BASE.z_0)


def test_conversion_matches_the_dimensional_equations():
    # eq (10) in dimensional form, integrated directly, against the non-dimensional model
    params, sc = to_nondimensional(BASE)
    s = BASE
    k_s = sc.k_S

    def dim(_t, u):
        y, yd, x = u
        xd_lim = s.k_v * s.w * x / s.a * np.sqrt(s.p_S / 2.0)
        # m ydd = a p_L,  yd = (k_v w x / a) sqrt((p_S - p_L sgn x)/2)
        p_l = (s.p_S - (yd / xd_lim) ** 2 * s.p_S) * np.sign(x) if x != 0 else 0.0
        z = -s.k_a * s.k_fy * (y + s.k_fv / s.k_fy * yd)
        return [yd, s.a * p_l / s.m, (z / s.z_0 * s.x_0 - x) / s.tau_valve]

    y0 = (-1.0 - params.R_f) * sc.y_bar
    t_end = 3.0 * sc.t_bar
    sol = solve_ivp(dim, (0, t_end), [y0, k_s, s.x_0], rtol=1e-10, atol=1e-14,
                    method="Radau", dense_output=True)
    _, tr = solve_reference(params, samples_per_segment=50, amp_stop=1e-3)
    a = tr.arrays(params)
    keep = a["T"] < 3.0
    y_dim = sol.sol(a["T"][keep] * sc.t_bar)[0] / sc.y_bar
    np.testing.assert_allclose(y_dim, a["Y"][keep], atol=1e-6)
