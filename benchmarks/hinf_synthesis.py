"""Benchmark: CPU time per H∞ design, LMI vs checked Riccati (and python-control's hinfsyn).

For each plant (regular COMPleib plants, the literature cases and, when
``servorepro.railway`` is importable, the railway generalised plants of the four controller
types at their Table 2 gammas and type 4 at the 1 ms gamma, with the configured vehicle and
weights) this measures, in the same run and alternating the methods,

- ``riccati``: :func:`servorepro.hinf.riccati_synthesis` (checked bisection, default rtol);
  for the railway types 3/4 (``D21 = 0``, singular) on the regularised plant the pipeline
  designs beside it (fictitious disturbance ``eps * shape`` on y3);
- ``central``: one checked central controller at 1.01 x the optimum (what a sweep costs);
- ``lmi``: :func:`servorepro.hinf.lmi_synthesis` (scaled, projection level + well-posed
  controller stage, default back-off 1.01; certified, with its retries: ``lmi_variant`` is
  the numerical path that certified, ``lmi_stage`` the controller stage that gave it);
- ``lmi_cond``: the same with ``controller="conditioned"`` (the controller stage that
  maximises the conditioning, whose controller is decided by rounding), with its achieved
  norm;
- ``hinfsyn``: ``control.hinfsyn`` (slycot sb10ad job 3), with its achieved norm recomputed.

For the default LMI design, ``lmi_solves`` counts Clarabel's solves and ``cpu_lmi_solver_s``
is the CPU time spent inside them (Clarabel's setup and interior-point iterations, without
cvxpy's canonicalisation or our checks): the part of the LMI time that no change outside
the solver removes, and ``lmi_solver/riccati`` its ratio to the Riccati bisection.

Each time is CPU time (``time.process_time``), the minimum over ``--repeats`` runs (the
machine is shared: the minimum is the least disturbed measurement). Ratios are against the
checked Riccati bisection of the same plant in the same run; every LMI time is recorded
with its Riccati baseline through ``benchmarks/record.py``. Usage::

    python benchmarks/hinf_synthesis.py [--repeats 3] [--plants AC4,EB2] [--no-railway]
"""

from __future__ import annotations

import os

# Small dense problems: multithreaded BLAS only adds contention on a shared machine (15x
# slower Riccati bisections measured at load 8 on 2 cores). Set before numpy is imported;
# export the variables yourself to measure the threaded case.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from contextlib import contextmanager  # noqa: E402
from dataclasses import replace  # noqa: E402

import control as ct  # noqa: E402
from cvxpy.reductions.solvers.conic_solvers import clarabel_conif  # noqa: E402
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro.hinf import (  # noqa: E402
    closed_loop,
    hinf_norm,
    lmi_synthesis,
    riccati_synthesis,
    sdp,
)
from servorepro.hinf import compleib as cl  # noqa: E402

DEFAULT_PLANTS = ["AC4", "HE5", "NN13", "NN14", "EB1", "EB2", "EB3", "AC8",
                  "SGC97_ex7_p907", "BBMX07_example", "ROCjl_Gsyn3"]


def _timed(fn):
    """(CPU seconds, result or the exception raised) of one call."""
    t0 = time.process_time()
    try:
        out = fn()
    except Exception as exc:  # report the failure in the table, keep benchmarking
        out = exc
    return time.process_time() - t0, out


@contextmanager
def _solver_cpu():
    """Within the block, count Clarabel's solves and their CPU seconds (through cvxpy and
    through the direct conic data): yields a dict ``{"solves": int, "cpu": float}``."""
    acc = {"solves": 0, "cpu": 0.0}
    via_cvxpy, direct = clarabel_conif.CLARABEL.solve_via_data, sdp._clarabel

    def timed(fn):
        def run(*args, **kwargs):
            t0 = time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                acc["solves"] += 1
                acc["cpu"] += time.process_time() - t0
        return run

    clarabel_conif.CLARABEL.solve_via_data = timed(via_cvxpy)
    sdp._clarabel = timed(direct)
    try:
        yield acc
    finally:
        clarabel_conif.CLARABEL.solve_via_data, sdp._clarabel = via_cvxpy, direct


def _lmi_solver_time(plant, nmeas: int, ncon: int, repeats: int) -> tuple[float, int]:
    """Least CPU time inside Clarabel over ``repeats`` default LMI designs, and its solves."""
    best, solves = math.inf, 0
    for _ in range(repeats):
        with _solver_cpu() as acc:
            try:
                lmi_synthesis(plant, nmeas, ncon)
            except Exception:  # noqa: BLE001  (the failure is reported by the main timing)
                pass
        best, solves = min(best, acc["cpu"]), acc["solves"]
    return best, solves


def _alternating(fns: dict, repeats: int) -> tuple[dict, dict]:
    """Least CPU time and last result of each function, the functions run in turn."""
    best = dict.fromkeys(fns, math.inf)
    out: dict = {}
    for _ in range(repeats):  # alternate: every method sees the same load
        for key, fn in fns.items():
            t, out[key] = _timed(fn)
            best[key] = min(best[key], t)
    return best, out


