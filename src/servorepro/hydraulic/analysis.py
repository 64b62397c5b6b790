"""Sweeps and the derived quantities of the report (Table 2 criterion, ratios)."""

from __future__ import annotations

import itertools
import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..fileio import InputError
from ..progress import Progress
from .fast import solve_fast
from .model import SoftServo
from .solve import solve_reference

log = logging.getLogger(__name__)

OUTCOME_COLUMNS = ["G", "delta_Y", "T_G", "max_abs_P", "valid", "max_abs_Z", "n_locks",
                   "T_end", "settled"]


def sweep(tau, C_L, R_f, treatment: str = "as_written",
          fast: dict[str, Any] | None = None,
          reference: dict[str, Any] | None = None,
          chunk: tuple[int, int] = (0, 1), solver: str | None = None) -> pd.DataFrame:
    """Solve every combination of the ``tau``, ``C_L``, ``R_f`` lists.

    Parameters
    ----------
    tau, C_L, R_f : list of float
        Grid values (non-dimensional valve time constant, load coefficient, velocity
        feedback ratio).
    treatment : str
        ``"as_written"`` or ``"relief_clip"``.
    fast, reference : dict, optional
        Keyword arguments of :func:`.fast.solve_fast` / :func:`.solve.solve_reference`.
    chunk : (int, int)
        ``(index, count)``: solve only the cases ``index::count`` of the grid, so a sweep
        can be scattered over jobs and gathered by sorting on ``case``.
    solver : str, optional
        ``"fast"`` (the whole chunk at once; the default, within 1e-4 of the reference in
        G and Delta Y for both treatments, see :func:`.fast.solve_fast` and
        benchmarks/hydraulic_sweep.py) or ``"reference"`` (case by case: about 2 s CPU a
        case, about a minute for one that does not settle by t_max).

    Returns
    -------
    DataFrame
        Columns ``case`` (index in the full grid), ``treatment, solver, tau, C_L, R_f``
        and the :class:`.solve.Outcome` fields.
    """
    if solver is None:
        solver = "fast"
    if solver not in ("fast", "reference"):
        raise ValueError(f"parameter solver={solver!r} invalid; allowed: 'fast', 'reference'")
    index, count = chunk
    if not (isinstance(count, int) and count >= 1 and isinstance(index, int)
            and 0 <= index < count):
        raise ValueError(f"chunk={chunk!r}: need (index, count) with 0 <= index < count")
    grid = np.array(list(itertools.product(tau, C_L, R_f)), dtype=float).reshape(-1, 3)
    cases = np.arange(len(grid))[index::count]
    grid = grid[cases]
    progress = Progress(f"hydraulic sweep ({treatment})", max(len(grid), 1), log)
    if solver == "fast":
        out = solve_fast(grid[:, 0], grid[:, 1], grid[:, 2], treatment, **(fast or {}),
                         progress=progress)
        df = pd.DataFrame({k: out[k] for k in ("tau", "C_L", "R_f", *OUTCOME_COLUMNS)})
    else:
        rows = []
        for t, c, r in grid:
            o, _ = solve_reference(SoftServo(t, c, r, treatment), **(reference or {}))
            rows.append({"tau": t, "C_L": c, "R_f": r,
                         **{k: getattr(o, k) for k in OUTCOME_COLUMNS}})
            progress.advance()
        df = pd.DataFrame(rows)
    progress.done()
    df.insert(0, "solver", solver)
    df.insert(0, "treatment", treatment)
    df.insert(0, "case", cases)
    return df


