"""The report pages: data strings stay data (Snakemake renders captions with Jinja, then
reStructuredText), and the caption states the ledger outcome."""

from __future__ import annotations

import docutils.core
import jinja2
import pandas as pd

from servorepro.catalog import Item
from servorepro.report import caption_rst, front_page_rst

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


def test_front_page_strings_are_not_templates():
    item = Item(target="rootshift_fig1", doc="rootshift", original="図1", kind="computed",
                caption_ja="", caption_en=INJECTIONS[0])
    ledger = pd.DataFrame([_row(item.target)])
    titles = {"rootshift": {"title_ja": INJECTIONS[1], "title_en": "t"}}
    html = _as_snakemake_renders(front_page_rst(ledger, {item.target: item}, titles))
    assert INJECTIONS[0] in html and "1337" not in html and "looploop" not in html
