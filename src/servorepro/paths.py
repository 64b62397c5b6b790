"""Where the project's data files live: the checkout, or the copy inside an installed wheel.

In a checkout (and an editable install) the files are read from the repository itself, so
an edit takes effect at once. A wheel (``pip install .``) carries a copy of ``config/``
(catalog, config, reference files, seeds) and ``workflow/schemas/`` under
``servorepro/_data`` with the same layout, so the library and the CLI work anywhere.
"""

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_CHECKOUT = _PACKAGE.parents[1]
_PACKAGED = _PACKAGE / "_data"

#: The folder holding ``config/`` and ``workflow/schemas/``: the checkout when this module
#: runs from one, else the data packaged with the wheel.
REPO_ROOT = _CHECKOUT if (_CHECKOUT / "config" / "catalog.yaml").is_file() else _PACKAGED
SCHEMA_DIR = REPO_ROOT / "workflow" / "schemas"
CONFIG_DIR = REPO_ROOT / "config"
REFERENCE_DIR = CONFIG_DIR / "reference"
CATALOG_PATH = CONFIG_DIR / "catalog.yaml"
CONFIG_PATH = CONFIG_DIR / "config.yaml"
SEED_DIR = CONFIG_DIR / "seeds"  # copies of ../shared/seeds (the OCR text of the documents)
