"""Loaders for the H∞ benchmark data: COMPleib plants, their reference norms, three cases.

The data live in the repository, ``tests/data/compleib/`` (``plants/<name>.json``,
``compleib_reference_gammas.json``, ``hinf_misc_cases.json``; its README gives the source
and provenance). Every loader takes ``root`` to read another folder of the same layout.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass
from pathlib import Path

import control as ct
import numpy as np

from servorepro.paths import REPO_ROOT

__all__ = ["DATA_DIR", "BenchmarkPlant", "benchmark_dir", "compleib_names", "has_data",
           "load_compleib", "load_misc_case", "misc_case_names", "reference_gammas"]


DATA_DIR = REPO_ROOT / "tests" / "data" / "compleib"


def benchmark_dir(root: str | Path | None = None) -> Path:
    """The benchmark data folder.

    Parameters
    ----------
    root : str or Path, optional
        A folder of the same layout; default the repository copy ``tests/data/compleib``.

    Returns
    -------
    Path
        The folder (not checked for existence; see :func:`has_data`).
    """
    return DATA_DIR if root is None else Path(root)


def has_data(root: str | Path | None = None) -> bool:
    """Whether the benchmark folder holds the plants and both reference files.

    Parameters
    ----------
    root : str or Path, optional
        As in :func:`benchmark_dir`.

    Returns
    -------
    bool
        True when ``plants/`` and both JSON reference files exist.
    """
    d = benchmark_dir(root)
    return ((d / "plants").is_dir() and (d / "compleib_reference_gammas.json").is_file()
            and (d / "hinf_misc_cases.json").is_file())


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
def _reference_file(folder: Path) -> dict[str, dict]:
    with open(folder / "compleib_reference_gammas.json") as fh:
        return json.load(fh)["plants"]


def reference_gammas(root: str | Path | None = None) -> dict[str, dict]:
    """The per-plant records of ``compleib_reference_gammas.json``.

    Parameters
    ----------
    root : str or Path, optional
        The data folder (default the repository copy, :func:`benchmark_dir`).

    Returns
    -------
    dict of str to dict
        Plant name -> its record (``gamma_opt_estimate``, the method values, ``regular``).
    """
    return _reference_file(benchmark_dir(root))


def compleib_names(with_reference: bool = True, root: str | Path | None = None) -> list[str]:
    """COMPleib plant names.

    Parameters
    ----------
    with_reference : bool, optional
        Only the plants with a reference norm (default), else every plant of ``plants/``.
    root : str or Path, optional
        The data folder (default the repository copy).

    Returns
    -------
    list of str
        Plant names (e.g. ``"AC4"``): in the reference file's order, else sorted.
    """
    if with_reference:
        return list(reference_gammas(root))
    return sorted(p.stem for p in (benchmark_dir(root) / "plants").glob("*.json"))


def load_compleib(name: str, root: str | Path | None = None) -> BenchmarkPlant:
    """Load one COMPleib plant by name (e.g. ``"AC4"``).

    Parameters
    ----------
    name : str
        The plant's COMPleib name.
    root : str or Path, optional
        The data folder (default the repository copy).

    Returns
    -------
    BenchmarkPlant
        The plant with its reference norm (``None`` without one) and record.

    Raises
    ------
    ValueError
        If no such plant exists in the data folder.
    """
    path = benchmark_dir(root) / "plants" / f"{name}.json"
    if not path.is_file():
        raise ValueError(f"unknown COMPleib plant {name!r}; allowed: "
                         f"{', '.join(compleib_names(with_reference=False, root=root))}")
    with open(path) as fh:
        m = json.load(fh)
    plant, ny, nu = _assemble(m)
    ref = reference_gammas(root).get(name)
    return BenchmarkPlant(name, plant, ny, nu, ref["gamma_opt_estimate"] if ref else None,
                          ref or {k: m[k] for k in ("source_comment", "provenance") if k in m})


def _misc_cases(root: str | Path | None) -> dict:
    with open(benchmark_dir(root) / "hinf_misc_cases.json") as fh:
        return json.load(fh)


def misc_case_names(root: str | Path | None = None) -> list[str]:
    """Names of the literature cases in ``hinf_misc_cases.json``.

    Parameters
    ----------
    root : str or Path, optional
        The data folder (default the repository copy).

    Returns
    -------
    list of str
        The case names, in file order.
    """
    return list(_misc_cases(root))


def load_misc_case(name: str, root: str | Path | None = None) -> BenchmarkPlant:
    """Load one literature case (e.g. ``"BBMX07_example"``).

    Parameters
    ----------
    name : str
        The case's key in ``hinf_misc_cases.json``.
    root : str or Path, optional
        The data folder (default the repository copy).

    Returns
    -------
    BenchmarkPlant
        The plant, its reference norm and the case's notes and source.

    Raises
    ------
    ValueError
        If the name is not in ``hinf_misc_cases.json``.
    """
    cases = _misc_cases(root)
    if name not in cases:
        raise ValueError(f"unknown case {name!r}; allowed: {', '.join(cases)}")
    rec = cases[name]
    plant, ny, nu = _assemble(rec["plant"])
    meta = {k: v for k, v in rec.items() if k != "plant"}
    return BenchmarkPlant(name, plant, ny, nu, rec["gamma_opt_estimate"], meta)
