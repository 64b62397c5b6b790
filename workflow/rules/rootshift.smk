# 002 檜崎「安定制御のための一計算法」: one rule per figure (spec: shared/spec/002_rootshift.md).
# Each rule passes only the config it depends on, so an edit reruns only what it affects.


rule rootshift_fig1:
    input:
        reference="config/reference/rootshift.yaml",
        catalog="config/catalog.yaml",
        code=code_files("rootshift"),
    output:
        **target_outputs("rootshift_fig1"),
    params:
        settings={"example1": config["rootshift"]["example1"]},
    log:
        "logs/rootshift/rootshift_fig1.log",
    benchmark:
        "logs/benchmark/rootshift_fig1.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule rootshift_fig2:
    input:
        reference="config/reference/rootshift.yaml",
        catalog="config/catalog.yaml",
        code=code_files("rootshift"),
    output:
        **target_outputs("rootshift_fig2"),
    params:
        settings={"example1": config["rootshift"]["example1"]},
    log:
        "logs/rootshift/rootshift_fig2.log",
    benchmark:
        "logs/benchmark/rootshift_fig2.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule rootshift_fig3:
    input:
        reference="config/reference/rootshift.yaml",
        catalog="config/catalog.yaml",
        code=code_files("rootshift"),
    output:
        **target_outputs("rootshift_fig3"),
    params:
        settings={"example2": config["rootshift"]["example2"]},
    log:
        "logs/rootshift/rootshift_fig3.log",
    benchmark:
        "logs/benchmark/rootshift_fig3.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule rootshift_basin:
    input:
        reference="config/reference/rootshift.yaml",
        catalog="config/catalog.yaml",
        code=code_files("rootshift"),
    output:
        **target_outputs("rootshift_basin"),
    params:
        settings={k: config["rootshift"][k] for k in ("example1", "basin")},
    log:
        "logs/rootshift/rootshift_basin.log",
    benchmark:
        "logs/benchmark/rootshift_basin.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/build_target.py"
