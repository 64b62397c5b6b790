"""Optimal H-infinity levels of many nearby designs, each bracketed from its neighbours.

A sweep over the weight gain ``gamma`` (Fig. 5, the weight study) solves the same
generalised plant at many nearby ``gamma``. :func:`riccati_synthesis` bisects every level
from scratch (about 19 checked fixed-level solves); :class:`DesignFamily` predicts the
optimal level from the designs already made (log-log interpolation), brackets it with a
few fixed-level checks around the prediction and bisects only that bracket to the same
relative width. Every level is checked exactly as the full bisection checks it (slycot's
fixed-level solver, closed-loop stability, the independent H-infinity norm); a level is
rejected early when the closed-loop ``sigma_max`` at a probe frequency (``0`` and the
peak frequency of the best accepted loop) already exceeds it, which is a lower bound of
the norm, so no rejection is weaker than the full check. The smallest accepted level of
the bracket is as certified as that of the full bisection and lies within the same
``rtol`` of the optimum; the two differ by at most that width.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import control as ct
import numpy as np
import slycot
from slycot.exceptions import SlycotError

from ..hinf import (
    HinfSynthesisError,
    central_controller,
    closed_loop,
    hinf_norm_peak,
    is_stable,
    riccati_synthesis,
    sigma_max_grid,
)
from .plant import VehicleParameters
from .weights import (
    MEASUREMENTS,
    GeneralizedPlant,
    Weights,
    controller_type,
    generalized_plant,
)


@dataclass
class LevelTrial:
    """One checked fixed-level solve: level, verdict, reason, achieved norm, peak [rad/s]."""

    gamma: float
    accepted: bool
    status: str
    achieved: float = math.nan
    omega_peak: float = math.nan


def check_level(gp: GeneralizedPlant, gamma: float, probes: tuple[float, ...] = (0.0,),
                norm_rtol: float = 1e-8) -> LevelTrial:
    """Whether the central controller at level ``gamma`` is admissible (checked).

    Parameters
    ----------
    gp : GeneralizedPlant
        Regular generalised plant (``D21`` of full row rank).
    gamma : float
        The level [-] (closed-loop H-infinity norm bound), > 0.
    probes : tuple of float
        Frequencies [rad/s] where ``sigma_max`` of the closed loop is evaluated before the
        full norm: a value above the level rejects it at once.
    norm_rtol : float
        Accuracy of the independent closed-loop norm; a level is accepted when the norm
        does not exceed it by more than ``2 norm_rtol`` relative (as
        :func:`servorepro.hinf.riccati_synthesis` accepts).

    Returns
    -------
    LevelTrial
        ``accepted`` with the achieved norm and its peak frequency [rad/s], or the reason
        of the rejection.
    """
    P = gp.system
    A, B, C, D = (np.asarray(m, dtype=float) for m in (P.A, P.B, P.C, P.D))
    try:
        out = slycot.sb10ad(A.shape[0], B.shape[1], C.shape[0], gp.ncon, gp.nmeas, gamma,
                            A, B, C, D, job=4)
    except SlycotError as exc:
        return LevelTrial(gamma, False, f"sb10ad: {str(exc).strip().splitlines()[0]}")
    K = ct.ss(*out[1:5])
    cl = closed_loop(P, K, gp.nmeas, gp.ncon)
    if not is_stable(cl):
        return LevelTrial(gamma, False, "sb10ad ok, closed loop unstable")
    bound = gamma * (1.0 + 2.0 * norm_rtol)
    sig = np.nan_to_num(sigma_max_grid(cl, np.asarray(probes, dtype=float)), nan=0.0)
    if sig.max() > bound:
        return LevelTrial(gamma, False, f"sb10ad ok, sigma_max {sig.max():.8g} at a probe "
                          "frequency exceeds the level")
    achieved, w_peak = hinf_norm_peak(cl, rtol=norm_rtol)
    if achieved > bound:
        return LevelTrial(gamma, False, f"sb10ad ok, achieved norm {achieved:.8g} exceeds "
                          "the level", achieved, w_peak)
    return LevelTrial(gamma, True, "accepted", achieved, w_peak)


def bracketed_level(gp: GeneralizedPlant, guess: float, spread: float = 5e-3,
                    rtol: float = 1e-4, norm_rtol: float = 1e-8,
                    max_solves: int = 60) -> tuple[float, list[LevelTrial]]:
    """Smallest accepted level of a bisection bracketed around a predicted optimum.

    Parameters
    ----------
    gp : GeneralizedPlant
        Regular generalised plant.
    guess : float
        Predicted optimal level [-], > 0.
    spread : float
        Relative distance of the first bracket ends from ``guess``; a bracket end on the
        wrong side moves away geometrically (the distance to the power 4 each time).
    rtol : float
        Relative width ``hi/lo - 1`` at which the bisection stops (that of
        :func:`servorepro.hinf.riccati_synthesis` by default).
    norm_rtol : float
        Accuracy of the closed-loop norm (see :func:`check_level`).
    max_solves : int
        Limit on the fixed-level solves.

    Returns
    -------
    gamma_certified : float
        The smallest accepted level [-].
    trials : list of LevelTrial
        Every fixed-level check, in order.

    Raises
    ------
    HinfSynthesisError
        When no level is accepted within ``max_solves`` solves (the message names the
        guess and the last status).
    """
    if not (math.isfinite(guess) and guess > 0 and 0 < spread < 1):
        raise ValueError(f"guess must be finite and > 0 and spread in (0, 1), got guess "
                         f"{guess}, spread {spread}")
    trials: list[LevelTrial] = []

    def solve(g: float) -> LevelTrial:
        if len(trials) >= max_solves:
            raise HinfSynthesisError(
                f"bracketed_level: {max_solves} fixed-level solves exhausted (type "
                f"{gp.type.number}, gamma {gp.gamma:g}, guess {guess:.8g}, last level "
                f"{g:.8g}: {trials[-1].status})")
        best = min((t for t in trials if t.accepted), key=lambda t: t.gamma, default=None)
        probes = (0.0,) if best is None else (0.0, best.omega_peak)
        t = check_level(gp, g, probes, norm_rtol)
        trials.append(t)
        return t

    up = 1.0 + spread
    lo = 0.0
    best = solve(guess * up)
    while not best.accepted:
        lo = best.gamma
        up = up**4
        best = solve(guess * up)
    if lo == 0.0:
        down = 1.0 + spread
        while True:
            t = solve(min(guess / down, best.achieved))
            if not t.accepted:
                lo = t.gamma
                break
            best = t
            down = down**4
    hi = best.gamma
    while hi / lo - 1.0 > rtol:
        mid = math.sqrt(lo * hi)
        if lo < best.achieved < mid:
            # As in the full bisection: the accepted controller's norm is the next level.
            mid = best.achieved * (1.0 + 2.0 * norm_rtol)
        t = solve(mid)
        if t.accepted:
            best, hi = t, mid
        else:
            lo = mid
    return hi, trials


def family_key(ctype: int, weights: Weights) -> str:
    """What the generalised plant of ``ctype`` depends on: the type and the weights, with
    the fictitious disturbance of the other measurement set left out (equal keys give
    identical plants at every ``gamma``).

    Parameters
    ----------
    ctype : int
        Table 1 type (1-4).
    weights : Weights
        The weights.

    Returns
    -------
    str
        The key.
    """
    measured = controller_type(ctype).measured
    noise = {m: (weights.noise[m] if m == measured else ()) for m in MEASUREMENTS}
    return f"type {ctype}: {replace(weights, noise=noise)!r}"


@dataclass
class FamilyDesign:
    """A design of a :class:`DesignFamily`: the central controller at ``backoff`` times
    the optimal level."""

    controller: ct.StateSpace
    gamma_opt: float         # smallest accepted level [-]
    gamma_achieved: float    # recomputed closed-loop norm of ``controller`` [-]
    weight_gamma: float      # the paper's gamma [-]
    n_solves: int            # fixed-level solves spent on the optimal level
    timings: dict[str, float] = field(default_factory=dict)


class DesignFamily:
    """Riccati central-controller designs of one type and weights at many ``gamma``.

    The first design bisects its level from scratch
    (:func:`servorepro.hinf.riccati_synthesis`, as :func:`~servorepro.railway.design_hinf`
    does); every later one starts from the level predicted by log-log interpolation of
    the nearest designs (:func:`bracketed_level`). Designs are kept, so asking for the
    same ``gamma`` twice solves nothing.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle the controllers are designed for.
    ctype : int
        Table 1 type (1-4).
    weights : Weights
        Weights; their measurement set must carry a fictitious disturbance (``D21`` full
        row rank).
    backoff : float
        Default factor >= 1 above the optimal level at which the central controller is
        built.
    rtol : float
        Relative bisection width of the optimal level.
    """

    def __init__(self, vehicle: VehicleParameters, ctype: int, weights: Weights,
                 backoff: float = 1.01, rtol: float = 1e-4) -> None:
        measured = controller_type(ctype).measured
        if not weights.has_noise(measured):
            raise ValueError(f"type {ctype} has no fictitious disturbance on {measured} "
                             "(D21 = 0): a Riccati design family needs D21 of full row rank")
        if not (math.isfinite(backoff) and backoff >= 1.0):
            raise ValueError(f"backoff must be >= 1, got {backoff}")
        self.vehicle, self.ctype, self.weights = vehicle, ctype, weights
        self.key = family_key(ctype, weights)
        self.backoff, self.rtol = backoff, rtol
        self.levels: dict[float, float] = {}
        self.designs: dict[tuple[float, float], FamilyDesign] = {}

    def predict(self, gamma: float) -> tuple[float, float] | None:
        """Optimal level [-] at ``gamma`` predicted from the known levels and the relative
        spread of the first bracket; ``None`` before the first design.

        The level is interpolated in ``log gamma``, ``log level`` through the three
        nearest known designs (two: a line; one: slope -0.75, between the ``1/gamma``
        limit of small ``gamma`` and the constant of large ``gamma``); the spread is the
        distance between the quadratic and the linear prediction (at least ``2 rtol``, at
        most 5 %), a measure of the interpolation error.

        Parameters
        ----------
        gamma : float
            The weight gain [-].

        Returns
        -------
        tuple of float or None
            The predicted level [-] and the relative spread [-].
        """
        if not self.levels:
            return None
        x = np.log(np.array(sorted(self.levels)))
        y = np.log(np.array([self.levels[g] for g in sorted(self.levels)]))
        x0 = math.log(gamma)
        if x.size == 1:
            return float(np.exp(y[0] - 0.75 * (x0 - x[0]))), 0.05
        near = np.argsort(np.abs(x - x0))[:3]
        two = near[:2]
        linear = float(np.polyval(np.polyfit(x[two], y[two], 1), x0))
        if near.size < 3:
            return float(np.exp(linear)), 0.05
        quad = float(np.polyval(np.polyfit(x[near], y[near], 2), x0))
        spread = min(0.05, max(2.0 * self.rtol, abs(math.expm1(quad - linear))))
        return float(np.exp(quad)), spread

    def optimal_level(self, gamma: float) -> tuple[float, int]:
        """Smallest accepted level at the weight gain ``gamma``.

        Parameters
        ----------
        gamma : float
            The weight gain [-].

        Returns
        -------
        level : float
            The smallest accepted level [-] (kept for later calls).
        n_solves : int
            The fixed-level solves it took (0 when known).
        """
        if gamma in self.levels:
            return self.levels[gamma], 0
        gp = generalized_plant(self.vehicle, self.ctype, gamma, self.weights)
        pred = self.predict(gamma)
        if pred is None:
            opt = riccati_synthesis(gp.system, gp.nmeas, gp.ncon, rtol=self.rtol)
            level, n = float(opt.gamma_certified), int(opt.info["n_solves"])
        else:
            level, trials = bracketed_level(gp, pred[0], spread=pred[1], rtol=self.rtol)
            n = len(trials)
        self.levels[gamma] = level
        return level, n

    def design(self, gamma: float, backoff: float | None = None) -> FamilyDesign:
        """The central controller at ``backoff`` (default: the family's) times the
        optimal level at the weight gain ``gamma`` [-] (the level does not depend on the
        back-off, so designs at several back-offs share it).

        Parameters
        ----------
        gamma : float
            The weight gain [-].
        backoff : float, optional
            Factor >= 1 above the optimal level.

        Returns
        -------
        FamilyDesign
            The controller and its levels [-] (kept for later calls).

        Raises
        ------
        servorepro.hinf.HinfSynthesisError
            When a level search or the final checked solve fails.
        """
        gamma = float(gamma)
        backoff = self.backoff if backoff is None else float(backoff)
        if not (math.isfinite(backoff) and backoff >= 1.0):
            raise ValueError(f"backoff must be >= 1, got {backoff}")
        if (gamma, backoff) in self.designs:
            return self.designs[(gamma, backoff)]
        t0 = time.perf_counter()
        level, n = self.optimal_level(gamma)
        t1 = time.perf_counter()
        gp = generalized_plant(self.vehicle, self.ctype, gamma, self.weights)
        res = central_controller(gp.system, gp.nmeas, gp.ncon, backoff * level)
        d = FamilyDesign(res.controller, level, float(res.gamma), gamma, n,
                         {"level": t1 - t0, "design": time.perf_counter() - t1})
        self.designs[(gamma, backoff)] = d
        return d
