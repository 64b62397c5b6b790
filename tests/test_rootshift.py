"""Iterative root shifting (002): library against closed forms and independent methods."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
import yaml
from scipy.optimize import least_squares

from servorepro.fileio import InputError
from servorepro.paths import CONFIG_PATH
from servorepro.pipeline import load_config
from servorepro.rootshift import (
    AffinePolynomial,
    Increment,
    RootShiftDivergence,
    RootShiftError,
    basin_of_convergence,
    elementary_symmetric,
    elementary_symmetric_jacobian,
    forward_difference_jacobian,
    match_roots,
    place_root_least_squares,
    shift_roots,
    shift_roots_batch,
)
from servorepro.targets.rootshift import (
    basin,
    example1_history,
    example2_history,
    fig1,
    fig2,
    fig3,
)

EX1 = AffinePolynomial([[-0.26, 1.0], [-0.26, 0.5], [0.0013, 0.0]])
EX2 = AffinePolynomial([[2.0, 0.5, 0.5], [3.0, 0.5, 1.0], [0.021, 0.0, 0.0]])


def test_elementary_symmetric_matches_expanded_product():
    a = np.array([0.3, -1.2, 2.5, 0.7])
    e = elementary_symmetric(a)
    assert e[0] == pytest.approx(a.sum())
    assert e[-1] == pytest.approx(a.prod())
    assert e[1] == pytest.approx(sum(a[i] * a[j] for i in range(4) for j in range(i + 1, 4)))


def test_jacobian_matches_finite_differences():
    a = np.array([0.1 + 0.2j, 0.1 - 0.2j, 0.5, -0.3])
    J = elementary_symmetric_jacobian(a)
    h = 1e-7
    for k in range(a.size):
        da = np.zeros_like(a)
        da[k] = h
        fd = (elementary_symmetric(a + da) - elementary_symmetric(a - da)) / (2 * h)
        np.testing.assert_allclose(J[:, k], fd, rtol=1e-6, atol=1e-9)


def test_increment_parsing():
    assert Increment.parse(0.01) == Increment(0.01, False)
    assert Increment.parse("±1e-3") == Increment(1e-3, True)
    assert Increment.parse("+-1e-3") == Increment(1e-3, True)
    with pytest.raises(ValueError, match="increment 'abc'"):
        Increment.parse("abc")


def test_case_a_reaches_the_printed_roots_and_numpy_roots(config):
    h = example1_history(config["rootshift"]["example1"], "a")
    np.testing.assert_allclose(h.alpha[8], [8.5227496e-2, 1.1625986e-1, 1.3120000e-1],
                               atol=1e-8)
    np.testing.assert_allclose(np.sort(-h.alpha[-1]), np.sort(h.polynomial_roots().real),
                               atol=1e-12)
    # alpha_3 is moved only by the prescribed increments.
    assert h.alpha[-1, 2] == pytest.approx(0.12 + np.sum(h.delta[1:]), abs=1e-15)


def test_printed_k0_roots_are_not_the_roots_of_eq_3_3():
    """At K = 0.6 the cubic (3.3) has a complex pair, not the printed -0.10, -0.11, -0.12."""
    r = EX1.roots([0.6])
    # Vieta: the sum, pairwise sum and product of the roots give back the coefficients.
    assert np.sum(r).real == pytest.approx(-(-0.26 + 0.6))
    assert np.prod(r).real == pytest.approx(-0.0013)
    assert np.sum(np.abs(r.imag) > 0.05) == 2
    assert np.min(np.abs(r + 0.10)) > 0.04


def test_initial_residual_reading_decides_case_c(config):
    """0g_i of case (c) is larger than (a)'s after the first step, smaller at the guess."""
    ex1 = config["rootshift"]["example1"]
    a, c = example1_history(ex1, "a"), example1_history(ex1, "c")
    assert c.max_residual(1) > a.max_residual(1)
    assert c.max_residual(0) < a.max_residual(0)


@pytest.mark.parametrize("case", ["b", "c"])
def test_far_initial_guesses_do_not_converge(config, case):
    h = example1_history(config["rootshift"]["example1"], case)
    assert h.max_residual() > 1e-6


