"""servorepro: reproduction of five classic Japanese control-engineering reports.

Library modules hold the models and solvers (general in their parameters); ``targets``
holds the thin per-figure builders; ``pipeline``, ``reference`` and ``ledger`` hold the
machinery that writes outputs, checks them against the digitized reference data and
aggregates the reproduction ledger.
"""

__version__ = "0.1.0"
