"""Hirai chapters 1-2 and Appendix 1: every target builds and checks in-process, the
reference file covers what the builders compute, and the config block is validated."""

from __future__ import annotations

import copy

import pytest

from servorepro.catalog import load_catalog
from servorepro.fileio import InputError, validate
from servorepro.paths import REFERENCE_DIR
from servorepro.pipeline import builders
from servorepro.reference import load_reference

TARGETS = ["hirai_fig1_6", "hirai_fig1_7", "hirai_fig1_8", "hirai_fig1_9", "hirai_fig1_10",
           "hirai_fig1_11", "hirai_fig1_14", "hirai_fig2_5", "hirai_fig2_6", "hirai_fig2_8",
           "hirai_fig2_9", "hirai_fig2_10", "hirai_fig2_11", "hirai_text_ch2_stability",
           "hirai_fig2_13", "hirai_fig2_14", "hirai_table_appendix"]
REF = REFERENCE_DIR / "hirai.yaml"


@pytest.mark.parametrize("name", TARGETS)
def test_builder_checks(name: str, target_ok) -> None:
    target_ok(name)


def test_every_chapter_1_2_computed_item_has_a_builder() -> None:
    catalog = load_catalog()
    registered = set(builders("hirai"))
    computed = {t for t, item in catalog.items() if item.doc == "hirai"
                and item.kind not in ("schematic",)
                and (t.startswith(("hirai_fig1_", "hirai_fig2_"))
                     or t in ("hirai_table_appendix", "hirai_text_ch2_stability"))}
    assert computed <= registered, sorted(computed - registered)
    assert set(TARGETS) == registered & set(TARGETS)


def test_reference_ids_are_chapter_prefixed_and_corrections_cover_targets() -> None:
    ref = load_reference(REF)
    for entry in ref.entries:
        if entry["target"] in TARGETS:
            assert entry["id"].startswith(("ch1_", "ch2_", "app_")), entry["id"]
            if entry["kind"] in ("claim", "text", "table"):
                assert entry["source"]["line"] and entry["source"]["quote"], entry["id"]
    targets_with_corr = {t for c in ref.corrections for t in c["targets"]}
    assert {"hirai_fig1_7", "hirai_fig1_9", "hirai_fig1_14",
            "hirai_text_ch2_stability"} <= targets_with_corr


@pytest.mark.parametrize("path, value, match", [
    (("fig2_6", "alpha"), 1.0, "alpha"),
    (("fig1_6", "zeta"), 0.0, "zeta"),
    (("fig1_7", "omega", "num"), 1, "num"),
    (("relay", "extra"), 1, "extra"),
])
def test_config_schema_rejects_bad_values(config, path, value, match) -> None:
    bad = copy.deepcopy(config)
    node = bad["hirai"]["ch1_2"]
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(InputError, match=match):
        validate(bad, "config.schema.yaml", "config")


def _entries_and_settings(config, name: str) -> tuple[dict, dict]:
    from servorepro.catalog import config_slice
    item = load_catalog()[name]
    entries = {e["id"]: copy.deepcopy(e) for e in load_reference(REF).for_target(name)}
    return entries, config_slice(config["hirai"], item.build["config"])


def test_fig2_13_evaluates_its_entries_at_their_at_points(config) -> None:
    """Moving an entry's at: point moves the obtained value; an id the builder cannot
    evaluate is refused by name."""
    fn = builders("hirai")["hirai_fig2_13"].fn
    entries, settings = _entries_and_settings(config, "hirai_fig2_13")
    base = fn(settings, entries=entries).obtained["ch2_fig2_13_j2_a02_w2"]
    entries["ch2_fig2_13_j2_a02_w2"]["at"]["omega0"] = 3.0
    moved = fn(settings, entries=entries).obtained["ch2_fig2_13_j2_a02_w2"]
    assert abs(moved - base) > 1e-3
    entries["ch2_fig2_13_unknown"] = {"id": "ch2_fig2_13_unknown", "at": {"F_over_M": 0.2,
                                                                         "omega0": 2.0}}
    with pytest.raises(InputError, match="ch2_fig2_13_unknown"):
        fn(settings, entries=entries)


def test_fig2_5_generic_relay_solver_refuses_friction(config) -> None:
    fn = builders("hirai")["hirai_fig2_5"].fn
    entries, settings = _entries_and_settings(config, "hirai_fig2_5")
    entries = {k: v for k, v in entries.items() if "sim" not in k}  # skip the simulations
    entries["ch2_fig2_5_generic_relay_solver_a0"]["at"]["F_over_M"] = 0.2
    with pytest.raises(InputError, match="F_over_M"):
        fn(settings, entries=entries)