def read_sweep(path: str | Path, grid: dict[str, list[float]]) -> pd.DataFrame:
    """The sweep CSV at ``path``, refused unless complete for ``grid``.

    Parameters
    ----------
    path : str or Path
        CSV written by the sweep step (columns of :func:`sweep`).
    grid : dict
        ``{"tau": [...], "C_L": [...], "R_f": [...]}``, the grid the config asks for.

    Returns
    -------
    DataFrame
        One row per grid case, in case order.

    Raises
    ------
    InputError
        When the file has another number of complete rows than the grid has cases (a
        truncated or partly written file: a cut-off last row reads as missing values), or
        its cases are not ``0 .. n-1``; the message names the file and both counts.
    """
    df = pd.read_csv(path)
    expected = len(grid["tau"]) * len(grid["C_L"]) * len(grid["R_f"])
    needed = ["case", "tau", "C_L", "R_f", *OUTCOME_COLUMNS]
    missing = [c for c in needed if c not in df.columns]
    if missing:
        raise InputError(f"sweep file {path}: columns {missing} missing; expected "
                         f"{expected} rows with columns {needed}")
    complete = int(df[needed].notna().all(axis=1).sum())
    if complete != expected or len(df) != expected:
        raise InputError(f"sweep file {path} is incomplete: expected {expected} rows (grid "
                         f"{len(grid['tau'])} tau x {len(grid['C_L'])} C_L x "
                         f"{len(grid['R_f'])} R_f), found {complete} complete of {len(df)}")
    if not np.array_equal(df["case"].to_numpy(), np.arange(expected)):
        raise InputError(f"sweep file {path}: cases are not 0..{expected - 1} in order "
                         f"(expected {expected} rows, found {len(df)})")
    return df


def lookup(df: pd.DataFrame, column: str, **params: float) -> float:
    """The value of ``column`` in the sweep row with the given parameters (exactly one).

    Parameters
    ----------
    df : DataFrame
        A sweep (columns of :func:`sweep`).
    column : str
        The column to read.
    **params : float
        Parameter values (``tau``, ``C_L``, ``R_f``), matched within 1e-9.

    Returns
    -------
    float
        The value (in the column's own unit, non-dimensional for the outcomes).

    Raises
    ------
    ValueError
        Unless exactly one row matches.
    """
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
    """Smallest ``R_f`` of ``rf_grid`` with ``delta_Y <= threshold`` (NaN if none).

    Parameters
    ----------
    df : DataFrame
        A sweep containing every ``(tau, C_L, r)``, ``r`` in ``rf_grid``.
    tau, C_L : float
        The cell (non-dimensional).
    rf_grid : sequence of float
        Candidate velocity feedback ratios.
    threshold : float
        Overshoot level (non-dimensional length).

    Returns
    -------
    float
        The smallest such ``R_f``, or NaN.
    """
    for r in sorted(rf_grid):
        if lookup(df, "delta_Y", tau=tau, C_L=C_L, R_f=r) <= threshold:
            return float(r)
    return float("nan")


def critical_rf(tau, C_L, threshold: float, lo, hi, iterations: int = 14,
                **fast_kwargs) -> np.ndarray:
    """``R_f`` in ``[lo, hi]`` at which ``delta_Y`` falls to ``threshold`` (bisection).

    Parameters
    ----------
    tau, C_L : array_like
        Cells (non-dimensional valve time constant and load coefficient), broadcast
        together with ``lo`` and ``hi``.
    threshold : float
        Overshoot level ``delta_Y`` (non-dimensional length).
    lo, hi : array_like
        Bracket of ``R_f`` per cell: ``delta_Y(lo) > threshold >= delta_Y(hi)`` must hold
        (a bracket from the sweep grid); cells with ``lo == hi`` return ``lo``.
    iterations : int
        Halvings of the bracket.
    **fast_kwargs
        Keyword arguments of :func:`.fast.solve_fast`.

    Returns
    -------
    ndarray
        The midpoint of the last bracket per cell (``delta_Y`` decreases with ``R_f``,
        checked on the grid in the tests).
    """
    return bisect_delta_y([rf_bisection(tau, C_L, threshold, lo, hi, iterations)],
                          **fast_kwargs)[0]


