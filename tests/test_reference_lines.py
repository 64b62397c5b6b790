"""Every seed-line citation in the free text of a reference file points at what it cites.

A citation is ``L198``, ``L449–L470`` / ``L2117–2123`` (a range), ``L623/L999`` (either
line) or, in the same forms, ``line 414`` / ``lines 445-447`` / ``lines 271/273``; line
numbers are 1-based seed lines, as in ``source.line`` (servorepro.seeds). What a citation
claims is written next to it:

- the equation, figure or table numbers written immediately before it, joined to it and to
  each other only by commas, slashes, dashes or "and" (``eqs. (1.27), (1.29), L449–L470``,
  ``(2.49) L873``, ``Fig 1.7, L320``, ``表1 (line 447)``);
- a 「quote」 written immediately after it (``L1188 「…」``; quotes are written 「…」 only,
  other marks such as 『…』 are reported); when nothing stands before it, also a figure or
  equation number written immediately after it that no later citation claims
  (``L367 第1.10図``);
- failing both, the verbatim quotes of the entry, source or not-carried item the text
  belongs to (its ``quote`` at ``line``, its ``source``'s and their ``more``; they stand
  there by tests/test_quotes.py): ``where: L320`` beside ``line: 320, quote: …``.

Each claimed item must stand in the seed as the seed prints it, after the normalisation of
servorepro.seeds, beginning on a cited line: an equation number as ``(1.4)``, a figure
number followed by 図 (or the 图 the OCR reads in places; 第 is not required, the OCR reads
it as オ in places), a table number as ``表1``; the decimal point of a number may be printed
``.``, ``·`` or ``・``. The only slack:
an item that begins on a cited line may run on into the next line (an OCR line break); an
item that begins on any other line does not count. A quote is checked with the quote
checker of the reference entries (``Seed.find_all``: each piece of an elided quote in order).
A citation with nothing checkable next to it fails as unverifiable.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import pytest
import yaml
from selfcontained import NOT_FREE_TEXT

from servorepro.paths import REFERENCE_DIR
from servorepro.seeds import Seed, load_seed

REFERENCES = sorted(REFERENCE_DIR.glob("*.yaml"))

_NUMBER = r"(\d+)(?:\s*[–-]\s*L?(\d+)|((?:\s*/\s*L?\d+)+))?"
CITATION = re.compile(r"(?<![\w{])L" + _NUMBER + r"\b|\blines? " + _NUMBER + r"\b")
# Anything that looks like a citation but is not one of the forms above ("L2570ff").
LOOSE = re.compile(r"(?<![\w{])L\d+[A-Za-z]\w*|\blines? \d+[A-Za-z]\w*")
EQUATION = re.compile(r"\((\d+[.·-]\d+[a-z]?)\)|\beqs?\.? \((\d+[a-z]?)\)")
FIGURE = re.compile(r"\bFigs?\.? (\d+(?:\.\d+)?)(?:\s?\([a-z]\))?|第\s?(\d+(?:\.\d+)?)\s?図")
TABLE = re.compile(r"\bTables? (\d+(?:\.\d+)?)|(?:第\s?)?表\s?(\d+)")
QUOTE = re.compile(r"「([^「」]+)」")
# Quote marks other than 「」 (the seeds print none of them).
OTHER_MARKS = re.compile(r"『[^『』]*』|[『』]")
# What may stand between two items, or between the last item and the citation.
JOIN = re.compile(r"[\s,/–-]*(?:and\s+|&\s*)?[\s,/–-]*(?:\(|, at |at )?")
AFTER = re.compile(r"\s*:?\s*")


@dataclass(frozen=True)
class Citation:
    """One line citation and the items it claims."""

    text: str
    lines: tuple[int, ...]  # the cited lines (a range expanded)
    items: tuple[tuple[str, str], ...]  # (kind, as printed in the seed after normalising)
    context: tuple[tuple[int, str], ...] = ()  # (line, quote) of the entry, when no items


def _own_quotes(node: dict) -> list[tuple[int, str]]:
    """(line, quote) of a dict's own quote, of its ``source`` and of their ``more``."""
    found = []
    for holder in (node, node.get("source")):
        if not isinstance(holder, dict):
            continue
        pairs = [holder, *holder.get("more", [])]
        found += [(p["line"], p["quote"]) for p in pairs
                  if isinstance(p, dict) and "quote" in p and "line" in p]
    return found


def texts_with_quotes(node: Any, where: str = "",
                      quotes: tuple[tuple[int, str], ...] = ()
                      ) -> Iterator[tuple[str, str, tuple[tuple[int, str], ...]]]:
    """(where, text, quotes of its entry) of every free-text string of a parsed reference
    file (the free-text fields of tests/selfcontained.py)."""
    if isinstance(node, dict):
        quotes = (*quotes, *_own_quotes(node))
        label = f"{where}[{node['id']}]" if "id" in node else where
        for key, value in node.items():
            if key not in NOT_FREE_TEXT:
                yield from texts_with_quotes(value, f"{label}.{key}", quotes)
    elif isinstance(node, list):
        for k, value in enumerate(node):
            label = where if isinstance(value, dict) and "id" in value else f"{where}[{k}]"
            yield from texts_with_quotes(value, label, quotes)
    elif isinstance(node, str):
        yield where.lstrip("."), node, quotes


