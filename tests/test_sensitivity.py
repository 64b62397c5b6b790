"""Tests of the Yanagihara sensitivity design (servorepro.sensitivity) and its targets."""

from __future__ import annotations

import copy
import math

import control as ct
import numpy as np
import pandas as pd
import pytest

from servorepro import sensitivity as sens
from servorepro.fileio import InputError
from servorepro.paths import CATALOG_PATH, REFERENCE_DIR
from servorepro.pipeline import build_target, load_config, output_paths
from servorepro.reference import OK_STATUSES, load_reference
from servorepro.targets.sensitivity import fig4, table_examples, transient

XI0 = 0.5
KVN = 1.2
K1_PRINTED = 0.016

# Section 4, as printed: P' -> (P3', q3', alpha', K2, |ds_j/dP|) and the printed precision.
PRINTED = {
    0.4: ((1.154, 0.554, 0.507, 68.27, 0.722), (5e-4, 5e-4, 5e-4, 5e-3, 5e-4)),
    0.8: ((5.0, 4.8, 2.67, 112.0, 0.603), (5e-2, 5e-2, 5e-3, 0.5, 5e-4)),
}


@pytest.fixture(scope="module")
def settings() -> dict:
    return load_config()["sensitivity"]


# ------------------------------------------------------------------ design chain
@pytest.mark.parametrize("P", sorted(PRINTED))
def test_chain_reproduces_printed_examples(P: float) -> None:
    d = sens.design_lag_lead(P, K1_PRINTED, XI0, KVN)
    printed, tol = PRINTED[P]
    got = (d.P3, d.q3, d.alpha, d.K2, abs(sens.pole_sensitivity(d)))
    for name, g, p, t in zip(("P3'", "q3'", "alpha'", "K2", "|ds/dP|"), got, printed, tol,
                             strict=True):
        assert abs(g - p) <= t, f"P' = {P}: {name} = {g}, printed {p} (+-{t})"


def test_chain_closed_forms_example1() -> None:
    # Exact rational values of the chain at P' = 0.4 (2 xi0 = 1): P3' = 15/13, q3' = 36/65.
    d = sens.design_lag_lead(0.4, K1_PRINTED, XI0, KVN)
    assert d.P3 == pytest.approx(15 / 13, rel=1e-14)
    assert d.q3 == pytest.approx(36 / 65, rel=1e-14)
    assert d.alpha == pytest.approx(36 / 71, rel=1e-14)
    assert d.gain == pytest.approx(0.4 * (15 / 13) * 1.2 / (36 / 71), rel=1e-14)
    assert d.realisable


def test_k1_only_scales_k2() -> None:
    d = sens.design_lag_lead(0.8, K1_PRINTED, XI0, KVN)
    consistent = d.with_K1(100 / 25**2)
    assert consistent.gain == d.gain
    assert consistent.K2 == pytest.approx(d.K2 / 10, rel=1e-12)
    assert sens.pole_sensitivity(consistent) == sens.pole_sensitivity(d)


@pytest.mark.parametrize("P, xi0, kvn", [(0.4, 0.5, 1.2), (0.8, 0.5, 1.2), (0.3, 0.4, 0.9),
                                          (0.5, 0.6, 1.4), (0.2, 0.7, 2.0)])
def test_closed_loop_roots_are_the_designed_ones(P: float, xi0: float, kvn: float) -> None:
    d = sens.design_lag_lead(P, 1.0, xi0, kvn)
    sj = sens.dominant_root(xi0)
    roots = np.sort_complex(sens.closed_loop_roots(d))
    expected = np.sort_complex(np.array([sj, sj.conjugate(), -d.q3]))
    np.testing.assert_allclose(roots, expected, atol=1e-10)
    # Velocity constant of the loop, K1K2 alpha / (P P3), equals KVN omega0 / (2 xi0).
    assert d.gain * d.alpha / (d.P * d.P3) == pytest.approx(kvn / (2 * xi0), rel=1e-12)


def test_dominant_root() -> None:
    assert sens.dominant_root(0.5) == pytest.approx(complex(-0.5, math.sqrt(3) / 2))
    assert abs(sens.dominant_root(0.37)) == pytest.approx(1.0)


