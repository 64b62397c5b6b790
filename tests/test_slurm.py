"""The SLURM profile (workflow/profiles/slurm): how it chooses the job-status command from
what the cluster offers (fake scontrol/sacct, no cluster needed), and a real run on the
one-node SLURM of scripts/slurm/start.sh (marker `slurm`, started by .ci/run): a few
targets and the hydraulic sweep scattered over 4 SLURM jobs, every output byte-identical to
a local run of the same targets."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yte

from servorepro.paths import REPO_ROOT

PROFILE = REPO_ROOT / "workflow" / "profiles" / "slurm" / "config.yaml"
SLURM_DIR = Path(os.environ.get("SERVOREPRO_SLURM_DIR", "/tmp/servorepro-slurm"))
TARGETS = ["rootshift_fig1", "sensitivity_fig4", "hirai_fig1_7", "hydraulic_table1"]
CHUNKS = 4
OUTPUTS = ("csv", "check.csv", "png", "svg", "meta.yaml")


# --- the status-command choice, against fake SLURM commands --------------------------------

def fake_slurm(bin_dir: Path, storage: str = "accounting_storage/none",
               min_job_age: str = "600 sec", sacct_ok: bool = False,
               default_account: str = "") -> None:
    """scontrol, sacct and sacctmgr stand-ins answering as such a cluster would."""
    bin_dir.mkdir(exist_ok=True)
    scripts = {
        "scontrol": f"""echo "AccountingStorageType   = {storage}"
