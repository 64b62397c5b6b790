# 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」: one rule per figure or table
# (specs: shared/spec/001_ch1_2.md, 001_ch3.md, 001_ch4_5.md). Each rule passes only the
# config keys its builder reads, so an edit reruns only what it affects.


# Chapters 1-2 (and Appendix 1) ------------------------------------------------------------

def hirai_ch1_2(*keys):
    return {"ch1_2": {k: config["hirai"]["ch1_2"][k] for k in keys}}


rule hirai_fig1_6:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_6"),
    params:
        settings=hirai_ch1_2("fig1_6"),
    log:
        "logs/hirai/hirai_fig1_6.log",
    benchmark:
        "logs/benchmark/hirai_fig1_6.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_7:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_7"),
    params:
        settings=hirai_ch1_2("fig1_7"),
    log:
        "logs/hirai/hirai_fig1_7.log",
    benchmark:
        "logs/benchmark/hirai_fig1_7.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_8:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_8"),
    params:
        settings=hirai_ch1_2("fig1_8_9"),
    log:
        "logs/hirai/hirai_fig1_8.log",
    benchmark:
        "logs/benchmark/hirai_fig1_8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_9:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_9"),
    params:
        settings=hirai_ch1_2("fig1_8_9"),
    log:
        "logs/hirai/hirai_fig1_9.log",
    benchmark:
        "logs/benchmark/hirai_fig1_9.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_10:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_10"),
    params:
        settings=hirai_ch1_2("fig1_10_11"),
    log:
        "logs/hirai/hirai_fig1_10.log",
    benchmark:
        "logs/benchmark/hirai_fig1_10.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_11:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_11"),
    params:
        settings=hirai_ch1_2("fig1_10_11"),
    log:
        "logs/hirai/hirai_fig1_11.log",
    benchmark:
        "logs/benchmark/hirai_fig1_11.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig1_14:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig1_14"),
    params:
        settings=hirai_ch1_2("fig1_14"),
    log:
        "logs/hirai/hirai_fig1_14.log",
    benchmark:
        "logs/benchmark/hirai_fig1_14.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_5:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_5"),
    params:
        settings=hirai_ch1_2("relay", "fig2_5"),
    log:
        "logs/hirai/hirai_fig2_5.log",
    benchmark:
        "logs/benchmark/hirai_fig2_5.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_6:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_6"),
    params:
        settings=hirai_ch1_2("relay", "fig2_6"),
    log:
        "logs/hirai/hirai_fig2_6.log",
    benchmark:
        "logs/benchmark/hirai_fig2_6.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_8:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_8"),
    params:
        settings=hirai_ch1_2("relay", "fig2_8"),
    log:
        "logs/hirai/hirai_fig2_8.log",
    benchmark:
        "logs/benchmark/hirai_fig2_8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_9:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_9"),
    params:
        settings=hirai_ch1_2("relay", "fig2_9"),
    log:
        "logs/hirai/hirai_fig2_9.log",
    benchmark:
        "logs/benchmark/hirai_fig2_9.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_10:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_10"),
    params:
        settings=hirai_ch1_2("relay", "fig2_10"),
    log:
        "logs/hirai/hirai_fig2_10.log",
    benchmark:
        "logs/benchmark/hirai_fig2_10.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_11:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_11"),
    params:
        settings=hirai_ch1_2("relay", "fig2_11"),
    log:
        "logs/hirai/hirai_fig2_11.log",
    benchmark:
        "logs/benchmark/hirai_fig2_11.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_text_ch2_stability:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_text_ch2_stability"),
    params:
        settings=hirai_ch1_2("relay", "stability"),
    log:
        "logs/hirai/hirai_text_ch2_stability.log",
    benchmark:
        "logs/benchmark/hirai_text_ch2_stability.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_13:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_13"),
    params:
        settings=hirai_ch1_2("relay", "fig2_13"),
    log:
        "logs/hirai/hirai_fig2_13.log",
    benchmark:
        "logs/benchmark/hirai_fig2_13.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig2_14:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig2_14"),
    params:
        settings=hirai_ch1_2("relay", "fig2_14"),
    log:
        "logs/hirai/hirai_fig2_14.log",
    benchmark:
        "logs/benchmark/hirai_fig2_14.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_table_appendix:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_table_appendix"),
    params:
        settings=hirai_ch1_2("appendix"),
    log:
        "logs/hirai/hirai_table_appendix.log",
    benchmark:
        "logs/benchmark/hirai_table_appendix.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"
