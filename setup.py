"""Packaging hook: the wheel carries the data files the library reads (see
servorepro/paths.py). Everything else is declared in pyproject.toml."""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

DATA = ("config", "workflow/schemas")


class BuildPyWithData(build_py):
    """build_py that copies config/ and workflow/schemas/ into servorepro/_data."""

    def run(self) -> None:
        super().run()
        root = Path(__file__).resolve().parent
        dest = Path(self.build_lib) / "servorepro" / "_data"
        for rel in DATA:
            shutil.copytree(root / rel, dest / rel, dirs_exist_ok=True)


setup(cmdclass={"build_py": BuildPyWithData})
