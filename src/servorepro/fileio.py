"""Small I/O helpers: YAML loading with schema validation, and atomic writes.

Every output is written to a temporary file in its destination folder and moved into
place only when complete, so an interrupted or failed build never leaves a file that
looks finished.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from .paths import SCHEMA_DIR


class InputError(ValueError):
    """A configuration, reference or catalog file is malformed."""


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file, naming the file in the error if it does not parse."""
    path = Path(path)
    try:
        with path.open(encoding="utf-8") as fh:
            return yaml.safe_load(fh)
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML: {exc}") from exc
    except FileNotFoundError as exc:
        raise InputError(f"{path}: file not found") from exc


def validate(data: Any, schema_name: str, what: str) -> None:
    """Validate ``data`` against ``workflow/schemas/<schema_name>``.

    The error names the offending field (as a path) and what the schema allows.
    """
    schema = load_yaml(SCHEMA_DIR / schema_name)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for err in errors[:10]:
            field = "/".join(str(p) for p in err.absolute_path) or "<top level>"
            lines.append(f"  field '{field}': {err.message}")
        raise InputError(f"{what} does not match {schema_name}:\n" + "\n".join(lines))


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it onto ``path`` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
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
