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


def test_statuses_from_checks_and_catalog(tmp_path):
    names = ["rootshift_a", "rootshift_b", "rootshift_c", "rootshift_d", "rootshift_e",
             "rootshift_f", "rootshift_g", "rootshift_h", "rootshift_i"]
    catalog = {n: _item(n) for n in names}
    catalog["rootshift_f"] = _item("rootshift_f", "schematic")
    catalog["rootshift_g"] = _item("rootshift_g", "experimental")
    catalog["rootshift_h"] = _item("rootshift_h", "experimental")
    ref = Reference(doc="rootshift", entries=[], path=tmp_path,
                    corrections=[{"id": "c", "targets": ["rootshift_c"], "where": "eq 1",
                                  "printed": "x", "corrected": "y", "reason": "ocr"}],
                    assumptions=[{"id": "a", "targets": ["rootshift_d"], "parameter": "p",
                                  "value": 1, "reason": "not printed"}])
    files = {
        "rootshift_a": _checks(tmp_path, "a", ["pass", "pass"], ["text", "calibration"]),
        "rootshift_b": _checks(tmp_path, "b", ["pass", "discrepancy"]),
        "rootshift_c": _checks(tmp_path, "c", ["pass"]),
        "rootshift_d": _checks(tmp_path, "d", ["pass"]),
        # experimental items with a checked simulated counterpart
        "rootshift_g": _checks(tmp_path, "g", ["pass", "discrepancy"]),
        "rootshift_h": _checks(tmp_path, "h", ["pass", "fail"]),
        "rootshift_i": _checks(tmp_path, "i", ["unexpected-pass"]),
    }
    ledger = build_ledger(catalog, files, {"rootshift": ref}).set_index("target")
    assert ledger.loc["rootshift_a", "status"] == "reproduced"
    assert ledger.loc["rootshift_a", "passed"] == 1  # calibration never counts as agreement
    assert ledger.loc["rootshift_b", "status"] == "discrepancy"
    assert ledger.loc["rootshift_b", "expected_discrepancies"] == 1
    assert ledger.loc["rootshift_c", "status"] == "reproduced-with-corrections"
    assert ledger.loc["rootshift_d", "status"] == "assumed-parameters"
    assert ledger.loc["rootshift_e", "status"] == "pending"
    assert ledger.loc["rootshift_f", "status"] == "schematic"
    assert ledger.loc["rootshift_g", "status"] == "not-reproducible"
    assert ledger.loc["rootshift_h", "status"] == "failing"   # not hidden by the kind
    assert ledger.loc["rootshift_i", "status"] == "failing"
    md = render_markdown(ledger.reset_index(), catalog, files, {"rootshift": ref})
    assert "rootshift_e" in md and "| pending |" in md


def test_mismatches_flag_fail_missing_and_unexpected_pass(tmp_path):
    files = {"rootshift_a": _checks(tmp_path, "a", ["pass", "discrepancy"]),
             "rootshift_b": _checks(tmp_path, "b", ["fail", "unexpected-pass", "missing"])}
    problems = mismatches(files)
    assert len(problems) == 3 and all(p.startswith("rootshift_b") for p in problems)
    ledger = build_ledger({n: _item(n) for n in files}, files, {})
    assert ledger.set_index("target").loc["rootshift_b", "status"] == "failing"


def test_repository_catalog_has_every_document():
    catalog = load_catalog()
    docs = {item.doc for item in catalog.values()}
    assert docs == {"hydraulic", "hirai", "rootshift", "sensitivity", "railway"}
