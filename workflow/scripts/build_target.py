"""Snakemake script: build the target named by the rule (see servorepro.pipeline).

All named inputs are offered to the builder; it takes the upstream files it declared
(``@target(name, inputs=...)``) and ignores the rest (reference, catalog, code).
"""

import logging
import sys
from pathlib import Path

from servorepro.pipeline import OUTPUT_EXTENSIONS, build_target

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

logging.basicConfig(filename=snakemake.log[0], filemode="w", level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
# Everything goes to the log file; progress lines (servorepro.progress) and warnings (also
# Python warnings) to the console as well, so a long job is seen working.
console = logging.StreamHandler(sys.stderr)
console.addFilter(lambda r: getattr(r, "progress", False) or r.levelno >= logging.WARNING)
console.setFormatter(logging.Formatter(f"{snakemake.rule}: %(levelname)s %(message)s"))
logging.getLogger().addHandler(console)
logging.captureWarnings(True)
try:
    outputs = {ext: Path(getattr(snakemake.output, ext.replace(".", "_")))
               for ext in OUTPUT_EXTENSIONS}
    upstream = {k: Path(v) for k, v in snakemake.input.items() if isinstance(v, str)}
    build_target(snakemake.rule, dict(snakemake.params.settings), snakemake.input.reference,
                 outputs, snakemake.input.catalog, upstream)
except Exception:
    logging.exception("target %s failed", snakemake.rule)
    raise
