"""Helpers shared by the H∞ tests: an independent norm and the benchmark plant loader."""

from __future__ import annotations

from contextlib import contextmanager

import control as ct
import numpy as np
import slycot
from cvxpy.reductions.solvers.conic_solvers import clarabel_conif

from servorepro.hinf import compleib as cl


def ab13dd(sys: ct.StateSpace) -> float:
    """slycot's L∞ norm (an implementation independent of ours) of a stable system.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous or discrete time.

    Returns
    -------
    float
        The H∞ norm (peak gain, in the system's own units).
    """
    n = sys.nstates
    dico = "D" if sys.isdtime(strict=True) else "C"
    return float(slycot.ab13dd(dico, "I", "N", "D", n, sys.ninputs, sys.noutputs,
                               np.asarray(sys.A), np.eye(n), np.asarray(sys.B),
                               np.asarray(sys.C), np.asarray(sys.D))[0])


def load_benchmark(name: str) -> cl.BenchmarkPlant:
    """A COMPleib plant with a reference norm or one of the literature cases, by name."""
    return cl.load_compleib(name) if name in cl.reference_gammas() else cl.load_misc_case(name)


@contextmanager
def perturbed_lmi_data(eps: float, seed: int):
    """Within the block, Clarabel (through cvxpy) sees its constraint matrix multiplied
    entrywise by ``1 + eps * N(0, 1)`` (one random stream for every solve).

    Parameters
    ----------
    eps : float
        Relative size of the perturbation (e.g. 1e-15, a few rounding units).
    seed : int
        Seed of the random stream.
    """
    solve = clarabel_conif.CLARABEL.solve_via_data
    rng = np.random.default_rng(seed)

    def solve_perturbed(self, data, *args, **kwargs):
        data = dict(data)
        a = data["A"].copy()
        a.data = a.data * (1.0 + eps * rng.standard_normal(a.data.size))
        data["A"] = a
        return solve(self, data, *args, **kwargs)

    clarabel_conif.CLARABEL.solve_via_data = solve_perturbed
    try:
        yield
    finally:
        clarabel_conif.CLARABEL.solve_via_data = solve
