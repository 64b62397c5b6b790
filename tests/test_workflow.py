"""The Snakemake workflow: DAG lists every target, a single target builds alone, and bad
configuration or reference files fail before any computation with a message naming the
field. Each test runs Snakemake in a scratch copy of the workflow files."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from servorepro.catalog import load_catalog
from servorepro.paths import REPO_ROOT
from servorepro.pipeline import OUTPUT_EXTENSIONS, builders

SNAKEMAKE = [sys.executable, "-m", "snakemake"]


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name in ("Snakefile", "workflow", "config"):
        src = REPO_ROOT / name
        if src.is_dir():
            shutil.copytree(src, tmp_path / name)
        else:
            shutil.copy(src, tmp_path / name)
    return tmp_path


def run(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([*SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=600)


def test_dry_run_lists_every_implemented_target(workdir):
    proc = run(workdir, "-n", "--quiet", "rules")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    out = proc.stdout + proc.stderr
    catalog = load_catalog()
    for name in builders():
        assert name in catalog
        assert name in out, f"{name} missing from the dry run"
    for name in ("ledger", "check"):
        assert name in out


def test_single_target_builds_alone(workdir):
    proc = run(workdir, "rootshift_fig1", "-c1")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    results = workdir / "results" / "rootshift"
    built = sorted(p.name for p in results.iterdir())
    assert built == sorted(f"rootshift_fig1.{ext}" for ext in OUTPUT_EXTENSIONS)
    checks = pd.read_csv(results / "rootshift_fig1.check.csv")
    assert set(checks["status"]) <= {"pass", "discrepancy"}
    assert (workdir / "logs" / "rootshift" / "rootshift_fig1.log").exists()


def test_single_target_with_a_failing_check_exits_non_zero_and_keeps_outputs(workdir):
    def break_first_entry(ref):
        entry = next(e for e in ref["entries"] if e["target"] == "rootshift_fig1"
                     and isinstance(e["value"], float) and "tolerance" in e
                     and e.get("expect", "pass") == "pass")
        entry["value"] = entry["value"] * 2 + 1.0
    _edit_yaml(workdir / "config" / "reference" / "rootshift.yaml", break_first_entry)
    proc = run(workdir, "rootshift_fig1", "-c1")
    assert proc.returncode != 0
    assert "rootshift_fig1: " in proc.stderr and ": fail (expected" in proc.stderr
    assert (workdir / "results" / "rootshift" / "rootshift_fig1.check.csv").exists()


def _edit_yaml(path: Path, edit) -> None:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    edit(data)
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")


@pytest.mark.parametrize("edit, message", [
    (lambda c: c["rootshift"]["example2"].__setitem__("steps", "ten"), "steps"),
    (lambda c: c["rootshift"]["example2"].pop("steps"), "steps"),
    (lambda c: c["rootshift"]["example2"].__setitem__("steps", 0), "steps"),
    (lambda c: c["rootshift"]["basin"]["alpha1"].__setitem__("num", 10**6), "num"),
])
def test_bad_config_fails_before_computation(workdir, edit, message):
    _edit_yaml(workdir / "config" / "config.yaml", edit)
    proc = run(workdir, "-n")
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
    assert not (workdir / "results").exists()


def test_malformed_reference_fails_naming_the_field(workdir):
    _edit_yaml(workdir / "config" / "reference" / "rootshift.yaml",
               lambda r: r["entries"][0].__setitem__("kind", "guess"))
    proc = run(workdir, "-n")
    assert proc.returncode != 0
    assert "entries/0/kind" in proc.stdout + proc.stderr


def test_unknown_target_is_refused(workdir):
    proc = run(workdir, "-n", "rootshift_fig99")
    assert proc.returncode != 0
    assert "rootshift_fig99" in proc.stdout + proc.stderr


def test_code_fingerprint_reruns_exactly_what_a_code_change_affects(workdir):
    """A document's rules take one code input, results/.code/<doc>.sha256: a new mtime on
    unchanged code reruns nothing, an edit of a document's builder reruns that document."""
    shutil.copytree(REPO_ROOT / "src", workdir / "src",
                    ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    proc = run(workdir, "rootshift_fig1", "-c1")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "input: " in proc.stdout + proc.stderr
    assert "src/servorepro" not in proc.stdout + proc.stderr  # no list of code files
    fingerprint = workdir / "results" / ".code" / "rootshift.sha256"
    listed = [line.split("  ", 1)[1] for line in fingerprint.read_text().splitlines()]
    assert "src/servorepro/targets/rootshift.py" in listed
    assert not any("hirai" in name for name in listed)
    stamp = fingerprint.stat().st_mtime_ns

    for path in (workdir / "src").rglob("*.py"):
        path.touch()
    proc = run(workdir, "-n", "rootshift_fig1")
    assert "Nothing to be done" in proc.stdout + proc.stderr, proc.stdout + proc.stderr
    assert fingerprint.stat().st_mtime_ns == stamp

    hirai_module = workdir / "src" / "servorepro" / "targets" / "hirai_ch1_2.py"
    hirai_module.write_text(hirai_module.read_text() + "\n# an edit\n")
    proc = run(workdir, "-n", "rootshift_fig1")
    assert "Nothing to be done" in proc.stdout + proc.stderr, proc.stdout + proc.stderr

    builder = workdir / "src" / "servorepro" / "targets" / "rootshift.py"
    builder.write_text(builder.read_text() + "\n# an edit\n")
    proc = run(workdir, "-n", "rootshift_fig1")
    assert proc.returncode == 0 and "rootshift_fig1" in proc.stdout
    assert "Nothing to be done" not in proc.stdout + proc.stderr
    assert fingerprint.stat().st_mtime_ns != stamp


def test_config_readme_lists_every_key_and_is_up_to_date():
    """config/README.md is generated from the schema and config.yaml (scripts/config_readme.py):
    a key added or changed without regenerating it fails here."""
    proc = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "config_readme.py"),
                           "--check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    readme = (REPO_ROOT / "config" / "README.md").read_text(encoding="utf-8")
    config = yaml.safe_load((REPO_ROOT / "config" / "config.yaml").read_text(encoding="utf-8"))

    def paths(node, prefix=()):
        for key, value in node.items():
            yield (*prefix, key)
            if isinstance(value, dict):
                yield from paths(value, (*prefix, key))

    for path in paths(config):
        name = ".".join(path[1:]) if len(path) > 1 else path[0]
        assert f"`{name}`" in readme, name
