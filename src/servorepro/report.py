"""Pages of the Snakemake HTML report: the ledger as the front page, one caption per figure.

``snakemake --report`` renders the reStructuredText written here: the workflow description
(the ledger table, grouped by document) and, for each built target, a caption with the
original figure number, the Japanese caption and its translation, the parameters used and
the ledger status.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from .catalog import Item
from .fileio import load_yaml, write_text
from .ledger import EXPLANATION

_SPECIAL = str.maketrans({c: "\\" + c for c in "*`|_\\[]<>"})


def jinja_escape(text: str) -> str:
    """Make ``text`` inert for Jinja: Snakemake renders every caption and the front page
    as a Jinja template, so a ``{{ ... }}`` or ``{% ... %}`` in a reference or catalog
    string would run. Every ``{`` becomes an expression that prints ``{``."""
    return str(text).replace("{", "{{ '{' }}")


def rst_escape(text: str) -> str:
    """Data string -> reStructuredText that shows it literally (and inert for Jinja)."""
    return jinja_escape(str(text).translate(_SPECIAL))


def _literal(text: str) -> str:
    return "::\n\n    " + jinja_escape(text).replace("\n", "\n    ") + "\n"


def caption_rst(item: Item, row: pd.Series, meta: dict | None) -> str:
    """Caption of one figure in the report."""
    lines = [f"**{rst_escape(item.original)}** {rst_escape(item.caption_ja)}", "",
             rst_escape(item.caption_en), "",
             f"Outcome: **{row['outcome']}** ({row['basis'] or 'n/a'}) — "
             f"{row['entries']} reference entries: {row['agreement_passed']} agreement "
             f"entries passed, {row['discrepancies']} discrepancies, "
             f"{row['derived_passed']} derived cross-checks passed, "
             f"{row['calibrations']} calibrations, {row['failed']} failed "
             f"(target ``{rst_escape(item.target)}``).", ""]
    if meta and meta.get("parameters"):
        lines += ["Parameters" + _literal(meta["parameters"])]
    if meta and meta.get("assumptions"):
        lines += ["Assumed (not printed in the document)"
                  + _literal("\n".join(meta["assumptions"]))]
    if meta and meta.get("corrections"):
        lines += ["Corrections of the source applied" + _literal(", ".join(meta["corrections"]))]
    return "\n".join(lines) + "\n"


def _table(df: pd.DataFrame) -> str:
    """A reStructuredText list-table (robust to any cell content)."""
    lines = [".. list-table::", "   :header-rows: 1", ""]
    for i, row in enumerate([list(df.columns)] + df.astype(str).values.tolist()):
        for j, cell in enumerate(row):
            text = rst_escape(cell) if i else f"**{rst_escape(cell)}**"
            lines.append(f"   {'* -' if j == 0 else '  -'} {text}")
    return "\n".join(lines) + "\n"


def front_page_rst(ledger: pd.DataFrame, catalog: dict[str, Item],
                   titles: dict[str, dict]) -> str:
    """The report's front page: what the pipeline does, then the ledger per document."""
    counts = ledger["outcome"].value_counts().sort_index()
    out = ["Reproduction of five classic Japanese control-engineering reports (1962–1996).",
           "Every figure and table of every document has a row in the ledger below; the",
           "figures built so far are under *Results*, grouped by document, each captioned",
           "with its original number, the Japanese caption, an English translation, the",
           "parameters used and its outcome.", "",
           rst_escape(EXPLANATION.replace("**", "").replace("`", "")), "",
           "Outcome counts: " + ", ".join(f"{k} {v}" for k, v in counts.items()), ""]
    for doc in dict.fromkeys(ledger["doc"]):  # catalog order
        part = ledger[ledger["doc"] == doc]
        if part.empty:
            continue
        meta = titles.get(doc, {})
        title = f"{doc}: {meta.get('title_ja', '')} — {meta.get('title_en', '')}"
        out += [rst_escape(title), "-" * max(8, 2 * len(title)), ""]
        table = part.drop(columns=["doc"]).assign(
            caption=[catalog[t].caption_en for t in part["target"]])
        out += [_table(table), ""]
    return "\n".join(out)


def write_report_pages(ledger: pd.DataFrame, catalog: dict[str, Item], titles: dict[str, dict],
                       check_files: dict[str, Path], out_dir: Path) -> None:
    """Write ``workflow.rst`` (front page) and ``<target>.rst`` for every built target."""
    write_text(out_dir / "workflow.rst", front_page_rst(ledger, catalog, titles))
    rows = ledger.set_index("target")
    for target, check in check_files.items():
        meta_path = Path(str(check).replace(".check.csv", ".meta.yaml"))
        meta = load_yaml(meta_path) if meta_path.exists() else None
        write_text(out_dir / f"{target}.rst", caption_rst(catalog[target], rows.loc[target], meta))
