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


# Chapter 3 -------------------------------------------------------------------------------

def hirai_ch3(*keys):
    return {"ch3": {k: config["hirai"]["ch3"][k] for k in keys}}


rule hirai_fig3_2:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_2"),
    params:
        settings=hirai_ch3("omega"),
    log:
        "logs/hirai/hirai_fig3_2.log",
    benchmark:
        "logs/benchmark/hirai_fig3_2.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_3:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_3"),
    params:
        settings=hirai_ch3("zeta", "omega"),
    log:
        "logs/hirai/hirai_fig3_3.log",
    benchmark:
        "logs/benchmark/hirai_fig3_3.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_4:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_4"),
    params:
        settings=hirai_ch3("zeta", "omega"),
    log:
        "logs/hirai/hirai_fig3_4.log",
    benchmark:
        "logs/benchmark/hirai_fig3_4.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_5:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_5"),
    params:
        settings=hirai_ch3("zeta", "omega", "dde", "fig3_5"),
    log:
        "logs/hirai/hirai_fig3_5.log",
    benchmark:
        "logs/benchmark/hirai_fig3_5.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_6:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_6"),
    params:
        settings=hirai_ch3("omega", "dde", "fig3_6"),
    log:
        "logs/hirai/hirai_fig3_6.log",
    benchmark:
        "logs/benchmark/hirai_fig3_6.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_10:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_10"),
    params:
        settings=hirai_ch3("fig3_10"),
    log:
        "logs/hirai/hirai_fig3_10.log",
    benchmark:
        "logs/benchmark/hirai_fig3_10.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_12:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_12"),
    params:
        settings=hirai_ch3("fig3_10"),
    log:
        "logs/hirai/hirai_fig3_12.log",
    benchmark:
        "logs/benchmark/hirai_fig3_12.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_11:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_11"),
    params:
        settings=hirai_ch3("fig3_11"),
    log:
        "logs/hirai/hirai_fig3_11.log",
    benchmark:
        "logs/benchmark/hirai_fig3_11.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_13:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_13"),
    params:
        settings=hirai_ch3("fig3_11"),
    log:
        "logs/hirai/hirai_fig3_13.log",
    benchmark:
        "logs/benchmark/hirai_fig3_13.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_16:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_16"),
    params:
        settings=hirai_ch3("relay", "fig3_16"),
    log:
        "logs/hirai/hirai_fig3_16.log",
    benchmark:
        "logs/benchmark/hirai_fig3_16.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_17:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_17"),
    params:
        settings=hirai_ch3("relay", "fig3_17"),
    log:
        "logs/hirai/hirai_fig3_17.log",
    benchmark:
        "logs/benchmark/hirai_fig3_17.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_19:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_19"),
    params:
        settings=hirai_ch3("relay", "fig3_19"),
    log:
        "logs/hirai/hirai_fig3_19.log",
    benchmark:
        "logs/benchmark/hirai_fig3_19.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_20:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_20"),
    params:
        settings=hirai_ch3("relay", "L_family", "fig3_20"),
    log:
        "logs/hirai/hirai_fig3_20.log",
    benchmark:
        "logs/benchmark/hirai_fig3_20.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_21:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_21"),
    params:
        settings=hirai_ch3("relay", "fig3_21"),
    log:
        "logs/hirai/hirai_fig3_21.log",
    benchmark:
        "logs/benchmark/hirai_fig3_21.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_22:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_22"),
    params:
        settings=hirai_ch3("relay", "L_family", "fig3_22_23"),
    log:
        "logs/hirai/hirai_fig3_22.log",
    benchmark:
        "logs/benchmark/hirai_fig3_22.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_23:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_23"),
    params:
        settings=hirai_ch3("relay", "L_family", "fig3_22_23"),
    log:
        "logs/hirai/hirai_fig3_23.log",
    benchmark:
        "logs/benchmark/hirai_fig3_23.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig3_24:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig3_24"),
    params:
        settings=hirai_ch3("relay", "fig3_24"),
    log:
        "logs/hirai/hirai_fig3_24.log",
    benchmark:
        "logs/benchmark/hirai_fig3_24.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


# Chapters 4-5 ----------------------------------------------------------------------------

def hirai_ch4_5(*keys):
    return {"ch4_5": {k: config["hirai"]["ch4_5"][k] for k in keys}}


