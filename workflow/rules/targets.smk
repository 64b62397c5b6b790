# One rule per figure or table, generated from the catalog (config/catalog.yaml): each
# computed item's `build:` block names the config keys its builder reads (the rule passes
# exactly those, so an edit reruns only what it affects), the shared steps it consumes and
# its resources. `snakemake --list-rules` shows one rule per target.

for _item in CATALOG.values():
    if not _item.build:
        continue

    rule:
        name:
            _item.target
        input:
            reference=f"config/reference/{_item.doc}.yaml",
            catalog="config/catalog.yaml",
            code=code_files(_item.doc),
            **{name: STEP_OUTPUTS[step] for name, step in _item.build.get("steps", {}).items()},
        output:
            **target_outputs(_item.target),
        params:
            settings=config_slice(config[_item.doc], _item.build["config"]),
        log:
            f"logs/{_item.doc}/{_item.target}.log",
        benchmark:
            f"logs/benchmark/{_item.target}.tsv"
        threads: 1
        resources:
            mem_mb=_item.build["mem_mb"],
            runtime=_item.build["runtime"],
        script:
            "../scripts/build_target.py"
