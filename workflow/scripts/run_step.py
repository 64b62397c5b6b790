"""Snakemake script: run the shared step named by the rule (e.g. a parameter sweep).

The rule's named outputs are passed to the step, which writes each of them atomically. The
job runs in this run's pre-imported job server when there is one (servorepro.jobserver).
"""

import sys

from servorepro.jobserver import run

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

sys.exit(run({
    "kind": "step",
    "rule": snakemake.rule,
    "log": snakemake.log[0],
    "settings": dict(snakemake.params.settings),
    "outputs": dict(snakemake.output.items()),
}))
