"""Hirai chapters 4-5: the targets build and check in-process (a fast subset; the rest is
built by Snakemake), every computed catalog item has a builder and reference entries,
and the config block is validated."""

from __future__ import annotations

import copy

import pytest

from servorepro.catalog import load_catalog
from servorepro.fileio import InputError, validate
from servorepro.paths import REFERENCE_DIR
from servorepro.pipeline import builders
from servorepro.reference import load_reference

REF = REFERENCE_DIR / "hirai.yaml"
FAST = ["hirai_fig4_4", "hirai_fig4_6", "hirai_fig4_8", "hirai_fig4_20", "hirai_fig4_21",
        "hirai_fig5_4", "hirai_fig5_7", "hirai_fig5_8", "hirai_fig5_9"]


# the two long simulation families are cross-checks of the production tier (marker heavy)
HEAVY = {"hirai_fig4_20", "hirai_fig4_21"}


@pytest.mark.parametrize("name", [pytest.param(t, marks=pytest.mark.heavy) if t in HEAVY else t
                                  for t in FAST])
def test_builder_checks(name: str, target_ok) -> None:
    target_ok(name)


def test_every_chapter_4_5_computed_item_has_a_builder_and_entries() -> None:
    catalog = load_catalog()
    ref = load_reference(REF)
    computed = {t for t, item in catalog.items() if item.doc == "hirai"
                and item.kind != "schematic" and t.startswith(("hirai_fig4_", "hirai_fig5_"))}
    assert computed <= set(builders("hirai")), sorted(computed - set(builders("hirai")))
    for name in computed:
        entries = ref.for_target(name)
        assert entries, name
        assert all(e["id"].startswith(("ch4_", "ch5_")) for e in entries)
        # every discrepancy is explained; every claim quotes the source
        for e in entries:
            if e.get("expect") == "discrepancy":
                assert len(e["explanation"]) > 40
            if e["kind"] in ("claim", "text", "table", "calibration"):
                assert e["source"].get("line") and e["source"].get("quote"), e["id"]
            # method comparisons and by-construction values are never expected discrepancies
            if e["kind"] == "derived":
                assert e.get("expect", "pass") == "pass", e["id"]


def test_builder_ids_are_literal_and_region_entries_carry_their_evaluation_point() -> None:
    """Contract v2: ids are never assembled in code; the at:-driven figures dispatch on
    at.what, so every one of their entries has it."""
    import re
    from pathlib import Path

    import servorepro.targets.hirai_ch4_5 as mod

    src = Path(mod.__file__).read_text()
    assert not re.search(r"f[\"']ch[45]_", src), "an id is assembled with an f-string"
    ref = load_reference(REF)
    for name in ("hirai_fig4_6", "hirai_fig4_7", "hirai_fig4_11", "hirai_fig4_12",
                 "hirai_fig4_13", "hirai_fig4_14", "hirai_fig4_15", "hirai_fig4_16",
                 "hirai_fig4_8", "hirai_fig4_17", "hirai_fig4_18"):
        for e in ref.for_target(name):
            assert "what" in e.get("at", {}), e["id"]


def test_region_boundary_is_tested_near_the_printed_curve() -> None:
    """Issue 17: every region figure has simulated points within ±10 % of the DF curve."""
    ref = load_reference(REF)
    for name in ("hirai_fig4_6", "hirai_fig4_7", "hirai_fig4_11", "hirai_fig4_12",
                 "hirai_fig4_13", "hirai_fig4_14", "hirai_fig4_15", "hirai_fig4_16"):
        near = [e["at"]["A_over_Ac"] for e in ref.for_target(name)
                if "A_over_Ac" in e.get("at", {})]
        assert any(1 < x <= 1.1 for x in near) and any(0.9 <= x < 1 for x in near), name


@pytest.mark.parametrize("path, value, match", [
    (("motor", "KM"), 0.0, "KM"),
    (("fig4_6", "sim_above"), [1.0, 0.0, 0.0, 2.6], "sim_above"),
    (("inertial", "zeta"), 1.0, "zeta"),
    (("fig5_7", "delta", "stop"), 1.0, "stop"),
    (("fig5_8", "F_over_KA"), [0.1, 0.2], "F_over_KA"),
    (("fig4_20", "extra"), 1, "extra"),
    (("fig4_20", "family", "probe"), 1.5, "probe"),
    (("fig4_21", "family", "sim_start"), [0.1], "sim_start"),
    (("fig4_21", "family", "spare"), 1, "spare"),
])
def test_config_schema_rejects_bad_values(config, path, value, match) -> None:
    bad = copy.deepcopy(config)
    node = bad["hirai"]["ch4_5"]
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(InputError, match=match):
        validate(bad, "config.schema.yaml", "config")


def test_unknown_evaluation_point_kind_is_named_with_the_allowed_ones(config) -> None:
    bad = {"ch5_fig5_9_p1_stable": {"at": {"what": "p1_stabel", "margin": 1e-3}}}
    with pytest.raises(InputError, match="ch5_fig5_9_p1_stable.*p1_stabel.*p1_stable, "
                                         "p2_unstable"):
        builders("hirai")["hirai_fig5_9"].fn(config["hirai"], bad)


@pytest.mark.parametrize("key, value, match", [
    ("sim_start", [2.0, 3.0], "sim_start"),
    ("sim_last", 10, "sim_last"),
])
def test_stability_family_rejects_inconsistent_settings(config, key, value, match) -> None:
    s = copy.deepcopy(config["hirai"])
    s["ch4_5"]["fig4_20"]["family"][key] = value
    with pytest.raises(ValueError, match=match):
        builders("hirai")["hirai_fig4_20"].fn(s, {})


def test_stability_family_table_lists_every_case(built, results_dir, config) -> None:
    """The per-case verdicts behind ch4_fig4_20_stable_all_b etc. are in the CSV, one row
    per assumed case (b family at h = 0, then the b x h grid)."""
    import pandas as pd

    from servorepro.pipeline import output_paths

    built("hirai_fig4_20")
    table = pd.read_csv(output_paths("hirai_fig4_20", results_dir)["csv"])
    fam = config["hirai"]["ch4_5"]["fig4_20"]["family"]
    cases = table[table.locus == "P family"]
    assert len(cases) == len(fam["b"]) * (1 + len(fam["h"]))
    assert set(cases.b) == set(fam["b"]) and set(cases.h) == {0.0, *fam["h"]}
    assert cases.n_intersections.min() >= 1
