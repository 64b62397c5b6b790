"""Checked Riccati (Glover–Doyle) H∞ synthesis on slycot's fixed-level solver.

slycot's ``sb10ad`` with ``job=3`` (what ``control.hinfsyn`` calls) returns its own gamma
estimate, which is silently wrong on several plants (COMPleib EB1/EB2, the
Benner–Byers–Mehrmann–Xu example, the railway plant): the reported level lies below the
optimum and the returned controller achieves far more. :func:`riccati_synthesis` therefore
only uses the *fixed-level* solver (``job=4``, the central controller at a given gamma) and
accepts a level only after the closed loop is checked to be stable and its H∞ norm,
recomputed independently by :func:`~servorepro.hinf.hinf_norm`, does not exceed it. The
optimal level is bracketed geometrically and bisected on these checked answers; an accepted
controller's achieved norm is tried as the next level when it lies below the midpoint
(on plants where a channel the controller cannot affect sets the optimum, e.g. the railway
plant at s = 0, every admissible controller achieves the same norm). A rejection above a
norm that an accepted controller achieves contradicts that controller, so it is recorded
as a numerical failure and never reported as the lower end of the bracket.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import control as ct
import numpy as np
import slycot
from slycot.exceptions import SlycotError

from servorepro.hinf.norms import hinf_norm
from servorepro.hinf.plant import HinfResult, HinfSynthesisError, Partition, closed_loop, partition

__all__ = ["central_controller", "is_regular", "riccati_synthesis"]



def is_regular(p: Partition, tol: float | None = None) -> bool:
    """Whether ``D12`` has full column rank and ``D21`` full row rank (Riccati applies).

    Parameters
    ----------
    p : Partition
        Plant blocks from :func:`~servorepro.hinf.partition`.
    tol : float, optional
        Rank tolerance relative to the largest singular value; default ``sqrt(eps)``
        (the tolerance slycot uses).

    Returns
    -------
    bool
        True if the Riccati (Glover–Doyle) formulae apply.
    """
    tol = math.sqrt(np.finfo(float).eps) if tol is None else tol

    def full_rank(m: np.ndarray, k: int) -> bool:
        if m.size == 0 or min(m.shape) < k:
            return False
        s = np.linalg.svd(m, compute_uv=False)
        return bool(s[k - 1] > tol * max(1.0, s[0]))

    return full_rank(p.D12, p.D12.shape[1]) and full_rank(p.D21, p.D21.shape[0])


@dataclass
class _Trial:
    gamma: float
    accepted: bool
    status: str
    achieved: float = math.nan
    controller: ct.StateSpace | None = None
    closed_loop: ct.StateSpace | None = None
    t_solve: float = 0.0
    t_check: float = 0.0


def _solve_level(plant: ct.StateSpace, p: Partition, nmeas: int, ncon: int, gamma: float,
                 norm_rtol: float) -> _Trial:
    d = p.dims
    n, m, np_ = d["n"], d["nw"] + d["nu"], d["nz"] + d["ny"]
    t0 = time.perf_counter()
    try:
        out = slycot.sb10ad(n, m, np_, ncon, nmeas, gamma, np.asarray(plant.A, float),
                            np.asarray(plant.B, float), np.asarray(plant.C, float),
                            np.asarray(plant.D, float), job=4)
    except SlycotError as exc:
        return _Trial(gamma, False, f"sb10ad: {str(exc).strip().splitlines()[0]}",
                      t_solve=time.perf_counter() - t0)
    t1 = time.perf_counter()
    _, ak, bk, ck, dk = out[:5]
    k = ct.ss(ak, bk, ck, dk)
    cl = closed_loop(plant, k, nmeas, ncon)
    achieved = hinf_norm(cl, rtol=norm_rtol)
    t2 = time.perf_counter()
    if not math.isfinite(achieved):
        status = "sb10ad ok, closed loop unstable"
    elif achieved > gamma * (1.0 + 2.0 * norm_rtol):
        # 2 norm_rtol: the computed norm is a lower bound accurate to that relative width.
        status = f"sb10ad ok, achieved norm {achieved:.8g} exceeds the level"
    else:
        status = "accepted"
    return _Trial(gamma, status == "accepted", status, achieved, k, cl, t1 - t0, t2 - t1)


def _result(t: _Trial, history: list[_Trial], t_total: float, extra: dict) -> HinfResult:
    return HinfResult(
        controller=t.controller, gamma=t.achieved, gamma_certified=t.gamma,
        closed_loop=t.closed_loop, method="riccati", status=t.status, certified=True,
        timings={"synthesis": sum(h.t_solve for h in history),
                 "check": sum(h.t_check for h in history), "total": t_total},
        info={"history": [(h.gamma, h.accepted, h.status, h.achieved) for h in history],
              "n_solves": len(history), **extra})


def central_controller(plant: ct.StateSpace, nmeas: int, ncon: int, gamma: float, *,
                       norm_rtol: float = 1e-8) -> HinfResult:
    """Central H∞ controller at a fixed level, checked.

    Parameters
    ----------
    plant : control.StateSpace
        Regular generalised plant (see :func:`riccati_synthesis`).
    nmeas, ncon : int
        Number of measurements and controls.
    gamma : float
        The level, > 0.
    norm_rtol : float, optional
        Accuracy of the independent closed-loop norm.

    Returns
    -------
    HinfResult
        The checked central controller; ``gamma_certified`` is the level ``gamma``,
        ``gamma`` (the attribute) the recomputed closed-loop norm.

    Raises
    ------
    HinfSynthesisError
        If slycot rejects the level, or the controller does not stabilise the plant or
        exceeds the level.
    """
    return riccati_synthesis(plant, nmeas, ncon, gamma=gamma, norm_rtol=norm_rtol)


def riccati_synthesis(plant: ct.StateSpace, nmeas: int, ncon: int, *,
                      gamma: float | None = None, rtol: float = 1e-4, gamma_max: float = 1e6,
                      gamma_start: float | None = None, norm_rtol: float = 1e-8,
                      maxiter: int = 200) -> HinfResult:
    """H∞ synthesis by checked bisection on slycot's fixed-level Riccati solver.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous-time generalised plant, inputs ``[w; u]``, outputs ``[z; y]``; must be
        regular (``D12`` full column rank, ``D21`` full row rank) and satisfy slycot's
        ``sb10ad`` assumptions (stabilisable/detectable, no imaginary-axis zeros of the
        ``P12``/``P21`` blocks).
    nmeas, ncon : int
        Number of measurements ``y`` and controls ``u`` (the last outputs/inputs).
    gamma : float, optional
        If given, return the checked central controller at this level (no bisection).
    rtol : float, optional
        Relative width ``hi/lo - 1`` at which the bisection stops.
    gamma_max : float, optional
        Largest level tried when bracketing.
    gamma_start : float, optional
        First level tried when bracketing (default: ``max(1, ||D11||)``).
    norm_rtol : float, optional
        Accuracy of the independent closed-loop norm.
    maxiter : int, optional
        Limit on the number of fixed-level solves.

    Returns
    -------
    HinfResult
        Certified (``certified`` is True): a level is accepted only when its central
        controller stabilises the plant and the recomputed closed-loop norm ``gamma`` does
        not exceed it by more than ``2 norm_rtol`` relative (the accuracy of the norm).
        ``controller`` is the central controller at ``gamma_certified`` (the smallest
        accepted level), ``gamma`` its recomputed closed-loop norm;
        ``info["gamma_lower"]`` is the largest rejected level *below the smallest achieved
        norm* (never above what is achieved; still not a rigorous bound: the fixed-level
        solver can also fail numerically just above the optimum, by up to 8e-4 relative
        on COMPleib HE6/HE7 in rotated coordinates). Rejections at levels that an accepted
        controller already beats are numerical failures of ``sb10ad``, listed in
        ``info["inconsistent_rejections"]``; where they occur the bisection may close
        between failures far above the optimum (the railway type-4 plant with
        ``eps = 1e-5``: level 3.6e5, achieved 1.0e4), and then ``[gamma_lower,
        gamma_certified]`` is wider than ``rtol`` (``info["bracket_closed"]`` is False);
        ``gamma_certified`` is still certified by its controller. ``info["history"]``
        lists ``(level, accepted, status, achieved)`` per solve.

    Raises
    ------
    ValueError
        For bad arguments.
    HinfSynthesisError
        If the plant is not regular, the fixed level is rejected, or no level up to
        ``gamma_max`` is accepted.

    Examples
    --------
    >>> import control as ct
    >>> P = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]], [[0, 0], [0, 1], [1, 0]])
    >>> res = riccati_synthesis(P, 1, 1)
    >>> bool(res.gamma <= res.gamma_certified)
    True
    """
    t_start = time.perf_counter()
    p = partition(plant, nmeas, ncon)
    for name, val in (("rtol", rtol), ("gamma_max", gamma_max), ("norm_rtol", norm_rtol)):
        if not (math.isfinite(val) and val > 0):
            raise ValueError(f"{name} must be finite and > 0, got {val}")
    if gamma is not None and not (math.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be None or finite and > 0, got {gamma}")
    if not is_regular(p):
        raise HinfSynthesisError(
            f"riccati_synthesis: plant ({p.describe()}) is singular (D12 not full column rank "
            "or D21 not full row rank); the Riccati method does not apply, use lmi_synthesis")
    history: list[_Trial] = []

    def solve(g: float) -> _Trial:
        if len(history) >= maxiter:
            raise HinfSynthesisError(
                f"riccati_synthesis: {maxiter} fixed-level solves exhausted (plant "
                f"{p.describe()}, last level {g:.8g})")
        trial = _solve_level(plant, p, nmeas, ncon, g, norm_rtol)
        history.append(trial)
        return trial

    if gamma is not None:
        t = solve(gamma)
        if not t.accepted:
            raise HinfSynthesisError(
                f"riccati_synthesis: level gamma={gamma:.8g} rejected for plant "
                f"({p.describe()}): {t.status}")
        return _result(t, history, time.perf_counter() - t_start, {"mode": "fixed"})

    # Bracket: grow by 10 until accepted, then shrink by 10 until rejected.
    g = gamma_start if gamma_start is not None else max(1.0, float(np.linalg.norm(p.D11, 2)))
    best = solve(g)
    lo = 0.0
    while not best.accepted:
        lo = g
        g *= 10.0
        if g > gamma_max:
            raise HinfSynthesisError(
                f"riccati_synthesis: no level up to gamma_max={gamma_max:.3g} accepted for "
                f"plant ({p.describe()}); last status: {best.status}")
        best = solve(g)
    if lo == 0.0:
        floor = max(float(np.linalg.norm(p.D11, 2)) * 1e-3, 1e-12 * g)
        while True:
            # The achieved norm is a valid upper level: jump to it before shrinking further.
            g = min(g / 10.0, best.achieved)
            if g < floor:
                lo = g
                break
            t = solve(g)
            if not t.accepted:
                lo = g
                break
            best = t
    hi = best.gamma
    while hi / lo - 1.0 > rtol:
        mid = math.sqrt(lo * hi) if lo > 0 else hi / 2
        if lo < best.achieved < mid:
            # The accepted controller achieves less than the next midpoint: try that level
            # first (decisive when a channel the controller cannot affect sets the optimum).
            mid = best.achieved * (1.0 + 2.0 * norm_rtol)
        t = solve(mid)
        if t.accepted:
            best, hi = t, mid
        else:
            lo = mid
    # A rejection above a norm that some accepted controller achieves is a numerical failure
    # of sb10ad (every level above the optimum is feasible), not a bound: the lower end
    # reported is the largest rejection below the smallest achieved norm.
    achieved = min(h.achieved for h in history if h.accepted) * (1.0 + 2.0 * norm_rtol)
    rejected = [h.gamma for h in history if not h.accepted]
    below = [r for r in rejected if r < achieved]
    lower = max(below) if below else min(lo, achieved)
    inconsistent = sorted(r for r in rejected if r >= achieved)
    return _result(best, history, time.perf_counter() - t_start,
                   {"mode": "bisection", "gamma_lower": lower, "rtol": rtol,
                    "bracket_closed": hi / lower - 1.0 <= rtol,
                    "inconsistent_rejections": inconsistent})
