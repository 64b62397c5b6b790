"""The builder contract: what a figure module registers, found from the catalog.

This module sits at the bottom of the package (it imports nothing of the framework, so
registering a builder pulls in neither pandas nor matplotlib). A *builder* is a function
``settings -> TargetResult`` registered under its target name with :func:`target`;
``settings`` is the config slice its catalog entry names (``build: config:``). Expensive
work shared by several targets is a *step*: ``(settings, outputs) -> None``, registered
with :func:`step`, run by its own rule, writing its output files atomically. A target that
consumes step outputs declares them, ``@target("doc_fig7", inputs=("sweep",))``, and
receives them as keyword arguments (``Path``).

The modules that register a document's builders are listed in the catalog
(``documents: <doc>: builders: [...]``, modules of :mod:`servorepro.targets`);
:func:`load_builders` imports exactly those, so one broken document does not stop the
others.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # annotations only: registering a builder imports neither
    import pandas as pd
    from matplotlib.figure import Figure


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


Builder = Callable[..., TargetResult]
Step = Callable[[dict[str, Any], dict[str, Path]], None]


@dataclass(frozen=True)
class Registration:
    """A registered builder: the function, the step outputs it takes as keyword arguments
    and whether it takes its reference entries (``entries=``)."""

    fn: Builder
    inputs: tuple[str, ...] = ()
    takes_entries: bool = False


BUILDERS: dict[str, Registration] = {}
STEPS: dict[str, Step] = {}


def target(name: str, inputs: tuple[str, ...] = (),
           entries: bool = False) -> Callable[[Builder], Builder]:
    """Register ``fn`` as the builder of target ``name``.

    Parameters
    ----------
    name : str
        The target name, as in the catalog (``hirai_fig1_7``).
    inputs : tuple of str
        Names of the upstream files (step outputs, the catalog's ``build: steps:``) the
        builder receives as keyword arguments.
    entries : bool
        If true the builder also receives ``entries``: its reference entries keyed by id,
        so that it evaluates each at the entry's ``at:`` point (never at values written
        only in code).

    Returns
    -------
    callable
        The decorator; it returns the builder unchanged. A builder takes ``settings``
        (its rule's config slice, the catalog's ``build: config:`` keys), the declared
        inputs and, with ``entries``, its entries, and returns a :class:`TargetResult`:
        the table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption. An entry it cannot evaluate (an unknown id
        or ``at:`` point) raises :class:`~servorepro.fileio.InputError` naming the entry
        and the allowed values.

    Raises
    ------
    ValueError
        When a target of that name is registered already.
    """

    def register(fn: Builder) -> Builder:
        if name in BUILDERS:
            raise ValueError(f"target '{name}' registered twice")
        BUILDERS[name] = Registration(fn, tuple(inputs), entries)
        return fn

    return register


def step(name: str) -> Callable[[Step], Step]:
    """Register ``fn(settings, outputs)`` as the shared step ``name``.

    Parameters
    ----------
    name : str
        Step name, as the catalog's ``steps:`` lists it.

    Returns
    -------
    callable
        The decorator; it returns the function unchanged.

    Raises
    ------
    ValueError
        When a step of that name is registered already.
    """

    def register(fn: Step) -> Step:
        if name in STEPS:
            raise ValueError(f"step '{name}' registered twice")
        STEPS[name] = fn
        return fn

    return register


def load_builders(modules: list[str]) -> None:
    """Import builder modules; importing registers their targets and steps.

    Parameters
    ----------
    modules : list of str
        Module names inside :mod:`servorepro.targets`, as the catalog's
        ``documents: <doc>: builders:`` lists them.
    """
    for module in modules:
        importlib.import_module(f"servorepro.targets.{module}")
