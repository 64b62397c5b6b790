"""Snakemake script: gather scattered CSV chunks into one file, sorted by a key column
(servorepro.jobs, served by the run's job server when there is one)."""

import sys

from servorepro.jobserver import run

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

sys.exit(run({
    "kind": "gather",
    "rule": snakemake.rule,
    "log": snakemake.log[0],
    "chunks": list(snakemake.input.chunks),
    "sort_by": snakemake.params.sort_by,
    "output": snakemake.output[0],
}))