def test_complex_formulation_reduces_to_the_real_one(config):
    """Example 1(a) in the 2n-equation complex form gives the real-form history."""
    ex1 = config["rootshift"]["example1"]
    real = example1_history(ex1, "a")
    # theta = [K, Re a1..a3, Im a1..a3]; unknowns: K, Re a1, Re a2 and every Im part.
    cplx = shift_roots(EX1, np.array(ex1["cases"]["a"]["alpha0"], dtype=complex), ex1["K0"],
                       shifted=3, unknowns=[0, 1, 2, 4, 5, 6],
                       increments=ex1["cases"]["a"]["increments"], complex_roots=True)
    np.testing.assert_allclose(cplx.alpha.real, real.alpha, atol=1e-13)
    np.testing.assert_allclose(cplx.alpha.imag, 0.0, atol=1e-13)
    np.testing.assert_allclose(cplx.K, real.K, atol=1e-13)


def test_complex_roots_converge_to_numpy_roots():
    """Example 2's polynomial with a regular choice of unknowns (Im alpha_C free)."""
    alpha0 = np.array([0.100 + 0.103j, 0.101 - 0.104j, 0.102])
    inc = [10.0 ** -(j + 1) for j in range(1, 9)]
    h = shift_roots(EX2, alpha0, [-0.88, -2.57], shifted=2, unknowns=[0, 1, 3, 4, 5, 7],
                    increments=inc, complex_roots=True)
    assert h.max_residual() < 1e-12
    ours = np.sort_complex(-h.alpha[-1])
    np.testing.assert_allclose(ours, np.sort_complex(h.polynomial_roots()), atol=1e-9)


def test_printed_example2_setup_hits_a_singular_step(config):
    ex2 = config["rootshift"]["example2"]
    with pytest.raises(RootShiftError, match="singular step") as info:
        example2_history(ex2, solver="solve")
    assert info.value.step is not None and info.value.step > 1
    h = example2_history(ex2, solver="lstsq")
    assert h.step_condition_numbers()[-1] > 1e10
    assert abs(h.alpha[-1, 0] - np.conj(h.alpha[-1, 1])) < 1e-8


def test_sign_selection_keeps_the_smaller_score(config):
    h = example1_history(config["rootshift"]["example1"], "e")
    chosen = ~np.isnan(h.sign_scores[:, 0])
    assert chosen.sum() >= 5
    plus_better = h.sign_scores[chosen, 0] <= h.sign_scores[chosen, 1]
    np.testing.assert_array_equal(np.sign(h.delta[chosen]), np.where(plus_better, 1.0, -1.0))


def test_least_squares_places_the_same_roots_as_case_a(config):
    ex1 = config["rootshift"]["example1"]
    h = example1_history(ex1, "a")
    res = place_root_least_squares(EX1, 0.1312, 2, ex1["cases"]["a"]["alpha0"], ex1["K0"])
    assert res.converged
    np.testing.assert_allclose(np.sort(res.alpha), np.sort(h.alpha[-1]), atol=1e-9)
    np.testing.assert_allclose(res.K, h.K[-1], atol=1e-9)


def _rows(z):
    """A nonlinear test function of stacked rows (3 values of 3 unknowns)."""
    return np.column_stack((z[:, 0] ** 2 + z[:, 1] - 1.5, np.sin(z[:, 1]) * z[:, 2] - 0.2,
                            z[:, 0] * z[:, 1] * z[:, 2] + np.exp(z[:, 2]) - 2.0))


