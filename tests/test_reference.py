"""Reference entries: schema validation, comparisons and expected outcomes."""

from __future__ import annotations

import pytest
import yaml

from servorepro.fileio import InputError
from servorepro.paths import REFERENCE_DIR
from servorepro.reference import evaluate, load_reference


def entry(**kw):
    base = {"id": "x", "target": "rootshift_fig1", "quantity": "q", "value": 1.0,
            "tolerance": {"abs": 0.1}, "tolerance_reason": "r",
            "source": {"where": "§3.1", "line": 1, "quote": "q"}, "kind": "text"}
    base.update(kw)
    return base


@pytest.mark.parametrize("e, obtained, status", [
    (entry(), 1.05, "pass"),
    (entry(), 1.2, "fail"),
    (entry(tolerance={"rel": 0.01}), 1.02, "fail"),
    (entry(expect="discrepancy", explanation="known"), 1.2, "discrepancy"),
    (entry(expect="discrepancy", explanation="known"), 1.0, "unexpected-pass"),
    (entry(value=True, tolerance=None), True, "pass"),
    (entry(value=True), False, "fail"),
    (entry(value=1e-8, compare="le"), 1e-9, "pass"),
    (entry(value=1e-8, compare="le"), 1e-7, "fail"),
    (entry(value=10.0, compare="ge"), 12.0, "pass"),
    (entry(), float("nan"), "fail"),
])
def test_status_of_each_comparison(e, obtained, status):
    e = {k: v for k, v in e.items() if v is not None}
    assert evaluate([e], {"x": obtained})["status"].tolist() == [status]


def test_missing_value_is_reported_and_unknown_id_rejected():
    assert evaluate([entry()], {})["status"].tolist() == ["missing"]
    with pytest.raises(InputError, match="no reference entry"):
        evaluate([entry()], {"x": 1.0, "y": 2.0})


def _write(tmp_path, data):
    path = tmp_path / "ref.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True))
    return path


def test_malformed_reference_names_the_field(tmp_path):
    bad = {"doc": "rootshift", "seed": "s", "entries": [entry(kind="guess")]}
    with pytest.raises(InputError, match=r"field 'entries/0/kind'.*'guess' is not one of"):
        load_reference(_write(tmp_path, bad))


def test_discrepancy_requires_an_explanation(tmp_path):
    bad = {"doc": "rootshift", "seed": "s", "entries": [entry(expect="discrepancy")]}
    with pytest.raises(InputError, match="explanation"):
        load_reference(_write(tmp_path, bad))


@pytest.mark.parametrize("change, message", [
    ({"tolerance": {"abs": float("inf")}}, "finite"),
    ({"tolerance": {"abs": 1.0e301}}, "maximum"),
    ({"tolerance": {"abs": float("nan")}}, "finite"),
    ({"value": float("nan")}, "finite"),
    ({"tolerance": {"abs": 0.0}}, "minimum"),
    ({"source": {"where": "§3.1: 「paraphrase」"}}, "does not match"),
    ({"source": {"where": "§3.1"}}, "'line' is a required property"),
    ({"source": {"where": "§3.1", "line": 3}}, "'quote' is a dependency of 'line'"),
    ({"source": "§3.1: 「q」"}, "is not of type 'object'"),
])
def test_bad_entries_are_refused_naming_the_field(tmp_path, change, message):
    bad = {"doc": "rootshift", "seed": "s", "entries": [entry(**change)]}
    with pytest.raises(InputError, match=message):
        load_reference(_write(tmp_path, bad))


def test_assumption_must_name_existing_entries(tmp_path):
    asm = {"id": "a", "targets": ["rootshift_fig1"], "parameter": "p", "value": 1,
           "reason": "r", "decides": ["nope"]}
    bad = {"doc": "rootshift", "seed": "s", "entries": [entry()], "assumptions": [asm]}
    with pytest.raises(InputError, match="decides unknown entries.*nope"):
        load_reference(_write(tmp_path, bad))


def test_entry_for_a_target_not_in_the_catalog_is_refused(tmp_path):
    path = _write(tmp_path, {"doc": "rootshift", "seed": "s", "entries": [entry()]})
    assert load_reference(path, targets=["rootshift_fig1"]).entries
    with pytest.raises(InputError, match="not in the catalog.*rootshift_fig1"):
        load_reference(path, targets=["rootshift_fig2"])


def test_check_rows_report_the_deviation():
    rows = evaluate([entry(value=2.0)], {"x": 2.5})
    assert rows.loc[0, "deviation_abs"] == "0.5" and rows.loc[0, "deviation_rel"] == "0.25"
    assert rows.loc[0, "line"] == 1
    flags = evaluate([entry(value=True, compare="eq")], {"x": True})
    assert flags.loc[0, "deviation_abs"] == ""


def test_numeric_string_value_is_rejected(tmp_path):
    bad = {"doc": "rootshift", "seed": "s", "entries": [entry(value="1.0e10")]}
    with pytest.raises(InputError, match="signed exponent"):
        load_reference(_write(tmp_path, bad))


@pytest.mark.parametrize("path", sorted(REFERENCE_DIR.glob("*.yaml")), ids=lambda p: p.stem)
def test_repository_reference_files_are_valid(path):
    ref = load_reference(path)
    assert ref.doc == path.stem
    for e in ref.entries:
        assert e["target"].startswith(ref.doc + "_")
