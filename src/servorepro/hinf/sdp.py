"""Small semidefinite programs posed in numpy and handed to Clarabel directly.

The LMIs of :mod:`servorepro.hinf.lmi` are affine in a few matrix unknowns. A modelling
layer (cvxpy) spends most of an LMI synthesis re-canonicalising them, so they are posed
here as conic data at once: the unknowns are stacked in one vector ``x`` (a symmetric
``n x n`` unknown by its upper triangle, a full matrix by its entries, a scalar), and an
affine matrix expression ``F(x) = F_0 + sum_k x_k F_k`` is obtained by evaluating it, with
ordinary numpy operators, on *probes*: arrays with a leading axis of length ``1 + len(x)``
whose slice 0 is the constant coordinate and slice ``k + 1`` the unit vector ``e_k``. So
``F[0] = F_0`` and ``F[k + 1] = F_k`` exactly (constant terms are multiplied by
:attr:`SDP.one`). A constraint ``F(x) <= -c I`` becomes the PSD-triangle cone row block
``svec(-F_0 - c I) - sum_k x_k svec(F_k)`` (upper triangle by columns, off-diagonal
entries scaled by sqrt(2): Clarabel's convention).

Solvers other than Clarabel get the same data through cvxpy (one vector variable).
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy import sparse

__all__ = ["SDP", "bmat", "tr"]

# Clarabel's statuses in cvxpy's words (the statuses every caller already knows).
_STATUS = {"Solved": "optimal", "AlmostSolved": "optimal_inaccurate",
           "PrimalInfeasible": "infeasible", "DualInfeasible": "unbounded",
           "AlmostPrimalInfeasible": "infeasible_inaccurate",
           "AlmostDualInfeasible": "unbounded_inaccurate", "MaxIterations": "user_limit",
           "MaxTime": "user_limit"}


def tr(x: NDArray) -> NDArray:
    """Transpose of the last two axes (of a probe stack or a plain matrix).

    Parameters
    ----------
    x : ndarray, shape (..., m, k)
        A probe stack or a plain matrix.

    Returns
    -------
    ndarray, shape (..., k, m)
        The transposed view.
    """
    return np.swapaxes(x, -1, -2)


def bmat(rows: list[list[NDArray]]) -> NDArray:
    """Block matrix of probe stacks ``(N, m_i, k_j)`` (2-D blocks are broadcast).

    Parameters
    ----------
    rows : list of lists of ndarray
        Blocks; at least one of them a 3-D probe stack.

    Returns
    -------
    ndarray, shape (N, sum m_i, sum k_j)
        The block matrix of every probe slice.
    """
    lead = next(b.shape[0] for r in rows for b in r if np.ndim(b) == 3)
    full = [[np.broadcast_to(b, (lead, *np.shape(b)[-2:])) for b in r] for r in rows]
    return np.concatenate([np.concatenate(r, axis=2) for r in full], axis=1)


def _svec_index(m: int) -> tuple[NDArray, NDArray, NDArray]:
    """Rows, columns and weights of the upper triangle of an ``m x m`` matrix, by columns."""
    j, i = np.nonzero(np.tril(np.ones((m, m), bool)))  # (col, row) of the upper triangle
    w = np.where(i == j, 1.0, math.sqrt(2.0))
    return i, j, w


@dataclass
class _Block:
    start: int
    shape: tuple[int, ...]
    symmetric: bool


@dataclass
class SDP:
    """A linear objective over affine matrix inequalities in stacked unknowns.

    Declare the unknowns (:meth:`symmetric`, :meth:`matrix`, :meth:`scalar`), then take
    :meth:`probes`, build the matrix expressions from them and add them with :meth:`lmi`;
    :meth:`bound` adds scalar bounds, :meth:`solve` solves and :meth:`value` reads a result.
    """

    blocks: dict[str, _Block] = field(default_factory=dict)
    size: int = 0
    _rows: list[tuple[str, NDArray, NDArray]] = field(default_factory=list)  # (cone, A, b)
    _objective: tuple[str, float] | None = None
    _probes: dict[str, NDArray] | None = None

    # -------------------------------------------------------------- unknowns
    def _add(self, name: str, shape: tuple[int, ...], symmetric: bool, count: int) -> None:
        if name in self.blocks or self._probes is not None:
            raise ValueError(f"unknown {name!r} declared twice or after probes()")
        self.blocks[name] = _Block(self.size, shape, symmetric)
        self.size += count

    def symmetric(self, name: str, n: int) -> None:
        """Declare a symmetric ``n x n`` unknown (``n (n + 1) / 2`` entries).

        Parameters
        ----------
        name : str
            A new unknown's name.
        n : int
            Its dimension.
        """
        self._add(name, (n, n), True, n * (n + 1) // 2)

    def matrix(self, name: str, rows: int, cols: int) -> None:
        """Declare a full ``rows x cols`` unknown.

        Parameters
        ----------
        name : str
            A new unknown's name.
        rows, cols : int
            Its shape.
        """
        self._add(name, (rows, cols), False, rows * cols)

    def scalar(self, name: str) -> None:
        """Declare a scalar unknown.

        Parameters
        ----------
        name : str
            A new unknown's name.
        """
        self._add(name, (), False, 1)

    # -------------------------------------------------------------- expressions
    @property
    def one(self) -> NDArray:
        """The constant coordinate: multiply constant terms by it.

        Returns
        -------
        ndarray, shape (N, 1, 1)
            1 in slice 0, zeros elsewhere.
        """
        e = np.zeros((self.size + 1, 1, 1))
        e[0] = 1.0
        return e

    def probes(self) -> dict[str, NDArray]:
        """Every unknown as a probe stack: ``(N,) + shape`` with ``N = 1 + size``.

        Returns
        -------
        dict of str to ndarray
            Symmetric unknowns get ``E_ij + E_ji`` for their entry ``(i, j)``, ``i < j``.
        """
        if self._probes is None:
            out = {}
            for name, b in self.blocks.items():
                arr = np.zeros((self.size + 1, *b.shape))
                if b.symmetric:
                    n = b.shape[0]
                    iu, ju = np.triu_indices(n)
                    k = 1 + b.start + np.arange(iu.size)
                    arr[k, iu, ju] = 1.0
                    arr[k, ju, iu] = 1.0
                elif b.shape == ():
                    arr[1 + b.start] = 1.0
                else:
                    r, c = b.shape
                    k = 1 + b.start + np.arange(r * c)
                    arr[k, np.repeat(np.arange(r), c), np.tile(np.arange(c), r)] = 1.0
                out[name] = arr
            self._probes = out
        return self._probes

    # -------------------------------------------------------------- constraints
    def lmi(self, expr: NDArray, sense: str, bound: float = 0.0) -> None:
        """Add ``F(x) <= bound I`` (``sense="<<"``) or ``F(x) >= bound I`` (``">>"``).

        Parameters
        ----------
        expr : ndarray, shape (N, m, m)
            ``F`` evaluated on the probes (symmetrised here).
        sense : {"<<", ">>"}
            Negative (``<<``) or positive (``>>``) semidefinite.
        bound : float, optional
            The multiple of the identity on the right-hand side.
        """
        if sense not in ("<<", ">>"):
            raise ValueError(f"sense must be '<<' or '>>', got {sense!r}")
        f = 0.5 * (expr + tr(expr))
        m = f.shape[1]
        i, j, w = _svec_index(m)
        v = f[:, i, j] * w                      # (N, m (m + 1) / 2)
        eye = np.where(i == j, 1.0, 0.0)
        if sense == "<<":                       # s = bound I - F(x) in the PSD cone
            b, a = bound * eye - v[0], v[1:].T
        else:                                   # s = F(x) - bound I
            b, a = v[0] - bound * eye, -v[1:].T
        self._rows.append(("psd", a, b))

    def bound(self, name: str, lower: float | None = None, upper: float | None = None) -> None:
        """Bounds ``lower <= x_name <= upper`` on a scalar unknown.

        Parameters
        ----------
        name : str
            A scalar unknown.
        lower, upper : float, optional
            Its bounds (``None``: unbounded on that side).
        """
        k = self.blocks[name].start
        for sign, val in ((-1.0, lower), (1.0, upper)):
            if val is not None:                 # s = val - x (upper) or x - val (lower)
                row = np.zeros((1, self.size))
                row[0, k] = sign
                self._rows.append(("nonneg", row, np.array([sign * val])))

    def minimise(self, name: str) -> None:
        """Objective: minimise the scalar unknown ``name``.

        Parameters
        ----------
        name : str
            The scalar unknown to minimise.
        """
        self._objective = (name, 1.0)

    def maximise(self, name: str) -> None:
        """Objective: maximise the scalar unknown ``name``.

        Parameters
        ----------
        name : str
            The scalar unknown to maximise.
        """
        self._objective = (name, -1.0)

    @property
    def minimises(self) -> str | None:
        """The unknown being minimised.

        Returns
        -------
        str or None
            ``None`` for a maximisation or a feasibility problem.
        """
        return self._objective[0] if self._objective and self._objective[1] > 0 else None

    # -------------------------------------------------------------- solving
    def conic_data(self) -> tuple[NDArray, sparse.csc_matrix, NDArray, list[tuple[str, int]]]:
        """``(q, A, b, cones)``: minimise ``q x`` subject to ``b - A x`` in the cones.

        Returns
        -------
        q : ndarray, shape (size,)
            The linear objective.
        A : scipy.sparse.csc_matrix, shape (rows, size)
            The constraint matrix.
        b : ndarray, shape (rows,)
            The constraint offset (``b - A x`` in the cones).
        cones : list of (kind, dimension)
            ``("nonneg", rows)`` first, then one ``("psd", m)`` per LMI (``m x m``).
        """
        q = np.zeros(self.size)
        if self._objective is not None:
            q[self.blocks[self._objective[0]].start] = self._objective[1]
        order = [r for r in self._rows if r[0] == "nonneg"] + [r for r in self._rows
                                                               if r[0] == "psd"]
        cones: list[tuple[str, int]] = []
        n_nonneg = sum(r[1].shape[0] for r in order if r[0] == "nonneg")
        if n_nonneg:
            cones.append(("nonneg", n_nonneg))
        for kind, a, _ in order:
            if kind == "psd":
                cones.append(("psd", int(round((math.sqrt(8 * a.shape[0] + 1) - 1) / 2))))
        a = sparse.csc_matrix(np.vstack([r[1] for r in order])) if order else \
            sparse.csc_matrix((0, self.size))
        b = np.concatenate([r[2] for r in order]) if order else np.zeros(0)
        return q, a, b, cones

    def solve(self, solver: str = "CLARABEL", options: dict | None = None
              ) -> tuple[str, NDArray | None, float]:
        """Solve; never raises for a solver failure.

        Parameters
        ----------
        solver : str, optional
            ``"CLARABEL"`` (directly) or any other installed cvxpy solver name.
        options : dict, optional
            Solver settings (Clarabel's ``DefaultSettings`` attributes, or cvxpy options).

        Returns
        -------
        status : str
            ``"optimal"``, ``"optimal_inaccurate"`` or the reason it failed.
        x : ndarray, shape (size,), or None
            The unknowns (``None`` without a solution).
        seconds : float
            Wall-clock time of the solve [s].
        """
        t0 = time.perf_counter()
        q, a, b, cones = self.conic_data()
        if solver == "CLARABEL":
            status, x = _clarabel(q, a, b, cones, dict(options or {}))
        else:
            status, x = _cvxpy(q, a, b, cones, solver, dict(options or {}))
        return status, x, time.perf_counter() - t0

    def has(self, name: str) -> bool:
        """Whether ``name`` is one of the unknowns.

        Parameters
        ----------
        name : str
            An unknown's name.

        Returns
        -------
        bool
            True if the program declares that unknown.
        """
        return name in self.blocks

    def with_value(self, x: NDArray, name: str, value: float) -> NDArray:
        """A copy of the solution ``x`` with the scalar unknown ``name`` set to ``value``.

        Parameters
        ----------
        x : ndarray, shape (size,)
            A solution from :meth:`solve`.
        name : str
            A scalar unknown.
        value : float
            Its new value.

        Returns
        -------
        ndarray, shape (size,)
            The modified copy (``x`` is unchanged).
        """
        out = np.array(x, float)
        out[self.blocks[name].start] = value
        return out

    def value(self, x: NDArray, name: str) -> NDArray | float:
        """The unknown ``name`` from a solution vector.

        Parameters
        ----------
        x : ndarray, shape (size,)
            A solution from :meth:`solve`.
        name : str
            An unknown's name.

        Returns
        -------
        ndarray of the declared shape, or float for a scalar
            The unknown's value (a symmetric unknown filled in from its upper triangle).
        """
        b = self.blocks[name]
        if b.shape == ():
            return float(x[b.start])
        if b.symmetric:
            n = b.shape[0]
            out = np.zeros((n, n))
            iu, ju = np.triu_indices(n)
            out[iu, ju] = x[b.start:b.start + iu.size]
            out[ju, iu] = out[iu, ju]
            return out
        r, c = b.shape
        return np.array(x[b.start:b.start + r * c]).reshape(r, c)


def _clarabel(q, a, b, cones, options: dict) -> tuple[str, NDArray | None]:
    import clarabel

    settings = clarabel.DefaultSettings()
    settings.verbose = False
    # One thread unless asked otherwise: the problems are small and on a shared two-core
    # machine a second thread only contends (same iterates, measured here).
    settings.max_threads = 1
    for key, val in options.items():
        if not hasattr(settings, key):
            raise ValueError(f"unknown Clarabel setting {key!r}")
        setattr(settings, key, val)
    kinds = {"nonneg": clarabel.NonnegativeConeT, "psd": clarabel.PSDTriangleConeT}
    solver = clarabel.DefaultSolver(sparse.csc_matrix((q.size, q.size)), q, a, b,
                                    [kinds[k](d) for k, d in cones], settings)
    sol = solver.solve()
    name = str(sol.status)
    status = _STATUS.get(name, f"solver error (Clarabel: {name})")
    x = np.asarray(sol.x) if status in ("optimal", "optimal_inaccurate") else None
    return status, x


def _cvxpy(q, a, b, cones, solver: str, options: dict) -> tuple[str, NDArray | None]:
    import cvxpy as cp

    x = cp.Variable(q.size)
    s = b - a @ x
    cons, k = [], 0
    for kind, d in cones:
        if kind == "nonneg":
            cons.append(s[k:k + d] >= 0)
            k += d
            continue
        n = d * (d + 1) // 2
        i, j, w = _svec_index(d)
        # Undo the svec weights and scatter into a symmetric matrix expression.
        lin = sparse.coo_matrix((1.0 / w, (i * d + j, np.arange(n))), shape=(d * d, n))
        upper = cp.reshape(lin @ s[k:k + n], (d, d), order="C")
        full = upper + upper.T - cp.diag(cp.diag(upper))
        cons.append((full + full.T) / 2 >> 0)
        k += n
    prob = cp.Problem(cp.Minimize(q @ x), cons)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="Solution may be inaccurate")
            prob.solve(solver=solver, **options)
    except cp.error.SolverError as exc:
        return f"solver error ({str(exc).split('.')[0]})", None
    status = str(prob.status)
    ok = status in ("optimal", "optimal_inaccurate") and x.value is not None
    return status, (np.asarray(x.value) if ok else None)