# ------------------------------------------------------------------ sensitivity
@pytest.mark.parametrize("P", [0.1, 0.4, 0.6, 0.8])
@pytest.mark.parametrize("method", ["numpy", "control"])
def test_first_order_matches_finite_differences(P: float, method: str) -> None:
    d = sens.design_lag_lead(P, 1.0, XI0, KVN)
    exact = sens.pole_sensitivity(d)
    for h in (1e-3, 1e-5):
        fd = sens.finite_difference_sensitivity(d, h, method=method)
        # Central difference: truncation ~ h^2 (derivatives O(1) in normalised units)
        # plus rounding ~ eps/h; the factor 100 covers the unknown third derivative.
        tol = 100 * (h**2 + np.finfo(float).eps / h)
        assert abs(fd - exact) <= tol * abs(exact), (P, method, h, fd, exact)


def test_finite_difference_error_shrinks_with_step() -> None:
    # The check can fail: a wrong derivative would not converge as h^2.
    d = sens.design_lag_lead(0.8, 1.0, XI0, KVN)
    exact = sens.pole_sensitivity(d)
    e1 = abs(sens.finite_difference_sensitivity(d, 1e-2) - exact)
    e2 = abs(sens.finite_difference_sensitivity(d, 1e-3) - exact)
    assert e2 < e1 / 50  # ~ 100x for a second-order difference


def test_sensitivity_other_roots_and_general_xi0() -> None:
    d = sens.design_lag_lead(0.5, 1.0, 0.6, 1.4)
    for root in sens.closed_loop_roots(d):
        fd = sens.finite_difference_sensitivity(d, 1e-5, root=root)
        assert abs(fd - sens.pole_sensitivity(d, root)) <= 1e-7 * abs(fd)


def test_eq_3_4_expansion_matches_general_form() -> None:
    # (3-4) with the printed constants -1.5-j2.6 and -1+j1.732 (xi0 = 0.5, rounded).
    d = sens.design_lag_lead(0.4, K1_PRINTED, XI0, KVN)
    s = complex(-0.5, 0.866)
    num = d.gain * (s + d.alpha)
    den = (s + d.P) * (complex(-1.5, -2.6) + complex(-1, 1.732) * (d.P + d.P3) + d.P * d.P3
                       + d.gain)
    assert abs(num / den) == pytest.approx(abs(sens.pole_sensitivity(d)), abs=5e-4)


def test_control_poles_match_numpy_roots() -> None:
    d = sens.design_lag_lead(0.8, K1_PRINTED, XI0, KVN)
    for f in (0.9, 1.0, 1.1):
        np.testing.assert_allclose(np.sort_complex(ct.poles(sens.closed_loop(d, f))),
                                   np.sort_complex(sens.closed_loop_roots(d, f)), atol=1e-10)


# ------------------------------------------------------------------ step response, Ms
def test_step_metrics_second_order_closed_form() -> None:
    # Standard second-order system: overshoot exp(-pi z / sqrt(1-z^2)).
    z, wn = 0.5, 1.0
    t = np.linspace(0, 40, 40001)
    y = np.asarray(ct.step_response(ct.tf([wn**2], [1, 2 * z * wn, wn**2]), T=t).outputs)
    m = sens.step_metrics(t, y)
    assert m.overshoot_pct == pytest.approx(100 * math.exp(-math.pi * z / math.sqrt(1 - z * z)),
                                            abs=1e-4)
    assert m.peak_time == pytest.approx(math.pi / (wn * math.sqrt(1 - z * z)), abs=2e-3)
    info = ct.step_info(y, t, SettlingTimeThreshold=0.02, RiseTimeLimits=(0.1, 0.9))
    dt = t[1] - t[0]
    assert m.rise_time == pytest.approx(info["RiseTime"], abs=2 * dt)
    assert m.settling_time == pytest.approx(info["SettlingTime"], abs=2 * dt)


def test_first_order_settling_closed_form() -> None:
    t = np.linspace(0, 10, 10001)
    m = sens.step_metrics(t, 1 - np.exp(-t))
    assert m.settling_time == pytest.approx(math.log(50), abs=1e-5)
    assert m.rise_time == pytest.approx(math.log(9), abs=1e-5)
    assert m.overshoot_pct == 0.0


def test_sensitivity_peak_matches_hinf_norm() -> None:
    w = np.logspace(-3, 3, 2000)
    for P in (0.4, 0.8):
        d = sens.design_lag_lead(P, K1_PRINTED, XI0, KVN)
        ms, _ = sens.sensitivity_peak(d, w)
        S = ct.feedback(1, sens.loop_transfer(d))
        assert ms == pytest.approx(float(ct.norm(S, "inf")), rel=1e-6)


def test_relative_spread() -> None:
    assert sens.relative_spread([1.0, 1.0, np.nan]) == 0.0
    assert sens.relative_spread([0.9, 1.1]) == pytest.approx(0.2)


