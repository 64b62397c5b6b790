"""The command every workflow job runs: ``python -m servorepro.jobclient '<request>'``.

A rule's ``shell:`` passes its job's request (:mod:`servorepro.jobs`) as one JSON argument,
built from the rule's own inputs, outputs and config slice (``workflow/rules/common.smk``).
The job then runs in the run's pre-imported server when one answers
(:func:`servorepro.jobserver.run`), else here. This module imports only the standard
library and the client, so a served job costs a bare interpreter start, not Snakemake's
script preamble.
"""

from __future__ import annotations

import json
import sys
from typing import Any

from .jobs import KINDS


def request_json(request: dict[str, Any]) -> str:
    """A request as the JSON argument of this command.

    Parameters
    ----------
    request : dict
        The job (:mod:`servorepro.jobs`): plain values only (str, int, float, bool, None,
        lists, and mappings with string keys), as a validated config slice is.

    Returns
    -------
    str
        Its JSON text; :func:`main` reads it back to an equal request.

    Raises
    ------
    TypeError
        When a value or mapping key would not come back unchanged (a tuple, a number key,
        an object), named by its path in the request.
    """
    _check_plain(request, "request")
    return json.dumps(request, ensure_ascii=False)


def _check_plain(value: Any, where: str) -> None:
    if isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str):
                raise TypeError(f"{where}: key {key!r} is a {type(key).__name__}, not a str")
            _check_plain(item, f"{where}.{key}")
    elif isinstance(value, list):
        for i, item in enumerate(value):
            _check_plain(item, f"{where}[{i}]")
    elif not isinstance(value, (str, int, float, bool, type(None))):
        raise TypeError(f"{where}: a {type(value).__name__} does not survive JSON unchanged")


def main(argv: list[str] | None = None) -> int:
    """Run the job whose request is the one argument.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The job's exit status (:func:`servorepro.jobserver.run`).

    Raises
    ------
    SystemExit
        With a usage message (status 1) for anything but one JSON request of a known kind.
    """
    args = sys.argv[1:] if argv is None else argv
    try:
        request = json.loads(args[0]) if len(args) == 1 else None
    except json.JSONDecodeError as exc:
        raise SystemExit(f"servorepro.jobclient: the request is not JSON: {exc}") from None
    if not isinstance(request, dict) or request.get("kind") not in KINDS:
        raise SystemExit("usage: python -m servorepro.jobclient '<request JSON>' with "
                         f"\"kind\" one of {', '.join(KINDS)}")
    from .jobserver import run

    return run(request)


if __name__ == "__main__":
    sys.exit(main())
