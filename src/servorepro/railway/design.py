"""Controllers for the vehicle: H-infinity designs (types 1-4), LQG, discretisation.

The H-infinity syntheses are those of :mod:`servorepro.hinf` (imported when used): the
checked Riccati bisection gives the optimal level of the generalised plant, and the central
controller at ``backoff x`` that level is the paper's method (MATLAB's ``hinfsyn``); the
LMI controller at the same back-off is reported beside it.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Any, Literal

import control as ct
import numpy as np

from .analysis import measurement_matrix
from .levels import DesignFamily, family_key
from .plant import STATE_NAMES, VehicleParameters, state_space_plant
from .weights import Weights, controller_type, generalized_plant

log = logging.getLogger(__name__)


@dataclass
class HinfDesign:
    """One H-infinity design: the controller, the optimal and achieved levels."""

    controller: ct.StateSpace
    gamma_opt: float        # optimal closed-loop H-infinity norm of the generalised plant
    gamma_achieved: float   # recomputed norm of the closed loop with ``controller``
    method: str
    ctype: int
    weight_gamma: float     # the paper's gamma (inverse weight gain)
    timings: dict[str, float] = field(default_factory=dict)


def design_hinf(vehicle: VehicleParameters, ctype: int, gamma: float, weights: Weights,
                method: Literal["riccati", "lmi"] = "riccati",
                backoff: float = 1.01, lmi_backend: str = "cvxpy") -> HinfDesign:
    """Near-optimal H-infinity controller of type ``ctype`` at the weight gain ``gamma``.

    ``method="riccati"``: the optimal level by the checked bisection, then the central
    controller at ``backoff`` times that level. ``method="lmi"``: the LMI synthesis with
    the same back-off (its controller is not the central one).

    The Riccati method needs ``D21`` of full row rank: a measurement set without
    fictitious disturbances (``weights.noise[...] == ()``, types 3/4 as printed) is
    refused; design it by the LMI or give ``weights`` a regularising noise.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle the controller is designed for.
    ctype : int
        Table 1 type (1-4).
    gamma : float
        The paper's weight gain ``gamma`` [-] (inverse gain of the body weights).
    weights : Weights
        The weights.
    method : {"riccati", "lmi"}
        The synthesis.
    backoff : float
        Factor >= 1 above the optimal level at which the controller is built.
    lmi_backend : {"cvxpy", "direct"}
        How the LMIs reach the solver (:func:`servorepro.hinf.lmi_synthesis`); both give
        the same certified design (the well-posed controller stage, within about 2e-7).

    Returns
    -------
    HinfDesign
        The controller with the optimal and achieved levels [-].

    Raises
    ------
    ValueError
        For an unknown ``method``, ``backoff < 1`` or the Riccati method on ``D21 = 0``.
    servorepro.hinf.HinfSynthesisError
        When the solver fails (the message names the plant and the solver status).
    """
    from ..hinf import riccati_synthesis

    if method not in ("riccati", "lmi"):
        raise ValueError(f"method must be 'riccati' or 'lmi', got {method!r}")
    if not (math.isfinite(backoff) and backoff >= 1.0):
        raise ValueError(f"backoff must be >= 1, got {backoff}")
    measured = controller_type(ctype).measured
    if method == "riccati" and not weights.has_noise(measured):
        raise ValueError(f"type {ctype} has no fictitious disturbance on {measured} "
                         "(D21 = 0, singular): the Riccati synthesis needs D21 of full row "
                         "rank; use method='lmi' or a regularising Weights.noise")
    gp = generalized_plant(vehicle, ctype, gamma, weights)
    if method == "riccati":
        opt = riccati_synthesis(gp.system, gp.nmeas, gp.ncon)
        gamma_opt = float(opt.gamma_certified)  # smallest accepted level (bisection rtol)
        timings = {f"opt_{k}": v for k, v in opt.timings.items()}
        res = riccati_synthesis(gp.system, gp.nmeas, gp.ncon, gamma=backoff * gamma_opt)
    else:
        from ..hinf import lmi_synthesis

        res = lmi_synthesis(gp.system, gp.nmeas, gp.ncon, backoff=backoff, backend=lmi_backend)
        gamma_opt = float(res.info["gamma_opt"])  # the LMI optimum; design at backoff x it
        if res.info.get("controller") != "well_posed":
            # the fallback stage's controller is decided by rounding: the figures' outcomes
            # could then differ on another machine, so say so where the job's log shows it
            log.warning("railway type %d at gamma %g: the LMI controller comes from the %s "
                        "stage, not the well-posed one (%s)", ctype, gamma,
                        res.info.get("controller"), res.status)
        timings = {}
    timings.update(res.timings)
    return HinfDesign(res.controller, gamma_opt, float(res.gamma), method, ctype,
                      float(gamma), timings)


@dataclass(frozen=True)
class LQGTuning:
    """LQG tuning (ref (4) is not available; own documented choice).

    Cost ``int (x2''^2 + (roll_factor phi'')^2 + rho u^2) dt``; Kalman filter with the
    track-velocity disturbance ``w`` of intensity ``w_intensity`` and white measurement
    noise of intensities ``v_intensity`` (one per measured acceleration).
    """

    rho: float
    roll_factor: float
    w_intensity: float
    v_intensity: tuple[float, ...]

    def __post_init__(self) -> None:
        for name in ("rho", "roll_factor", "w_intensity"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"LQGTuning.{name} must be finite and > 0, got {value}")
        if min(self.v_intensity) <= 0:
            raise ValueError(f"LQGTuning.v_intensity must be > 0, got {self.v_intensity}")


def lqg_controller(vehicle: VehicleParameters, measured: str,
                   tuning: LQGTuning) -> ct.StateSpace:
    """LQG controller ``K: y -> u`` (positive feedback ``u = +K y``).

    ``K = ss(A - B2 Kc - L Cy, L, -Kc, 0)`` with the LQR gain ``Kc`` and the Kalman gain
    ``L`` of the vehicle designed at ``vehicle``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle designed for.
    measured : str
        ``"y2"`` or ``"y3"``.
    tuning : LQGTuning
        Cost and noise intensities (one measurement intensity per measured acceleration).

    Returns
    -------
    control.StateSpace
        The controller ``y -> u``.

    Raises
    ------
    ValueError
        When ``tuning.v_intensity`` does not match ``measured``.
    """
    Cy = measurement_matrix(measured)
    if len(tuning.v_intensity) != Cy.shape[0]:
        raise ValueError(f"LQGTuning.v_intensity needs {Cy.shape[0]} values for {measured}, "
                         f"got {len(tuning.v_intensity)}")
    veh = state_space_plant(vehicle)
    A, B = np.asarray(veh.A), np.asarray(veh.B)
    B1, B2 = B[:, :1], B[:, 1:]
    Cz = np.eye(6)[[STATE_NAMES.index("x2_ddot"), STATE_NAMES.index("phi_ddot")]]
    Cz = np.diag([1.0, tuning.roll_factor]) @ Cz
    Kc, _, _ = ct.lqr(A, B2, Cz.T @ Cz, np.array([[tuning.rho]]))
    L, _, _ = ct.lqe(A, B1, Cy, np.array([[tuning.w_intensity]]),
                     np.diag(tuning.v_intensity))
    Kc, L = np.asarray(Kc), np.asarray(L)
    return ct.ss(A - B2 @ Kc - L @ Cy, L, -Kc, np.zeros((1, Cy.shape[0])))


def discretize(K: ct.StateSpace, Ts: float, method: Literal["tustin", "zoh"] = "tustin",
               delay: bool = False) -> ct.StateSpace:
    """Discrete controller at the sampling period ``Ts`` [s].

    ``method`` is ``"tustin"`` (bilinear) or ``"zoh"``; ``delay=True`` appends one
    sample of computation delay, ``u[k] = v[k-1]``.

    Parameters
    ----------
    K : control.StateSpace
        Continuous controller.
    Ts : float
        Sampling period [s], > 0.
    method : {"tustin", "zoh"}
        The discretisation.
    delay : bool
        Whether to append one sample of delay.

    Returns
    -------
    control.StateSpace
        Discrete controller with ``dt = Ts``.
    """
    if method not in ("tustin", "zoh"):
        raise ValueError(f"method must be 'tustin' or 'zoh', got {method!r}")
    if not (math.isfinite(Ts) and Ts > 0):
        raise ValueError(f"Ts must be finite and > 0, got {Ts}")
    Kd = ct.sample_system(K, Ts, method=method)
    if not delay:
        return Kd
    unit_delay = ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], Ts)
    return ct.series(Kd, unit_delay)


def summary(design: HinfDesign) -> dict[str, Any]:
    """Flat record of a design for tables.

    Parameters
    ----------
    design : HinfDesign
        The design.

    Returns
    -------
    dict
        Type, weight gain [-], optimal and achieved levels [-], method and
        ``alpha_Km`` [1/s].
    """
    return {"type": design.ctype, "gamma_weight": design.weight_gamma,
            "gamma_opt": design.gamma_opt, "gamma_achieved": design.gamma_achieved,
            "method": design.method,
            "alpha_Km [1/s]": float(np.linalg.eigvals(design.controller.A).real.max())
            if design.controller.nstates else -np.inf}


def controller_instability_threshold(vehicle: VehicleParameters, ctype: int, weights: Weights,
                                     lo: float, hi: float, backoff: float = 1.01,
                                     xtol: float = 1e-3,
                                     family: DesignFamily | None = None) -> float:
    """Weight gain ``gamma`` in ``[lo, hi]`` below which the central controller of type
    ``ctype`` has unstable poles (``alpha_Km = 0``), by Brent's method on ``alpha_Km``.

    ``alpha_Km`` must change sign on ``[lo, hi]`` (stable at ``hi``, unstable at ``lo``);
    otherwise a ValueError names the values found.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle designed for.
    ctype : int
        Table 1 type (1-4).
    weights : Weights
        Weights (their measurement set must carry a fictitious disturbance).
    lo, hi : float
        The bracket of weight gains [-].
    backoff : float
        Factor >= 1 above the optimal level at which the controllers are built.
    xtol : float
        Tolerance of Brent's method on ``log(gamma)`` (relative in ``gamma``).
    family : DesignFamily, optional
        Designs of ``ctype`` with ``weights``: each level bracketed from its neighbours
        (the same ``rtol`` as the full bisection; see :func:`stability_threshold`).
        Without it, every design bisects its level from scratch (:func:`design_hinf`).

    Returns
    -------
    float
        The threshold weight gain [-].
    """
    if family is not None and (family.key != family_key(ctype, weights)
                               or family.vehicle != vehicle):
        raise ValueError("family must hold designs of the same vehicle, type and weights")

    def alpha(log_gamma: float) -> float:
        gamma = float(np.exp(log_gamma))
        if family is not None:
            K = family.design(gamma, backoff).controller
        else:
            K = design_hinf(vehicle, ctype, gamma, weights, backoff=backoff).controller
        return float(np.linalg.eigvals(K.A).real.max())

    a_lo, a_hi = alpha(np.log(lo)), alpha(np.log(hi))
    if not (a_lo > 0 > a_hi):
        raise ValueError(f"alpha_Km does not change sign on gamma in [{lo}, {hi}] for type "
                         f"{ctype}: alpha_Km = {a_lo:.4g} at {lo}, {a_hi:.4g} at {hi}")
    from scipy.optimize import brentq

    return float(np.exp(brentq(alpha, np.log(lo), np.log(hi), xtol=xtol)))


def stability_threshold(vehicle: VehicleParameters, ctype: int, weights: Weights,
                        grid: np.ndarray, backoff: float = 1.01, xtol: float = 1e-3,
                        family: DesignFamily | None = None) -> float:
    """Smallest weight gain ``gamma`` above which the central controller of type ``ctype``
    is stable: scanned on ``grid`` from the top, then refined by Brent's method.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle the controllers are designed for.
    ctype : int
        Table 1 type (1-4).
    weights : Weights
        Weights (their measurement set must carry a fictitious disturbance).
    grid : ndarray
        Weight gains [-] scanned from the largest.
    backoff : float
        Factor >= 1 above the optimal level at which the controllers are built.
    xtol : float
        Absolute tolerance of Brent's method on ``log(gamma)``.
    family : DesignFamily, optional
        Designs of ``ctype`` with ``weights`` made so far: each level is bracketed from
        its neighbours (:class:`~servorepro.railway.levels.DesignFamily`, the same
        ``rtol`` as the full bisection) and kept for later calls. Without it, every
        design bisects its level from scratch (:func:`design_hinf`).

    Returns
    -------
    float
        The threshold [-]; ``grid.min()`` when every grid design is stable, ``nan`` when
        the largest is unstable. Because scaling every performance output by ``gamma``
        leaves the H-infinity controller unchanged, the threshold is exactly
        proportional to ``1/weights.wu_gain`` (used to calibrate that gain).
    """
    from scipy.optimize import brentq

    if family is not None and (family.key != family_key(ctype, weights)
                               or family.vehicle != vehicle):
        raise ValueError("family must hold designs of the same vehicle, type and weights")
    g = np.sort(np.asarray(grid, dtype=float))[::-1]

    def alpha(log_gamma: float) -> float:
        gamma = float(np.exp(log_gamma))
        if family is not None:
            K = family.design(gamma, backoff).controller
        else:
            K = design_hinf(vehicle, ctype, gamma, weights, backoff=backoff).controller
        return float(np.linalg.eigvals(K.A).real.max())

    if alpha(np.log(g[0])) >= 0:
        return float("nan")
    for hi, lo in zip(g[:-1], g[1:], strict=True):
        if alpha(np.log(lo)) >= 0:
            return float(np.exp(brentq(alpha, np.log(lo), np.log(hi), xtol=xtol)))
    return float(g[-1])