# ------------------------------------------------------------------ invalid inputs
@pytest.mark.parametrize("kwargs, match", [
    ({"P": 1.0}, r"needs P3' > 0 and alpha' > 0, got P3' = -?0\b"),
    ({"P": 0.9}, r"unrealisable design for P' = 0.9"),      # P3' < 0 for 1/KVN < P' < 1
    ({"P": 1.0, "KVN": 1.0}, "eq. 3-1 is singular"),        # KVN P' = 2 xi0 exactly
    ({"P": 1.3, "KVN": 0.8}, r"P3' = 7.5, alpha' = -"),  # P3' > 0 but alpha' < 0
    ({"P": -0.4}, "P must be > 0"),
    ({"K1": 0.0}, "K1 must be > 0"),
    ({"KVN": float("nan")}, "KVN must be finite"),
    ({"xi0": 1.0}, "xi0 must satisfy"),
])
def test_invalid_inputs(kwargs: dict, match: str) -> None:
    args = {"P": 0.4, "K1": K1_PRINTED, "xi0": XI0, "KVN": KVN} | kwargs
    with pytest.raises(ValueError, match=match):
        sens.design_lag_lead(**args)


def test_unrealisable_design_allowed_in_sweeps() -> None:
    d = sens.design_lag_lead(0.9, K1_PRINTED, XI0, KVN, require_realisable=False)
    assert not d.realisable and d.P3 < 0
    designs = sens.sensitivity_sweep([0.4, 1.0, 0.9], K1_PRINTED, XI0, KVN)
    assert designs[0] is not None and designs[0].realisable
    assert designs[1] is None  # q3' = 0: eq. 3-3 singular
    assert designs[2] is not None and not designs[2].realisable


def test_step_metrics_errors() -> None:
    t = np.linspace(0, 1, 101)
    with pytest.raises(ValueError, match="never reaches"):
        sens.step_metrics(t, 0.5 * np.ones_like(t))
    with pytest.raises(ValueError, match="not settled"):
        sens.step_metrics(3 * t, 1 - np.exp(-3 * t))  # reaches 95 %, not the 2 % band
    with pytest.raises(ValueError, match="band"):
        sens.step_metrics(t, t, band=1.5)
    with pytest.raises(ValueError, match="rel_step"):
        sens.finite_difference_sensitivity(sens.design_lag_lead(0.4, 1, XI0, KVN), 0.0)


# ------------------------------------------------------------------ targets in-process
@pytest.mark.parametrize("name", ["sensitivity_table_examples", "sensitivity_fig4",
                                  "sensitivity_transient"])
def test_builder_checks(name: str, settings: dict, tmp_path) -> None:
    ref_path = REFERENCE_DIR / "sensitivity.yaml"
    outputs = output_paths(name, tmp_path)
    checks = build_target(name, settings, ref_path, outputs, CATALOG_PATH)
    ids = {e["id"] for e in load_reference(ref_path).for_target(name)}
    assert set(checks["id"]) == ids
    bad = checks[~checks["status"].isin(OK_STATUSES)]
    assert bad.empty, bad.to_string()
    for path in outputs.values():
        assert path.exists() and path.stat().st_size > 0
    table = pd.read_csv(outputs["csv"])
    assert len(table) > 0
    # Every check row that is an expected discrepancy is reported as such.
    expected = dict(zip(checks["id"], checks["expect"], strict=True))
    for row in checks.itertuples():
        assert (row.status == "discrepancy") == (expected[row.id] == "discrepancy")


def test_reference_entries_cover_examples(settings: dict) -> None:
    """Every printed section-4 quantity of every configured example has an entry whose
    at: agrees with the example's configuration."""
    ref = load_reference(REFERENCE_DIR / "sensitivity.yaml")
    assert ref.doc == "sensitivity"
    points = {(e["at"].get("example"), e["at"]["output"]): e["at"]
              for e in ref.for_target("sensitivity_table_examples")}
    for key, ex in settings["examples"].items():
        for out in ("P3_prime", "q3_prime", "alpha_prime", "K2", "abs_dsj_dp",
                    "K1_prime_from_plant"):
            at = points[key, out]
            assert at["P_prime"] == ex["P_prime"]
            if out == "K1_prime_from_plant":
                assert (at["K1"], at["P"]) == (ex["K1"], ex["P"])
            else:
                assert (at["KVN"], at["K1_prime"], at["xi0"]) == (ex["KVN"], ex["K1_prime"],
                                                                  settings["xi0"])


