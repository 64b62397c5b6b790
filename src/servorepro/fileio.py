"""Small I/O helpers: YAML loading with schema validation, and atomic writes.

Every output is written to a temporary file in its destination folder and moved into
place only when complete, so an interrupted or failed build never leaves a file that
looks finished.
"""

from __future__ import annotations

import contextlib
import glob
import math
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from .paths import SCHEMA_DIR


class InputError(ValueError):
    """A configuration, reference or catalog file is malformed."""


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses what our input files never need and a typo can produce:
    a key given twice in one mapping (PyYAML silently keeps the last) and aliases (an
    alias bomb expands to gigabytes; no config, reference or catalog file uses them)."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.constructor.ConstructorError(
                None, None, f"alias *{event.anchor} is not allowed (write the value out)",
                event.start_mark)
        return super().compose_node(parent, index)

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: dict[Any, yaml.Mark] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                first = seen[key]
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} given twice (first on line {first.line + 1})",
                    key_node.start_mark)
            seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


def non_finite_numbers(data: Any, where: str = "") -> list[str]:
    """Field paths of NaN/inf numbers in a parsed file (schema bounds are true for NaN)."""
    if isinstance(data, float):
        return [] if math.isfinite(data) else [where or "<top level>"]
    if isinstance(data, dict):
        items = data.items()
    elif isinstance(data, list):
        items = enumerate(data)
    else:
        return []
    return [p for k, v in items for p in non_finite_numbers(v, f"{where}/{k}" if where
                                                              else str(k))]


def load_yaml(path: str | Path, strict: bool = True) -> Any:
    """Read a YAML file, naming the file, line and column in the error. ``strict`` (the
    default, for every user-edited input) refuses duplicate keys, aliases and non-finite
    numbers; the project's own schemas are read with the plain safe loader."""
    path = Path(path)
    loader = _StrictLoader if strict else yaml.SafeLoader
    try:
        with path.open(encoding="utf-8") as fh:
            data = yaml.load(fh, Loader=loader)  # noqa: S506 (both are SafeLoaders)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        raise InputError(f"{where}: not valid YAML: {exc.problem or exc}") from exc
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML: {exc}") from exc
    except FileNotFoundError as exc:
        raise InputError(f"{path}: file not found") from exc
    bad = non_finite_numbers(data) if strict else []
    if bad:
        raise InputError(f"{path}: field '{bad[0]}' must be a finite number (NaN and "
                         f"infinity are not allowed); {len(bad)} such field(s)")
    return data


def validate(data: Any, schema_name: str, what: str) -> None:
    """Validate ``data`` against ``workflow/schemas/<schema_name>``.

    The error names the offending field (as a path) and what the schema allows.
    """
    schema = load_yaml(SCHEMA_DIR / schema_name, strict=False)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for err in errors[:10]:
            field = "/".join(str(p) for p in err.absolute_path) or "<top level>"
            lines.append(f"  field '{field}': {_shorten(err.message)}")
        raise InputError(f"{what} does not match {schema_name}:\n" + "\n".join(lines))


def _shorten(text: str, limit: int = 300) -> str:
    """``text`` cut to ``limit`` characters: a schema message embeds the offending value,
    which may be huge."""
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _temporaries(path: Path) -> list[Path]:
    """Temporary files :func:`atomic_path` made for ``path`` (``.<name>.<8 chars><ext>``)."""
    pattern = re.compile(rf"\.{re.escape(path.name)}\.[A-Za-z0-9_]{{8}}{re.escape(path.suffix)}")
    return [p for p in path.parent.glob(f".{glob.escape(path.name)}.*")
            if pattern.fullmatch(p.name)]


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it onto ``path`` on success.

    Temporary files of ``path`` left by a killed writer are removed first (a failure
    removes its own): one writer per output is guaranteed by the lock that Snakemake and
    the CLI take, so such a file belongs to no running process.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    for stale in _temporaries(path):
        stale.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    # mkstemp creates the file 0600; results are meant to be read by colleagues and
    # cluster users, so give it the mode a plain open() would (0666 minus the umask).
    os.fchmod(fd, 0o666 & ~_umask())
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.replace(tmp_path, path)
    finally:
        tmp_path.unlink(missing_ok=True)


def write_text(path: str | Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
