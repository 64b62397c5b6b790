"""Benchmark: the dense-output evaluation inside ``cycle_approach`` (Hirai Figs 4.20, 4.21).

The swing peaks of a simulated self-oscillation are found on a grid per half cycle and
refined by a bounded scalar search, thousands of evaluations of a trajectory with hundreds
of segments. This times, in the same run and on the same instants, the trajectory's own
``Trajectory.evaluate`` (which collects the segment starts at every call) against the
evaluator of :mod:`servorepro.nonlinear.backlash_sim` (starts found once), checks that both
give the same numbers bit for bit, and times one whole ``cycle_approach``.

    python benchmarks/hirai_cycle_approach.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from record import record

from servorepro.nonlinear import backlash as bl
from servorepro.nonlinear import backlash_sim as sim

KM, T1 = 50.0, 0.1
CASES = {"b = 1, h = 0, L = 0": (1.0, 0.0, 0.0), "b = 2, h = 1, L = 0.1": (2.0, 1.0, 0.1)}


def best(fn, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def scalar_calls(evaluate, t: np.ndarray) -> np.ndarray:
    """One call per instant, as the bounded scalar search makes them."""
    return np.array([evaluate(x)[0, 0] for x in t])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(f"{'case':24s} {'segments':>8s} {'evaluate [s]':>13s} {'evaluator [s]':>14s} "
          f"{'ratio':>6s} {'cycle_approach [s]':>19s}")
    for name, (b, h, L) in CASES.items():
        w0 = bl.self_oscillation_exact(b, h, KM, T1, L)
        peak = bl.self_oscillation_peak(b, h, KM, T1, L)
        t_end = 10 * 2 * np.pi / w0
        traj = sim.RelayBacklashLoop(KM, T1, b, h, L).simulate(3 * peak, 3 * peak, t_end)
        t = np.random.default_rng(0).uniform(0.0, t_end, 2000)
        t_old, z_old = best(lambda tr=traj, t=t: scalar_calls(tr.evaluate, t), args.repeats)
        fast = sim._evaluator(traj)
        t_new, z_new = best(lambda t=t, f=fast: scalar_calls(f, t), args.repeats)
        if not np.array_equal(z_old, z_new):
            raise RuntimeError(f"{name}: the evaluator differs from Trajectory.evaluate")
        t_run, _ = best(lambda b=b, h=h, L=L, p=peak, te=t_end:
                        sim.cycle_approach(KM, T1, b, h, L, 3 * p, te), args.repeats)
        print(f"{name:24s} {len(traj.segments):8d} {t_old:13.4f} {t_new:14.4f} "
              f"{t_old / t_new:6.1f} {t_run:19.3f}")
        record(f"2000 scalar evaluations, {name}", t_new, t_old)


if __name__ == "__main__":
    main()
