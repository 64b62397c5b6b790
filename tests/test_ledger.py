"""The ledger and the check step: statuses, counts and mismatch detection."""

from __future__ import annotations

import pandas as pd

from servorepro.catalog import Item, load_catalog
from servorepro.ledger import build_ledger, mismatches, render_markdown
from servorepro.reference import CHECK_COLUMNS, Reference


def _checks(tmp_path, name, statuses, kinds=None):
    kinds = kinds or ["text"] * len(statuses)
    rows = [{"id": f"e{i}", "expected": "1", "obtained": "1", "tolerance": "abs 1",
             "status": s, "note": "", "kind": k, "expect": "pass"}
            for i, (s, k) in enumerate(zip(statuses, kinds, strict=True))]
    path = tmp_path / f"{name}.check.csv"
    pd.DataFrame(rows, columns=CHECK_COLUMNS).to_csv(path, index=False)
    return path


def _item(target, kind="computed"):
    return Item(target=target, doc="rootshift", original="図", kind=kind, caption_ja="",
                caption_en="c")


def test_outcome_and_basis_from_checks_and_catalog(tmp_path):
    names = ["rootshift_a", "rootshift_b", "rootshift_c", "rootshift_d", "rootshift_e",
             "rootshift_f", "rootshift_g", "rootshift_h", "rootshift_i", "rootshift_j",
             "rootshift_k", "rootshift_l"]
    catalog = {n: _item(n) for n in names}
    catalog["rootshift_f"] = _item("rootshift_f", "schematic")
    catalog["rootshift_g"] = _item("rootshift_g", "experimental")
    catalog["rootshift_h"] = _item("rootshift_h", "experimental")
    ref = Reference(doc="rootshift", entries=[], path=tmp_path,
                    corrections=[{"id": "c", "targets": ["rootshift_c"], "where": "eq 1",
                                  "printed": "x", "corrected": "y", "reason": "ocr"}],
                    assumptions=[{"id": "a", "targets": ["rootshift_d"], "parameter": "p",
                                  "value": 1, "reason": "not printed", "decides": ["e0"]}])
    files = {
        "rootshift_a": _checks(tmp_path, "a", ["pass", "pass"], ["text", "calibration"]),
        "rootshift_b": _checks(tmp_path, "b", ["pass", "discrepancy"]),
        "rootshift_c": _checks(tmp_path, "c", ["pass"]),
        "rootshift_d": _checks(tmp_path, "d", ["pass"]),
        # experimental items with a checked simulated counterpart
        "rootshift_g": _checks(tmp_path, "g", ["pass", "discrepancy"]),
        "rootshift_h": _checks(tmp_path, "h", ["pass", "fail"]),
        "rootshift_i": _checks(tmp_path, "i", ["unexpected-pass"]),
        # only derived entries: nothing printed to compare with
        "rootshift_j": _checks(tmp_path, "j", ["pass", "pass"], ["derived", "derived"]),
        # a passing derived entry never makes a row reproduced
        "rootshift_k": _checks(tmp_path, "k", ["pass", "discrepancy"], ["derived", "claim"]),
        "rootshift_l": _checks(tmp_path, "l", ["pass", "pass"], ["text", "derived"]),
    }
    ledger = build_ledger(catalog, files, {"rootshift": ref}).set_index("target")
    row = ledger.loc["rootshift_a"]
    assert (row.outcome, row.basis) == ("reproduced", "with-assumptions")  # calibration
    assert row.agreement_passed == 1 and row.calibrations == 1
    assert ledger.loc["rootshift_b", "outcome"] == "partly-reproduced"
    assert ledger.loc["rootshift_b", "discrepancies"] == 1
    assert tuple(ledger.loc["rootshift_c", ["outcome", "basis"]]) == (
        "reproduced", "with-corrections")
    assert tuple(ledger.loc["rootshift_d", ["outcome", "basis"]]) == (
        "reproduced", "with-assumptions")
    assert ledger.loc["rootshift_e", "outcome"] == "pending"
    assert ledger.loc["rootshift_f", "outcome"] == "schematic"
    assert ledger.loc["rootshift_g", "outcome"] == "not-reproducible"
    assert ledger.loc["rootshift_h", "outcome"] == "failing"   # not hidden by the kind
    assert ledger.loc["rootshift_i", "outcome"] == "failing"
    assert ledger.loc["rootshift_j", "outcome"] == "computed"
    assert ledger.loc["rootshift_j", "derived_passed"] == 2
    assert ledger.loc["rootshift_k", "outcome"] == "discrepancy"
    assert tuple(ledger.loc["rootshift_l", ["outcome", "basis"]]) == (
        "reproduced", "as-printed")
    md = render_markdown(ledger.reset_index(), catalog, files, {"rootshift": ref})
    assert "rootshift_e" in md and "| pending |" in md
    assert "decides `e0`" in md


def test_mismatches_flag_fail_missing_and_unexpected_pass(tmp_path):
    files = {"rootshift_a": _checks(tmp_path, "a", ["pass", "discrepancy"]),
             "rootshift_b": _checks(tmp_path, "b", ["fail", "unexpected-pass", "missing"])}
    problems = mismatches(files)
    assert len(problems) == 3 and all(p.startswith("rootshift_b") for p in problems)
    ledger = build_ledger({n: _item(n) for n in files}, files, {})
    assert ledger.set_index("target").loc["rootshift_b", "outcome"] == "failing"


def _reference(tmp_path, ids):
    entries = [{"id": i, "target": "rootshift_a", "kind": "text", "source": {"where": "x"}}
               for i in ids]
    return {"rootshift": Reference(doc="rootshift", entries=entries, corrections=[],
                                   assumptions=[], path=tmp_path)}


def test_gate_refuses_truncated_header_only_and_duplicated_check_files(tmp_path):
    refs = _reference(tmp_path, ["e0", "e1"])
    complete = {"rootshift_a": _checks(tmp_path, "a", ["pass", "pass"])}
    assert mismatches(complete, refs) == []
    truncated = {"rootshift_a": _checks(tmp_path, "t", ["pass"])}
    assert "no row for 1 of 2 entries" in mismatches(truncated, refs)[0]
    header_only = {"rootshift_a": _checks(tmp_path, "h", [])}
    assert "no row for 2 of 2 entries" in mismatches(header_only, refs)[0]
    empty = tmp_path / "empty.check.csv"
    empty.write_text("id,status\n")
    assert "lacks the columns" in mismatches({"rootshift_a": empty}, refs)[0]
    dup = tmp_path / "dup.check.csv"
    rows = pd.read_csv(complete["rootshift_a"])
    pd.concat([rows, rows.iloc[:1]]).to_csv(dup, index=False)
    assert "more than once" in mismatches({"rootshift_a": dup}, refs)[0]
    unknown = _reference(tmp_path, ["e0"])
    assert "no reference entry" in mismatches(complete, unknown)[0]


def test_repository_catalog_has_every_document():
    catalog = load_catalog()
    docs = {item.doc for item in catalog.values()}
    assert docs == {"hydraulic", "hirai", "rootshift", "sensitivity", "railway"}
