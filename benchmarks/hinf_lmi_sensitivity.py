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
method but by the last bits of the solver's input. Usage::

    python benchmarks/hinf_lmi_sensitivity.py [--seeds 5] [--eps 1e-16]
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--eps", type=float, default=1e-16)
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    cfg = load_config()["railway"]
    veh = rw.VehicleParameters(**cfg["vehicle"])
    weights = rw.Weights.from_config(cfg["weights"])
    backoff = float(cfg["backoff"])
    designs = [(f"table2 t{t}", t, float(cfg["design_gamma"][f"type{t}"])) for t in (1, 2, 3, 4)]
    f7 = cfg["sampling"]["fig7"]
    designs.append(("fig7 1ms", int(f7["type"]), float(f7["gamma_1ms"])))
    print(f"{'design':>10} {'seed':>4} {'gamma_opt rel':>13} {'achieved rel':>12} "
          f"{'fastest pole':>12} {'abscissa':>10}")
    for label, ctype, g in designs:
        gp = rw.generalized_plant(veh, ctype, g, weights)
        ref = _summary(lmi_synthesis(gp.system, gp.nmeas, gp.ncon, backoff=backoff))
        print(f"{label:>10} {'none':>4} {0.0:13.2e} {0.0:12.2e} {ref[2]:12.5g} {ref[3]:10.3g}")
        spread = 0.0
        for seed in range(1, args.seeds + 1):
            with perturbed(args.eps, seed):
                out = _summary(lmi_synthesis(gp.system, gp.nmeas, gp.ncon, backoff=backoff))
            d_opt, d_ach = out[0] / ref[0] - 1.0, out[1] / ref[1] - 1.0
            spread = max(spread, abs(d_ach))
            print(f"{label:>10} {seed:4d} {d_opt:+13.2e} {d_ach:+12.2e} {out[2]:12.5g} "
                  f"{out[3]:10.3g}", flush=True)
        record(f"{label} (gamma {g:.4g}): largest relative change of the achieved norm under "
               f"{args.eps:g} relative perturbations of the LMI data", spread, unit="")


if __name__ == "__main__":
    main()
