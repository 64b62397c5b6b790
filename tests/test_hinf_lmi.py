"""Tests of the scaled cvxpy LMI synthesis and the plant scalings (servorepro.hinf).

CI subset by default; ``pytest -m slow`` runs every other COMPleib plant with a reference.
Every result must be certified (``HinfResult.certified``) and within the benchmark
tolerance; there are no expected failures.
"""

from __future__ import annotations

import functools
import math
import warnings

import control as ct
import numpy as np
import pytest
from hinf_helpers import ab13dd, load_benchmark, perturbed_lmi_data

from servorepro.hinf import (
    HinfSynthesisError,
    closed_loop,
    hinf_norm,
    lmi_synthesis,
    riccati_synthesis,
)
from servorepro.hinf import compleib as cl
from servorepro.hinf.certificate import projection_data, verified_level
from servorepro.hinf.plant import partition
from servorepro.hinf.scaling import (
    balance,
    balance_solution,
    normalise_io,
    orthogonal_matrix,
    rotate_states,
    scale_plant,
    schur_coordinates,
    time_scale,
)

pytestmark = pytest.mark.filterwarnings("ignore:Solution may be inaccurate")


def random_regular_plant(seed: int, n: int = 4, nw: int = 2, nz: int = 2,
                         d22: bool = False) -> ct.StateSpace:
    """Random stable generalised plant with D12 = [0; I], D21 = [0 I] (regular)."""
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    a -= (max(np.linalg.eigvals(a).real) + 0.5) * np.eye(n)
    nu = ny = 1
    b = rng.standard_normal((n, nw + nu))
    c = rng.standard_normal((nz + ny, n))
    d = np.zeros((nz + ny, nw + nu))
    d[nz - 1, nw] = 1.0          # D12
    d[nz, nw - 1] = 1.0          # D21
    d[:nz, :nw] = 0.1 * rng.standard_normal((nz, nw))
    if d22:
        d[nz:, nw:] = 0.5
    return ct.ss(a, b, c, d)


# ------------------------------------------------------------------ conic data
def test_sdp_matches_closed_form_and_cvxpy() -> None:
    # min t s.t. A^T X + X A << -Q, X << t I and [[X, I], [I, X]] >= 0 (X >= I): with the
    # Lyapunov solution X_L >= I, X = X_L is optimal and t = max eig(X_L). Clarabel
    # directly and SCS through cvxpy solve the same conic data.
    from scipy import linalg

    from servorepro.hinf.sdp import SDP, bmat, tr

    rng = np.random.default_rng(5)
    n = 4
    a = rng.standard_normal((n, n))
    a -= (max(np.linalg.eigvals(a).real) + 0.2) * np.eye(n)
    q = 50.0 * np.eye(n)
    x_lyap = linalg.solve_continuous_lyapunov(a.T, -q)
    assert np.linalg.eigvalsh(x_lyap).min() > 1.0
    values = {}
    for solver in ("CLARABEL", "SCS"):
        prog = SDP()
        prog.symmetric("X", n)
        prog.scalar("t")
        v = prog.probes()
        x, one = v["X"], prog.one
        prog.lmi(tr(a) @ x + x @ a + one * q, "<<")
        prog.lmi(x - v["t"][:, None, None] * np.eye(n), "<<")
        prog.lmi(bmat([[x, one * np.eye(n)], [one * np.eye(n), x]]), ">>")
        prog.minimise("t")
        status, sol, _ = prog.solve(solver, {"eps_abs": 1e-9, "eps_rel": 1e-9}
                                    if solver == "SCS" else {})
        assert status == "optimal"
        values[solver] = prog.value(sol, "t")
        xs = prog.value(sol, "X")
        assert np.allclose(xs, xs.T) and np.linalg.eigvalsh(xs).min() >= 1 - 1e-6
    expect = float(np.linalg.eigvalsh(x_lyap).max())
    assert values["CLARABEL"] == pytest.approx(expect, rel=1e-6)
    assert values["SCS"] == pytest.approx(expect, rel=1e-4)


