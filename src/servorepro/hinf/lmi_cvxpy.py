"""The LMIs of :mod:`servorepro.hinf.lmi` in cvxpy (``backend="cvxpy"``, the default).

The problems of the level search and the conditioned controller stage are the same as the
direct conic data of :mod:`servorepro.hinf.sdp` -- the projection LMI for the optimal
level, the change-of-variables minimiser and the fixed-level design (conditioning
objective, then plain feasibility) -- written as cvxpy expressions. cvxpy canonicalises
every problem (about 0.03 s CPU each on the railway plants, a third to a tenth of
Clarabel's solve). The well-posed controller stage (strongly convex and least-norm
problems with unique solutions: :func:`well_posed_problem`, :func:`min_norm_problem`,
:func:`projection_min_norm_problem`) is posed here only, for either backend.

Each builder returns a :class:`CvxpyProgram`, which :func:`servorepro.hinf.lmi` uses like
an :class:`~servorepro.hinf.sdp.SDP`: ``solve``, ``value``, ``has``, ``minimises``.
"""

from __future__ import annotations

import time
import warnings

import cvxpy as cp
import numpy as np
from scipy import linalg

from servorepro.hinf.plant import Partition

__all__ = ["CvxpyProgram", "cov_min_problem", "fixed_level_problems", "min_norm_problem",
           "projection_min_norm_problem", "projection_problem", "well_posed_problem"]


class CvxpyProgram:
    """A cvxpy problem with its named unknowns, solved like an :class:`~.sdp.SDP`.

    Parameters
    ----------
    prob : cvxpy.Problem
        The problem (objective and constraints).
    unknowns : dict of str to cvxpy.Variable or ndarray
        Named unknowns (constants, e.g. a zero ``Dh``, are returned as they are).
    minimises : str, optional
        The scalar unknown the objective minimises.
    """

    def __init__(self, prob: cp.Problem, unknowns: dict, minimises: str | None = None):
        self.prob = prob
        self.unknowns = unknowns
        self.minimises = minimises

    def solve(self, solver: str, options: dict) -> tuple[str, dict | None, float]:
        """Solve; never raises for a solver failure.

        Parameters
        ----------
        solver : str
            An installed cvxpy solver.
        options : dict
            Passed to ``cvxpy.Problem.solve``.

        Returns
        -------
        status : str
            cvxpy's status (``"optimal"``, ``"optimal_inaccurate"``, ...) or
            ``"solver error (...)"``.
        values : dict of str to ndarray or float, or None
            The unknowns' values (``None`` when the solver returned none).
        seconds : float
            Wall-clock time [s].
        """
        t0 = time.perf_counter()
        try:
            with warnings.catch_warnings():
                # An inaccurate solve is not hidden: its status is recorded and acted on
                # (ranked below clean solves, flagged in the result's status).
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.prob.solve(solver=solver, **options)
            status = str(self.prob.status)
        except cp.error.SolverError as exc:
            status = f"solver error ({str(exc).split('.')[0]})"
        values = {k: (v.value if isinstance(v, cp.Variable) else v)
                  for k, v in self.unknowns.items()}
        if any(v is None for v in values.values()):
            values = None
        return status, values, time.perf_counter() - t0

    def value(self, x: dict, name: str):
        """The value of unknown ``name`` (float for a scalar).

        Parameters
        ----------
        x : dict
            From :meth:`solve`.
        name : str
            An unknown's name (``"X"``, ``"g"``, ...).

        Returns
        -------
        ndarray or float
            Its value: an array of the unknown's shape, a float for a scalar.
        """
        v = x[name]
        return float(v) if np.ndim(v) == 0 else v

    def has(self, name: str) -> bool:
        """Whether ``name`` is one of the unknowns.

        Parameters
        ----------
        name : str
            An unknown's name.

        Returns
        -------
        bool
            True if the program has that unknown.
        """
        return name in self.unknowns

    def with_value(self, x: dict, name: str, value) -> dict:
        """A copy of the solution ``x`` with ``name`` set to ``value``.

        Parameters
        ----------
        x : dict
            A solution from :meth:`solve`.
        name : str
            An unknown's name.
        value : float or ndarray
            Its new value (the unknown's shape).

        Returns
        -------
        dict
            The modified copy (``x`` is unchanged).
        """
        return {**x, name: value}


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


