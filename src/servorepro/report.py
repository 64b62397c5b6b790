"""Pages of the Snakemake HTML report: a short front page, one ledger page per document and
one caption per figure.

``snakemake --report`` renders the reStructuredText front page and captions written here
(through Jinja, then docutils). Each document is one report category (its key); inside it
the *Document ledger* (an HTML page: every figure and table of the document, its outcome,
the notes on discrepancies, corrections and assumptions) and one subcategory per built
target (``Fig 01.06``: zero-padded so that the report's text sort is the numeric order)
holding the figure, its data and its reference checks, each reported by the rule that
built it.
"""

from __future__ import annotations

import re
from pathlib import Path

import docutils.core
import pandas as pd

from .catalog import Item
from .fileio import load_yaml, write_text
from .ledger import EXPLANATION, coverage_line, render_markdown, summary_line
from .reference import Reference

_SPECIAL = str.maketrans({c: "\\" + c for c in "*`|_\\[]<>"})

# Subcategory of the document ledger; it sorts before every target's subcategory, whose
# names start with a word of _KIND_WORDS.
LEDGER_SUBCATEGORY = "Document ledger"
_KIND_WORDS = {"computed": "Fig", "experimental": "Fig", "table": "Table", "text": "Text",
               "extra": "Extra", "schematic": "Fig"}

# Label of each reported output of a target (output key -> label); the report sorts a
# subcategory's rows by label, so the numbers put the figure first.
FILE_LABELS = {"png": "1 figure", "csv": "2 data (CSV)", "check_csv": "3 reference checks (CSV)"}


def jinja_escape(text: str) -> str:
    """Make ``text`` inert for Jinja: Snakemake renders every caption and the front page
    as a Jinja template, so a ``{{ ... }}`` or ``{% ... %}`` in a reference or catalog
    string would run. Every ``{`` becomes an expression that prints ``{``.

    Parameters
    ----------
    text : str
        A data string (converted with ``str``).

    Returns
    -------
    str
        The escaped text.
    """
    return str(text).replace("{", "{{ '{' }}")


def rst_text(text: str) -> str:
    """Data string -> reStructuredText that shows it literally.

    Parameters
    ----------
    text : str
        A data string (converted with ``str``).

    Returns
    -------
    str
        The text with reStructuredText markup characters backslash-escaped.
    """
    return str(text).translate(_SPECIAL)


def rst_escape(text: str) -> str:
    """Data string -> reStructuredText that shows it literally (and inert for Jinja).

    Parameters
    ----------
    text : str
        A data string (converted with ``str``).

    Returns
    -------
    str
        :func:`rst_text`, then :func:`jinja_escape`.
    """
    return jinja_escape(rst_text(text))


def _literal(text: str) -> str:
    return "::\n\n    " + jinja_escape(text).replace("\n", "\n    ") + "\n"


def subcategory(item: Item) -> str:
    """Short report subcategory of a target, sorting in document order as text.

    Parameters
    ----------
    item : Item
        The catalog item.

    Returns
    -------
    str
        ``Fig 01.06`` for ``<doc>_fig1_6``, ``Table 02`` for ``<doc>_table2``; otherwise
        the kind's word and the rest of the target name (``Extra basin``, ``Text values``).
    """
    word = _KIND_WORDS.get(item.kind, item.kind.capitalize())
    stem = item.target.removeprefix(item.doc + "_")
    numbered = re.fullmatch(r"(?:fig|table)(\d+(?:_\d+)*)", stem)
    if numbered:
        return f"{word} " + ".".join(f"{int(n):02d}" for n in numbered.group(1).split("_"))
    return f"{word} " + re.sub(r"^(?:fig|table|text)_", "", stem).replace("_", " ")