@pytest.mark.parametrize("P", [0.4, 0.8])
def test_rise_time_grows_with_the_plant_pole(P: float) -> None:
    """The sign of the perturbation decides 'rise worse' (assumption a4): the 10-90 % rise
    time increases monotonically with P (compensator fixed), so only P up slows the rise."""
    d = sens.design_lag_lead(P, K1_PRINTED, XI0, KVN)
    t = np.linspace(0.0, 30.0, 3001)
    rise = [sens.step_metrics(t, sens.step_response(d, t, f)).rise_time
            for f in (0.8, 0.9, 1.0, 1.1, 1.2)]
    assert np.all(np.diff(rise) > 0)


def test_fig4_spread_grows_with_kvn_below_p1() -> None:
    """No jump at KVN = 1: the spread of |ds_j/dP| on 0 < P' < 1 grows smoothly with KVN."""
    P = np.linspace(0.01, 0.99, 99)
    spreads = []
    for kvn in (0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4):
        vals = [abs(sens.pole_sensitivity(d)) for d in sens.sensitivity_sweep(P, 1.0, XI0, kvn)
                if d is not None and d.realisable]
        spreads.append(sens.relative_spread(vals))
    assert np.all(np.diff(spreads) > 0)


# ------------------------------------------------------------------ library helpers of the figures
def test_sensitivity_curve_is_nan_exactly_where_unrealisable() -> None:
    P = np.array([0.2, 0.4, 1.0, 1.5, 1.9])  # P' = 2 xi0: P3' = 0, unrealisable
    curve = sens.sensitivity_curve(P, K1_PRINTED, XI0, KVN)
    assert curve[1] == pytest.approx(abs(sens.pole_sensitivity(
        sens.design_lag_lead(0.4, K1_PRINTED, XI0, KVN))), rel=1e-15)
    assert np.isnan(curve[2])
    designs = sens.sensitivity_sweep(P, K1_PRINTED, XI0, KVN)
    for d, v in zip(designs, curve, strict=True):
        assert np.isfinite(v) == (d is not None and d.realisable)
    # K1' only scales K2: the curve is the same for any K1'.
    np.testing.assert_array_equal(sens.sensitivity_curve(P, 1.0, XI0, KVN), curve)


def test_spread_on_uses_the_half_open_range() -> None:
    P = np.array([0.5, 1.0, 1.5, 2.0])
    v = np.array([1.0, 2.0, np.nan, 4.0])
    assert sens.spread_on(P, v, [0.5, 2.0]) == pytest.approx((4 - 2) / 3)  # 0.5 excluded
    assert sens.spread_on(P, v, [0.0, 1.0]) == pytest.approx(1 / 1.5)
    with pytest.raises(ValueError, match="P_range must be increasing"):
        sens.spread_on(P, v, [1.0, 1.0])


def test_closed_loop_root_error_and_root_path() -> None:
    d = sens.design_lag_lead(0.8, K1_PRINTED, XI0, KVN)
    assert sens.closed_loop_root_error(d) < 1e-12
    path = sens.dominant_root_path(d, [0.999, 1.0, 1.001])
    assert path[1] == pytest.approx(d.dominant_root, abs=1e-12)
    slope = (path[2] - path[0]) / (0.002 * d.P)
    assert slope == pytest.approx(sens.pole_sensitivity(d), rel=1e-5)
    # Another design's loop does not have the designed roots.
    off = sens.LagLeadDesign(d.P, d.K1, d.xi0, d.KVN, d.P3, d.q3, d.alpha, 1.1 * d.gain)
    assert sens.closed_loop_root_error(off) > 1e-3


@pytest.mark.parametrize("name, edit, message", [
    ("sensitivity_transient", lambda s: s["transient"].update(rise_levels=[0.9, 0.1]),
     r"'sensitivity\.transient\.rise_levels': the lower level"),
    ("sensitivity_table_examples", lambda s: s["examples"]["ex2"].update(P_prime=1.0),
     r"'sensitivity\.examples\.ex2': unrealisable design"),
    ("sensitivity_fig4", lambda s: s["examples"]["ex1"].update(KVN=2.5),
     r"'sensitivity\.examples\.ex1': eq\. 3-1 is singular"),
    ("sensitivity_transient", lambda s: s["examples"]["ex1"].update(P_prime=0.95),
     r"'sensitivity\.examples\.ex1': unrealisable design"),
])
def test_bad_settings_are_refused_before_computing(settings: dict, name: str, edit,
                                                   message: str) -> None:
    builders = {"sensitivity_transient": transient, "sensitivity_fig4": fig4,
                "sensitivity_table_examples": table_examples}
    bad = copy.deepcopy(settings)
    edit(bad)
    with pytest.raises(InputError, match=message):
        builders[name](bad, {})
