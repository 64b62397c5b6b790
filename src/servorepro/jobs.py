"""One workflow job (build a target, run a step) from a plain request, logged to its file.

The Snakemake scripts turn their ``snakemake`` object into a :data:`Request` (a JSON-able
dict) and hand it to :func:`servorepro.jobserver.run`, which runs it in a pre-imported
server child or, failing that, here in the job's own process: both end in :func:`execute`.

A request holds ``kind`` (``"target"`` or ``"step"``), ``rule`` (the target or step name),
``log`` (the job's log file), ``settings`` (the rule's config slice) and ``outputs`` (file
key -> path); a target also ``reference``, ``catalog`` and ``inputs`` (upstream files).
"""

from __future__ import annotations

import logging
import os
import sys
from pathlib import Path
from typing import Any

Request = dict[str, Any]

KINDS = ("target", "step")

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
    """Run one job: set up its log, then build the target or run the step.

    Parameters
    ----------
    request : dict
        See the module docstring.

    Raises
    ------
    ValueError
        When ``request["kind"]`` is not one of :data:`KINDS`.
    Exception
        Whatever the builder or step raises, after it is logged with its traceback.
    """
    kind = request["kind"]
    if kind not in KINDS:
        raise ValueError(f"job kind '{kind}' unknown; allowed: {list(KINDS)}")
    setup_logging(request["rule"], request["log"])
    from .pipeline import build_target, run_step  # the heavy imports, once per process

    outputs = {k: Path(v) for k, v in request["outputs"].items()}
    try:
        if kind == "target":
            build_target(request["rule"], request["settings"], request["reference"], outputs,
                         request["catalog"],
                         {k: Path(v) for k, v in request["inputs"].items()})
        else:
            run_step(request["rule"], request["settings"], outputs)
    except Exception:
        logging.exception("%s %s failed", kind, request["rule"])
        raise
