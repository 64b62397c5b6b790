"""Helpers shared by the H∞ tests: an independent norm and the benchmark plant loader."""

from __future__ import annotations

import control as ct
import numpy as np
import slycot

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