def _lines(match: re.Match) -> tuple[int, ...]:
    first, last, alternatives = (match.group(k) or match.group(k + 3) for k in (1, 2, 3))
    if last:
        return tuple(range(int(first), int(last) + 1))
    more = re.findall(r"\d+", alternatives or "")
    return (int(first), *map(int, more))


def _items(text: str) -> list[tuple[int, int, str, str]]:
    """(start, end, kind, printed form) of every checkable item in a text, in order."""
    found = []
    for m in EQUATION.finditer(text):
        number = (m.group(1) or m.group(2)).replace("·", ".")
        found.append((m.start(), m.end(), "equation", f"({number})"))
    for m in FIGURE.finditer(text):
        found.append((m.start(), m.end(), "figure", f"第{m.group(1) or m.group(2)}図"))
    for m in TABLE.finditer(text):
        found.append((m.start(), m.end(), "table", f"表{m.group(1) or m.group(2)}"))
    quotes = [(m.start(), m.end(), "quote", m.group(1))
              for m in QUOTE.finditer(text)]
    found = [i for i in found if not any(q[0] < i[0] < q[1] for q in quotes)]
    return sorted(found + quotes)


def citations(text: str, quotes: tuple[tuple[int, str], ...] = ()) -> list[Citation]:
    """Every line citation of a free text and what it claims (module docstring), given the
    (line, quote) of the entry the text belongs to."""
    cites = list(CITATION.finditer(text))
    items = [i for i in _items(text) if not any(c.start() < i[0] < c.end() for c in cites)]
    claimed: dict[int, list[tuple[str, str]]] = {k: [] for k in range(len(cites))}
    taken: set[int] = set()
    for k, cite in enumerate(cites):
        pos = cite.start()
        for n in range(len(items) - 1, -1, -1):  # backwards from the citation
            start, end, kind, printed = items[n]
            if end > pos:
                continue
            if kind == "quote" or not JOIN.fullmatch(text[end:pos]):
                break
            claimed[k].insert(0, (kind, printed))
            taken.add(n)
            pos = start
    for k, cite in enumerate(cites):
        pos = cite.end()
        for n, (start, end, kind, printed) in enumerate(items):
            if start < pos or n in taken:
                continue
            if AFTER.fullmatch(text[pos:start]) and (kind == "quote" or not claimed[k]):
                claimed[k].append((kind, printed))
                taken.add(n)
                pos = end
                if kind == "quote":
                    continue
            break
    return [Citation(c.group(0), _lines(c), tuple(claimed[k]), () if claimed[k] else quotes)
            for k, c in enumerate(cites)]


DOT = "[.·・]"  # the OCR prints the decimal point of a number as ".", "·" or "・"


def _pattern(kind: str, printed: str) -> re.Pattern:
    """How an item stands in the normalised seed text."""
    if kind == "quote":
        raise ValueError("quotes are found by Seed.find_all")
    number = DOT.join(re.escape(part) for part in re.split(r"[.·]", printed.strip("()第図表")))
    if kind == "equation":
        return re.compile(r"\(" + number + r"\)")
    if kind == "figure":  # 第 is read as オ and 図 as 图 in places: the number and 図/图
        return re.compile(r"(?<![\d.·・])" + number + "[図图]")
    return re.compile(r"(?<![\d.·・])表" + number + r"(?![\d.·・])")


def _begins_on(seed: Seed, kind: str, printed: str, lines: tuple[int, ...]) -> bool:
    if kind == "quote":
        return any(line in lines for line in seed.find_all(printed))
    return any(seed.line_of[m.start()] in lines
               for m in _pattern(kind, printed).finditer(seed.text))


def _reason(seed: Seed, cite: Citation) -> str | None:
    """Why a citation inside the seed does not hold (None: it does)."""
    if not cite.items and not cite.context:
        return ("unverifiable: no equation, figure or table number before it, no 「quote」 "
                "after it, no quote of its entry")
    if not cite.items:
        if any(line in cite.lines for line, _ in cite.context):
            return None
        return (f"unverifiable: nothing next to it, and the quotes of its entry begin on "
                f"line(s) {sorted({line for line, _ in cite.context})}")
    wrong = [f"{kind} 「{printed}」 does not begin there"
             + (f" (it begins on line(s) {where})" if (where := _found_on(seed, kind, printed))
                else " (nor anywhere in the seed)")
             for kind, printed in cite.items if not _begins_on(seed, kind, printed, cite.lines)]
    return "; ".join(wrong) or None


def _found_on(seed: Seed, kind: str, printed: str) -> list[int]:
    if kind == "quote":
        return seed.find_all(printed)
    return sorted({seed.line_of[m.start()] for m in _pattern(kind, printed).finditer(seed.text)})


