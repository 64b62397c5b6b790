"""Controller types (Table 1), weights (section 3.2) and the generalised plant (eqs 6-9).

The weight formulas (eqs 10-15) are lost in the OCR; the shapes follow the text:
first-order low-pass body weights ``W_yL = (1/gamma) wc/(s + wc)`` with the corner ``fA``
(type 1/3, "first natural frequency") or ``fB`` (type 2/4, "first to second natural
frequency"), the roll weight ``W_yR = roll_factor * W_yL`` (printed: 20x), a constant bogie
weight ``W_yT`` (eq 16, printed 1e-8) and a control weight
``W_u = cu ((s + 2 pi fz)/(s + 2 pi fp))^order`` that penalises low frequencies. ``gamma``
is an inverse weight gain, not the H-infinity bound.

Generalised plant (python-control convention, inputs ``[w; delta; u]``, outputs
``[z; y]``): ``w = x_R'``; ``delta`` are the fictitious measurement disturbances of eq (9),
``y = C2 x + diag(d) delta``; ``z = [W_yL x2''; W_yR phi''; (W_yT x1''); W_u u]``. The
weights act on the noise-free accelerations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .plant import STATE_NAMES, VehicleParameters, state_space_plant

#: Measured accelerations (state names) of the two measurement sets of section 3.1.
MEASUREMENTS = {
    "y2": ("x2_ddot", "phi_ddot"),
    "y3": ("x1_ddot", "x2_ddot", "phi_ddot"),
}


@dataclass(frozen=True)
class ControllerType:
    """One row of Table 1: the measurement set and the body-weight shape (``"A"``/``"B"``)."""

    number: int
    measured: str
    shape: str

    @property
    def outputs(self) -> tuple[str, ...]:
        """The measured accelerations (state names) of this type."""
        return MEASUREMENTS[self.measured]


#: Table 1: types 1/2 measure the body (y2), 3/4 add the bogie (y3); 1/3 use W_yA, 2/4 W_yB.
CONTROLLER_TYPES = {
    1: ControllerType(1, "y2", "A"),
    2: ControllerType(2, "y2", "B"),
    3: ControllerType(3, "y3", "A"),
    4: ControllerType(4, "y3", "B"),
}


def controller_type(number: int) -> ControllerType:
    """Table 1 row ``number``.

    Parameters
    ----------
    number : int
        The controller type, 1-4.

    Returns
    -------
    ControllerType
        Its measurement set and body-weight shape.

    Raises
    ------
    ValueError
        For another number.
    """
    if number not in CONTROLLER_TYPES:
        raise ValueError(f"controller type must be one of {sorted(CONTROLLER_TYPES)}, "
                         f"got {number!r}")
    return CONTROLLER_TYPES[number]


@dataclass(frozen=True)
class Weights:
    """Weight parameters (assumed values; the paper prints only 20x roll and 1e-8 bogie).

    ``corner_hz`` maps the shapes ``"A"``, ``"B"`` to the body-weight corner frequency;
    ``noise`` maps the measurement sets ``"y2"``, ``"y3"`` to the fictitious-disturbance
    coefficients ``d`` of eq (9), one per measured acceleration, or to ``()`` for none.
    The paper adds them only for ``y2`` (section 3.1), so ``y3`` defaults to ``()``: the
    as-printed types 3/4 have ``D21 = 0`` (a singular problem, LMI synthesis only).
    """

    corner_hz: dict[str, float] = field(default_factory=lambda: {"A": 3.0, "B": 15.0})
    roll_factor: float = 20.0
    bogie: float = 1.0e-8
    wu_gain: float = 1.0
    wu_zero_hz: float = 8.0
    wu_pole_hz: float = 0.5
    wu_order: int = 2
    noise: dict[str, tuple[float, ...]] = field(default_factory=lambda: {
        "y2": (1.0, 0.1), "y3": ()})

    def __post_init__(self) -> None:
        for key in ("A", "B"):
            if key not in self.corner_hz or not self.corner_hz[key] > 0:
                raise ValueError(f"Weights.corner_hz must give a frequency > 0 for 'A' and "
                                 f"'B', got {self.corner_hz}")
        for name in ("roll_factor", "bogie", "wu_gain", "wu_zero_hz", "wu_pole_hz"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"Weights.{name} must be finite and > 0, got {value}")
        if self.wu_order not in (0, 1, 2, 3):
            raise ValueError(f"Weights.wu_order must be 0, 1, 2 or 3, got {self.wu_order}")
        for key, names in MEASUREMENTS.items():
            d = self.noise.get(key)
            if d is None or (len(d) and (len(d) != len(names) or min(d) <= 0)):
                raise ValueError(f"Weights.noise['{key}'] must hold {len(names)} positive "
                                 f"coefficients (for {names}) or none, got {d}")

    @classmethod
    def from_config(cls, cfg: dict) -> Weights:
        """Build from the ``weights`` block of the railway config.

        Parameters
        ----------
        cfg : dict
            ``corner_hz`` [Hz], ``roll_factor`` [-], ``bogie`` [-], ``W_u`` (``gain`` [-],
            ``zero_hz``, ``pole_hz`` [Hz], ``order``) and ``noise`` (per measurement set).

        Returns
        -------
        Weights
        """
        wu = cfg["W_u"]
        return cls(corner_hz={"A": cfg["corner_hz"]["A"], "B": cfg["corner_hz"]["B"]},
                   roll_factor=cfg["roll_factor"], bogie=cfg["bogie"], wu_gain=wu["gain"],
                   wu_zero_hz=wu["zero_hz"], wu_pole_hz=wu["pole_hz"], wu_order=wu["order"],
                   noise={k: tuple(v or ()) for k, v in cfg["noise"].items()})

    def has_noise(self, measured: str) -> bool:
        """Whether the measurement set carries fictitious disturbances (``D21`` full rank).

        Parameters
        ----------
        measured : str
            ``"y2"`` or ``"y3"``.

        Returns
        -------
        bool
        """
        return len(self.noise[measured]) > 0

    def body_lateral(self, shape: str, gamma: float) -> ct.TransferFunction:
        """``W_yL = (1/gamma) wc/(s + wc)`` of shape ``"A"`` or ``"B"``.

        Parameters
        ----------
        shape : str
            ``"A"`` or ``"B"`` (the corner frequency ``corner_hz[shape]`` [Hz]).
        gamma : float
            The inverse weight gain [-], > 0.

        Returns
        -------
        control.TransferFunction
            The weight [-].
        """
        _check_gamma(gamma)
        wc = 2 * np.pi * self.corner_hz[shape]
        return ct.tf([wc / gamma], [1.0, wc])

    def control(self) -> ct.TransferFunction:
        """``W_u = cu ((s + 2 pi fz)/(s + 2 pi fp))^order``.

        Returns
        -------
        control.TransferFunction
            The control weight [-] (``u`` in the units of eq (5)).
        """
        a, b = 2 * np.pi * self.wu_zero_hz, 2 * np.pi * self.wu_pole_hz
        num, den = np.array([self.wu_gain]), np.array([1.0])
        for _ in range(self.wu_order):
            num, den = np.polymul(num, [1.0, a]), np.polymul(den, [1.0, b])
        return ct.tf(num, den)


def _check_gamma(gamma: float) -> None:
    if not (math.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma (inverse weight gain) must be finite and > 0, got {gamma}")


def _select(names: Sequence[str]) -> NDArray:
    return np.eye(6)[[STATE_NAMES.index(n) for n in names]]


@dataclass(frozen=True)
class GeneralizedPlant:
    """Generalised plant ``G`` with its partition (``nmeas`` measurements, ``ncon`` = 1)."""

    system: ct.StateSpace
    nmeas: int
    ncon: int
    type: ControllerType
    gamma: float


def generalized_plant(vehicle: VehicleParameters, ctype: int, gamma: float,
                      weights: Weights) -> GeneralizedPlant:
    """The generalised plant of eqs (6)-(9) for controller type ``ctype`` at ``gamma``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle the controller is designed for.
    ctype : int
        Table 1 type (1-4).
    gamma : float
        Inverse gain of the body weights (``W_y ~ 1/gamma``), > 0.
    weights : Weights
        Weight shapes, gains and fictitious measurement disturbances.

    Returns
    -------
    GeneralizedPlant
        ``system`` has inputs ``[w, delta_1..delta_ny, u]`` (no ``delta`` when
        ``weights.noise`` is empty for the measurement set) and outputs
        ``[z_L, z_R, (z_T), z_u, y_1..y_ny]``; states: 6 vehicle, 2 body weights, the
        ``W_u`` states.
    """
    t = controller_type(ctype)
    _check_gamma(gamma)
    veh = state_space_plant(vehicle)
    A0, B0 = veh.A, veh.B
    ny = len(t.outputs)
    wc = 2 * np.pi * weights.corner_hz[t.shape]
    acc = _select(("x2_ddot", "phi_ddot"))
    # Body weights: two first-order filters xw' = -wc xw + wc [x2''; phi''].
    Aw, Bw = -wc * np.eye(2), wc * acc
    Cw = np.diag([1.0 / gamma, weights.roll_factor / gamma])
    wu = ct.tf2ss(weights.control())
    Au, Bu, Cu, Du = (np.atleast_2d(np.asarray(m, dtype=float))
                      for m in (wu.A, wu.B, wu.C, wu.D))
    nu = Au.shape[0]
    n = 6 + 2 + nu
    A = np.zeros((n, n))
    A[:6, :6] = A0
    A[6:8, :6] = Bw
    A[6:8, 6:8] = Aw
    if nu:
        A[8:, 8:] = Au
    d = np.asarray(weights.noise[t.measured], dtype=float)
    nd = d.size  # 0: no fictitious disturbance (as printed for y3), D21 = 0
    nw = 1 + nd
    B1 = np.zeros((n, nw))
    B1[:6, 0] = B0[:, 0]
    B2 = np.zeros((n, 1))
    B2[:6, 0] = B0[:, 1]
    if nu:
        B2[8:, :] = Bu
    # Performance outputs.
    rows_C1, rows_D12 = [], []
    c_w = np.zeros((2, n))
    c_w[:, 6:8] = Cw
    rows_C1.append(c_w)
    rows_D12.append(np.zeros((2, 1)))
    if t.measured == "y3":
        c_t = np.zeros((1, n))
        c_t[0, :6] = weights.bogie * _select(("x1_ddot",))[0]
        rows_C1.append(c_t)
        rows_D12.append(np.zeros((1, 1)))
    c_u = np.zeros((1, n))
    if nu:
        c_u[0, 8:] = Cu[0]
    rows_C1.append(c_u)
    rows_D12.append(Du)
    C1, D12 = np.vstack(rows_C1), np.vstack(rows_D12)
    nz = C1.shape[0]
    C2 = np.zeros((ny, n))
    C2[:, :6] = _select(t.outputs)
    D21 = np.hstack([np.zeros((ny, 1)), np.diag(d).reshape(ny, nd)])
    B = np.hstack([B1, B2])
    C = np.vstack([C1, C2])
    D = np.block([[np.zeros((nz, nw)), D12], [D21, np.zeros((ny, 1))]])
    zn = ["z_L", "z_R"] + (["z_T"] if t.measured == "y3" else []) + ["z_u"]
    deltas = [f"delta_{k}" for k in t.outputs] if nd else []
    sys = ct.ss(A, B, C, D, inputs=["w"] + deltas + ["u"],
                outputs=zn + list(t.outputs), name=f"G_type{t.number}")
    return GeneralizedPlant(sys, ny, 1, t, float(gamma))


def magnitude(tf: ct.TransferFunction, f_hz: ArrayLike) -> NDArray:
    """``|tf(j 2 pi f)|`` on the frequency grid ``f_hz``.

    Parameters
    ----------
    tf : control.TransferFunction
        A continuous transfer function.
    f_hz : array_like
        Frequencies [Hz].

    Returns
    -------
    ndarray
        The magnitudes, in the units of ``tf``.
    """
    return np.abs(np.asarray(tf(2j * np.pi * np.asarray(f_hz, dtype=float)), dtype=complex))
