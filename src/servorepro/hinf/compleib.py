"""Loaders for the H∞ benchmark data in ``../shared/benchmarks/`` (COMPleib and three cases).

The directory can be moved with the environment variable ``SERVOREPRO_BENCHMARKS``.
"""

from __future__ import annotations

import functools
import json
import os
from dataclasses import dataclass
from pathlib import Path

import control as ct
import numpy as np

from servorepro.paths import REPO_ROOT

__all__ = ["BenchmarkPlant", "benchmark_dir", "compleib_names", "load_compleib",
           "load_misc_case", "misc_case_names", "reference_gammas"]


def benchmark_dir() -> Path:
    """The benchmark folder (``$SERVOREPRO_BENCHMARKS`` or ``<repo>/../shared/benchmarks``)."""
    env = os.environ.get("SERVOREPRO_BENCHMARKS")
    return Path(env) if env else REPO_ROOT.parent / "shared" / "benchmarks"


@dataclass(frozen=True)
class BenchmarkPlant:
    """A generalised plant with its channel sizes and reference data.

    Attributes
    ----------
    name : str
    plant : control.StateSpace
        Inputs ``[w; u]``, outputs ``[z; y]``.
    nmeas, ncon : int
    gamma_ref : float or None
        Reference optimal H∞ norm (``gamma_opt_estimate``), if known.
    meta : dict
        The reference record (method values, regularity, ...) or the JSON source fields.
    """

    name: str
    plant: ct.StateSpace
    nmeas: int
    ncon: int
    gamma_ref: float | None
    meta: dict


def _assemble(m: dict) -> tuple[ct.StateSpace, int, int]:
    blk = {k: np.atleast_2d(np.asarray(m[k], float)) for k in
           ("A", "B1", "B2", "C1", "C2", "D11", "D12", "D21")}
    nz, nw = blk["C1"].shape[0], blk["B1"].shape[1]
    ny, nu = blk["C2"].shape[0], blk["B2"].shape[1]
    d22 = np.asarray(m["D22"], float).reshape(ny, nu) if "D22" in m else np.zeros((ny, nu))
    b = np.hstack([blk["B1"].reshape(-1, nw), blk["B2"].reshape(-1, nu)])
    c = np.vstack([blk["C1"].reshape(nz, -1), blk["C2"].reshape(ny, -1)])
    d = np.block([[blk["D11"].reshape(nz, nw), blk["D12"].reshape(nz, nu)],
                  [blk["D21"].reshape(ny, nw), d22]])
    return ct.ss(blk["A"], b, c, d), ny, nu


@functools.cache
def reference_gammas() -> dict[str, dict]:
    """The per-plant records of ``compleib_reference_gammas.json``."""
    with open(benchmark_dir() / "compleib_reference_gammas.json") as fh:
        return json.load(fh)["plants"]


def compleib_names(with_reference: bool = True) -> list[str]:
    """COMPleib plant names (only those with a reference gamma by default)."""
    if with_reference:
        return list(reference_gammas())
    return sorted(p.stem for p in (benchmark_dir() / "compleib").glob("*.json"))


def load_compleib(name: str) -> BenchmarkPlant:
    """Load one COMPleib plant by name (e.g. ``"AC4"``).

    Raises
    ------
    ValueError
        If no such plant exists in the benchmark folder.
    """
    path = benchmark_dir() / "compleib" / f"{name}.json"
    if not path.is_file():
        raise ValueError(f"unknown COMPleib plant {name!r}; allowed: "
                         f"{', '.join(compleib_names(with_reference=False))}")
    with open(path) as fh:
        m = json.load(fh)
    plant, ny, nu = _assemble(m)
    ref = reference_gammas().get(name)
    return BenchmarkPlant(name, plant, ny, nu, ref["gamma_opt_estimate"] if ref else None,
                          ref or {k: m[k] for k in ("source_comment", "provenance") if k in m})


def misc_case_names() -> list[str]:
    """Names of the literature cases in ``hinf_misc_cases.json``."""
    with open(benchmark_dir() / "hinf_misc_cases.json") as fh:
        return list(json.load(fh))


def load_misc_case(name: str) -> BenchmarkPlant:
    """Load one literature case (e.g. ``"BBMX07_example"``).

    Raises
    ------
    ValueError
        If the name is not in ``hinf_misc_cases.json``.
    """
    with open(benchmark_dir() / "hinf_misc_cases.json") as fh:
        cases = json.load(fh)
    if name not in cases:
        raise ValueError(f"unknown case {name!r}; allowed: {', '.join(cases)}")
    rec = cases[name]
    plant, ny, nu = _assemble(rec["plant"])
    meta = {k: v for k, v in rec.items() if k != "plant"}
    return BenchmarkPlant(name, plant, ny, nu, rec["gamma_opt_estimate"], meta)