def citation_problem(seed: Seed, cite: Citation) -> str | None:
    """Why a citation does not hold, with what its first line holds (None: it does)."""
    if not 1 <= min(cite.lines) <= max(cite.lines) <= len(seed.lines):
        return f"outside the seed ({len(seed.lines)} lines)"
    reason = _reason(seed, cite)
    if reason is None:
        return None
    first = next((n for n in cite.lines if seed.lines[n - 1].strip()), cite.lines[0])
    shown = seed.lines[first - 1].strip()[:160] or "(a blank line)"
    return f"{reason}; line {first} holds: {shown!r}"


def problems_of(data: dict) -> list[str]:
    """Every citation of one parsed reference file that does not hold, and every line
    number written in another form."""
    seed = load_seed(data["doc"])
    problems = []
    for where, text, quotes in texts_with_quotes(data):
        problems += [f"{where}: {m.group(0)}: not a citation form (write L123 or L123–L130)"
                     for m in LOOSE.finditer(text)]
        problems += [f"{where}: {m.group(0)}: quotes are written 「…」"
                     for m in OTHER_MARKS.finditer(text)]
        problems += [f"{where}: {cite.text}: {problem}" for cite in citations(text, quotes)
                     if (problem := citation_problem(seed, cite)) is not None]
    return problems


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
def test_every_line_citation_holds(path):
    problems = problems_of(yaml.safe_load(path.read_text(encoding="utf-8")))
    assert not problems, f"{len(problems)} citations of {path.name}:\n" + "\n".join(problems)


def _problems(text: str, doc: str = "hirai", quotes=()) -> list[str]:
    seed = load_seed(doc)
    return [problem for cite in citations(text, quotes)
            if (problem := citation_problem(seed, cite)) is not None]


def test_what_each_citation_claims():
    found = citations("L178 「T_t は」, (1.7) L240, eqs. (1.27), (1.29), L449–L470; "
                      "L623/L999, (2.28)/(2.35); (2.49) L873 第2.9図, line 5 and L2117–2123")
    assert [(c.text, c.lines[0], c.lines[-1], c.items) for c in found] == [
        ("L178", 178, 178, (("quote", "T_t は"),)),
        ("L240", 240, 240, (("equation", "(1.7)"),)),
        ("L449–L470", 449, 470, (("equation", "(1.27)"), ("equation", "(1.29)"))),
        ("L623/L999", 623, 999, ()),
        ("L873", 873, 873, (("equation", "(2.49)"),)),
        ("line 5", 5, 5, (("figure", "第2.9図"),)),
        ("L2117–2123", 2117, 2123, ())]
    assert found[3].lines == (623, 999)


@pytest.mark.parametrize("text", [
    "ch. 1 eq. (1.4), L198",
    "eqs. (1.27), (1.29), L449–L470",
    "L1188 「δ_1 = 2ζẋ の直線」",
    "L367 第1.10図",  # the OCR prints 图
    "project's check on Fig 4.8 (L1855",  # the OCR prints オ4.8図
    "Fig 2.14, L1009",  # the OCR prints 第2・14 図
    "Fig 3.13, L1221",  # オ3. at the end of L1221, 13図 on L1222: an OCR line break
])
def test_a_right_citation_passes(text):
    assert _problems(text) == []


@pytest.mark.parametrize("text, problem", [
    ("ch. 1 eq. (1.4), L203", "equation 「(1.4)」 does not begin there (it begins on line(s) "),
    ("eqs. (1.27), (1.29), L444–L455", "「(1.29)」 does not begin there"),
    ("L1183 「δ_1 = 2ζẋ の直線」", "quote 「δ_1 = 2ζẋ の直線」 does not begin there"),
    ("Fig 3.13, L1222", "figure 「第3.13図」 does not begin there"),
    ("eq. (9.99), L198", "(nor anywhere in the seed)"),
    ("ch. 1, L198", "unverifiable: no equation"),
    ("L99999 「x」", "outside the seed"),
])
def test_a_wrong_citation_is_reported(text, problem):
    problems = _problems(text)
    assert len(problems) == 1 and problem in problems[0], problems
    assert "holds: " in problems[0] or "outside" in problems[0]


def test_the_quote_of_the_entry_counts_only_on_its_line():
    quotes = ((320, "この図から高周波域では"),)
    assert _problems("L320, after Fig 1.7", quotes=quotes) == []
    assert "quotes of its entry begin on line(s) [320]" in _problems("L325", quotes=quotes)[0]


def test_a_quote_in_other_marks_is_reported():
    data = {"doc": "hirai", "entries": [{"id": "e", "source": {
        "where": "L1188 『δ_1 = 2ζẋ の直線』", "line": 1188, "quote": "δ_1 = 2ζẋ の直線"}}]}
    assert problems_of(data) == ["entries[e].source.where: 『δ_1 = 2ζẋ の直線』: quotes are "
                                 "written 「…」"]


def test_a_line_number_in_another_form_is_reported():
    data = {"doc": "hirai", "corrections": [{"id": "c", "where": "App. 1, L2570ff"}]}
    assert problems_of(data) == ["corrections[c].where: L2570ff: not a citation form "
                                 "(write L123 or L123–L130)"]