def caption_rst(item: Item, row: pd.Series, meta: dict | None) -> str:
    """Caption of one figure in the report: number, captions, outcome counts, and the
    parameters, assumptions and corrections of its ``meta.yaml``.

    Parameters
    ----------
    item : Item
        The catalog item.
    row : pandas.Series
        Its ledger row.
    meta : dict or None
        Its parsed ``<target>.meta.yaml`` (None: not there).

    Returns
    -------
    str
        reStructuredText (Jinja-inert).
    """
    lines = [f"**{rst_escape(item.original)}** {rst_escape(item.caption_ja_read)}", "",
             rst_escape(item.caption_en), "",
             f"Outcome: **{row['outcome']}** ({row['basis'] or 'n/a'}) — "
             f"{row['entries']} reference entries: {row['agreement_passed']} agreement "
             f"entries passed, {row['discrepancies']} discrepancies, "
             f"{row['derived_passed']} derived cross-checks passed, "
             f"{row['calibrations']} calibrations, {row['failed']} failed "
             f"(target ``{jinja_escape(item.target)}``).", ""]
    if meta and meta.get("parameters"):
        lines += ["Parameters" + _literal(meta["parameters"])]
    if meta and meta.get("assumptions"):
        lines += ["Assumed (not printed in the document)"
                  + _literal("\n".join(meta["assumptions"]))]
    if meta and meta.get("corrections"):
        lines += ["Corrections of the source applied" + _literal(", ".join(meta["corrections"]))]
    return "\n".join(lines) + "\n"


def _table(df: pd.DataFrame, escape=rst_escape) -> str:
    """A reStructuredText list-table (robust to any cell content)."""
    lines = [".. list-table::", "   :header-rows: 1", ""]
    for i, row in enumerate([list(df.columns)] + df.astype(str).values.tolist()):
        for j, cell in enumerate(row):
            text = escape(cell) if i else f"**{escape(cell)}**"
            lines.append(f"   {'* -' if j == 0 else '  -'} {text}")
    return "\n".join(lines) + "\n"


OUTCOME_ORDER = ["reproduced", "partly-reproduced", "discrepancy", "computed",
                 "not-reproducible", "schematic", "pending", "failing"]
BASIS_ORDER = ["as-printed", "with-corrections", "with-assumptions"]


def count_table(ledger: pd.DataFrame, column: str, order: list[str],
                always: tuple[str, ...] = ()) -> pd.DataFrame:
    """Counts of ``column`` per document (rows in catalog order, then ``all``).

    Parameters
    ----------
    ledger : pandas.DataFrame
        The ledger (columns ``doc`` and ``column``).
    column : str
        ``outcome`` or ``basis``; empty values are not counted.
    order : list of str
        Column order; values outside it follow in sorted order.
    always : tuple of str
        Values shown even with no occurrence (``failing``).

    Returns
    -------
    pandas.DataFrame
        Columns ``document``, then one per value that occurs (or is in ``always``).
    """
    values = ledger[column].fillna("").astype(str)
    present = set(values) - {""} | set(always)
    columns = [v for v in order if v in present] + sorted(present - set(order))
    rows = []
    for doc in [*dict.fromkeys(ledger["doc"]), "all"]:
        part = values if doc == "all" else values[ledger["doc"] == doc]
        rows.append({"document": doc, **{v: int((part == v).sum()) for v in columns}})
    return pd.DataFrame(rows, columns=["document", *columns])


def front_page_rst(ledger: pd.DataFrame) -> str:
    """The report's front page: what this is, the counts per document, how to read it.

    Short enough to fit one screen beside the rule graph; the titles, the tables and the
    notes are on the document ledger pages.

    Parameters
    ----------
    ledger : pandas.DataFrame
        The ledger rows.

    Returns
    -------
    str
        reStructuredText.
    """
    return "\n".join([
        "**Reproduction of five Japanese control-engineering reports (1962–1996).** Every "
        "figure and table is recomputed from the document's equations and parameters; every "
        "printed value carried as a reference entry is checked against the computation.", "",
        "**Outcome** of each figure and table:", "",
        _table(count_table(ledger, "outcome", OUTCOME_ORDER, always=("failing",))), "",
        "**Basis** of the built ones:", "",
        _table(count_table(ledger, "basis", BASIS_ORDER)), "",
        "**How to read it.** Under *Results* each document has its *Document ledger* (every "
        "figure and table, its outcome, what the words mean, the notes on discrepancies, "
        "corrections and assumptions) and one folder per built figure or table in the "
        "document's order (*Fig 01.06* is Fig. 1.6) with the figure, its data and its "
        "reference checks. The eye button opens a file, the (i) button shows its caption "
        "(outcome, parameters, assumptions) and the rule that made it.", ""])


