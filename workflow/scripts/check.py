"""Snakemake script: fail when any entry's outcome differs from what its reference expects."""

import sys
from pathlib import Path

from servorepro.catalog import DOCS
from servorepro.ledger import mismatches

snakemake = globals()["snakemake"]

checks = {name: Path(path) for name, path in snakemake.input.items()
          if name.split("_", 1)[0] in DOCS}
problems = mismatches(checks)
report = "\n".join(problems) if problems else f"all entries as expected ({len(checks)} targets)"
Path(snakemake.log[0]).write_text(report + "\n")
if problems:
    print("Reference checks differ from what the reference files expect:\n" + report,
          file=sys.stderr)
    sys.exit(1)