rule hirai_fig4_4:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_4"),
    params:
        settings=hirai_ch4_5("motor", "fig4_4"),
    log:
        "logs/hirai/hirai_fig4_4.log",
    benchmark:
        "logs/benchmark/hirai_fig4_4.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_6:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_6"),
    params:
        settings=hirai_ch4_5("motor", "fig4_6"),
    log:
        "logs/hirai/hirai_fig4_6.log",
    benchmark:
        "logs/benchmark/hirai_fig4_6.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_7:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_7"),
    params:
        settings=hirai_ch4_5("motor", "fig4_7"),
    log:
        "logs/hirai/hirai_fig4_7.log",
    benchmark:
        "logs/benchmark/hirai_fig4_7.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_11:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_11"),
    params:
        settings=hirai_ch4_5("motor", "fig4_11"),
    log:
        "logs/hirai/hirai_fig4_11.log",
    benchmark:
        "logs/benchmark/hirai_fig4_11.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_12:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_12"),
    params:
        settings=hirai_ch4_5("motor", "fig4_12"),
    log:
        "logs/hirai/hirai_fig4_12.log",
    benchmark:
        "logs/benchmark/hirai_fig4_12.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_13:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_13"),
    params:
        settings=hirai_ch4_5("motor", "fig4_13"),
    log:
        "logs/hirai/hirai_fig4_13.log",
    benchmark:
        "logs/benchmark/hirai_fig4_13.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_14:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_14"),
    params:
        settings=hirai_ch4_5("motor", "fig4_14"),
    log:
        "logs/hirai/hirai_fig4_14.log",
    benchmark:
        "logs/benchmark/hirai_fig4_14.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_15:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_15"),
    params:
        settings=hirai_ch4_5("motor", "fig4_15"),
    log:
        "logs/hirai/hirai_fig4_15.log",
    benchmark:
        "logs/benchmark/hirai_fig4_15.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_16:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_16"),
    params:
        settings=hirai_ch4_5("motor", "fig4_16"),
    log:
        "logs/hirai/hirai_fig4_16.log",
    benchmark:
        "logs/benchmark/hirai_fig4_16.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_8:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_8"),
    params:
        settings=hirai_ch4_5("motor", "fig4_8"),
    log:
        "logs/hirai/hirai_fig4_8.log",
    benchmark:
        "logs/benchmark/hirai_fig4_8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_17:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_17"),
    params:
        settings=hirai_ch4_5("motor", "fig4_17"),
    log:
        "logs/hirai/hirai_fig4_17.log",
    benchmark:
        "logs/benchmark/hirai_fig4_17.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_18:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_18"),
    params:
        settings=hirai_ch4_5("motor", "fig4_18"),
    log:
        "logs/hirai/hirai_fig4_18.log",
    benchmark:
        "logs/benchmark/hirai_fig4_18.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_20:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_20"),
    params:
        settings=hirai_ch4_5("motor", "fig4_20"),
    log:
        "logs/hirai/hirai_fig4_20.log",
    benchmark:
        "logs/benchmark/hirai_fig4_20.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig4_21:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig4_21"),
    params:
        settings=hirai_ch4_5("motor", "fig4_21"),
    log:
        "logs/hirai/hirai_fig4_21.log",
    benchmark:
        "logs/benchmark/hirai_fig4_21.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_4:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_4"),
    params:
        settings=hirai_ch4_5("inertial", "fig5_4"),
    log:
        "logs/hirai/hirai_fig5_4.log",
    benchmark:
        "logs/benchmark/hirai_fig5_4.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_5:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_5"),
    params:
        settings=hirai_ch4_5("inertial", "fig5_5"),
    log:
        "logs/hirai/hirai_fig5_5.log",
    benchmark:
        "logs/benchmark/hirai_fig5_5.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_7:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_7"),
    params:
        settings=hirai_ch4_5("fig5_7"),
    log:
        "logs/hirai/hirai_fig5_7.log",
    benchmark:
        "logs/benchmark/hirai_fig5_7.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_9:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_9"),
    params:
        settings=hirai_ch4_5("fig5_7"),
    log:
        "logs/hirai/hirai_fig5_9.log",
    benchmark:
        "logs/benchmark/hirai_fig5_9.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_8:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_8"),
    params:
        settings=hirai_ch4_5("fig5_8"),
    log:
        "logs/hirai/hirai_fig5_8.log",
    benchmark:
        "logs/benchmark/hirai_fig5_8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule hirai_fig5_10:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_fig5_10"),
    params:
        settings=hirai_ch4_5("fig5_10"),
    log:
        "logs/hirai/hirai_fig5_10.log",
    benchmark:
        "logs/benchmark/hirai_fig5_10.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


# Chapter 3 verdicts without a figure (S-0, S-1) --------------------------------


rule hirai_text_ch3_s0:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_text_ch3_s0"),
    params:
        settings=hirai_ch3("zeta", "omega"),
    log:
        "logs/hirai/hirai_text_ch3_s0.log",
    benchmark:
        "logs/benchmark/hirai_text_ch3_s0.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule hirai_text_ch3_s1:
    input:
        reference="config/reference/hirai.yaml",
        catalog="config/catalog.yaml",
        code=code_files("hirai"),
    output:
        **target_outputs("hirai_text_ch3_s1"),
    params:
        settings=hirai_ch3("relay", "fig3_17", "fig3_24"),
    log:
        "logs/hirai/hirai_text_ch3_s1.log",
    benchmark:
        "logs/benchmark/hirai_text_ch3_s1.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"
