"""Benchmark: the two heaviest railway jobs, levels bisected from scratch vs bracketed.

``railway_weight_study`` (type-2 threshold and type-4 limit of every weight variant, by
Brent's method on ``alpha_Km``) and the ``railway_gamma_sweep`` step (types 2 and 4 on the
gamma grid, Riccati and LMI) re-solve many nearby designs. This runs, alternating in the
same process:

- ``old``: every Riccati design bisects its optimal level from scratch
  (:func:`servorepro.railway.design_hinf`, about 19 checked fixed-level solves);
- ``new``: the designs of one type and weights share a
  :class:`servorepro.railway.DesignFamily`: the level is predicted from the neighbouring
  designs, bracketed by a few checked solves around the prediction, and bisected to the
  same relative width (``rtol = 1e-4``); levels are reused across back-offs and across
  weight variants with the same generalised plant.

It prints the least CPU and wall time over ``--repeats`` runs of each, their ratio, and
the largest relative deviation new/old per numeric column. Both levels are the smallest
accepted level of a bisection closed to ``rtol = 1e-4`` (the bisection tolerance), so
they may differ by up to that; ``alpha_Km`` and the thresholds move with the level (the
controller is built at ``backoff`` times it). ``--profile`` adds a cProfile of one ``new``
run (the 20 most expensive functions). The gamma sweep's LMI designs (as-printed type 4
and the type-2 variant) are the same in both runs; ``--riccati-only`` leaves them out to
time the part this changes.

Usage::

    python benchmarks/railway_profile.py [--part weight_study|gamma_sweep|all]
        [--repeats 1] [--riccati-only] [--profile]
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

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from record import record  # noqa: E402  (benchmarks/record.py, this folder)

from servorepro.pipeline import load_config  # noqa: E402
from servorepro.targets import railway_design as targets  # noqa: E402


def _run(part: str, settings: dict, warm: bool) -> pd.DataFrame:
    if part == "weight_study":
        study = targets.compute_weight_study(settings, warm=warm)
        return study.table.assign(**{"cu scaling": study.cu_scaling})
    return targets.compute_gamma_sweep(settings, warm=warm)


def _deviations(old: pd.DataFrame, new: pd.DataFrame) -> dict[str, float]:
    """Largest ``|new/old - 1|`` per numeric column (``inf`` where the sign of a value or
    a non-numeric cell differs)."""
    out: dict[str, float] = {}
    for col in old.columns:
        a, b = old[col], new[col]
        if a.dtype.kind in "fi" and b.dtype.kind in "fi":
            x, y = a.to_numpy(float), b.to_numpy(float)
            both = np.isfinite(x) & np.isfinite(y)
            if not np.array_equal(np.isfinite(x), np.isfinite(y)):
                out[col] = math.inf
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.abs(y[both] / x[both] - 1.0)
            out[col] = float(rel.max()) if rel.size else 0.0
        elif not a.astype(str).equals(b.astype(str)):
            out[col] = math.inf
    return out


def _timed(part: str, settings: dict, warm: bool) -> tuple[float, float, pd.DataFrame]:
    c0, w0 = time.process_time(), time.perf_counter()
    out = _run(part, settings, warm)
    return time.process_time() - c0, time.perf_counter() - w0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--part", choices=("weight_study", "gamma_sweep", "all"), default="all")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--riccati-only", action="store_true",
                    help="gamma sweep without the LMI designs (unchanged by this work)")
    ap.add_argument("--profile", action="store_true")
    args = ap.parse_args()
    cfg = load_config()["railway"]
    parts = ("weight_study", "gamma_sweep") if args.part == "all" else (args.part,)
    for part in parts:
        settings = dict(cfg)
        if part == "gamma_sweep" and args.riccati_only:
            settings["methods"] = ["riccati"]
        best = {"old": (math.inf, math.inf), "new": (math.inf, math.inf)}
        tables: dict[str, pd.DataFrame] = {}
        for _ in range(args.repeats):
            for label, warm in (("old", False), ("new", True)):
                cpu, wall, tables[label] = _timed(part, settings, warm)
                best[label] = (min(best[label][0], cpu), min(best[label][1], wall))
        name = part + (" (Riccati only)" if part == "gamma_sweep" and args.riccati_only
                       else "")
        print(f"\n{name}: least of {args.repeats} run(s)")
        print(f"{'':6} {'CPU [s]':>9} {'wall [s]':>9}")
        for label in ("old", "new"):
            print(f"{label:6} {best[label][0]:9.2f} {best[label][1]:9.2f}")
        record(f"{name}: bracketed levels (CPU), against bisections from scratch",
               best["new"][0], best["old"][0])
        print(f"{'ratio':6} {best['old'][0] / best['new'][0]:9.2f} "
              f"{best['old'][1] / best['new'][1]:9.2f}   (old / new)")
        dev = _deviations(tables["old"], tables["new"])
        print("largest relative deviation new vs old per column:")
        for col, v in dev.items():
            print(f"  {col:50s} {v:.3g}")
        if args.profile:
            prof = cProfile.Profile()
            prof.enable()
            _run(part, settings, True)
            prof.disable()
            buf = io.StringIO()
            pstats.Stats(prof, stream=buf).sort_stats("cumulative").print_stats(20)
            print(buf.getvalue())


if __name__ == "__main__":
    main()
