"""Benchmark: the stick-slip threshold search of Hirai Figs 3.5/3.6, case by case against
all cases in one vectorised run per pass.

The ○ points of Figs 3.5 and 3.6 are the smallest ``F/K`` for which the delay equation
(3.3) settles (``servorepro.nonlinear.delay_sim``). This times, in the same run and
alternating, one :func:`friction_threshold` per case (the baseline) and
:func:`friction_thresholds` of all cases together (each pass integrates every case's grid
in one loop; the delays 1.0, 1.5, 2.0 share the step 2e-3), and prints the CPU-time ratio
and whether the thresholds are identical (they must be: the columns do not interact).

    python benchmarks/hirai_dde_thresholds.py [--repeats 3] [--tau-end 200]
"""

from __future__ import annotations

import argparse
import time

from servorepro.nonlinear.delay_sim import friction_threshold, friction_thresholds

# (zeta, L, eps0): Fig 3.5 (eps0 = 2) and Fig 3.6 (zeta = 0.4, with the scaling run)
CASES = {
    "Fig 3.5": [(0.4, 1.0, 2.0), (0.4, 1.5, 2.0), (0.4, 2.0, 2.0), (0.2, 1.0, 2.0)],
    "Fig 3.6": [(0.4, 1.0, 1.0), (0.4, 1.5, 1.0), (0.4, 1.0, 2.0)],
}
GRID = {"n_grid": 24, "n_pass": 2, "dt": 2e-3}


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
    print(f"{'figure':10s} {'per case [s]':>13s} {'batched [s]':>12s} {'ratio':>7s} identical")
    for name, cases in CASES.items():
        fk_max = [1.5 * e for _, _, e in cases]
        single, batch = [], []
        for _ in range(args.repeats):
            t, a = _cpu(lambda c=cases: [friction_threshold(z, L, e, fk_max=1.5 * e, **kw)
                                         for z, L, e in c])
            single.append(t)
            t, b = _cpu(lambda c=cases, f=fk_max: friction_thresholds(c, f, **kw))
            batch.append(t)
        ts, tb = min(single), min(batch)
        print(f"{name:10s} {ts:13.2f} {tb:12.2f} {ts / tb:7.2f} {a == b}")


if __name__ == "__main__":
    main()
