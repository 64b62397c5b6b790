"""Benchmark: time per H∞ design, LMI vs checked Riccati (and python-control's hinfsyn).

For each plant (regular COMPleib plants, the literature cases and, when
``servorepro.railway`` is importable, the railway generalised plants of the four controller
types at their Table 2 gammas and type 4 at the 1 ms gamma, with the configured vehicle and
weights) this measures, in the same run,

- ``riccati``: :func:`servorepro.hinf.riccati_synthesis` (checked bisection, default rtol);
- ``central``: one checked central controller at 1.01 x the optimum (what a sweep costs);
- ``lmi``: :func:`servorepro.hinf.lmi_synthesis` (scaled, projection level + conditioned
  fixed-level solve, default back-off 1.01; certified, with its retries: ``lmi_variant`` is
  the numerical path that certified, ``lmi_solves`` the number of level minimisations);
- ``hinfsyn``: ``control.hinfsyn`` (slycot sb10ad job 3), with its achieved norm recomputed.

Each time is the minimum over ``--repeats`` runs (the machine is shared: the minimum is the
least disturbed measurement). Ratios are against the checked Riccati bisection of the same
plant in the same run. Usage::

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

import control as ct  # noqa: E402

from servorepro.hinf import closed_loop, hinf_norm, lmi_synthesis, riccati_synthesis  # noqa: E402
from servorepro.hinf import compleib as cl  # noqa: E402

DEFAULT_PLANTS = ["AC4", "HE5", "NN13", "NN14", "EB1", "EB2", "EB3", "AC8",
                  "SGC97_ex7_p907", "BBMX07_example", "ROCjl_Gsyn3"]


def _timed(fn, repeats: int):
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        try:
            out = fn()
        except Exception as exc:  # report the failure in the table, keep benchmarking
            out = exc
        best = min(best, time.perf_counter() - t0)
    return best, out


def _plants(names: list[str], railway: bool):
    for name in names:
        b = cl.load_compleib(name) if name in cl.reference_gammas() else cl.load_misc_case(name)
        yield name, b.plant, b.nmeas, b.ncon, b.gamma_ref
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
    cases = [(t, cfg["design_gamma"][f"type{t}"]) for t in (1, 2, 3, 4)]
    cases.append((cfg["sampling"]["fig7"]["type"], cfg["sampling"]["fig7"]["gamma_1ms"]))
    for ctype, gamma in cases:
        gp = rw.generalized_plant(veh, ctype, gamma, weights)
        yield f"railway_t{ctype}_g{gamma:g}", gp.system, gp.nmeas, gp.ncon, None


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
            "lmi_certified", "lmi_variant", "lmi_solves", "hinfsyn_claim",
            "hinfsyn_achieved", "t_riccati_s", "t_central_s", "t_lmi_s", "t_hinfsyn_s",
            "lmi/riccati", "central/riccati", "hinfsyn/riccati")
    print(",".join(cols))
    ratios = []
    for name, plant, nmeas, ncon, ref in _plants(args.plants.split(","), not args.no_railway):
        t_r, ric = _timed(lambda p=plant, a=nmeas, b=ncon: riccati_synthesis(p, a, b),
                          args.repeats)
        ok = not isinstance(ric, Exception)
        t_c, _ = _timed(lambda p=plant, a=nmeas, b=ncon, g=(1.01 * ric.gamma_certified
                        if ok else 1.0): riccati_synthesis(p, a, b, gamma=g), args.repeats)
        t_l, lmi = _timed(lambda p=plant, a=nmeas, b=ncon: lmi_synthesis(p, a, b),
                          args.repeats)
        t_h, hs = _timed(lambda p=plant, a=nmeas, b=ncon: ct.hinfsyn(p, a, b), args.repeats)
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
               len(lmi.info["level_attempts"]) if lmi_ok else "", h_claim, h_ach,
               t_r, t_c, t_l, t_h, t_l / t_r, t_c / t_r, t_h / t_r)
        ratios.append(t_l / t_r)
        print(",".join(_fmt(x) if isinstance(x, float) else str(x) for x in row))
    if ratios:
        gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
        print(f"# geometric-mean time ratio LMI / checked Riccati: {gm:.3g} "
              f"over {len(ratios)} plants (min of {args.repeats} runs each)")


if __name__ == "__main__":
    main()
