"""Benchmark: the Table 1 grid with the fast solver vs the per-case reference solver.

Both run in this process on this machine, for each treatment (``as_written``, the
report's model, and ``relief_clip``). The reference (scipy BDF, rtol 1e-10, exact lock
crossing) is timed on a random sample of the grid (``--sample``, default 60 cases;
``--sample 0`` runs the whole grid, ~10 minutes per treatment) and extrapolated per case;
the fast solver runs the whole grid. Prints the time ratio and, on the sampled cases, the
worst relative G error and worst absolute Delta Y error of the fast solver. For
``relief_clip`` it also compares the fast solver with the reference on ``HARD_CASES``
(``--no-hard`` skips them; about 90 s CPU, 60 s of it the case that does not settle). The
tolerance the tests hold the fast solver to (and a result moved by a faster solver must
stay within) is 1e-4 on both.

    python benchmarks/hydraulic_sweep.py [--sample N] [--seed S] [--treatment T] [--no-hard]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from record import record  # benchmarks/record.py (this script's folder)

from servorepro.hydraulic import TREATMENTS, SoftServo, solve_fast, solve_reference
from servorepro.pipeline import load_config

TOLERANCE = 1e-4  # relative G and absolute Delta Y, as in tests/test_hydraulic.py

# (tau, C_L, R_f) where the relief_clip model is hardest for the fast solver.
HARD_CASES = [
    # the valve input saturated at a hydraulic lock
    (4.0, 2.0, 0.3),
    # the relief valve open through X = 0 (V against the spool after it)
    (3.0, 2.0, 0.0), (4.0, 2.5, 0.8), (2.0, 2.0, 1.0),
    # max|P| grazing 1 (the onset of the relief clip; C_L within 1e-3 of it)
    (3.0, 1.7901092, 0.3), (3.0, 1.7883191, 0.3), (4.0, 2.1439061, 0.3),
    (4.0, 2.1434774, 0.3), (4.0, 2.1394768, 0.2), (7.0, 3.6232047, 0.1),
    (10.0, 5.145, 0.0), (1.0, 1.4387376, 0.4), (0.4, 2.0009366, 1.4),
    # max|Z| just above 1 (the valve re-saturates)
    (1.5, 2.5, 0.1), (3.0, 0.25, 0.0),
    # a limit cycle: does not settle by t_max
    (2.0, 10.0, 0.0),
]


def errors(fast: dict, ref: list) -> tuple[np.ndarray, np.ndarray]:
    """Relative G and absolute Delta Y errors of the fast solver's lanes against ``ref``."""
    g_err = np.abs(fast["G"] / np.array([o.G for o in ref]) - 1.0)
    return g_err, np.abs(fast["delta_Y"] - np.array([o.delta_Y for o in ref]))


def bench_hard(cfg: dict, treatment: str) -> None:
    """Fast vs reference on :data:`HARD_CASES` (errors only)."""
    cases = np.array(HARD_CASES).T
    fast = solve_fast(*cases, treatment=treatment, **cfg["fast"])
    ref = [solve_reference(SoftServo(*c, treatment), **cfg["reference"])[0]
           for c in HARD_CASES]
    g_err, dy_err = errors(fast, ref)
    kg, kd = int(np.argmax(g_err)), int(np.argmax(dy_err))
    record(f"{treatment}: worst relative G error of the fast solver, hard cases",
           float(g_err[kg]), unit="")
    print(f"hard cases ({len(HARD_CASES)}): worst relative G error {g_err[kg]:.2e} at "
          f"{HARD_CASES[kg]}, worst Delta Y error {dy_err[kd]:.2e} at {HARD_CASES[kd]}; "
          f"within {TOLERANCE:g}: {bool(g_err.max() <= TOLERANCE and dy_err.max() <= TOLERANCE)}")
    same = all(bool(fast[k][i]) == bool(getattr(o, k))
               for i, o in enumerate(ref) for k in ("valid", "settled"))
    print(f"hard cases: valid and settled as the reference: {same}")


def bench(cfg: dict, grid: np.ndarray, treatment: str, idx: np.ndarray) -> None:
    n = grid.shape[1]
    t0, c0 = time.perf_counter(), time.process_time()
    fast = solve_fast(*grid, treatment=treatment, **cfg["fast"])
    t_fast, c_fast = time.perf_counter() - t0, time.process_time() - c0
    t0, c0 = time.perf_counter(), time.process_time()
    ref = [solve_reference(SoftServo(*grid[:, i], treatment), **cfg["reference"])[0]
           for i in idx]
    t_ref = (time.perf_counter() - t0) / idx.size * n
    c_ref = (time.process_time() - c0) / idx.size * n
    g_err, dy_err = errors({k: fast[k][idx] for k in ("G", "delta_Y")}, ref)
    k = int(np.argmax(g_err))
    print(f"--- {treatment}")
    print(f"fast solver, whole grid:        {t_fast:8.2f} s "
          f"(max {int(fast['n_steps'].max())} steps per run)")
    print(f"reference solver, {'whole grid' if idx.size == n else 'extrapolated'}:"
          f" {t_ref:8.2f} s ({idx.size} cases timed)")
    print(f"ratio reference/fast:           {t_ref / t_fast:8.1f} (wall), "
          f"{c_ref / c_fast:.1f} (CPU: {c_fast:.2f} s vs {c_ref:.2f} s; a loaded machine "
          "slows both by different amounts, so the CPU ratio is the steadier one)")
    record(f"{treatment}: fast solver, Table 1 grid ({n} runs)", t_fast, t_ref)
    record(f"{treatment}: fast solver, Table 1 grid ({n} runs), CPU", c_fast, c_ref)
    record(f"{treatment}: worst relative G error of the fast solver", float(g_err[k]), unit="")
    print(f"worst relative G error on {idx.size} cases: {g_err[k]:.2e} at (tau, C_L, R_f) = "
          f"{tuple(float(v) for v in grid[:, idx[k]])}; median {np.median(g_err):.1e}")
    kd = int(np.argmax(dy_err))
    print(f"worst Delta Y error: {dy_err[kd]:.2e} at "
          f"{tuple(float(v) for v in grid[:, idx[kd]])}; within {TOLERANCE:g}: "
          f"{bool(g_err.max() <= TOLERANCE and dy_err.max() <= TOLERANCE)}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=60, help="reference cases (0 = all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--treatment", choices=TREATMENTS, action="append",
                    help="treatment(s) to run (default: both)")
    ap.add_argument("--no-hard", action="store_true",
                    help="skip the relief_clip hard cases")
    args = ap.parse_args()
    cfg = load_config()["hydraulic"]
    g = cfg["grid"]
    grid = np.array(np.meshgrid(g["tau"], g["C_L"], g["R_f"], indexing="ij")).reshape(3, -1)
    n = grid.shape[1]
    rng = np.random.default_rng(args.seed)
    idx = np.arange(n) if args.sample <= 0 else rng.choice(n, min(args.sample, n),
                                                             replace=False)
    print(f"grid: {n} runs (tau x C_L x R_f = {len(g['tau'])} x {len(g['C_L'])} x "
          f"{len(g['R_f'])})")
    for treatment in args.treatment or TREATMENTS:
        bench(cfg, grid, treatment, idx)
        if treatment == "relief_clip" and not args.no_hard:
            bench_hard(cfg, treatment)


if __name__ == "__main__":
    main()
