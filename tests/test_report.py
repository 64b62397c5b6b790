"""The report pages: data strings stay data (Snakemake renders captions with Jinja, then
reStructuredText), the caption states the ledger outcome, the front page counts outcomes
per document, subcategory names sort in the document's order and the document ledger page
is self-contained."""

from __future__ import annotations

import re

import docutils.core
import jinja2
import pandas as pd
import pytest

from servorepro.catalog import Item, load_catalog
from servorepro.report import (
    BASIS_ORDER,
    LEDGER_SUBCATEGORY,
    OUTCOME_ORDER,
    caption_rst,
    count_table,
    document_ledger_rst,
    front_page_rst,
    rst_to_html,
    subcategory,
)

INJECTIONS = ["{{ 7*191 }}", "{% for x in range(3) %}loop{% endfor %}", "{# hidden #}",
              "<script>alert(1)</script>"]


def _row(target: str) -> pd.Series:
    return pd.Series({"target": target, "doc": "rootshift", "original": "図1",
                      "kind": "computed", "outcome": "reproduced", "basis": "as-printed",
                      "agreement_passed": 1, "discrepancies": 0, "derived_passed": 2,
                      "calibrations": 0, "failed": 0, "entries": 3})


def _as_snakemake_renders(rst: str) -> str:
    text = jinja2.Template(rst).render()
    return docutils.core.publish_parts(text, writer="html")["html_body"]


def test_caption_and_assumption_strings_are_not_templates():
    item = Item(target="rootshift_fig1", doc="rootshift", original="図1",
                kind="computed", caption_ja=INJECTIONS[0], caption_en=INJECTIONS[1])
    meta = {"parameters": INJECTIONS[2], "assumptions": [f"p = {INJECTIONS[1]}"],
            "corrections": [INJECTIONS[3]]}
    html = _as_snakemake_renders(caption_rst(item, _row(item.target), meta))
    assert "1337" not in html and "looploop" not in html
    for text in INJECTIONS[:3]:
        assert text.replace("<", "&lt;").replace(">", "&gt;") in html.replace("&quot;", '"')
    assert "<script>" not in html and "&lt;script&gt;" in html
    assert "reproduced" in html


@pytest.mark.parametrize("printed, reading, shown", [
    ("第1.10図 实验值", "第1.10図 実験値", "第1.10図 実験値 (OCR: 第1.10図 实验值)"),
    ("油圧式サーボ機構の構成", "", "油圧式サーボ機構の構成"),
    ("", "", ""),
])
def test_caption_shows_the_reading_with_the_printed_ocr_beside_it(printed, reading, shown):
    """The report caption and meta.yaml (both ``Item.caption_ja_read``) show the corrected
    reading first and the caption as the seed prints it beside it."""
    item = Item(target="hirai_fig1_10", doc="hirai", original="第1.10図", kind="experimental",
                caption_ja=printed, reading_ja=reading, caption_en="Amplitude")
    assert item.caption_ja_read == shown
    first = caption_rst(item, _row(item.target), None).splitlines()[0]
    assert first == f"**第1.10図** {shown}"


def test_front_page_strings_are_not_templates():
    ledger = pd.DataFrame([_row("rootshift_fig1")]).assign(doc=INJECTIONS[0])
    html = _as_snakemake_renders(front_page_rst(ledger))
    assert INJECTIONS[0] in html and "1337" not in html


def test_front_page_counts_per_document():
    rows = [_row("rootshift_fig1"), _row("rootshift_fig2").replace("reproduced", "pending"),
            _row("hirai_fig1_6")]
    ledger = pd.DataFrame(rows)
    ledger.loc[2, "doc"] = "hirai"
    ledger.loc[1, "basis"] = ""
    table = count_table(ledger, "outcome", OUTCOME_ORDER, always=("failing",))
    assert list(table.columns) == ["document", "reproduced", "pending", "failing"]
    assert table.set_index("document").to_dict("index") == {
        "rootshift": {"reproduced": 1, "pending": 1, "failing": 0},
        "hirai": {"reproduced": 1, "pending": 0, "failing": 0},
        "all": {"reproduced": 2, "pending": 1, "failing": 0}}
    basis = count_table(ledger, "basis", BASIS_ORDER).set_index("document")
    assert basis.loc["all", "as-printed"] == 2 and list(basis.columns) == ["as-printed"]
    html = _as_snakemake_renders(front_page_rst(ledger))
    assert "How to read it" in html and html.count("<tr>") == 2 * (1 + 3)


def _item(target: str, kind: str = "computed") -> Item:
    return Item(target=target, doc=target.split("_", 1)[0], original="", kind=kind,
                caption_ja="", caption_en="")


@pytest.mark.parametrize("target, kind, expected", [
    ("hirai_fig1_6", "computed", "Fig 01.06"),
    ("hirai_fig1_10", "experimental", "Fig 01.10"),
    ("rootshift_fig3", "computed", "Fig 03"),
    ("railway_table2", "table", "Table 02"),
    ("hirai_table_appendix", "table", "Table appendix"),
    ("hydraulic_text_values", "text", "Text values"),
    ("rootshift_basin", "extra", "Extra basin"),
    ("sensitivity_transient", "computed", "Fig transient"),
])
def test_subcategory_names_are_short(target, kind, expected):
    assert subcategory(_item(target, kind)) == expected


def test_report_order_is_the_document_order_and_the_ledger_comes_first():
    """The report sorts subcategory names as text: the catalog's numbered figures of each
    document keep their numeric order, and the document ledger precedes them all."""
    catalog = load_catalog()
    for doc in {item.doc for item in catalog.values()}:
        items = [i for i in catalog.values() if i.doc == doc and i.build]
        names = [subcategory(i) for i in items]
        assert len(set(names)) == len(names), names
        numbered = [i for i in items if re.fullmatch(rf"{doc}_(fig|table)\d+(_\d+)*", i.target)]
        as_text = sorted(numbered, key=lambda i: subcategory(i).casefold())
        as_numbers = sorted(numbered, key=lambda i: (subcategory(i).split()[0],
                                                     [int(n) for n in re.findall(r"\d+",
                                                                                 i.target)]))
        assert as_text == as_numbers
        assert min([LEDGER_SUBCATEGORY, *names], key=str.casefold) == LEDGER_SUBCATEGORY


def test_document_ledger_page_is_literal_and_self_contained():
    item = Item(target="rootshift_fig1", doc="rootshift", original="図1", kind="computed",
                caption_ja="", caption_en=INJECTIONS[3] + " {{ x }} *a* `b`")
    ledger = pd.DataFrame([_row(item.target)])
    rst = document_ledger_rst("rootshift", ledger, {item.target: item},
                              {"rootshift": {"title_en": "Root shifting", "title_ja": "根"}},
                              {}, None)
    html = rst_to_html(rst)
    assert "<script>" not in html and "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "{{ x }} *a* `b`" in html and "Root shifting" in html and "reproduced" in html
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", html)
    assert "<link" not in html
