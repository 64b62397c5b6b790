"""Every catalog caption stands verbatim in its seed at the line its ``source`` gives, every
other line a source or a note cites carries a quote that stands there, and no source or note
leans on files outside the repository or on codes defined only there (the format is described
in the header of config/catalog.yaml; the normalisation is the one of the reference quotes,
servorepro.seeds)."""

from __future__ import annotations

import re
import sys
from types import SimpleNamespace

import pytest
from selfcontained import outside_problems, printed_codes

from servorepro.catalog import Item, load_catalog
from servorepro.seeds import load_seed, normalise

CAPTION_LINE = re.compile(r"^seed lines? (\d+)(?:–(\d+))?")
NOT_IN_SEED = "not in the seed"
CITE = re.compile(r"\blines? (\d+)(?:–(\d+))? 「([^「」]+)」")
ANY_LINE = re.compile(r"\blines? \d")
FORBIDDEN = re.compile(r"~|\.md\b|\bspec\b|\bissue\b")
# In a note the rule of tests/selfcontained.py (also the other words for those files and
# the codes of the specifications), approximate lines, and line numbers written L123.
NOTE_LINE = re.compile(r"\blines? \d|\bL\d{3,}\b")

ITEMS = list(load_catalog().values())


def source_problems(item: Item) -> list[str]:
    """What is wrong with one item's ``caption_ja``, ``reading_ja`` and ``source`` (empty:
    nothing)."""
    source, problems = item.source, []
    if FORBIDDEN.search(source):
        problems.append(f"cites a file outside the repository or an approximate line: "
                        f"{FORBIDDEN.search(source).group(0)!r}")
    seed = load_seed(item.doc)
    problems += _quote_problems(source, seed)
    rest = CAPTION_LINE.sub("", CITE.sub("", source), count=1)
    if ANY_LINE.search(rest):
        problems.append(f"{len(ANY_LINE.findall(rest))} line number(s) without a quote")
    if "「" in rest:
        problems.append(f"{rest.count('「')} quote(s) without the line they begin on")
    head = CAPTION_LINE.match(source)
    if item.caption_ja:
        if head is None:
            problems.append("caption_ja given but the source does not begin with "
                            "'seed line N' (the line the caption begins on)")
        elif (reason := seed.check(item.caption_ja, int(head.group(1)))) is not None:
            problems.append(f"caption_ja 「{item.caption_ja}」: {reason}")
    elif head is None and not source.startswith(NOT_IN_SEED):
        problems.append(f"source begins neither with 'seed line N' nor with '{NOT_IN_SEED}'")
    elif head is not None and not CITE.match(source, head.start(0) + len("seed ")):
        problems.append("no caption_ja: 'seed line N' needs the quote of what stands there")
    if item.reading_ja and not item.caption_ja:
        problems.append("reading_ja without the caption_ja it corrects")
    if item.reading_ja and normalise(item.reading_ja) == normalise(item.caption_ja):
        problems.append("reading_ja equals caption_ja (drop it)")
    return problems


def _quote_problems(text: str, seed) -> list[str]:
    """What is wrong with the quotes of the lines ``text`` cites (``line N 「quote」``)."""
    problems = []
    for m in CITE.finditer(text):
        first, last = int(m.group(1)), int(m.group(2) or m.group(1))
        if not first <= last <= len(seed.lines):
            problems.append(f"line range {first}–{last} outside the seed "
                            f"({len(seed.lines)} lines)")
        if (reason := seed.check(m.group(3), first)) is not None:
            problems.append(f"「{m.group(3)}」: {reason}")
    return problems


def note_problems(item: Item) -> list[str]:
    """What is wrong with one item's ``note`` (empty: nothing): a file outside the repository
    or a code defined only there, an approximate line, a line without the quote of what
    stands there, a quote that does not."""
    note = item.note
    seed = load_seed(item.doc)
    problems = outside_problems(note, printed_codes(seed.lines))
    if "~" in note:
        problems.append("an approximate line: '~'")
    problems += _quote_problems(note, seed)
    if NOTE_LINE.search(CITE.sub("", note)):
        problems.append(f"line number(s) without a quote: "
                        f"{NOTE_LINE.findall(CITE.sub('', note))}")
    return problems


