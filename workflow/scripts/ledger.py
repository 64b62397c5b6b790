"""Snakemake script: aggregate all check files into results/ledger.{md,csv}."""

from pathlib import Path

from servorepro.catalog import load_catalog, load_documents
from servorepro.ledger import build_ledger, render_markdown, write_ledger
from servorepro.reference import load_reference
from servorepro.report import write_report_pages

snakemake = globals()["snakemake"]

catalog = load_catalog(snakemake.input.catalog)
checks = {name: Path(snakemake.input[name]) for name in snakemake.params.targets}
references = {}
for path in snakemake.input.references:
    ref = load_reference(path)
    references[ref.doc] = ref
ledger = build_ledger(catalog, checks, references)
write_ledger(ledger, render_markdown(ledger, catalog, checks, references),
             Path(snakemake.output.csv), Path(snakemake.output.md))
write_report_pages(ledger, catalog, load_documents(snakemake.input.catalog), checks,
                   references, Path(snakemake.output.front).parent)
Path(snakemake.log[0]).write_text(ledger["outcome"].value_counts().to_string() + "\n")