@dataclass(frozen=True)
class Bisection:
    """One vectorised bisection on a parameter of :func:`.fast.solve_fast`.

    ``lanes(mid)`` gives the ``(tau, C_L, R_f)`` arrays to solve for the trial points
    ``mid`` (shape ``(cells, m)``); ``goes_up(delta_y)`` says, from the ``delta_Y`` there,
    whether the root lies above the trial point, which depends only on whether ``delta_Y``
    exceeds ``threshold`` (so a run stops once it does).
    """

    lo: np.ndarray
    hi: np.ndarray
    iterations: int
    lanes: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]
    goes_up: Callable[[np.ndarray], np.ndarray]
    threshold: float


def rf_bisection(tau, C_L, threshold: float, lo, hi, iterations: int) -> Bisection:
    """The :class:`Bisection` of :func:`critical_rf` (``delta_Y`` falls with ``R_f``).

    Parameters
    ----------
    tau, C_L : array_like
        Cells (non-dimensional), broadcast with ``lo`` and ``hi``.
    threshold : float
        Overshoot level ``delta_Y`` (non-dimensional length).
    lo, hi : array_like
        Bracket of ``R_f`` per cell, ``lo <= hi``.
    iterations : int
        Halvings of the bracket.

    Returns
    -------
    Bisection
    """
    tau, C_L, lo, hi = (np.asarray(a, dtype=float).ravel().copy()
                        for a in np.broadcast_arrays(tau, C_L, lo, hi))
    if np.any(lo > hi):
        raise ValueError("critical_rf: need lo <= hi for every cell")
    return Bisection(lo, hi, iterations,
                     lambda mid: (np.broadcast_to(tau[:, None], mid.shape),
                                  np.broadcast_to(C_L[:, None], mid.shape), mid),
                     lambda dy: dy > threshold, threshold)


def tau_bisection(C_L, R_f: float, threshold: float, lo, hi, iterations: int) -> Bisection:
    """The :class:`Bisection` of :func:`critical_tau` (``delta_Y`` grows with ``tau``).

    Parameters
    ----------
    C_L : array_like
        Load coefficients (non-dimensional), broadcast with ``lo`` and ``hi``.
    R_f : float
        Velocity feedback ratio of every cell (non-dimensional).
    threshold : float
        Overshoot level ``delta_Y`` (non-dimensional length).
    lo, hi : array_like
        Bracket of ``tau`` per ``C_L``.
    iterations : int
        Halvings of the bracket.

    Returns
    -------
    Bisection
    """
    C_L, lo, hi = (np.asarray(a, dtype=float).ravel().copy()
                   for a in np.broadcast_arrays(C_L, lo, hi))
    return Bisection(lo, hi, iterations,
                     lambda mid: (mid, np.broadcast_to(C_L[:, None], mid.shape),
                                  np.full(mid.shape, float(R_f))),
                     lambda dy: dy <= threshold, threshold)


