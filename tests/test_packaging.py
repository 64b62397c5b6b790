"""The wheel is a working library and CLI outside the checkout: it carries the catalog,
config, reference files, seeds and schemas (servorepro/paths.py)."""

from __future__ import annotations

import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from servorepro.paths import REPO_ROOT


@pytest.fixture(scope="module")
def fresh_venv(tmp_path_factory) -> Path:
    """A new venv holding only the built wheel; the pinned dependencies come from this
    environment's site-packages through a .pth line (its editable install of servorepro
    is not seen: .pth files of an added path are not processed)."""
    tmp = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "-w", str(tmp / "dist"), str(REPO_ROOT)], check=True, timeout=600)
    wheel = next((tmp / "dist").glob("servorepro-*.whl"))
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True, check=True
                          ).stdout.strip()
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                    "--target", site, str(wheel)], check=True, timeout=600)
    Path(site, "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return venv


def _cli(venv: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(venv / "bin" / "python"), "-m", "servorepro.cli", *args],
                          cwd=cwd, capture_output=True, text=True, timeout=600)


def test_wheel_cli_works_outside_the_checkout(fresh_venv, tmp_path):
    where = subprocess.run([str(fresh_venv / "bin" / "python"), "-c",
                            "import servorepro.paths as p; print(p.REPO_ROOT)"],
                           cwd=tmp_path, capture_output=True, text=True, check=True)
    assert str(fresh_venv) in where.stdout, "the wheel's copy must be the one imported"
    listed = _cli(fresh_venv, tmp_path, "list")
    assert listed.returncode == 0, listed.stderr
    assert "rootshift_fig3" in listed.stdout
    assert _cli(fresh_venv, tmp_path, "--version").stdout.startswith("servorepro ")
    built = _cli(fresh_venv, tmp_path, "build", "rootshift_fig3")
    assert built.returncode == 0, built.stderr[-2000:]
    assert (tmp_path / "results" / "rootshift" / "rootshift_fig3.check.csv").is_file()
