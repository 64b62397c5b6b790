"""Snakemake script: aggregate all check files into results/ledger.{md,csv} and write the
report's pages (servorepro.jobs, served by the run's job server when there is one)."""

import sys

from servorepro.jobserver import run

snakemake = globals()["snakemake"]  # injected by Snakemake's script directive

sys.exit(run({
    "kind": "ledger",
    "rule": snakemake.rule,
    "log": snakemake.log[0],
    "catalog": snakemake.input.catalog,
    "checks": {name: snakemake.input[name] for name in snakemake.params.targets},
    "references": list(snakemake.input.references),
    "outputs": {k: snakemake.output[k] for k in ("csv", "md", "front")},
}))
