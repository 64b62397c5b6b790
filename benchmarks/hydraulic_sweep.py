"""Benchmark: the Table 1 grid with the fast solver vs the per-case reference solver.

Both run in this process on this machine. The reference (scipy BDF, rtol 1e-10, exact
lock crossing) is timed on a random sample of the grid (``--sample``, default 60 cases;
``--sample 0`` runs the whole grid, ~10 minutes) and extrapolated per case; the fast
solver runs the whole grid. Prints the time ratio and the worst-case relative G error of
the fast solver on the sampled cases.

    python benchmarks/hydraulic_sweep.py [--sample N] [--seed S]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from servorepro.hydraulic import SoftServo, solve_fast, solve_reference
from servorepro.pipeline import load_config


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=60, help="reference cases (0 = all)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    cfg = load_config()["hydraulic"]
    g = cfg["grid"]
    grid = np.array(np.meshgrid(g["tau"], g["C_L"], g["R_f"], indexing="ij")).reshape(3, -1)
    n = grid.shape[1]

    t0 = time.perf_counter()
    fast = solve_fast(*grid, **cfg["fast"])
    t_fast = time.perf_counter() - t0

    rng = np.random.default_rng(args.seed)
    idx = np.arange(n) if args.sample <= 0 else rng.choice(n, min(args.sample, n),
                                                             replace=False)
    t0 = time.perf_counter()
    g_ref = np.array([solve_reference(SoftServo(*grid[:, i]), **cfg["reference"])[0].G
                      for i in idx])
    t_ref = (time.perf_counter() - t0) / idx.size * n
    err = np.abs(fast["G"][idx] / g_ref - 1.0)
    k = int(np.argmax(err))
    print(f"grid: {n} runs (tau x C_L x R_f = {len(g['tau'])} x {len(g['C_L'])} x "
          f"{len(g['R_f'])})")
    print(f"fast solver, whole grid:        {t_fast:8.2f} s "
          f"(max {int(fast['n_steps'].max())} steps per run)")
    print(f"reference solver, {'whole grid' if idx.size == n else 'extrapolated'}:"
          f" {t_ref:8.2f} s ({idx.size} cases timed)")
    print(f"ratio reference/fast:           {t_ref / t_fast:8.1f}")
    print(f"worst relative G error on {idx.size} cases: {err[k]:.2e} at (tau, C_L, R_f) = "
          f"{tuple(float(v) for v in grid[:, idx[k]])}; median {np.median(err):.1e}")


if __name__ == "__main__":
    main()
