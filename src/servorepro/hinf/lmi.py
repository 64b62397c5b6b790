"""H∞ synthesis by our own cvxpy LMI formulation (change of variables, SGC 1997).

Bounded-real-lemma LMI of the closed loop, linearised by the change of variables of
Scherer, Gahinet & Chilali (1997, IEEE TAC 42(7)); the plant is first rescaled
(:func:`~servorepro.hinf.scaling.scale_plant`: without it Clarabel ends 1.5–54 % above
the optimum or fails on the railway plant) and ``D22`` is removed by loop shifting.

Two stages: (1) minimise ``gamma`` (the LMI optimum ``gamma_opt``), by default in the
projection LMI of Gahinet & Apkarian (1994), which has fewer variables and stays within
1e-3 of the COMPleib optima where the change-of-variables minimiser stalls higher. The
interior-point solve depends on the state coordinates: it is repeated in the coordinates
that make the first solution's ``R`` and ``S`` equal and diagonal (``refinements``), and
the better solve is kept (a clean status first, then the lower level). Without this REA3
ends inaccurate and 59 % low, JE3 and NN15 stall 6.7e-3 and 5.7e-3 high; with it all 47
COMPleib and literature cases of ``../shared/benchmarks`` are within their tolerance. If
the solve fails altogether, it is retried with the time scale split symmetrically
between ``B`` and ``C`` (WEC1). (2) at
the design level ``backoff * gamma_opt`` (or a given ``gamma``), maximise ``beta`` in
``[[X, beta I], [beta I, Y]] >= 0``, which keeps ``I - X Y`` away from singular so the
controller reconstruction is well conditioned (at the optimum it is not: controllers with
poles up to 1e5 rad/s). If Clarabel fails there, a plain feasibility solve is tried, then
larger back-offs (``escalations``). Strict inequalities use an absolute ``margin``. The
controller is rebuilt, mapped back to the original plant and its closed-loop norm is
recomputed by :func:`~servorepro.hinf.hinf_norm`.

Unlike the Riccati method this also solves singular problems (``D12`` or ``D21`` rank
deficient), whose optimum is an infimum; there a back-off is essential.
"""

from __future__ import annotations

import math
import time
import warnings

import control as ct
import cvxpy as cp
import numpy as np
from scipy import linalg

from servorepro.hinf.norms import hinf_norm
from servorepro.hinf.plant import (
    HinfResult,
    HinfSynthesisError,
    Partition,
    closed_loop,
    partition,
    undo_loop_shift,
)
from servorepro.hinf.scaling import balance_solution, scale_plant

__all__ = ["lmi_synthesis"]

_OK = ("optimal", "optimal_inaccurate")
# Cap on the conditioning variable beta (eigenvalues of X Y >= beta^2): beyond ~10 the
# reconstruction gains nothing and X, Y would only grow.
_BETA_MAX = 10.0


def _lmi(p: Partition, x, y, ah, bh, ch, dh, gamma) -> cp.Expression:
    """The SGC97 bounded-real LMI (``D22 = 0``), symmetric by construction."""
    nw, nz = p.B1.shape[1], p.C1.shape[0]
    a_dc = p.A + p.B2 @ dh @ p.C2
    m11 = p.A @ x + x @ p.A.T + p.B2 @ ch + ch.T @ p.B2.T
    m21 = ah + a_dc.T
    m22 = p.A.T @ y + y @ p.A + bh @ p.C2 + p.C2.T @ bh.T
    m31 = (p.B1 + p.B2 @ dh @ p.D21).T
    m32 = (y @ p.B1 + bh @ p.D21).T
    m41 = p.C1 @ x + p.D12 @ ch
    m42 = p.C1 + p.D12 @ dh @ p.C2
    m43 = p.D11 + p.D12 @ dh @ p.D21
    gi_w, gi_z = gamma * np.eye(nw), gamma * np.eye(nz)
    m = cp.bmat([[m11, m21.T, m31.T, m41.T],
                 [m21, m22, m32.T, m42.T],
                 [m31, m32, -gi_w, m43.T],
                 [m41, m42, m43, -gi_z]])
    return (m + m.T) / 2


