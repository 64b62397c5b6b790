# Reproduction pipeline for five classic Japanese control-engineering reports.
#
#   snakemake --cores all            full reproduction, ends with results/ledger.md
#   snakemake rootshift_fig1         one figure (its csv, png, svg and check.csv)
#   snakemake --list-rules           list every rule (one per figure or table)
#
# One rule per figure or table, generated from config/catalog.yaml (workflow/rules/targets.smk).

import sys

from snakemake.utils import update_config, validate

from servorepro.fileio import load_yaml

# config/config.yaml is read with the project's strict loader (file:line:column in YAML
# errors, duplicate keys and aliases refused, NaN/inf refused); --configfile/--config
# values given on the command line override it, as with Snakemake's configfile directive.
_overrides = dict(config)
config.clear()
config.update(load_yaml("config/config.yaml"))
update_config(config, _overrides)


validate(config, "workflow/schemas/config.schema.yaml")


# Front page of `snakemake --report results/report.html`: the ledger (written by the
# ledger rule, so build the pipeline before the report).
report: f"{config['results_dir']}/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/steps.smk"
include: "workflow/rules/targets.smk"
include: "workflow/rules/ledger.smk"


rule all:
    default_target: True
    # Every target is built through the check files the ledger and check rules read; its
    # figures are not listed here, so the report names the rule that made each one.
    input:
        f"{RESULTS}/ledger.md",
        f"{RESULTS}/checks.ok",


# A run that builds targets without the check rule (`snakemake rootshift_fig1`) still
# fails when a built target's entries differ from their expectation; the outputs stay for
# inspection (the full run's check rule does the same for every target).
onsuccess:
    from servorepro.ledger import mismatches

    built = {job.rule.name for job in workflow.dag.jobs} & set(CATALOG)
    files = {t: Path(target_outputs(t)["check_csv"]) for t in sorted(built)}
    problems = mismatches({t: p for t, p in files.items() if p.exists()}, REFERENCES)
    if problems:
        print("Reference checks differ from what the reference files expect:\n"
              + "\n".join(problems), file=sys.stderr)
        raise SystemExit(1)
