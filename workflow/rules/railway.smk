# 004 谷藤・永江「鉄道車両のアクティブ制振 … H∞制御則」: one rule per figure/table and the
# shared gamma sweep (spec: shared/spec/004_railway_hinf.md). Each rule passes only the
# config it depends on.

RAILWAY_BASE = ("vehicle", "weights", "backoff", "methods")


def railway_settings(*keys):
    return {k: config["railway"][k] for k in RAILWAY_BASE + keys}


rule railway_table1:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_table1"),
    params:
        settings=railway_settings("frequency_hz"),
    log:
        "logs/railway/railway_table1.log",
    benchmark:
        "logs/benchmark/railway_table1.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule railway_fig4:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_fig4"),
    params:
        settings=railway_settings("fig4"),
    log:
        "logs/railway/railway_fig4.log",
    benchmark:
        "logs/benchmark/railway_fig4.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/build_target.py"


rule railway_gamma_sweep:
    input:
        code=code_files("railway"),
    output:
        sweep=f"{RESULTS}/railway/steps/gamma_sweep.csv",
    params:
        settings=railway_settings("gamma_sweep", "sampling"),
    log:
        "logs/railway/railway_gamma_sweep.log",
    benchmark:
        "logs/benchmark/railway_gamma_sweep.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    script:
        "../scripts/run_step.py"


rule railway_fig5:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
        sweep=f"{RESULTS}/railway/steps/gamma_sweep.csv",
    output:
        **target_outputs("railway_fig5"),
    params:
        settings=railway_settings("gamma_sweep"),
    log:
        "logs/railway/railway_fig5.log",
    benchmark:
        "logs/benchmark/railway_fig5.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_fig6:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_fig6"),
    params:
        settings=railway_settings("design_gamma", "frequency_hz", "fig6", "sampling"),
    log:
        "logs/railway/railway_fig6.log",
    benchmark:
        "logs/benchmark/railway_fig6.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_table2:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_table2"),
    params:
        settings=railway_settings("design_gamma"),
    log:
        "logs/railway/railway_table2.log",
    benchmark:
        "logs/benchmark/railway_table2.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_fig7:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
        sweep=f"{RESULTS}/railway/steps/gamma_sweep.csv",
    output:
        **target_outputs("railway_fig7"),
    params:
        settings=railway_settings("design_gamma", "frequency_hz", "fig6", "sampling"),
    log:
        "logs/railway/railway_fig7.log",
    benchmark:
        "logs/benchmark/railway_fig7.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_fig8:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_fig8"),
    params:
        settings=railway_settings("frequency_hz", "mass", "sampling"),
    log:
        "logs/railway/railway_fig8.log",
    benchmark:
        "logs/benchmark/railway_fig8.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_fig9:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_fig9"),
    params:
        settings=railway_settings("mass", "fig9"),
    log:
        "logs/railway/railway_fig9.log",
    benchmark:
        "logs/benchmark/railway_fig9.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_fig10:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_fig10"),
    params:
        settings=railway_settings("mass", "fig9", "lqg"),
    log:
        "logs/railway/railway_fig10.log",
    benchmark:
        "logs/benchmark/railway_fig10.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/build_target.py"


rule railway_weight_study:
    input:
        reference="config/reference/railway.yaml",
        catalog="config/catalog.yaml",
        code=code_files("railway"),
    output:
        **target_outputs("railway_weight_study"),
    params:
        settings=railway_settings("design_gamma", "weight_study"),
    log:
        "logs/railway/railway_weight_study.log",
    benchmark:
        "logs/benchmark/railway_weight_study.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=20,
    script:
        "../scripts/build_target.py"
