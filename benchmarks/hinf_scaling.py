"""Benchmark: time of the two H∞ syntheses against the state dimension.

Random regular generalised plants (fixed seed; ``A`` random, shifted so that its
rightmost eigenvalue has real part -0.1; ``B``, ``C`` dense; ``D12 = [0; I]``,
``D21 = [0 I]``) of state dimension ``n`` in ``--sizes`` and the larger
COMPleib plants of ``--compleib`` are designed, in the same run, by

- ``riccati``: the checked Riccati bisection :func:`servorepro.hinf.riccati_synthesis`
  (regular plants only), and
- ``lmi``: the certified LMI synthesis :func:`servorepro.hinf.lmi_synthesis`
  (``--backend``: its default ``cvxpy`` or ``direct``).

Printed: per plant the CPU time (``time.process_time``) of each method, their ratio, the
levels found; then per method the exponent ``k`` of ``time ~ n**k`` fitted by least
squares in log-log coordinates over the random plants (the COMPleib plants are shown but
not fitted: their structure differs); each LMI time and the exponents are recorded through
``benchmarks/record.py``. The default run (n = 5, 10, 20 and COMPleib HE6,
CM1) takes about 2 minutes of CPU (HE6's LMI design alone 78 s with the well-posed
controller stage; the LMI time grows about as n^2.9 over n = 5-20, the Riccati time as
n^0.9); ``--full`` adds n = 40 (its LMI design alone took 257 s of CPU with
``--backend direct`` and the conditioned controller stage, the default then);
``--quick``: n = 5, 10 only.

Usage::

    python benchmarks/hinf_scaling.py [--quick | --full] [--sizes 5,10,20] [--compleib HE6,CM1]
        [--backend cvxpy|direct]
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

import control as ct  # noqa: E402
import numpy as np  # noqa: E402
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro.hinf import (  # noqa: E402
    HinfSynthesisError,
    is_regular,
    lmi_synthesis,
    partition,
    riccati_synthesis,
)
from servorepro.hinf import compleib as cl  # noqa: E402

SEED = 20261217


def random_plant(n: int, seed: int = SEED, nw: int = 2, nz: int = 2, nu: int = 2,
                 ny: int = 2) -> ct.StateSpace:
    """A random regular generalised plant of state dimension ``n`` (fixed seed)."""
    rng = np.random.default_rng([seed, n])
    a = rng.standard_normal((n, n)) / math.sqrt(n)
    a -= (np.linalg.eigvals(a).real.max() + 0.1) * np.eye(n)
    b = rng.standard_normal((n, nw + nu))
    c = rng.standard_normal((nz + ny, n))
    d = np.zeros((nz + ny, nw + nu))
    d[nz - nu:nz, nw:] = np.eye(nu)      # D12 = [0; I]
    d[nz:, nw - ny:nw] = np.eye(ny)      # D21 = [0 I]
    return ct.ss(a, b, c, d)


def _time(fn) -> tuple[float, object]:
    c0 = time.process_time()
    try:
        out = fn()
    except HinfSynthesisError as exc:
        out = exc
    return time.process_time() - c0, out


def _level(res) -> str:
    if isinstance(res, Exception):
        return "raised"
    return f"{res.gamma_certified:.7g}"


def _exponent(ns: list[int], ts: list[float]) -> float:
    """Slope of log t against log n (least squares); nan with fewer than two points."""
    ok = [(n, t) for n, t in zip(ns, ts, strict=True) if math.isfinite(t) and t > 0]
    if len(ok) < 2:
        return math.nan
    x, y = np.log([n for n, _ in ok]), np.log([t for _, t in ok])
    return float(np.polyfit(x, y, 1)[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="n = 5, 10 and no COMPleib")
    ap.add_argument("--full", action="store_true", help="n = 5, 10, 20, 40")
    ap.add_argument("--sizes", default="5,10,20")
    ap.add_argument("--compleib", default="HE6,CM1")
    ap.add_argument("--backend", default="cvxpy", choices=("cvxpy", "direct"),
                    help="how lmi_synthesis hands its LMIs to Clarabel")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    sizes = [5, 10] if args.quick else [5, 10, 20, 40] if args.full else [
        int(s) for s in args.sizes.split(",")]
    plants = [(f"random n={n}", n, random_plant(n), 2, 2) for n in sizes]
    if not args.quick and args.compleib:
        for name in args.compleib.split(","):
            b = cl.load_compleib(name)
            plants.append((f"COMPleib {name}", b.plant.nstates, b.plant, b.nmeas, b.ncon))
    print(f"{'plant':>16} {'n':>3} {'riccati cpu [s]':>15} {'lmi cpu [s]':>11} "
          f"{'lmi/ric':>7} {'riccati level':>13} {'lmi level':>11}")
    fit: dict[str, tuple[list[int], list[float]]] = {"riccati": ([], []), "lmi": ([], [])}
    for label, n, plant, nmeas, ncon in plants:
        regular = is_regular(partition(plant, nmeas, ncon))
        t_r, ric = _time(lambda p=plant, a=nmeas, b=ncon: riccati_synthesis(p, a, b)) \
            if regular else (math.nan, None)
        t_l, lmi = _time(lambda p=plant, a=nmeas, b=ncon: lmi_synthesis(
            p, a, b, backend=args.backend))
        if label.startswith("random"):
            for key, t in (("riccati", t_r), ("lmi", t_l)):
                fit[key][0].append(n)
                fit[key][1].append(t)
        lmi_level = "raised" if isinstance(lmi, Exception) else f"{lmi.info['gamma_opt']:.7g}"
        record(f"{label}: LMI ({args.backend}) design (CPU), against the checked Riccati "
               "bisection", t_l, t_r if math.isfinite(t_r) else None)
        print(f"{label:>16} {n:3d} {t_r:15.3f} {t_l:11.3f} {t_l / t_r:7.2f} "
              f"{_level(ric) if ric is not None else 'singular':>13} {lmi_level:>11}",
              flush=True)
    for key, (ns, ts) in fit.items():
        name = key if key == "riccati" else f"lmi ({args.backend})"
        record(f"{name}: fitted exponent of CPU time against n", _exponent(ns, ts), unit="")
        print(f"# {name}: time ~ n^{_exponent(ns, ts):.2f} (log-log least squares over "
              f"n = {', '.join(map(str, ns))}; CPU seconds)")


if __name__ == "__main__":
    main()
