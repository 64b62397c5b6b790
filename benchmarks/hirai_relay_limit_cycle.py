"""Benchmark: the exact relay limit-cycle solver against simulation of the relay loop.

For a few plants (ideal relay, hysteresis, dead time) this times, in the same run,
``servorepro.nonlinear.relay_limit_cycle`` (periodic solution x(T) = -x(0) + switching
condition) and the event-driven simulation of the loop until the cycle has settled (the
independent way to get the same frequency), and prints the time ratio and the relative
frequency difference between the two (both to about 1e-6 or better).

    python benchmarks/hirai_relay_limit_cycle.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from record import record  # benchmarks/record.py (this script's folder)

from servorepro.nonlinear import relay_limit_cycle
from servorepro.nonlinear.loops import relay_feedback_loop

SIM = {"rtol": 1e-10, "atol": 1e-12}
CASES = {
    "1/(s+1)^3, ideal relay": (([1.0], [1.0, 3.0, 3.0, 1.0]), {}),
    "1/(s(s+1)), dead time 0.5": (([1.0], [1.0, 1.0, 0.0]), {"delay": 0.5}),
    "(2s+1)/(s(s^2+2s+2)), h 0.2": (([2.0, 1.0], [1.0, 2.0, 2.0, 0.0]), {"h": 0.2, "M": 0.5}),
    "50/(s(0.1s+1)), h 10 (Hirai Fig 2.5)": (([50.0], [0.1, 1.0, 0.0]), {"h": 10.0}),
}


def simulated_frequency(plant, t_end: float = 80.0, **kw) -> float:
    loop = relay_feedback_loop(plant, **kw)
    traj = loop.simulate(np.full(loop.A.shape[0], 0.1), t_end, max_step=0.05, **SIM)
    if kw.get("delay", 0.0) > 0:
        sw = traj.event_times("delayed:1")
    else:
        sw = np.array([t for t, name, _, _ in traj.events if name == "relay+"])
    return 2 * np.pi / (sw[-1] - sw[-2])


def best(fn, repeats: int):
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(f"{'case':40s} {'exact [s]':>10s} {'simulation [s]':>15s} {'ratio':>8s} "
          f"{'rel. freq. diff':>16s}")
    ratios = []
    for name, (plant, kw) in CASES.items():
        t_exact, cyc = best(lambda p=plant, k=kw: relay_limit_cycle(p, **k), args.repeats)
        t_sim, w_sim = best(lambda p=plant, k=kw: simulated_frequency(p, **k), args.repeats)
        ratios.append(t_sim / t_exact)
        print(f"{name:40s} {t_exact:10.4f} {t_sim:15.3f} {t_sim / t_exact:8.1f} "
              f"{abs(cyc.frequency - w_sim) / w_sim:16.2e}")
    print(f"geometric-mean speed-up of the exact solver: {np.exp(np.mean(np.log(ratios))):.1f}x")
    record("exact relay limit cycle vs simulation (geometric-mean ratio)",
           float(np.exp(np.mean(np.log(ratios)))), unit="x")


if __name__ == "__main__":
    main()