def _projection_lmis(p: Partition, r, s, g, margin: float) -> list:
    """The two projection inequalities in ``R``, ``S`` at level ``g`` (unknown or fixed)."""
    nw, nz = p.B1.shape[1], p.C1.shape[0]
    nr = linalg.null_space(np.hstack([p.B2.T, p.D12.T]))
    ns = linalg.null_space(np.hstack([p.C2, p.D21]))
    cons = []
    if nr.shape[1]:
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
    return cons


def _coupling(x, y, beta: float, n: int) -> cp.Constraint:
    """``[[X, beta I], [beta I, Y]] >= 0`` (the eigenvalues of ``X Y`` at least beta^2)."""
    cpl = cp.bmat([[x, beta * np.eye(n)], [beta * np.eye(n), y]])
    return (cpl + cpl.T) / 2 >> 0


def _unknowns(v: dict) -> list:
    """The cvxpy variables among a design's unknowns (``Dh`` may be the constant zero)."""
    return [u for u in v.values() if isinstance(u, cp.Variable)]


def _design_constraints(p: Partition, v: dict, level: float, margin: float,
                        beta: float) -> list[cp.Constraint]:
    """The bounded-real LMI at ``level`` held by ``margin`` and the coupling at ``beta``."""
    return [_lmi(p, *v.values(), level) << -margin * np.eye(_size(p)),
            _coupling(v["X"], v["Y"], beta, p.A.shape[0])]


def _frobenius(unknowns: list) -> cp.Expression:
    """The Frobenius norm of all ``unknowns`` stacked (a second-order cone)."""
    return cp.norm(cp.hstack([cp.vec(u, order="F") for u in unknowns]))


def projection_problem(p: Partition, margin: float) -> CvxpyProgram:
    """Gahinet–Apkarian (1994) projection LMI in ``(R, S, g)``, minimising ``g``.

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    margin : float
        Strictness of the inequalities (absolute).

    Returns
    -------
    CvxpyProgram
        Unknowns ``R``, ``S`` (``n x n``), ``g`` (the level).
    """
    n = p.A.shape[0]
    r = cp.Variable((n, n), symmetric=True)
    s = cp.Variable((n, n), symmetric=True)
    g = cp.Variable(nonneg=True)
    cons = _projection_lmis(p, r, s, g, margin) + [_coupling(r, s, 1.0, n)]
    return CvxpyProgram(cp.Problem(cp.Minimize(g), cons), {"R": r, "S": s, "g": g}, "g")


def projection_min_norm_problem(p: Partition, level: float, margin: float, beta: float
                                ) -> CvxpyProgram:
    """The ``(R, S)`` of least Frobenius norm at a fixed level (a unique solution).

    Minimise ``|(R, S)|_F`` subject to the projection inequalities at ``level`` held by
    ``margin`` and ``[[R, beta I], [beta I, S]] >= 0``: the Euclidean projection of the
    origin onto a closed convex set, so unique and continuous in the plant data. By the
    elimination lemma these ``(R, S)`` are the ``(X, Y)`` of change-of-variables solutions
    at the same level.

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    level : float
        The design level (closed-loop H∞ bound).
    margin : float
        Strictness of the projection inequalities (absolute).
    beta : float
        Conditioning of the coupling constraint (``beta >= 1``).

    Returns
    -------
    CvxpyProgram
        Unknowns ``R``, ``S`` (``n x n``).
    """
    n = p.A.shape[0]
    r = cp.Variable((n, n), symmetric=True)
    s = cp.Variable((n, n), symmetric=True)
    cons = _projection_lmis(p, r, s, level, margin) + [_coupling(r, s, beta, n)]
    return CvxpyProgram(cp.Problem(cp.Minimize(_frobenius([r, s])), cons), {"R": r, "S": s})


