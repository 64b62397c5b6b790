"""Snakemake script: run the shared step named by the rule (e.g. a parameter sweep).

The rule's named outputs are passed to the step, which writes each of them atomically.
"""

import logging
from pathlib import Path

from servorepro.pipeline import run_step

snakemake = globals()["snakemake"]

logging.basicConfig(filename=snakemake.log[0], filemode="w", level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
try:
    outputs = {k: Path(v) for k, v in snakemake.output.items()}
    run_step(snakemake.rule, dict(snakemake.params.settings), outputs)
except Exception:
    logging.exception("step %s failed", snakemake.rule)
    raise