def test_sdp_rejects_bad_declarations() -> None:
    from servorepro.hinf.sdp import SDP

    prog = SDP()
    prog.scalar("g")
    with pytest.raises(ValueError, match="declared twice"):
        prog.scalar("g")
    prog.probes()
    with pytest.raises(ValueError, match="after probes"):
        prog.scalar("h")
    with pytest.raises(ValueError, match="sense"):
        prog.lmi(np.zeros((2, 1, 1)), "<")
    with pytest.raises(ValueError, match="unknown Clarabel setting"):
        prog.solve("CLARABEL", {"no_such_setting": 1})


# ------------------------------------------------------------------ scalings
def test_scalings_preserve_closed_loop() -> None:
    # A controller designed for the scaled plant and mapped back achieves the same norm on
    # the original plant (checked with slycot's norm, independent of our own).
    plant = random_regular_plant(3)
    for f in (lambda p: normalise_io(p, 1, 1), lambda p: time_scale(p, 7.0),
              lambda p: time_scale(p, 7.0, symmetric=True), balance,
              lambda p: scale_plant(p, 1, 1),
              lambda p: scale_plant(p, 1, 1, gramian=False, symmetric_time=True),
              lambda p: rotate_states(p, 3), schur_coordinates):
        scaled, unscale, _ = f(plant)
        res = riccati_synthesis(scaled, 1, 1, gamma=2.0 * riccati_synthesis(scaled, 1, 1).gamma)
        on_original = plant.lft(unscale(res.controller), nu=1, ny=1)
        assert ab13dd(on_original) == pytest.approx(res.gamma, rel=1e-6)


def test_balance_solution_equalises_r_and_s() -> None:
    # R -> T R T^T and S -> T^-T S T^-1 both become the same diagonal matrix; the transfer
    # function is unchanged (compared on sample frequencies).
    plant = random_regular_plant(5)
    rng = np.random.default_rng(0)
    m1, m2 = rng.standard_normal((2, 4, 4))
    r, s = m1 @ m1.T + 0.1 * np.eye(4), m2 @ m2.T + 0.1 * np.eye(4)
    new, unscale, info = balance_solution(plant, r, s)
    t, ti = info["T"], np.linalg.inv(info["T"])
    assert np.allclose(t @ r @ t.T, np.diag(info["sigma"]), atol=1e-10)
    assert np.allclose(ti.T @ s @ ti, np.diag(info["sigma"]), atol=1e-10)
    # sigma are the square roots of the eigenvalues of R S (invariant under T).
    sig = np.sqrt(np.sort(np.linalg.eigvals(r @ s).real))
    assert np.sort(info["sigma"]) == pytest.approx(sig, rel=1e-9)
    for w in (0.1, 1.0, 10.0):
        assert np.allclose(new(1j * w), plant(1j * w), rtol=1e-9, atol=1e-12)
    assert unscale(plant) is plant
    with pytest.raises(ValueError, match="must be 4x4"):
        balance_solution(plant, r[:3, :3], s)
    with pytest.raises(ValueError, match="positive definite"):
        balance_solution(plant, -r, s)


def test_orthogonal_coordinates() -> None:
    # The rotation is orthogonal and seeded (same matrix every call); Schur coordinates
    # make A quasi-triangular whatever orthogonal coordinates the plant came in.
    q = orthogonal_matrix(5, 7)
    assert np.allclose(q.T @ q, np.eye(5), atol=1e-14)
    assert np.array_equal(q, orthogonal_matrix(5, 7))
    plant = random_regular_plant(4)
    for p in (plant, rotate_states(plant, 2)[0]):
        t = np.asarray(schur_coordinates(p)[0].A)
        assert np.allclose(np.tril(t, -2), 0.0, atol=1e-12)
        assert np.allclose(np.sort_complex(np.linalg.eigvals(t)),
                           np.sort_complex(np.linalg.eigvals(plant.A)), atol=1e-10)


def test_time_scale_rejects_bad_w0() -> None:
    with pytest.raises(ValueError, match="w0"):
        time_scale(random_regular_plant(0), -1.0)


