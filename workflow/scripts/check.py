"""Snakemake script: fail when any entry's outcome differs from what its reference expects."""

import sys
from pathlib import Path

from servorepro.ledger import mismatches
from servorepro.reference import load_reference

snakemake = globals()["snakemake"]

checks = {name: Path(snakemake.input[name]) for name in snakemake.params.targets}
references = {}
for path in snakemake.input.references:
    ref = load_reference(path)
    references[ref.doc] = ref
# Every entry must have been evaluated exactly once in a complete check file: a truncated
# or header-only file fails here rather than passing as "no mismatches".
problems = mismatches(checks, references)
report = "\n".join(problems) if problems else f"all entries as expected ({len(checks)} targets)"
Path(snakemake.log[0]).write_text(report + "\n")
if problems:
    print("Reference checks differ from what the reference files expect:\n" + report,
          file=sys.stderr)
    sys.exit(1)
