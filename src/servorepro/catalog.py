"""The catalog of every figure and table of the five documents (``config/catalog.yaml``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .fileio import InputError, load_validated
from .paths import CATALOG_PATH


@dataclass(frozen=True)
class Item:
    """One figure or table of a document (one ledger row). ``caption_ja`` is the caption as
    the seed prints it (OCR errors included) and ``reading_ja`` its corrected reading where
    the OCR garbled it (empty: none); ``source`` says where the caption and the other cited
    passages stand in the seed (format in the catalog's header). ``build`` is how a computed
    item is built: ``config`` (the keys of the document's config section its builder reads,
    dotted for nested keys), ``steps`` (builder input name -> shared step), ``mem_mb`` and
    ``runtime`` (minutes); empty for schematics and items without a builder."""

    target: str
    doc: str
    original: str
    kind: str
    caption_ja: str
    caption_en: str
    source: str = ""
    note: str = ""
    reading_ja: str = ""
    build: dict[str, Any] = field(default_factory=dict)

    @property
    def caption(self) -> str:
        """Caption line for a figure: original number, Japanese caption (its corrected
        reading where there is one), translation.

        Returns
        -------
        str
            ``"<original> <reading_ja or caption_ja> — <caption_en>"``.
        """
        shown = self.reading_ja or self.caption_ja
        ja = f" {shown}" if shown else ""
        return f"{self.original}{ja} — {self.caption_en}"

    @property
    def caption_ja_read(self) -> str:
        """The Japanese caption for a reader of the report and ``meta.yaml``: its corrected
        reading with the caption as the seed prints it beside it, where the two differ.

        Returns
        -------
        str
            ``"<reading_ja> (OCR: <caption_ja>)"`` (``"実験値 (OCR: 实验值)"``) when there is a
            reading that differs from the printed caption, else ``caption_ja`` (may be empty).
        """
        if self.reading_ja and self.reading_ja != self.caption_ja:
            return f"{self.reading_ja} (OCR: {self.caption_ja})"
        return self.caption_ja


def _read(path: str | Path) -> dict[str, Any]:
    """The validated catalog file (read once per process while it is unchanged)."""
    return load_validated(path, "catalog.schema.yaml", f"catalog {path}")


def load_documents(path: str | Path = CATALOG_PATH) -> dict[str, dict]:
    """The catalog's ``documents`` section: seed, Japanese/English titles, library code and
    builder modules.

    Parameters
    ----------
    path : str or Path
        The catalog file.

    Returns
    -------
    dict
        Document id -> its mapping.

    Raises
    ------
    InputError
        When the file is missing, not valid YAML or does not match the catalog schema.
    """
    return _read(path)["documents"]


def load_steps(path: str | Path = CATALOG_PATH) -> dict[str, dict[str, Any]]:
    """The catalog's shared steps: name -> doc, config keys, output (relative to
    results_dir), optional scatter key, resources.

    Parameters
    ----------
    path : str or Path
        The catalog file.

    Returns
    -------
    dict
        Step name -> its mapping (empty when the catalog has no steps).

    Raises
    ------
    InputError
        When the file is missing, not valid YAML or does not match the catalog schema.
    """
    return _read(path).get("steps", {})


def load_catalog(path: str | Path = CATALOG_PATH) -> dict[str, Item]:
    """The catalog items keyed by target name, in document order.

    Parameters
    ----------
    path : str or Path
        The catalog file.

    Returns
    -------
    dict of str to Item
        Target name -> item.

    Raises
    ------
    InputError
        When the file does not match the schema, a step or item names an unknown document,
        a target is given twice or does not start with ``<doc>_``, or an item uses an
        unknown step.
    """
    data = _read(path)
    items: dict[str, Item] = {}
    documents = data["documents"]
    for name, step in data.get("steps", {}).items():
        if step["doc"] not in documents:
            raise InputError(f"{path}: step '{name}': doc '{step['doc']}' is not one of the "
                             f"documents {sorted(documents)}")
    for raw in data["items"]:
        item = Item(**{k: raw.get(k, {} if k == "build" else "")
                       for k in Item.__dataclass_fields__})
        if item.doc not in documents:
            raise InputError(f"{path}: item '{item.target}': doc '{item.doc}' is not one of "
                             f"the documents {sorted(documents)}")
        if item.target in items:
            raise InputError(f"{path}: duplicate target '{item.target}'")
        if not item.target.startswith(item.doc + "_"):
            raise InputError(f"{path}: target '{item.target}' does not start with its doc "
                             f"'{item.doc}_'")
        unknown = sorted(set(item.build.get("steps", {}).values()) - set(data.get("steps", {})))
        if unknown:
            raise InputError(f"{path}: item '{item.target}' uses unknown steps {unknown}; "
                             f"steps: {sorted(data.get('steps', {}))}")
        items[item.target] = item
    return items


def config_slice(section: dict[str, Any], keys: list[str]) -> dict[str, Any]:
    """The part of a document's config section named by ``keys``, nested as in the
    section: what a builder receives, identically from Snakemake and from
    ``servorepro build``.

    Parameters
    ----------
    section : dict
        The document's config section.
    keys : list of str
        Keys to keep, dotted for nested keys (``"ch1_2.fig1_7"``).

    Returns
    -------
    dict
        The selected keys with their parent mappings.

    Raises
    ------
    InputError
        When a key is not found or one of its parents is not a mapping.
    """
    out: dict[str, Any] = {}
    for key in keys:
        *parents, leaf = key.split(".")
        src, dst = section, out
        for name in parents:
            if not isinstance(src.get(name), dict):
                raise InputError(f"config key '{key}': '{name}' is not a section")
            src = src[name]
            dst = dst.setdefault(name, {})
        if leaf not in src:
            raise InputError(f"config key '{key}' not found (keys there: {sorted(src)})")
        dst[leaf] = src[leaf]
    return out
