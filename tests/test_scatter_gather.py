"""Scatter/gather of the hydraulic sweep: chunks recombine to the unchunked sweep, and the
chunk count in config sets the number of jobs."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from servorepro import jobs
from servorepro.hydraulic import analysis
from servorepro.paths import REPO_ROOT

GRID = {"tau": [0.3, 0.8], "C_L": [0.25, 1.0], "R_f": [0.0, 0.4, 1.0]}


@pytest.mark.heavy
def test_chunks_gather_to_the_unchunked_sweep(config, tmp_path, own_logging):
    """Through the gather rule's job (servorepro.jobs), from CSV chunks as the rule has."""
    settings = config["hydraulic"]
    fast = {k: settings["fast"][k] for k in settings["fast"]}
    whole = analysis.sweep(**GRID, fast=fast)
    chunks = []
    for i in range(4):
        chunks.append(tmp_path / f"chunk{i}.csv")
        analysis.sweep(**GRID, fast=fast, chunk=(i, 4)).to_csv(chunks[i], index=False)
    request = {"kind": "gather", "rule": "gather", "log": str(tmp_path / "gather.log"),
               "chunks": [str(c) for c in chunks], "sort_by": "case",
               "output": str(tmp_path / "sweep.csv")}
    jobs.execute(request)
    gathered = pd.read_csv(tmp_path / "sweep.csv")
    assert sorted(gathered["case"]) == list(range(len(whole)))
    whole.to_csv(tmp_path / "whole.csv", index=False)
    pd.testing.assert_frame_equal(gathered, pd.read_csv(tmp_path / "whole.csv"),
                                  check_exact=False, rtol=1e-12, atol=0)
    assert np.all(np.isfinite(whole["G"]))
    request["chunks"].append(str(chunks[0]))  # a chunk twice: the cases overlap
    with pytest.raises(ValueError, match="chunks overlap"):
        jobs.execute(request)


@pytest.mark.parametrize("chunk", [(2, 2), (-1, 3), (0, 0)])
def test_bad_chunk_is_refused(chunk):
    with pytest.raises(ValueError, match="chunk="):
        analysis.sweep(**GRID, chunk=chunk)


@pytest.mark.production  # a Snakemake dry run
def test_chunk_count_sets_the_number_of_sweep_jobs(tmp_path):
    for name in ("Snakefile", "workflow", "config"):
        src = REPO_ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    path = tmp_path / "config" / "config.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data["hydraulic"]["sweep_chunks"] = 5
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "hydraulic_table2"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    counts = dict(line.split() for line in proc.stdout.splitlines()
                  if len(line.split()) == 2 and line.split()[1].isdigit())
    assert counts["hydraulic_sweep"] == "5" and counts["hydraulic_sweep_gather"] == "1"
