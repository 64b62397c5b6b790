"""H∞ synthesis by our own LMI formulation (change of variables, SGC 1997), solved by Clarabel.

Bounded-real-lemma LMI of the closed loop, linearised by the change of variables of
Scherer, Gahinet & Chilali (1997, IEEE TAC 42(7)); the plant is first rescaled
(:func:`~servorepro.hinf.scaling.scale_plant`: without it Clarabel ends 1.5–54 % above
the optimum or fails on the railway plant) and ``D22`` is removed by loop shifting. The
LMIs reach Clarabel as cvxpy expressions (:mod:`servorepro.hinf.lmi_cvxpy`, default) or,
with ``backend="direct"``, as conic data built in numpy (:mod:`servorepro.hinf.sdp`),
which skips cvxpy's canonicalisation (as costly as the solve) but follows another numerical
path.

Two stages: (1) minimise ``gamma`` (the LMI optimum ``gamma_opt``), by default in the
projection LMI of Gahinet & Apkarian (1994), which has fewer variables and stays within
1e-3 of the COMPleib optima where the change-of-variables minimiser stalls higher. The
interior-point solve depends on the state coordinates: it is repeated in the coordinates
that make the previous solution's ``R`` and ``S`` equal and diagonal (``refinements``;
JE3 and NN15 stall 6.7e-3 and 5.7e-3 high without it). (2) at the design level
``backoff * gamma_opt`` (or a given ``gamma``), the controller stage. By default
(``controller="well_posed"``) it has a unique solution, continuous in the data: ``beta``
in ``[[X, beta I], [beta I, Y]] >= 0`` (which keeps ``I - X Y`` away from singular, so the
controller reconstruction is well conditioned) is fixed at the square root of the highest
point of a fixed ladder at which that inequality is feasible (found from the maximiser of
``beta`` when it converges, else by feasibility tests), then the strongly convex
``tr X + tr Y + rho |(X, Y, Ah, Bh, Ch, Dh)|_F^2`` is minimised in the scaled plant's
coordinates, with ``rho`` relative to the size of ``X`` and ``Y`` where they are large, or
else the least ``|(X, Y, Ah, Bh, Ch, Dh)|_F`` in the coordinates that balance the
least-norm ``(R, S)`` at that level (all unique). ``controller="conditioned"`` maximises
``beta`` itself; that maximiser is not unique, so which controller it returns is decided
by rounding (``benchmarks/hinf_lmi_sensitivity.py``); it is also the fallback where no
well-posed design certifies (flagged in ``info["controller"]``). Larger back-offs
(``escalations``) come last.
Strict inequalities use an absolute ``margin``. The controller is rebuilt, mapped back to
the original plant and its closed-loop norm is recomputed by
:func:`~servorepro.hinf.hinf_norm`.

No solver status is taken at its word (on an AMD EPYC machine Clarabel ends
REA3's first solve ``optimal_inaccurate`` at 30.30, 59 % below what any controller
achieves, and the refinement fails, while on another machine both are fine). Every
minimiser is checked by :func:`~servorepro.hinf.certificate.verified_level` (the level its
``R``, ``S`` certify in plain numpy) and every controller by its recomputed norm; a result
is returned only when both are consistent with the levels claimed (``certified``). When a
check fails, the synthesis is repeated along other numerical paths (other scalings, an
orthogonal state rotation, a larger margin, solver regularisation; on regular plants the
checked Riccati bisection for the level) and otherwise raises
:class:`~servorepro.hinf.HinfSynthesisError`.

Unlike the Riccati method this also solves singular problems (``D12`` or ``D21`` rank
deficient), whose optimum is an infimum; there a back-off is essential.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import control as ct
import cvxpy as cp
import numpy as np
from scipy import linalg

from servorepro.hinf import lmi_cvxpy
from servorepro.hinf.certificate import projection_data, verified_level
from servorepro.hinf.norms import hinf_norm
from servorepro.hinf.plant import (
    HinfResult,
    HinfSynthesisError,
    Partition,
    closed_loop,
    partition,
    undo_loop_shift,
    without_d22,
)
from servorepro.hinf.riccati import is_regular, riccati_synthesis
from servorepro.hinf.scaling import (
    balance_solution,
    rotate_states,
    scale_plant,
    schur_coordinates,
)
from servorepro.hinf.sdp import SDP, bmat, tr

__all__ = ["lmi_synthesis"]

_OK = ("optimal", "optimal_inaccurate")
# Cap on the conditioning variable beta (eigenvalues of X Y >= beta^2): beyond ~10 the
# reconstruction gains nothing and X, Y would only grow.
_BETA_MAX = 10.0
_CONTROLLERS = ("conditioned", "well_posed")
# Weight of the squared Frobenius norms in the well-posed design (the plant is scaled, so
# the unknowns are of order one): large enough to make the minimiser unique and
# well-conditioned, small next to the trace terms.
_REGULARISATION = 0.1
# Iteration budget of the well-posed design's solves (Clarabel's default is 200): the ones
# that end optimal take 10-70 iterations on the railway and COMPleib plants; one that has
# not converged by 100 goes on to its fallback instead of spending another 100.
_WELL_POSED_MAX_ITER = 100


def _lmi(prog: SDP, p: Partition, v: dict, gamma) -> np.ndarray:
    """The SGC97 bounded-real LMI (``D22 = 0``) on the probes ``v`` of ``prog``.

    ``gamma`` is the probe of a scalar unknown or a fixed level (float).
    """
    nw, nz = p.B1.shape[1], p.C1.shape[0]
    one = prog.one
    x, y, ah, bh, ch, dh = (v[k] for k in ("X", "Y", "Ah", "Bh", "Ch", "Dh"))
    g = gamma[:, None, None] if isinstance(gamma, np.ndarray) else gamma * one
    a_dc = one * p.A + p.B2 @ dh @ p.C2
    m11 = p.A @ x + x @ p.A.T + p.B2 @ ch + tr(ch) @ p.B2.T
    m21 = ah + tr(a_dc)
    m22 = p.A.T @ y + y @ p.A + bh @ p.C2 + p.C2.T @ tr(bh)
    m31 = tr(one * p.B1 + p.B2 @ dh @ p.D21)
    m32 = tr(y @ p.B1 + bh @ p.D21)
    m41 = p.C1 @ x + p.D12 @ ch
    m42 = one * p.C1 + p.D12 @ dh @ p.C2
    m43 = one * p.D11 + p.D12 @ dh @ p.D21
    return bmat([[m11, tr(m21), tr(m31), tr(m41)],
                 [m21, m22, tr(m32), tr(m42)],
                 [m31, m32, -g * np.eye(nw), tr(m43)],
                 [m41, m42, m43, -g * np.eye(nz)]])


def _projection_problem(p: Partition, margin: float) -> SDP:
    """Gahinet–Apkarian (1994) projection LMI in ``(R, S, g)`` for the optimal level.

    ``N_R``, ``N_S`` are orthonormal bases of the kernels of ``[B2^T D12^T]`` and
    ``[C2 D21]``; ``R``, ``S`` play the roles of ``X``, ``Y`` of the change of variables.
    """
    n, nw, nz = p.A.shape[0], p.B1.shape[1], p.C1.shape[0]
    nr = linalg.null_space(np.hstack([p.B2.T, p.D12.T]))
    ns = linalg.null_space(np.hstack([p.C2, p.D21]))
    prog = SDP()
    prog.symmetric("R", n)
    prog.symmetric("S", n)
    prog.scalar("g")
    v = prog.probes()
    r, s, one = v["R"], v["S"], prog.one
    g = v["g"][:, None, None]
    if nr.shape[1]:
        # Outer factor diag(N_R, I_w) applied to [[A R + R A^T, B1, R C1^T], [., -g I, D11^T],
        # [., ., -g I]] with the kernel taken over the (x, z) block rows.
        big = bmat([[p.A @ r + r @ p.A.T, r @ p.C1.T, one * p.B1],
                    [p.C1 @ r, -g * np.eye(nz), one * p.D11],
                    [one * p.B1.T, one * p.D11.T, -g * np.eye(nw)]])
        t = linalg.block_diag(nr, np.eye(nw))
        prog.lmi(t.T @ big @ t, "<<", -margin)
    if ns.shape[1]:
        big = bmat([[p.A.T @ s + s @ p.A, s @ p.B1, one * p.C1.T],
                    [p.B1.T @ s, -g * np.eye(nw), one * p.D11.T],
                    [one * p.C1, one * p.D11, -g * np.eye(nz)]])
        t = linalg.block_diag(ns, np.eye(nz))
        prog.lmi(t.T @ big @ t, "<<", -margin)
    prog.lmi(bmat([[r, one * np.eye(n)], [one * np.eye(n), s]]), ">>")
    prog.bound("g", lower=0.0)
    prog.minimise("g")
    return prog


def _cov_problem(p: Partition, feedthrough: bool, scalar: str | None = None
                 ) -> tuple[SDP, dict]:
    """The unknowns of the change-of-variables LMI (and a scalar) with their probes.

    Without ``feedthrough`` the probe ``Dh`` is a constant zero.
    """
    d = p.dims
    n, nu, ny = d["n"], d["nu"], d["ny"]
    prog = SDP()
    prog.symmetric("X", n)
    prog.symmetric("Y", n)
    prog.matrix("Ah", n, n)
    prog.matrix("Bh", n, ny)
    prog.matrix("Ch", nu, n)
    if feedthrough:
        prog.matrix("Dh", nu, ny)
    if scalar is not None:
        prog.scalar(scalar)
    v = prog.probes()
    if not feedthrough:
        v = {**v, "Dh": np.zeros((prog.size + 1, nu, ny))}
    return prog, v


def _cov_min_problem(p: Partition, margin: float, feedthrough: bool) -> SDP:
    """The change-of-variables LMI minimising its level ``g``."""
    n = p.A.shape[0]
    prob, v = _cov_problem(p, feedthrough, "g")
    one = prob.one
    prob.lmi(_lmi(prob, p, v, v["g"]), "<<", -margin)
    prob.lmi(bmat([[v["X"], one * np.eye(n)], [one * np.eye(n), v["Y"]]]), ">>", margin)
    prob.bound("g", lower=0.0)
    prob.minimise("g")
    return prob


def _fixed_level_problems(p: Partition, level: float, margin: float, feedthrough: bool
                          ) -> tuple[SDP, SDP]:
    """The fixed-level design (maximise the conditioning ``b``) and plain feasibility."""
    n = p.A.shape[0]
    prob, v = _cov_problem(p, feedthrough, "b")
    b_eye = v["b"][:, None, None] * np.eye(n)
    prob.lmi(_lmi(prob, p, v, level), "<<", -margin)
    prob.lmi(bmat([[v["X"], b_eye], [b_eye, v["Y"]]]), ">>")
    prob.bound("b", lower=1.0, upper=_BETA_MAX)
    prob.maximise("b")
    feas, v = _cov_problem(p, feedthrough)
    one = feas.one
    feas.lmi(_lmi(feas, p, v, level), "<<", -margin)
    feas.lmi(bmat([[v["X"], one * np.eye(n)], [one * np.eye(n), v["Y"]]]), ">>", margin)
    return prob, feas


def _values(prog, x, p: Partition) -> tuple:
    """``(X, Y, Ah, Bh, Ch, Dh)`` of a change-of-variables solution."""
    d = p.dims
    dh = prog.value(x, "Dh") if prog.has("Dh") else np.zeros((d["nu"], d["ny"]))
    return tuple(prog.value(x, k) for k in ("X", "Y", "Ah", "Bh", "Ch")) + (dh,)


def _solve(prob, solver: str, options: dict) -> tuple[str, object, float]:
    """Solve one program (an :class:`SDP` or a :class:`~.lmi_cvxpy.CvxpyProgram`):
    ``(status, solution or None, wall-clock seconds)``."""
    return prob.solve(solver, options)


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


@dataclass(frozen=True)
class _Variant:
    """One numerical path: how the plant is prepared and the LMI posed for the solver."""

    label: str
    scale: dict | None            # keywords of scale_plant; None: the plant as given
    rotation: int | None = None   # seed of an orthogonal state rotation after scaling
    schur: bool = False           # real Schur coordinates of A after scaling
    margin_factor: float = 1.0
    options: tuple = ()           # extra solver options, (key, value) pairs


# Tried in this order until one gives a certified result (``retries=True``). Each changes
# the solver's numerical path; which one rescues a plant depends on the CPU (OpenBLAS
# kernels) and the coordinates, e.g. REA3 on this AMD EPYC machine needs the symmetric time
# split, JE3 with the Sandy Bridge kernels the unnormalised inputs, ROC.jl's Gsyn3 in
# rotated coordinates the Schur coordinates for its fixed-level solve.
_SCALED_VARIANTS = (
    _Variant("scaled", {}),
    _Variant("symmetric time", {"symmetric_time": True}),
    _Variant("Schur coordinates", {}, schur=True),
    _Variant("no time scaling", {"time": False}),
    _Variant("no I/O normalisation", {"io": False}),
    _Variant("rotated", {}, rotation=1),
    _Variant("margin x100", {}, margin_factor=100.0),
    _Variant("regularised", {}, options=(("static_regularization_constant", 1e-7),)),
)
_UNSCALED_VARIANTS = (
    _Variant("unscaled", None),
    _Variant("Schur coordinates", None, schur=True),
    _Variant("rotated", None, rotation=1),
    _Variant("margin x100", None, margin_factor=100.0),
)


def _consistent(verified: float, claimed: float, rtol: float, atol: float) -> bool:
    """Whether the level certified by the solution is the level the solver claimed."""
    return math.isfinite(verified) and verified <= claimed * (1.0 + rtol) + atol


def _level_search(cur: ct.StateSpace, nmeas: int, ncon: int, method: str, margin: float,
                  feedthrough: bool, solver: str, options: dict, refinements: int,
                  level_rtol: float, atol: float, statuses: dict, timings: dict,
                  tag: str, backend: str = "cvxpy"
                  ) -> tuple[float, ct.StateSpace, list[dict], tuple | None]:
    """Optimal level in one variant, every solve checked by :func:`verified_level`.

    Projection method: solve, then re-solve ``refinements`` times in the coordinates that
    balance the last solution's ``R`` and ``S`` (also after an inconsistent solve: REA3's
    wrong first solve still gives good coordinates). ``cov``/``cov_min``: one minimisation
    of the change-of-variables LMI, checked with its ``X``, ``Y``.

    Returns the smallest verified level among the *consistent* solves (``nan`` if none),
    the plant in that solve's coordinates, one record per solve and, for the
    change-of-variables methods, the solution values (for ``cov_min``).
    """
    records: list[dict] = []
    best: tuple[float, ct.StateSpace, tuple | None] | None = None
    if method == "projection":
        for i in range(refinements + 1):
            p = partition(cur, nmeas, ncon)
            prob = (_projection_problem(p, margin) if backend == "direct"
                    else lmi_cvxpy.projection_problem(p, margin))
            key = ("minimise" if i == 0 else f"minimise[refined {i}]") + tag
            statuses[key], sol, timings[key] = _solve(prob, solver, options)
            rec = {"stage": key, "status": statuses[key], "gamma": math.nan,
                   "gamma_verified": math.nan, "consistent": False}
            records.append(rec)
            if statuses[key] not in _OK or sol is None:
                break
            rv, sv = prob.value(sol, "R"), prob.value(sol, "S")
            rec["gamma"] = prob.value(sol, "g")
            rec["gamma_verified"], _ = verified_level(projection_data(p), rv, sv,
                                                      start=rec["gamma"])
            rec["consistent"] = _consistent(rec["gamma_verified"], rec["gamma"], level_rtol,
                                            atol)
            if rec["consistent"] and (best is None or rec["gamma_verified"] < best[0]):
                best = (rec["gamma_verified"], cur, None)
            if i == refinements:
                break
            try:
                cur, _, binfo = balance_solution(cur, rv, sv)
            except ValueError:  # R or S numerically singular: no refinement possible
                break
            rec["cond_T_next"] = binfo["cond_T"]
    else:
        p = partition(cur, nmeas, ncon)
        prob = (_cov_min_problem(p, margin, feedthrough) if backend == "direct"
                else lmi_cvxpy.cov_min_problem(p, margin, feedthrough))
        key = "minimise" + tag
        statuses[key], sol, timings[key] = _solve(prob, solver, options)
        rec = {"stage": key, "status": statuses[key], "gamma": math.nan,
               "gamma_verified": math.nan, "consistent": False}
        records.append(rec)
        if statuses[key] in _OK and sol is not None:
            vals = _values(prob, sol, p)
            rec["gamma"] = prob.value(sol, "g")
            rec["gamma_verified"], _ = verified_level(projection_data(p), vals[0], vals[1],
                                                      start=rec["gamma"])
            rec["consistent"] = _consistent(rec["gamma_verified"], rec["gamma"], level_rtol,
                                            atol)
            if rec["consistent"]:
                best = (rec["gamma_verified"], cur, vals)
    if best is None:
        return math.nan, cur, records, None
    return best[0], best[1], records, best[2]


def lmi_synthesis(plant: ct.StateSpace, nmeas: int, ncon: int, *,
                  gamma: float | None = None, backoff: float = 1.01, solver: str = "CLARABEL",
                  scaling: bool = True, margin: float = 1e-8, feedthrough: bool = False,
                  solver_options: dict | None = None, norm_rtol: float = 1e-8,
                  level_method: str = "projection", escalations: int = 2,
                  refinements: int = 1, retries: bool = True, cert_rtol: float = 1e-4,
                  cert_atol: float | None = None, level_rtol: float = 1e-4,
                  backend: str = "cvxpy", controller: str = "well_posed") -> HinfResult:
    """H∞ synthesis by the scaled change-of-variables LMI (Clarabel); certified.

    A result is returned only when it is **certified**: its controller, rebuilt and mapped
    back to the original plant, stabilises it and its closed-loop norm ``gamma`` (recomputed
    by :func:`~servorepro.hinf.hinf_norm`) is consistent with the levels claimed, within
    the tolerance ``tol(v) = cert_rtol * v + cert_atol``:

    - ``gamma <= gamma_certified + tol(gamma_certified)`` (the design level holds), and
    - ``gamma_opt <= gamma + tol(gamma)`` (the reported optimum is not above what the
      controller achieves; a level-search that stalled above the optimum is caught here).

    The optimal level ``gamma_opt`` itself must be *consistent*: the smallest level that
    the solver's ``R`` and ``S`` (or ``X``, ``Y``) certify on their own
    (:func:`~servorepro.hinf.certificate.verified_level`, a plain-numpy eigenvalue test, an
    upper bound on the optimum) may exceed the solver's level by at most ``level_rtol``
    relative (plus ``cert_atol``); ``gamma_opt`` is that verified level. So an inaccurate or
    wrong minimiser -- COMPleib REA3 ends at 30.30 on this AMD EPYC machine while no
    controller achieves less than 74.25 -- is never returned, whatever its status says.

    When a step fails (solver error, inconsistent level, controller not stabilising or
    above its level), it is repeated along other numerical paths (``retries``): the
    symmetric time split, real Schur coordinates, no time scaling, no I/O normalisation, an
    orthogonal state rotation, a 100x larger margin, Clarabel's static regularisation. A
    path searches the level only while no consistent level is known (or after a stalled
    one); otherwise it only redesigns at ``backoff * gamma_opt``. Larger back-offs
    (``escalations``) come after every path has failed at the first one; on regular plants
    the checked Riccati bisection (:func:`~servorepro.hinf.riccati_synthesis`) finally
    supplies the level when no LMI level was consistent or lower
    (``info["gamma_opt_source"] == "riccati"``). If nothing certifies,
    :class:`HinfSynthesisError` is raised, naming the plant dimensions, the level, why each
    path failed and every solver status.

    Within one path: (1) minimise ``gamma`` (by default in the projection LMI of
    Gahinet & Apkarian 1994, fewer variables and within 1e-3 of the COMPleib optima where
    the change-of-variables minimiser stalls higher), re-solved ``refinements`` times in the
    coordinates that balance the last solution's ``R``, ``S``; the smallest consistent
    verified level is kept. (2) at ``backoff * gamma_opt`` (or a given ``gamma``) the
    controller stage (``controller``).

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
        ``gamma`` is given). ``1`` builds it from the minimiser itself (``"cov_min"``).
    solver : str, optional
        ``"CLARABEL"`` or another installed cvxpy SDP solver (``"SCS"``, ...; with
        ``backend="direct"`` it gets the conic data through cvxpy).
    scaling : bool, optional
        Rescale the plant first (I/O normalisation, time scaling, balancing).
    margin : float, optional
        Absolute margin of the strict inequalities (on the scaled problem).
    feedthrough : bool, optional
        Allow a controller feedthrough ``Dk`` (default: strictly proper, ``Dk = 0``).
    solver_options : dict, optional
        Clarabel settings (``DefaultSettings`` attributes; ``max_threads`` defaults to 1)
        or, for another solver, options of ``cvxpy.Problem.solve``.
    norm_rtol : float, optional
        Accuracy of the recomputed closed-loop norm.
    level_method : {"projection", "cov", "cov_min"}, optional
        How the optimal level is found: the projection LMI in ``(R, S, gamma)``, or
        minimising ``gamma`` in the change-of-variables LMI itself. With ``"cov_min"`` the
        controller is rebuilt from that minimiser (no second solve, so ``backoff`` is not
        applied and the reconstruction is ill-conditioned); ``backoff=1`` implies it.
    refinements : int, optional
        With the projection method: re-solves in solution-balanced coordinates after the
        first solve (records in ``info["level_attempts"]``). ``0`` disables them.
    escalations : int, optional
        When no path certifies a controller at ``backoff``, retry in every path at
        back-offs ``1 + 10**j (backoff - 1)``, ``j = 1 .. escalations``, but at least
        ``10**j cert_atol`` above the optimum (only when ``gamma`` is not given; every level
        tried is in ``info["levels_tried"]``).
    retries : bool, optional
        Try the other numerical paths (and the Riccati level on regular plants) when the
        first does not certify. ``False``: raise instead.
    cert_rtol : float, optional
        Relative tolerance of the certificate (default 1e-4, a tenth of the COMPleib
        benchmark tolerance and 1/100 of the default back-off).
    cert_atol : float, optional
        Absolute tolerance of the certificate; default ``100 * margin`` (the LMI's own
        resolution: it holds its strict inequalities by ``margin``), so that a zero optimum
        (COMPleib AC1) can be certified.
    level_rtol : float, optional
        How far the level verified from ``R``, ``S`` may exceed the solver's level.
    backend : {"cvxpy", "direct"}, optional
        How the LMIs reach the solver. ``"cvxpy"`` (default): cvxpy expressions
        (:mod:`~servorepro.hinf.lmi_cvxpy`), canonicalised by cvxpy for every solve -- the
        numerical path of the pipeline's results. ``"direct"``: conic data built in numpy
        (:mod:`~servorepro.hinf.sdp`) handed to Clarabel: 15-35 % less CPU time on the
        railway plants and the same optimal levels within 2e-7 (the ``"well_posed"``
        controller stage is posed in cvxpy for both). With ``controller="conditioned"``
        the two backends give different near-optimal controllers (achieved norms 3e-3
        apart), and which one is returned is not determined by the problem: perturbing
        the conic data by 1e-16 relative (one rounding unit) moves the railway designs'
        achieved norms by up to 3e-3 relative and their fastest
        controller poles by factors of up to 12, and can make the controller itself stable or
        unstable (``benchmarks/hinf_lmi_sensitivity.py``). Quantities that depend on the
        controller beyond its norm (fast poles, robustness to plant changes) are therefore
        only reproducible bit for bit, for the same data, solver build and CPU.
    controller : {"well_posed", "conditioned"}, optional
        How the controller is chosen at the design level. ``"well_posed"`` (default): with
        ``beta`` fixed at ``sqrt(B_k)``, ``B_k`` the highest point of a fixed ladder
        (``ln B_k = 2 * 2**(k/8)``) at which ``[[X, b I], [b I, Y]] >= 0`` is feasible at
        that level (see :func:`_conditioning`), minimise
        the strongly convex ``tr X + tr Y + rho |(X, Y, Ah, Bh, Ch, Dh)|_F^2``; where
        Clarabel cannot solve that accurately (near the optimum the unknowns reach
        1e4-1e5), the same with ``rho`` divided by the size of the least-norm ``(R, S)``
        of the projection inequalities at that level, then the least
        ``|(X, Y, Ah, Bh, Ch, Dh)|_F`` in the coordinates that balance that ``(R, S)``.
        Every one of these minimisers is unique and continuous in the data, and must end
        ``optimal``. Where none certifies along any path, the conditioned design at the
        same level is returned (``info["controller"] == "conditioned"``, said in
        ``status``) before larger back-offs are tried. This stage is posed in cvxpy for
        either ``backend``. ``"conditioned"``: maximise ``beta`` in
        ``[[X, beta I], [beta I, Y]] >= 0`` (if that fails, plain feasibility) -- the
        controller is one of many optimal ``X``, ``Y``, chosen by rounding (see
        ``backend``). ``info["beta"]`` is the ``beta`` used.

    Returns
    -------
    HinfResult
        ``certified`` is True; ``gamma_certified`` the design level, ``gamma`` the
        recomputed achieved norm. ``info`` holds ``gamma_opt`` (the verified LMI optimum,
        or Riccati's smallest accepted level; ``nan`` for a given ``gamma``),
        ``gamma_opt_source``, ``level_attempts`` (variant, stage, status, solver level,
        verified level, consistency of every minimisation), ``variant`` (the path that
        certified), ``failed_variants`` (why the others did not), ``levels_tried``,
        ``beta``, ``cond_I_minus_XY``, ``certificate`` (the tolerances and ratios
        checked), ``scaling`` and the solver settings.

    Raises
    ------
    ValueError
        For bad arguments (e.g. a solver that is not installed).
    HinfSynthesisError
        If no numerical path gives a certified result (the message names the plant
        dimensions, the level, why each path failed and every solver status).

    Examples
    --------
    >>> import control as ct
    >>> P = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]], [[0, 0], [0, 1], [1, 0]])
    >>> res = lmi_synthesis(P, 1, 1)
    >>> res.certified, bool(res.gamma <= res.gamma_certified * 1.0001)
    (True, True)
    """
    t_start = time.perf_counter()
    p0 = partition(plant, nmeas, ncon)
    if solver != "CLARABEL":  # Clarabel is a dependency; asking cvxpy costs 30 ms
        installed = cp.installed_solvers()
        if solver not in installed:
            raise ValueError(f"solver must be one of the installed cvxpy solvers "
                             f"{', '.join(installed)}; got {solver!r}")
    if backend not in ("cvxpy", "direct"):
        raise ValueError(f"backend must be 'cvxpy' or 'direct', got {backend!r}")
    if controller not in _CONTROLLERS:
        raise ValueError(f"controller must be one of {', '.join(_CONTROLLERS)}; "
                         f"got {controller!r}")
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
    for name, val in (("cert_rtol", cert_rtol), ("level_rtol", level_rtol)):
        if not (math.isfinite(val) and val >= 0.0):
            raise ValueError(f"{name} must be finite and >= 0, got {val}")
    atol = 100.0 * margin if cert_atol is None else float(cert_atol)
    if not (math.isfinite(atol) and atol >= 0.0):
        raise ValueError(f"cert_atol must be None or finite and >= 0, got {cert_atol}")
    options = dict(solver_options or {})
    if solver == "CLARABEL":
        # One thread: the problems are small, and on a shared machine a second thread only
        # contends (the railway designs are bit-identical with one or two threads).
        options.setdefault("max_threads", 1)
    dims = p0.describe()
    need_level = gamma is None
    method = "cov_min" if need_level and (backoff == 1.0 or level_method == "cov_min") \
        else level_method

    # Loop shifting: design for D22 = 0, then K = K0 (I + D22 K0)^{-1}.
    plant0 = without_d22(plant, nmeas, ncon)
    statuses: dict[str, str] = {}
    timings: dict[str, float] = {}
    t_check = [0.0]

    def tol(v: float) -> float:
        return cert_rtol * v + atol

    def finish(coords: ct.StateSpace, unscale, sol) -> tuple:
        t0 = time.perf_counter()
        k_scaled, cond = _reconstruct(partition(coords, nmeas, ncon), *sol)
        k0 = unscale(k_scaled)
        k = undo_loop_shift(k0, p0.D22) if np.any(p0.D22) else k0
        loop = closed_loop(plant, k, nmeas, ncon)
        achieved = hinf_norm(loop, rtol=norm_rtol)
        t_check[0] += time.perf_counter() - t0
        return k, loop, achieved, cond

    def why_not(achieved: float, level: float, gamma_opt: float) -> str | None:
        """None if certified, else the reason."""
        if not math.isfinite(achieved):
            return "the rebuilt controller does not stabilise the plant"
        if achieved > level + tol(level):
            return f"achieved norm {achieved:.8g} exceeds the level {level:.8g}"
        if math.isfinite(gamma_opt) and gamma_opt > achieved + tol(achieved):
            return (f"the optimal level {gamma_opt:.8g} exceeds the achieved norm "
                    f"{achieved:.8g} (the level search stalled)")
        return None

    tried: list[float] = []

    def design(coords, unscale, lev, gamma_opt, mrg, opts, tag, stage=controller) -> dict:
        """Fixed-level solve at ``lev`` in ``coords`` by the controller ``stage``; the
        controller if it certifies."""
        tried.append(lev)
        if stage == "well_posed":
            sol, beta, coords = _well_posed(coords, nmeas, ncon, lev, mrg, feedthrough,
                                            solver, opts, statuses, timings, tag)
        else:
            sol, beta = _fixed_level(partition(coords, nmeas, ncon), lev, mrg, feedthrough,
                                     solver, opts, statuses, timings, tag, backend)
        if sol is None:
            return {"reason": f"fixed-level solve failed at {lev:.8g}"}
        try:
            k, loop, achieved, cond = finish(coords, unscale, sol)
        except (ValueError, np.linalg.LinAlgError, RuntimeError) as exc:
            statuses[f"check{tag}"] = f"no controller ({exc})"
            return {"reason": f"the controller could not be rebuilt or checked ({exc})"}
        reason = why_not(achieved, lev, gamma_opt)
        if reason is not None:
            statuses[f"check{tag}"] = reason
            return {"reason": reason}
        return {"k": k, "loop": loop, "achieved": achieved, "cond": cond, "beta": beta,
                "level": lev, "tried": tried, "stage": stage}

    variants = _SCALED_VARIANTS if scaling else _UNSCALED_VARIANTS
    if solver != "CLARABEL":
        variants = tuple(v for v in variants if not v.options)
    if not retries:
        variants = variants[:1]
    known, source, gamma_lower = math.nan, None, math.nan
    level_attempts: list[dict] = []
    failed: list[str] = []
    prepared: list[tuple] = []

    def result(out: dict, var: _Variant, sinfo: dict, gamma_opt: float, mrg: float
               ) -> HinfResult:
        timings.update(check=t_check[0], total=time.perf_counter() - t_start)
        timings["synthesis"] = timings["total"] - t_check[0]
        achieved, level = out["achieved"], out["level"]
        cert = {"cert_rtol": cert_rtol, "cert_atol": atol, "level_rtol": level_rtol,
                "achieved_over_level": achieved / level,
                "opt_over_achieved": gamma_opt / achieved if achieved > 0 else math.nan}
        stage = out.get("stage", controller)
        fallback = (f", controller stage {stage} (no {controller} design certified)"
                    if stage != controller else "")
        status = (f"{_join(statuses)}; certified ({var.label}{fallback}): achieved "
                  f"{achieved:.8g}, level {level:.8g}")
        info = {"gamma_opt": gamma_opt, "gamma_opt_source": source,
                "level_method": level_method, "level_attempts": level_attempts,
                "variant": var.label, "failed_variants": failed,
                "backoff": backoff if need_level else math.nan,
                "levels_tried": out["tried"], "beta": out["beta"],
                "cond_I_minus_XY": out["cond"], "level_exceeded": False,
                "certificate": cert, "scaling": sinfo, "solver": solver, "margin": mrg,
                "feedthrough": feedthrough, "controller": stage}
        if source == "riccati":
            info["gamma_lower"] = gamma_lower
        return HinfResult(controller=out["k"], gamma=achieved, gamma_certified=level,
                          closed_loop=out["loop"], method="lmi", status=status,
                          certified=True, timings=timings, info=info)

    search = need_level  # a level search in the next variant (else only a new design)
    for j, var in enumerate(variants):
        tag = "" if j == 0 else f"[{var.label}]"
        if var.scale is None:
            scaled, unscale, sinfo = plant0, (lambda k: k), {}
        else:
            scaled, unscale, sinfo = scale_plant(plant0, nmeas, ncon, **var.scale)
        if var.rotation is not None:
            scaled, _, rinfo = rotate_states(scaled, var.rotation)
            sinfo = {**sinfo, **rinfo}
        if var.schur:
            scaled, _, cinfo = schur_coordinates(scaled)
            sinfo = {**sinfo, **cinfo}
        mrg = margin * var.margin_factor
        opts = {**options, **{k: v for k, v in var.options if k not in options}}
        coords = coords_v = scaled
        if search or method == "cov_min":
            lvl, coords_v, recs, sol = _level_search(
                scaled, nmeas, ncon, method, mrg, feedthrough, solver, opts, refinements,
                level_rtol, atol, statuses, timings, tag, backend)
            level_attempts += [{"variant": var.label, **r} for r in recs]
            if math.isfinite(lvl):
                # The refined coordinates come from one of many minimisers; the well-posed
                # design stays in the scaled plant's (a continuous function of the data).
                if controller != "well_posed":
                    coords = coords_v
                if not lvl >= known:
                    known, source = lvl, "lmi"
            if method == "cov_min":
                if sol is None:
                    failed.append(f"{var.label}: no consistent level")
                    continue
                try:
                    k, loop, achieved, cond = finish(coords_v, unscale, sol)
                except (ValueError, np.linalg.LinAlgError, RuntimeError) as exc:
                    failed.append(f"{var.label}: the controller could not be rebuilt ({exc})")
                    continue
                reason = why_not(achieved, lvl, lvl)
                if reason is None:
                    return result({"k": k, "loop": loop, "achieved": achieved,
                                   "cond": cond, "beta": 1.0, "level": lvl, "tried": [lvl]},
                                  var, sinfo, lvl, mrg)
                failed.append(f"{var.label}: {reason}")
                continue
        prepared.append((var, coords, coords_v, unscale, sinfo, mrg, opts, tag))
        if need_level and not math.isfinite(known):
            failed.append(f"{var.label}: no consistent level")
            continue
        out = design(coords, unscale, backoff * known if need_level else float(gamma),
                     known, mrg, opts, tag)
        if "reason" not in out:
            return result(out, var, sinfo, known, mrg)
        failed.append(f"{var.label}: {out['reason']}")
        # A stalled level needs a new search; otherwise the next path only redesigns.
        search = need_level and "stalled" in out["reason"]

    # Where no well-posed design certifies, the conditioned design (in the refined
    # coordinates it is solved in) at the same level, before any larger back-off.
    stages = (controller, "conditioned") if controller == "well_posed" else (controller,)

    def attempt(lev: float, label: str, stages: tuple) -> HinfResult | str | None:
        """Design at ``lev`` by each of ``stages`` in every prepared path, in turn: the
        result, ``"stalled"`` (a controller exposed the level search) or None."""
        for stage in stages:
            for var, coords, refined, unscale, sinfo, mrg, opts, tag in prepared:
                at = refined if stage == "conditioned" else coords
                name = "" if stage == controller else f"[{stage}]"
                out = design(at, unscale, lev, known, mrg, opts, f"{label}{name}{tag}", stage)
                if "reason" not in out:
                    return result(out, var, sinfo, known, mrg)
                failed.append(f"{var.label}{label}{name}: {out['reason']}")
                if "stalled" in out["reason"]:
                    return "stalled"
        return None

    def escalate(label: str) -> HinfResult | str | None:
        """Larger back-offs ``1 + 10**j (backoff - 1)`` in every prepared path."""
        for i in range(1, escalations + 1):
            # Relative back-offs, and at least 10**i times the certificate's absolute
            # tolerance above the optimum: near a zero optimum (COMPleib AC1) a relative
            # back-off leaves the level within the LMI's own resolution.
            lev = max(known * (1.0 + (backoff - 1.0) * 10.0**i), known + atol * 10.0**i)
            ratio = f"{lev / known:.4g}x" if known > 0 else f"{lev:.3g}"
            res = attempt(lev, f"{label} at {ratio}", stages)
            if res is not None:
                return res
        return None

    res = None
    if stages[1:] and method != "cov_min" and (math.isfinite(known) or not need_level):
        res = attempt(backoff * known if need_level else float(gamma), "", stages[1:])
        if isinstance(res, HinfResult):
            return res
    if need_level and method != "cov_min" and math.isfinite(known) and res != "stalled":
        res = escalate("")
        if isinstance(res, HinfResult):
            return res
    if need_level and method != "cov_min" and retries and is_regular(p0):
        # The checked Riccati bisection as an independent level (regular plants only).
        try:
            ric = riccati_synthesis(plant, nmeas, ncon, rtol=1e-5, norm_rtol=norm_rtol)
        except HinfSynthesisError as exc:
            failed.append(f"riccati: {exc}")
        else:
            statuses["riccati level"] = f"{ric.gamma_certified:.8g} ({ric.status})"
            if not ric.gamma_certified >= known:
                known, source = ric.gamma_certified, "riccati"
                gamma_lower = ric.info.get("gamma_lower", math.nan)
                res = attempt(backoff * known, " at the Riccati level", stages)
                if res is None:
                    res = escalate(" at the Riccati level")
                if isinstance(res, HinfResult):
                    return res
    lvl = f"{gamma:.8g}" if gamma is not None else (
        f"{known:.8g} (optimal level, {source})" if math.isfinite(known) else "minimised")
    raise HinfSynthesisError(
        f"lmi_synthesis: no certified result for plant ({dims}), gamma={lvl}, solver "
        f"{solver}: {'; '.join(failed)}; statuses: {_join(statuses)}")


def _join(statuses: dict[str, str]) -> str:
    return "; ".join(f"{k}: {v}" for k, v in statuses.items())


def _fixed_level(p: Partition, level: float, margin: float, feedthrough: bool, solver: str,
                 options: dict, statuses: dict, timings: dict, tag: str,
                 backend: str = "cvxpy") -> tuple[tuple | None, float]:
    """Solve the change-of-variables LMI at a fixed level, maximising the conditioning."""
    if backend == "direct":
        prob, feas = _fixed_level_problems(p, level, margin, feedthrough)
    else:
        prob, feas = lmi_cvxpy.fixed_level_problems(p, level, margin, _BETA_MAX, feedthrough)
    key = f"condition{tag}"
    statuses[key], sol, timings[key] = _solve(prob, solver, options)
    if statuses[key] in _OK and sol is not None:
        return _values(prob, sol, p), prob.value(sol, "b")
    # Clarabel sometimes stalls on the conditioning objective; a plain feasibility problem
    # at the same level still gives a valid (less well-conditioned) design.
    key = f"feasibility{tag}"
    statuses[key], sol, timings[key] = _solve(feas, solver, options)
    if statuses[key] in _OK and sol is not None:
        return _values(feas, sol, p), 1.0
    return None, math.nan


def _beta_below(b_max: float) -> float:
    """The conditioning of the well-posed design for a largest feasible one ``b_max``:
    ``sqrt(b_max)``, with ``ln beta`` rounded down to a power of ``2**(1/8)``.

    ``beta`` only has to lie strictly inside the feasible range; on a fixed ladder it does
    not follow the last digits of ``b_max`` (an optimal value the solver may reach only to
    1e-4 near the optimal level), except where ``sqrt(b_max)`` lies within that rounding of
    a ladder point.
    """
    k = _ladder_index(b_max)
    return 1.0 if k is None else _ladder_beta(k)


def _ladder_index(b: float) -> int | None:
    """Index ``k`` of the highest ladder point ``B_k = exp(2 * 2**(k/8)) <= b`` (``None``
    for ``b`` within rounding of 1, below every point)."""
    half = 0.5 * math.log(b)
    if not half > 1e-12:
        return None
    return math.floor(8.0 * math.log2(half))


def _ladder_point(k: int) -> float:
    """``B_k = exp(2 * 2**(k/8))``: the conditioning ``b`` of ladder point ``k``."""
    return math.exp(2.0 * 2.0 ** (k / 8.0))


def _ladder_beta(k: int) -> float:
    """``sqrt(B_k)``: the ``beta`` of ladder point ``k``."""
    return math.exp(2.0 ** (k / 8.0))


def _conditioning(p: Partition, level: float, margin: float, feedthrough: bool,
                  solver: str, options: dict, statuses: dict, timings: dict,
                  tag: str) -> float | None:
    """``beta`` of the well-posed design at ``level``: the square root of the highest
    ladder point ``B_k <= _BETA_MAX`` (:func:`_ladder_index`) at which
    ``[[X, b I], [b I, Y]] >= 0`` is feasible, as far as the solver can tell; ``None`` if
    the maximisation of ``b`` gives no solution.

    If that maximisation ends ``optimal``, its ``b*`` places ``beta``
    (:func:`_beta_below`). Otherwise it may stop far below ``b*``: on the railway type-2
    plants ``b`` still grows by 1e-3 an iteration after 200 iterations with a duality gap of
    1e-8, so where the solver stops, not the problem, would decide ``beta``. Its last
    iterate's ``b`` is then taken as a lower end (not checked: ``beta = sqrt(B_k)`` stays
    far inside the feasible range even if that iterate is slightly infeasible, and every
    later solve must end ``optimal`` and the controller certify), and the ladder points
    above it up to ``_BETA_MAX`` are bisected by feasibility tests: one ending ``optimal``
    is feasible, one ending infeasible is not, and any other ends the search at the highest
    point known feasible (a large plant whose solves do not converge costs one test, not a
    search).
    """
    cond, _ = lmi_cvxpy.fixed_level_problems(p, level, margin, _BETA_MAX, feedthrough)
    key = f"condition{tag}"
    statuses[key], sol, timings[key] = _solve(cond, solver, options)
    if statuses[key] not in _OK or sol is None:
        return None
    b = min(max(cond.value(sol, "b"), 1.0), _BETA_MAX)
    lo, hi = _ladder_index(b), _ladder_index(_BETA_MAX)
    if statuses[key] == "optimal" or lo is None:
        return _beta_below(b)
    while lo < hi:
        mid = (lo + hi + 1) // 2
        b_mid = _ladder_point(mid)
        prob = lmi_cvxpy.coupling_feasibility_problem(p, level, margin, b_mid, feedthrough)
        test = f"coupling at b = {b_mid:.6g}{tag}"
        statuses[test], _, timings[test] = _solve(prob, solver, options)
        if statuses[test] == "optimal":
            lo = mid
        elif statuses[test] in ("infeasible", "infeasible_inaccurate"):
            hi = mid - 1
        else:
            break
    return _ladder_beta(lo)


def _well_posed(coords: ct.StateSpace, nmeas: int, ncon: int, level: float, margin: float,
                feedthrough: bool, solver: str, options: dict, statuses: dict, timings: dict,
                tag: str) -> tuple[tuple | None, float, ct.StateSpace]:
    """Fixed-level design with a unique solution, continuous in the data.

    First ``beta``: the square root of the highest point ``B_k`` of a fixed ladder at which
    the conditioning ``[[X, b I], [b I, Y]] >= 0`` is feasible at ``level``
    (:func:`_conditioning`: the highest one the solver shows feasible, not wherever its
    maximisation of ``b`` stops; strictly inside the feasible range). Then, each solve
    required to end ``optimal`` (an inaccurate one is not the unique minimiser):

    1. the strongly convex problem of :func:`~servorepro.hinf.lmi_cvxpy.well_posed_problem`
       in ``coords``;
    2. near the optimal level ``X``, ``Y`` and the controller unknowns can reach 1e4-1e5,
       where a weight ``rho`` of order one makes that objective too badly scaled for the
       solver (Clarabel stops without progress). The least-norm ``(R, S)`` of the
       projection inequalities at ``level`` and ``beta`` (unique, :func:`_least_norm_rs`)
       measure that size; the same problem with ``rho`` divided by it;
    3. the design of least Frobenius norm
       (:func:`~servorepro.hinf.lmi_cvxpy.min_norm_problem`, unique) in the coordinates
       that balance that ``(R, S)``.

    Returns the solution values (``None`` if every step failed: the caller retries other
    paths), ``beta`` and the coordinates of the solution.
    """
    p = partition(coords, nmeas, ncon)
    if solver == "CLARABEL":
        options = {"max_iter": _WELL_POSED_MAX_ITER, **options}
    beta = _conditioning(p, level, margin, feedthrough, solver, options, statuses, timings,
                         tag)
    if beta is None:
        return None, math.nan, coords
    prob = lmi_cvxpy.well_posed_problem(p, level, margin, beta, _REGULARISATION, feedthrough)
    key = f"well-posed{tag}"
    statuses[key], sol, timings[key] = _solve(prob, solver, options)
    if statuses[key] == "optimal" and sol is not None:
        return _values(prob, sol, p), beta, coords
    least = _least_norm_rs(coords, nmeas, ncon, level, margin, beta, solver, options,
                           statuses, timings, tag)
    if least is None:
        return None, math.nan, coords
    balanced, size = least
    if size > 1.0:
        # The same objective with the regularisation relative to the size of X and Y.
        prob = lmi_cvxpy.well_posed_problem(p, level, margin, beta, _REGULARISATION / size,
                                            feedthrough)
        key = f"well-posed[rho / {size:.3g}]{tag}"
        statuses[key], sol, timings[key] = _solve(prob, solver, options)
        if statuses[key] == "optimal" and sol is not None:
            return _values(prob, sol, p), beta, coords
    p = partition(balanced, nmeas, ncon)
    prob = lmi_cvxpy.min_norm_problem(p, level, margin, beta, feedthrough)
    key = f"least-norm{tag}"
    statuses[key], sol, timings[key] = _solve(prob, solver, options)
    if statuses[key] != "optimal" or sol is None:
        return None, math.nan, coords
    return _values(prob, sol, p), beta, balanced


def _least_norm_rs(coords: ct.StateSpace, nmeas: int, ncon: int, level: float,
                   margin: float, beta: float, solver: str, options: dict, statuses: dict,
                   timings: dict, tag: str) -> tuple[ct.StateSpace, float] | None:
    """The least-norm ``(R, S)`` of the projection inequalities at ``level`` and ``beta``
    (unique): the coordinates in which both are equal and diagonal, and their size
    ``|(R, S)|_F / sqrt(2 n)`` (``None`` if the solve fails)."""
    p = partition(coords, nmeas, ncon)
    proj = lmi_cvxpy.projection_min_norm_problem(p, level, margin, beta)
    key = f"least-norm R, S{tag}"
    statuses[key], sol, timings[key] = _solve(proj, solver, options)
    if statuses[key] not in _OK or sol is None:
        return None
    r, s = proj.value(sol, "R"), proj.value(sol, "S")
    try:
        balanced, _, _ = balance_solution(coords, r, s)
    except ValueError as exc:  # R or S not positive definite
        statuses[key] += f" (no balancing: {exc})"
        return None
    size = math.hypot(np.linalg.norm(r), np.linalg.norm(s)) / math.sqrt(2 * r.shape[0])
    return balanced, size
