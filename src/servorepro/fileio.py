"""Small I/O helpers: YAML loading with schema validation, and atomic writes.

Every output is written to a temporary file in its destination folder and moved into
place only when complete, so an interrupted or failed build never leaves a file that
looks finished.
"""

from __future__ import annotations

import contextlib
import copy
import functools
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


# libyaml's parser when PyYAML has it (about 6x faster on the 350 kB reference files that
# every job reads); the pure-Python one otherwise. Both construct with SafeConstructor.
_SafeBase = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_SafeBase):  # type: ignore[misc,valid-type]
    """Safe loader that refuses what our input files never need and a typo can produce:
    a key given twice in one mapping (PyYAML silently keeps the last) and aliases (an
    alias bomb expands to gigabytes; no config, reference or catalog file uses them).

    An alias is a second reference to an already composed node: it is refused when the
    constructor meets a node for the second time, before anything is expanded."""

    def construct_document(self, node: yaml.Node) -> Any:
        self._visited: set[int] = set()
        return super().construct_document(node)

    def construct_object(self, node: yaml.Node, deep: bool = False) -> Any:
        if id(node) in self._visited:
            anchor = f"*{node.anchor} " if getattr(node, "anchor", None) else ""
            raise yaml.constructor.ConstructorError(
                None, None, f"alias {anchor}is not allowed (write the value out)",
                node.start_mark)
        self._visited.add(id(node))
        return super().construct_object(node, deep=deep)

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: dict[Any, yaml.Mark] = {}
        for key_node, _ in node.value:
            key = ((key_node.tag, key_node.value) if isinstance(key_node, yaml.ScalarNode)
                   else id(key_node))
            if key in seen:
                first = seen[key]
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key_node.value!r} given twice (first on line "
                    f"{first.line + 1})",
                    key_node.start_mark)
            seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


def _first_alias(path: Path) -> yaml.MarkedYAMLError | None:
    """An error naming the first alias of ``path`` and where it is used (libyaml's
    composer keeps neither once it has resolved the alias)."""
    with path.open(encoding="utf-8") as fh:
        for token in yaml.scan(fh, Loader=_SafeBase):
            if isinstance(token, yaml.AliasToken):
                return yaml.constructor.ConstructorError(
                    None, None, f"alias *{token.value} is not allowed (write the value out)",
                    token.start_mark)
    return None


def non_finite_numbers(data: Any, where: str = "") -> list[str]:
    """Field paths of NaN/inf numbers in a parsed file (schema bounds are true for NaN).

    Parameters
    ----------
    data : Any
        Parsed YAML (mappings, lists, scalars).
    where : str
        Path of ``data`` itself (``""`` at the top level).

    Returns
    -------
    list of str
        ``/``-separated field paths, in document order.
    """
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
    """Read a YAML file, naming the file, line and column in the error.

    Parameters
    ----------
    path : str or Path
        The file.
    strict : bool
        Refuse duplicate keys, aliases and non-finite numbers (the default, for every
        user-edited input); the project's own schemas are read with the plain safe loader.

    Returns
    -------
    Any
        The parsed data.

    Raises
    ------
    InputError
        When the file is missing or not valid YAML, or (strict) has a duplicate key, an alias
        or a NaN/infinite number.
    """
    path = Path(path)
    loader = _StrictLoader if strict else _SafeBase
    try:
        with path.open(encoding="utf-8") as fh:
            data = yaml.load(fh, Loader=loader)  # noqa: S506 (both are SafeLoaders)
    except yaml.MarkedYAMLError as exc:
        if "alias" in str(exc.problem):
            exc = _first_alias(path) or exc  # name the alias and where it is used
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


@functools.cache
def _validator(schema_name: str) -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(load_yaml(SCHEMA_DIR / schema_name, strict=False))


def validate(data: Any, schema_name: str, what: str) -> None:
    """Validate ``data`` against ``workflow/schemas/<schema_name>``.

    Parameters
    ----------
    data : Any
        Parsed data.
    schema_name : str
        Schema file in ``workflow/schemas/``.
    what : str
        How the error names the data (``"config config/config.yaml"``).

    Raises
    ------
    InputError
        Naming the offending fields (as paths, at most 10) and what the schema allows.
    """
    errors = sorted(_validator(schema_name).iter_errors(data),
                    key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for err in errors[:10]:
            field = "/".join(str(p) for p in err.absolute_path) or "<top level>"
            lines.append(f"  field '{field}': {_shorten(err.message)}")
        raise InputError(f"{what} does not match {schema_name}:\n" + "\n".join(lines))


def load_validated(path: str | Path, schema_name: str, what: str) -> Any:
    """A strict-loaded YAML file validated against ``schema_name``, read once per process
    while the file is unchanged (same modification time and size); each call returns its
    own copy.

    Parameters
    ----------
    path : str or Path
        The YAML file.
    schema_name : str
        Schema file in ``workflow/schemas/``.
    what : str
        How an error names the file (``"catalog config/catalog.yaml"``).

    Returns
    -------
    Any
        The parsed data (a fresh deep copy).

    Raises
    ------
    InputError
        When the file is missing, is not valid YAML or does not match the schema.
    """
    path = Path(path).resolve()
    stat = path.stat() if path.exists() else None
    key = (stat.st_mtime_ns, stat.st_size) if stat else (0, 0)
    return copy.deepcopy(_validated_cached(path, *key, schema_name, what))


@functools.lru_cache(maxsize=16)
def _validated_cached(path: Path, mtime_ns: int, size: int, schema_name: str,
                      what: str) -> Any:
    data = load_yaml(path)
    validate(data, schema_name, what)
    return data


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

    Parameters
    ----------
    path : str or Path
        The final file (its folder is created).

    Yields
    ------
    Path
        The temporary file to write (mode 0666 minus the umask).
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
    """Write ``text`` (UTF-8) to ``path`` atomically.

    Parameters
    ----------
    path : str or Path
        The file.
    text : str
        Its content.
    """
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
