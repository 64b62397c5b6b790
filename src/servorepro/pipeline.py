"""Building one target: run its builder, check it against the reference, write outputs.

The builders and steps are registered in :mod:`servorepro.registry` (the contract); this
module owns everything around a builder (config slice, caption, checks, files), so that
Snakemake's rules and ``servorepro build`` build a target in the same way.
"""

from __future__ import annotations

import contextlib
import logging
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from .catalog import Item, config_slice, load_catalog, load_documents, load_steps
from .config_checks import check_config
from .figures import add_caption, save_figure
from .fileio import InputError, atomic_path, load_yaml, validate, write_text
from .ledger import basis_of, outcome_of
from .paths import CATALOG_PATH, CONFIG_PATH, REFERENCE_DIR
from .reference import AGREEMENT_KINDS, Reference, evaluate, load_reference
from .registry import BUILDERS, STEPS, Registration, TargetResult, load_builders

__all__ = ["OUTPUT_EXTENSIONS", "TargetResult", "build_from_repo", "build_target", "builders",
           "load_config", "output_paths", "run_step"]

log = logging.getLogger(__name__)


# What every target writes; the check file last (its presence means the target is complete).
OUTPUT_EXTENSIONS = ("csv", "png", "svg", "meta.yaml", "check.csv")
# The key of a step's one output file (its rule's named output, workflow/rules/steps.smk).
STEP_OUTPUT = "sweep"


def builders(doc: str | None = None,
             catalog_path: str | Path = CATALOG_PATH) -> dict[str, Registration]:
    """Registered builders of one document or of all, importing the builder modules the
    catalog lists for it (``documents: <doc>: builders:``).

    Parameters
    ----------
    doc : str, optional
        Document key (``"railway"``); all documents when None.
    catalog_path : str or Path
        The catalog file.

    Returns
    -------
    dict
        Target name -> :class:`~servorepro.registry.Registration`.

    Raises
    ------
    InputError
        For a document the catalog does not list.
    """
    documents = load_documents(catalog_path)
    if doc is not None and doc not in documents:
        raise InputError(f"unknown document '{doc}'; documents: {sorted(documents)}")
    for name, meta in documents.items():
        if doc is None or name == doc:
            load_builders(meta["builders"])
    catalog = load_catalog(catalog_path)
    return {k: v for k, v in BUILDERS.items()
            if doc is None or (k in catalog and catalog[k].doc == doc)}