def _plants(names: list[str], railway: bool):
    for name in names:
        b = cl.load_compleib(name) if name in cl.reference_gammas() else cl.load_misc_case(name)
        yield name, b.plant, b.nmeas, b.ncon, b.gamma_ref, b.plant
    if not railway:
        return
    try:
        from servorepro import railway as rw
        from servorepro.pipeline import load_config
    except ImportError:
        print("(servorepro.railway not available: railway plants skipped)")
        return
    # The configured vehicle and weights (calibrated W_u gain), as the targets and
    # benchmarks/railway_synthesis.py use them.
    cfg = load_config()["railway"]
    veh = rw.VehicleParameters(**cfg["vehicle"])
    weights = rw.Weights.from_config(cfg["weights"])
    v = cfg["weights"]["y3_variant"]
    regularised = replace(weights, noise={**weights.noise,
                                          "y3": tuple(v["eps"] * x for x in v["shape"])})
    cases = [(t, cfg["design_gamma"][f"type{t}"]) for t in (1, 2, 3, 4)]
    cases.append((cfg["sampling"]["fig7"]["type"], cfg["sampling"]["fig7"]["gamma_1ms"]))
    for ctype, gamma in cases:
        gp = rw.generalized_plant(veh, ctype, gamma, weights)
        ric_w = weights if weights.has_noise(rw.controller_type(ctype).measured) \
            else regularised
        yield (f"railway_t{ctype}_g{gamma:g}", gp.system, gp.nmeas, gp.ncon, None,
               rw.generalized_plant(veh, ctype, gamma, ric_w).system)


def _fmt(x) -> str:
    return f"{x:.7g}" if isinstance(x, float) and math.isfinite(x) else str(x)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--plants", default=",".join(DEFAULT_PLANTS))
    ap.add_argument("--no-railway", action="store_true")
    args = ap.parse_args()
    warnings.simplefilter("ignore")

    cols = ("plant", "n", "gamma_ref", "ric_gamma", "lmi_gamma_opt", "lmi_gamma",
            "lmi_certified", "lmi_variant", "lmi_stage", "lmi_solves", "hinfsyn_claim",
            "hinfsyn_achieved", "lmi_cond_gamma", "cpu_riccati_s", "cpu_central_s", "cpu_lmi_s",
            "cpu_lmi_solver_s", "cpu_lmi_cond_s", "cpu_hinfsyn_s", "lmi/riccati",
            "lmi_solver/riccati", "lmi_cond/riccati", "central/riccati", "hinfsyn/riccati")
    print(",".join(cols))
    ratios = []
    for name, plant, nmeas, ncon, ref, ric_plant in _plants(args.plants.split(","),
                                                            not args.no_railway):
        t, out = _alternating({
            "riccati": lambda p=ric_plant, a=nmeas, b=ncon: riccati_synthesis(p, a, b),
            "lmi": lambda p=plant, a=nmeas, b=ncon: lmi_synthesis(p, a, b),
            "lmi_cond": lambda p=plant, a=nmeas, b=ncon:
                lmi_synthesis(p, a, b, controller="conditioned")}, args.repeats)
        ric, lmi, cond = out["riccati"], out["lmi"], out["lmi_cond"]
        ok = not isinstance(ric, Exception)
        g_central = 1.01 * ric.gamma_certified if ok else 1.0
        extra, hs_out = _alternating({
            "central": lambda p=ric_plant, a=nmeas, b=ncon, g=g_central:
                riccati_synthesis(p, a, b, gamma=g),
            "hinfsyn": lambda p=plant, a=nmeas, b=ncon: ct.hinfsyn(p, a, b)}, args.repeats)
        t.update(extra)
        t["lmi_solver"], n_solves = _lmi_solver_time(plant, nmeas, ncon, args.repeats)
        hs = hs_out["hinfsyn"]
        if isinstance(hs, Exception):
            h_claim = h_ach = "error"
        else:
            h_claim = float(hs[2])
            h_ach = hinf_norm(closed_loop(plant, hs[0], nmeas, ncon))
        lmi_ok = not isinstance(lmi, Exception)
        row = (name, plant.nstates, ref if ref is not None else "",
               ric.gamma if ok else "error", lmi.info["gamma_opt"] if lmi_ok else "error",
               lmi.gamma if lmi_ok else "error", lmi.certified if lmi_ok else False,
               f'"{lmi.info["variant"]}"' if lmi_ok else "error",
               lmi.info["controller"] if lmi_ok else "", n_solves, h_claim, h_ach,
               "error" if isinstance(cond, Exception) else cond.gamma,
               t["riccati"], t["central"], t["lmi"], t["lmi_solver"], t["lmi_cond"],
               t["hinfsyn"], t["lmi"] / t["riccati"], t["lmi_solver"] / t["riccati"],
               t["lmi_cond"] / t["riccati"],
               t["central"] / t["riccati"], t["hinfsyn"] / t["riccati"])
        ratios.append(t["lmi"] / t["riccati"])
        record(f"{name}: LMI design (CPU), against the checked Riccati bisection",
               t["lmi"], t["riccati"])
        record(f"{name}: Clarabel's solves within the LMI design (CPU), against the checked "
               f"Riccati bisection", t["lmi_solver"], t["riccati"])
        record(f"{name}: LMI design, controller conditioned (CPU), against the checked "
               f"Riccati bisection", t["lmi_cond"], t["riccati"])
        print(",".join(_fmt(x) if isinstance(x, float) else str(x) for x in row), flush=True)
    if ratios:
        gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
        record("geometric-mean CPU time ratio LMI / checked Riccati", gm, unit="")
        print(f"# geometric-mean CPU time ratio LMI / checked Riccati: {gm:.3g}, max "
              f"{max(ratios):.3g} over {len(ratios)} plants (least of {args.repeats} runs each)")


if __name__ == "__main__":
    main()