def bisect_delta_y(problems: list[Bisection], levels: int = 5,
                   **fast_kwargs) -> list[np.ndarray]:
    """Run several :class:`Bisection` problems together, ``levels`` halvings per solve.

    Each round solves, in one :func:`.fast.solve_fast` call for all problems and cells,
    the ``2**levels - 1`` midpoints of the bisection tree below the current bracket, then
    walks down the tree: the result is exactly that of ``iterations`` sequential halvings
    (``mid = (lo + hi) / 2``), at ``ceil(iterations / levels)`` solves instead of
    ``iterations``.

    Parameters
    ----------
    problems : list of Bisection
        The bisections (brackets, iteration counts, lanes, direction).
    levels : int
        Halvings resolved per solve (>= 1).
    **fast_kwargs
        Keyword arguments of :func:`.fast.solve_fast`.

    Returns
    -------
    list of ndarray
        Per problem, the midpoint of its final bracket per cell.
    """
    if levels < 1:
        raise ValueError(f"bisect_delta_y: levels={levels!r} invalid; allowed: >= 1")
    lo = [p.lo.copy() for p in problems]
    hi = [p.hi.copy() for p in problems]
    left = [p.iterations for p in problems]
    rounds = -(-max(left, default=0) // levels)
    progress = Progress("bisection rounds (fast solver)", max(rounds, 1), log)
    while any(n > 0 for n in left):
        trees = [_bisection_tree(lo[k], hi[k], min(levels, left[k])) if left[k] > 0 else None
                 for k in range(len(problems))]
        live = [(p, t) for p, t in zip(problems, trees, strict=True) if t is not None]
        lanes = [p.lanes(t[0]) for p, t in live]
        cat = [np.concatenate([np.ravel(a[i]) for a in lanes]) for i in range(3)]
        stop = np.concatenate([np.full(t[0].size, p.threshold) for p, t in live])
        dy = solve_fast(*cat, delta_y_stop=stop, **fast_kwargs)["delta_Y"]
        start = 0
        for k, t in enumerate(trees):
            if t is None:
                continue
            mids, depth = t
            up = problems[k].goes_up(dy[start:start + mids.size].reshape(mids.shape))
            start += mids.size
            lo[k], hi[k] = _walk_tree(mids, up, lo[k], hi[k], depth)
            left[k] -= depth
        progress.advance()
    progress.done()
    return [0.5 * (a + b) for a, b in zip(lo, hi, strict=True)]


def _bisection_tree(lo: np.ndarray, hi: np.ndarray, depth: int) -> tuple[np.ndarray, int]:
    """Midpoints of the bisection tree of ``depth`` levels below ``[lo, hi]`` per cell.

    Heap order: node ``j`` has children ``2j + 1`` (lower half) and ``2j + 2`` (upper).
    """
    n = 2 ** depth - 1
    mids = np.empty((lo.size, n))
    bounds = {0: (lo, hi)}
    for j in range(n):
        a, b = bounds.pop(j)
        mids[:, j] = m = 0.5 * (a + b)
        bounds[2 * j + 1], bounds[2 * j + 2] = (a, m), (m, b)
    return mids, depth


def _walk_tree(mids: np.ndarray, up: np.ndarray, lo: np.ndarray, hi: np.ndarray,
               depth: int) -> tuple[np.ndarray, np.ndarray]:
    """Brackets after ``depth`` halvings, taking at each node the half ``up`` selects."""
    rows = np.arange(mids.shape[0])
    node = np.zeros(mids.shape[0], dtype=int)
    lo, hi = lo.copy(), hi.copy()
    for _ in range(depth):
        m, u = mids[rows, node], up[rows, node]
        lo, hi = np.where(u, m, lo), np.where(u, hi, m)
        node = 2 * node + np.where(u, 2, 1)
    return lo, hi


def bracket_rf(df: pd.DataFrame, tau: float, C_L: float, threshold: float
               ) -> tuple[float, float]:
    """Neighbouring sweep values of ``R_f`` around ``delta_Y = threshold``.

    ``(0, 0)`` when already ``delta_Y(0) <= threshold``; ``(r_max, r_max)`` when even the
    largest ``R_f`` of the sweep overshoots more.

    Parameters
    ----------
    df : DataFrame
        A sweep (columns of :func:`sweep`).
    tau, C_L : float
        The cell (non-dimensional).
    threshold : float
        Overshoot level ``delta_Y`` (non-dimensional length).

    Returns
    -------
    lo, hi : float
        Neighbouring grid values of ``R_f`` with ``delta_Y(lo) > threshold >= delta_Y(hi)``.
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

    Parameters
    ----------
    tau : float or array_like
        Valve time constant (non-dimensional).

    Returns
    -------
    ndarray
        The bound on ``R_f`` (non-dimensional).
    """
    return np.maximum(2.0 * np.sqrt(np.asarray(tau, dtype=float)) - 1.0, 0.0)


def cube(df: pd.DataFrame, column: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The sweep's ``column`` as a cube over the product grid.

    Parameters
    ----------
    df : DataFrame
        A sweep over the full ``tau x C_L x R_f`` product grid.
    column : str
        The column to arrange.

    Returns
    -------
    taus, C_Ls, R_fs : ndarray
        Sorted grid values (non-dimensional).
    values : ndarray
        ``values[i, j, k]`` the ``column`` at ``taus[i], C_Ls[j], R_fs[k]``.

    Raises
    ------
    ValueError
        When the sweep is not the full product grid.
    """
    taus, cls, rfs = (np.sort(df[k].unique()) for k in ("tau", "C_L", "R_f"))
    piv = df.pivot_table(index=["tau", "C_L"], columns="R_f", values=column)
    if piv.shape != (taus.size * cls.size, rfs.size) or piv.isna().to_numpy().any():
        raise ValueError("cube: the sweep is not a full tau x C_L x R_f product grid")
    return taus, cls, rfs, piv.to_numpy().reshape(taus.size, cls.size, rfs.size)


def pair_ratio(c: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], axis: int,
               pair) -> np.ndarray | None:
    """Ratio ``value(at pair[1]) / value(at pair[0])`` along ``axis`` at every grid point.

    Parameters
    ----------
    c : tuple
        ``(taus, C_Ls, R_fs, values)`` as :func:`cube` returns it.
    axis : int
        0, 1, 2 for ``tau``, ``C_L``, ``R_f``: the parameter the ratio varies.
    pair : (float, float)
        The two values of that parameter (denominator first), on the grid.

    Returns
    -------
    ndarray or None
        Shape of ``values``: at each point the ratio with the point's other two
        parameters (its own value along ``axis`` does not enter); None when a value of
        ``pair`` is not on the grid.
    """
    values = c[3]
    index = []
    for v in pair:
        hit = np.flatnonzero(np.isclose(c[axis], v, rtol=0, atol=1e-9))
        if hit.size != 1:
            return None
        index.append(hit)
    num, den = (np.take(values, i, axis=axis) for i in (index[1], index[0]))
    return np.broadcast_to(num / den, values.shape)


def monotone_violations(values: np.ndarray, axis: int, increasing: bool,
                        tol_abs: float = 0.0, tol_rel: float = 0.0,
                        positive_only: bool = False) -> np.ndarray:
    """Mask of neighbouring pairs along ``axis`` that go the wrong way by more than
    ``tol_abs + tol_rel * |value|`` (the solver's accuracy: smaller moves are not real).

    Parameters
    ----------
    values : ndarray
        Values on a grid (e.g. the cube of :func:`cube`).
    axis : int
        The axis along which the values should be monotone.
    increasing : bool
        The expected direction.
    tol_abs, tol_rel : float
        Moves the wrong way up to ``tol_abs + tol_rel * |value|`` are not counted (units
        of ``values``).
    positive_only : bool
        Skip pairs where both values are zero (no overshoot at either).

    Returns
    -------
    ndarray of bool
        Shape of ``values`` with ``axis`` one shorter: pair ``k`` is ``(k, k + 1)``.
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
    distinct values ``v`` of ``delta_y`` (and 0).

    Parameters
    ----------
    delta_y : ndarray
        Overshoots (non-dimensional length), shape ``(cells, len(rf_grid))``.
    rf_grid : sequence of float
        Velocity feedback ratios of the columns.
    printed : ndarray
        Printed minimum ``R_f`` per cell.

    Returns
    -------
    list of (float, float, int)
        ``(lo, hi, matched)`` per interval ``[lo, hi)`` of the threshold.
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
    """``tau`` in ``[lo, hi]`` at which ``delta_Y`` rises to ``threshold`` (bisection).

    Parameters
    ----------
    C_L : array_like
        Load coefficients (non-dimensional), broadcast with ``lo`` and ``hi``.
    R_f : float
        Velocity feedback ratio (non-dimensional) of every cell.
    threshold : float
        Overshoot level ``delta_Y`` (non-dimensional length).
    lo, hi : array_like
        Bracket of ``tau``: ``delta_Y(lo) <= threshold < delta_Y(hi)`` must hold.
    iterations : int
        Halvings of the bracket.
    **fast_kwargs
        Keyword arguments of :func:`.fast.solve_fast`.

    Returns
    -------
    ndarray
        The midpoint of the last bracket per ``C_L``.
    """
    return bisect_delta_y([tau_bisection(C_L, R_f, threshold, lo, hi, iterations)],
                          **fast_kwargs)[0]
