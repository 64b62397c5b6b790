"""No free-text field or comment of a reference file leans on the specifications, issue
threads or the codes defined only there (the rule of tests/selfcontained.py, also applied to
the catalog notes): the check files and the report show these texts to readers who have only
the repository. Quotes, ids, values, tolerances and evaluation points are not free text.

The same rule holds for the docstrings and comments of the Python package (src/servorepro),
against the codes any of the seeds prints; a ``# noqa: ...`` marker is not text."""

from __future__ import annotations

import ast
import io
import re
import tokenize
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from selfcontained import free_texts, outside_problems, printed_codes

from servorepro.paths import REFERENCE_DIR
from servorepro.seeds import SEEDS, load_seed

REFERENCES = sorted(REFERENCE_DIR.glob("*.yaml"))
PACKAGE = Path(__file__).resolve().parents[1] / "src" / "servorepro"
MODULES = sorted(PACKAGE.rglob("*.py"))
NOQA = re.compile(r"#\s*noqa\b.*$|#\s*type:\s*ignore.*$")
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
    ("reason", "meet their rule-1 tolerances", "'rule-1'"),
    ("reason", "0.4322 [DER]", "'[DER]'"),
    ("reason", "holds only for one type (finding F1)", "['F1']"),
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


def python_texts(source: str) -> Iterator[tuple[int, str]]:
    """(line, text) of every comment and docstring of a Python source."""
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type == tokenize.COMMENT:
            yield token.start[0], NOQA.sub("", token.string)
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            if (doc := ast.get_docstring(node, clean=False)) is not None:
                yield node.body[0].lineno, doc


def python_problems(source: str) -> list[str]:
    """What in the docstrings and comments of a Python source leans on the specifications."""
    printed = set().union(*(printed_codes(load_seed(doc).lines) for doc in SEEDS))
    return [f"line {line}: {problem}" for line, text in python_texts(source)
            for problem in outside_problems(text, printed)]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.relative_to(PACKAGE).as_posix())
def test_docstrings_and_comments_are_self_contained(path):
    problems = python_problems(path.read_text(encoding="utf-8"))
    assert not problems, f"{len(problems)} texts of {path.name}:\n" + "\n".join(problems)


@pytest.mark.parametrize("source, problem", [
    ('def f():\n    """S-1 verdicts of one oscillation."""\n', "['S-1']"),
    ("x = 1  # validity on the limit (A8)\n", "['A8']"),
    ("# as 001_ch3.md says\nx = 1\n", "'.md'"),
])
def test_a_python_text_leaning_on_the_specifications_is_reported(source, problem):
    assert any(problem in p for p in python_problems(source))


def test_a_noqa_marker_is_not_text():
    assert python_problems("x = yaml.load(s)  # noqa: S506\n") == []
