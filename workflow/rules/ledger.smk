# The ledger aggregates every check file; the check rule fails when any entry's outcome
# differs from what its reference entry expects (the ledger stays for inspection).


rule ledger:
    input:
        unpack(check_inputs),
        catalog="config/catalog.yaml",
        references=[f"config/reference/{doc}.yaml" for doc in REFERENCES],
    output:
        md=f"{RESULTS}/ledger.md",
        csv=f"{RESULTS}/ledger.csv",
        report_dir=directory(f"{RESULTS}/report"),
    log:
        "logs/ledger.log",
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/ledger.py"


rule check:
    input:
        unpack(check_inputs),
        ledger=f"{RESULTS}/ledger.csv",
        references=[f"config/reference/{doc}.yaml" for doc in REFERENCES],
    output:
        touch(f"{RESULTS}/checks.ok"),
    log:
        "logs/check.log",
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/check.py"
