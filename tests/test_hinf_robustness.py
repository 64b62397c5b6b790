"""Robustness of the certified H∞ syntheses against the solver's numerical path.

An interior-point solve depends on rounding: COMPleib REA3's first projection solve ends
59 % below the optimum on this AMD EPYC machine and not on another. The other machine is
not available, so these tests perturb the numerical path the way another CPU does:

- ``rotation``: a random orthogonal change of state coordinates of the plant
  (:func:`~servorepro.hinf.scaling.rotate_states`, fixed seeds): the same transfer function
  and conditioning, different rounding;
- ``blas``: in a subprocess, OpenBLAS with 1 and 2 threads and with the kernels it selects
  on other CPUs (``OPENBLAS_CORETYPE``: Sandy Bridge, Nehalem, Prescott; AVX-512 kernels
  cannot run on this AVX2 machine). Clarabel does its SDP eigendecompositions through
  scipy's OpenBLAS, so this is the path another CPU takes (with Sandy Bridge kernels REA3
  is fine and JE3 fails instead);
- ``tolerance``: Clarabel's stopping tolerances tighter and looser than its defaults.

Every run must be **certified** (``result.certified``, re-checked here independently:
python-control's LFT, eigenvalues, slycot's ``ab13dd``) and within the COMPleib benchmark
tolerance (1e-3, 1e-2 on the hard plants), or raise :class:`HinfSynthesisError` with the
reason (the plant dimensions and every solver status in its message); a raise is then
recorded as a warning, never counted as a pass of the optimum. Anything else -- a wrong
level, an uncertified result, another exception -- fails.

CI runs a subset (REA3 and a few others) with the production tier (marker ``heavy``);
``pytest -m slow`` every plant with a reference.
``python tests/test_hinf_robustness.py --summary`` prints the counts of the whole sweep.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from hinf_helpers import ab13dd, load_benchmark

from servorepro.hinf import (
    HinfSynthesisError,
    lmi_synthesis,
    riccati_synthesis,
    sigma_max_grid,
)
from servorepro.hinf import compleib as cl
from servorepro.hinf.plant import partition
from servorepro.hinf.riccati import is_regular
from servorepro.hinf.scaling import rotate_states

# The whole sweep is a long cross-check: its CI subset runs with the production tier.
pytestmark = [pytest.mark.filterwarnings("ignore:Solution may be inaccurate"), pytest.mark.heavy]

# Hard for interior-point LMI solvers (benchmarks README): tolerance 1e-2 instead of 1e-3.
HARD = {"AC4", "AC7", "HE1", "HE5"}
# CI subset: REA3 (the issue), WEC1 (its first solve fails), NN15 (inaccurate first
# solve), AC4 (hard, regular: both methods) and BBMX07 (regular, closed-form optimum); each
# under one rotation (REA3 two) and one tolerance setting, and two BLAS environments.
CI_PLANTS = ("REA3", "WEC1", "NN15", "AC4", "BBMX07_example")
ROTATIONS = (1, 2, 3)
CI_ROTATIONS = {"REA3": (1, 2), "WEC1": (1,), "NN15": (2,), "AC4": (3,),
                "BBMX07_example": (1,)}
TOLERANCES = {
    "loose": {"tol_gap_abs": 1e-7, "tol_gap_rel": 1e-7, "tol_feas": 1e-7},
    "tight": {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10},
}
CI_TOLERANCES = {"REA3": ("tight",), "WEC1": ("loose",), "NN15": ("tight",),
                 "AC4": ("loose",), "BBMX07_example": ("tight",)}
BLAS = {
    "threads1": {"OPENBLAS_NUM_THREADS": "1"},
    "threads2": {"OPENBLAS_NUM_THREADS": "2"},
    "sandybridge-threads1": {"OPENBLAS_CORETYPE": "SandyBridge", "OPENBLAS_NUM_THREADS": "1"},
    "sandybridge-threads2": {"OPENBLAS_CORETYPE": "SandyBridge", "OPENBLAS_NUM_THREADS": "2"},
    "nehalem-threads1": {"OPENBLAS_CORETYPE": "Nehalem", "OPENBLAS_NUM_THREADS": "1"},
    "prescott-threads2": {"OPENBLAS_CORETYPE": "Prescott", "OPENBLAS_NUM_THREADS": "2"},
}
CI_BLAS = ("threads2", "sandybridge-threads1")


def _names() -> list[str]:
    return cl.compleib_names() + cl.misc_case_names()


def _methods(name: str) -> list[str]:
    b = load_benchmark(name)
    return ["lmi", "riccati"] if is_regular(partition(b.plant, b.nmeas, b.ncon)) else ["lmi"]


def _problems(name: str, method: str, res) -> list[str]:
    """Why a returned result is not certified or not within the benchmark tolerance."""
    b = load_benchmark(name)
    tol = 1e-2 if name in HARD else 1e-3
    if method == "riccati" and name == "ROCjl_Gsyn3":
        # 1e-2 as in test_hinf.py: sb10ad rejects feasible levels near the optimum (the LMI
        # certifies 4.4635, 9e-4 below the reference, and sb10ad rejects 3e-4 above the
        # reference in every coordinate system tried), so in rotated coordinates the
        # bisection ends up to 1.2e-3 above the reference; its level is still certified.
        tol = 1e-2
    out = []
    if not res.certified:
        out.append("result not certified")
    loop = b.plant.lft(res.controller, nu=b.ncon, ny=b.nmeas)
    if not np.max(np.linalg.eigvals(loop.A).real) < 0:
        out.append("closed loop unstable (independent LFT)")
        return out
    # The achieved norm confirmed by slycot's ab13dd or, where that disagrees, by a dense
    # frequency grid (which can only be below the norm): ab13dd misplaces Gsyn3's
    # low-frequency peak by 1e-5 (see test_hinf.py) and is 3e-3 off on a rotated AC1 loop
    # with poles up to 6e8 rad/s, where the grid agrees with our norm to 1e-6.
    rel = 2e-5 if name == "ROCjl_Gsyn3" else 1e-6
    ab = ab13dd(loop)
    if not math.isclose(ab, res.gamma, rel_tol=rel, abs_tol=1e-12):
        w = np.concatenate([[0.0], np.logspace(-8, 10, 40000)])
        grid = float(np.nanmax(sigma_max_grid(loop, w)))
        if not res.gamma * (1 - 1e-5) <= grid <= res.gamma * (1 + 1e-5):
            out.append(f"achieved norm {res.gamma:.8g} confirmed neither by ab13dd "
                       f"({ab:.8g}) nor by a dense grid ({grid:.8g})")
    if method == "lmi":
        cert = res.info["certificate"]
        slack = cert["cert_rtol"] * res.gamma_certified + cert["cert_atol"]
        level = res.info["gamma_opt"]
    else:
        slack = 2e-8 * res.gamma_certified
        level = res.gamma_certified
    if res.gamma > res.gamma_certified + slack:
        out.append(f"achieved {res.gamma:.8g} above the certified level "
                   f"{res.gamma_certified:.8g}")
    if b.gamma_ref == 0.0:
        # AC1, perfect disturbance rejection: absolute criterion on the gain scale.
        p = partition(b.plant, b.nmeas, b.ncon)
        scale = (np.linalg.norm(p.C1, 2) * np.linalg.norm(p.B1, 2)
                 / np.max(np.abs(np.linalg.eigvals(p.A))))
        if not (0.0 <= level <= tol * scale and res.gamma <= tol * scale):
            out.append(f"level {level:.3g} / achieved {res.gamma:.3g} above {tol} x {scale:.3g}")
        return out
    if not abs(level / b.gamma_ref - 1.0) <= tol:
        out.append(f"optimal level {level:.8g} not within {tol} of the reference "
                   f"{b.gamma_ref:.8g} ({level / b.gamma_ref - 1:+.2e})")
    if res.gamma < b.gamma_ref * (1 - tol):
        out.append(f"achieved {res.gamma:.8g} below the reference {b.gamma_ref:.8g}")
    if method == "lmi" and res.gamma > b.gamma_ref * res.gamma_certified / level * (1 + tol):
        out.append(f"achieved {res.gamma:.8g} above the back-off of the reference")
    if method == "riccati" and not res.info["gamma_lower"] <= res.gamma * (1 + 2e-8):
        out.append(f"lower level {res.info['gamma_lower']:.8g} above the achieved norm")
    return out


def run_case(name: str, method: str, rotation: int | None = None,
             solver_options: dict | None = None) -> dict:
    """One synthesis under one perturbation: ``{"outcome": passed|raised|failed, ...}``."""
    b = load_benchmark(name)
    plant = b.plant if rotation is None else rotate_states(b.plant, rotation)[0]
    rec = {"plant": name, "method": method, "rotation": rotation,
           "solver_options": solver_options}
    t0 = time.process_time()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            if method == "lmi":
                res = lmi_synthesis(plant, b.nmeas, b.ncon, solver_options=solver_options)
            else:
                res = riccati_synthesis(plant, b.nmeas, b.ncon)
    except HinfSynthesisError as exc:
        msg = str(exc)
        # A raise counts only with its reason: the plant dimensions and the statuses.
        named = "n=" in msg and ("status" in msg or "rejected" in msg or "sb10ad" in msg)
        return {**rec, "outcome": "raised" if named else "failed",
                "reason": msg if named else f"HinfSynthesisError without a reason: {msg}",
                "cpu_s": time.process_time() - t0}
    except Exception as exc:  # noqa: BLE001 - any other exception is a failure
        return {**rec, "outcome": "failed", "reason": f"{type(exc).__name__}: {exc}",
                "cpu_s": time.process_time() - t0}
    cpu = time.process_time() - t0
    problems = _problems(name, method, res)
    level = res.info["gamma_opt"] if method == "lmi" else res.gamma_certified
    return {**rec, "outcome": "failed" if problems else "passed", "reason": "; ".join(problems),
            "level": level, "achieved": res.gamma, "certified": res.certified,
            "attempts": len(res.info.get("level_attempts", res.info.get("history", []))),
            "variant": res.info.get("variant", "riccati"), "cpu_s": cpu}


def _judge(recs: list[dict]) -> None:
    for r in recs:
        if r["outcome"] == "raised":
            warnings.warn(f"{r['plant']} ({r['method']}, rotation {r['rotation']}, options "
                          f"{r['solver_options']}, {r.get('env', 'in process')}) raised: "
                          f"{r['reason'][:300]}", UserWarning, stacklevel=2)
    bad = [f"{r['plant']} {r['method']} rot={r['rotation']} opts={r['solver_options']} "
           f"env={r.get('env', '-')}: {r['reason']}" for r in recs if r["outcome"] == "failed"]
    assert not bad, "\n".join(bad)


def _params(perturbations, ci: dict[str, tuple], methods=("lmi", "riccati")) -> list:
    out = []
    for name in _names():
        for method in _methods(name):
            if method not in methods:
                continue
            for pert in perturbations:
                slow = pert not in ci.get(name, ())
                out.append(pytest.param(name, method, pert,
                                        marks=[pytest.mark.slow] if slow else [],
                                        id=f"{name}-{method}-{pert}"))
    return out


@pytest.mark.parametrize("name, method, rotation", _params(ROTATIONS, CI_ROTATIONS))
def test_rotated_coordinates(name: str, method: str, rotation: int) -> None:
    _judge([run_case(name, method, rotation=rotation)])


@pytest.mark.parametrize("name, method, tolerance",
                         _params(TOLERANCES, CI_TOLERANCES, methods=("lmi",)))
def test_solver_tolerances(name: str, method: str, tolerance: str) -> None:
    _judge([run_case(name, method, solver_options=TOLERANCES[tolerance])])


def _worker_cmd(names: list[str]) -> list[str]:
    return [sys.executable, str(Path(__file__).resolve()), "--worker", ",".join(names)]


def _run_env(env_name: str, names: list[str]) -> list[dict]:
    """Run every case of ``names`` in a subprocess with the BLAS settings of ``env_name``."""
    env = {**os.environ, **BLAS[env_name]}
    proc = subprocess.run(_worker_cmd(names), env=env, capture_output=True, text=True,
                          timeout=3600, check=False)
    recs = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    if proc.returncode != 0 or len(recs) < len(names):
        recs.append({"plant": ",".join(names), "method": "-", "rotation": None,
                     "solver_options": None, "outcome": "failed",
                     "reason": f"worker exit {proc.returncode}: {proc.stderr[-2000:]}"})
    return [{**r, "env": env_name} for r in recs]


def test_blas_environments_ci() -> None:
    # Two subprocesses at a time (the machine has two cores).
    with ThreadPoolExecutor(max_workers=2) as ex:
        recs = sum(ex.map(lambda e: _run_env(e, list(CI_PLANTS)), CI_BLAS), [])
    _judge(recs)


@pytest.mark.slow
@pytest.mark.parametrize("env_name", list(BLAS))
def test_blas_environments_all(env_name: str) -> None:
    _judge(_run_env(env_name, _names()))


def _summary() -> None:
    """Run the whole sweep (every perturbation of every plant) and print the counts."""
    recs = []

    def keep(new: list[dict]) -> None:
        recs.extend(new)
        for r in new:
            print(json.dumps(r, default=str), flush=True)

    for name in _names():
        for method in _methods(name):
            keep([run_case(name, method, rotation=r) for r in ROTATIONS])
            if method == "lmi":
                keep([run_case(name, method, solver_options=o) for o in TOLERANCES.values()])
    with ThreadPoolExecutor(max_workers=2) as ex:
        for env_recs in ex.map(lambda e: _run_env(e, _names()), BLAS):
            keep(env_recs)
    counts = {k: sum(r["outcome"] == k for r in recs) for k in ("passed", "raised", "failed")}
    print("# " + ", ".join(f"{k}: {v}" for k, v in counts.items()) + f" of {len(recs)} runs")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "--worker":
        for plant_name in sys.argv[2].split(","):
            for m in _methods(plant_name):
                print(json.dumps(run_case(plant_name, m), default=str), flush=True)
    elif sys.argv[1:] == ["--summary"]:
        _summary()
    else:
        sys.exit("usage: test_hinf_robustness.py --worker PLANT[,PLANT...] | --summary")
