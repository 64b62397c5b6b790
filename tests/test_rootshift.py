"""Iterative root shifting (002): library against closed forms and independent methods."""

from __future__ import annotations

import numpy as np
import pytest

from servorepro.rootshift import (
    AffinePolynomial,
    Increment,
    RootShiftError,
    elementary_symmetric,
    elementary_symmetric_jacobian,
    place_root_least_squares,
    shift_roots,
)
from servorepro.targets.rootshift import example1_history, example2_history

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