def run_step(name: str, settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """Run shared step ``name``; it must write every file of ``outputs``.

    Parameters
    ----------
    name : str
        Step name (the catalog's ``steps:``).
    settings : dict
        The step's config slice.
    outputs : dict
        Output key (:data:`STEP_OUTPUT`) -> file to write.

    Raises
    ------
    InputError
        For a step the catalog or the registry does not know.
    RuntimeError
        When the step returns without writing one of ``outputs``.
    """
    steps = load_steps()
    if name not in steps:
        raise InputError(f"unknown step '{name}'; catalog steps: {sorted(steps)}")
    builders(steps[name]["doc"])  # the document's builder modules register its steps
    if name not in STEPS:
        raise InputError(f"unknown step '{name}'; registered steps: {sorted(STEPS)}")
    log.info("running step %s", name)
    STEPS[name](settings, outputs)
    missing = [str(p) for p in outputs.values() if not Path(p).exists()]
    if missing:
        raise RuntimeError(f"step '{name}' did not write {missing}")


def output_paths(target_name: str, results_dir: str | Path = "results",
                 doc: str | None = None) -> dict[str, Path]:
    """The files target ``target_name`` writes, keyed by extension, in
    ``<results_dir>/<doc>/``.

    Parameters
    ----------
    target_name : str
        Catalog target.
    results_dir : str or Path
        The results folder.
    doc : str, optional
        The target's document; looked up in the catalog when not given.

    Returns
    -------
    dict
        Extension (:data:`OUTPUT_EXTENSIONS`) -> path.

    Raises
    ------
    InputError
        For a target the catalog does not list (when ``doc`` is not given).
    """
    if doc is None:
        catalog = load_catalog()
        if target_name not in catalog:
            raise InputError(f"unknown target '{target_name}'; see `servorepro list`")
        doc = catalog[target_name].doc
    stem = Path(results_dir) / doc / target_name
    return {ext: Path(f"{stem}.{ext}") for ext in OUTPUT_EXTENSIONS}


def load_config(path: str | Path = CONFIG_PATH) -> dict[str, Any]:
    """Load ``config/config.yaml`` and validate it: the schema, then
    :func:`servorepro.config_checks.check_config` (as the Snakefile does).

    Parameters
    ----------
    path : str or Path
        The config file.

    Returns
    -------
    dict
        The validated config.

    Raises
    ------
    InputError
        Naming the field, for invalid YAML, a schema violation or a failed config check.
    """
    config = load_yaml(path)
    validate(config, "config.schema.yaml", f"config {path}")
    check_config(config)
    return config


def build_target(name: str, settings: dict[str, Any], reference_path: str | Path,
                 outputs: dict[str, Path], catalog_path: str | Path = CATALOG_PATH,
                 inputs: dict[str, Path] | None = None) -> pd.DataFrame:
    """Build target ``name`` and write its outputs (:data:`OUTPUT_EXTENSIONS`): the table,
    the figure, ``meta.yaml`` (caption, parameters, corrections and assumptions, for the
    report) and the checks, each atomically and the checks last.

    Parameters
    ----------
    name : str
        Catalog target.
    settings : dict
        The rule's config slice (the catalog's ``build: config:`` keys).
    reference_path : str or Path
        The document's reference file.
    outputs : dict
        Extension -> path, as :func:`output_paths` gives.
    catalog_path : str or Path
        The catalog file.
    inputs : dict, optional
        The upstream files the builder declared (``@target(name, inputs=...)``).

    Returns
    -------
    pandas.DataFrame
        The check rows (:data:`servorepro.reference.CHECK_COLUMNS`).

    Raises
    ------
    InputError
        For an unknown target, a missing declared input, or an invalid reference file.
    """
    catalog = load_catalog(catalog_path)
    if name not in catalog:
        raise InputError(f"target '{name}' has no row in the catalog {catalog_path}")
    registry = builders(catalog[name].doc, catalog_path)
    if name not in registry:
        raise InputError(f"unknown target '{name}'; implemented targets: {sorted(registry)}")
    builder = registry[name]
    inputs = inputs or {}
    missing = [k for k in builder.inputs if k not in inputs]
    if missing:
        raise InputError(f"target '{name}' needs the inputs {list(builder.inputs)}; "
                         f"missing {missing} (the outputs of the steps its catalog entry "
                         "names)")
    reference = load_reference(reference_path, targets=catalog)
    item = catalog[name]
    log.info("building %s (%s)", name, item.original)
    kwargs: dict[str, Any] = {k: Path(inputs[k]) for k in builder.inputs}
    if builder.takes_entries:
        kwargs["entries"] = {e["id"]: e for e in reference.for_target(name)}
    result = builder.fn(settings, **kwargs)
    checks = evaluate(reference.for_target(name), result.obtained, result.notes)
    hints = [verdict(item, checks, reference)]
    if reference.corrections_for(name):
        hints.append("Corrections of the source applied: "
                     + "; ".join(c["where"] for c in reference.corrections_for(name)))
    if reference.assumptions_for(name):
        hints.append("Assumed (not printed): "
                     + "; ".join(f"{a['parameter']} = {a['value']}"
                                 for a in reference.assumptions_for(name)))
    add_caption(result.figure, item, result.parameters, " | ".join(hints))
    with atomic_path(outputs["csv"]) as tmp:
        result.table.to_csv(tmp, index=False)
    save_figure(result.figure, outputs["png"], outputs["svg"])
    meta = {"target": name, "doc": item.doc, "original": item.original,
            "caption_ja": item.caption_ja_read, "caption_en": item.caption_en,
            "parameters": result.parameters,
            "corrections": [c["id"] for c in reference.corrections_for(name)],
            "assumptions": [f"{a['parameter']} = {a['value']}"
                            for a in reference.assumptions_for(name)]}
    write_text(outputs["meta.yaml"], yaml.safe_dump(meta, allow_unicode=True, sort_keys=False))
    # The check file is written last: its presence means the target is complete.
    with atomic_path(outputs["check.csv"]) as tmp:
        checks.to_csv(tmp, index=False)
    for row in checks.itertuples():
        log.info("check %-40s %-16s expected %s obtained %s", row.id, row.status,
                 row.expected, row.obtained)
    return checks


def verdict(item: Item, checks: pd.DataFrame, reference: Reference) -> str:
    """One sentence for the caption: the ledger outcome and basis of this target, and the
    discrepancies in words (the quantity, printed and obtained values).

    Parameters
    ----------
    item : Item
        The target's catalog item.
    checks : pandas.DataFrame
        Its check rows.
    reference : Reference
        Its document's reference file.

    Returns
    -------
    str
        The sentence, ending with a full stop.
    """
    outcome = outcome_of(item, checks)
    basis = basis_of(item, checks, reference)
    agreement = checks[checks["kind"].isin(AGREEMENT_KINDS)]
    passed = int((agreement["status"] == "pass").sum())
    text = f"Outcome: {outcome}" + (f" ({basis})" if basis else "")
    if len(agreement):
        text += f" — {passed} of {len(agreement)} printed values/claims agree"
    quantities = {e["id"]: e["quantity"] for e in reference.for_target(item.target)}
    off = agreement[agreement["status"] != "pass"]
    if len(off):
        shown = [f"{quantities[r.id]} (printed {r.expected}, obtained {r.obtained or '-'})"
                 for r in off.head(3).itertuples()]
        more = f"; and {len(off) - 3} more (see the check file)" if len(off) > 3 else ""
        text += "; not reproduced: " + "; ".join(shown) + more
    derived = checks[checks["kind"] == "derived"]
    if len(derived):
        text += (f". The project's cross-checks: {int((derived['status'] == 'pass').sum())} "
                 f"of {len(derived)} pass")
    return text + "."


def build_from_repo(name: str, results_dir: str | Path = "results",
                    config_path: str | Path = CONFIG_PATH,
                    step_dir: str | Path | None = None) -> pd.DataFrame:
    """Build one target outside Snakemake, from the repository's config and reference.

    The builder gets exactly the config slice its rule passes (the catalog's ``build:``
    block), so the outputs are the same as Snakemake's. The shared steps it consumes are
    run first, into a temporary folder (a step output of a Snakemake run is never
    touched, and never taken without knowing whether it is up to date).

    Parameters
    ----------
    name : str
        Catalog target.
    results_dir : str or Path
        Where the target's files go (``<results_dir>/<doc>/<name>.*``).
    config_path : str or Path
        The config file.
    step_dir : str or Path, optional
        Folder for the step outputs, kept by the caller: a step already run there for
        another target of the same call is reused (``servorepro build a b`` runs a step
        both consume once). Without it, a temporary folder for this target only.

    Returns
    -------
    pandas.DataFrame
        The check rows (as in the ``.check.csv`` file).

    Raises
    ------
    InputError
        For an unknown target, a target without a builder, or an invalid config.
    """
    config = load_config(config_path)
    catalog = load_catalog()
    if name not in catalog:
        raise InputError(f"unknown target '{name}'; see `servorepro list`")
    item = catalog[name]
    if not item.build:
        raise InputError(f"target '{name}' ({item.original}, {item.kind}) has no builder")
    with contextlib.ExitStack() as stack:
        if step_dir is None:  # this target's own folder, removed afterwards
            step_dir = stack.enter_context(
                tempfile.TemporaryDirectory(prefix="servorepro-steps-"))
        steps = load_steps()
        inputs = {}
        for input_name, step_name in item.build.get("steps", {}).items():
            step = steps[step_name]
            out = Path(step_dir) / step["output"]
            if not out.exists():  # written atomically: present means complete
                out.parent.mkdir(parents=True, exist_ok=True)
                run_step(step_name, config_slice(config[step["doc"]], step["config"]),
                         {STEP_OUTPUT: out})
            inputs[input_name] = out
        return build_target(name, config_slice(config[item.doc], item.build["config"]),
                            REFERENCE_DIR / f"{item.doc}.yaml",
                            output_paths(name, results_dir, item.doc), inputs=inputs)
