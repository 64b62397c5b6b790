"""Benchmark: LMI against checked Riccati synthesis on the railway generalised plants.

For every railway design the pipeline makes by the LMI at a fixed weight gain -- types 1-4
at their Table 2 gammas, type 4 at the 1 ms gamma of Fig. 7 and at the mass-study gamma --
and, with ``--sweep``, every LMI design of the gamma sweep (Fig. 5), this times in the same
run, alternating the two methods:

- ``lmi``: :func:`servorepro.hinf.lmi_synthesis` at the configured back-off, with its
  default ``backend="cvxpy"`` (what ``design_hinf(method="lmi")`` calls) and with
  ``backend="direct"`` (conic data handed to Clarabel directly);
- ``riccati``: the checked Riccati bisection :func:`servorepro.hinf.riccati_synthesis` of
  the same plant -- for types 3/4 (``D21 = 0``, singular) of the regularised variant the
  pipeline designs beside it (fictitious disturbance ``eps * shape`` on y3).

It prints per design the CPU time (``time.process_time``, the whole process) and the
least wall-clock time over ``--repeats`` runs of each method, their ratio, the LMI optimum
against the Riccati level, the achieved norm against the design level and the two
backends against each other. ``--profile`` adds a cProfile of one LMI design per plant and
backend (the 15 most expensive functions).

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
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro import grids  # noqa: E402
from servorepro import railway as rw  # noqa: E402
from servorepro.hinf import (  # noqa: E402
    closed_loop,
    hinf_norm,
    lmi_synthesis,
    riccati_synthesis,
    sdp,
)
from servorepro.hinf import lmi as lmi_module  # noqa: E402
from servorepro.hinf.plant import partition, without_d22  # noqa: E402
from servorepro.hinf.scaling import scale_plant  # noqa: E402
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


def _floor(plant, nmeas: int, ncon: int, repeats: int) -> float:
    """Least CPU seconds of one Clarabel solve of the projection LMI (the level search's
    first solve, conic data built in numpy): the least any LMI design costs, before the
    refinement and the controller stage's larger problems."""
    scaled, _, _ = scale_plant(without_d22(plant, nmeas, ncon), nmeas, ncon)
    q, a, b, cones = lmi_module._projection_problem(partition(scaled, nmeas, ncon),
                                                     1e-8).conic_data()
    cpu, _, _ = _timed(lambda: sdp._clarabel(q, a, b, cones, {"max_threads": 1}), repeats)
    return cpu


def _designs(cfg: dict, sweep: bool) -> list[tuple[str, int, float]]:
    """(label, controller type, weight gain) of every LMI design at a fixed gamma."""
    out = [(f"table2 t{t}", t, float(cfg["design_gamma"][f"type{t}"])) for t in (1, 2, 3, 4)]
    f7 = cfg["sampling"]["fig7"]
    out.append(("fig7 1ms", int(f7["type"]), float(f7["gamma_1ms"])))
    out.append(("mass study", int(cfg["mass"]["type"]), float(cfg["mass"]["gamma"])))
    if sweep:
        gs = cfg["gamma_sweep"]
        grid = grids.geometric(gs["gamma"])
        out += [(f"sweep t{t}", int(t), float(g)) for t in gs["types"] for g in grid]
    return out


def _variant(cfg: dict, weights: rw.Weights) -> rw.Weights:
    v = cfg["weights"]["y3_variant"]
    return replace(weights, noise={**weights.noise,
                                   "y3": tuple(v["eps"] * x for x in v["shape"])})


