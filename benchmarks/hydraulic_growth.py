"""Benchmark: the hydraulic sweep at 1x, 4x and 16x the Table 1 grid, locally and scattered.

The grid is refined in tau and R_f (``k - 1`` evenly spaced values inserted between
neighbours: ``k = 1, 2, 4`` give about 1x, 4x, 16x the cases; C_L as in the config). Each
size runs

- locally: the step function (``servorepro.targets.hydraulic.run_sweep``) in this process;
- through Snakemake with the cluster-generic profile ``workflow/profiles/local-cluster``
  (each job a separate submitted process) in a scratch copy of the workflow, with
  ``sweep_chunks`` chunks and their gather.

It prints the wall time of each (and per case), the chunk and gather job times
(Snakemake's benchmark files), and the scatter/gather overhead: Snakemake wall time
against the local one, and the sum of the chunk jobs against the local run (the work that
chunking adds). The gathered CSV is compared with the local one (values within 1e-12, the
chunks are solved apart).

    python benchmarks/hydraulic_growth.py [--chunks N] [--quick]

``--quick`` keeps the first 3 C_L values only (a quarter of the cases); the default run
takes a few minutes on 2 idle cores.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from servorepro import grids
from servorepro.pipeline import load_config
from servorepro.targets.hydraulic import run_sweep

ROOT = Path(__file__).resolve().parents[1]
PROFILE = "workflow/profiles/local-cluster"


def refine(values: list[float], k: int) -> list[float]:
    """``values`` with ``k - 1`` evenly spaced values inserted between neighbours."""
    out = [float(values[0])]
    for a, b in zip(values[:-1], values[1:], strict=True):
        out += [float(v) for v in grids.linear({"start": a, "stop": b, "num": k + 1})[1:]]
    return out


def scratch_workflow(dest: Path, settings: dict, chunks: int) -> Path:
    for name in ("Snakefile", "workflow", "config"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    path = dest / "config" / "config.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data["hydraulic"]["grid"] = settings["grid"]
    data["hydraulic"]["sweep_chunks"] = chunks
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False), encoding="utf-8")
    return dest / data["results_dir"] / "hydraulic" / "hydraulic_sweep.csv"


def job_seconds(workdir: Path, pattern: str) -> list[float]:
    return [float(pd.read_csv(p, sep="\t")["s"].iloc[0])
            for p in sorted((workdir / "logs" / "benchmark").glob(pattern))]


def run_size(settings: dict, chunks: int, tmp: Path) -> dict[str, float]:
    local = tmp / "local.csv"
    t0 = time.perf_counter()
    run_sweep(settings, {"sweep": local})
    t_local = time.perf_counter() - t0
    work = tmp / "snakemake"
    work.mkdir()
    out = scratch_workflow(work, settings, chunks)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--profile", PROFILE,
                           str(out.relative_to(work))], cwd=work, capture_output=True,
                          text=True, check=False)
    t_smk = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    a, b = pd.read_csv(local), pd.read_csv(out)
    num = a.select_dtypes("number").columns
    same = (a.shape == b.shape and np.allclose(a[num], b[num], rtol=1e-12, atol=0)
            and a.drop(columns=num).equals(b.drop(columns=num)))
    chunk_s = job_seconds(work, "hydraulic_sweep_[0-9]*.tsv")
    gather_s = job_seconds(work, "hydraulic_sweep_gather*.tsv")
    return {"cases": len(a), "local": t_local, "snakemake": t_smk, "chunks": sum(chunk_s),
            "chunk_max": max(chunk_s), "gather": sum(gather_s) if gather_s else float("nan"),
            "same": same}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chunks", type=int, default=2, help="sweep_chunks of the Snakemake run")
    ap.add_argument("--quick", action="store_true", help="first 3 C_L values only")
    args = ap.parse_args()
    base = {k: load_config()["hydraulic"][k] for k in ("treatment", "fast", "reference", "grid")}
    if args.quick:
        base["grid"] = {**base["grid"], "C_L": base["grid"]["C_L"][:3]}
    print(f"{'size':>5s} {'cases':>7s} {'local':>9s} {'ms/run':>7s} {'snakemake':>10s} "
          f"{'ms/run':>7s} {'overhead':>9s} {'chunk jobs':>11s} {'max chunk':>10s} "
          f"{'gather':>7s}  gathered = local")
    for k in (1, 2, 4):
        grid = {"tau": refine(base["grid"]["tau"], k), "C_L": base["grid"]["C_L"],
                "R_f": refine(base["grid"]["R_f"], k)}
        with tempfile.TemporaryDirectory(prefix="hydraulic-growth-") as tmp:
            r = run_size({**base, "grid": grid}, args.chunks, Path(tmp))
        per_run = {key: 1e3 * r[key] / r["cases"] for key in ("local", "snakemake")}
        print(f"{k * k:>4d}x {r['cases']:>7d} {r['local']:>8.1f}s {per_run['local']:>7.2f} "
              f"{r['snakemake']:>9.1f}s {per_run['snakemake']:>7.2f} "
              f"{r['snakemake'] - r['local']:>+8.1f}s {r['chunks']:>10.1f}s "
              f"{r['chunk_max']:>9.1f}s {r['gather']:>6.1f}s  {r['same']}", flush=True)
    print(f"({args.chunks} chunks through {PROFILE}, 2 job slots; ms/run = wall time per case "
          "of the sweep; overhead = Snakemake wall minus local wall; chunk jobs = sum of their "
          "job times)")


if __name__ == "__main__":
    main()
