# Shared steps (config/catalog.yaml `steps:`): expensive work several targets consume.
# A step with `scatter: <key>` is split into config[doc][key] jobs (cases i::n) and the
# chunks are gathered in order, so a finer sweep spreads over a cluster; one chunk (the
# default) is the same computation in one job.

STEPS = load_steps("config/catalog.yaml")
STEP_OUTPUTS = {name: f"{RESULTS}/{step['output']}" for name, step in STEPS.items()}


def step_chunks(name):
    step = STEPS[name]
    return range(config[step["doc"]][step["scatter"]]) if "scatter" in step else None


def chunk_settings(settings, chunks, wildcards):
    """The config slice of one job of a step: with its chunk when the step is scattered."""
    if chunks is None:
        return settings
    return {**settings, "chunk": {"index": int(wildcards.chunk), "count": len(chunks)}}


for _name, _step in STEPS.items():
    _chunks = step_chunks(_name)
    _settings = config_slice(config[_step["doc"]], _step["config"])
    _log = (
        f"logs/{_step['doc']}/{_name}"
        + ("_{chunk}" if _chunks is not None else "")
        + ".log"
    )
    _chunk_file = (
        f"{RESULTS}/{_step['doc']}/{_name.removeprefix(_step['doc'] + '_')}_chunks/"
        "chunk{chunk}.csv"
    )

    rule:
        name:
            _name
        input:
            code=code_fingerprint(_step["doc"]),
        output:
            **{STEP_OUTPUT: _chunk_file if _chunks is not None else STEP_OUTPUTS[_name]},
        log:
            _log,
        benchmark:
            f"logs/benchmark/{_name}"
            + ("_{chunk}" if _chunks is not None else "")
            + ".tsv"
        wildcard_constraints:
            chunk=r"\d+",
        # a step gates the targets that consume it: started first, so no core waits for it
        priority: 1
        threads: 1
        resources:
            mem_mb=_step["mem_mb"],
            runtime=_step["runtime"],
        params:
            # compared by Snakemake to rerun the job when the config changes (see targets.smk)
            settings=(
                (lambda w, s=_settings, n=_chunks: chunk_settings(s, n, w))
                if _chunks is not None
                else _settings
            ),
            request=lambda w, output, r=_name, log_file=_log, s=_settings, n=_chunks: job_request(
                "step",
                r,
                log_file.format(**dict(w.items())),
                settings=chunk_settings(s, n, w),
                outputs=dict(output.items()),
            ),
        shell:
            JOB

    if _chunks is not None:

        rule:
            name:
                f"{_name}_gather"
            input:
                chunks=expand(_chunk_file, chunk=_chunks),
            output:
                STEP_OUTPUTS[_name],
            log:
                f"logs/{_step['doc']}/{_name}_gather.log",
            benchmark:
                f"logs/benchmark/{_name}_gather.tsv"
            resources:
                mem_mb=1000,
                runtime=5,
            params:
                sort_by="case",
                request=lambda w, input, output, r=_name, d=_step["doc"]: job_request(
                    "gather",
                    f"{r}_gather",
                    f"logs/{d}/{r}_gather.log",
                    chunks=list(input.chunks),
                    sort_by="case",
                    output=output[0],
                ),
            shell:
                JOB
