"""Diagnostic: how much the LMI controller of a railway design depends on rounding.

:func:`servorepro.hinf.lmi_synthesis` returns a near-optimal controller at
``backoff * gamma_opt``. The LMI has a whole set of solutions there, and which one the
interior-point solver returns is decided by its numerical path. This measures that
dependence: every conic problem handed to Clarabel (through cvxpy, the default backend) gets
its constraint matrix multiplied entrywise by ``1 + eps * N(0, 1)`` (``eps`` of the order of
the double rounding unit, ``--eps``), with ``--seeds`` different perturbations, and prints
per railway design (types 1-4 at their Table 2 gammas, type 4 at the 1 ms gamma) the spread
of

- the verified optimal level ``gamma_opt`` and the achieved closed-loop norm (relative to
  the unperturbed design), and
- the controller's fastest pole and spectral abscissa (its stability), which the railway
  figures that analyse the controller beyond its norm depend on.

A spread far above ``eps`` means that such a quantity is not determined by the design
method but by the last bits of the solver's input. Each design is run with every
``--controllers`` choice of :func:`~servorepro.hinf.lmi_synthesis` (``well_posed``, the
default, and ``conditioned``), and the COMPleib plants of ``--plants`` likewise. A failed
synthesis is printed as such (and counted). Usage::

    python benchmarks/hinf_lmi_sensitivity.py [--seeds 5] [--eps 1e-16]
        [--controllers well_posed,conditioned] [--plants HE1,AC7]
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import warnings  # noqa: E402
from contextlib import contextmanager  # noqa: E402

import numpy as np  # noqa: E402
from cvxpy.reductions.solvers.conic_solvers import clarabel_conif  # noqa: E402
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro import railway as rw  # noqa: E402
from servorepro.hinf import compleib as cl  # noqa: E402
from servorepro.hinf import lmi_synthesis  # noqa: E402
from servorepro.pipeline import load_config  # noqa: E402


@contextmanager
def perturbed(eps: float, seed: int):
    """Clarabel (through cvxpy) sees ``A * (1 + eps N(0, 1))``, one stream per solve."""
    solve = clarabel_conif.CLARABEL.solve_via_data
    rng = np.random.default_rng(seed)

    def solve_perturbed(self, data, *args, **kwargs):
        data = dict(data)
        a = data["A"].copy()
        a.data = a.data * (1.0 + eps * rng.standard_normal(a.data.size))
        data["A"] = a
        return solve(self, data, *args, **kwargs)

    clarabel_conif.CLARABEL.solve_via_data = solve_perturbed
    try:
        yield
    finally:
        clarabel_conif.CLARABEL.solve_via_data = solve


def _summary(res) -> tuple[float, float, float, float]:
    """(gamma_opt, achieved norm, fastest controller pole [rad/s], spectral abscissa)."""
    poles = np.linalg.eigvals(np.asarray(res.controller.A, float))
    return (res.info["gamma_opt"], res.gamma, float(np.abs(poles).max()),
            float(poles.real.max()))


def _designs(cfg: dict, plants: list[str], railway: bool):
    """(label, plant, nmeas, ncon, backoff): the railway designs, then COMPleib plants."""
    veh = rw.VehicleParameters(**cfg["vehicle"])
    weights = rw.Weights.from_config(cfg["weights"])
    backoff = float(cfg["backoff"])
    cases = [(f"table2 t{t}", t, float(cfg["design_gamma"][f"type{t}"])) for t in (1, 2, 3, 4)]
    f7 = cfg["sampling"]["fig7"]
    cases.append(("fig7 1ms", int(f7["type"]), float(f7["gamma_1ms"])))
    for label, ctype, g in cases if railway else ():
        gp = rw.generalized_plant(veh, ctype, g, weights)
        yield f"{label} (gamma {g:.4g})", gp.system, gp.nmeas, gp.ncon, backoff
    for name in plants:
        b = cl.load_compleib(name)
        yield name, b.plant, b.nmeas, b.ncon, 1.01


def _run(plant, nmeas, ncon, backoff, controller):
    try:
        return _summary(lmi_synthesis(plant, nmeas, ncon, backoff=backoff,
                                      controller=controller))
    except Exception as exc:  # noqa: BLE001  (a failure is a result here)
        return f"failed: {str(exc)[:60]}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--eps", type=float, default=1e-16)
    ap.add_argument("--controllers", default="well_posed,conditioned")
    ap.add_argument("--plants", default="HE1,AC7,NN4,EB1")
    ap.add_argument("--no-railway", action="store_true")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    cfg = load_config()["railway"]
    plants = [p for p in args.plants.split(",") if p]
    print(f"{'design':>22} {'controller':>11} {'seed':>4} {'gamma_opt rel':>13} "
          f"{'achieved rel':>12} {'fastest pole':>12} {'abscissa':>10}")
    for label, plant, nmeas, ncon, backoff in _designs(cfg, plants, not args.no_railway):
        for ctrl in args.controllers.split(","):
            ref = _run(plant, nmeas, ncon, backoff, ctrl)
            if isinstance(ref, str):
                print(f"{label:>22} {ctrl:>11} {'none':>4} {ref}")
                continue
            print(f"{label:>22} {ctrl:>11} {'none':>4} {0.0:13.2e} {0.0:12.2e} "
                  f"{ref[2]:12.5g} {ref[3]:10.3g}")
            spread, pole_ratio, flips, failures = 0.0, 1.0, 0, 0
            for seed in range(1, args.seeds + 1):
                with perturbed(args.eps, seed):
                    out = _run(plant, nmeas, ncon, backoff, ctrl)
                if isinstance(out, str):
                    failures += 1
                    print(f"{label:>22} {ctrl:>11} {seed:4d} {out}", flush=True)
                    continue
                d_opt, d_ach = out[0] / ref[0] - 1.0, out[1] / ref[1] - 1.0
                spread = max(spread, abs(d_ach))
                pole_ratio = max(pole_ratio, out[2] / ref[2], ref[2] / out[2])
                flips += int((out[3] < 0) != (ref[3] < 0))
                print(f"{label:>22} {ctrl:>11} {seed:4d} {d_opt:+13.2e} {d_ach:+12.2e} "
                      f"{out[2]:12.5g} {out[3]:10.3g}", flush=True)
            print(f"{label:>22} {ctrl:>11} summary: achieved spread {spread:.2e}, fastest-pole "
                  f"ratio {pole_ratio:.4g}, stability flips {flips}, failures {failures} "
                  f"of {args.seeds}")
            what = f"under {args.eps:g} relative perturbations of the LMI data ({ctrl})"
            record(f"{label}: largest relative change of the achieved norm {what}", spread,
                   unit="")
            record(f"{label}: largest ratio of the fastest controller pole {what}",
                   pole_ratio, unit="")
            record(f"{label}: controller stability flips {what}", flips, unit="")


if __name__ == "__main__":
    main()
