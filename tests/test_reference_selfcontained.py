"""No free-text field or comment of a reference file leans on the specifications, issue
threads or the codes defined only there (the rule of tests/selfcontained.py, also applied to
the catalog notes): the check files and the report show these texts to readers who have only
the repository. Quotes, ids, values, tolerances and evaluation points are not free text."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from selfcontained import free_texts, outside_problems, printed_codes

from servorepro.paths import REFERENCE_DIR
from servorepro.seeds import load_seed

REFERENCES = sorted(REFERENCE_DIR.glob("*.yaml"))
def comments(text: str) -> Iterator[tuple[str, str]]:
    """(where, text) of every comment line of a YAML text."""
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("#"):
            yield f"comment at line {number}", line


def problems_of(data: dict[str, Any], text: str) -> list[str]:
    """What leans on the specifications in one reference file, given parsed and as text
    (empty: nothing)."""
    printed = printed_codes(load_seed(data["doc"]).lines)
    return [f"{where}: {problem}: {value!r}"
            for where, value in [*free_texts(data), *comments(text)]
            for problem in outside_problems(value, printed)]


def read(path: Path) -> tuple[dict[str, Any], str]:
    """A reference file parsed and as text."""
    text = path.read_text(encoding="utf-8")
    return yaml.safe_load(text), text


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
def test_free_text_is_self_contained(path):
    problems = problems_of(*read(path))
    assert not problems, f"{len(problems)} texts of {path.name}:\n" + "\n".join(problems)


def test_the_free_texts_are_found():
    data = {"doc": "railway", "entries": [{"id": "e", "value": "spec", "tolerance_reason": "x",
                                           "source": {"where": "w", "quote": "spec"}}]}
    assert sorted(free_texts(data)) == [("entries[e].source.where", "w"),
                                        ("entries[e].tolerance_reason", "x")]


@pytest.mark.parametrize("field, planted, problem", [
    ("where", "spec 004 §Plant", "'spec'"),
    ("reason", "as 004_railway_hinf.md says", "'.md'"),
    ("reason", "tabulated in the Specification", "'Specification'"),
    ("reason", "flagged in issue 17", "'issue'"),
    ("reason", "the correction (C7)", "['C7']"),
    ("reason", "compared with the same method (rule 2)", "'rule 2'"),
    ("comment", "# Spec: shared/spec/004_railway_hinf.md", "'Spec'"),
])
def test_a_text_leaning_on_the_specifications_is_reported(field, planted, problem):
    data, text = read(REFERENCE_DIR / "railway.yaml")
    if field == "comment":
        text, where = f"{planted}\n{text}", "comment at line 1"
    else:
        correction = data["corrections"][0]
        correction[field] = f"{planted}; {correction[field]}"
        where = f"corrections[{correction['id']}].{field}"
    found = [p for p in problems_of(data, text) if p.startswith(f"{where}: ")]
    assert any(problem in p for p in found), found


def test_a_symbol_the_seed_prints_may_be_named():
    printed = printed_codes(load_seed("railway").lines)
    assert {"B01", "C1"} <= printed
    assert outside_problems("B01(2) vs the printed kL1/m1", printed) == []
    assert outside_problems("correction S-0", printed) != []
