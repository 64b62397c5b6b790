"""Digitized reference data and the comparison of obtained values against it.

A reference file (``config/reference/<doc>.yaml``) holds one entry per printed number,
table cell or claim. Each entry says what it expects: ``expect: pass`` (the default) or
``expect: discrepancy`` (a printed value that is known not to reproduce, with its
explanation). :func:`evaluate` turns obtained values into check rows whose ``status`` is

- ``pass`` / ``fail``: agreement or not, for an entry expected to pass;
- ``discrepancy`` / ``unexpected-pass``: disagreement or agreement, for an expected
  discrepancy;
- ``missing``: the builder produced no value for the entry.

Only ``pass`` and ``discrepancy`` are the expected outcomes; anything else fails the
pipeline's check step.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from .fileio import InputError, load_validated

OK_STATUSES = frozenset({"pass", "discrepancy"})
AGREEMENT_KINDS = frozenset({"table", "text", "claim"})
CHECK_COLUMNS = ["id", "expected", "obtained", "tolerance", "status", "deviation_abs",
                 "deviation_rel", "note", "kind", "expect", "line"]


@dataclass(frozen=True)
class Reference:
    """The parsed reference file of one document."""

    doc: str
    entries: list[dict[str, Any]]
    corrections: list[dict[str, Any]]
    assumptions: list[dict[str, Any]]
    path: Path
    not_carried: list[dict[str, Any]] = field(default_factory=list)

    def for_target(self, target: str) -> list[dict[str, Any]]:
        """The entries of one target, in file order.

        Parameters
        ----------
        target : str
            Target name.

        Returns
        -------
        list of dict
            Its reference entries.
        """
        return [e for e in self.entries if e["target"] == target]

    def corrections_for(self, target: str) -> list[dict[str, Any]]:
        """The corrections of the source that apply to one target.

        Parameters
        ----------
        target : str
            Target name.

        Returns
        -------
        list of dict
            The corrections naming ``target``.
        """
        return [c for c in self.corrections if target in c["targets"]]

    def assumptions_for(self, target: str) -> list[dict[str, Any]]:
        """The assumptions (values not printed) that apply to one target.

        Parameters
        ----------
        target : str
            Target name.

        Returns
        -------
        list of dict
            The assumptions naming ``target``.
        """
        return [a for a in self.assumptions if target in a["targets"]]


def load_reference(path: str | Path, targets: Iterable[str] | None = None) -> Reference:
    """Load and validate a reference file (schema plus cross-field rules).

    Parameters
    ----------
    path : str or Path
        The reference file.
    targets : iterable of str, optional
        The catalog's targets (a catalog mapping also checks the document): an entry,
        correction or assumption naming any other target is refused, as it would never be
        evaluated.

    Returns
    -------
    Reference
        The parsed file.

    Raises
    ------
    InputError
        When the file does not match the schema, an id is given twice, a value or tolerance
        is not finite, a numeric value is written as a string, a comparison does not fit its
        value or lacks its tolerance, a target or the document is not in the catalog, or an
        assumption decides unknown entries.
    """
    path = Path(path)
    data = load_validated(path, "reference.schema.yaml", f"reference file {path}")
    entries = data["entries"]
    seen: set[str] = set()
    for entry in entries:
        eid = entry["id"]
        if eid in seen:
            raise InputError(f"{path}: duplicate entry id '{eid}'")
        seen.add(eid)
        # jsonschema bounds are silently true for NaN: finiteness is checked here.
        numbers = {"value": entry["value"], **{f"tolerance/{k}": v
                                               for k, v in entry.get("tolerance", {}).items()}}
        for field_name, number in numbers.items():
            if isinstance(number, float) and not math.isfinite(number):
                raise InputError(f"{path}: entry '{eid}': field '{field_name}' must be a "
                                 f"finite number, got {number}")
        value = entry["value"]
        if isinstance(value, str) and _looks_numeric(value):
            raise InputError(f"{path}: entry '{eid}': value {value!r} is a string; write "
                             "numbers with a signed exponent (1.0e+10), as YAML 1.1 requires")
        compare = comparison_of(entry)
        if compare in ("close", "le", "ge") and not isinstance(entry["value"], int | float):
            raise InputError(f"{path}: entry '{eid}': compare '{compare}' needs a numeric value")
        if compare == "close" and "tolerance" not in entry:
            raise InputError(f"{path}: entry '{eid}': field 'tolerance' is required "
                             "for numeric values (allowed: {abs: x} or {rel: x})")
    if targets is not None:
        known = set(targets)
        docs = {getattr(item, "doc", None) for item in getattr(targets, "values", list)()}
        if docs - {None} and data["doc"] not in docs:
            raise InputError(f"{path}: field 'doc' is '{data['doc']}'; the catalog's "
                             f"documents are {sorted(docs - {None})}")
        named = [(f"entry '{e['id']}'", [e["target"]]) for e in entries] + [
            (f"{section[:-1]} '{x['id']}'", x["targets"])
            for section in ("corrections", "assumptions") for x in data.get(section, [])]
        for what, names in named:
            bad = sorted(set(names) - known)
            if bad:
                raise InputError(f"{path}: {what} names targets not in the catalog: {bad}")
    for asm in data.get("assumptions", []):
        unknown = sorted(set(asm.get("decides", [])) - seen)
        if unknown:
            raise InputError(f"{path}: assumption '{asm['id']}' decides unknown entries "
                             f"{unknown}")
    return Reference(
        doc=data["doc"],
        entries=entries,
        corrections=data.get("corrections", []),
        assumptions=data.get("assumptions", []),
        path=path,
        not_carried=data.get("not_carried", []),
    )


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def comparison_of(entry: dict[str, Any]) -> str:
    """How an entry is compared: its ``compare`` field, else ``close`` for a number and
    ``eq`` for anything else.

    Parameters
    ----------
    entry : dict
        A reference entry.

    Returns
    -------
    str
        ``close``, ``le``, ``ge`` or ``eq``.
    """
    if "compare" in entry:
        return entry["compare"]
    value = entry["value"]
    return "close" if isinstance(value, int | float) and not isinstance(value, bool) else "eq"


def agrees(entry: dict[str, Any], obtained: Any) -> bool:
    """True when ``obtained`` satisfies the entry's comparison (never for NaN or a
    non-number against a numeric comparison).

    Parameters
    ----------
    entry : dict
        A reference entry.
    obtained : Any
        The builder's value.

    Returns
    -------
    bool
        Agreement.
    """
    compare = comparison_of(entry)
    expected = entry["value"]
    if compare == "eq":
        if isinstance(expected, bool):
            return isinstance(obtained, bool | int) and bool(obtained) == expected
        return obtained == expected
    try:
        x = float(obtained)
    except (TypeError, ValueError):
        return False
    if math.isnan(x):
        return False
    if compare == "le":
        return x <= expected
    if compare == "ge":
        return x >= expected
    tol = entry["tolerance"]
    bound = tol["abs"] if "abs" in tol else tol["rel"] * abs(expected)
    return abs(x - expected) <= bound


def describe_tolerance(entry: dict[str, Any]) -> str:
    """The tolerance of an entry in words, as the check file shows it.

    Parameters
    ----------
    entry : dict
        A reference entry.

    Returns
    -------
    str
        ``exact``, ``<= x``, ``>= x``, ``abs x`` or ``rel x``.
    """
    compare = comparison_of(entry)
    if compare == "eq":
        return "exact"
    if compare == "le":
        return f"<= {entry['value']:g}"
    if compare == "ge":
        return f">= {entry['value']:g}"
    tol = entry["tolerance"]
    return f"abs {tol['abs']:g}" if "abs" in tol else f"rel {tol['rel']:g}"


def status_of(entry: dict[str, Any], obtained: Any, present: bool) -> str:
    """Status of one entry.

    Parameters
    ----------
    entry : dict
        A reference entry.
    obtained : Any
        The builder's value (ignored when not ``present``).
    present : bool
        Whether the builder produced a value.

    Returns
    -------
    str
        ``missing`` (not obtained), ``pass``/``fail`` for an entry expected to pass,
        ``discrepancy``/``unexpected-pass`` for one expected not to.
    """
    if not present:
        return "missing"
    ok = agrees(entry, obtained)
    if entry.get("expect", "pass") == "pass":
        return "pass" if ok else "fail"
    return "unexpected-pass" if ok else "discrepancy"


def deviation(entry: dict[str, Any], obtained: Any) -> tuple[str, str]:
    """(obtained - expected, (obtained - expected)/|expected|) for numeric entries, so a
    reader sees how close a pass or a discrepancy is.

    Parameters
    ----------
    entry : dict
        A reference entry.
    obtained : Any
        The builder's value.

    Returns
    -------
    tuple of str
        Both deviations formatted to 10 significant digits; empty strings where not
        numeric (or the relative one when the expected value is 0).
    """
    expected = entry["value"]
    if isinstance(expected, bool) or not isinstance(expected, int | float):
        return "", ""
    try:
        x = float(obtained)
    except (TypeError, ValueError):
        return "", ""
    if isinstance(obtained, bool) or not math.isfinite(x):
        return "", ""
    diff = x - expected
    rel = _format(diff / abs(expected)) if expected != 0 else ""
    return _format(diff), rel


def _format(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, float | int):
        return f"{value:.10g}"
    return str(value)


def evaluate(entries: list[dict[str, Any]], obtained: dict[str, Any],
             notes: dict[str, str] | None = None) -> pd.DataFrame:
    """Compare obtained values with the reference entries of one target.

    Parameters
    ----------
    entries : list of dict
        The target's reference entries.
    obtained : dict
        Entry id -> the builder's value.
    notes : dict of str to str, optional
        Entry id -> a note of the builder, shown with the entry's explanation.

    Returns
    -------
    pandas.DataFrame
        One check row per entry, columns :data:`CHECK_COLUMNS`.

    Raises
    ------
    InputError
        When ``obtained`` holds ids that have no entry: a value computed for a check that
        nobody declared is a bug in the builder (or a missing reference entry).
    """
    notes = notes or {}
    known = {e["id"] for e in entries}
    unknown = sorted(set(obtained) - known)
    if unknown:
        raise InputError(f"obtained values for ids with no reference entry: {unknown}")
    rows = []
    for entry in entries:
        eid = entry["id"]
        present = eid in obtained
        value = obtained.get(eid)
        note_parts = [notes.get(eid, ""), entry.get("explanation", "")]
        dev_abs, dev_rel = deviation(entry, value) if present else ("", "")
        rows.append({
            "id": eid,
            "expected": _format(entry["value"]),
            "obtained": _format(value) if present else "",
            "tolerance": describe_tolerance(entry),
            "status": status_of(entry, value, present),
            "deviation_abs": dev_abs,
            "deviation_rel": dev_rel,
            "note": " | ".join(p.strip() for p in note_parts if p and p.strip()),
            "kind": entry["kind"],
            "expect": entry.get("expect", "pass"),
            "line": entry["source"].get("line", ""),
        })
    return pd.DataFrame(rows, columns=CHECK_COLUMNS)
