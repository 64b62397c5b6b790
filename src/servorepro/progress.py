"""Progress of long work (cases done / total, elapsed, estimate) through :mod:`logging`.

The Snakemake job scripts send the log to ``logs/`` and the console, so a step that
reports through this module is seen working in both::

    progress = Progress("hydraulic sweep", total=len(cases), log=log)
    for case in cases:
        ...
        progress.advance()
    progress.done()
"""

from __future__ import annotations

import logging
import time

# Marks a record as a progress line, so that a job script can also show these on the
# console (``logging.Filter`` on ``record.progress``) while the rest goes to the log file.
PROGRESS = {"progress": True}


class Progress:
    """Log ``label: done/total cases, elapsed, estimate`` at most every ``interval`` s.

    Parameters
    ----------
    label : str
        What is being done, as the log line starts.
    total : int
        Number of cases (positive).
    log : logging.Logger
        Where the lines go (the calling module's logger).
    interval : float
        Minimum seconds between two lines; the first and the last are always logged.
    """

    def __init__(self, label: str, total: int, log: logging.Logger,
                 interval: float = 10.0) -> None:
        if total < 1:
            raise ValueError(f"Progress: total must be positive, got {total}")
        self.label, self.total, self.log, self.interval = label, total, log, interval
        self.count = 0
        self.start = time.monotonic()
        self._last = -float("inf")
        self.log.info("%s: %d cases", label, total, extra=PROGRESS)

    def advance(self, n: int = 1) -> None:
        """Count ``n`` more cases done; log when ``interval`` has passed.

        Parameters
        ----------
        n : int
            Cases finished since the last call.
        """
        self.count += n
        now = time.monotonic()
        if now - self._last >= self.interval and self.count < self.total:
            self._last = now
            elapsed = now - self.start
            remaining = elapsed / self.count * (self.total - self.count)
            self.log.info("%s: %d/%d cases, %.0f s elapsed, about %.0f s left", self.label,
                          self.count, self.total, elapsed, remaining, extra=PROGRESS)

    def done(self) -> None:
        """Log the total time."""
        self.log.info("%s: %d/%d cases in %.1f s", self.label, self.count, self.total,
                      time.monotonic() - self.start, extra=PROGRESS)
