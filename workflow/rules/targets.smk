# One rule per figure or table, generated from the catalog (config/catalog.yaml): each
# computed item's `build:` block names the config keys its builder reads (the rule passes
# exactly those, so an edit reruns only what it affects), the shared steps it consumes and
# its resources. `snakemake --list-rules` shows one rule per target.

for _item in CATALOG.values():
    if not _item.build:
        continue
    _log = f"logs/{_item.doc}/{_item.target}.log"
    _settings = config_slice(config[_item.doc], _item.build["config"])

    rule:
        name:
            _item.target
        input:
            **{
                name: STEP_OUTPUTS[step]
                for name, step in _item.build.get("steps", {}).items()
            },
            reference=f"config/reference/{_item.doc}.yaml",
            catalog="config/catalog.yaml",
            code=code_fingerprint(_item.doc),
        output:
            **target_outputs(_item.target),
        log:
            _log,
        benchmark:
            f"logs/benchmark/{_item.target}.tsv"
        threads: 1
        resources:
            mem_mb=_item.build["mem_mb"],
            runtime=_item.build["runtime"],
        params:
            # what Snakemake compares to rerun the job when the config changes (a param
            # built from the job's input or output, like the request, is not compared)
            settings=_settings,
            # output keys are the file extensions with "." written "_" (check_csv ->
            # check.csv); all named inputs are offered, the builder takes what it declared
            request=lambda w, input, output, t=_item.target, log_file=_log, s=_settings: job_request(
                "target",
                t,
                log_file,
                settings=s,
                reference=input.reference,
                catalog=input.catalog,
                outputs={k.replace("_", "."): v for k, v in output.items()},
                inputs={k: v for k, v in input.items() if isinstance(v, str)},
            ),
        shell:
            JOB
