"""Benchmark: the Table 1 grid with the fast solver vs the per-case reference solver.

Both run in this process on this machine, for each treatment (``as_written``, the
report's model, and ``relief_clip``). The reference (scipy BDF, rtol 1e-10, exact lock
crossing) is timed on a random sample of the grid (``--sample``, default 60 cases;
``--sample 0`` runs the whole grid, ~10 minutes per treatment) and extrapolated per case;
the fast solver runs the whole grid. Prints the time ratio and, on the sampled cases, the
worst relative G error and worst absolute Delta Y error of the fast solver. The tolerance
the tests hold the fast solver to (and a result moved by a faster solver must stay within)
is 1e-4 on both.

    python benchmarks/hydraulic_sweep.py [--sample N] [--seed S] [--treatment T]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from record import record  # benchmarks/record.py (this script's folder)

from servorepro.hydraulic import TREATMENTS, SoftServo, solve_fast, solve_reference
from servorepro.pipeline import load_config

TOLERANCE = 1e-4  # relative G and absolute Delta Y, as in tests/test_hydraulic.py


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
    g_err = np.abs(fast["G"][idx] / np.array([o.G for o in ref]) - 1.0)
    dy_err = np.abs(fast["delta_Y"][idx] - np.array([o.delta_Y for o in ref]))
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
    print(f"worst Delta Y error: {np.max(dy_err):.2e}; within {TOLERANCE:g}: "
          f"{bool(g_err.max() <= TOLERANCE and dy_err.max() <= TOLERANCE)}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=60, help="reference cases (0 = all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--treatment", choices=TREATMENTS, action="append",
                    help="treatment(s) to run (default: both)")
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


if __name__ == "__main__":
    main()