@pytest.mark.parametrize("x0", [[0.3, -1.7, 2.5], [0.0, 4.0, -0.25], [1e-9, -0.0, 12.0]])
def test_forward_difference_jacobian_is_the_one_of_least_squares_default(x0):
    def fun(z):
        return _rows(z[None, :])[0]

    default = least_squares(fun, x0, method="trf", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    stacked = least_squares(fun, x0, method="trf", xtol=1e-12, ftol=1e-12, gtol=1e-12,
                            jac=lambda z: forward_difference_jacobian(_rows, z))
    assert stacked.nfev == default.nfev and stacked.status == default.status
    np.testing.assert_array_equal(stacked.x, default.x)
    np.testing.assert_array_equal(stacked.jac, default.jac)
    J = forward_difference_jacobian(_rows, np.array(x0))
    assert J.shape == (3, 3)
    z = np.array(x0)
    exact = np.array([[2 * z[0], 1, 0], [0, np.cos(z[1]) * z[2], np.sin(z[1])],
                      [z[1] * z[2], z[0] * z[2], z[0] * z[1] + np.exp(z[2])]])
    np.testing.assert_allclose(J, exact, rtol=1e-6, atol=1e-6 * np.max(np.abs(exact)))


def test_least_squares_placement_takes_the_iterations_of_the_default_jacobian():
    """Two parameters, a wide guess: the stacked Jacobian changes nothing in the solve."""
    target, alpha_target, alpha0, K0 = 2, 0.3, [0.4, 1.3, 0.1], [-0.88, -2.57]
    res = place_root_least_squares(EX2, alpha_target, target, alpha0, K0)
    others = [0, 1]

    def residual(z):
        alpha = np.empty(3)
        alpha[target], alpha[others] = alpha_target, z[2:]
        return (EX2.D[:, 0] + (z[0] * EX2.D[:, 1] + z[1] * EX2.D[:, 2])
                - elementary_symmetric(alpha))

    ref = least_squares(residual, np.concatenate((K0, np.array(alpha0)[others])),
                        xtol=1e-12, ftol=1e-12, gtol=1e-12, method="trf")
    assert res.nfev == ref.nfev and res.status == ref.status
    np.testing.assert_array_equal(res.K, ref.x[:2])
    np.testing.assert_array_equal(res.alpha[others], ref.x[2:])


@pytest.mark.parametrize("kwargs, message", [
    ({"unknowns": [0, 1]}, "need 3 distinct unknown"),
    ({"unknowns": [0, 1, 3]}, "must not be an unknown"),
    ({"solver": "cramer"}, "allowed values are 'solve', 'lstsq'"),
])
def test_bad_arguments_name_the_problem(kwargs, message):
    args = {"poly": EX1, "alpha0": [0.1, 0.11, 0.12], "K0": [0.6], "shifted": 3,
            "unknowns": [0, 1, 2], "increments": [0.01]}
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        shift_roots(**args)


@pytest.mark.parametrize("name", ["rootshift_fig1", "rootshift_fig2", "rootshift_fig3"])
def test_targets_meet_their_reference_entries(target_ok, name):
    target_ok(name)


def test_elementary_symmetric_is_numpy_poly_to_the_last_bit_for_stacks():
    rng = np.random.default_rng(1)
    a = rng.normal(size=(500, 4)) * rng.choice([1e-3, 1.0, 1e3], size=(500, 4))
    stacked = elementary_symmetric(a)
    assert stacked.shape == (500, 4)
    np.testing.assert_array_equal(stacked, [np.poly(-row)[1:] for row in a])
    J = elementary_symmetric_jacobian(a[:3])
    for row, Jrow in zip(a[:3], J, strict=True):
        for k in range(4):
            np.testing.assert_array_equal(Jrow[1:, k], np.poly(-np.delete(row, k))[1:])
        np.testing.assert_array_equal(Jrow[0], 1.0)
    c = np.array([[0.1 + 0.2j, 0.1 - 0.2j, 0.5]])
    np.testing.assert_array_equal(elementary_symmetric(c)[0], np.poly(-c[0])[1:])


def test_batch_run_equals_one_run_per_guess_bit_for_bit(config):
    """Stacked iterations give shift_roots's final roots exactly, singular guesses marked."""
    ex1 = config["rootshift"]["example1"]
    inc = ex1["cases"]["a"]["increments"]
    grid = np.linspace(0.0, 0.3, 7)
    guesses = np.array([[x, y, 0.12] for x in grid for y in grid])
    batch = shift_roots_batch(EX1, guesses, ex1["K0"], 3, [0, 1, 2], inc)
    assert batch.singular.sum() == grid.size  # alpha1_0 = alpha2_0: a double root
    for guess, alpha, K, res, singular in zip(guesses, batch.alpha, batch.K,
                                              batch.max_residual, batch.singular, strict=True):
        try:
            h = shift_roots(EX1, guess, ex1["K0"], 3, [0, 1, 2], inc, check_divergence=False)
        except RootShiftError:
            assert singular and np.all(np.isnan(alpha))
            continue
        assert not singular
        np.testing.assert_array_equal(alpha, h.alpha[-1])
        np.testing.assert_array_equal(K, h.K[-1])
        assert res == h.max_residual() or (np.isnan(res) and np.isnan(h.max_residual()))


@pytest.mark.parametrize("increments", [[1e-2, 1e-3, 1e-4, 1e-4, 0, 0, 0, 0],
                                        [10.0, 100.0, 1e3, 1e4], [0.05, 0.05, 0.05]])
def test_batch_divergence_mask_is_the_error_of_one_run(increments):
    """A guess is marked diverged exactly when shift_roots raises RootShiftDivergence."""
    grid = np.linspace(0.01, 0.4, 6)
    guesses = np.array([[x, y, 0.12] for x in grid for y in grid])
    with np.errstate(all="ignore"):
        batch = shift_roots_batch(EX1, guesses, [0.6], 3, [0, 1, 2], increments)
        raised = []
        for guess in guesses:
            try:
                shift_roots(EX1, guess, [0.6], 3, [0, 1, 2], increments)
                raised.append(False)
            except RootShiftDivergence:
                raised.append(True)
            except RootShiftError:
                raised.append(False)
    np.testing.assert_array_equal(batch.diverged, raised)
    assert not np.any(batch.diverged & batch.singular)


def test_batch_run_refuses_the_sign_choice_variant():
    with pytest.raises(ValueError, match="fixed-sign increments only"):
        shift_roots_batch(EX1, [[0.1, 0.11, 0.12]], [0.6], 3, [0, 1, 2], ["±1e-2"])


def test_basin_of_convergence_contains_case_a_and_least_squares_agrees(config):
    ex1 = config["rootshift"]["example1"]
    guesses = [[0.10, 0.11, 0.12], [0.25, 0.24, 0.12], [0.1, 0.1, 0.12]]
    b = basin_of_convergence(EX1, guesses, ex1["K0"], 2, ex1["cases"]["a"]["increments"],
                             1e-10)
    assert b.method_converged.tolist() == [True, False, False]
    assert b.method.singular.tolist() == [False, False, True]
    assert b.lsq[0].converged
    np.testing.assert_allclose(np.sort(b.lsq[0].alpha), np.sort(b.method.alpha[0]), atol=1e-9)
    with pytest.raises(ValueError, match="shifted root must start at one value"):
        basin_of_convergence(EX1, [[0.1, 0.11, 0.12], [0.1, 0.11, 0.13]], [0.6], 2, [0.01],
                             1e-10)


def test_match_roots_pairs_one_to_one():
    roots = np.array([1.0 + 1.0j, 1.0 - 1.0j, -2.0])
    assert match_roots([-2.0, 1.0 - 1.0j, 1.0 + 1.0j], roots) == 0.0
    # The nearest root of both 0.9 and 1.1 is 1: one of them must take 3 instead.
    assert match_roots([0.9, 1.1], [1.0, 3.0]) == pytest.approx(1.9)
    with pytest.raises(ValueError, match="as many approximate roots"):
        match_roots([1.0], roots)


def test_history_analyses_of_case_a(config):
    h = example1_history(config["rootshift"]["example1"], "a")
    assert h.first_constant_iteration(5e-10) == 6
    assert h.first_constant_iteration(1.0) == 0
    factor, rises = h.max_rise_factor(1e-14)
    assert rises == 0 and factor < 1.0  # (a) falls at every step above the float floor
    assert h.root_mismatch() < 1e-12


def test_rises_not_undone_follows_each_residual(config):
    h = example1_history(config["rootshift"]["example1"], "a")
    assert h.rises() == [] and h.rises_not_undone() == []  # (a) falls at every step
    n = h.g.shape[0]
    g = np.repeat(1e-3 * 10.0 ** -np.arange(n, dtype=float)[:, None], 3, axis=1)
    g[2, 0] = 2e-4  # rise at step 2, step 3 (1e-6) is below the level before it: undone
    g[2, 1] = 2e-4
    g[3, 1] = 1.5e-4  # rise at step 2, step 3 falls but stays above 1e-4: left standing
    g[-1, 2] = 10.0 * g[-2, 2]  # rise at the last step: nothing can undo it
    h = dataclasses.replace(h, g=g)
    assert [(i, j) for i, j, _ in h.rises()] == [(0, 2), (1, 2), (2, n - 1)]
    assert h.rises()[0][2] == pytest.approx(2.0)
    assert h.rises_not_undone() == [(1, 2), (2, n - 1)]
    g[-1, 2] = 0.5 * h.residual_floor()[-1]  # a rise that ends at the rounding bound
    g[-2, 2] = 0.1 * g[-1, 2]
    assert (2, n - 1) not in h.rises_not_undone()


def test_diverging_schedule_raises_naming_its_parameters():
    inc = [10.0, 100.0, 1e3, 1e4]
    with pytest.raises(RootShiftDivergence) as info:
        shift_roots(EX1, [0.10, 0.11, 0.12], [0.6], 3, [0, 1, 2], inc)
    message = str(info.value)
    assert info.value.step == 1
    for part in ("rose at every step from step 1 to step 4", "alpha0=[0.1, 0.11, 0.12]",
                 "K0=[0.6]", "increments=[10.0, 100.0, 1000.0, 10000.0]", "11110.1"):
        assert part in message
    h = shift_roots(EX1, [0.10, 0.11, 0.12], [0.6], 3, [0, 1, 2], inc, check_divergence=False)
    assert h.divergence_step() == 1 and h.alpha[-1, 2] == pytest.approx(11110.12)


def test_overflowing_schedule_raises_at_the_first_non_finite_step():
    with np.errstate(all="ignore"), pytest.raises(RootShiftDivergence,
                                                  match="iterate of step 2 is not finite"):
        shift_roots(EX1, [0.10, 0.11, 0.12], [0.6], 3, [0, 1, 2], [1e200] * 3)


@pytest.mark.parametrize("case", list("abcdef"))
def test_documented_cases_do_not_diverge(config, case):
    """(b) and (c) do not converge within their steps but are not diverging at the end."""
    h = example1_history(config["rootshift"]["example1"], case)
    assert h.divergence_step() is None


def test_residual_at_the_rounding_floor_is_not_a_divergence():
    """An exact initial guess with zero increments: residuals are rounding noise only."""
    K = [0.5926873551663934]
    alpha0 = np.sort(-EX1.roots(K).real)
    h = shift_roots(EX1, alpha0, K, 3, [0, 1, 2], [0.0, 0.0, 0.0])
    assert np.all(np.max(np.abs(h.g), axis=1) <= h.residual_floor())


def _edit(section: dict, path: str, value):
    node = section
    *parents, last = path.split(".")
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node[key]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


@pytest.mark.parametrize("builder, path, value, message", [
    (fig1, "example1.D.2", [0.0013], r"'rootshift\.example1\.D\[2\]': every row needs the same"),
    (fig1, "example1.D.1", [-0.26, "x"], r"'rootshift\.example1\.D\[1\]\[1\]': a number"),
    (fig1, "example1.D", [[1.0], [2.0], [3.0]], r"'rootshift\.example1\.D': rows need at least"),
    (fig1, "example1.K0", [0.6, 0.1], r"'rootshift\.example1\.K0': 1 numbers"),
    (fig1, "example1.shifted_root", 4,
     r"'rootshift\.example1\.shifted_root': a root number 1\.\.3"),
    (fig1, "example1.shifted_root", 0, r"'rootshift\.example1\.shifted_root'"),
    (fig1, "example1.cases.b.alpha0", [0.25, 0.24], r"'rootshift\.example1\.cases\.b\.alpha0': 3"),
    (fig1, "example1.cases.d.increments.0", "±1e-2e", r"cases\.d\.increments\[0\]': '±1e-2e' is"),
    (fig1, "example1.cases.a.increments.1", "±", r"cases\.a\.increments\[1\]'.*'±<number>'"),
    (fig1, "example1.cases.a.increments.2", "1e-4.5", r"cases\.a\.increments\[2\]'"),
    (fig1, "example1.cases.a.increments.3", None, r"cases\.a\.increments\[3\]'"),
    (fig1, "example1.cases.c.increments", [], r"cases\.c\.increments': a non-empty list"),
    (fig3, "example2.D.2", [0.021, 0.0], r"'rootshift\.example2\.D\[2\]': every row"),
    (fig3, "example2.K0", [-0.88], r"'rootshift\.example2\.K0': 2 numbers"),
    (fig3, "example2.alpha0_imag", [0.103, -0.104], r"'rootshift\.example2\.alpha0_imag': 3"),
    (basin, "example1.cases.a.increments.0", "±1e-2",
     r"'rootshift\.example1\.cases\.a\.increments\[0\]': the basin map runs"),
    (basin, "example1.shifted_root", 2, r"'rootshift\.basin': the basin maps"),
])
def test_bad_config_is_refused_before_computing(config, builder, path, value, message):
    settings = copy.deepcopy(config["rootshift"])
    _edit(settings, path, value)
    with pytest.raises(InputError, match=message):
        builder(settings, {})


@pytest.mark.parametrize("value, message", [
    ("abc", r"field 'rootshift/example1/cases/d/increments/0': 'abc' is not valid"),
    ("±1e-2e", r"'rootshift\.example1\.cases\.d\.increments\[0\]': '±1e-2e' is not an"),
])
def test_malformed_increment_in_the_config_file_is_refused(tmp_path, value, message):
    """The schema refuses what is not a number or '±...'; the builder what does not parse."""
    data = yaml.safe_load(CONFIG_PATH.read_text(encoding="utf-8"))
    data["rootshift"]["example1"]["cases"]["d"]["increments"][0] = value
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    with pytest.raises(InputError, match=message):
        fig2(load_config(path)["rootshift"], {})
