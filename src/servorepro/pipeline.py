"""Building one target: run its builder, check it against the reference, write outputs.

A builder is a function ``settings -> TargetResult`` registered under the target name with
:func:`target`. ``settings`` is what its rule passes (the document's section of
``config/config.yaml``, or the part of it the target depends on, so that changing a value
reruns only the targets that use it). The builder computes; this module owns everything
around it (caption, checks, files), so the figure modules stay thin.

Expensive work shared by several targets (a parameter sweep) is a *step*: a function
``(settings, outputs) -> None`` registered with :func:`step`, run by its own rule, that
writes its output files (atomically, see :mod:`servorepro.fileio`). A target that consumes
step outputs declares them, ``@target("doc_fig7", inputs=("sweep",))``, and receives them
as keyword arguments (``Path``), ``fn(settings, sweep=path)``.
"""

from __future__ import annotations

import importlib
import logging
import pkgutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import yaml
from matplotlib.figure import Figure

from .catalog import Item, config_slice, load_catalog, load_steps
from .figures import add_caption, save_figure
from .fileio import InputError, atomic_path, load_yaml, validate, write_text
from .ledger import basis_of, outcome_of
from .paths import CATALOG_PATH, CONFIG_PATH, REFERENCE_DIR
from .reference import AGREEMENT_KINDS, Reference, evaluate, load_reference

log = logging.getLogger(__name__)


@dataclass
class TargetResult:
    """What a builder returns.

    ``table`` is written to ``<target>.csv`` (tidy, units in the column names),
    ``figure`` gets the caption and is saved as PNG and SVG, ``obtained`` maps reference
    entry ids to the values computed for them, ``notes`` adds a remark per entry id and
    ``parameters`` is the one-line parameter summary printed under the figure.
    """

    table: pd.DataFrame
    figure: Figure
    obtained: dict[str, Any]
    notes: dict[str, str] = field(default_factory=dict)
    parameters: str = ""


# What every target writes; the check file last (its presence means the target is complete).
OUTPUT_EXTENSIONS = ("csv", "png", "svg", "meta.yaml", "check.csv")

Builder = Callable[..., TargetResult]
Step = Callable[[dict[str, Any], dict[str, Path]], None]
BUILDERS: dict[str, Builder] = {}
BUILDER_INPUTS: dict[str, tuple[str, ...]] = {}
BUILDER_TAKES_ENTRIES: set[str] = set()
STEPS: dict[str, Step] = {}


def target(name: str, inputs: tuple[str, ...] = (),
           entries: bool = False) -> Callable[[Builder], Builder]:
    """Register ``fn`` as the builder of target ``name``; ``inputs`` names the upstream
    files (step outputs) it receives as keyword arguments. With ``entries=True`` it also
    receives ``entries``: its reference entries keyed by id, so that it evaluates each at
    the entry's ``at:`` point (PIPELINE.md: never at values written only in code)."""

    def register(fn: Builder) -> Builder:
        if name in BUILDERS:
            raise ValueError(f"target '{name}' registered twice")
        BUILDERS[name] = fn
        BUILDER_INPUTS[name] = tuple(inputs)
        if entries:
            BUILDER_TAKES_ENTRIES.add(name)
        return fn

    return register


def step(name: str) -> Callable[[Step], Step]:
    """Register ``fn(settings, outputs)`` as the shared step ``name``."""

    def register(fn: Step) -> Step:
        if name in STEPS:
            raise ValueError(f"step '{name}' registered twice")
        STEPS[name] = fn
        return fn

    return register


def builders(doc: str | None = None) -> dict[str, Builder]:
    """Registered builders, of one document or of all (importing the modules of
    ``servorepro.targets`` registers them: adding a document means adding a module there).
    With ``doc`` only that document's modules (``<doc>.py`` or ``<doc>_<part>.py``) are
    imported, so one broken document does not stop the others."""
    from . import targets

    names = [m.name for m in pkgutil.iter_modules(targets.__path__)]
    if doc is not None:
        names = [n for n in names if n == doc or n.startswith(doc + "_")]
    for name in names:
        importlib.import_module(f"{targets.__name__}.{name}")
    if doc is None:
        return BUILDERS
    return {k: v for k, v in BUILDERS.items() if k.startswith(doc + "_")}


