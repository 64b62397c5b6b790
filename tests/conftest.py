"""Shared fixtures: the repository's config, and building a target into a temp folder."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from servorepro.catalog import load_catalog
from servorepro.paths import REFERENCE_DIR
from servorepro.pipeline import build_from_repo, load_config, output_paths
from servorepro.reference import OK_STATUSES, load_reference


@pytest.fixture(scope="session")
def config() -> dict:
    return load_config()


@pytest.fixture(scope="session")
def results_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("results")


@pytest.fixture(scope="session")
def built(results_dir, tmp_path_factory):
    """Build a target once per session (in-process, with the config slice its rule passes,
    running the steps it consumes once per session) and return its check table."""
    cache: dict[str, pd.DataFrame] = {}
    steps = tmp_path_factory.mktemp("steps")

    def build(name: str) -> pd.DataFrame:
        if name not in cache:
            cache[name] = build_from_repo(name, results_dir, step_dir=steps)
        return cache[name]

    return build


@pytest.fixture(scope="session")
def target_ok(built, results_dir):
    """Build a target and assert it is complete: every output written and non-empty, one
    check row per reference entry, every outcome as its entry expects."""

    def check(name: str) -> pd.DataFrame:
        checks = built(name)
        doc = load_catalog()[name].doc
        ids = {e["id"] for e in load_reference(REFERENCE_DIR / f"{doc}.yaml").for_target(name)}
        assert ids and set(checks["id"]) == ids
        bad = checks[~checks["status"].isin(OK_STATUSES)]
        assert bad.empty, bad.to_string()
        outputs = output_paths(name, results_dir, doc)
        for path in outputs.values():
            assert path.exists() and path.stat().st_size > 0, path
        assert len(pd.read_csv(outputs["csv"])) > 0
        return checks

    return check


# The production tier: tests that run Snakemake, the full reproduction, a real SLURM or a
# wheel install (minutes each). Long cross-checks are marked `heavy` where they are defined
# and run beside the production tier. `pytest -m "not slow and not production and not heavy"`
# is the fast tier (`bash scripts/test.sh --fast`); CI runs both tiers.
PRODUCTION_MODULES = {"test_production", "test_slurm", "test_workflow", "test_packaging",
                      "test_browser"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.module.__name__.rsplit(".", 1)[-1] in PRODUCTION_MODULES:
            item.add_marker(pytest.mark.production)


@pytest.fixture
def own_logging():
    """jobs.execute configures the root logger as a job's process would: restore it."""
    import logging

    root = logging.getLogger()
    saved = (root.handlers[:], root.level)
    yield
    for handler in root.handlers:
        if handler not in saved[0]:
            handler.close()
    root.handlers[:], root.level = saved
    logging.captureWarnings(False)
