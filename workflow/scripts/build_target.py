"""Snakemake script: build the target named by the rule (see servorepro.pipeline).

All named inputs are offered to the builder; it takes the upstream files it declared
(``@target(name, inputs=...)``) and ignores the rest (reference, catalog, code).
"""

import logging
from pathlib import Path

from servorepro.pipeline import OUTPUT_EXTENSIONS, build_target

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

logging.basicConfig(filename=snakemake.log[0], filemode="w", level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
try:
    outputs = {ext: Path(getattr(snakemake.output, ext.replace(".", "_")))
               for ext in OUTPUT_EXTENSIONS}
    upstream = {k: Path(v) for k, v in snakemake.input.items() if isinstance(v, str)}
    build_target(snakemake.rule, dict(snakemake.params.settings), snakemake.input.reference,
                 outputs, snakemake.input.catalog, upstream)
except Exception:
    logging.exception("target %s failed", snakemake.rule)
    raise
