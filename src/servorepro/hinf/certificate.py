"""Independent check of an LMI solution: the level its ``R`` and ``S`` actually certify.

An interior-point solver returns the projection LMI's ``(R, S, gamma)`` (Gahinet &
Apkarian 1994) with a status that may be ``optimal_inaccurate`` -- or ``optimal`` and still
wrong: the status only says that the solver's own stopping test passed. On this AMD EPYC
machine Clarabel ends the first solve of COMPleib REA3 at ``gamma = 30.30`` while no
controller achieves less than 74.25. :func:`verified_level` recomputes, in plain numpy and
without trusting the solver, the smallest level at which the returned ``R`` and ``S``
satisfy both projected bounded-real inequalities **strictly**, after the coupling condition
``[[R, I], [I, S]] >= 0`` has been restored by the least shift of ``S`` (or of ``R``).

By the projection lemma a controller of the plant's order exists at every level above
that value, so it is an **upper bound** on the optimal H∞ level that depends only on the
matrices ``R`` and ``S`` (up to the rounding of a symmetric eigenvalue decomposition, which
the strictness test allows for). A solve is *consistent* when this verified level does not
exceed the solver's own level by more than a tolerance; a minimiser far below the optimum
(REA3: verified level 135 for the claimed 30.30) is not.

The change-of-variables LMI of SGC97 contains the same two inequalities for its ``X`` and
``Y`` (projecting it on the kernels removes the controller variables), so the same check
applies to its minimiser with ``R = X``, ``S = Y``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import linalg

from servorepro.hinf.plant import Partition

__all__ = ["ProjectionData", "projection_data", "verified_level"]

_EPS = np.finfo(float).eps
# Strictness of an eigenvalue test: below -_STRICT eps |F| (the rounding of eigvalsh).
_STRICT = 64.0


@dataclass(frozen=True)
class ProjectionData:
    """The constant parts of the two projected bounded-real inequalities of a plant.

    ``F_R(R, g) = T_R^T (M_R(R) + K_R - g J_R) T_R`` on the stacked rows ``(x, z, w)`` with
    ``T_R = diag(N_R, I_w)``, ``N_R`` an orthonormal basis of the kernel of
    ``[B2^T D12^T]``; ``F_S(S, g)`` likewise on ``(x, w, z)`` with ``N_S`` the kernel of
    ``[C2 D21]``. ``t_r``/``t_s`` are ``None`` when the kernel is empty (no condition).
    """

    p: Partition
    t_r: NDArray | None
    t_s: NDArray | None
    k_r: NDArray
    k_s: NDArray
    j_r: NDArray
    j_s: NDArray


def projection_data(p: Partition) -> ProjectionData:
    """Kernel bases and constant blocks of the projection LMI of a plant (``D22 = 0``).

    Parameters
    ----------
    p : Partition
        Plant blocks from :func:`~servorepro.hinf.partition` (``n`` states, ``nw``
        disturbances, ``nz`` performance outputs).

    Returns
    -------
    ProjectionData
        ``t_r``: ``(n + nz + nw, k_r + nw)``, ``t_s``: ``(n + nw + nz, k_s + nz)`` (``k_r``,
        ``k_s`` the kernel dimensions) or ``None``; ``k_r``, ``j_r``: ``(n + nz + nw)``
        square; ``k_s``, ``j_s``: ``(n + nw + nz)`` square.
    """
    n, nw, nz = p.A.shape[0], p.B1.shape[1], p.C1.shape[0]
    nr = linalg.null_space(np.hstack([p.B2.T, p.D12.T]))
    ns = linalg.null_space(np.hstack([p.C2, p.D21]))
    t_r = linalg.block_diag(nr, np.eye(nw)) if nr.shape[1] else None
    t_s = linalg.block_diag(ns, np.eye(nz)) if ns.shape[1] else None
    k_r = np.zeros((n + nz + nw,) * 2)
    k_r[:n, n + nz:] = p.B1
    k_r[n:n + nz, n + nz:] = p.D11
    k_r = k_r + k_r.T
    k_s = np.zeros((n + nw + nz,) * 2)
    k_s[:n, n + nw:] = p.C1.T
    k_s[n:n + nw, n + nw:] = p.D11.T
    k_s = k_s + k_s.T
    j_r = np.diag(np.r_[np.zeros(n), np.ones(nz + nw)])
    j_s = np.diag(np.r_[np.zeros(n), np.ones(nw + nz)])
    return ProjectionData(p, t_r, t_s, k_r, k_s, j_r, j_s)


def _m_r(p: Partition, r: NDArray) -> NDArray:
    n, nw, nz = p.A.shape[0], p.B1.shape[1], p.C1.shape[0]
    m = np.zeros((n + nz + nw,) * 2)
    m[:n, :n] = p.A @ r + r @ p.A.T
    m[n:n + nz, :n] = p.C1 @ r
    m[:n, n:n + nz] = (p.C1 @ r).T
    return m


def _m_s(p: Partition, s: NDArray) -> NDArray:
    n, nw = p.A.shape[0], p.B1.shape[1]
    nz = p.C1.shape[0]
    m = np.zeros((n + nw + nz,) * 2)
    m[:n, :n] = p.A.T @ s + s @ p.A
    m[n:n + nw, :n] = p.B1.T @ s
    m[:n, n:n + nw] = s @ p.B1
    return m


def _min_level(t: NDArray | None, m0: NDArray, j: NDArray, start: float) -> float:
    """Smallest ``g >= 0`` with ``T^T (m0 - g j) T < 0`` strictly, relative accuracy 1e-12.

    ``inf`` if no level up to ``start * 2**200`` works. Monotone in ``g`` (``j >= 0``), so a
    doubling bracket and a bisection find it.
    """
    if t is None:
        return 0.0
    f0 = t.T @ m0 @ t
    e = t.T @ j @ t
    f0, e = (f0 + f0.T) / 2, (e + e.T) / 2

    def ok(g: float) -> bool:
        lam = np.linalg.eigvalsh(f0 - g * e)
        return bool(lam[-1] < -_STRICT * _EPS * max(1.0, float(np.abs(lam).max())))

    if ok(0.0):
        return 0.0
    hi = start
    for _ in range(200):
        if ok(hi):
            break
        hi *= 2.0
    else:
        return math.inf
    lo = 0.0
    while hi - lo > 1e-12 * hi:
        mid = 0.5 * (lo + hi)
        if ok(mid):
            hi = mid
        else:
            lo = mid
    return hi


def verified_level(data: ProjectionData, r: NDArray, s: NDArray,
                   start: float = 1.0) -> tuple[float, dict]:
    """Smallest level certified by ``R`` and ``S`` alone (an upper bound on the optimum).

    Parameters
    ----------
    data : ProjectionData
        From :func:`projection_data` of the plant (in the coordinates) the LMI was solved
        for.
    r, s : ndarray
        The solver's ``R`` and ``S`` (or ``X`` and ``Y``; symmetrised here).
    start : float, optional
        A first guess (the solver's level); the bisection brackets from it.

    Returns
    -------
    level : float
        ``inf`` when no level works (``R`` not positive definite, or the ``A``-blocks not
        negative definite on the kernels).
    info : dict
        ``{"coupling_shift": ..., "repaired": "S" | "R" | "none"}``: the multiple of the
        identity added to restore ``[[R, I], [I, S]] >= 0``, and to which matrix.

    Examples
    --------
    >>> import control as ct
    >>> from servorepro.hinf.plant import partition
    >>> P = ct.ss([[-1.0]], [[1.0, 1.0]], [[1.0], [0.0], [1.0]], [[0, 0], [0, 1], [1, 0]])
    >>> data = projection_data(partition(P, 1, 1))
    >>> level, _ = verified_level(data, [[1.0]], [[1.0]])
    >>> bool(level < 1.0)   # R = S = 1 certifies a level below 1
    True
    """
    p = data.p
    n = p.A.shape[0]
    r = np.asarray(r, float)
    s = np.asarray(s, float)
    r, s = (r + r.T) / 2, (s + s.T) / 2
    start = max(float(start), 1e-12) if math.isfinite(start) else 1.0
    best, best_info = math.inf, {"coupling_shift": math.nan, "repaired": "none"}
    # [[R, I], [I, S]] >= 0 iff R > 0 and S >= R^-1 (or S > 0 and R >= S^-1): shift the
    # second matrix by the least multiple of I that restores it, then find the level.
    for which in ("S", "R"):
        a, b = (r, s) if which == "S" else (s, r)
        try:
            if n and np.linalg.eigvalsh(a)[0] <= 0:
                continue
            gap = b - np.linalg.inv(a) if n else b
            deficit = -float(np.linalg.eigvalsh((gap + gap.T) / 2)[0]) if n else 0.0
        except np.linalg.LinAlgError:
            continue
        shift = 0.0
        if deficit > -_STRICT * _EPS * max(1.0, float(np.abs(b).max(initial=0.0))):
            shift = max(deficit, 0.0) * (1.0 + 1e-9) + _STRICT * _EPS * max(
                1.0, float(np.abs(b).max(initial=0.0)))
        b2 = b + shift * np.eye(n)
        rr, ss = (a, b2) if which == "S" else (b2, a)
        g = max(_min_level(data.t_r, _m_r(p, rr) + data.k_r, data.j_r, start),
                _min_level(data.t_s, _m_s(p, ss) + data.k_s, data.j_s, start))
        if g < best:
            best, best_info = g, {"coupling_shift": shift, "repaired": which if shift else
                                  "none"}
        if shift == 0.0:
            break
    return best, best_info
