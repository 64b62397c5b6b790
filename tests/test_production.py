"""Production behaviour of the workflow: the full run and its HTML report, the cluster
submission path, determinism, failures that leave no complete-looking output, resumption
after a kill, and reruns limited to what a changed parameter affects. Each test runs
Snakemake in a scratch copy of the workflow (the full run once per module)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from servorepro.catalog import load_catalog
from servorepro.paths import REPO_ROOT
from servorepro.pipeline import builders

SNAKEMAKE = [sys.executable, "-m", "snakemake"]
SMALL = ["rootshift_fig1", "rootshift_fig3", "sensitivity_table_examples"]


def scratch_copy(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    for name in ("Snakefile", "workflow", "config"):
        src = REPO_ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    return dest


def snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=1800)  # a runaway guard: the full run takes ~6 min idle
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def data_files(workdir: Path) -> dict[str, bytes]:
    """The CSV outputs (data and checks) of a run, by relative path."""
    results = workdir / "results"
    return {str(p.relative_to(results)): p.read_bytes() for p in sorted(results.rglob("*.csv"))}


@pytest.fixture(scope="module")
def local_run(tmp_path_factory) -> Path:
    """A complete local reproduction (every target, ledger, checks) and its report."""
    workdir = scratch_copy(tmp_path_factory.mktemp("local"))
    snakemake(workdir, "-c2")
    snakemake(workdir, "--report", "results/report.html")
    return workdir


def test_report_has_every_target_and_the_ledger(local_run):
    html = (local_run / "results" / "report.html").read_text(encoding="utf-8")
    for name in builders():
        assert f"results/{name.split('_', 1)[0]}/{name}.png" in html, name
    assert "How to read it" in html  # the front page
    ledger = pd.read_csv(local_run / "results" / "ledger.csv")
    assert set(load_catalog()) == set(ledger["target"])
    for doc, part in ledger.groupby("doc"):
        assert f"results/report/{doc}.ledger.html" in html  # a ledger page per document
        page = (local_run / "results" / "report" / f"{doc}.ledger.html").read_text("utf-8")
        for name in part["target"]:
            assert name in page  # every row, pending ones too


def test_cluster_generic_submission_matches_local_run(tmp_path, local_run):
    workdir = scratch_copy(tmp_path / "cluster")
    proc = snakemake(workdir, "--profile", "workflow/profiles/local-cluster", *SMALL)
    spool = workdir / ".snakemake" / "local-cluster"
    assert len(list(spool.glob("*.exit"))) == len(SMALL), "each job a separate submission"
    assert "cluster" in proc.stdout + proc.stderr
    ours = data_files(workdir)
    ref = {k: v for k, v in data_files(local_run).items() if k in ours}
    assert ours.keys() == {f"{t.split('_', 1)[0]}/{t}.{ext}" for t in SMALL
                           for ext in ("csv", "check.csv")}
    assert ours.keys() == ref.keys()
    for name in ours:
        assert ours[name] == ref[name], f"{name} differs between cluster and local runs"


def test_two_runs_give_identical_csvs(tmp_path, local_run):
    workdir = scratch_copy(tmp_path / "again")
    snakemake(workdir, "-c1", *SMALL, "rootshift_basin")
    ours = data_files(workdir)
    assert len(ours) == 2 * (len(SMALL) + 1)
    assert ours == {k: v for k, v in data_files(local_run).items() if k in ours}


def test_run_killed_midway_resumes_to_the_same_results(tmp_path, local_run):
    workdir = scratch_copy(tmp_path / "killed")
    proc = subprocess.Popen([*SNAKEMAKE, "-c1", "rootshift_basin"], cwd=workdir,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    log = workdir / "logs" / "rootshift" / "rootshift_basin.log"
    deadline = time.time() + 120
    while not log.exists() and time.time() < deadline:  # the job has started computing
        time.sleep(0.2)
    time.sleep(1.0)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    basin = workdir / "results" / "rootshift" / "rootshift_basin.check.csv"
    assert not basin.exists(), "a killed job must not leave a complete-looking check file"
    # A SIGKILL (as a power loss) leaves Snakemake's lock behind: unlock, then resume.
    snakemake(workdir, "--unlock")
    snakemake(workdir, "-c1", "--rerun-incomplete", "rootshift_basin")
    key = "rootshift/rootshift_basin.csv"
    assert data_files(workdir)[key] == data_files(local_run)[key]


def planned_jobs(output: str) -> set[str]:
    """Rule names in the 'Job stats' table of a dry run."""
    jobs, in_table = set(), False
    for line in output.splitlines():
        if line.startswith("Job stats"):
            in_table = True
        elif in_table:
            parts = line.split()
            if len(parts) == 2 and parts[1].isdigit() and parts[0] != "total":
                jobs.add(parts[0])
            elif parts and parts[0] == "total":
                break
    return jobs


def _set(path: Path, keys: list[str], value) -> None:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    node = data
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False),
                    encoding="utf-8")


def test_solver_failure_leaves_no_output_and_names_the_parameters(tmp_path):
    workdir = scratch_copy(tmp_path / "fail")
    # Two equal free roots make the step system of root shifting singular.
    _set(workdir / "config" / "config.yaml",
         ["rootshift", "example1", "cases", "a", "alpha0"], [0.1, 0.1, 0.12])
    proc = snakemake(workdir, "-c1", "rootshift_fig1", check=False)
    assert proc.returncode != 0
    results = workdir / "results" / "rootshift"
    assert not results.exists() or not any(results.iterdir())
    log = (workdir / "logs" / "rootshift" / "rootshift_fig1.log").read_text()
    assert "singular step system" in log and "alpha=" in log and "K=" in log


def test_changing_a_parameter_reruns_only_what_depends_on_it(tmp_path, local_run):
    workdir = tmp_path / "rerun"
    shutil.copytree(local_run, workdir, symlinks=True)
    assert planned_jobs(snakemake(workdir, "-n").stdout) == set()  # up to date
    _set(workdir / "config" / "config.yaml", ["rootshift", "example2", "steps"], 9)
    proc = snakemake(workdir, "-n")
    assert planned_jobs(proc.stdout + proc.stderr) == {"rootshift_fig3", "ledger", "check",
                                                       "all"}
