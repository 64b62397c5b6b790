"""Sweeps and the derived quantities of the report (Table 2 criterion, ratios)."""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import pandas as pd

from .fast import solve_fast
from .model import SoftServo
from .solve import solve_reference

OUTCOME_COLUMNS = ["G", "delta_Y", "T_G", "max_abs_P", "valid", "max_abs_Z", "n_locks",
                   "T_end", "settled"]


def sweep(tau, C_L, R_f, treatment: str = "as_written",
          fast: dict[str, Any] | None = None,
          reference: dict[str, Any] | None = None,
          chunk: tuple[int, int] = (0, 1)) -> pd.DataFrame:
    """Solve every combination of the ``tau``, ``C_L``, ``R_f`` lists.

    The fast solver does ``"as_written"``; ``"relief_clip"`` runs the reference solver
    case by case (minutes for the full grid). ``fast`` / ``reference`` are keyword
    arguments of :func:`.fast.solve_fast` / :func:`.solve.solve_reference`.
    ``chunk = (index, count)`` solves only the cases ``index::count`` of the grid, so a
    sweep can be scattered over jobs and gathered by sorting on ``case``.
    Columns: ``case`` (index in the full grid), ``treatment, solver, tau, C_L, R_f`` and
    the :class:`.solve.Outcome` fields.
    """
    index, count = chunk
    if not (isinstance(count, int) and count >= 1 and isinstance(index, int)
            and 0 <= index < count):
        raise ValueError(f"chunk={chunk!r}: need (index, count) with 0 <= index < count")
    grid = np.array(list(itertools.product(tau, C_L, R_f)), dtype=float).reshape(-1, 3)
    cases = np.arange(len(grid))[index::count]
    grid = grid[cases]
    if treatment == "as_written":
        out = solve_fast(grid[:, 0], grid[:, 1], grid[:, 2], treatment, **(fast or {}))
        df = pd.DataFrame({k: out[k] for k in ("tau", "C_L", "R_f", *OUTCOME_COLUMNS)})
        solver = "fast"
    else:
        rows = []
        for t, c, r in grid:
            o, _ = solve_reference(SoftServo(t, c, r, treatment), **(reference or {}))
            rows.append({"tau": t, "C_L": c, "R_f": r,
                         **{k: getattr(o, k) for k in OUTCOME_COLUMNS}})
        df = pd.DataFrame(rows)
        solver = "reference"
    df.insert(0, "solver", solver)
    df.insert(0, "treatment", treatment)
    df.insert(0, "case", cases)
    return df


def lookup(df: pd.DataFrame, column: str, **params: float) -> float:
    """The value of ``column`` in the sweep row with the given parameters (exactly one)."""
    mask = np.ones(len(df), dtype=bool)
    for k, v in params.items():
        mask &= np.isclose(df[k].to_numpy(), v, rtol=0, atol=1e-9)
    rows = df.loc[mask, column]
    if len(rows) != 1:
        raise ValueError(f"sweep has {len(rows)} rows for {params}; need exactly one "
                         "(is the value in config hydraulic.grid?)")
    return float(rows.iloc[0])


def min_rf_on_grid(df: pd.DataFrame, tau: float, C_L: float, rf_grid, threshold: float
                   ) -> float:
    """Smallest ``R_f`` of ``rf_grid`` with ``delta_Y <= threshold`` (NaN if none)."""
    for r in sorted(rf_grid):
        if lookup(df, "delta_Y", tau=tau, C_L=C_L, R_f=r) <= threshold:
            return float(r)
    return float("nan")


def critical_rf(tau, C_L, threshold: float, lo, hi, iterations: int = 14,
                **fast_kwargs) -> np.ndarray:
    """``R_f`` in ``[lo, hi]`` at which ``delta_Y`` falls to ``threshold`` (bisection).

    Vectorised over the cells; ``delta_Y(lo) > threshold >= delta_Y(hi)`` must hold (a
    bracket from the sweep grid) and ``delta_Y`` decreases with ``R_f`` (checked on the
    grid in the tests). Cells with ``lo == hi`` return ``lo``.
    """
    tau, C_L, lo, hi = (np.asarray(a, dtype=float).ravel().copy()
                        for a in np.broadcast_arrays(tau, C_L, lo, hi))
    if np.any(lo > hi):
        raise ValueError("critical_rf: need lo <= hi for every cell")
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        over = solve_fast(tau, C_L, mid, **fast_kwargs)["delta_Y"] > threshold
        lo, hi = np.where(over, mid, lo), np.where(over, hi, mid)
    return 0.5 * (lo + hi)


def bracket_rf(df: pd.DataFrame, tau: float, C_L: float, threshold: float
               ) -> tuple[float, float]:
    """Neighbouring sweep values of ``R_f`` around ``delta_Y = threshold``.

    ``(0, 0)`` when already ``delta_Y(0) <= threshold``; ``(r_max, r_max)`` when even the
    largest ``R_f`` of the sweep overshoots more.
    """
    rows = df[np.isclose(df["tau"], tau) & np.isclose(df["C_L"], C_L)].sort_values("R_f")
    r, d = rows["R_f"].to_numpy(), rows["delta_Y"].to_numpy()
    ok = np.flatnonzero(d <= threshold)
    if ok.size == 0:
        return float(r[-1]), float(r[-1])
    k = int(ok[0])
    return (float(r[k]), float(r[k])) if k == 0 else (float(r[k - 1]), float(r[k]))


def any_overshoot_rf(tau):
    """``R_f`` above which no overshoot at all occurs: ``2 sqrt(tau) - 1`` (clipped at 0).

    An overshoot occurs iff the spool passes null; at small amplitude the model is the
    linear ``tau s^2 + (1 + R_f) s + 1``, oscillatory (so some overshoot) iff
    ``(1 + R_f)^2 < 4 tau``.
    """
    return np.maximum(2.0 * np.sqrt(np.asarray(tau, dtype=float)) - 1.0, 0.0)
