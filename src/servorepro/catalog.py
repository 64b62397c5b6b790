"""The catalog of every figure and table of the five documents (``config/catalog.yaml``)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .fileio import InputError, load_yaml, validate
from .paths import CATALOG_PATH

DOCS = ("hydraulic", "hirai", "rootshift", "sensitivity", "railway")


@dataclass(frozen=True)
class Item:
    target: str
    doc: str
    original: str
    kind: str
    caption_ja: str
    caption_en: str
    source: str = ""
    note: str = ""

    @property
    def caption(self) -> str:
        """Caption line for a figure: original number, Japanese caption, translation."""
        ja = f" {self.caption_ja}" if self.caption_ja else ""
        return f"{self.original}{ja} — {self.caption_en}"


def load_documents(path: str | Path = CATALOG_PATH) -> dict[str, dict]:
    """The catalog's ``documents`` section: seed, Japanese/English titles, spec files."""
    data = load_yaml(path)
    validate(data, "catalog.schema.yaml", f"catalog {path}")
    return data["documents"]


def load_catalog(path: str | Path = CATALOG_PATH) -> dict[str, Item]:
    """Return the catalog items keyed by target name, in document order."""
    data = load_yaml(path)
    validate(data, "catalog.schema.yaml", f"catalog {path}")
    items: dict[str, Item] = {}
    for raw in data["items"]:
        item = Item(**{k: raw.get(k, "") for k in Item.__dataclass_fields__})
        if item.target in items:
            raise InputError(f"{path}: duplicate target '{item.target}'")
        if not item.target.startswith(item.doc + "_"):
            raise InputError(f"{path}: target '{item.target}' does not start with its doc "
                             f"'{item.doc}_'")
        items[item.target] = item
    return items
