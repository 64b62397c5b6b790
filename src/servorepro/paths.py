"""Locations inside the repository (the package is installed in editable mode)."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
SCHEMA_DIR = REPO_ROOT / "workflow" / "schemas"
CONFIG_DIR = REPO_ROOT / "config"
REFERENCE_DIR = CONFIG_DIR / "reference"
CATALOG_PATH = CONFIG_DIR / "catalog.yaml"
CONFIG_PATH = CONFIG_DIR / "config.yaml"
SEED_DIR = CONFIG_DIR / "seeds"  # copies of ../shared/seeds (the OCR text of the documents)