def _profile(plant, nmeas: int, ncon: int, backoff: float, backend: str) -> str:
    prof = cProfile.Profile(time.process_time)
    prof.enable()
    lmi_synthesis(plant, nmeas, ncon, backoff=backoff, backend=backend)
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
    print(f"{'design':>14} {'gamma':>6} {'backend':>7} {'lmi cpu':>8} {'ric cpu':>8} "
          f"{'cpu x':>6} {'lmi wall':>8} {'ric wall':>8} {'wall x':>6} {'lmi opt':>12} "
          f"{'opt/ric-1':>10} {'achieved':>12} {'ach/level':>9}  lmi path")
    ratios: dict[str, list[float]] = {"cvxpy": [], "direct": []}
    floors: list[float] = []
    worst = dict.fromkeys(ratios, 0.0)
    for label, ctype, g in _designs(cfg, args.sweep):
        gp = rw.generalized_plant(veh, ctype, g, weights)
        ric_w = weights if weights.has_noise(rw.controller_type(ctype).measured) else \
            _variant(cfg, weights)
        gr = rw.generalized_plant(veh, ctype, g, ric_w)
        times: dict[str, list[tuple[float, float]]] = {"riccati": [], **{k: [] for k in ratios}}
        out: dict[str, object] = {}
        for _ in range(args.repeats):  # alternate: the methods see the same load
            c, w, out["riccati"] = _timed(
                lambda p=gr: riccati_synthesis(p.system, p.nmeas, p.ncon), 1)
            times["riccati"].append((c, w))
            for be in ratios:
                c, w, out[be] = _timed(lambda p=gp, be=be: lmi_synthesis(
                    p.system, p.nmeas, p.ncon, backoff=backoff, backend=be), 1)
                times[be].append((c, w))
        rc, rwt = (min(t[i] for t in times["riccati"]) for i in (0, 1))
        ric = out["riccati"]
        one = _floor(gp.system, gp.nmeas, gp.ncon, args.repeats)
        floors.append(one / rc)
        for be in ratios:
            lc, lw = (min(t[i] for t in times[be]) for i in (0, 1))
            res = out[be]
            ratios[be].append(lc / rc)
            worst[be] = max(worst[be], lc)
            opt = res.info["gamma_opt"]
            record(f"{label} (gamma {g:.4g}): LMI {be} (CPU), against the checked Riccati", lc, rc)
            print(f"{label:>14} {g:6.4g} {be:>7} {lc:8.3f} {rc:8.3f} {lc / rc:6.2f} {lw:8.3f} "
                  f"{rwt:8.3f} {lw / rwt:6.2f} {opt:12.9g} "
                  f"{opt / ric.gamma_certified - 1:+10.2e} {res.gamma:12.9g} "
                  f"{res.gamma / res.gamma_certified:9.6f}  {res.info['variant']}, "
                  f"{len(res.info['level_attempts'])} level solves")
        solves = {k: v for k, v in out["cvxpy"].timings.items()
                  if k not in ("check", "total", "synthesis")}
        print(f"{'':>14} one projection solve {one:.3f} s CPU = {one / rc:.2f} x Riccati; "
              f"the cvxpy design made {len(solves)} solves, {sum(solves.values()):.3f} s wall")
        dev = (out["direct"].info["gamma_opt"] / out["cvxpy"].info["gamma_opt"] - 1,
               out["direct"].gamma / out["cvxpy"].gamma - 1)
        print(f"{'':>14} direct vs cvxpy: optimum {dev[0]:+.2e}, achieved norm {dev[1]:+.2e}")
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
            for be in ratios:
                print(f"--- profile, backend {be}")
                print(_profile(gp.system, gp.nmeas, gp.ncon, backoff, be))
    print(f"# one Clarabel solve of the projection LMI alone / checked Riccati: "
          f"{min(floors):.2f} - {max(floors):.2f} (a design needs at least two solves: the "
          f"level and the controller)")
    for be, rs in ratios.items():
        gm = math.exp(sum(math.log(r) for r in rs) / len(rs))
        print(f"# backend {be}: CPU time LMI / checked Riccati: geometric mean {gm:.3g}, "
              f"max {max(rs):.3g} over {len(rs)} designs; slowest LMI design "
              f"{worst[be]:.3f} s CPU (least of {args.repeats} runs each)")


if __name__ == "__main__":
    main()
