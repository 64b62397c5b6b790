"""Benchmark: the rootshift_basin grid, one initial guess at a time vs all guesses at once.

Both run in this process on this machine, alternating (``--repeat`` pairs). The per-guess
reference is the straightforward loop: :func:`shift_roots` and
:func:`place_root_least_squares` for each guess of the ``rootshift.basin`` grid. The batched
code is :func:`servorepro.targets.rootshift.basin_table` (the iterative method for every
guess in stacked numpy operations, least squares per guess). A third pair times the least
squares alone: ``least_squares`` with its default ``jac="2-point"`` on a one-point residual
against :func:`place_root_least_squares` (the same differences, evaluated in one stacked
call). Prints wall and CPU time of each part, their ratios, and whether the results are
identical.

    python benchmarks/rootshift_basin.py [--repeat N]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
import pandas as pd
from record import record  # benchmarks/record.py (this script's folder)
from scipy.optimize import least_squares

from servorepro import grids
from servorepro.pipeline import load_config
from servorepro.rootshift import (
    AffinePolynomial,
    RootShiftError,
    elementary_symmetric,
    place_root_least_squares,
    shift_roots,
    shift_roots_batch,
)
from servorepro.targets.rootshift import basin_table


def _problem(settings: dict[str, Any]):
    ex1, spec = settings["example1"], settings["basin"]
    poly = AffinePolynomial(ex1["D"])
    P, n = poly.n_params, poly.degree
    shifted = P + ex1["shifted_root"] - 1
    unknowns = [i for i in range(P + n) if i != shifted]
    guesses = [[a1, a2, spec["alpha3_0"]] for a1 in grids.linear(spec["alpha1"])
               for a2 in grids.linear(spec["alpha2"])]
    return poly, shifted, unknowns, ex1["cases"]["a"]["increments"], guesses


def method_per_guess(settings: dict[str, Any]) -> list[tuple[bool, np.ndarray]]:
    """The iterative method, one :func:`shift_roots` run per guess (the reference)."""
    poly, shifted, unknowns, increments, guesses = _problem(settings)
    tol = settings["basin"]["residual_tol"]
    out = []
    for alpha0 in guesses:
        try:
            h = shift_roots(poly, alpha0, settings["example1"]["K0"], shifted, unknowns,
                            increments, check_divergence=False)
            ok = bool(h.max_residual() <= tol and np.all(np.isfinite(h.alpha[-1])))
            out.append((ok, np.sort(h.alpha[-1])))
        except RootShiftError:
            out.append((False, np.full(poly.degree, np.nan)))
    return out


def method_batch(settings: dict[str, Any]):
    poly, shifted, unknowns, increments, guesses = _problem(settings)
    return shift_roots_batch(poly, guesses, settings["example1"]["K0"], shifted, unknowns,
                             increments)


def basin_per_guess(settings: dict[str, Any]) -> pd.DataFrame:
    """The whole table by the straightforward loop, one guess at a time."""
    poly, shifted, _, increments, guesses = _problem(settings)
    spec = settings["basin"]
    target_alpha = spec["alpha3_0"] + float(np.sum(increments))
    rows = []
    for alpha0, (ok, method_alpha) in zip(guesses, method_per_guess(settings), strict=True):
        ls = place_root_least_squares(poly, target_alpha, shifted - poly.n_params, alpha0,
                                      settings["example1"]["K0"],
                                      residual_tol=spec["residual_tol"])
        rows.append({
            "alpha1_0": alpha0[0], "alpha2_0": alpha0[1], "alpha3_0": spec["alpha3_0"],
            "method_converged": ok,
            "method_alpha_min": method_alpha[0], "method_alpha_max": method_alpha[-1],
            "lsq_converged": ls.converged, "lsq_nfev": ls.nfev,
            "lsq_alpha_min": float(np.min(ls.alpha)), "lsq_alpha_max": float(np.max(ls.alpha)),
        })
    return pd.DataFrame(rows)


def lsq_default_jacobian(settings: dict[str, Any]) -> list[tuple[int, np.ndarray]]:
    """``least_squares`` with its own finite differences, one residual call per point."""
    poly, shifted, _, increments, guesses = _problem(settings)
    target = shifted - poly.n_params
    alpha_target = settings["basin"]["alpha3_0"] + float(np.sum(increments))
    others = [i for i in range(poly.degree) if i != target]

    def residual(z: np.ndarray) -> np.ndarray:
        alpha = np.empty(poly.degree)
        alpha[target], alpha[others] = alpha_target, z[poly.n_params:]
        return poly.D[:, 0] + poly.D[:, 1:] @ z[:poly.n_params] - elementary_symmetric(alpha)

    out = []
    for alpha0 in guesses:
        z0 = np.concatenate((settings["example1"]["K0"], np.asarray(alpha0)[others]))
        sol = least_squares(residual, z0, xtol=1e-12, ftol=1e-12, gtol=1e-12, method="trf")
        out.append((int(sol.nfev), sol.x))
    return out


def lsq_stacked(settings: dict[str, Any]) -> list[tuple[int, np.ndarray]]:
    """:func:`place_root_least_squares` for every guess (stacked finite differences)."""
    poly, shifted, _, increments, guesses = _problem(settings)
    target = shifted - poly.n_params
    alpha_target = settings["basin"]["alpha3_0"] + float(np.sum(increments))
    others = [i for i in range(poly.degree) if i != target]
    out = []
    for alpha0 in guesses:
        ls = place_root_least_squares(poly, alpha_target, target, alpha0,
                                      settings["example1"]["K0"])
        out.append((ls.nfev, np.concatenate((ls.K, ls.alpha[others]))))
    return out


def _timed(fn, *args):
    wall, cpu = time.perf_counter(), time.process_time()
    result = fn(*args)
    return result, time.perf_counter() - wall, time.process_time() - cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="alternating old/new pairs")
    args = ap.parse_args()
    settings = load_config()["rootshift"]
    times: dict[str, list[tuple[float, float]]] = {k: [] for k in
                                                   ("method old", "method new", "table old",
                                                    "table new", "lsq old", "lsq new")}
    for _ in range(args.repeat):
        old_m, *t = _timed(method_per_guess, settings)
        times["method old"].append(tuple(t))
        new_m, *t = _timed(method_batch, settings)
        times["method new"].append(tuple(t))
        old_t, *t = _timed(basin_per_guess, settings)
        times["table old"].append(tuple(t))
        new_t, *t = _timed(basin_table, settings)
        times["table new"].append(tuple(t))
        old_l, *t = _timed(lsq_default_jacobian, settings)
        times["lsq old"].append(tuple(t))
        new_l, *t = _timed(lsq_stacked, settings)
        times["lsq new"].append(tuple(t))
    n = len(old_t)
    print(f"grid: {n} initial guesses, {args.repeat} alternating pair(s); best of the pairs")
    best = {k: (min(w for w, _ in v), min(c for _, c in v)) for k, v in times.items()}
    for k, (w, c) in best.items():
        print(f"  {k:<11} wall {w:7.2f} s   cpu {c:7.2f} s")
    for part in ("method", "table"):
        (wo, co), (wn, cn) = best[f"{part} old"], best[f"{part} new"]
        print(f"ratio old/new, {part:<6}: wall {wo / wn:6.1f}   cpu {co / cn:6.1f}")
        record(f"basin {part}: vectorised (CPU), against the per-guess loop", cn, co)
    (wo, co), (wn, cn) = best["lsq old"], best["lsq new"]
    print(f"ratio old/new, lsq   : wall {wo / wn:6.1f}   cpu {co / cn:6.1f}")
    record("basin least squares: stacked differences (CPU), against jac='2-point'", cn, co)
    same_method = all(
        ok == bool(c) and np.array_equal(a, b, equal_nan=True)
        for (ok, a), c, b in zip(old_m, (new_m.max_residual <= settings["basin"]["residual_tol"])
                                 & np.all(np.isfinite(new_m.alpha), axis=1),
                                 np.sort(new_m.alpha, axis=1), strict=True))
    print(f"method classification and final roots identical: {same_method}")
    print(f"tables identical (old loop vs basin_table): {old_t.equals(new_t)}")
    same_lsq = all(a == c and np.array_equal(b, d) for (a, b), (c, d) in zip(old_l, new_l,
                                                                          strict=True))
    print(f"least squares: nfev and solutions identical to jac='2-point': {same_lsq}")


if __name__ == "__main__":
    main()
