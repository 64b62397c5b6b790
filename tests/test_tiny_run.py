"""The tiny workflow run of `.test/` (fast tier): three cheap targets through the real
workflow, in a scratch folder laid out like `.test/` (its links resolved), so the
repository is not written to. The jobs are served by the run's job server."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

from servorepro.catalog import load_catalog
from servorepro.paths import REPO_ROOT

TARGETS = ["rootshift_fig3", "hirai_fig3_2", "hirai_fig1_6"]


def _layout_like_dot_test(dest: Path) -> None:
    test_dir = REPO_ROOT / ".test"
    for link in [*test_dir.iterdir(), *(test_dir / "config").iterdir()]:
        if link.is_symlink():
            target = dest / link.relative_to(test_dir)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.symlink_to(link.resolve())


def _snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO_ROOT / "Snakefile"),
         "--directory", str(workdir), *args, *TARGETS],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def _planned(proc: subprocess.CompletedProcess) -> set[str]:
    """Job names of a dry run's job table."""
    rows = (line.split() for line in proc.stdout.splitlines())
    return {r[0] for r in rows
            if len(r) == 2 and r[1].isdigit() and r[0] != "total" and not r[0].endswith(":")}


def test_tiny_run_builds_its_targets_served_and_checked(tmp_path):
    _layout_like_dot_test(tmp_path)
    _snakemake(tmp_path, "--cores", "2")
    for target in TARGETS:
        doc = load_catalog()[target].doc
        for ext in ("csv", "png", "svg", "meta.yaml", "check.csv"):
            assert (tmp_path / "results" / doc / f"{target}.{ext}").stat().st_size > 0
        log = (tmp_path / "logs" / doc / f"{target}.log").read_text()
        assert "job ran in the job server's child" in log, log[-2000:]
    assert "ready" in (tmp_path / "logs" / "jobserver.log").read_text()

    # up to date; a config value reruns exactly the target whose slice holds it
    assert _planned(_snakemake(tmp_path, "-n")) == set()
    config = tmp_path / "config" / "config.yaml"
    data = yaml.safe_load(config.read_text(encoding="utf-8"))
    data["rootshift"]["example2"]["steps"] += 1
    config.unlink()  # a link to the repository's config
    config.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False),
                      encoding="utf-8")
    assert _planned(_snakemake(tmp_path, "-n")) == {"rootshift_fig3"}
