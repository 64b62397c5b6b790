"""Generalised-plant bookkeeping shared by the syntheses: partition, closed loop, results."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import control as ct
import numpy as np
from numpy.typing import NDArray

__all__ = ["HinfResult", "HinfSynthesisError", "Partition", "closed_loop", "partition",
           "undo_loop_shift", "without_d22"]


class HinfSynthesisError(RuntimeError):
    """An H∞ synthesis failed; the message names the plant dimensions, level and status."""


class Partition(NamedTuple):
    """The blocks of a generalised plant ``[z; y] = P [w; u]``."""

    A: NDArray
    B1: NDArray
    B2: NDArray
    C1: NDArray
    C2: NDArray
    D11: NDArray
    D12: NDArray
    D21: NDArray
    D22: NDArray

    @property
    def dims(self) -> dict[str, int]:
        """The channel sizes.

        Returns
        -------
        dict of str to int
            ``n`` states, ``nw`` disturbances, ``nz`` performance outputs, ``nu`` controls,
            ``ny`` measurements.
        """
        return {"n": self.A.shape[0], "nw": self.B1.shape[1], "nz": self.C1.shape[0],
                "nu": self.B2.shape[1], "ny": self.C2.shape[0]}

    def describe(self) -> str:
        """The dimensions as text, for error messages.

        Returns
        -------
        str
            E.g. ``"n=4, nw=2, nz=2, nu=1, ny=1"``.
        """
        return ", ".join(f"{k}={v}" for k, v in self.dims.items())


@dataclass
class HinfResult:
    """Outcome of an H∞ synthesis.

    Attributes
    ----------
    controller : control.StateSpace
        ``K: y -> u`` for positive feedback ``u = K y`` (as in ``plant.lft(K)``).
    gamma : float
        The achieved closed-loop H∞ norm, recomputed by :func:`~servorepro.hinf.hinf_norm`.
    gamma_certified : float
        The level accepted: ``gamma <= gamma_certified`` within the method's stated
        tolerance (Riccati: ``2 norm_rtol``; LMI: ``cert_rtol``, ``cert_atol``).
    closed_loop : control.StateSpace
        ``w -> z`` with the controller.
    method : str
        ``"riccati"`` or ``"lmi"``.
    status : str
        Solver status text (every solve, and what certified the result).
    certified : bool
        Whether the levels reported were checked against the recomputed closed-loop norm
        ``gamma`` of this controller and found consistent (see the synthesis functions for
        the exact conditions and tolerances). :func:`~servorepro.hinf.riccati_synthesis`
        and :func:`~servorepro.hinf.lmi_synthesis` return only certified results (they
        raise :class:`HinfSynthesisError` otherwise); the default ``False`` is for results
        assembled elsewhere without that check.
    timings : dict of str to float
        Seconds spent in ``"synthesis"``, ``"check"`` and, where applicable, other phases.
    info : dict
        Method-specific details (bisection history, scaling, solver statistics, ...).
    """

    controller: ct.StateSpace
    gamma: float
    gamma_certified: float
    closed_loop: ct.StateSpace
    method: str
    status: str
    certified: bool = False
    timings: dict[str, float] = field(default_factory=dict)
    info: dict = field(default_factory=dict)


def partition(plant: ct.StateSpace, nmeas: int, ncon: int) -> Partition:
    """Split a generalised plant into its blocks.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous-time plant with inputs ``[w; u]`` and outputs ``[z; y]``.
    nmeas, ncon : int
        Number of measurements ``y`` (last outputs) and controls ``u`` (last inputs).

    Returns
    -------
    Partition
        The blocks ``A, B1, B2, C1, C2, D11, D12, D21, D22``.

    Raises
    ------
    ValueError
        If the plant is not a continuous-time ``StateSpace`` or ``nmeas``/``ncon`` do not
        leave at least one exogenous input and one performance output.
    """
    if not isinstance(plant, ct.StateSpace):
        raise ValueError(f"plant must be a control.StateSpace, got {type(plant).__name__}")
    if plant.isdtime(strict=True):
        raise ValueError(f"plant must be continuous-time (dt=0), got dt={plant.dt}")
    a, b, c, d = (np.asarray(m, float) for m in (plant.A, plant.B, plant.C, plant.D))
    m, p = b.shape[1], c.shape[0]
    for name, val, top in (("ncon", ncon, m - 1), ("nmeas", nmeas, p - 1)):
        if not isinstance(val, (int, np.integer)) or not 1 <= val <= top:
            raise ValueError(f"{name} must be an integer in [1, {top}] for a plant with "
                             f"{m} inputs and {p} outputs, got {val!r}")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b)) and np.all(np.isfinite(c))
            and np.all(np.isfinite(d))):
        raise ValueError("plant matrices must be finite")
    nw, nz = m - ncon, p - nmeas
    return Partition(a, b[:, :nw], b[:, nw:], c[:nz], c[nz:], d[:nz, :nw], d[:nz, nw:],
                     d[nz:, :nw], d[nz:, nw:])


def closed_loop(plant: ct.StateSpace, controller: ct.StateSpace, nmeas: int,
                ncon: int) -> ct.StateSpace:
    """Closed loop ``w -> z`` of a plant with ``u = K y`` (lower LFT, any ``D22`` and ``Dk``).

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant.
    controller : control.StateSpace
        ``K: y -> u`` with ``nmeas`` inputs and ``ncon`` outputs.
    nmeas, ncon : int
        Control-channel sizes.

    Returns
    -------
    control.StateSpace
        States ordered ``[x_plant; x_controller]``.

    Raises
    ------
    ValueError
        If the controller's size does not match, or ``I - D22 Dk`` is singular
        (ill-posed loop).
    """
    p = partition(plant, nmeas, ncon)
    ak, bk, ck, dk = (np.asarray(m, float) for m in (controller.A, controller.B,
                                                       controller.C, controller.D))
    if dk.shape != (ncon, nmeas):
        raise ValueError(f"controller must map {nmeas} measurements to {ncon} controls, got "
                         f"{dk.shape[1]} inputs and {dk.shape[0]} outputs")
    nk = ak.shape[0]
    bk = bk.reshape(nk, nmeas)
    ck = ck.reshape(ncon, nk)
    m = np.eye(nmeas) - p.D22 @ dk
    if np.linalg.cond(m) > 1e12:
        raise ValueError("ill-posed loop: I - D22 Dk is singular")
    # y = (I - D22 Dk)^{-1} (C2 x + D21 w + D22 Ck xk);  u = Ck xk + Dk y.
    mi = np.linalg.inv(m)
    y_x, y_xk, y_w = mi @ p.C2, mi @ p.D22 @ ck, mi @ p.D21
    u_x, u_xk, u_w = dk @ y_x, ck + dk @ y_xk, dk @ y_w
    acl = np.block([[p.A + p.B2 @ u_x, p.B2 @ u_xk], [bk @ y_x, ak + bk @ y_xk]])
    bcl = np.vstack([p.B1 + p.B2 @ u_w, bk @ y_w])
    ccl = np.hstack([p.C1 + p.D12 @ u_x, p.D12 @ u_xk])
    dcl = p.D11 + p.D12 @ u_w
    return ct.ss(acl, bcl, ccl, dcl)


def without_d22(plant: ct.StateSpace, nmeas: int, ncon: int) -> ct.StateSpace:
    """The plant with ``D22 = 0``: the loop-shifted plant a controller is designed for
    (:func:`undo_loop_shift` maps that controller back).

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant, inputs ``[w; u]``, outputs ``[z; y]``.
    nmeas, ncon : int
        Number of measurements and controls (the last outputs/inputs).

    Returns
    -------
    control.StateSpace
        The same ``A``, ``B``, ``C`` and ``D`` with its ``u -> y`` block zero.
    """
    d = np.asarray(plant.D, float).copy()
    d[plant.noutputs - nmeas:, plant.ninputs - ncon:] = 0.0
    return ct.ss(plant.A, plant.B, plant.C, d)


def undo_loop_shift(k0: ct.StateSpace, d22: NDArray) -> ct.StateSpace:
    """Controller for a plant with ``D22`` from one designed with ``D22 = 0``.

    ``u = K0 (y - D22 u)``, i.e. ``K = (I + K0 D22)^{-1} K0``.

    Parameters
    ----------
    k0 : control.StateSpace
        Controller ``y -> u`` designed for the plant with ``D22 = 0`` (``nu`` outputs,
        ``ny`` inputs).
    d22 : ndarray, shape (ny, nu)
        The plant's feedthrough from ``u`` to ``y``.

    Returns
    -------
    control.StateSpace
        The controller for the plant with ``D22`` (same order as ``k0``).

    Raises
    ------
    ValueError
        If ``I + Dk0 D22`` is singular (the shifted loop is ill-posed).
    """
    a0, b0, c0, d0 = (np.asarray(m, float) for m in (k0.A, k0.B, k0.C, k0.D))
    d22 = np.asarray(d22, float)
    nu = d0.shape[0]
    m = np.eye(nu) + d0 @ d22
    if np.linalg.cond(m) > 1e12:
        raise ValueError("ill-posed loop shift: I + Dk D22 is singular")
    mi = np.linalg.inv(m)
    a = a0 - b0 @ d22 @ mi @ c0
    b = b0 @ (np.eye(d22.shape[0]) - d22 @ mi @ d0)
    return ct.ss(a, b, mi @ c0, mi @ d0)