def _projection_problem(p: Partition, margin: float):
    """Gahinet–Apkarian (1994) projection LMI in ``(R, S, gamma)`` for the optimal level.

    ``N_R``, ``N_S`` are orthonormal bases of the kernels of ``[B2^T D12^T]`` and
    ``[C2 D21]``; ``R``, ``S`` play the roles of ``X``, ``Y`` of the change of variables.
    """
    n, nw, nz = p.A.shape[0], p.B1.shape[1], p.C1.shape[0]
    nr = linalg.null_space(np.hstack([p.B2.T, p.D12.T]))
    ns = linalg.null_space(np.hstack([p.C2, p.D21]))
    r = cp.Variable((n, n), symmetric=True)
    s = cp.Variable((n, n), symmetric=True)
    g = cp.Variable(nonneg=True)
    cons = []
    if nr.shape[1]:
        # Outer factor diag(N_R, I_w) applied to [[A R + R A^T, B1, R C1^T], [., -g I, D11^T],
        # [., ., -g I]] with the kernel taken over the (x, z) block rows.
        big = cp.bmat([[p.A @ r + r @ p.A.T, r @ p.C1.T, p.B1],
                       [p.C1 @ r, -g * np.eye(nz), p.D11],
                       [p.B1.T, p.D11.T, -g * np.eye(nw)]])
        t = linalg.block_diag(nr, np.eye(nw))
        m = t.T @ big @ t
        cons.append((m + m.T) / 2 << -margin * np.eye(m.shape[0]))
    if ns.shape[1]:
        big = cp.bmat([[p.A.T @ s + s @ p.A, s @ p.B1, p.C1.T],
                       [p.B1.T @ s, -g * np.eye(nw), p.D11.T],
                       [p.C1, p.D11, -g * np.eye(nz)]])
        t = linalg.block_diag(ns, np.eye(nz))
        m = t.T @ big @ t
        cons.append((m + m.T) / 2 << -margin * np.eye(m.shape[0]))
    cpl = cp.bmat([[r, np.eye(n)], [np.eye(n), s]])
    cons.append((cpl + cpl.T) / 2 >> 0)
    return cp.Problem(cp.Minimize(g), cons), g, r, s


def _rank(status: str) -> int:
    """0 for a clean solve, 1 for an inaccurate one, 2 for a failure."""
    return 0 if status == "optimal" else 1 if status == "optimal_inaccurate" else 2


def _projection_level(plant: ct.StateSpace, nmeas: int, ncon: int, margin: float,
                      solver: str, options: dict, refinements: int, statuses: dict,
                      timings: dict, tag: str = "") -> tuple[float, ct.StateSpace, list[dict]]:
    """Optimal level by the projection LMI, refined by re-solving in balanced coordinates.

    After each solve the plant is transformed so that the solution's ``R`` and ``S`` become
    equal and diagonal (:func:`~servorepro.hinf.scaling.balance_solution`) and the LMI is
    solved again. Of all solves the best is kept: a clean (``optimal``) status beats an
    inaccurate one (an inaccurate minimiser may sit far *below* the optimum: REA3, 59 %),
    and among equal statuses the lower level (a stalled solve ends above the optimum:
    JE3 +6.7e-3, NN15 +5.7e-3 before refinement, 2e-5 and 1e-6 after).

    Returns the level, the plant in the coordinates of the kept solve (same transfer
    function) and one record per solve; ``gamma_opt`` is ``nan`` if every solve failed.
    """
    cur, best, best_plant, attempts = plant, None, plant, []
    for i in range(refinements + 1):
        prob, g, r, s = _projection_problem(partition(cur, nmeas, ncon), margin)
        key = ("minimise" if i == 0 else f"minimise[refined {i}]") + tag
        statuses[key], timings[key] = _solve(prob, solver, options)
        ok = statuses[key] in _OK and g.value is not None
        rec = {"stage": key, "status": statuses[key],
               "gamma": float(g.value) if ok else math.nan}
        attempts.append(rec)
        if not ok:
            break
        if best is None or (_rank(rec["status"]), rec["gamma"]) < (_rank(best["status"]),
                                                                   best["gamma"]):
            best, best_plant = rec, cur
        if i == refinements:
            break
        try:
            cur, _, binfo = balance_solution(cur, r.value, s.value)
        except ValueError:  # R or S numerically singular: no refinement possible
            break
        rec["cond_T_next"] = binfo["cond_T"]
    return (best["gamma"] if best else math.nan), best_plant, attempts


