# 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」: one rule per figure/table
# (spec: shared/spec/003_sensitivity.md).


rule sensitivity_table_examples:
    input:
        reference="config/reference/sensitivity.yaml",
        catalog="config/catalog.yaml",
        code=code_files("sensitivity"),
    output:
        **target_outputs("sensitivity_table_examples"),
    params:
        settings=config["sensitivity"],
    log:
        "logs/sensitivity/sensitivity_table_examples.log",
    benchmark:
        "logs/benchmark/sensitivity_table_examples.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule sensitivity_fig4:
    input:
        reference="config/reference/sensitivity.yaml",
        catalog="config/catalog.yaml",
        code=code_files("sensitivity"),
    output:
        **target_outputs("sensitivity_fig4"),
    params:
        settings=config["sensitivity"],
    log:
        "logs/sensitivity/sensitivity_fig4.log",
    benchmark:
        "logs/benchmark/sensitivity_fig4.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule sensitivity_transient:
    input:
        reference="config/reference/sensitivity.yaml",
        catalog="config/catalog.yaml",
        code=code_files("sensitivity"),
    output:
        **target_outputs("sensitivity_transient"),
    params:
        settings=config["sensitivity"],
    log:
        "logs/sensitivity/sensitivity_transient.log",
    benchmark:
        "logs/benchmark/sensitivity_transient.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"
