"""The reproduction ledger: one row per figure and table of every document.

Each row has two columns computed from its check entries only:

- ``outcome``: ``reproduced`` (at least one agreement entry — table/text/claim — and every
  one passes), ``partly-reproduced`` (some pass, some are discrepancies), ``discrepancy``
  (none passes), ``computed`` (only derived entries: the document prints nothing to
  compare with), ``not-reproducible`` (experimental measurements), ``schematic``,
  ``pending`` (not built), and ``failing`` when an entry's status differs from what its
  reference expects (the check step then fails; shown on every kind of row);
- ``basis``: ``as-printed``, ``with-corrections`` (documented corrections of the source
  apply to the target) or ``with-assumptions`` (values the document does not print:
  assumptions or calibration entries of the target).

Per document the ledger also shows coverage: the checkable items found in the seed, how
many are carried as entries and how many are listed as not carried, with the reasons.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pandas as pd

from .catalog import Item
from .fileio import atomic_path, write_text
from .reference import AGREEMENT_KINDS, CHECK_COLUMNS, OK_STATUSES, Reference

LEDGER_COLUMNS = ["doc", "target", "original", "kind", "outcome", "basis", "agreement_passed",
                  "discrepancies", "derived_passed", "calibrations", "failed", "entries"]
CARRIED_KINDS = AGREEMENT_KINDS | {"calibration"}

EXPLANATION = """\
**outcome** says what the checks show: `reproduced` (every agreement entry — a printed
table cell, number or claim — passes), `partly-reproduced` (some pass, some are
discrepancies), `discrepancy` (none passes), `computed` (the document prints nothing to
compare with; only the project's own cross-checks), `not-reproducible` (experimental
data), `schematic`, `pending`, `failing` (an entry differs from its expectation).
**basis** says on what: `as-printed`, `with-corrections` (documented OCR/typesetting
corrections of the source) or `with-assumptions` (values the document does not print,
stated in the reference file with the entries each one decides). Derived entries and
calibrations are checked but never counted as agreement."""


def read_checks(path: Path) -> pd.DataFrame:
    """A check file as strings (empty cells stay empty, not NaN).

    Parameters
    ----------
    path : Path
        A ``<target>.check.csv`` file.

    Returns
    -------
    pandas.DataFrame
        One row per entry, all columns of dtype str.
    """
    return pd.read_csv(path, dtype=str, keep_default_na=False)


def outcome_of(item: Item, checks: pd.DataFrame | None) -> str:
    """The ledger outcome of an item from its checks alone (see :data:`EXPLANATION`).

    Parameters
    ----------
    item : Item
        The catalog item.
    checks : pandas.DataFrame or None
        Its check rows (:func:`read_checks`), None when it was not built.

    Returns
    -------
    str
        ``schematic``, ``failing``, ``not-reproducible``, ``pending``, ``computed``,
        ``reproduced``, ``partly-reproduced`` or ``discrepancy``.
    """
    if item.kind == "schematic":
        return "schematic"
    # A failing entry shows even on an experimental item whose simulated counterpart is
    # checked (railway Figs 6-8): the ledger must not hide what the check step rejects.
    if checks is not None and (~checks["status"].isin(OK_STATUSES)).any():
        return "failing"
    if item.kind == "experimental":
        return "not-reproducible"
    if checks is None:
        return "pending"
    agreement = checks[checks["kind"].isin(AGREEMENT_KINDS)]
    if agreement.empty:
        return "computed"
    passed = int((agreement["status"] == "pass").sum())
    if passed == len(agreement):
        return "reproduced"
    return "discrepancy" if passed == 0 else "partly-reproduced"


def basis_of(item: Item, checks: pd.DataFrame | None, reference: Reference | None) -> str:
    """The basis of an item's outcome.

    Parameters
    ----------
    item : Item
        The catalog item.
    checks : pandas.DataFrame or None
        Its check rows, None when it was not built.
    reference : Reference or None
        The reference file of its document.

    Returns
    -------
    str
        ``with-assumptions`` (a calibration entry or an assumed value), ``with-corrections``
        (a corrected equation of the source) or ``as-printed``; empty for schematics and
        items without checks.
    """
    if item.kind == "schematic" or checks is None:
        return ""
    if (checks["kind"] == "calibration").any() or (
            reference is not None and reference.assumptions_for(item.target)):
        return "with-assumptions"
    if reference is not None and reference.corrections_for(item.target):
        return "with-corrections"
    return "as-printed"


def _counts(checks: pd.DataFrame | None) -> dict[str, int]:
    if checks is None:
        return {"agreement_passed": 0, "discrepancies": 0, "derived_passed": 0,
                "calibrations": 0, "failed": 0, "entries": 0}
    agreement = checks["kind"].isin(AGREEMENT_KINDS)
    return {
        "agreement_passed": int(((checks["status"] == "pass") & agreement).sum()),
        "discrepancies": int(((checks["status"] == "discrepancy") & agreement).sum()),
        "derived_passed": int(((checks["status"] == "pass")
                               & (checks["kind"] == "derived")).sum()),
        "calibrations": int((checks["kind"] == "calibration").sum()),
        "failed": int((~checks["status"].isin(OK_STATUSES)).sum()),
        "entries": len(checks),
    }


def build_ledger(catalog: dict[str, Item], check_files: dict[str, Path],
                 references: dict[str, Reference]) -> pd.DataFrame:
    """Ledger rows for every catalog item.

    Parameters
    ----------
    catalog : dict of str to Item
        The catalog items.
    check_files : dict of str to Path
        Built target -> its check file.
    references : dict of str to Reference
        Document -> its reference file.

    Returns
    -------
    pandas.DataFrame
        One row per item, columns :data:`LEDGER_COLUMNS`.

    Raises
    ------
    ValueError
        When ``check_files`` names targets missing from the catalog.
    """
    unknown = sorted(set(check_files) - set(catalog))
    if unknown:
        raise ValueError(f"check files for targets missing from the catalog: {unknown}")
    rows = []
    for item in catalog.values():
        checks = read_checks(check_files[item.target]) if item.target in check_files else None
        rows.append({"doc": item.doc, "target": item.target, "original": item.original,
                     "kind": item.kind, "outcome": outcome_of(item, checks),
                     "basis": basis_of(item, checks, references.get(item.doc)),
                     **_counts(checks)})
    return pd.DataFrame(rows, columns=LEDGER_COLUMNS)


def coverage(reference: Reference) -> dict[str, int]:
    """Checkable items of a document: carried as entries (agreement and calibration
    kinds) plus those listed under ``not_carried``.

    Parameters
    ----------
    reference : Reference
        The reference file of the document.

    Returns
    -------
    dict of str to int
        ``checkable``, ``carried`` and ``not_carried`` counts.
    """
    carried = sum(e["kind"] in CARRIED_KINDS for e in reference.entries)
    not_carried = len(reference.not_carried)
    return {"checkable": carried + not_carried, "carried": carried, "not_carried": not_carried}


def incomplete_checks(target: str, checks: pd.DataFrame, reference: Reference) -> list[str]:
    """Why a check file is not a complete evaluation of the target's entries:
    every column present, every entry exactly once, no unknown id.

    Parameters
    ----------
    target : str
        Target name.
    checks : pandas.DataFrame
        Its check rows.
    reference : Reference
        The reference file of its document.

    Returns
    -------
    list of str
        One message per problem; empty when the check file is complete.
    """
    missing_cols = [c for c in CHECK_COLUMNS if c not in checks.columns]
    if missing_cols:
        return [f"{target}: check file lacks the columns {missing_cols}"]
    expected = [e["id"] for e in reference.for_target(target)]
    got = list(checks["id"])
    problems = []
    repeated = sorted({i for i in got if got.count(i) > 1})
    if repeated:
        problems.append(f"{target}: entries evaluated more than once: {repeated}")
    absent = [i for i in expected if i not in got]
    if absent:
        problems.append(f"{target}: check file has no row for {len(absent)} of "
                        f"{len(expected)} entries: {absent[:5]}")
    extra = sorted(set(got) - set(expected))
    if extra:
        problems.append(f"{target}: check rows for ids with no reference entry: {extra[:5]}")
    return problems


def mismatches(check_files: dict[str, Path],
               references: dict[str, Reference] | None = None) -> list[str]:
    """Entries whose outcome differs from what their reference entry expects, and (with
    ``references``) check files that do not evaluate every entry of their target once.

    Parameters
    ----------
    check_files : dict of str to Path
        Built target -> its check file.
    references : dict of str to Reference, optional
        Document -> its reference file; None skips the completeness test.

    Returns
    -------
    list of str
        One message per problem, by target; empty when everything is as expected.
    """
    problems = []
    for target, path in sorted(check_files.items()):
        checks = read_checks(path)
        if references is not None:
            doc = target.split("_", 1)[0]
            if doc not in references:
                problems.append(f"{target}: no reference file for document '{doc}'")
                continue
            problems += incomplete_checks(target, checks, references[doc])
        if "status" not in checks.columns:
            continue
        for row in checks.itertuples():
            if row.status not in OK_STATUSES:
                problems.append(f"{target}: {row.id}: {row.status} (expected {row.expected}, "
                                f"obtained {row.obtained or '-'}, tolerance {row.tolerance})")
    return problems


def _markdown_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        cells = [str(v).replace("|", "\\|").replace("\n", " ") for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def summary_line(part: pd.DataFrame) -> str:
    """Outcome counts and agreement counts of a set of ledger rows.

    Parameters
    ----------
    part : pandas.DataFrame
        Ledger rows (:func:`build_ledger`).

    Returns
    -------
    str
        One line of text.
    """
    outcomes = Counter(part["outcome"])
    return (", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
            + f" — agreement entries passed {part['agreement_passed'].sum()}, "
            f"discrepancies {part['discrepancies'].sum()}; derived entries passed "
            f"{part['derived_passed'].sum()}; calibrations {part['calibrations'].sum()}")


def coverage_line(reference: Reference) -> str:
    """One line of a document's coverage: checkable items, carried, not carried (by
    category).

    Parameters
    ----------
    reference : Reference
        The reference file of the document.

    Returns
    -------
    str
        One line of text.
    """
    cov = coverage(reference)
    reasons = Counter(item["category"] for item in reference.not_carried)
    why = ", ".join(f"{k} {v}" for k, v in sorted(reasons.items()))
    return (f"Coverage: {cov['checkable']} checkable items in the seed, {cov['carried']} "
            f"carried as entries, {cov['not_carried']} not carried" + (f" ({why})" if why else ""))


def render_markdown(ledger: pd.DataFrame, catalog: dict[str, Item],
                    check_files: dict[str, Path], references: dict[str, Reference]) -> str:
    """The human-readable ledger: summary, one table per document, then the notes
    (non-passing checks, corrections, assumptions, items not carried).

    Parameters
    ----------
    ledger : pandas.DataFrame
        The ledger rows (:func:`build_ledger`).
    catalog : dict of str to Item
        The catalog items (English captions).
    check_files : dict of str to Path
        Built target -> its check file.
    references : dict of str to Reference
        Document -> its reference file.

    Returns
    -------
    str
        Markdown text.
    """
    out = ["# Reproduction ledger", "", EXPLANATION, "", "All documents: " + summary_line(ledger),
           ""]
    for doc in dict.fromkeys(ledger["doc"]):  # catalog order
        part = ledger[ledger["doc"] == doc].copy()
        if part.empty:
            continue
        part["caption"] = [catalog[t].caption_en for t in part["target"]]
        ref = references.get(doc)
        out += [f"## {doc}", "", summary_line(part), ""]
        if ref is not None:
            out += [coverage_line(ref), ""]
        out += [_markdown_table(part.drop(columns=["doc"])), ""]
        notes = []
        for target in part["target"]:
            if target not in check_files:
                continue
            for row in read_checks(check_files[target]).itertuples():
                if row.status != "pass" and row.note:
                    notes.append(f"- `{target}` / `{row.id}` ({row.status}, {row.kind}): "
                                 f"expected {row.expected}, obtained {row.obtained}. {row.note}")
        if ref is not None:
            for corr in ref.corrections:
                notes.append(f"- correction `{corr['id']}` ({', '.join(corr['targets'])}): "
                             f"{corr['where']}: printed `{corr['printed']}` → "
                             f"`{corr['corrected']}`. {corr['reason']}")
            for asm in ref.assumptions:
                decides = asm.get("decides")
                told = ("decides " + ", ".join(f"`{d}`" for d in decides) if decides
                        else "decides no entry's outcome" if decides == [] else
                        "entries it decides: not stated")
                notes.append(f"- assumption `{asm['id']}` ({', '.join(asm['targets'])}): "
                             f"{asm['parameter']} = {asm['value']}. {asm['reason']} ({told})")
            for item in ref.not_carried:
                notes.append(f"- not carried (line {item['line']}, {item['category']}): "
                             f"「{item['quote']}」 — {item['reason']}")
        if notes:
            out += ["### Notes", ""] + notes + [""]
    return "\n".join(out)


def write_ledger(ledger: pd.DataFrame, markdown: str, csv_path: Path, md_path: Path) -> None:
    """Write the ledger table and its Markdown rendering atomically.

    Parameters
    ----------
    ledger : pandas.DataFrame
        The ledger rows.
    markdown : str
        Its rendering (:func:`render_markdown`).
    csv_path, md_path : Path
        Output files.
    """
    with atomic_path(csv_path) as tmp:
        ledger.to_csv(tmp, index=False)
    write_text(md_path, markdown)
