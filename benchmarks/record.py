"""Machine-readable benchmark numbers: one row per measured figure.

A benchmark script calls :func:`record` for each number it prints; when it runs under
``benchmarks/run_all.py`` (which sets ``SERVOREPRO_BENCH_OUT``) the rows are appended to
that CSV file, otherwise :func:`record` does nothing. Columns: script, name, value,
baseline, ratio (baseline / value: above 1 means faster than the baseline), unit, machine.
"""

from __future__ import annotations

import csv
import os
import platform
import sys
from pathlib import Path

COLUMNS = ["script", "name", "value", "baseline", "ratio", "unit", "machine"]


def machine() -> str:
    """The CPU model and core count (what a timing depends on), e.g. 'AMD EPYC 7B13, 2 cores'."""
    model = platform.processor() or platform.machine()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return f"{model}, {os.cpu_count()} cores"


def record(name: str, value: float, baseline: float | None = None, unit: str = "s") -> None:
    """Append one measured number (and its baseline measured in the same run, if any)."""
    out = os.environ.get("SERVOREPRO_BENCH_OUT")
    if not out:
        return
    path = Path(out)
    new = not path.exists()
    ratio = baseline / value if baseline is not None and value else None
    with path.open("a", newline="") as fh:
        writer = csv.writer(fh)
        if new:
            writer.writerow(COLUMNS)
        writer.writerow([Path(sys.argv[0]).name, name, f"{value:.6g}",
                         "" if baseline is None else f"{baseline:.6g}",
                         "" if ratio is None else f"{ratio:.4g}", unit, machine()])
