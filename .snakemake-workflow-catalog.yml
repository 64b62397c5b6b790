# Metadata for the Snakemake workflow catalog (https://snakemake.github.io/snakemake-workflow-catalog).
usage:
  mandatory-flags:
    desc: >-
      None beyond the number of cores. Run from the repository root after
      `bash scripts/setup.sh` (the pinned Python environment, see README.md):
      `snakemake --cores all` builds every figure and table, the ledger
      (results/ledger.md) and the checks; `bash scripts/reproduce.sh` does the same
      and then writes the HTML report (results/report.html).
    flags: --cores all
  software-stack-deployment:
    conda: false
    singularity: false
    singularity+conda: false
  report: true
