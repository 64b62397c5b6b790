"""3-DOF half-vehicle with a hydraulic lateral actuator (Tanifuji & Nagae 1996, section 2.2).

Degrees of freedom: bogie lateral ``x1``, body lateral ``x2``, body roll ``phi``. The
actuator between body and bogie at height ``h2`` gives the force ``A_s p`` with the cylinder
law (4) ``p = -A_s r_P v_P + p_v``, ``v_P = x2' + h2 phi' - x1'``. Differentiating eqs (1)-(3)
and (4) gives the velocity-acceleration state form (5),

    x0 = [x1', x1'', x2', x2'', phi', phi''],   u = A_s dp_v/dt,   w = dx_R/dt,

built by :func:`state_space_plant`. :func:`second_order_model` builds the same vehicle from
the equations of motion ``M q'' + C q' + K q = F x_R + G p_v`` in displacement form, the
independent model the state form is checked against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Literal

import control as ct
import numpy as np
from numpy.typing import NDArray

#: Output names of :func:`state_space_plant` (the six states, in order).
STATE_NAMES = ("x1_dot", "x1_ddot", "x2_dot", "x2_ddot", "phi_dot", "phi_ddot")


@dataclass(frozen=True)
class VehicleParameters:
    """Parameters of the half-vehicle model (SI units; printed values of section 2.2).

    ``b`` is half the lateral spacing of the vertical secondary springs (printed ``2b``).
    """

    m1: float = 30.0        # bogie mass [kg] (OCR "μ_II")
    m2: float = 30.2        # half body mass [kg]
    I: float = 1.04         # body roll inertia [kg m^2]  # noqa: E741
    kL1: float = 230.0e3    # primary lateral stiffness [N/m]
    kL2: float = 18.0e3     # secondary lateral stiffness [N/m]
    kV2: float = 10.6e3     # secondary vertical stiffness [N/m]
    b: float = 0.200        # half spacing of the vertical springs [m]
    h1: float = 0.169       # lateral spring to body centre of gravity [m]
    h2: float = 0.200       # actuator to body centre of gravity [m]
    As: float = 1.25e-4     # piston area [m^2]
    rP: float = 1.27e11     # equivalent valve resistance [Pa/(m^3/s)]

    def __post_init__(self) -> None:
        for name in ("m1", "m2", "I", "kL1", "kL2", "kV2", "b", "As", "rP"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"VehicleParameters.{name} must be finite and > 0, got {value}")
        for name in ("h1", "h2"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"VehicleParameters.{name} must be finite")

    @property
    def c(self) -> float:
        """Equivalent actuator damping ``r_P A_s^2`` [N s/m]."""
        return self.rP * self.As**2

    def with_body_mass(self, m2: float,
                       roll_inertia: Literal["fixed", "scaled"] = "fixed") -> VehicleParameters:
        """The same vehicle with body mass ``m2``.

        ``roll_inertia="fixed"`` keeps ``I`` (ballast concentrated near the centre of
        gravity); ``"scaled"`` scales it with the mass (ballast distributed like the body).

        Parameters
        ----------
        m2 : float
            The body mass [kg].
        roll_inertia : {"fixed", "scaled"}
            What happens to the roll inertia ``I`` [kg m^2].

        Returns
        -------
        VehicleParameters
        """
        if roll_inertia not in ("fixed", "scaled"):
            raise ValueError(f"roll_inertia must be 'fixed' or 'scaled', got {roll_inertia!r}")
        inertia = self.I * m2 / self.m2 if roll_inertia == "scaled" else self.I
        return replace(self, m2=m2, I=inertia)


def system_matrices(p: VehicleParameters) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Second-order matrices ``M, C, K, F, G`` of ``M q'' + C q' + K q = F x_R + G p_v``.

    ``q = [x1, x2, phi]``. The actuator acts along ``e = [-1, 1, h2]`` (force ``A_s p`` on
    the body, its reaction on the bogie, moment ``h2 A_s p``), and ``v_P = e . q'``, so the
    valve resistance is the damping ``c e e^T`` and ``p_v`` enters through ``A_s e``.

    Parameters
    ----------
    p : VehicleParameters
        The vehicle.

    Returns
    -------
    M, C, K : ndarray
        Mass [kg, kg m^2], damping [N s/m] and stiffness [N/m] matrices (3, 3).
    F, G : ndarray
        Input columns (3, 1) of the track displacement ``x_R`` [N/m] and the valve
        pressure ``p_v`` [m^2].
    """
    e = np.array([-1.0, 1.0, p.h2])
    # Secondary lateral spring elongation x2 + h1 phi - x1 = s . q.
    s = np.array([-1.0, 1.0, p.h1])
    M = np.diag([p.m1, p.m2, p.I])
    K = p.kL2 * np.outer(s, s) + np.diag([p.kL1, 0.0, p.kV2 * p.b**2])
    C = p.c * np.outer(e, e)
    F = np.array([[p.kL1], [0.0], [0.0]])
    G = p.As * e[:, None]
    return M, C, K, F, G