def _variables(p: Partition, feedthrough: bool) -> dict:
    d = p.dims
    n, nu, ny = d["n"], d["nu"], d["ny"]
    return {"X": cp.Variable((n, n), symmetric=True), "Y": cp.Variable((n, n), symmetric=True),
            "Ah": cp.Variable((n, n)), "Bh": cp.Variable((n, ny)), "Ch": cp.Variable((nu, n)),
            "Dh": cp.Variable((nu, ny)) if feedthrough else np.zeros((nu, ny))}


def _size(p: Partition) -> int:
    d = p.dims
    return 2 * d["n"] + d["nw"] + d["nz"]


def cov_min_problem(p: Partition, margin: float, feedthrough: bool) -> CvxpyProgram:
    """The change-of-variables LMI minimising its level ``g``.

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    margin : float
        Strictness of the inequalities (absolute, in the LMI's units).
    feedthrough : bool
        Whether ``Dh`` is an unknown (else zero).

    Returns
    -------
    CvxpyProgram
        Unknowns ``X``, ``Y``, ``Ah``, ``Bh``, ``Ch``, ``Dh``, ``g``.
    """
    n = p.A.shape[0]
    v = _variables(p, feedthrough)
    coupling = cp.bmat([[v["X"], np.eye(n)], [np.eye(n), v["Y"]]])
    g = cp.Variable(nonneg=True)
    cons = [_lmi(p, *v.values(), g) << -margin * np.eye(_size(p)),
            (coupling + coupling.T) / 2 >> margin * np.eye(2 * n)]
    return CvxpyProgram(cp.Problem(cp.Minimize(g), cons), {**v, "g": g}, "g")


def fixed_level_problems(p: Partition, level: float, margin: float, beta_max: float,
                         feedthrough: bool) -> tuple[CvxpyProgram, CvxpyProgram]:
    """The fixed-level design: maximise ``b`` in ``[[X, b I], [b I, Y]] >= 0``, and the
    plain feasibility problem at the same level (sharing the unknowns).

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    level : float
        The design level (closed-loop H∞ bound).
    margin : float
        Strictness of the inequalities (absolute, in the LMI's units).
    beta_max : float
        Upper bound of ``b`` (``1 <= b``).
    feedthrough : bool
        Whether ``Dh`` is an unknown (else zero).

    Returns
    -------
    condition, feasibility : CvxpyProgram
        Unknowns ``X``, ``Y``, ``Ah``, ``Bh``, ``Ch``, ``Dh`` (and ``b`` in the first).
    """
    n = p.A.shape[0]
    v = _variables(p, feedthrough)
    x, y = v["X"], v["Y"]
    coupling = cp.bmat([[x, np.eye(n)], [np.eye(n), y]])
    b = cp.Variable()
    cpl = cp.bmat([[x, b * np.eye(n)], [b * np.eye(n), y]])
    lmi_level = _lmi(p, *v.values(), level) << -margin * np.eye(_size(p))
    cond = cp.Problem(cp.Maximize(b), [lmi_level, (cpl + cpl.T) / 2 >> 0, b >= 1.0,
                                       b <= beta_max])
    feas = cp.Problem(cp.Minimize(0), [
        lmi_level, (coupling + coupling.T) / 2 >> margin * np.eye(2 * n)])
    return CvxpyProgram(cond, {**v, "b": b}), CvxpyProgram(feas, v)


