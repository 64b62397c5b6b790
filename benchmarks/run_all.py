"""Run every benchmark of the project and the full-reproduction timing, on this machine.

    python benchmarks/run_all.py                      # scripts + import floor + full run
    python benchmarks/run_all.py --no-full            # without the full reproduction
    python benchmarks/run_all.py --baseline 0f1c3da   # also time that commit's full run
    python benchmarks/run_all.py --table              # print the README table of the CSV

Each ``benchmarks/<doc>_*.py`` script measures its own method against a baseline in the same
run and prints ratios; this driver runs them one after the other (not in parallel, so the
timings do not disturb each other), measures the import floor of a job (the start-up every
Snakemake job pays before it computes) and then times a complete ``snakemake --cores 2``
from an empty results folder in a scratch copy of the workflow — with ``--baseline`` also
that of another commit (a git worktree), one after the other in the same run, so the ratio
is measured on one machine in one state. The numbers go to stdout and, one row per figure,
to ``benchmarks/results.csv`` (see ``benchmarks/record.py``), from which ``--table``
prints the README's benchmark table.
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import COLUMNS, record  # noqa: E402
from record import machine as cpu  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results.csv"
NOT_SCRIPTS = {"run_all.py", "record.py"}
# What a job imports before it computes: the framework, then a document's builders.
IMPORT_PROBES = {
    # what a job served by the run's job server pays (servorepro.jobserver): the client
    "served job's client (servorepro.jobclient)":
        "import servorepro.jobclient, servorepro.jobserver",
    # what a job in its own process pays (cluster jobs, job_server: false)
    "framework (servorepro.pipeline)": "import servorepro.pipeline",
    **{f"{doc} builders": f"from servorepro.pipeline import builders; builders('{doc}')"
       for doc in ("hydraulic", "hirai", "rootshift", "sensitivity", "railway")},
}


def machine() -> str:
    return (f"{cpu()}, Python {platform.python_version()}, {platform.platform()}")


def run_scripts(quick: bool) -> None:
    for script in sorted(ROOT.glob("benchmarks/*.py")):
        if script.name in NOT_SCRIPTS:
            continue
        print(f"\n=== {script.name}", flush=True)
        args = ["--quick"] if quick and "--quick" in script.read_text() else []
        subprocess.run([sys.executable, str(script), *args], cwd=ROOT, check=False)


def import_floor(repeats: int = 3) -> None:
    """Best-of-``repeats`` wall time of each import a job pays, in a fresh interpreter."""
    print(f"\n=== import floor of a job (best of {repeats} fresh interpreters)")
    bare = _best([sys.executable, "-c", "pass"], repeats)
    print(f"  {'interpreter alone':40s} {bare:6.2f} s")
    record("import floor: interpreter alone", bare)
    for name, code in IMPORT_PROBES.items():
        wall = _best([sys.executable, "-c", code], repeats)
        print(f"  {name:40s} {wall:6.2f} s")
        record(f"import floor: {name}", wall)


def _best(cmd: list[str], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t0)
    return min(times)


def full_reproduction(cores: int, root: Path = ROOT) -> float:
    """Wall time of a complete run from an empty results folder (scratch copy of the
    workflow of the checkout ``root``, run with that checkout's code)."""
    env = {**os.environ, "PYTHONPATH": str(root / "src")}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in ("Snakefile", "workflow", "config"):
            src = root / name
            if src.exists():
                (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), "--quiet"],
                       cwd=work, check=True, stdout=subprocess.DEVNULL, env=env)
        return time.perf_counter() - t0


def baseline_reproduction(ref: str, cores: int) -> float:
    """Full-reproduction wall time of commit ``ref`` (a temporary git worktree)."""
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "baseline"
        subprocess.run(["git", "worktree", "add", "--detach", str(tree), ref], cwd=ROOT,
                       check=True, capture_output=True)
        try:
            return full_reproduction(cores, tree)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                           check=False, capture_output=True)


def print_table(path: Path = RESULTS) -> None:
    """The README's benchmark table (Markdown) from the CSV of the last run."""
    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    machines = sorted({r["machine"] for r in rows})
    print(f"Machine: {'; '.join(machines)}\n")
    print("| benchmark | figure | value | baseline (same run) | ratio |")
    print("|---|---|---|---|---|")
    for r in rows:
        base = f"{float(r['baseline']):.3g} {r['unit']}" if r["baseline"] else ""
        ratio = f"{float(r['ratio']):.3g}×" if r["ratio"] else ""
        print(f"| {r['script']} | {r['name']} | {float(r['value']):.3g} {r['unit']} | {base} "
              f"| {ratio} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--no-full", action="store_true", help="skip the full reproduction")
    parser.add_argument("--no-scripts", action="store_true", help="skip the scripts")
    parser.add_argument("--quick", action="store_true",
                        help="pass --quick to the scripts that take it")
    parser.add_argument("--baseline", metavar="REF", action="append", default=[],
                        help="also time the full reproduction of this git commit "
                             "(repeatable: each is recorded with its own ratio)")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--table", action="store_true",
                        help="print the Markdown table of benchmarks/results.csv and exit")
    args = parser.parse_args()
    if args.table:
        print_table()
        return
    print(f"machine: {machine()}")
    RESULTS.unlink(missing_ok=True)
    with RESULTS.open("w", newline="") as fh:
        csv.writer(fh).writerow(COLUMNS)
    os.environ["SERVOREPRO_BENCH_OUT"] = str(RESULTS)
    if not args.no_scripts:
        run_scripts(args.quick)
    import_floor()
    if not args.no_full:
        bases = {}
        for ref in args.baseline:
            bases[ref] = baseline_reproduction(ref, args.cores)
            print(f"\n=== full reproduction of {ref}: {bases[ref]:.1f} s wall "
                  f"on {args.cores} cores")
        wall = full_reproduction(args.cores)
        print(f"\n=== full reproduction: {wall:.1f} s wall on {args.cores} cores "
              "(clean results/, every target, ledger and checks)"
              + "".join(f"; {wall / b:.0%} of {ref}'s" for ref, b in bases.items()))
        if not bases:
            record("full reproduction (wall, clean results/)", wall)
        for ref, b in bases.items():
            record(f"full reproduction (wall, clean results/) against {ref}", wall, b)

if __name__ == "__main__":
    main()
