"""Snakemake script: fail when any entry's outcome differs from what its reference expects
(servorepro.jobs, served by the run's job server when there is one)."""

import sys

from servorepro.jobserver import run

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

sys.exit(run({
    "kind": "check",
    "rule": snakemake.rule,
    "log": snakemake.log[0],
    "checks": {name: snakemake.input[name] for name in snakemake.params.targets},
    "references": list(snakemake.input.references),
}))