# ------------------------------------------------------------------ LMI vs Riccati
@pytest.mark.parametrize("seed", range(4))
def test_lmi_agrees_with_riccati_on_random_plants(seed: int) -> None:
    plant = random_regular_plant(10 + seed)
    ric = riccati_synthesis(plant, 1, 1, rtol=1e-6)
    lmi = lmi_synthesis(plant, 1, 1, backoff=1.001)
    # Optimal levels agree (both are accurate to ~1e-6 here); the LMI controller sits at
    # the back-off and is honest about it.
    assert lmi.info["gamma_opt"] == pytest.approx(ric.gamma, rel=1e-4)
    assert ric.gamma * (1 - 1e-4) <= lmi.gamma <= lmi.gamma_certified * (1 + 1e-6)
    assert lmi.gamma_certified == pytest.approx(1.001 * lmi.info["gamma_opt"], rel=1e-12)
    assert ab13dd(plant.lft(lmi.controller, nu=1, ny=1)) == pytest.approx(lmi.gamma, rel=1e-6)


def test_lmi_with_d22_matches_riccati() -> None:
    plant = random_regular_plant(21, d22=True)
    ric = riccati_synthesis(plant, 1, 1, rtol=1e-6)
    lmi = lmi_synthesis(plant, 1, 1)
    assert lmi.info["gamma_opt"] == pytest.approx(ric.gamma, rel=1e-4)
    assert hinf_norm(closed_loop(plant, lmi.controller, 1, 1)) == pytest.approx(lmi.gamma)
    assert lmi.gamma <= lmi.gamma_certified * (1 + 1e-6)


@pytest.mark.parametrize("level_method", ["cov", "cov_min"])
def test_lmi_level_methods(level_method: str) -> None:
    plant = random_regular_plant(12)
    ric = riccati_synthesis(plant, 1, 1, rtol=1e-6)
    lmi = lmi_synthesis(plant, 1, 1, level_method=level_method)
    assert lmi.info["gamma_opt"] == pytest.approx(ric.gamma, rel=1e-3)
    assert lmi.gamma >= ric.gamma * (1 - 1e-4)


def test_lmi_with_feedthrough() -> None:
    plant = random_regular_plant(13)
    ric = riccati_synthesis(plant, 1, 1, rtol=1e-6)
    lmi = lmi_synthesis(plant, 1, 1, feedthrough=True)
    assert lmi.info["gamma_opt"] == pytest.approx(ric.gamma, rel=1e-4)
    assert ric.gamma * (1 - 1e-4) <= lmi.gamma <= lmi.gamma_certified * (1 + 1e-6)


def test_lmi_fixed_level_and_errors() -> None:
    plant = random_regular_plant(11)
    g = riccati_synthesis(plant, 1, 1).gamma
    res = lmi_synthesis(plant, 1, 1, gamma=1.2 * g)
    assert res.method == "lmi" and res.gamma_certified == 1.2 * g
    assert res.gamma <= 1.2 * g * (1 + 1e-6)
    assert set(res.timings) >= {"synthesis", "check"}
    with pytest.raises(HinfSynthesisError, match=r"n=4, nw=2, nz=2, nu=1, ny=1.*CLARABEL"):
        lmi_synthesis(plant, 1, 1, gamma=0.5 * g)
    with pytest.raises(ValueError, match="solver must be one of"):
        lmi_synthesis(plant, 1, 1, solver="NOPE")
    with pytest.raises(ValueError, match="backoff"):
        lmi_synthesis(plant, 1, 1, backoff=0.9)
    with pytest.raises(ValueError, match="level_method"):
        lmi_synthesis(plant, 1, 1, level_method="bogus")
    with pytest.raises(ValueError, match="refinements"):
        lmi_synthesis(plant, 1, 1, refinements=-1)