echo "ClusterName             = fake"
echo "MinJobAge               = {min_job_age}"
""",
        "sacct": "exit 0" if sacct_ok else
                 'echo "Slurm accounting storage is disabled" >&2; exit 1',
        "sacctmgr": f'echo "{default_account}"' if default_account else "exit 1",
    }
    for name, body in scripts.items():
        path = bin_dir / name
        path.write_text(f"#!/bin/sh\n{body}\n")
        path.chmod(0o755)


def render_profile(monkeypatch, bin_dir: Path, argv=("snakemake",), **env) -> dict:
    monkeypatch.setenv("PATH", str(bin_dir))
    for name in ("SBATCH_ACCOUNT", "SBATCH_PARTITION"):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    monkeypatch.setattr(sys, "argv", list(argv))
    with PROFILE.open() as stream:
        return yte.process_yaml(stream, require_use_yte=True)


def test_without_accounting_the_profile_uses_squeue(tmp_path, monkeypatch, capsys):
    fake_slurm(tmp_path / "bin")
    profile = render_profile(monkeypatch, tmp_path / "bin")
    assert profile["executor"] == "slurm"
    assert profile["slurm-status-command"] == "squeue"
    assert "slurm_account" not in profile["default-resources"]  # no empty-string account
    assert "slurm_partition" not in profile["default-resources"]
    assert "status command squeue" in capsys.readouterr().err


def test_with_accounting_the_profile_keeps_sacct(tmp_path, monkeypatch):
    fake_slurm(tmp_path / "bin", storage="accounting_storage/slurmdbd", min_job_age="300 sec",
               sacct_ok=True, default_account="proj7")
    profile = render_profile(monkeypatch, tmp_path / "bin")
    assert profile["slurm-status-command"] == "sacct"
    assert profile["default-resources"]["slurm_account"] == "proj7"  # the user's default


def test_accounting_with_a_failing_sacct_falls_back_to_squeue(tmp_path, monkeypatch):
    fake_slurm(tmp_path / "bin", storage="accounting_storage/slurmdbd", min_job_age="300")
    assert render_profile(monkeypatch, tmp_path / "bin")["slurm-status-command"] == "squeue"


def test_account_and_partition_come_from_sbatch_variables(tmp_path, monkeypatch):
    fake_slurm(tmp_path / "bin")
    profile = render_profile(monkeypatch, tmp_path / "bin", SBATCH_ACCOUNT="lab",
                             SBATCH_PARTITION="short")
    assert profile["default-resources"]["slurm_account"] == "lab"
    assert profile["default-resources"]["slurm_partition"] == "short"


@pytest.mark.parametrize("min_job_age", ["120 sec", "0"])
def test_no_usable_status_command_stops_at_once_naming_the_settings(tmp_path, monkeypatch,
                                                                    capsys, min_job_age):
    fake_slurm(tmp_path / "bin", min_job_age=min_job_age)
    start = time.monotonic()
    with pytest.raises(SystemExit) as stop:
        render_profile(monkeypatch, tmp_path / "bin")
    assert stop.value.code == 1 and time.monotonic() - start < 60
    err = capsys.readouterr().err
    assert "MinJobAge" in err and "--slurm-status-command" in err and "wait for ever" in err


def test_a_status_command_given_on_the_command_line_skips_the_detection(tmp_path, monkeypatch):
    fake_slurm(tmp_path / "bin", min_job_age="60")
    profile = render_profile(monkeypatch, tmp_path / "bin",
                             argv=("snakemake", "--slurm-status-command", "squeue"))
    assert "slurm-status-command" not in profile  # the command line's value applies


def test_without_slurm_the_profile_says_so(tmp_path, monkeypatch, capsys):
    (tmp_path / "bin").mkdir()
    with pytest.raises(SystemExit):
        render_profile(monkeypatch, tmp_path / "bin")
    assert "scontrol" in capsys.readouterr().err


# --- a real run on the one-node SLURM ----------------------------------------------------

def slurm_unavailable() -> str | None:
    """Why the one-node SLURM cannot be used here (None when it can)."""
    if os.environ.get("SERVOREPRO_SLURM_UNAVAILABLE"):
        return os.environ["SERVOREPRO_SLURM_UNAVAILABLE"]
    check = subprocess.run(["bash", str(REPO_ROOT / "scripts" / "slurm" / "stop.sh"), "--check"],
                           env={**os.environ, "SERVOREPRO_SLURM_DIR": str(SLURM_DIR)},
                           capture_output=True)
    if check.returncode != 0:
        return (f"no one-node SLURM running in {SLURM_DIR}: start it with "
                "`bash scripts/slurm/start.sh` (root, Debian; .ci/run does)")
    try:
        state = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True,
                               text=True, timeout=20).stdout.split()
    except (OSError, subprocess.TimeoutExpired) as err:
        return f"sinfo failed: {err}"
    if not state or not all(s in ("idle", "mixed", "allocated") for s in state):
        return f"the one-node SLURM's node is not usable (sinfo: {state})"
    return None


def scratch_copy(src: Path, dest: Path) -> Path:
    """Snakefile, workflow, config and the library code (run through PYTHONPATH), so that
    both runs use one snapshot however the checkout changes meanwhile."""
    dest.mkdir(parents=True)
    for name in ("Snakefile", "workflow", "config", "src"):
        path = src / name
        if path.is_dir():
            shutil.copytree(path, dest / name, ignore=shutil.ignore_patterns("__pycache__",
                                                                             "*.egg-info"))
        else:
            shutil.copy(path, dest / name)
    return dest


def run(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(workdir / "src"), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, "-m", "snakemake", *args, *TARGETS], cwd=workdir,
                          env=env, capture_output=True, text=True, timeout=900)


def outputs(workdir: Path) -> dict[str, bytes]:
    results = workdir / "results"
    return {str(p.relative_to(results)): p.read_bytes()
            for p in sorted(results.rglob("*")) if p.is_file()}


@pytest.mark.slurm
def test_slurm_run_matches_local_run(tmp_path):
    reason = slurm_unavailable()
    if reason:
        pytest.skip(reason)
    snapshot = scratch_copy(REPO_ROOT, tmp_path / "snapshot")
    config = snapshot / "config" / "config.yaml"
    text, n = re.subn(r"(?m)^(\s*sweep_chunks:)\s*\d+", rf"\g<1> {CHUNKS}", config.read_text())
    assert n == 1, "sweep_chunks not found in config/config.yaml"
    config.write_text(text)
    local_dir = scratch_copy(snapshot, tmp_path / "local")
    slurm_dir = scratch_copy(snapshot, tmp_path / "slurm")

    local = run(local_dir, "-c2")
    slurm = run(slurm_dir, "--profile", "workflow/profiles/slurm")
    log = slurm.stdout[-3000:] + slurm.stderr[-5000:]
    assert slurm.returncode == local.returncode, log
    assert "status command squeue" in slurm.stderr, log  # no accounting on this cluster

    # Every job was a SLURM job, the sweep scattered over CHUNKS of them, all completed.
    run_id = re.search(r"SLURM run ID: (\S+)", slurm.stderr + slurm.stdout)
    assert run_id, log
    jobs = subprocess.run(["squeue", "-h", "--states=all", "--name", run_id.group(1),
                           "-o", "%i|%k|%T"], capture_output=True, text=True, timeout=30)
    rows = [line.split("|") for line in jobs.stdout.split()]
    assert all(state == "COMPLETED" for _, _, state in rows), jobs.stdout
    comments = sorted(comment for _, comment, _ in rows)
    assert comments == sorted([*(f"rule_{t}" for t in TARGETS), "rule_hydraulic_sweep_gather",
                               *(f"rule_hydraulic_sweep_wildcards_{i}" for i in range(CHUNKS))])

    ours, ref = outputs(slurm_dir), outputs(local_dir)
    expected = {f"{t.split('_', 1)[0]}/{t}.{ext}" for t in TARGETS for ext in OUTPUTS}
    expected |= {f"hydraulic/sweep_chunks/chunk{i}.csv" for i in range(CHUNKS)}
    assert expected <= ref.keys(), local.stderr[-5000:]
    assert ours.keys() == ref.keys(), log
    differ = [name for name in ref if ours[name] != ref[name]]
    assert not differ, f"differ between the SLURM and the local run: {differ}"
