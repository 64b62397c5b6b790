"""One workflow job (build a target, run a step) from a plain request, logged to its file.

A rule's shell command passes its job's :data:`Request` (a JSON-able dict, built from the
rule's inputs, outputs and config slice) to :mod:`servorepro.jobclient`, which hands it to
:func:`servorepro.jobserver.run`: that runs it in a pre-imported server child or, failing
that, here in the job's own process; both end in :func:`execute`.

A request holds ``kind`` (one of :data:`KINDS`), ``rule`` (the rule's name) and ``log`` (the
job's log file), and what its kind needs:

- ``"target"``: ``settings`` (the rule's config slice), ``outputs`` (extension -> path),
  ``reference``, ``catalog`` and ``inputs`` (upstream files);
- ``"step"``: ``settings`` and ``outputs`` (output key -> path);
- ``"ledger"``: ``catalog``, ``checks`` (target -> check file), ``references`` (files) and
  ``outputs`` (``csv``, ``md``, ``front``: the ledger files and the report's front page);
- ``"check"``: ``checks`` and ``references``; it fails (exit status 1) when an entry's
  outcome differs from what its reference file expects;
- ``"gather"``: ``chunks`` (CSV files of a scattered step), ``sort_by`` (a key column,
  unique over all chunks) and ``output`` (the gathered CSV).
"""

from __future__ import annotations

import logging
import os
import sys
from pathlib import Path
from typing import Any

Request = dict[str, Any]

KINDS = ("target", "step", "ledger", "check", "gather")

BLAS_THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def one_blas_thread() -> None:
    """One BLAS thread unless the environment says otherwise; call before numpy is imported.

    The matrices are small, and a multi-threaded BLAS made each fixed-level H-inf solve
    about 45x slower in CPU.
    """
    for var in BLAS_THREAD_VARS:
        os.environ.setdefault(var, "1")


def warm_up(config_dir: str | Path = "config") -> None:
    """Import every builder module and read what every job reads, so that processes forked
    afterwards (:mod:`servorepro.jobserver`) start with it: the catalog and reference files
    of ``config_dir`` (cached while unchanged) and matplotlib's fonts and mathtext parser
    (one small figure drawn to memory).

    Parameters
    ----------
    config_dir : str or Path
        The workflow's config folder (``catalog.yaml``, ``reference/<doc>.yaml``).
    """
    import io

    from matplotlib.figure import Figure

    from .catalog import load_catalog
    from .pipeline import builders
    from .reference import load_reference

    builders()
    catalog_path = Path(config_dir, "catalog.yaml")
    if catalog_path.exists():
        catalog = load_catalog(catalog_path)
        for path in sorted(Path(config_dir, "reference").glob("*.yaml")):
            load_reference(path, targets=catalog)
    fig = Figure(figsize=(3, 2))
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], label=r"$\omega_n$ [rad/s]")
    ax.set_xlabel(r"$\zeta$ [-]")
    ax.legend()
    fig.tight_layout()
    for fmt in ("png", "svg"):
        fig.savefig(io.BytesIO(), format=fmt)


def setup_logging(rule: str, log_file: str | Path) -> None:
    """Send every record to ``log_file`` and progress lines and warnings (also Python
    warnings) to stderr as well, so a long job is seen working.

    Parameters
    ----------
    rule : str
        Rule name, the prefix of the console lines.
    log_file : str or Path
        The job's log file (overwritten).
    """
    logging.basicConfig(filename=str(log_file), filemode="w", level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    console = logging.StreamHandler(sys.stderr)
    console.addFilter(lambda r: getattr(r, "progress", False) or r.levelno >= logging.WARNING)
    console.setFormatter(logging.Formatter(f"{rule}: %(levelname)s %(message)s"))
    logging.getLogger().addHandler(console)
    logging.captureWarnings(True)


def execute(request: Request) -> None:
    """Run one job: set up its log, then do what its kind says.

    Parameters
    ----------
    request : dict
        See the module docstring.

    Raises
    ------
    ValueError
        When ``request["kind"]`` is not one of :data:`KINDS`.
    SystemExit
        With status 1 when a ``"check"`` job finds entries that differ from their
        expectation (listed on stderr and in the log).
    Exception
        Whatever the builder or step raises, after it is logged with its traceback.
    """
    kind = request["kind"]
    if kind not in KINDS:
        raise ValueError(f"job kind '{kind}' unknown; allowed: {list(KINDS)}")
    setup_logging(request["rule"], request["log"])
    try:
        {"target": _target, "step": _step, "ledger": _ledger, "check": _check,
         "gather": _gather}[kind](request)
    except Exception:
        logging.exception("%s %s failed", kind, request["rule"])
        raise


def _target(request: Request) -> None:
    from .pipeline import build_target  # the heavy imports, once per process

    build_target(request["rule"], request["settings"], request["reference"],
                 {k: Path(v) for k, v in request["outputs"].items()}, request["catalog"],
                 {k: Path(v) for k, v in request["inputs"].items()})


def _step(request: Request) -> None:
    from .pipeline import run_step

    run_step(request["rule"], request["settings"],
             {k: Path(v) for k, v in request["outputs"].items()})


def _checks_and_references(request: Request) -> tuple[dict[str, Path], dict[str, Any]]:
    from .reference import load_reference

    references = {}
    for path in request["references"]:
        ref = load_reference(path)
        references[ref.doc] = ref
    return {k: Path(v) for k, v in request["checks"].items()}, references


def _ledger(request: Request) -> None:
    from .catalog import load_catalog, load_documents
    from .ledger import build_ledger, render_markdown, write_ledger
    from .report import write_report_pages

    catalog = load_catalog(request["catalog"])
    checks, references = _checks_and_references(request)
    outputs = {k: Path(v) for k, v in request["outputs"].items()}
    ledger = build_ledger(catalog, checks, references)
    write_ledger(ledger, render_markdown(ledger, catalog, checks, references),
                 outputs["csv"], outputs["md"])
    write_report_pages(ledger, catalog, load_documents(request["catalog"]), checks,
                       references, outputs["front"].parent)
    logging.info("outcomes:\n%s", ledger["outcome"].value_counts().to_string())


def _check(request: Request) -> None:
    from .ledger import mismatches

    checks, references = _checks_and_references(request)
    # Every entry must have been evaluated exactly once in a complete check file: a
    # truncated or header-only file fails here rather than passing as "no mismatches".
    problems = mismatches(checks, references)
    if problems:
        report = "\n".join(problems)
        logging.error("Reference checks differ from what the reference files expect:\n%s",
                      report)
        raise SystemExit(1)
    logging.info("all entries as expected (%d targets)", len(checks))


def _gather(request: Request) -> None:
    import pandas as pd

    from .fileio import atomic_path

    key = request["sort_by"]
    frames = [pd.read_csv(path) for path in request["chunks"]]
    gathered = pd.concat(frames, ignore_index=True).sort_values(key, kind="stable")
    if gathered[key].duplicated().any():
        raise ValueError(f"chunks overlap: duplicate '{key}' values")
    with atomic_path(Path(request["output"])) as tmp:
        gathered.to_csv(tmp, index=False)
    logging.info("%d chunks, %d rows", len(frames), len(gathered))
