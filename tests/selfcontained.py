"""The one rule for text that must stand on its own in the repository (catalog notes and the
free-text fields of the reference files): it must not lean on the specifications (files
outside the repository, named as spec, specs, specification or by a ``.md`` file name), on
issue threads, on the numbered rules of their tolerance policy ("rule 2", "rule-1"), on their
mark for values derived while they were written ("[DER]"), or on the codes the specifications
give their ambiguities, corrections, findings and verdicts (A6, A-16, B1, C7, F1, S-0),
unless the document's seed prints the same code itself, as an equation number ("(A-16)") or
as a symbol ("B_{01}", "C_1")."""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Iterator
from typing import Any

from servorepro.seeds import _detex

OUTSIDE = re.compile(r"\.md\b|\bspec(?:s|ification)?\b|\bissues?\b|\brules?[ -][123]\b|\[DER\]",
                     re.IGNORECASE)
CODE = re.compile(r"\b[ABCFS]-?\d+\b")


def printed_codes(lines: Iterable[str]) -> set[str]:
    """The code-shaped words a seed prints: its equation numbers and its symbols with the TeX
    sub/superscript marks dropped (``B_{01}`` → ``B01``)."""
    codes: set[str] = set()
    for line in lines:
        codes |= set(re.findall(r"\(([A-Z]-?\d+)\)", line))
        codes |= set(CODE.findall(unicodedata.normalize("NFKC", _detex(line))))
    return codes


def outside_problems(text: str, printed: set[str]) -> list[str]:
    """What in ``text`` leans on files outside the repository (empty: nothing).

    Parameters
    ----------
    text : str
        The free text.
    printed : set of str
        The codes the document's seed prints (:func:`printed_codes`).

    Returns
    -------
    list of str
        One message per kind of problem.
    """
    problems = []
    if m := OUTSIDE.search(text):
        problems.append(f"leans on a file outside the repository: {m.group(0)!r}")
    codes = sorted({c for c in CODE.findall(text) if c not in printed})
    if codes:
        problems.append(f"codes the seed does not print (say what they stand for): {codes}")
    return problems


# Keys whose values are data, quotes or names, never free text.
NOT_FREE_TEXT = frozenset({"doc", "seed", "id", "target", "targets", "decides", "value",
                           "tolerance", "at", "kind", "expect", "compare", "line", "quote",
                           "category"})


def free_texts(node: Any, where: str = "") -> Iterator[tuple[str, str]]:
    """(where, text) of every free-text string in a parsed reference file."""
    if isinstance(node, dict):
        label = f"{where}[{node['id']}]" if "id" in node else where
        for key, value in node.items():
            if key not in NOT_FREE_TEXT:
                yield from free_texts(value, f"{label}.{key}")
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from free_texts(value, f"{where}[{k}]" if not isinstance(value, dict)
                                  or "id" not in value else where)
    elif isinstance(node, str):
        yield where.lstrip("."), node