# ------------------------------------------------------------------ singular case
def test_singular_d21_zero_only_lmi() -> None:
    # x' = -x + w + u, z = [x; u], y = x (D21 = 0). With u = -k x the norm is
    # sqrt(1 + k^2)/(1 + k) (at w = 0), minimal at k = 1: gamma_opt = 1/sqrt(2), an infimum
    # for strictly proper controllers (approached by fast ones).
    plant = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]],
                  [[0.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
    with pytest.raises(HinfSynthesisError, match="singular"):
        riccati_synthesis(plant, 1, 1)
    res = lmi_synthesis(plant, 1, 1)
    assert res.info["gamma_opt"] == pytest.approx(1 / math.sqrt(2), rel=1e-5)
    assert 1 / math.sqrt(2) < res.gamma <= res.gamma_certified * (1 + 1e-6)
    assert res.gamma_certified == pytest.approx(1.01 / math.sqrt(2), rel=1e-5)


# ------------------------------------------------------------------ COMPleib
# Hard for interior-point LMI solvers (benchmarks README): tolerance 1e-2 instead of 1e-3.
HARD = {"AC4", "AC7", "HE1", "HE5"}
# CI subset: the original spread plus the plants whose first solve goes wrong on some
# machine (REA3: 59 % low and inconsistent on this AMD EPYC; NN15: inaccurate, 5.7e-3 high;
# WEC1: fails), as regression tests of the verification, refinement and retries.
LMI_CI = {"AC1", "AC2", "AC4", "HE1", "REA2", "REA3", "DIS4", "NN2", "NN15", "EB2", "ROC9",
          "WEC1", "SGC97_ex7_p907", "BBMX07_example", "ROCjl_Gsyn3"}


def _lmi_params() -> list:
    out = []
    for name in cl.compleib_names() + cl.misc_case_names():
        marks = []
        if name not in LMI_CI:
            marks.append(pytest.mark.slow)
        out.append(pytest.param(name, marks=marks))
    return out


@functools.cache
def _compleib_lmi(name: str):
    """The default LMI design of a benchmark plant (computed once per session)."""
    b = load_benchmark(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return b, lmi_synthesis(b.plant, b.nmeas, b.ncon)


@pytest.mark.parametrize("name", _lmi_params())
def test_lmi_compleib_reference(name: str) -> None:
    b, res = _compleib_lmi(name)
    tol = 1e-2 if name in HARD else 1e-3
    assert res.certified
    loop = b.plant.lft(res.controller, nu=b.ncon, ny=b.nmeas)
    assert np.max(np.linalg.eigvals(loop.A).real) < 0
    assert ab13dd(loop) == pytest.approx(res.gamma, rel=1e-6, abs=1e-12)
    if b.gamma_ref == 0.0:
        # Perfect disturbance rejection (AC1): the relative criterion becomes an absolute
        # one on the plant's own gain scale |C1| |B1| / |A|.
        p = partition(b.plant, b.nmeas, b.ncon)
        scale = (np.linalg.norm(p.C1, 2) * np.linalg.norm(p.B1, 2)
                 / np.max(np.abs(np.linalg.eigvals(p.A))))
        assert 0.0 <= res.info["gamma_opt"] <= tol * scale
        assert res.gamma <= tol * scale
        return
    # The optimal level: within the tolerance of the cross-checked reference.
    assert res.info["gamma_opt"] == pytest.approx(b.gamma_ref, rel=tol)
    # The controller: stabilising (independent LFT + eigenvalues), norm confirmed by slycot,
    # certificate within its stated tolerance (cert_rtol 1e-4), and no better than the
    # optimum.
    assert res.gamma <= res.gamma_certified * (1 + 1e-4)
    assert b.gamma_ref * (1 - tol) <= res.gamma
    assert res.gamma <= b.gamma_ref * res.gamma_certified / res.info["gamma_opt"] * (1 + tol)


# ------------------------------------------------------------------ certification
# The failure of issue 15 (REA3 on an AMD EPYC machine: Clarabel's first projection solve
# ends "optimal_inaccurate" 59 % below the optimum, the refinement fails) depends on the
# CPU, so the mechanisms are tested here by making the solver wrong on purpose; the real
# plants under perturbed numerical paths are in test_hinf_robustness.py.
def _tamper_levels(monkeypatch, calls: int, factor: float) -> list[int]:
    """Make the first ``calls`` projection minimisations claim ``factor`` x their level."""
    from servorepro.hinf import lmi as lmi_mod

    real, seen = lmi_mod._solve, [0]

    def solve(prob, solver, options):
        status, x, t = real(prob, solver, options)
        if prob.minimises is not None and x is not None and seen[0] < calls:
            seen[0] += 1
            name = prob.minimises
            return "optimal_inaccurate", prob.with_value(x, name, factor * prob.value(x, name)), t
        return status, x, t

    monkeypatch.setattr(lmi_mod, "_solve", solve)
    return seen


def test_verified_level_bounds_the_optimum() -> None:
    # The level certified by any positive definite R, S is an upper bound on the optimum
    # (Riccati, accurate to 1e-6 here); at the LMI's own solution it is the optimum.
    plant = random_regular_plant(10)
    g_opt = riccati_synthesis(plant, 1, 1, rtol=1e-7).gamma
    data = projection_data(partition(plant, 1, 1))
    rng = np.random.default_rng(1)
    for _ in range(20):
        m1, m2 = rng.standard_normal((2, 4, 4))
        r, s = m1 @ m1.T + 0.1 * np.eye(4), m2 @ m2.T + 0.1 * np.eye(4)
        level, info = verified_level(data, r, s)
        assert level >= g_opt * (1 - 1e-6)
        assert info["repaired"] in ("R", "S", "none")
    res = lmi_synthesis(plant, 1, 1)
    assert res.certified
    assert g_opt * (1 - 1e-6) <= res.info["gamma_opt"] <= g_opt * (1 + 1e-4)
    for a in res.info["level_attempts"]:
        assert a["gamma_verified"] >= g_opt * (1 - 1e-6)
    assert verified_level(data, -np.eye(4), np.eye(4))[0] == math.inf


def test_wrong_minimiser_is_not_returned(monkeypatch) -> None:
    # Issue 15 in miniature: both solves of the first path claim 40 % of their level as
    # "optimal_inaccurate". The verified level exposes them; the next path certifies.
    plant = random_regular_plant(11)
    g_opt = riccati_synthesis(plant, 1, 1, rtol=1e-7).gamma
    _tamper_levels(monkeypatch, calls=2, factor=0.4)
    res = lmi_synthesis(plant, 1, 1)
    first = res.info["level_attempts"][0]
    assert first["status"] == "optimal_inaccurate" and not first["consistent"]
    assert first["gamma_verified"] > 2.0 * first["gamma"]
    assert res.info["variant"] == "symmetric time"
    assert "no consistent level" in res.info["failed_variants"][0]
    assert res.certified and res.info["gamma_opt"] == pytest.approx(g_opt, rel=1e-4)
    assert res.gamma <= res.gamma_certified * (1 + 1e-4)
    # Without retries the same failure raises, naming the plant, the level and statuses.
    _tamper_levels(monkeypatch, calls=2, factor=0.4)
    with pytest.raises(HinfSynthesisError, match=r"n=4, nw=2, nz=2, nu=1, ny=1.*gamma="
                       r"minimised.*no consistent level.*optimal_inaccurate"):
        lmi_synthesis(plant, 1, 1, retries=False)


@pytest.mark.parametrize("controller", ["well_posed", "conditioned"])
def test_controller_above_its_level_is_not_returned(monkeypatch, controller: str) -> None:
    # The first fixed-level solve returns a solution of a level 3x higher than asked: its
    # controller misses the level, so the design is repeated on the next numerical path at
    # the same level (larger back-offs only come after every path).
    from servorepro.hinf import lmi as lmi_mod

    seen = [0]
    if controller == "well_posed":
        real_wp = lmi_mod._well_posed

        def wrong(coords, nmeas, ncon, level, *args):
            seen[0] += 1
            return real_wp(coords, nmeas, ncon, 3.0 * level if seen[0] == 1 else level, *args)

        monkeypatch.setattr(lmi_mod, "_well_posed", wrong)
    else:
        real_fl = lmi_mod._fixed_level

        def wrong(p, level, *args):
            seen[0] += 1
            return real_fl(p, 3.0 * level if seen[0] == 1 else level, *args)

        monkeypatch.setattr(lmi_mod, "_fixed_level", wrong)
    plant = random_regular_plant(12)
    res = lmi_synthesis(plant, 1, 1, backoff=1.001, controller=controller)
    assert len(res.info["levels_tried"]) == 2 and "exceeds the level" in res.status
    assert "exceeds the level" in res.info["failed_variants"][0]
    assert res.info["variant"] == "symmetric time"
    assert res.certified and res.gamma <= res.gamma_certified * (1 + 1e-4)
    assert res.gamma_certified == pytest.approx(1.001 * res.info["gamma_opt"], rel=1e-12)


def test_stalled_level_is_not_returned(monkeypatch) -> None:
    # A level search that ends 50 % above the optimum is caught by its own controller
    # (which achieves less); the next path's lower level is used.
    from servorepro.hinf import lmi as lmi_mod

    real, seen = lmi_mod._level_search, [0]

    def search(*args):
        lvl, coords, recs, sol = real(*args)
        seen[0] += 1
        return (1.5 * lvl if seen[0] == 1 else lvl), coords, recs, sol

    monkeypatch.setattr(lmi_mod, "_level_search", search)
    plant = random_regular_plant(13)
    g_opt = riccati_synthesis(plant, 1, 1, rtol=1e-7).gamma
    res = lmi_synthesis(plant, 1, 1)
    assert "stalled" in res.info["failed_variants"][0]
    assert res.certified and res.info["gamma_opt"] == pytest.approx(g_opt, rel=1e-4)


def test_riccati_level_on_regular_plants(monkeypatch) -> None:
    # Every LMI minimisation wrong: on a regular plant the checked Riccati bisection gives
    # the level, and the LMI controller is designed at it.
    plant = random_regular_plant(14)
    g_opt = riccati_synthesis(plant, 1, 1, rtol=1e-7).gamma
    _tamper_levels(monkeypatch, calls=10**6, factor=0.4)
    res = lmi_synthesis(plant, 1, 1)
    assert res.info["gamma_opt_source"] == "riccati" and res.certified
    assert res.info["gamma_opt"] == pytest.approx(g_opt, rel=1e-4)
    assert res.info["gamma_lower"] <= res.gamma
    assert res.gamma <= res.gamma_certified * (1 + 1e-4)


@pytest.mark.parametrize("name", ["REA3", "AC4", "BBMX07_example"])
def test_direct_backend_is_certified(name: str) -> None:
    # The conic data handed to Clarabel directly: another numerical path, the same checks.
    b = load_benchmark(name)
    res = lmi_synthesis(b.plant, b.nmeas, b.ncon, backend="direct")
    tol = 1e-2 if name == "AC4" else 1e-3
    assert res.certified and res.info["gamma_opt"] == pytest.approx(b.gamma_ref, rel=tol)
    assert res.gamma <= res.gamma_certified * (1 + 1e-4)
    assert ab13dd(closed_loop(b.plant, res.controller, b.nmeas, b.ncon)) == pytest.approx(
        res.gamma, rel=1e-6)
    with pytest.raises(ValueError, match="backend"):
        lmi_synthesis(b.plant, b.nmeas, b.ncon, backend="nope")


def test_rea3_is_certified_and_its_attempts_recorded() -> None:
    # REA3, the plant of issue 15: whatever this machine's solver does on the first path,
    # the result is certified, and every attempt records its claimed and verified level.
    b, res = _compleib_lmi("REA3")
    assert res.certified and res.info["gamma_opt"] == pytest.approx(b.gamma_ref, rel=1e-3)
    assert res.info["gamma_opt"] <= res.gamma * (1 + 1e-4)
    for a in res.info["level_attempts"]:
        assert {"variant", "stage", "status", "gamma", "gamma_verified",
                "consistent"} <= set(a)
        if a["consistent"]:
            assert a["gamma_verified"] <= a["gamma"] * (1 + 1e-4) + 1e-6
            assert a["gamma_verified"] >= b.gamma_ref * (1 - 1e-3)
    kept = [a for a in res.info["level_attempts"] if a["consistent"]]
    assert res.info["gamma_opt"] == min(a["gamma_verified"] for a in kept)


def _railway_type4():
    """The railway type-4 generalised plant (``D21 = 0``) at its Table 2 gamma, from the
    configured vehicle and weights (as the railway targets build it)."""
    from servorepro import railway as rw
    from servorepro.pipeline import load_config

    cfg = load_config()["railway"]
    gp = rw.generalized_plant(rw.VehicleParameters(**cfg["vehicle"]), 4,
                              float(cfg["design_gamma"]["type4"]),
                              rw.Weights.from_config(cfg["weights"]))
    return gp.system, gp.nmeas, gp.ncon


def _continuity_plant(name: str):
    if name == "railway type 4":
        return _railway_type4()
    if name == "random":
        return random_regular_plant(2), 1, 1
    b = load_benchmark(name)
    return b.plant, b.nmeas, b.ncon


@pytest.mark.parametrize("name", ["railway type 4", "EB1", "REA1", "random"])
def test_default_controller_is_continuous_in_the_data(name: str) -> None:
    # Rounding-size perturbations of the solver's data (1e-15 relative, three seeds) move
    # the achieved norm of the default (well-posed) design by <= 1e-6 relative and keep the
    # controller's stability (the conditioned design of the railway type-4 plant moves by
    # up to 3e-3 and flips between stable and unstable).
    plant, nmeas, ncon = _continuity_plant(name)
    ref = lmi_synthesis(plant, nmeas, ncon)
    assert ref.certified and ref.info["controller"] == "well_posed"
    assert ref.gamma <= ref.gamma_certified * (1 + 1e-4)
    stable = np.linalg.eigvals(ref.controller.A).real.max() < 0
    for seed in (1, 2, 3):
        with perturbed_lmi_data(1e-15, seed):
            res = lmi_synthesis(plant, nmeas, ncon)
        assert res.certified
        assert abs(res.gamma / ref.gamma - 1.0) <= 1e-6
        assert (np.linalg.eigvals(res.controller.A).real.max() < 0) == stable


@pytest.mark.parametrize("name", ["HE1", "AC4"])
def test_well_posed_certifies_at_the_default_backoff(name: str) -> None:
    # Plants whose strongly convex design Clarabel cannot solve accurately in the scaled
    # coordinates (unknowns of 1e4): the least-norm design in balanced coordinates
    # certifies at the default back-off, without escalating.
    b = load_benchmark(name)
    res = lmi_synthesis(b.plant, b.nmeas, b.ncon)
    assert res.certified and res.info["controller"] == "well_posed"
    assert res.gamma_certified == pytest.approx(1.01 * res.info["gamma_opt"], rel=1e-12)
    assert "least-norm" in res.status
    assert ab13dd(closed_loop(b.plant, res.controller, b.nmeas, b.ncon)) == pytest.approx(
        res.gamma, rel=1e-6)


def test_controller_stage_rejects_bad_options() -> None:
    plant = random_regular_plant(2)
    with pytest.raises(ValueError, match="controller must be one of"):
        lmi_synthesis(plant, 1, 1, controller="unique")
    old = lmi_synthesis(plant, 1, 1, controller="conditioned")
    assert old.certified and old.info["controller"] == "conditioned"


def test_conditioning_does_not_depend_on_where_the_maximisation_stops() -> None:
    # Railway type 2 at gamma ~ 10: the maximisation of b crawls (after 27 iterations
    # b = 8.13, after 200 still growing at 9.09, gap 1e-8), so a beta taken from its last
    # iterate would follow the iteration budget across the ladder point B_1 = 8.86. The
    # ladder point found must be the same for every budget, feasible, and the highest one.
    from servorepro import railway as rw
    from servorepro.hinf import lmi, lmi_cvxpy
    from servorepro.pipeline import load_config

    cfg = load_config()["railway"]
    gp = rw.generalized_plant(rw.VehicleParameters(**cfg["vehicle"]), 2, 10.0103,
                              rw.Weights.from_config(cfg["weights"]))
    scaled, _, _ = scale_plant(gp.system, gp.nmeas, gp.ncon)
    p = partition(scaled, gp.nmeas, gp.ncon)
    level = 770.3
    betas = set()
    for budget in (30, 100, 200):
        statuses: dict = {}
        betas.add(lmi._conditioning(p, level, 1e-8, False, "CLARABEL",
                                    {"max_threads": 1, "max_iter": budget}, statuses, {}, ""))
        if budget == 30:
            assert statuses["condition"] != "optimal"  # the ladder was searched
    assert len(betas) == 1
    (beta,) = betas
    k = round(8 * math.log2(math.log(beta)))
    assert beta == pytest.approx(lmi._ladder_beta(k), rel=1e-15)
    feas = lmi_cvxpy.coupling_feasibility_problem(p, level, 1e-8, lmi._ladder_point(k), False)
    assert feas.solve("CLARABEL", {"max_threads": 1})[0] == "optimal"
    top = lmi._ladder_index(lmi._BETA_MAX)
    if k < top:
        above = lmi_cvxpy.coupling_feasibility_problem(p, level, 1e-8,
                                                       lmi._ladder_point(k + 1), False)
        assert above.solve("CLARABEL", {"max_threads": 1})[0] != "optimal"
