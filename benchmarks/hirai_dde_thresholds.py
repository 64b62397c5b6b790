"""Benchmark: the stick-slip threshold search of Hirai Figs 3.5/3.6, one vectorised run
over each grid against one run per grid value.

The ○ points of Figs 3.5 and 3.6 are the smallest ``F/K`` for which the delay equation
(3.3) settles (``servorepro.nonlinear.delay_sim``). This times, in the same run and
alternating, the baseline (every pass integrates its whole ``F/K`` grid as the columns
of one vectorised :func:`simulate_friction_dde` call, which runs until its slowest column
is final) and :func:`friction_thresholds` (each grid value on its own, on Python floats,
stopping as soon as its verdict is final), and prints the CPU-time ratio and whether the
thresholds are identical (they must be: the columns do not interact).

    python benchmarks/hirai_dde_thresholds.py [--repeats 3] [--tau-end 200]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from record import record  # benchmarks/record.py (this script's folder)

from servorepro.nonlinear.delay_sim import friction_thresholds, simulate_friction_dde

# (zeta, L, eps0): Fig 3.5 (eps0 = 2) and Fig 3.6 (zeta = 0.4, with the scaling run)
CASES = {
    "Fig 3.5": [(0.4, 1.0, 2.0), (0.4, 1.5, 2.0), (0.4, 2.0, 2.0), (0.2, 1.0, 2.0)],
    "Fig 3.6": [(0.4, 1.0, 1.0), (0.4, 1.5, 1.0), (0.4, 1.0, 2.0)],
}
GRID = {"n_grid": 24, "n_pass": 2, "dt": 2e-3}


def vectorised_threshold(zeta: float, L: float, eps0: float, fk_max: float, n_grid: int,
                         n_pass: int, tau_end: float, dt: float) -> float:
    """The baseline: each pass's grid in one vectorised run."""
    lo, hi = 0.0, fk_max
    for _ in range(n_pass):
        grid = np.linspace(lo, hi, n_grid)
        res = simulate_friction_dde(zeta, L, grid, eps0, tau_end, dt)
        i = int(np.argmax(res["stuck"] & ~res["grown"]))
        lo, hi = grid[i - 1], grid[i]
    return 0.5 * (lo + hi)


def _cpu(fn):
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--tau-end", type=float, default=200.0)
    args = ap.parse_args()
    kw = {**GRID, "tau_end": args.tau_end}
    print(f"{'figure':10s} {'vectorised [s]':>15s} {'per value [s]':>14s} {'ratio':>7s} "
          "identical")
    for name, cases in CASES.items():
        base, new = [], []
        for _ in range(args.repeats):
            t, a = _cpu(lambda c=cases: [vectorised_threshold(z, L, e, 1.5 * e, **kw)
                                         for z, L, e in c])
            base.append(t)
            t, b = _cpu(lambda c=cases: friction_thresholds(c, [1.5 * e for _, _, e in c],
                                                            **kw))
            new.append(t)
        tb, tn = min(base), min(new)
        print(f"{name:10s} {tb:15.2f} {tn:14.2f} {tb / tn:7.2f} {a == b}")
        record(f"{name} stick-slip thresholds: per value (CPU), against one vectorised run",
               tn, tb)


if __name__ == "__main__":
    main()