def coupling_feasibility_problem(p: Partition, level: float, margin: float, b: float,
                                 feedthrough: bool) -> CvxpyProgram:
    """Whether the fixed-level design admits ``[[X, b I], [b I, Y]] >= 0`` (no objective).

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    level : float
        The design level (closed-loop H∞ bound).
    margin : float
        Strictness of the bounded-real LMI (absolute, in the LMI's units).
    b : float
        The conditioning tested (``b >= 1``).
    feedthrough : bool
        Whether ``Dh`` is an unknown (else zero).

    Returns
    -------
    CvxpyProgram
        Unknowns ``X``, ``Y``, ``Ah``, ``Bh``, ``Ch``, ``Dh``.
    """
    v = _variables(p, feedthrough)
    return CvxpyProgram(cp.Problem(cp.Minimize(0), _design_constraints(p, v, level, margin, b)),
                        v)


def well_posed_problem(p: Partition, level: float, margin: float, beta: float,
                       regularisation: float, feedthrough: bool) -> CvxpyProgram:
    """The fixed-level design with a unique solution: strictly convex objective.

    Minimise ``tr(X) + tr(Y) + rho * (|X|^2 + |Y|^2 + |Ah|^2 + |Bh|^2 + |Ch|^2 + |Dh|^2)``
    (Frobenius norms, ``rho = regularisation``) subject to the bounded-real LMI at
    ``level`` held by ``margin`` and ``[[X, beta I], [beta I, Y]] >= 0`` (the eigenvalues
    of ``X Y`` at least ``beta**2``, so ``I - X Y`` is at least ``beta**2 - 1`` away from
    singular). The objective is strongly convex in every unknown, so the minimiser is unique
    and depends continuously on the plant data (the feasible set has an interior while
    ``beta`` is below its largest feasible value).

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states (scaled: the unknowns are of order one).
    level : float
        The design level (closed-loop H∞ bound).
    margin : float
        Strictness of the bounded-real LMI (absolute, in the LMI's units).
    beta : float
        Conditioning of the coupling constraint (``beta >= 1``).
    regularisation : float
        Weight ``rho > 0`` of the squared Frobenius norms.
    feedthrough : bool
        Whether ``Dh`` is an unknown (else zero).

    Returns
    -------
    CvxpyProgram
        Unknowns ``X``, ``Y``, ``Ah``, ``Bh``, ``Ch``, ``Dh``.
    """
    v = _variables(p, feedthrough)
    objective = cp.trace(v["X"]) + cp.trace(v["Y"]) + regularisation * sum(
        cp.sum_squares(u) for u in _unknowns(v))
    return CvxpyProgram(cp.Problem(cp.Minimize(objective),
                                   _design_constraints(p, v, level, margin, beta)), v)


def min_norm_problem(p: Partition, level: float, margin: float, beta: float,
                     feedthrough: bool) -> CvxpyProgram:
    """The fixed-level design of least Frobenius norm (a unique solution).

    Minimise ``|(X, Y, Ah, Bh, Ch, Dh)|_F`` subject to the bounded-real LMI at ``level``
    held by ``margin`` and ``[[X, beta I], [beta I, Y]] >= 0``: the Euclidean projection of
    the origin onto a closed convex set, unique and continuous in the plant data. The
    objective is a second-order cone (homogeneous of degree one, so no weight to scale
    against the size of the unknowns).

    Parameters
    ----------
    p : Partition
        Plant blocks (``D22 = 0``), ``n`` states.
    level : float
        The design level (closed-loop H∞ bound).
    margin : float
        Strictness of the bounded-real LMI (absolute, in the LMI's units).
    beta : float
        Conditioning of the coupling constraint (``beta >= 1``).
    feedthrough : bool
        Whether ``Dh`` is an unknown (else zero).

    Returns
    -------
    CvxpyProgram
        Unknowns ``X``, ``Y``, ``Ah``, ``Bh``, ``Ch``, ``Dh``.
    """
    v = _variables(p, feedthrough)
    return CvxpyProgram(cp.Problem(cp.Minimize(_frobenius(_unknowns(v))),
                                   _design_constraints(p, v, level, margin, beta)), v)
