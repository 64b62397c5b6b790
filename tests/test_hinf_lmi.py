"""Tests of the scaled cvxpy LMI synthesis and the plant scalings (servorepro.hinf).

CI subset by default; ``pytest -m slow`` runs every other COMPleib plant with a reference.
Plants where the LMI is known not to reach the reference are strict xfails with the
observed result, so a change in behaviour is noticed either way.
"""

from __future__ import annotations

import math
import warnings

import control as ct
import numpy as np
import pytest
import slycot

from servorepro.hinf import (
    HinfSynthesisError,
    closed_loop,
    hinf_norm,
    lmi_synthesis,
    riccati_synthesis,
)
from servorepro.hinf import compleib as cl
from servorepro.hinf.plant import partition
from servorepro.hinf.scaling import (
    balance,
    balance_solution,
    normalise_io,
    scale_plant,
    time_scale,
)

HAVE_BENCH = cl.benchmark_dir().is_dir()
needs_bench = pytest.mark.skipif(not HAVE_BENCH, reason="../shared/benchmarks not present")

pytestmark = pytest.mark.filterwarnings("ignore:Solution may be inaccurate")


def ab13dd(sys: ct.StateSpace) -> float:
    n = sys.nstates
    return float(slycot.ab13dd("C", "I", "N", "D", n, sys.ninputs, sys.noutputs,
                               np.asarray(sys.A), np.eye(n), np.asarray(sys.B),
                               np.asarray(sys.C), np.asarray(sys.D))[0])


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


# ------------------------------------------------------------------ scalings
def test_scalings_preserve_closed_loop() -> None:
    # A controller designed for the scaled plant and mapped back achieves the same norm on
    # the original plant (checked with slycot's norm, independent of our own).
    plant = random_regular_plant(3)
    for f in (lambda p: normalise_io(p, 1, 1), lambda p: time_scale(p, 7.0),
              lambda p: time_scale(p, 7.0, symmetric=True), balance,
              lambda p: scale_plant(p, 1, 1),
              lambda p: scale_plant(p, 1, 1, gramian=False, symmetric_time=True)):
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
# CI subset: the original spread plus the plants that needed the solution-balanced re-solve
# (REA3, NN15: the first solve ends 59 % low / 5.7e-3 high) or the symmetric time-scale
# fallback (WEC1: the first solve fails), as regression tests of both.
LMI_CI = {"AC1", "AC2", "AC4", "HE1", "REA2", "REA3", "DIS4", "NN2", "NN15", "EB2", "ROC9",
          "WEC1", "SGC97_ex7_p907", "BBMX07_example", "ROCjl_Gsyn3"}
# Observed failures of this formulation (Clarabel 0.11.1), kept as strict xfails so that a
# change in behaviour is noticed. None at present: REA3, JE3, NN15 and WEC1 failed before
# the refinement and the fallback.
KNOWN_FAIL: dict[str, str] = {}


def _lmi_params() -> list:
    if not HAVE_BENCH:
        return []
    out = []
    for name in cl.compleib_names() + cl.misc_case_names():
        marks = []
        if name not in LMI_CI:
            marks.append(pytest.mark.slow)
        if name in KNOWN_FAIL:
            marks.append(pytest.mark.xfail(reason=KNOWN_FAIL[name], strict=True))
        out.append(pytest.param(name, marks=marks))
    return out


@needs_bench
@pytest.mark.parametrize("name", _lmi_params())
def test_lmi_compleib_reference(name: str) -> None:
    b = (cl.load_compleib(name) if name in cl.reference_gammas() else cl.load_misc_case(name))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = lmi_synthesis(b.plant, b.nmeas, b.ncon)
    tol = 1e-2 if name in HARD else 1e-3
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
    # honest certificate, and no better than the optimum.
    # (An inaccurate solve may overshoot its level slightly: DIS3 by 7.7e-5.)
    assert res.gamma <= res.gamma_certified * (1 + tol)
    assert b.gamma_ref * (1 - tol) <= res.gamma
    assert res.gamma <= b.gamma_ref * res.gamma_certified / res.info["gamma_opt"] * (1 + tol)


@needs_bench
def test_refinement_and_fallback_are_recorded() -> None:
    # REA3: the first projection solve is inaccurate and 59 % low; the re-solve in the
    # solution-balanced coordinates is clean and is the one kept.
    b = cl.load_compleib("REA3")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = lmi_synthesis(b.plant, b.nmeas, b.ncon)
        plain = lmi_synthesis(b.plant, b.nmeas, b.ncon, refinements=0)
    first, refined = res.info["level_attempts"]
    assert first["stage"] == "minimise" and refined["stage"] == "minimise[refined 1]"
    assert refined["status"] == "optimal" and first["status"] != "optimal"
    assert res.info["gamma_opt"] == refined["gamma"]
    assert plain.info["gamma_opt"] < 0.5 * b.gamma_ref       # the unrefined level is wrong
    assert plain.info["level_exceeded"] and not res.info["level_exceeded"]
    # WEC1: the first solve fails; the symmetric time split is tried and recorded.
    b = cl.load_compleib("WEC1")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = lmi_synthesis(b.plant, b.nmeas, b.ncon)
    stages = [a["stage"] for a in res.info["level_attempts"]]
    assert stages[0] == "minimise" and "failed" in res.info["level_attempts"][0]["status"]
    assert stages[1] == "minimise[symmetric time]"
    assert res.info["scaling"]["time_split"] == "symmetric"
