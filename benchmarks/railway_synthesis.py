"""Benchmark: time per H-infinity synthesis on the railway generalised plants (004).

For types 1-4 at their Table 2 gamma, times python-control's ``hinfsyn`` (the baseline,
measured in the same run), the checked Riccati bisection, one fixed-level central
controller, and the LMI synthesis, and prints the achieved (recomputed) closed-loop norms
beside the times. Run: ``/work/venv/bin/python benchmarks/railway_synthesis.py [repeats]``.
"""

from __future__ import annotations

import sys
import time
import warnings
from functools import partial

import control as ct
import numpy as np

from servorepro import railway as rw
from servorepro.hinf import closed_loop, hinf_norm, lmi_synthesis, riccati_synthesis
from servorepro.pipeline import load_config


def _best_time(fn, repeats: int) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(repeats: int = 3) -> None:
    cfg = load_config()["railway"]
    veh = rw.VehicleParameters(**cfg["vehicle"])
    W = rw.Weights.from_config(cfg["weights"])
    print(f"{'type':>4} {'method':>22} {'time [s]':>9} {'ratio':>7} {'achieved norm':>14}")
    for t in (1, 2, 3, 4):
        gp = rw.generalized_plant(veh, t, cfg["design_gamma"][f"type{t}"], W)
        P, ny, nu = gp.system, gp.nmeas, gp.ncon

        t_base, (K0, _, gam0, _) = _best_time(partial(ct.hinfsyn, P, ny, nu), repeats)
        # python-control's K closes the loop as the lower LFT (u = K y), like ours.
        achieved0 = hinf_norm(closed_loop(P, K0, ny, nu))
        rows = [("hinfsyn (baseline)", t_base, achieved0, f"claims {gam0:.5g}")]
        t_bis, res = _best_time(partial(riccati_synthesis, P, ny, nu), repeats)
        rows.append(("riccati bisection", t_bis, res.gamma, ""))
        level = cfg["backoff"] * res.gamma_certified
        t_fix, res_fix = _best_time(partial(riccati_synthesis, P, ny, nu, gamma=level),
                                    repeats)
        rows.append(("riccati fixed level", t_fix, res_fix.gamma, f"level {level:.5g}"))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            t_lmi, res_lmi = _best_time(partial(lmi_synthesis, P, ny, nu,
                                                backoff=cfg["backoff"]), repeats)
        rows.append(("lmi (clarabel)", t_lmi, res_lmi.gamma,
                     f"opt {res_lmi.info['gamma_opt']:.5g}"))
        for name, tm, ach, extra in rows:
            print(f"{t:>4} {name:>22} {tm:9.3f} {tm / t_base:7.2f} {ach:14.6g}  {extra}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
