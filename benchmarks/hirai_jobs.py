"""Benchmark: the heaviest hirai jobs, the simulation library and hirai target modules of
a baseline commit against the working tree, in the same run.

The ``old`` tree is a copy of this checkout's ``src/``, ``config/`` and ``workflow/`` with
``src/servorepro/nonlinear/`` and ``src/servorepro/targets/hirai*.py`` taken from
``--baseline`` (default ``bc8580e``, before the speed-ups this benchmark measures);
everything else (the pipeline, the config and reference) is the same in both, so the ratio
measures the changes of that code only.
Each job runs in its own process as in a pipeline run, and the jobs of the two trees
alternate. The time measured is the job's own (``pipeline.build_target``, figures written
included), after the imports, which the pre-imported job server removes.

It prints per job the CPU and wall time of each tree, their CPU ratio, the totals, and
whether every ``.csv`` and ``.check.csv`` of the two trees is byte-identical.

Usage::

    python benchmarks/hirai_jobs.py [--baseline bc8580e] [--repeats 1] [--keep DIR]
        [--jobs hirai_fig4_20 hirai_fig5_10 ...]
"""

from __future__ import annotations

import argparse
import filecmp
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from record import record  # (benchmarks/record.py, this folder)

REPO = Path(__file__).resolve().parents[1]
CODE = ("src/servorepro/nonlinear", "src/servorepro/targets/hirai_ch1_2.py",
        "src/servorepro/targets/hirai_ch3.py", "src/servorepro/targets/hirai_ch4_5.py")
JOBS = ("hirai_fig4_20", "hirai_fig4_21", "hirai_fig5_10", "hirai_fig1_9", "hirai_fig4_7",
        "hirai_fig4_16", "hirai_fig3_16", "hirai_fig1_7", "hirai_fig4_13", "hirai_fig4_11",
        "hirai_fig4_14", "hirai_fig4_6", "hirai_fig4_15", "hirai_fig2_5", "hirai_fig2_8",
        "hirai_fig1_14", "hirai_fig4_12", "hirai_fig5_5", "hirai_fig5_8", "hirai_fig2_9")

CHILD = r"""
import json, sys, time
from pathlib import Path
import matplotlib
matplotlib.use("Agg")
from servorepro import pipeline
from servorepro.catalog import config_slice, load_catalog
from servorepro.paths import REFERENCE_DIR
job, results = sys.argv[1], Path(sys.argv[2])
config = pipeline.load_config()["hirai"]
item = load_catalog()[job]
c0, w0 = time.process_time(), time.perf_counter()
pipeline.build_target(job, config_slice(config, item.build["config"]),
                      REFERENCE_DIR / "hirai.yaml", pipeline.output_paths(job, results, "hirai"))
print(json.dumps({"cpu": time.process_time() - c0, "wall": time.perf_counter() - w0}))
"""


def old_tree(dest: Path, baseline: str) -> Path:
    """A copy of ``src/``, ``config/`` and ``workflow/`` with :data:`CODE` of ``baseline``."""
    for part in ("src", "config", "workflow"):
        shutil.copytree(REPO / part, dest / part, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.rmtree(dest / CODE[0])
    files = subprocess.run(["git", "ls-tree", "-r", "--name-only", baseline, "--", *CODE],
                           cwd=REPO, check=True, capture_output=True, text=True).stdout.split()
    for name in files:
        text = subprocess.run(["git", "show", f"{baseline}:{name}"], cwd=REPO, check=True,
                              capture_output=True).stdout
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        (dest / name).write_bytes(text)
    return dest


def run_job(tree: Path, job: str, results: Path) -> dict[str, float]:
    """CPU and wall seconds of one job built from ``tree`` in a fresh process."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    res = subprocess.run([sys.executable, "-c", CHILD, job, str(results)], env=env,
                         capture_output=True, text=True, cwd=tree)
    if res.returncode:
        raise RuntimeError(f"{job} in {tree} failed:\n{res.stderr[-3000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def compare(a: Path, b: Path, jobs: list[str]) -> list[str]:
    """The ``.csv``/``.check.csv`` files of ``jobs`` that differ between two results."""
    names = [f"{j}{ext}" for j in jobs for ext in (".csv", ".check.csv")]
    return [n for n in names if not filecmp.cmp(a / "hirai" / n, b / "hirai" / n,
                                                shallow=False)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--baseline", default="bc8580e")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--keep", type=Path, help="keep the two results folders here")
    ap.add_argument("--jobs", nargs="+", default=list(JOBS))
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="hirai-jobs-"))
    trees = {"old": old_tree(tmp / "old", args.baseline), "new": REPO}
    results = {k: (args.keep or tmp) / f"results_{k}" for k in trees}
    best: dict[tuple[str, str], tuple[float, float]] = {}
    for _ in range(args.repeats):
        for job in args.jobs:
            for label, tree in trees.items():
                t = run_job(tree, job, results[label])
                old = best.get((label, job), (math.inf, math.inf))
                best[(label, job)] = (min(old[0], t["cpu"]), min(old[1], t["wall"]))
    print(f"least of {args.repeats} run(s), seconds after the imports")
    print(f"{'job':16} {'old CPU':>8} {'new CPU':>8} {'ratio':>6} {'old wall':>9} "
          f"{'new wall':>9}")
    total = {k: [0.0, 0.0] for k in trees}
    for job in args.jobs:
        (c_old, w_old), (c_new, w_new) = best[("old", job)], best[("new", job)]
        for label, (c, w) in (("old", (c_old, w_old)), ("new", (c_new, w_new))):
            total[label][0] += c
            total[label][1] += w
        print(f"{job:16} {c_old:8.2f} {c_new:8.2f} {c_old / c_new:6.2f} {w_old:9.2f} "
              f"{w_new:9.2f}")
        record(f"{job} CPU after imports, against the baseline library", c_new, c_old)
    print(f"{'total':16} {total['old'][0]:8.2f} {total['new'][0]:8.2f} "
          f"{total['old'][0] / total['new'][0]:6.2f} {total['old'][1]:9.2f} "
          f"{total['new'][1]:9.2f}")
    record("hirai jobs, total CPU after imports, against the baseline library",
           total["new"][0], total["old"][0])
    differ = compare(results["old"], results["new"], args.jobs)
    print("outputs (.csv, .check.csv): " + ("all byte-identical" if not differ
                                             else "DIFFER: " + ", ".join(differ)))
    if not args.keep:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
