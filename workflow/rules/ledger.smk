# The ledger aggregates every check file; the check rule fails when any entry's outcome
# differs from what its reference entry expects (the ledger stays for inspection).


rule ledger:
    input:
        unpack(check_inputs),
        metas=[output_files(t)["meta_yaml"] for t in implemented_targets()],
        catalog="config/catalog.yaml",
        references=[f"config/reference/{doc}.yaml" for doc in REFERENCES],
    output:
        md=f"{RESULTS}/ledger.md",
        csv=f"{RESULTS}/ledger.csv",
        # The report pages are listed one by one (not a directory() output, which
        # Snakemake would delete recursively with whatever a user put there).
        front=f"{RESULTS}/report/workflow.rst",
        captions=[caption_file(t) for t in implemented_targets()],
        # One report item per document: its ledger, first in the document's category.
        ledgers=[
            report(
                f"{RESULTS}/report/{doc}.ledger.html",
                category=doc,
                subcategory=LEDGER_SUBCATEGORY,
                labels={"file": "ledger"},
            )
            for doc in DOCUMENTS
        ],
    log:
        "logs/ledger.log",
    benchmark:
        "logs/benchmark/ledger.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    params:
        targets=implemented_targets(),
        request=lambda w, input, output: job_request(
            "ledger",
            "ledger",
            "logs/ledger.log",
            catalog=input.catalog,
            checks={t: input[t] for t in implemented_targets()},
            references=list(input.references),
            outputs={k: output[k] for k in ("csv", "md", "front")},
        ),
    shell:
        JOB


rule check:
    input:
        unpack(check_inputs),
        ledger=f"{RESULTS}/ledger.csv",
        references=[f"config/reference/{doc}.yaml" for doc in REFERENCES],
    output:
        touch(f"{RESULTS}/checks.ok"),
    log:
        "logs/check.log",
    benchmark:
        "logs/benchmark/check.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    params:
        targets=implemented_targets(),
        request=lambda w, input: job_request(
            "check",
            "check",
            "logs/check.log",
            checks={t: input[t] for t in implemented_targets()},
            references=list(input.references),
        ),
    shell:
        JOB
