# 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」 (spec: shared/spec/000_hydraulic.md).
# The Table 1 grid is solved once (rule hydraulic_sweep); every figure/table consumes it.
# Each rule passes only the config it depends on.

HYD = config["hydraulic"]
HYD_SWEEP = f"{RESULTS}/hydraulic/hydraulic_sweep.csv"


def hyd_settings(*keys):
    return {k: HYD[k] for k in ("treatment", "fast", "reference", *keys)}


# Scatter: the grid is split into `sweep_chunks` jobs (cases i::n), so a finer sweep or the
# slow relief-valve treatment spreads over a cluster; gather: the chunks concatenated in
# grid order. One chunk (the default) is the same computation in one job.
HYD_CHUNKS = range(HYD["sweep_chunks"])


rule hydraulic_sweep:
    input:
        code=code_files("hydraulic"),
    output:
        sweep=f"{RESULTS}/hydraulic/sweep_chunks/chunk{{chunk}}.csv",
    params:
        settings=lambda w: {**hyd_settings("grid"),
                            "chunk": {"index": int(w.chunk), "count": len(HYD_CHUNKS)}},
    wildcard_constraints:
        chunk=r"\d+",
    log:
        "logs/hydraulic/hydraulic_sweep_{chunk}.log",
    benchmark:
        "logs/benchmark/hydraulic_sweep_{chunk}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/run_step.py"


rule hydraulic_sweep_gather:
    input:
        chunks=expand(f"{RESULTS}/hydraulic/sweep_chunks/chunk{{chunk}}.csv", chunk=HYD_CHUNKS),
    output:
        HYD_SWEEP,
    params:
        sort_by="case",
    log:
        "logs/hydraulic/hydraulic_sweep_gather.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/gather_csv.py"


rule hydraulic_table1:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_table1"),
    params:
        settings=hyd_settings("grid"),
    log:
        "logs/hydraulic/hydraulic_table1.log",
    benchmark:
        "logs/benchmark/hydraulic_table1.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hydraulic_fig7:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_fig7"),
    params:
        settings=hyd_settings("fig7"),
    log:
        "logs/hydraulic/hydraulic_fig7.log",
    benchmark:
        "logs/benchmark/hydraulic_fig7.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hydraulic_fig8:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_fig8"),
    params:
        settings=hyd_settings("fig8"),
    log:
        "logs/hydraulic/hydraulic_fig8.log",
    benchmark:
        "logs/benchmark/hydraulic_fig8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hydraulic_fig9:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_fig9"),
    params:
        settings=hyd_settings("fig9", "table2"),
    log:
        "logs/hydraulic/hydraulic_fig9.log",
    benchmark:
        "logs/benchmark/hydraulic_fig9.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/build_target.py"


rule hydraulic_table2:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_table2"),
    params:
        settings=hyd_settings("table2"),
    log:
        "logs/hydraulic/hydraulic_table2.log",
    benchmark:
        "logs/benchmark/hydraulic_table2.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hydraulic_text_values:
    input:
        reference="config/reference/hydraulic.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hydraulic"),
        sweep=HYD_SWEEP,
    output:
        **target_outputs("hydraulic_text_values"),
    params:
        settings=hyd_settings("text_values"),
    log:
        "logs/hydraulic/hydraulic_text_values.log",
    benchmark:
        "logs/benchmark/hydraulic_text_values.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"