def _variables(p: Partition, feedthrough: bool):
    d = p.dims
    n, nu, ny = d["n"], d["nu"], d["ny"]
    x = cp.Variable((n, n), symmetric=True)
    y = cp.Variable((n, n), symmetric=True)
    ah = cp.Variable((n, n))
    bh = cp.Variable((n, ny))
    ch = cp.Variable((nu, n))
    dh = cp.Variable((nu, ny)) if feedthrough else np.zeros((nu, ny))
    return x, y, ah, bh, ch, dh


def _solve(prob: cp.Problem, solver: str, options: dict) -> tuple[str, float]:
    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings():
            # An inaccurate solve is not hidden: its status is recorded and acted on
            # (ranked below clean solves, flagged in the result's status).
            warnings.filterwarnings("ignore", message="Solution may be inaccurate")
            prob.solve(solver=solver, **options)
        status = str(prob.status)
    except cp.error.SolverError as exc:
        status = f"solver error ({str(exc).split('.')[0]})"
    return status, time.perf_counter() - t0


def _reconstruct(p: Partition, xv, yv, ahv, bhv, chv, dhv) -> tuple[ct.StateSpace, float]:
    """Controller from the LMI variables (SGC97 inverse change of variables, ``D22 = 0``)."""
    n = p.A.shape[0]
    # N M^T = I - Y X; split it by its SVD so both factors are equally conditioned.
    u, s, vt = np.linalg.svd(np.eye(n) - yv @ xv)
    cond = float(s[0] / s[-1]) if s[-1] > 0 else math.inf
    nmat = u * np.sqrt(s)
    mt = np.sqrt(s)[:, None] * vt
    dk = dhv
    ck = np.linalg.solve(mt.T, (chv - dk @ p.C2 @ xv).T).T
    bk = np.linalg.solve(nmat, bhv - yv @ p.B2 @ dk)
    rest = (ahv - nmat @ bk @ p.C2 @ xv - yv @ p.B2 @ ck @ mt
            - yv @ (p.A + p.B2 @ dk @ p.C2) @ xv)
    ak = np.linalg.solve(mt.T, np.linalg.solve(nmat, rest).T).T
    return ct.ss(ak, bk, ck, dk), cond


