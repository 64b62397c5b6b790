"""Snakemake script: run the shared step named by the rule (e.g. a parameter sweep).

The rule's named outputs are passed to the step, which writes each of them atomically.
"""

import logging
import sys
from pathlib import Path

from servorepro.pipeline import run_step

snakemake = globals()["snakemake"]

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
    outputs = {k: Path(v) for k, v in snakemake.output.items()}
    run_step(snakemake.rule, dict(snakemake.params.settings), outputs)
except Exception:
    logging.exception("step %s failed", snakemake.rule)
    raise
