"""Run every benchmark of the project and the full-reproduction timing, on this machine.

    python benchmarks/run_all.py            # all benchmark scripts + full reproduction
    python benchmarks/run_all.py --no-full  # skip the full reproduction timing

Each ``benchmarks/<doc>_*.py`` script measures its own method against a baseline in the same
run and prints ratios; this driver runs them one after the other (not in parallel, so the
timings do not disturb each other) and then times a complete ``snakemake --cores 2`` from an
empty results folder in a scratch copy of the workflow. Numbers go to stdout; paste them
into the README's benchmark section with the machine they came from.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def machine() -> str:
    return (f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"{platform.platform()}")


def run_scripts() -> None:
    for script in sorted(ROOT.glob("benchmarks/*.py")):
        if script.name == Path(__file__).name:
            continue
        print(f"\n=== {script.name}", flush=True)
        subprocess.run([sys.executable, str(script)], cwd=ROOT, check=False)


def full_reproduction(cores: int) -> float:
    """Wall time of a complete run from an empty results folder (scratch copy)."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in ("Snakefile", "workflow", "config"):
            src = ROOT / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), "--quiet"],
                       cwd=work, check=True, stdout=subprocess.DEVNULL)
        return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--no-full", action="store_true")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args()
    print(f"machine: {machine()}")
    run_scripts()
    if not args.no_full:
        wall = full_reproduction(args.cores)
        print(f"\n=== full reproduction: {wall:.1f} s wall on {args.cores} cores "
              "(clean results/, every target, ledger and checks)")


if __name__ == "__main__":
    main()
