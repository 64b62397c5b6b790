"""Snakemake script: build the target named by the rule (see servorepro.pipeline).

All named inputs are offered to the builder; it takes the upstream files it declared
(``@target(name, inputs=...)``) and ignores the rest (reference, catalog, code). The job
runs in this run's pre-imported job server when there is one (servorepro.jobserver).
"""

import sys

from servorepro.jobserver import run

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

sys.exit(run({
    "kind": "target",
    "rule": snakemake.rule,
    "log": snakemake.log[0],
    "settings": dict(snakemake.params.settings),
    "reference": snakemake.input.reference,
    "catalog": snakemake.input.catalog,
    # output keys are the file extensions with "." written "_" (check_csv -> check.csv)
    "outputs": {k.replace("_", "."): v for k, v in snakemake.output.items()},
    "inputs": {k: v for k, v in snakemake.input.items() if isinstance(v, str)},
}))