@pytest.mark.parametrize("item", ITEMS, ids=lambda item: item.target)
def test_caption_and_cited_lines_stand_in_the_seed(item):
    problems = source_problems(item)
    assert not problems, f"{item.target} ({item.source}):\n" + "\n".join(problems)


@pytest.mark.parametrize("item", ITEMS, ids=lambda item: item.target)
def test_notes_are_self_contained(item):
    problems = note_problems(item)
    assert not problems, f"{item.target} ({item.note}):\n" + "\n".join(problems)


def _item(**changes) -> Item:
    fields = {"target": "hydraulic_fig1", "doc": "hydraulic", "original": "図1",
              "kind": "schematic", "caption_ja": "油圧式サーボ機構の構成", "caption_en": "",
              "source": "seed line 49; note line 47 「(注) 二点鎖線で示した速度検出ループ」"}
    return Item(**(fields | changes))


def test_a_correct_source_passes():
    assert source_problems(_item()) == []


@pytest.mark.parametrize("changes, problem", [
    ({"caption_ja": "油圧式サーボ機構の詳細構成"}, "not in the seed"),
    ({"source": "seed line 48"}, "begins on line(s) [49], not on line 48"),
    ({"source": "seed line ~49"}, "approximate line"),
    ({"source": "seed line 49; described in 000_hydraulic.md"}, "outside the repository"),
    ({"source": "seed line 49 (note line 47)"}, "without a quote"),
    ({"source": "seed line 49; note line 46 「(注) 二点鎖線」"}, "not on line 46"),
    ({"source": "seed line 49; lines 47–9999 「(注)」"}, "outside the seed"),
    ({"source": "seed line 49; the note 「(注) 二点鎖線」"}, "without the line"),
    ({"source": "block diagram of the introduction"}, "does not begin with 'seed line N'"),
    ({"caption_ja": "", "source": "the introduction"}, "begins neither"),
    ({"caption_ja": "", "source": "seed line 49"}, "needs the quote"),
    ({"reading_ja": "油圧式サーボ機構の 構成"}, "equals caption_ja"),
])
def test_a_wrong_source_is_reported(changes, problem):
    problems = source_problems(_item(**changes))
    assert any(problem in p for p in problems), problems


def test_a_corrected_reading_is_what_the_figure_shows():
    item = _item(caption_ja="图1 实验值", reading_ja="図1 実験値")
    assert "実験値" in item.caption and "实验值" not in item.caption


def test_a_self_contained_note_passes():
    note = ("block diagram; the loop of line 47 「(注) 二点鎖線で示した速度検出ループ」 is "
            "explained in ch. 2 (correction eq2_sign, C_L = 0.25)")
    assert note_problems(_item(note=note)) == []


@pytest.mark.parametrize("note, problem", [
    ("sign convention per spec A6", "outside the repository"),
    ("as 000_hydraulic.md says", "outside the repository"),
    ("see the Specification, table 2", "outside the repository"),
    ("not fixed by an issue", "outside the repository"),
    ("uses corrected (1.18), correction C7", "['C7']"),
    ("marks ambiguous (A-16)", "['A-16']"),
    ("high-ω branch as published vs corrected (B1)", "['B1']"),
    ("suggested output ch3 verdict S-0", "['S-0']"),
    ("ω0 = 15.8 (line ~2066)", "approximate line"),
    ("the stability claims of L2070", "without a quote"),
    ("the stability claim of line 2070", "without a quote"),
    ("line 46 「(注) 二点鎖線」", "not on line 46"),
])
def test_a_note_leaning_on_the_specifications_is_reported(note, problem):
    problems = note_problems(_item(note=note))
    assert any(problem in p for p in problems), problems


def test_an_equation_number_the_seed_prints_may_be_named(monkeypatch):
    """No seed prints such a number today; the rule still lets one through."""
    seed = SimpleNamespace(lines=("付録の (A-16) 式より",), check=lambda quote, line: None)
    monkeypatch.setattr(sys.modules[__name__], "load_seed", lambda doc: seed)
    assert note_problems(_item(note="the closed form (A-16)")) == []
    assert any("['A-9']" in p for p in note_problems(_item(note="(A-16) and (A-9)")))
