"""Shared fixtures: the repository's config, and building a target into a temp folder."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from servorepro.paths import CATALOG_PATH, REFERENCE_DIR
from servorepro.pipeline import build_target, load_config, output_paths


@pytest.fixture(scope="session")
def config() -> dict:
    return load_config()


@pytest.fixture(scope="session")
def results_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("results")


@pytest.fixture(scope="session")
def built(config, results_dir):
    """Build a target once per session (in-process) and return its check table."""
    cache: dict[str, pd.DataFrame] = {}

    def build(name: str) -> pd.DataFrame:
        if name not in cache:
            doc = name.split("_", 1)[0]
            cache[name] = build_target(name, config[doc], REFERENCE_DIR / f"{doc}.yaml",
                                       output_paths(name, results_dir), CATALOG_PATH)
        return cache[name]

    return build