@lru_cache(maxsize=256)
def plant_matrices(p: VehicleParameters) -> tuple[NDArray, NDArray]:
    """State and input matrices of the velocity-acceleration state form (5).

    Parameters
    ----------
    p : VehicleParameters
        The vehicle.

    Returns
    -------
    A : ndarray
        State matrix (6, 6) [1/s, 1/s^2 in the acceleration rows], read-only.
    B : ndarray
        Input matrix (6, 2) of ``[w, u]``, read-only (cached per vehicle).
    """
    M, C, K, F, G = system_matrices(p)
    Minv = np.linalg.inv(M)
    # x0 = [q1', q1'', q2', q2'', q3', q3''] interleaves velocity and acceleration.
    A = np.zeros((6, 6))
    B = np.zeros((6, 2))
    vel, acc = [0, 2, 4], [1, 3, 5]
    A[np.ix_(vel, acc)] = np.eye(3)
    A[np.ix_(acc, vel)] = -Minv @ K
    A[np.ix_(acc, acc)] = -Minv @ C
    B[acc, 0] = (Minv @ F)[:, 0]
    B[acc, 1] = (Minv @ G)[:, 0] / p.As
    A.flags.writeable = B.flags.writeable = False
    return A, B


def state_space_plant(p: VehicleParameters) -> ct.StateSpace:
    """Velocity-acceleration state form (5): inputs ``[w, u]``, outputs the six states.

    Parameters
    ----------
    p : VehicleParameters
        The vehicle.

    Returns
    -------
    control.StateSpace
        ``A0, [B01 B02], I6, 0`` (:func:`plant_matrices`); the derivative of the
        second-order model with the cylinder law differentiated, ``A_s p' = -c v_P' + u``.
    """
    A, B = plant_matrices(p)
    return ct.ss(A.copy(), B.copy(), np.eye(6), np.zeros((6, 2)), inputs=["w", "u"],
                 outputs=list(STATE_NAMES), name="vehicle")


def second_order_model(p: VehicleParameters) -> ct.StateSpace:
    """Displacement-form model: inputs ``[x_R, p_v]``, outputs ``[x1, x2, phi]``.

    Built directly from ``M, C, K`` with states ``[q, q']``; used to check
    :func:`state_space_plant` (``w -> x2'`` must equal ``x_R -> x2``, and ``u -> x2'``
    must equal ``(p_v -> x2) / A_s``).

    Parameters
    ----------
    p : VehicleParameters
        The vehicle.

    Returns
    -------
    control.StateSpace
        Inputs ``x_R`` [m], ``p_v`` [Pa]; outputs ``x1``, ``x2`` [m], ``phi`` [rad].
    """
    M, C, K, F, G = system_matrices(p)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ C]])
    B = np.vstack([np.zeros((3, 2)), Minv @ np.hstack([F, G])])
    Cout = np.hstack([np.eye(3), np.zeros((3, 3))])
    return ct.ss(A, B, Cout, np.zeros((3, 2)), inputs=["x_R", "p_v"],
                 outputs=["x1", "x2", "phi"], name="vehicle_2nd_order")


@dataclass(frozen=True)
class Mode:
    """One open-loop mode: pole, frequency [Hz], damping ratio and shape ``x2/phi``."""

    pole: complex
    frequency_hz: float
    damping: float
    x2_over_phi: complex


def open_loop_modes(p: VehicleParameters) -> list[Mode]:
    """Open-loop modes of the vehicle (poles of ``A0``, upper half plane and real axis),
    sorted by frequency, with the lateral/roll ratio of the velocity eigenvector.

    Parameters
    ----------
    p : VehicleParameters
        The vehicle.

    Returns
    -------
    list of Mode
        Pole [1/s], frequency [Hz], damping ratio [-] and ``x2/phi`` [m/rad] per mode.
    """
    A = state_space_plant(p).A
    lam, vec = np.linalg.eig(A)
    modes = []
    for k in np.argsort(np.abs(lam)):
        if lam[k].imag < 0:
            continue
        wn = abs(lam[k])
        # Velocity components x2' and phi' have the same ratio as the displacements.
        ratio = vec[2, k] / vec[4, k] if abs(vec[4, k]) > 0 else complex(np.inf)
        modes.append(Mode(complex(lam[k]), wn / (2 * np.pi), -lam[k].real / wn, complex(ratio)))
    return modes
