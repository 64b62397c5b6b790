"""Benchmark: time (and profile) each hydraulic job, this checkout against a baseline tree.

Each job is what its Snakemake rule runs: the hydraulic steps of the tree's catalog
(``hydraulic_sweep``, ``hydraulic_trajectories`` where there is one), then every hydraulic
target built from their files (``pipeline.build_target``, outputs in a
scratch folder). With ``--baseline DIR`` (a tree with ``src/`` and ``config/``, e.g. from
``git archive <rev> | tar -x -C DIR``) the same jobs run alternately on the baseline and
on this checkout, each in a fresh subprocess, for ``--repeat`` rounds, so the two are
paired under the same machine load; it prints wall and CPU time per job, the CPU ratio, the
total CPU time, and whether every target ``.csv`` / ``.check.csv`` is byte-identical between
the two trees.
``--profile`` prints the top functions (cumulative time) of each job of this checkout.

    python benchmarks/hydraulic_profile.py [--baseline DIR] [--repeat N] [--profile]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGETS = ["hydraulic_table1", "hydraulic_table2", "hydraulic_fig7", "hydraulic_fig8",
           "hydraulic_fig9", "hydraulic_text_values"]


def worker(out: Path, profile: bool) -> None:
    """Run every job in this process (the ``servorepro`` on ``sys.path``); print JSON.

    The jobs are the tree's hydraulic steps (as its catalog declares them), then every
    target with the step outputs its catalog entry asks for."""
    import cProfile
    import io
    import pstats

    from servorepro.catalog import config_slice, load_catalog, load_steps
    from servorepro.paths import REFERENCE_DIR
    from servorepro.pipeline import build_target, load_config, output_paths, run_step

    config = load_config()["hydraulic"]
    catalog = load_catalog()
    steps = {k: v for k, v in load_steps().items() if v["doc"] == "hydraulic"}
    files = {name: out / f"{name}.csv" for name in steps}
    jobs = {name: partial(run_step, name, config_slice(config, step["config"]),
                          {"sweep": files[name]}) for name, step in steps.items()}
    for job in TARGETS:
        build = catalog[job].build
        jobs[job] = partial(build_target, job, config_slice(config, build["config"]),
                            REFERENCE_DIR / "hydraulic.yaml",
                            output_paths(job, out / "results", "hydraulic"),
                            inputs={k: files[v] for k, v in build.get("steps", {}).items()})
    times: dict[str, list[float]] = {}
    reports: dict[str, str] = {}
    for job, call in jobs.items():
        prof = cProfile.Profile() if profile else None
        w0, c0 = time.perf_counter(), time.process_time()
        if prof:
            prof.enable()
        call()
        if prof:
            prof.disable()
        times[job] = [time.perf_counter() - w0, time.process_time() - c0]
        if prof:
            buf = io.StringIO()
            pstats.Stats(prof, stream=buf).sort_stats("cumulative").print_stats(18)
            reports[job] = buf.getvalue()
    print(json.dumps({"times": times, "profiles": reports}))


def run_tree(src: Path, out: Path, profile: bool) -> dict:
    env = {**os.environ, "PYTHONPATH": str(src / "src"), "MPLBACKEND": "Agg",
           "OPENBLAS_NUM_THREADS": "1"}
    proc = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--worker", str(out)]
                          + (["--profile"] if profile else []), cwd=src, env=env,
                          capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"worker on {src} failed:\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def outputs(out: Path) -> dict[str, bytes]:
    files = sorted((out / "results").rglob("*.csv"))
    return {p.name: p.read_bytes() for p in files}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", type=Path, help="tree of the baseline (src/, config/)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(args.worker, args.profile)
        return
    trees = {"this": ROOT} | ({"baseline": args.baseline.resolve()} if args.baseline else {})
    runs: dict[str, list[dict]] = {k: [] for k in trees}
    with tempfile.TemporaryDirectory(prefix="hydraulic-profile-") as tmp:
        files: dict[str, dict[str, bytes]] = {}
        for r in range(args.repeat):
            for name in (reversed(list(trees)) if r % 2 else trees):  # alternate the order
                out = Path(tmp) / f"{name}{r}"
                out.mkdir()
                runs[name].append(run_tree(trees[name], out, args.profile and name == "this"))
                files[name] = outputs(out)
    jobs = list(dict.fromkeys(j for n in trees for j in runs[n][0]["times"]))
    print(f"{'job':24s}" + "".join(f"{n + ' wall':>15s}{n + ' cpu':>15s}" for n in trees)
          + ("   ratio (cpu)" if len(trees) == 2 else ""))
    for job in jobs:
        best = {n: [min(run["times"].get(job, [0.0, 0.0])[i] for run in runs[n])
                    for i in (0, 1)] for n in trees}
        line = f"{job:24s}" + "".join(f"{best[n][0]:13.2f} s{best[n][1]:13.2f} s" for n in trees)
        if len(trees) == 2 and best["this"][1] > 0:
            line += f"   {best['baseline'][1] / best['this'][1]:8.1f}x"
        print(line)
    total = {n: sum(min(run["times"][j][1] for run in runs[n]) for j in runs[n][0]["times"])
             for n in trees}
    print(f"{'total cpu':24s}" + "".join(f"{'':15s}{total[n]:13.2f} s" for n in trees))
    print(f"(best of {args.repeat} paired round(s); wall and CPU seconds)")
    if "baseline" in files:
        same = [k for k in files["this"] if files["this"][k] == files["baseline"].get(k)]
        diff = sorted(set(files["this"]) ^ set(same))
        print(f"byte-identical CSV/check files: {len(same)} of {len(files['this'])}"
              + (f"; differ: {diff}" if diff else ""))
    if args.profile:
        for job, text in runs["this"][-1]["profiles"].items():
            print(f"\n=== {job}\n{text}")


if __name__ == "__main__":
    main()
