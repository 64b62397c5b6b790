"""The reproduction ledger: one row per figure and table of every document.

Status of a row (PIPELINE.md): ``schematic`` and ``not-reproducible`` come from the
catalog kind, except that ``failing`` (an entry's outcome differs from what the reference
expects) overrides ``not-reproducible`` when an experimental item's simulated counterpart
is checked; ``pending`` means no target has been built; otherwise the checks decide:
``failing``, ``discrepancy``
(an expected discrepancy is recorded), ``assumed-parameters``, ``reproduced-with-corrections``
or ``reproduced``; ``unchecked`` is a built target with no reference entries, ``extra`` a
target beyond the paper (its checks still count for the check step).
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pandas as pd

from .catalog import DOCS, Item
from .fileio import atomic_path, write_text
from .reference import AGREEMENT_KINDS, OK_STATUSES, Reference

LEDGER_COLUMNS = ["doc", "target", "original", "kind", "status", "entries", "passed",
                  "failed", "expected_discrepancies"]


def _status(item: Item, checks: pd.DataFrame | None, reference: Reference | None) -> str:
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
    if item.kind == "extra":
        return "extra"
    if len(checks) == 0:
        return "unchecked"
    if (checks["status"] == "discrepancy").any():
        return "discrepancy"
    if reference is not None and reference.assumptions_for(item.target):
        return "assumed-parameters"
    if reference is not None and reference.corrections_for(item.target):
        return "reproduced-with-corrections"
    return "reproduced"


def build_ledger(catalog: dict[str, Item], check_files: dict[str, Path],
                 references: dict[str, Reference]) -> pd.DataFrame:
    """Ledger rows for every catalog item; ``check_files`` maps built targets to checks."""
    unknown = sorted(set(check_files) - set(catalog))
    if unknown:
        raise ValueError(f"check files for targets missing from the catalog: {unknown}")
    rows = []
    for item in catalog.values():
        checks = pd.read_csv(check_files[item.target], dtype=str, keep_default_na=False) \
            if item.target in check_files else None
        status = _status(item, checks, references.get(item.doc))
        if checks is None:
            counts = {"entries": 0, "passed": 0, "failed": 0, "expected_discrepancies": 0}
        else:
            agreement = checks["kind"].isin(AGREEMENT_KINDS)
            counts = {
                "entries": len(checks),
                "passed": int(((checks["status"] == "pass") & agreement).sum()),
                "failed": int((~checks["status"].isin(OK_STATUSES)).sum()),
                "expected_discrepancies": int((checks["status"] == "discrepancy").sum()),
            }
        rows.append({"doc": item.doc, "target": item.target, "original": item.original,
                     "kind": item.kind, "status": status, **counts})
    return pd.DataFrame(rows, columns=LEDGER_COLUMNS)


def mismatches(check_files: dict[str, Path]) -> list[str]:
    """Entries whose outcome differs from what their reference entry expects."""
    problems = []
    for target, path in sorted(check_files.items()):
        checks = pd.read_csv(path, dtype=str, keep_default_na=False)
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


def render_markdown(ledger: pd.DataFrame, catalog: dict[str, Item],
                    check_files: dict[str, Path], references: dict[str, Reference]) -> str:
    """The human-readable ledger: summary, one table per document, then the notes."""
    out = ["# Reproduction ledger", ""]
    totals = Counter(ledger["status"])
    out.append("Status counts: " + ", ".join(f"{k} {v}" for k, v in sorted(totals.items())))
    out.append("")
    for doc in DOCS:
        part = ledger[ledger["doc"] == doc].copy()
        if part.empty:
            continue
        part["caption"] = [catalog[t].caption_en for t in part["target"]]
        counts = Counter(part["status"])
        out += [f"## {doc}", "",
                ", ".join(f"{k} {v}" for k, v in sorted(counts.items())), "",
                _markdown_table(part.drop(columns=["doc"])), ""]
        notes = []
        for target in part["target"]:
            if target not in check_files:
                continue
            checks = pd.read_csv(check_files[target], dtype=str, keep_default_na=False)
            for row in checks.itertuples():
                if row.status != "pass" and row.note:
                    notes.append(f"- `{target}` / `{row.id}` ({row.status}): expected "
                                 f"{row.expected}, obtained {row.obtained}. {row.note}")
        ref = references.get(doc)
        if ref is not None:
            for corr in ref.corrections:
                notes.append(f"- correction `{corr['id']}` ({', '.join(corr['targets'])}): "
                             f"{corr['where']}: printed `{corr['printed']}` → "
                             f"`{corr['corrected']}`. {corr['reason']}")
            for asm in ref.assumptions:
                notes.append(f"- assumption `{asm['id']}` ({', '.join(asm['targets'])}): "
                             f"{asm['parameter']} = {asm['value']}. {asm['reason']}")
        if notes:
            out += ["### Notes", ""] + notes + [""]
    return "\n".join(out)


def write_ledger(ledger: pd.DataFrame, markdown: str, csv_path: Path, md_path: Path) -> None:
    with atomic_path(csv_path) as tmp:
        ledger.to_csv(tmp, index=False)
    write_text(md_path, markdown)
