"""Benchmark: every railway job (steps and targets), the railway code of a baseline commit
against the working tree, in the same run.

The ``old`` tree is a copy of this checkout's ``src/``, ``config/`` and ``workflow/`` with
the railway code, catalog, config (and its schema) and reference taken from ``--baseline``
(default ``fe1bb33``, before the railway work of this benchmark); everything else (the
H-infinity solvers, the pipeline) is the same in both, so the ratio measures the railway
changes only. Each job runs in its own process as in a pipeline run: the steps first
(their outputs feed the targets), then every target; jobs of the two trees alternate. The
time measured is the job's own (``pipeline.run_step`` or ``pipeline.build_target``, figures
written included), after the imports, which a pre-imported job server removes.

It prints per job the CPU and wall time of each tree, the totals and their ratio, and
whether every ``.csv`` and ``.check.csv`` of the two trees is byte-identical (entries added
to the reference since the baseline show as differences of their check files).

Usage::

    python benchmarks/railway_jobs.py [--baseline fe1bb33] [--repeats 1] [--keep DIR]
        [--git CHECKOUT]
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
RAILWAY_CODE = ("src/servorepro/targets/railway.py", "src/servorepro/railway",
                "config/catalog.yaml", "config/config.yaml", "config/reference/railway.yaml",
                "workflow/schemas/config.schema.yaml")

CHILD = r"""
import json, os, sys, time
from pathlib import Path
import matplotlib
matplotlib.use("Agg")
from servorepro import pipeline
from servorepro.catalog import config_slice, load_catalog, load_steps
from servorepro.paths import REFERENCE_DIR
job, results, steps_dir = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
config = pipeline.load_config()["railway"]
steps = load_steps()
c0, w0 = time.process_time(), time.perf_counter()
if job in steps:
    out = steps_dir / Path(steps[job]["output"]).name
    pipeline.run_step(job, config_slice(config, steps[job]["config"]), {"sweep": out})
else:
    item = load_catalog()[job]
    inputs = {k: steps_dir / Path(steps[s]["output"]).name
              for k, s in item.build.get("steps", {}).items()}
    pipeline.build_target(job, config_slice(config, item.build["config"]),
                          REFERENCE_DIR / "railway.yaml",
                          pipeline.output_paths(job, results, "railway"), inputs=inputs)
print(json.dumps({"cpu": time.process_time() - c0, "wall": time.perf_counter() - w0}))
"""


def old_tree(dest: Path, baseline: str, git_dir: Path) -> Path:
    """A copy of ``src/`` and ``config/`` with the railway code of ``baseline``."""
    for part in ("src", "config", "workflow"):
        shutil.copytree(REPO / part, dest / part, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.rmtree(dest / "src/servorepro/railway")
    for f in (dest / "src/servorepro/targets").glob("railway*.py"):
        f.unlink()
    files = subprocess.run(["git", "ls-tree", "-r", "--name-only", baseline, "--",
                            *RAILWAY_CODE], cwd=git_dir, check=True, capture_output=True,
                           text=True).stdout.split()
    for name in files:
        text = subprocess.run(["git", "show", f"{baseline}:{name}"], cwd=git_dir, check=True,
                              capture_output=True).stdout
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        (dest / name).write_bytes(text)
    return dest


def jobs(tree: Path) -> tuple[list[str], list[str]]:
    """The railway steps and the railway targets with a builder of ``tree``'s catalog."""
    import yaml

    cat = yaml.safe_load((tree / "config/catalog.yaml").read_text())
    steps = [k for k, v in cat["steps"].items() if v["doc"] == "railway"]
    return steps, [i["target"] for i in cat["items"] if i["doc"] == "railway" and i.get("build")]


def run_job(tree: Path, job: str, work: Path) -> dict[str, float]:
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    (work / "steps").mkdir(parents=True, exist_ok=True)
    res = subprocess.run([sys.executable, "-c", CHILD, job, str(work / "results"),
                          str(work / "steps")], env=env, capture_output=True, text=True)
    if res.returncode:
        raise RuntimeError(f"{job} in {tree} failed:\n{res.stderr[-3000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def compare(a: Path, b: Path) -> list[str]:
    """The ``.csv``/``.check.csv`` files that differ between two results folders."""
    names = sorted(p.name for p in (a / "railway").glob("*.csv"))
    return [n for n in names if not filecmp.cmp(a / "railway" / n, b / "railway" / n,
                                                shallow=False)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--baseline", default="fe1bb33")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--keep", type=Path, help="keep the two results folders here")
    ap.add_argument("--git", type=Path, default=REPO,
                    help="the git checkout holding --baseline (default: this one)")
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="railway-jobs-"))
    trees = {"old": old_tree(tmp / "old", args.baseline, args.git), "new": REPO}
    work = {k: (args.keep or tmp) / f"work_{k}" for k in trees}
    best: dict[tuple[str, str], tuple[float, float]] = {}
    listed = {k: jobs(t) for k, t in trees.items()}
    names = {k: steps + targets for k, (steps, targets) in listed.items()}
    # Every step before any target (a target reads the steps' outputs).
    order = list(dict.fromkeys(listed["old"][0] + listed["new"][0] + listed["old"][1]
                               + listed["new"][1]))
    for _ in range(args.repeats):
        for job in order:
            for label, tree in trees.items():
                if job not in names[label]:
                    continue
                t = run_job(tree, job, work[label])
                old = best.get((label, job), (math.inf, math.inf))
                best[(label, job)] = (min(old[0], t["cpu"]), min(old[1], t["wall"]))
    print(f"least of {args.repeats} run(s), seconds after the imports")
    print(f"{'job':24} {'old CPU':>8} {'new CPU':>8} {'old wall':>9} {'new wall':>9}")
    total = {k: [0.0, 0.0] for k in trees}
    for job in order:
        cells = []
        for label in trees:
            c, w = best.get((label, job), (math.nan, math.nan))
            cells.append((c, w))
            if not math.isnan(c):
                total[label][0] += c
                total[label][1] += w
        print(f"{job:24} {cells[0][0]:8.2f} {cells[1][0]:8.2f} {cells[0][1]:9.2f} "
              f"{cells[1][1]:9.2f}")
    print(f"{'total':24} {total['old'][0]:8.2f} {total['new'][0]:8.2f} "
          f"{total['old'][1]:9.2f} {total['new'][1]:9.2f}")
    print(f"ratio old/new: CPU {total['old'][0] / total['new'][0]:.2f}, "
          f"wall {total['old'][1] / total['new'][1]:.2f}")
    record("railway jobs, total CPU after imports, against the baseline railway code",
           total["new"][0], total["old"][0])
    differ = compare(work["old"] / "results", work["new"] / "results")
    print("outputs (.csv, .check.csv): " + ("all byte-identical" if not differ
                                             else "DIFFER: " + ", ".join(differ)))
    if not args.keep:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
