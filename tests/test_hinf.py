"""Tests of the H∞ norm and the checked Riccati synthesis (servorepro.hinf).

The COMPleib and literature benchmarks are the repository copy in ``tests/data/compleib``
(read by :mod:`servorepro.hinf.compleib`). A CI-sized subset runs by default;
``pytest -m slow`` runs every regular COMPleib plant.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
from hinf_helpers import ab13dd

from servorepro.hinf import (
    HinfSynthesisError,
    closed_loop,
    hinf_norm,
    hinf_norm_peak,
    is_stable,
    riccati_synthesis,
    sigma_max_grid,
)
from servorepro.hinf import compleib as cl


def random_stable(rng: np.random.Generator, n: int, m: int, p: int,
                  dt: float = 0.0) -> ct.StateSpace:
    a = rng.standard_normal((n, n))
    if dt:
        a *= 0.95 / max(np.abs(np.linalg.eigvals(a)))
    else:
        a -= (max(np.linalg.eigvals(a).real) + rng.uniform(0.05, 1.0)) * np.eye(n)
    return ct.ss(a, rng.standard_normal((n, m)), rng.standard_normal((p, n)),
                 rng.standard_normal((p, m)) * rng.integers(0, 2), dt)


# ------------------------------------------------------------------ H∞ norm
@pytest.mark.parametrize("zeta", [0.01, 0.1, 0.5])
def test_norm_second_order_closed_form(zeta: float) -> None:
    # |1/(s^2 + 2 zeta s + 1)| peaks at 1/(2 zeta sqrt(1 - zeta^2)) for zeta < 1/sqrt(2).
    g = ct.ss(ct.tf([1.0], [1.0, 2 * zeta, 1.0]))
    norm, w = hinf_norm_peak(g)
    assert norm == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta**2)), rel=1e-8)
    assert w == pytest.approx(math.sqrt(1 - 2 * zeta**2), rel=1e-3)


@pytest.mark.parametrize("seed", range(12))
def test_norm_matches_ab13dd_and_grid(seed: int) -> None:
    rng = np.random.default_rng(seed)
    sys = random_stable(rng, int(rng.integers(1, 9)), int(rng.integers(1, 4)),
                        int(rng.integers(1, 4)))
    norm, w_peak = hinf_norm_peak(sys)
    assert norm == pytest.approx(ab13dd(sys), rel=1e-7)
    # A dense grid never exceeds the norm and attains it at the reported peak.
    grid = sigma_max_grid(sys, np.concatenate([[0.0], np.logspace(-3, 3, 2000)]))
    assert grid.max() <= norm * (1 + 1e-7)
    assert sigma_max_grid(sys, [w_peak])[0] == pytest.approx(norm, rel=1e-7)


@pytest.mark.parametrize("seed", range(4))
def test_norm_discrete_matchesab13dd(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    sys = random_stable(rng, 5, 2, 2, dt=0.01)
    norm, w_peak = hinf_norm_peak(sys)
    assert norm == pytest.approx(ab13dd(sys), rel=1e-7)
    assert sigma_max_grid(sys, [w_peak])[0] == pytest.approx(norm, rel=1e-6)


def test_norm_peak_confirmed_by_simulation() -> None:
    # Time-domain check: the steady-state amplitude of the response to sin(w_peak t) is the
    # norm (SISO). lsim is exact for the zero-order-hold input at dt = 1e-3 up to O(dt^2).
    g = ct.ss(ct.tf([2.0, 1.0], [1.0, 0.4, 4.0]))
    norm, w = hinf_norm_peak(g)
    t = np.arange(0.0, 60.0, 1e-3)
    y = ct.forced_response(g, t, np.sin(w * t)).outputs
    amp = np.max(np.abs(y[t > 40.0]))  # transients decay as exp(-0.2 t): < 4e-4 at t = 40
    assert amp == pytest.approx(norm, rel=2e-3)


def test_norm_unstable_and_static() -> None:
    assert hinf_norm(ct.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]])) == math.inf
    assert hinf_norm(ct.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], 0.1)) == math.inf
    assert hinf_norm(ct.ss([], [], [], [[3.0, 4.0]])) == pytest.approx(5.0)
    assert not is_stable(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]]))


def test_norm_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="rtol"):
        hinf_norm(ct.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), rtol=0.0)
    with pytest.raises(ValueError, match="StateSpace"):
        hinf_norm(ct.tf([1], [1, 1]))


# ------------------------------------------------------------------ frequency response
def sigma_per_frequency(sys: ct.StateSpace, s: np.ndarray) -> np.ndarray:
    """``sigma_max(C (s I - A)^{-1} B + D)`` solved one point at a time (the reference)."""
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    n = a.shape[0]
    return np.array([np.linalg.norm(d + c @ np.linalg.solve(si * np.eye(n) - a, b), 2)
                     for si in s])


def sigma_python_control(sys: ct.StateSpace, s: np.ndarray) -> np.ndarray:
    """The same by python-control's evaluation (Laub's Hessenberg method, slycot tb05ad)."""
    g = np.moveaxis(sys(s, squeeze=False), -1, 0)
    return np.linalg.svd(g, compute_uv=False)[:, 0]


@pytest.mark.parametrize("seed", range(6))
def test_sigma_grid_batched_equals_per_frequency_and_python_control(seed: int) -> None:
    rng = np.random.default_rng(300 + seed)
    sys = random_stable(rng, int(rng.integers(2, 25)), int(rng.integers(1, 4)),
                        int(rng.integers(1, 4)))
    # More points than one batch (256) and a last, partial batch.
    w = np.concatenate([[0.0], np.logspace(-3, 3, 600)])
    grid = sigma_max_grid(sys, w)
    np.testing.assert_allclose(grid, sigma_per_frequency(sys, 1j * w), rtol=1e-13, atol=0)
    np.testing.assert_allclose(grid, sigma_python_control(sys, 1j * w), rtol=1e-9, atol=0)


def test_sigma_grid_discrete_matches_python_control() -> None:
    rng = np.random.default_rng(17)
    sys = random_stable(rng, 6, 2, 3, dt=0.01)
    w = np.linspace(0.0, np.pi / 0.01, 300)
    z = np.exp(1j * w * 0.01)
    grid = sigma_max_grid(sys, w)
    np.testing.assert_allclose(grid, sigma_per_frequency(sys, z), rtol=1e-13, atol=0)
    np.testing.assert_allclose(grid, sigma_python_control(sys, z), rtol=1e-9, atol=0)


def test_sigma_grid_nan_only_at_a_pole() -> None:
    # Integrator and a resonance: jw I - A is singular at w = 0 and w = 2 exactly; the
    # other points of the same batch are still evaluated (|G| = |1/(jw) + 1/(4 - w^2)|).
    g = ct.ss([[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -4.0, 0.0]], [[1.0], [0.0], [1.0]],
              [[1.0, 1.0, 0.0]], [[0.0]])
    w = np.array([0.0, 0.5, 2.0, 3.0])
    grid = sigma_max_grid(g, w)
    assert np.isnan(grid[0]) and np.isnan(grid[2])
    expect = np.abs(1.0 / (1j * w[[1, 3]]) + 1.0 / (4.0 - w[[1, 3]] ** 2))
    np.testing.assert_allclose(grid[[1, 3]], expect, rtol=1e-12)


def test_sigma_grid_static_gain() -> None:
    g = ct.ss([], [], [], [[3.0, 4.0]])
    np.testing.assert_allclose(sigma_max_grid(g, [0.0, 1.0, 1e3]), 5.0, rtol=1e-15)


# ------------------------------------------------------------------ closed loop
def test_closed_loop_matches_python_control_lft() -> None:
    rng = np.random.default_rng(7)
    p = random_stable(rng, 4, 3, 3)
    k = random_stable(rng, 2, 1, 1)
    mine = closed_loop(p, k, 1, 1)
    ref = p.lft(k, nu=1, ny=1)
    w = np.logspace(-2, 2, 25)
    np.testing.assert_allclose(sigma_max_grid(mine, w), sigma_max_grid(ref, w), rtol=1e-9)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(mine.A)),
                               np.sort_complex(np.linalg.eigvals(ref.A)), rtol=1e-8)


# ------------------------------------------------------------------ Riccati synthesis
def simple_plant(d22: float = 0.0) -> ct.StateSpace:
    # x' = -x + w + u, z = [x; u], y = x + w (regular, with a known finite optimum).
    return ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]],
                 [[0.0, 0.0], [0.0, 1.0], [1.0, d22]])


def test_riccati_result_fields_and_fixed_level() -> None:
    res = riccati_synthesis(simple_plant(), 1, 1)
    assert res.method == "riccati" and res.status == "accepted"
    assert res.gamma <= res.gamma_certified * (1 + 1e-6)
    assert res.gamma == pytest.approx(ab13dd(res.closed_loop), rel=1e-6)
    assert set(res.timings) >= {"synthesis", "check"}
    lo = res.info["gamma_lower"]
    assert res.gamma_certified / lo - 1 <= 1e-4
    fixed = riccati_synthesis(simple_plant(), 1, 1, gamma=1.5 * res.gamma)
    assert fixed.gamma <= 1.5 * res.gamma and is_stable(fixed.closed_loop)
    with pytest.raises(HinfSynthesisError, match=r"n=1, nw=1, nz=2, nu=1, ny=1.*sb10ad"):
        riccati_synthesis(simple_plant(), 1, 1, gamma=0.5 * res.gamma)


def test_riccati_d22_invariance() -> None:
    # The optimal level does not depend on D22 (loop shifting); the controller does.
    g0 = riccati_synthesis(simple_plant(0.0), 1, 1, rtol=1e-6).gamma
    g1 = riccati_synthesis(simple_plant(0.7), 1, 1, rtol=1e-6).gamma
    assert g1 == pytest.approx(g0, rel=1e-5)


def test_riccati_rejects_singular_and_bad_input() -> None:
    singular = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]],
                     [[0.0, 0.0], [0.0, 1.0], [0.0, 0.0]])  # D21 = 0
    with pytest.raises(HinfSynthesisError, match="singular.*lmi_synthesis"):
        riccati_synthesis(singular, 1, 1)
    with pytest.raises(ValueError, match="nmeas"):
        riccati_synthesis(simple_plant(), 0, 1)
    with pytest.raises(ValueError, match="continuous"):
        riccati_synthesis(ct.c2d(simple_plant(), 0.1), 1, 1)
    with pytest.raises(ValueError, match="gamma"):
        riccati_synthesis(simple_plant(), 1, 1, gamma=-1.0)


def _regular_compleib() -> list[str]:
    return [n for n, r in cl.reference_gammas().items() if r["regular"]]


# CI subset: small and medium plants, including the hard cases AC4/HE5 and EB2, where
# slycot's own gamma iteration is wrong.
RICCATI_CI = {"AC4", "HE5", "NN14", "EB2"}


def _riccati_params() -> list:
    return [pytest.param(n, marks=() if n in RICCATI_CI else pytest.mark.slow)
            for n in _regular_compleib()]


def _check_design(plant: ct.StateSpace, nmeas: int, ncon: int, res,
                  ab13dd_rel: float = 1e-6) -> None:
    # Independent of the synthesis: python-control's LFT, eigenvalues, slycot's norm and a
    # dense grid (which can never exceed the true norm).
    loop = plant.lft(res.controller, nu=ncon, ny=nmeas)
    assert np.max(np.linalg.eigvals(loop.A).real) < 0
    assert ab13dd(loop) == pytest.approx(res.gamma, rel=ab13dd_rel)
    grid = sigma_max_grid(loop, np.logspace(-8, 6, 1500))
    # 1e-6, not the 2e-8 of the level-set test: on a flat low-frequency plateau the
    # crossings of a level 1e-8 above it are ill-determined (HE6 missed 1.6e-7 before the
    # start grid reached below the slowest pole).
    assert grid.max() <= res.gamma * (1 + 1e-6)


@pytest.mark.parametrize("name", _riccati_params())
def test_riccati_compleib_reference(name: str) -> None:
    b = cl.load_compleib(name)
    res = riccati_synthesis(b.plant, b.nmeas, b.ncon, rtol=1e-5)
    _check_design(b.plant, b.nmeas, b.ncon, res)
    # Regular plants: the optimum is attained, so within 1e-3 (the criterion).
    assert res.gamma == pytest.approx(b.gamma_ref, rel=1e-3)


@pytest.mark.parametrize("name, rel", [("SGC97_ex7_p907", 1e-4), ("BBMX07_example", 1e-5),
                                       ("ROCjl_Gsyn3", 1e-2)])
def test_riccati_literature_cases(name: str, rel: float) -> None:
    b = cl.load_misc_case(name)
    res = riccati_synthesis(b.plant, b.nmeas, b.ncon, rtol=1e-6)
    # Gsyn3's loop has poles from -2e-7 to -6e3: ab13dd reports a peak 4.465172 at 1e-7
    # rad/s where sigma_max(G(j 1e-7)) evaluates to 4.465077, 1e-5 above; the grid agrees
    # with our norm, so ab13dd is compared at 2e-5 there.
    _check_design(b.plant, b.nmeas, b.ncon, res,
                  ab13dd_rel=2e-5 if name == "ROCjl_Gsyn3" else 1e-6)
    assert res.gamma == pytest.approx(b.gamma_ref, rel=rel)
    if name == "BBMX07_example":
        # Closed form sqrt(0.65); control.hinfsyn reports 0.0062 here (the reason for the
        # checked bisection).
        assert res.gamma == pytest.approx(math.sqrt(0.65), rel=1e-5)


def test_compleib_loader_dimensions() -> None:
    names = cl.compleib_names(with_reference=False)
    assert len(names) == 111
    for name in names:
        b = cl.load_compleib(name)
        dims = b.meta.get("dims")
        if dims:  # plants with a reference record their dimensions
            assert (b.plant.nstates, b.ncon, b.nmeas) == (dims["nx"], dims["nu"], dims["ny"])
            assert b.plant.ninputs == dims["nw"] + dims["nu"]
            assert b.plant.noutputs == dims["nz"] + dims["ny"]
    with pytest.raises(ValueError, match="unknown COMPleib plant"):
        cl.load_compleib("NOPE")
    with pytest.raises(ValueError, match="unknown case"):
        cl.load_misc_case("NOPE")


def test_riccati_inconsistent_rejections_are_not_bounds(monkeypatch) -> None:
    # sb10ad can fail at levels above the optimum (it does just above it in some state
    # coordinates). A rejection above a norm that a checked controller achieves is such a
    # failure, not a lower bound: the reported bracket stays consistent and certified.
    from servorepro.hinf import riccati as ric_mod

    g0 = riccati_synthesis(simple_plant(), 1, 1, rtol=1e-7).gamma
    real = ric_mod._solve_level

    def failing(plant, p, nmeas, ncon, gamma, norm_rtol):
        if g0 * 1.001 < gamma < g0 * 1.3:
            return ric_mod._Trial(gamma, False, "sb10ad: simulated failure")
        return real(plant, p, nmeas, ncon, gamma, norm_rtol)

    monkeypatch.setattr(ric_mod, "_solve_level", failing)
    res = riccati_synthesis(simple_plant(), 1, 1)
    assert res.certified and is_stable(res.closed_loop)
    assert res.info["inconsistent_rejections"]
    assert all(r > res.gamma for r in res.info["inconsistent_rejections"])
    assert res.info["gamma_lower"] <= res.gamma * (1 + 2e-8)
    assert res.gamma <= res.gamma_certified * (1 + 2e-8)
    assert not res.info["bracket_closed"]
    # Without failures the bracket closes to rtol around the optimum.
    monkeypatch.setattr(ric_mod, "_solve_level", real)
    res = riccati_synthesis(simple_plant(), 1, 1)
    assert res.info["bracket_closed"] and not res.info["inconsistent_rejections"]
    assert res.info["gamma_lower"] <= g0 <= res.gamma_certified
