"""Benchmark: batched frequency response in the H∞ norm, against a per-frequency loop.

:func:`servorepro.hinf.hinf_norm` evaluates ``sigma_max(G(jw))`` on its start grid and at
the level-set midpoints by one batched solve of ``(jw I - A)`` for all ``w``. This times, in
the same run and alternating, that batched evaluation and the per-frequency loop it
replaces (kept here as the baseline, patched into :mod:`servorepro.hinf.norms`), on

- the checked Riccati bisection :func:`servorepro.hinf.riccati_synthesis` (every level is
  checked by a closed-loop norm) of the railway plants (Table 2 gammas; the regularised
  y3 variant for the singular types 3/4) and a few COMPleib plants, and
- :func:`servorepro.hinf.sigma_max_grid` of each accepted closed loop on 600 frequencies,
- the LMI synthesis :func:`servorepro.hinf.lmi_synthesis` of the same plants (the railway
  types 3/4 as designed, without the regularisation), whose achieved norm is one
  :func:`~servorepro.hinf.hinf_norm` per design.

It prints the least CPU time (``time.process_time``) over ``--repeats`` runs of each, their
ratio, and whether the two give bit-identical results (levels and grids). Usage::

    python benchmarks/hinf_norm_batch.py [--repeats 5] [--no-railway]
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from contextlib import contextmanager  # noqa: E402
from dataclasses import replace  # noqa: E402

import numpy as np  # noqa: E402
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro.hinf import compleib as cl  # noqa: E402
from servorepro.hinf import lmi_synthesis, norms, riccati_synthesis, sigma_max_grid  # noqa: E402

COMPLEIB = ["AC4", "HE5", "EB2", "AC8"]


def per_frequency_sigma(a, b, c, d, omegas):
    """The baseline: ``sigma_max`` solved one frequency at a time (``nan`` where singular)."""
    n = a.shape[0]
    out = np.empty(len(omegas))
    for i, w in enumerate(omegas):
        try:
            g = d + c @ np.linalg.solve(1j * w * np.eye(n) - a, b) if n else d
            out[i] = np.linalg.norm(g, 2)
        except np.linalg.LinAlgError:
            out[i] = np.nan
    return out


@contextmanager
def per_frequency():
    """Run the norms with the per-frequency loop instead of the batched evaluation."""
    saved = norms._freqresp_sigma
    norms._freqresp_sigma = per_frequency_sigma
    try:
        yield
    finally:
        norms._freqresp_sigma = saved


def _plants(railway: bool):
    for name in COMPLEIB:
        b = cl.load_compleib(name)
        yield name, b.plant, b.plant, b.nmeas, b.ncon
    if not railway:
        return
    from servorepro import railway as rw
    from servorepro.pipeline import load_config

    cfg = load_config()["railway"]
    veh = rw.VehicleParameters(**cfg["vehicle"])
    weights = rw.Weights.from_config(cfg["weights"])
    v = cfg["weights"]["y3_variant"]
    regularised = replace(weights, noise={**weights.noise,
                                          "y3": tuple(v["eps"] * x for x in v["shape"])})
    for t in (1, 2, 3, 4):
        w = weights if weights.has_noise(rw.controller_type(t).measured) else regularised
        g = float(cfg["design_gamma"][f"type{t}"])
        gp = rw.generalized_plant(veh, t, g, w)
        yield (f"railway t{t}", gp.system, rw.generalized_plant(veh, t, g, weights).system,
               gp.nmeas, gp.ncon)


def _cpu(fn, repeats: int, old: bool):
    best, out = math.inf, None
    for _ in range(repeats):
        c0 = time.process_time()
        if old:
            with per_frequency():
                out = fn()
        else:
            out = fn()
        best = min(best, time.process_time() - c0)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-railway", action="store_true")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    w = np.logspace(-2, 4, 600)
    print(f"{'plant':>12} {'riccati loop':>12} {'batched':>8} {'x':>5} {'grid loop':>9} "
          f"{'batched':>8} {'x':>5} {'lmi loop':>8} {'batched':>8} {'x':>5}  identical")
    ratios = []
    for name, plant, lmi_plant, nmeas, ncon in _plants(not args.no_railway):
        t = {}
        for old in (True, False, True, False):  # alternate: both see the same load
            c, res = _cpu(lambda p=plant, a=nmeas, b=ncon: riccati_synthesis(p, a, b),
                          args.repeats, old)
            c_grid, grid = _cpu(lambda r=res: sigma_max_grid(r.closed_loop, w), args.repeats,
                                old)
            c_lmi, lmi = _cpu(lambda p=lmi_plant, a=nmeas, b=ncon: lmi_synthesis(p, a, b),
                              args.repeats, old)
            prev = t.get(old, (math.inf,) * 3 + (None,) * 3)
            t[old] = (min(prev[0], c), min(prev[1], c_grid), min(prev[2], c_lmi), res, grid,
                      lmi)
        same = (t[True][3].gamma_certified == t[False][3].gamma_certified
                and t[True][3].gamma == t[False][3].gamma
                and np.array_equal(t[True][4], t[False][4], equal_nan=True)
                and t[True][5].gamma == t[False][5].gamma)
        r_ric, r_grid, r_lmi = (t[True][i] / t[False][i] for i in range(3))
        ratios.append(r_ric)
        print(f"{name:>12} {t[True][0]:12.4f} {t[False][0]:8.4f} {r_ric:5.2f} "
              f"{t[True][1]:9.4f} {t[False][1]:8.4f} {r_grid:5.2f} "
              f"{t[True][2]:8.4f} {t[False][2]:8.4f} {r_lmi:5.2f}  {same}", flush=True)
        record(f"{name}: checked Riccati bisection (CPU), batched norm against the "
               "per-frequency loop", t[False][0], t[True][0])
        record(f"{name}: sigma_max_grid, 600 frequencies (CPU), batched against the loop",
               t[False][1], t[True][1])
        record(f"{name}: LMI synthesis (CPU), batched norm against the per-frequency loop",
               t[False][2], t[True][2])
    gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
    print(f"# checked Riccati bisection: per-frequency loop / batched, geometric mean "
          f"{gm:.3g} over {len(ratios)} plants (least of {args.repeats} runs each, CPU)")


if __name__ == "__main__":
    main()