def lmi_synthesis(plant: ct.StateSpace, nmeas: int, ncon: int, *,
                  gamma: float | None = None, backoff: float = 1.01, solver: str = "CLARABEL",
                  scaling: bool = True, margin: float = 1e-8, feedthrough: bool = False,
                  solver_options: dict | None = None, norm_rtol: float = 1e-8,
                  level_method: str = "projection", escalations: int = 2,
                  refinements: int = 1) -> HinfResult:
    """H∞ synthesis by the scaled change-of-variables LMI, solved with cvxpy.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous-time generalised plant, inputs ``[w; u]``, outputs ``[z; y]``; regular
        or singular, stabilisable from ``u`` and detectable from ``y``.
    nmeas, ncon : int
        Number of measurements and controls (the last outputs/inputs).
    gamma : float, optional
        Design level; default ``backoff`` times the LMI optimum.
    backoff : float, optional
        Factor >= 1 above the optimum at which the controller is built (ignored when
        ``gamma`` is given). ``1`` builds it from the optimal solution itself.
    solver : str, optional
        An installed cvxpy SDP solver (``"CLARABEL"``, ``"SCS"``, ...).
    scaling : bool, optional
        Rescale the plant first (I/O normalisation, time scaling, balancing).
    margin : float, optional
        Absolute margin of the strict inequalities (on the scaled problem).
    feedthrough : bool, optional
        Allow a controller feedthrough ``Dk`` (default: strictly proper, ``Dk = 0``).
    solver_options : dict, optional
        Passed to ``cvxpy.Problem.solve``.
    norm_rtol : float, optional
        Accuracy of the recomputed closed-loop norm.
    level_method : {"projection", "cov", "cov_min"}, optional
        How the optimal level is found: the projection LMI in ``(R, S, gamma)``
        (Gahinet–Apkarian 1994; fewer variables, closer to the optimum on ill-conditioned
        plants), or minimising ``gamma`` in the change-of-variables LMI itself. With
        ``"cov_min"`` the controller is rebuilt from that minimiser (no second solve, so
        ``backoff`` is not applied and the reconstruction is ill-conditioned); ``backoff=1``
        implies it.

    refinements : int, optional
        With the projection method: after the first solve, re-solve this many times in
        the coordinates that balance the solution's ``R`` and ``S`` and keep the best solve
        (clean status first, then the lower level; records in ``info["level_attempts"]``).
        The controller is designed in the kept solve's coordinates. ``0`` disables it.
    escalations : int, optional
        When the fixed-level solve fails or the rebuilt controller is unstable, retry up to
        this many times at back-offs ``1 + 10**j (backoff - 1)`` (only when ``gamma`` is not
        given; the levels tried are in ``info["levels_tried"]``).

    Returns
    -------
    HinfResult
        ``gamma_certified`` is the design level, ``gamma`` the recomputed achieved norm;
        ``info`` holds ``gamma_opt`` (the LMI optimum, ``nan`` for a given ``gamma``),
        ``level_attempts`` (stage, status and level of every projection solve),
        ``levels_tried``, ``beta``, ``cond_I_minus_XY``, ``scaling`` and the solver
        statuses.

    Raises
    ------
    ValueError
        For bad arguments (e.g. a solver that is not installed).
    HinfSynthesisError
        If a solve fails (the message names the plant dimensions, the level and the solver
        status) or the reconstructed controller does not stabilise the plant.

    Examples
    --------
    >>> import control as ct
    >>> P = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]], [[0, 0], [0, 1], [1, 0]])
    >>> res = lmi_synthesis(P, 1, 1)
    >>> bool(res.gamma <= res.gamma_certified * 1.001)
    True
    """
    t_start = time.perf_counter()
    p0 = partition(plant, nmeas, ncon)
    installed = cp.installed_solvers()
    if solver not in installed:
        raise ValueError(f"solver must be one of the installed cvxpy solvers "
                         f"{', '.join(installed)}; got {solver!r}")
    methods = ("projection", "cov", "cov_min")
    if level_method not in methods:
        raise ValueError(f"level_method must be one of {', '.join(methods)}; "
                         f"got {level_method!r}")
    if not (math.isfinite(backoff) and backoff >= 1.0):
        raise ValueError(f"backoff must be finite and >= 1, got {backoff}")
    if not (isinstance(refinements, int) and refinements >= 0):
        raise ValueError(f"refinements must be an integer >= 0, got {refinements!r}")
    if not (math.isfinite(margin) and margin >= 0.0):
        raise ValueError(f"margin must be finite and >= 0, got {margin}")
    if gamma is not None and not (math.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be None or finite and > 0, got {gamma}")
    options = dict(solver_options or {})
    dims = p0.describe()

    # Loop shifting: design for D22 = 0, then K = K0 (I + D22 K0)^{-1}.
    d = np.asarray(plant.D, float).copy()
    d[p0.dims["nz"]:, p0.dims["nw"]:] = 0.0
    plant0 = ct.ss(plant.A, plant.B, plant.C, d)
    statuses: dict[str, str] = {}
    timings: dict[str, float] = {}

    def fail(stage: str, level: float | None, status: str) -> HinfSynthesisError:
        lvl = "minimised" if level is None else f"{level:.8g}"
        return HinfSynthesisError(f"lmi_synthesis ({stage}): plant ({dims}), gamma={lvl}, "
                                  f"solver {solver} status: {status}")

    # The scaled plant; if the projection solve fails on it altogether, the same scaling
    # with the time scale split symmetrically between B and C is tried (WEC1).
    projection = gamma is None and level_method == "projection" and backoff > 1.0
    variants = ({}, {"symmetric_time": True}) if scaling and projection else ({},)
    gamma_opt, level_attempts = math.nan, []
    for j, variant in enumerate(variants):
        if scaling:
            scaled, unscale, scale_info = scale_plant(plant0, nmeas, ncon, **variant)
        else:
            scaled, unscale, scale_info = plant0, (lambda k: k), {}
        if not projection:
            break
        tag = "" if j == 0 else "[symmetric time]"
        gamma_opt, scaled, attempts = _projection_level(
            scaled, nmeas, ncon, margin, solver, options, refinements, statuses, timings, tag)
        level_attempts += attempts
        if math.isfinite(gamma_opt):
            break
    p = partition(scaled, nmeas, ncon)
    n = p.A.shape[0]
    x, y, ah, bh, ch, dh = _variables(p, feedthrough)
    coupling = cp.bmat([[x, np.eye(n)], [np.eye(n), y]])
    if projection:
        if not math.isfinite(gamma_opt):
            raise fail("minimise, projection", None, _join(statuses))
        level = backoff * gamma_opt
    elif gamma is None:
        g = cp.Variable(nonneg=True)
        cons = [_lmi(p, x, y, ah, bh, ch, dh, g) << -margin * np.eye(_size(p)),
                (coupling + coupling.T) / 2 >> margin * np.eye(2 * n)]
        prob = cp.Problem(cp.Minimize(g), cons)
        statuses["minimise"], timings["minimise"] = _solve(prob, solver, options)
        if statuses["minimise"] not in _OK or g.value is None:
            raise fail("minimise", None, statuses["minimise"])
        gamma_opt = float(g.value)
        level = backoff * gamma_opt
    else:
        level = float(gamma)

    def finish(sol, level: float) -> tuple[ct.StateSpace, ct.StateSpace, float, float]:
        k_scaled, cond = _reconstruct(p, *sol)
        k0 = unscale(k_scaled)
        k = undo_loop_shift(k0, p0.D22) if np.any(p0.D22) else k0
        loop = closed_loop(plant, k, nmeas, ncon)
        return k, loop, hinf_norm(loop, rtol=norm_rtol), cond

    t_check = 0.0
    if gamma is None and (backoff == 1.0 or level_method == "cov_min"):
        level = gamma_opt  # the controller comes from the minimiser itself
        beta, tried = 1.0, [level]
        t0 = time.perf_counter()
        k, loop, achieved, cond = finish(_values(x, y, ah, bh, ch, dh), level)
        t_check += time.perf_counter() - t0
        if not math.isfinite(achieved):
            raise fail("check", level, f"{_join(statuses)}; the controller rebuilt from the "
                       f"minimiser does not stabilise the plant (cond(I - XY) = {cond:.3g})")
    else:
        # The design level; when the fixed-level solve fails or the rebuilt controller does
        # not stabilise, retry at a larger back-off (1 + 10 (backoff - 1), ...), reported in
        # info["levels_tried"] -- only when the level was not given.
        tried = []
        levels = [level]
        if gamma is None:
            levels += [gamma_opt * (1.0 + (backoff - 1.0) * 10.0**j)
                       for j in range(1, escalations + 1)]
        for i, lev in enumerate(levels):
            tried.append(lev)
            tag = "" if i == 0 else f"[{lev / gamma_opt:.4g}x]"
            sol, beta = _fixed_level(p, (x, y, ah, bh, ch, dh), coupling, lev, margin,
                                     solver, options, statuses, timings, tag)
            if sol is None:
                if i == len(levels) - 1:
                    raise fail("fixed level", lev, _join(statuses))
                continue
            t0 = time.perf_counter()
            k, loop, achieved, cond = finish(sol, lev)
            t_check += time.perf_counter() - t0
            if math.isfinite(achieved):
                level = lev
                break
            statuses[f"check{tag}"] = f"unstable (cond(I - XY) = {cond:.3g})"
            if i == len(levels) - 1:
                raise fail("check", lev, f"{_join(statuses)}; reconstructed controller does "
                           "not stabilise the plant")
    timings.update(check=t_check, total=time.perf_counter() - t_start)
    timings["synthesis"] = timings["total"] - t_check
    status = _join(statuses)
    exceeded = achieved > level * (1.0 + 1e-6)
    if exceeded:
        # The solver's certificate was wrong (inaccurate solve); the recomputed norm rules.
        status += f"; achieved norm {achieved:.8g} exceeds the level {level:.8g}"
    return HinfResult(
        controller=k, gamma=achieved, gamma_certified=level, closed_loop=loop, method="lmi",
        status=status, timings=timings,
        info={"gamma_opt": gamma_opt, "level_method": level_method,
              "level_attempts": level_attempts,
              "backoff": backoff if gamma is None else math.nan, "levels_tried": tried,
              "beta": beta, "cond_I_minus_XY": cond,
              "level_exceeded": exceeded, "scaling": scale_info,
              "solver": solver, "margin": margin, "feedthrough": feedthrough})


def _join(statuses: dict[str, str]) -> str:
    return "; ".join(f"{k}: {v}" for k, v in statuses.items())


def _values(x, y, ah, bh, ch, dh) -> tuple:
    return (x.value, y.value, ah.value, bh.value, ch.value,
            dh.value if isinstance(dh, cp.Variable) else dh)


def _fixed_level(p: Partition, variables: tuple, coupling, level: float, margin: float,
                 solver: str, options: dict, statuses: dict, timings: dict,
                 tag: str) -> tuple[tuple | None, float]:
    """Solve the change-of-variables LMI at a fixed level, maximising the conditioning."""
    x, y, ah, bh, ch, dh = variables
    n = p.A.shape[0]
    b = cp.Variable()
    cpl = cp.bmat([[x, b * np.eye(n)], [b * np.eye(n), y]])
    lmi_level = _lmi(p, x, y, ah, bh, ch, dh, level) << -margin * np.eye(_size(p))
    prob = cp.Problem(cp.Maximize(b), [lmi_level, (cpl + cpl.T) / 2 >> 0, b >= 1.0,
                                       b <= _BETA_MAX])
    key = f"condition{tag}"
    statuses[key], timings[key] = _solve(prob, solver, options)
    if statuses[key] in _OK and b.value is not None:
        return _values(*variables), float(b.value)
    # Clarabel sometimes stalls on the conditioning objective; a plain feasibility problem
    # at the same level still gives a valid (less well-conditioned) design.
    prob = cp.Problem(cp.Minimize(0), [
        lmi_level, (coupling + coupling.T) / 2 >> margin * np.eye(2 * n)])
    key = f"feasibility{tag}"
    statuses[key], timings[key] = _solve(prob, solver, options)
    if statuses[key] in _OK and x.value is not None:
        return _values(*variables), 1.0
    return None, math.nan


def _size(p: Partition) -> int:
    d = p.dims
    return 2 * d["n"] + d["nw"] + d["nz"]
