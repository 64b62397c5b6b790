"""Completeness: every figure and table labelled in the seeds has a catalog (ledger) row,
and every computed item with a builder has reference entries or a stated reason."""

from __future__ import annotations

import re

import pytest

from servorepro.catalog import load_catalog
from servorepro.paths import REFERENCE_DIR, SEED_DIR
from servorepro.pipeline import builders
from servorepro.reference import load_reference

# Seed label patterns -> catalog target names, per document.
LABELS = {
    "hydraulic": ("000_*.txt", [(r"図 ?(\d+)", "hydraulic_fig{0}"),
                                (r"表 ?(\d+)", "hydraulic_table{0}")]),
    "hirai": ("001_*.txt", [(r"(?:第|オ) ?(\d) ?[.・\-] ?(\d+) ?図", "hirai_fig{0}_{1}"),
                            (r"付 ?第? ?(\d+) ?図", "hirai_fig_appendix{0}"),
                            (r"付 ?第? ?(\d+) ?表", "hirai_table_appendix")]),
    "rootshift": ("002_*.txt", [(r"図 ?(\d+)", "rootshift_fig{0}")]),
    "sensitivity": ("003_*.txt", [(r"図 ?(\d+)", "sensitivity_fig{0}")]),
    "railway": ("004_*.txt", [(r"Fig\. ?(\d+)", "railway_fig{0}"),
                              (r"Table ?(\d+)", "railway_table{0}")]),
}


@pytest.mark.parametrize("doc", sorted(LABELS))
def test_every_seed_label_has_a_catalog_row(doc):
    pattern, rules = LABELS[doc]
    seeds = sorted(SEED_DIR.glob(pattern))
    if not seeds:
        pytest.skip(f"seed of {doc} not found beside the repository ({SEED_DIR})")
    text = seeds[0].read_text(encoding="utf-8")
    catalog = load_catalog()
    found = {fmt.format(*m.groups()) for regex, fmt in rules for m in re.finditer(regex, text)}
    # The OCR labels the appendix figure cited as 付3図 once as 付第2図 (see catalog note).
    missing = sorted(found - set(catalog))
    assert not missing, f"seed labels without a catalog row: {missing}"
    assert len(found) >= 3


def test_every_builder_is_catalogued_and_has_reference_entries():
    catalog = load_catalog()
    references = {}
    for name in builders():
        assert name in catalog, f"builder {name} has no catalog row"
        doc = catalog[name].doc
        if doc not in references:
            references[doc] = load_reference(REFERENCE_DIR / f"{doc}.yaml")
        assert references[doc].for_target(name), f"{name} has no reference entries"


def test_build_from_repo_runs_a_shared_step_once_per_step_folder(tmp_path, monkeypatch):
    """`servorepro build a b` of two targets consuming one step runs the step once."""
    import pandas as pd

    from servorepro import pipeline

    consumers = [t for t, item in load_catalog().items()
                 if "railway_gamma_sweep" in (item.build or {}).get("steps", {}).values()]
    assert len(consumers) >= 2
    runs, seen = [], []

    def fake_step(name, settings, outputs):
        runs.append(name)
        outputs[pipeline.STEP_OUTPUT].write_text("written once\n")

    def fake_build(name, settings, reference, outputs, catalog_path=None, inputs=None):
        seen.append({k: v.read_text() for k, v in inputs.items()})
        return pd.DataFrame({"status": ["pass"]})

    monkeypatch.setattr(pipeline, "run_step", fake_step)
    monkeypatch.setattr(pipeline, "build_target", fake_build)
    for name in consumers[:2]:
        pipeline.build_from_repo(name, tmp_path / "results", step_dir=tmp_path / "steps")
    assert "railway_gamma_sweep" in runs and len(runs) == len(set(runs))  # each step once
    assert all(set(s.values()) == {"written once\n"} for s in seen) and len(seen) == 2
