"""Benchmark: LMI against checked Riccati synthesis on the railway generalised plants (004).

For every railway design the pipeline makes by the LMI at a fixed weight gain -- types 1-4
at their Table 2 gammas, type 4 at the 1 ms gamma of Fig. 7 and at the mass-study gamma --
and, with ``--sweep``, every LMI design of the gamma sweep (Fig. 5), this times in the same
run, alternating the two methods:

- ``lmi``: :func:`servorepro.hinf.lmi_synthesis` at the configured back-off (what
  ``design_hinf(method="lmi")`` calls);
- ``riccati``: the checked Riccati bisection :func:`servorepro.hinf.riccati_synthesis` of
  the same plant -- for types 3/4 (``D21 = 0``, singular) of the regularised variant the
  pipeline designs beside it (fictitious disturbance ``eps * shape`` on y3).

It prints per design the CPU time (``time.process_time``, the whole process) and the
least wall-clock time over ``--repeats`` runs of each method, their ratio, the LMI optimum
against the Riccati level and the achieved norm against the design level. ``--profile``
adds a cProfile of one LMI design per plant (the 15 most expensive functions).

Usage::

    python benchmarks/railway_synthesis.py [--repeats 3] [--sweep] [--profile] [--hinfsyn]
"""

from __future__ import annotations

import os

# Small dense problems: multithreaded BLAS only adds contention on a shared machine.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import cProfile  # noqa: E402
import io  # noqa: E402
import math  # noqa: E402
import pstats  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from dataclasses import replace  # noqa: E402

import control as ct  # noqa: E402
import numpy as np  # noqa: E402

from servorepro import railway as rw  # noqa: E402
from servorepro.hinf import (  # noqa: E402
    closed_loop,
    hinf_norm,
    lmi_synthesis,
    riccati_synthesis,
)
from servorepro.pipeline import load_config  # noqa: E402


def _timed(fn, repeats: int) -> tuple[float, float, object]:
    """(least CPU seconds, least wall seconds, last result) over ``repeats`` runs."""
    cpu, wall, out = math.inf, math.inf, None
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        out = fn()
        cpu = min(cpu, time.process_time() - c0)
        wall = min(wall, time.perf_counter() - w0)
    return cpu, wall, out


def _designs(cfg: dict, sweep: bool) -> list[tuple[str, int, float]]:
    """(label, controller type, weight gain) of every LMI design at a fixed gamma."""
    out = [(f"table2 t{t}", t, float(cfg["design_gamma"][f"type{t}"])) for t in (1, 2, 3, 4)]
    f7 = cfg["sampling"]["fig7"]
    out.append(("fig7 1ms", int(f7["type"]), float(f7["gamma_1ms"])))
    out.append(("mass study", int(cfg["mass"]["type"]), float(cfg["mass"]["gamma"])))
    if sweep:
        gs = cfg["gamma_sweep"]
        grid = np.geomspace(gs["min"], gs["max"], gs["num"])
        out += [(f"sweep t{t}", int(t), float(g)) for t in gs["types"] for g in grid]
    return out


def _variant(cfg: dict, weights: rw.Weights) -> rw.Weights:
    v = cfg["weights"]["y3_variant"]
    return replace(weights, noise={**weights.noise,
                                   "y3": tuple(v["eps"] * x for x in v["shape"])})


def _profile(plant, nmeas: int, ncon: int, backoff: float) -> str:
    prof = cProfile.Profile(time.process_time)
    prof.enable()
    lmi_synthesis(plant, nmeas, ncon, backoff=backoff)
    prof.disable()
    buf = io.StringIO()
    pstats.Stats(prof, stream=buf).sort_stats("tottime").print_stats(15)
    return buf.getvalue()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--sweep", action="store_true", help="also every gamma-sweep design")
    ap.add_argument("--profile", action="store_true", help="cProfile one LMI design each")
    ap.add_argument("--hinfsyn", action="store_true",
                    help="also time python-control's hinfsyn (slow; its norm recomputed)")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    cfg = load_config()["railway"]
    veh = rw.VehicleParameters(**cfg["vehicle"])
    weights = rw.Weights.from_config(cfg["weights"])
    backoff = float(cfg["backoff"])
    print(f"{'design':>14} {'gamma':>8} {'lmi cpu':>8} {'ric cpu':>8} {'cpu x':>6} "
          f"{'lmi wall':>8} {'ric wall':>8} {'wall x':>6} {'lmi opt':>12} {'opt/ric-1':>10} "
          f"{'achieved':>12} {'ach/level':>9}  lmi path")
    ratios, worst = [], 0.0
    for label, ctype, g in _designs(cfg, args.sweep):
        gp = rw.generalized_plant(veh, ctype, g, weights)
        ric_w = weights if weights.has_noise(rw.controller_type(ctype).measured) else \
            _variant(cfg, weights)
        gr = rw.generalized_plant(veh, ctype, g, ric_w)
        lmi_c, lmi_w, ric_c, ric_w_t = [], [], [], []
        res = ric = None
        for _ in range(args.repeats):  # alternate: the two methods see the same load
            c, w, res = _timed(lambda p=gp: lmi_synthesis(p.system, p.nmeas, p.ncon,
                                                          backoff=backoff), 1)
            lmi_c.append(c)
            lmi_w.append(w)
            c, w, ric = _timed(lambda p=gr: riccati_synthesis(p.system, p.nmeas, p.ncon), 1)
            ric_c.append(c)
            ric_w_t.append(w)
        lc, lw, rc, rwt = min(lmi_c), min(lmi_w), min(ric_c), min(ric_w_t)
        ratios.append(lc / rc)
        worst = max(worst, lc)
        opt = res.info["gamma_opt"]
        print(f"{label:>14} {g:8.4g} {lc:8.3f} {rc:8.3f} {lc / rc:6.2f} {lw:8.3f} {rwt:8.3f} "
              f"{lw / rwt:6.2f} {opt:12.9g} {opt / ric.gamma_certified - 1:+10.2e} "
              f"{res.gamma:12.9g} {res.gamma / res.gamma_certified:9.6f}  "
              f"{res.info['variant']}, {len(res.info['level_attempts'])} level solves")
        if args.hinfsyn:
            t0 = time.process_time()
            try:
                k0, _, gam0, _ = ct.hinfsyn(gp.system, gp.nmeas, gp.ncon)
                ach = hinf_norm(closed_loop(gp.system, k0, gp.nmeas, gp.ncon))
                print(f"{'':>14} hinfsyn: cpu {time.process_time() - t0:.3f} s, claims "
                      f"{gam0:.6g}, achieved {ach:.6g}")
            except Exception as exc:  # noqa: BLE001 - reported, benchmark goes on
                print(f"{'':>14} hinfsyn: {type(exc).__name__}: {str(exc)[:80]}")
        if args.profile:
            print(_profile(gp.system, gp.nmeas, gp.ncon, backoff))
    gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
    print(f"# CPU time LMI / checked Riccati: geometric mean {gm:.3g}, max {max(ratios):.3g} "
          f"over {len(ratios)} designs; slowest LMI design {worst:.3f} s CPU "
          f"(least of {args.repeats} runs each)")


if __name__ == "__main__":
    main()
