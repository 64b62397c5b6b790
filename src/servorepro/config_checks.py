"""Checks of a validated config that a JSON schema cannot express.

:func:`check_config` runs after the schema, on both paths (Snakemake parses the workflow,
the CLI loads the config), so that a bad value stops before any computation:

* every sample grid increases (``start < stop``, ``log10_min < log10_max``,
  ``min < max``, and the value lists of a ``grid:`` mapping strictly): a reversed or
  zero-width grid would build and "pass";
* the work a config asks for is bounded: no list longer than ``limits.max_items`` and no
  mapping whose sibling grids (or, in a ``grid:`` mapping, value lists) multiply to more
  than ``limits.max_points`` cases (the basin grid at 2000 x 2000 would run for hours).
  A deliberate large run raises the limits in the config
  (``limits: {max_points: 5000000}``);
* the hydraulic sweep is not split into more chunks than it has cases.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any

from .fileio import InputError

# Default bounds of the work one config may ask for (override: the config's `limits:`).
DEFAULT_LIMITS = {"max_points": 500_000, "max_items": 200}
GRID_BOUNDS = (("start", "stop"), ("log10_min", "log10_max"), ("min", "max"))


def check_config(config: Mapping[str, Any]) -> None:
    """Check what the schema cannot: increasing grids, bounded work, and the hydraulic
    sweep's chunk count.

    Parameters
    ----------
    config : Mapping
        The whole config, already validated by ``config.schema.yaml``.

    Raises
    ------
    InputError
        Naming the field, when a grid does not increase, a list is longer than
        ``limits.max_items``, sibling grids multiply to more than ``limits.max_points``
        cases, or ``hydraulic.sweep_chunks`` exceeds the number of sweep cases.
    """
    limits = {**DEFAULT_LIMITS, **config.get("limits", {})}
    for where, node in _mappings(config, ""):
        bounds = grid_bounds(node)
        if bounds is not None:
            (lo_key, lo), (hi_key, hi) = bounds
            if not lo < hi:
                raise InputError(f"config field '{where}': a grid must increase; got "
                                 f"{lo_key} = {lo} and {hi_key} = {hi} (need {lo_key} < "
                                 f"{hi_key})")
        for key, value in node.items():
            if isinstance(value, list) and len(value) > limits["max_items"]:
                raise InputError(
                    f"config field '{_join(where, key)}': {len(value)} values exceed "
                    f"limits.max_items = {limits['max_items']}; for a deliberate large run "
                    f"raise it in the config (limits: {{max_items: {len(value)}}})")
        # The axes of one computation: sibling grids, or the value lists of a `grid:`
        # mapping (the hydraulic sweep runs every combination).
        product_grid = where.rsplit(".", 1)[-1] == "grid"
        for key, value in node.items():
            if product_grid and _size(value, lists=True) and any(
                    b <= a for a, b in zip(value, value[1:], strict=False)):
                raise InputError(f"config field '{_join(where, key)}': the values of a "
                                 f"grid must increase strictly; got {value}")
        sizes = {k: size for k, v in node.items()
                 if (size := _size(v, lists=product_grid)) is not None}
        points = math.prod(sizes.values()) if len(sizes) > 1 else 0
        if points > limits["max_points"]:
            shape = " x ".join(f"{k} {n}" for k, n in sizes.items())
            raise InputError(
                f"config field '{where or '<top level>'}': {shape} = {points:,} cases "
                f"exceed limits.max_points = {limits['max_points']:,}; for a deliberate "
                f"large run raise it in the config (limits: {{max_points: {points}}})")
    hydraulic = config.get("hydraulic", {})
    if "grid" in hydraulic and "sweep_chunks" in hydraulic:
        cases = math.prod(len(v) for v in hydraulic["grid"].values())
        if hydraulic["sweep_chunks"] > cases:
            raise InputError(f"config field 'hydraulic.sweep_chunks': "
                             f"{hydraulic['sweep_chunks']} chunks for {cases} cases; "
                             f"allowed: 1 to {cases}")


def grid_bounds(node: Mapping[str, Any]) -> tuple[tuple[str, Any], tuple[str, Any]] | None:
    """The (lower, upper) bound items of a grid mapping ``{start, stop, num}`` (or
    ``log10_min/log10_max``, ``min/max``).

    Parameters
    ----------
    node : Mapping
        A config mapping.

    Returns
    -------
    tuple or None
        ``((lo_key, lo), (hi_key, hi))``, or None when ``node`` is not a grid (no ``num``
        or no pair of bounds).
    """
    if "num" not in node:
        return None
    for lo, hi in GRID_BOUNDS:
        if lo in node and hi in node:
            return (lo, node[lo]), (hi, node[hi])
    return None


def _size(value: Any, lists: bool) -> int | None:
    """Number of points a config value stands for on an axis: a grid's ``num``, and with
    ``lists`` a list of numbers' length; None for anything else."""
    if isinstance(value, Mapping) and grid_bounds(value) is not None:
        return int(value["num"])
    if lists and isinstance(value, list) and value and all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in value):
        return len(value)
    return None


def _mappings(node: Any, where: str) -> Iterator[tuple[str, Mapping[str, Any]]]:
    if isinstance(node, Mapping):
        yield where, node
        for key, value in node.items():
            yield from _mappings(value, _join(where, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _mappings(value, f"{where}[{i}]")


def _join(where: str, key: Any) -> str:
    return f"{where}.{key}" if where else str(key)