def document_ledger_rst(doc: str, ledger: pd.DataFrame, catalog: dict[str, Item],
                        titles: dict[str, dict], check_files: dict[str, Path],
                        reference: Reference | None) -> str:
    """One document's ledger page: summary, coverage, the table and the notes.

    Parameters
    ----------
    doc : str
        Document id.
    ledger : pandas.DataFrame
        The ledger rows (all documents; the page takes those of ``doc``).
    catalog : dict of str to Item
        The catalog items.
    titles : dict of str to dict
        Document -> its ``title_en``, ``title_ja`` (the catalog's documents section).
    check_files : dict of str to Path
        Built target -> its check file.
    reference : Reference or None
        The reference file of ``doc``.

    Returns
    -------
    str
        reStructuredText.
    """
    part = ledger[ledger["doc"] == doc]
    meta = titles.get(doc, {})
    title = f"{doc}: {meta.get('title_en', '')}"
    out = [rst_text(title), "=" * (2 * len(title)), "", rst_text(meta.get("title_ja", "")), "",
           rst_text(summary_line(part)), ""]
    if reference is not None:
        out += [rst_text(coverage_line(reference)), ""]
    out += [EXPLANATION.replace("`", "``"), ""]
    table = part.drop(columns=["doc"])
    table.insert(2, "caption", [catalog[t].caption_en for t in part["target"]])
    out += [_table(table, rst_text), ""]
    markdown = render_markdown(part, catalog, check_files,
                               {doc: reference} if reference is not None else {})
    notes = markdown.split("### Notes\n", 1)
    if len(notes) == 2:
        out += ["Notes", "-----", ""]
        out += [f"- {rst_text(line[2:])}" for line in notes[1].splitlines()
                if line.startswith("- ")]
    return "\n".join(out) + "\n"


# The ledger table is wider than docutils' default page; the caption column needs room.
_LEDGER_STYLE = ("<style>main { max-width: none; } table { font-size: 90%; } "
                 "td:nth-child(3) { min-width: 18em; }</style>\n")


def rst_to_html(rst: str) -> str:
    """A standalone HTML page (stylesheets embedded, no external resources).

    Parameters
    ----------
    rst : str
        reStructuredText.

    Returns
    -------
    str
        The HTML page, with a wider layout for the ledger table.
    """
    html = docutils.core.publish_string(
        rst, writer="html5",
        settings_overrides={"embed_stylesheet": True, "output_encoding": "unicode",
                            "halt_level": 3})
    return html.replace("</head>", _LEDGER_STYLE + "</head>", 1)


def write_report_pages(ledger: pd.DataFrame, catalog: dict[str, Item], titles: dict[str, dict],
                       check_files: dict[str, Path], references: dict[str, Reference],
                       out_dir: Path) -> None:
    """Write ``workflow.rst`` (front page), ``<doc>.ledger.html`` for every document and
    ``<target>.rst`` (caption) for every built target into ``out_dir``.

    Parameters
    ----------
    ledger : pandas.DataFrame
        The ledger rows.
    catalog : dict of str to Item
        The catalog items.
    titles : dict of str to dict
        Document -> its titles (the catalog's documents section).
    check_files : dict of str to Path
        Built target -> its check file (its ``meta.yaml`` is read beside it).
    references : dict of str to Reference
        Document -> its reference file.
    out_dir : Path
        Output folder.
    """
    write_text(out_dir / "workflow.rst", front_page_rst(ledger))
    for doc in dict.fromkeys(ledger["doc"]):
        rst = document_ledger_rst(doc, ledger, catalog, titles, check_files,
                                  references.get(doc))
        write_text(out_dir / f"{doc}.ledger.html", rst_to_html(rst))
    rows = ledger.set_index("target")
    for target, check in check_files.items():
        meta_path = Path(str(check).replace(".check.csv", ".meta.yaml"))
        meta = load_yaml(meta_path) if meta_path.exists() else None
        write_text(out_dir / f"{target}.rst", caption_rst(catalog[target], rows.loc[target], meta))