def run_step(name: str, settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """Run shared step ``name``; it must write every file of ``outputs``."""
    builders(name.split("_", 1)[0])  # the document's target module registers its steps
    if name not in STEPS:
        raise InputError(f"unknown step '{name}'; registered steps: {sorted(STEPS)}")
    log.info("running step %s", name)
    STEPS[name](settings, outputs)
    missing = [str(p) for p in outputs.values() if not Path(p).exists()]
    if missing:
        raise RuntimeError(f"step '{name}' did not write {missing}")


def output_paths(target_name: str, results_dir: str | Path = "results") -> dict[str, Path]:
    doc = target_name.split("_", 1)[0]
    stem = Path(results_dir) / doc / target_name
    return {ext: Path(f"{stem}.{ext}") for ext in OUTPUT_EXTENSIONS}


def load_config(path: str | Path = CONFIG_PATH) -> dict[str, Any]:
    """Load ``config/config.yaml`` and validate it (as Snakemake's ``validate`` does)."""
    config = load_yaml(path)
    validate(config, "config.schema.yaml", f"config {path}")
    return config


def build_target(name: str, settings: dict[str, Any], reference_path: str | Path,
                 outputs: dict[str, Path], catalog_path: str | Path = CATALOG_PATH,
                 inputs: dict[str, Path] | None = None) -> pd.DataFrame:
    """Build target ``name`` and write its outputs (:data:`OUTPUT_EXTENSIONS`): the table,
    the figure, ``meta.yaml`` (caption, parameters, corrections and assumptions, for the
    report) and the checks; return the checks.

    ``inputs`` holds the upstream files the builder declared (see :func:`target`).
    """
    registry = builders(name.split("_", 1)[0])
    if name not in registry:
        raise InputError(f"unknown target '{name}'; implemented targets: {sorted(registry)}")
    inputs = inputs or {}
    missing = [k for k in BUILDER_INPUTS[name] if k not in inputs]
    if missing:
        raise InputError(f"target '{name}' needs the inputs {list(BUILDER_INPUTS[name])}; "
                         f"missing {missing} (the outputs of the steps its catalog entry "
                         "names)")
    catalog = load_catalog(catalog_path)
    if name not in catalog:
        raise InputError(f"target '{name}' has no row in the catalog {catalog_path}")
    reference = load_reference(reference_path, targets=catalog)
    item = catalog[name]
    log.info("building %s (%s)", name, item.original)
    kwargs: dict[str, Any] = {k: Path(inputs[k]) for k in BUILDER_INPUTS[name]}
    if name in BUILDER_TAKES_ENTRIES:
        kwargs["entries"] = {e["id"]: e for e in reference.for_target(name)}
    result = registry[name](settings, **kwargs)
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
            "caption_ja": item.caption_ja, "caption_en": item.caption_en,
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
    discrepancies in words (the quantity, printed and obtained values)."""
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
                    config_path: str | Path = CONFIG_PATH) -> pd.DataFrame:
    """Build one target outside Snakemake, from the repository's config and reference.

    The builder gets exactly the config slice its rule passes (the catalog's ``build:``
    block), so the outputs are the same as Snakemake's. The shared steps it consumes are
    run first, into a temporary folder (a step output of a Snakemake run is never
    touched, and never taken without knowing whether it is up to date).
    """
    config = load_config(config_path)
    catalog = load_catalog()
    if name not in catalog:
        raise InputError(f"unknown target '{name}'; see `servorepro list`")
    item = catalog[name]
    if not item.build:
        raise InputError(f"target '{name}' ({item.original}, {item.kind}) has no builder")
    steps = load_steps()
    with tempfile.TemporaryDirectory(prefix="servorepro-steps-") as tmp:
        inputs = {}
        for input_name, step_name in item.build.get("steps", {}).items():
            step = steps[step_name]
            out = Path(tmp) / Path(step["output"]).name
            run_step(step_name, config_slice(config[step["doc"]], step["config"]),
                     {"sweep": out})
            inputs[input_name] = out
        return build_target(name, config_slice(config[item.doc], item.build["config"]),
                            REFERENCE_DIR / f"{item.doc}.yaml", output_paths(name, results_dir),
                            inputs=inputs)
