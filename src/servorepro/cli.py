"""Command line: build targets without Snakemake, list them, aggregate the ledger.

    servorepro list                  implemented targets and their catalog numbers
    servorepro build rootshift_fig1  build one target into results/
    servorepro ledger                ledger from the check files present in results/
"""

from __future__ import annotations

import os

from .jobs import one_blas_thread

one_blas_thread()  # before numpy is imported; the Snakefile does the same for its jobs

import argparse  # noqa: E402
import contextlib  # noqa: E402
import importlib.metadata  # noqa: E402
import itertools  # noqa: E402
import logging  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
from collections.abc import Iterator  # noqa: E402
from pathlib import Path  # noqa: E402

from .catalog import load_catalog  # noqa: E402
from .fileio import InputError  # noqa: E402
from .ledger import build_ledger, mismatches, render_markdown, write_ledger  # noqa: E402
from .paths import REFERENCE_DIR  # noqa: E402
from .pipeline import build_from_repo, builders, output_paths  # noqa: E402
from .reference import load_reference  # noqa: E402

LOCK_DIR = Path(".snakemake") / "locks"


class LockedError(InputError):
    """A Snakemake run in this directory holds a file the CLI would write."""


@contextlib.contextmanager
def snakemake_lock(outputs: list[Path]) -> Iterator[None]:
    """Hold Snakemake's own lock on ``outputs`` while the CLI writes them.

    Refuses when a running Snakemake has locked one of them (as input or output), and
    writes a lock file in Snakemake's format (``.snakemake/locks/<n>.output.lock``) so a
    Snakemake run started meanwhile refuses too, instead of taking half-written files
    as up to date.

    Parameters
    ----------
    outputs : list of Path
        The files the CLI is about to write.

    Raises
    ------
    LockedError
        When a Snakemake run holds one of them.
    """
    wanted = {os.path.abspath(p) for p in outputs}
    if LOCK_DIR.is_dir():
        for lock in sorted(LOCK_DIR.glob("*.lock")):
            held = {os.path.abspath(line.strip())
                    for line in lock.read_text().splitlines() if line.strip()}
            if held & wanted:
                raise LockedError(f"a Snakemake run holds {sorted(held & wanted)[0]} "
                                  f"(lock {lock}); wait for it to finish, or run "
                                  "`snakemake --unlock` if it was killed")
    LOCK_DIR.mkdir(parents=True, exist_ok=True)
    for n in itertools.count():
        path = LOCK_DIR / f"{n}.output.lock"
        try:
            with path.open("x") as fh:
                fh.write("\n".join(str(p) for p in outputs) + "\n")
            break
        except FileExistsError:
            continue
    try:
        yield
    finally:
        path.unlink(missing_ok=True)
        with contextlib.suppress(OSError):
            LOCK_DIR.rmdir()


def _ledger(results: Path) -> int:
    catalog = load_catalog()
    checks = {t: output_paths(t, results, item.doc)["check.csv"] for t, item in catalog.items()}
    checks = {t: p for t, p in checks.items() if p.exists()}
    refs = {p.stem: load_reference(p) for p in sorted(REFERENCE_DIR.glob("*.yaml"))}
    ledger = build_ledger(catalog, checks, refs)
    write_ledger(ledger, render_markdown(ledger, catalog, checks, refs),
                 results / "ledger.csv", results / "ledger.md")
    print(ledger["outcome"].value_counts().to_string())
    problems = mismatches(checks, refs)
    for line in problems:
        print(line, file=sys.stderr)
    return 1 if problems else 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        The arguments without the program name; ``sys.argv[1:]`` when None.

    Returns
    -------
    int
        The exit status: 0, 1 when a check fails, 2 for bad input (the message on stderr).
    """
    parser = argparse.ArgumentParser(prog="servorepro", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version",
                        version=f"%(prog)s {importlib.metadata.version('servorepro')}")
    parser.add_argument("--results", type=Path, default=Path("results"))
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list")
    build = sub.add_parser("build")
    build.add_argument("targets", nargs="+")
    sub.add_parser("ledger")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(message)s")
    try:
        if args.command == "list":
            catalog = load_catalog()
            for name in sorted(builders()):
                print(f"{name:32s} {catalog[name].original}")
            return 0
        if args.command == "build":
            failed = 0
            # one step folder for the call: a step two targets consume runs once
            with tempfile.TemporaryDirectory(prefix="servorepro-steps-") as steps:
                for name in args.targets:
                    with snakemake_lock(list(output_paths(name, args.results).values())):
                        checks = build_from_repo(name, args.results, step_dir=steps)
                    failed += int((~checks["status"].isin(["pass", "discrepancy"])).sum())
            return 1 if failed else 0
        return _ledger(args.results)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def run() -> int:
    """Console entry point: ``main`` with a closed pipe (``servorepro list | head``)
    ending quietly, as Unix tools do."""
    try:
        return main()
    except BrokenPipeError:
        # Point stdout at devnull so the interpreter's final flush does not raise again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141  # what a shell reports for a process ended by SIGPIPE


if __name__ == "__main__":
    sys.exit(run())
