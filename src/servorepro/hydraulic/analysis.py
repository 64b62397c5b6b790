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


def cube(df: pd.DataFrame, column: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(taus, C_Ls, R_fs, values)`` with ``values[i, j, k]`` the sweep's ``column`` at
    ``taus[i], C_Ls[j], R_fs[k]`` (the sweep must be the full product grid)."""
    taus, cls, rfs = (np.sort(df[k].unique()) for k in ("tau", "C_L", "R_f"))
    piv = df.pivot_table(index=["tau", "C_L"], columns="R_f", values=column)
    if piv.shape != (taus.size * cls.size, rfs.size) or piv.isna().to_numpy().any():
        raise ValueError("cube: the sweep is not a full tau x C_L x R_f product grid")
    return taus, cls, rfs, piv.to_numpy().reshape(taus.size, cls.size, rfs.size)


def monotone_violations(values: np.ndarray, axis: int, increasing: bool,
                        tol_abs: float = 0.0, tol_rel: float = 0.0,
                        positive_only: bool = False) -> np.ndarray:
    """Mask of neighbouring pairs along ``axis`` that go the wrong way by more than
    ``tol_abs + tol_rel * |value|`` (the solver's accuracy: smaller moves are not real).

    ``positive_only`` skips pairs where both values are zero (no overshoot at either).
    """
    v = np.moveaxis(np.asarray(values, dtype=float), axis, -1)
    a, b = v[..., :-1], v[..., 1:]
    step = (b - a) if increasing else (a - b)
    bad = step < -(tol_abs + tol_rel * np.maximum(np.abs(a), np.abs(b)))
    if positive_only:
        bad &= (a > 0) | (b > 0)
    return np.moveaxis(bad, -1, axis)  # pair k along ``axis`` = (k, k + 1)


def threshold_scan(delta_y: np.ndarray, rf_grid, printed: np.ndarray
                   ) -> list[tuple[float, float, int]]:
    """Cells matched by every single threshold criterion ``delta_Y <= t`` on ``rf_grid``.

    ``delta_y[c, k]`` is cell ``c`` at ``rf_grid[k]``; ``printed[c]`` the printed minimum
    ``R_f``. The count is constant for ``t`` in ``[v_m, v_{m+1})`` between consecutive
    distinct values ``v`` of ``delta_y`` (and 0); returns ``(lo, hi, matched)`` per interval.
    """
    rf = np.asarray(rf_grid, dtype=float)
    levels = np.unique(np.concatenate([[0.0], np.asarray(delta_y).ravel()]))
    out = []
    for lo, hi in zip(levels, np.append(levels[1:], np.inf), strict=True):
        ok = delta_y <= lo
        first = np.where(ok.any(axis=1), rf[np.argmax(ok, axis=1)], np.nan)
        out.append((float(lo), float(hi), int(np.sum(np.isclose(first, printed)))))
    return out


def critical_tau(C_L, R_f: float, threshold: float, lo, hi, iterations: int = 20,
                 **fast_kwargs) -> np.ndarray:
    """``tau`` in ``[lo, hi]`` at which ``delta_Y`` rises to ``threshold`` (bisection,
    vectorised over ``C_L``); ``delta_Y(lo) <= threshold < delta_Y(hi)`` must hold."""
    C_L, lo, hi = (np.asarray(a, dtype=float).ravel().copy()
                   for a in np.broadcast_arrays(C_L, lo, hi))
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        over = solve_fast(mid, C_L, R_f, **fast_kwargs)["delta_Y"] > threshold
        lo, hi = np.where(over, lo, mid), np.where(over, mid, hi)
    return 0.5 * (lo + hi)
