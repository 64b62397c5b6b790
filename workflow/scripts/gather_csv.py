"""Snakemake script: gather scattered CSV chunks into one file, sorted by a key column."""

from pathlib import Path

import pandas as pd

from servorepro.fileio import atomic_path

snakemake = globals()["snakemake"]

frames = [pd.read_csv(path) for path in snakemake.input.chunks]
gathered = pd.concat(frames, ignore_index=True).sort_values(snakemake.params.sort_by,
                                                            kind="stable")
if gathered[snakemake.params.sort_by].duplicated().any():
    raise ValueError(f"chunks overlap: duplicate '{snakemake.params.sort_by}' values")
with atomic_path(Path(snakemake.output[0])) as tmp:
    gathered.to_csv(tmp, index=False)
Path(snakemake.log[0]).write_text(f"{len(frames)} chunks, {len(gathered)} rows\n")
