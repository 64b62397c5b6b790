# The workflow is workflow/Snakefile; this file lets `snakemake` run from the repository
# root. An include keeps the including file's default target, so name the workflow's.
include: "workflow/Snakefile"


workflow.default_target = "all"
