"""Norm-preserving rescalings of a generalised plant for numerically robust synthesis.

Each transformation changes the plant's realisation or the units of ``u``, ``y`` and time,
but not the closed-loop H∞ norm achievable from ``w`` to ``z``: a controller designed for the
scaled plant is mapped back by the returned ``unscale`` function and achieves the same norm
on the original plant.

- :func:`normalise_io`: unit-norm columns of ``B2`` and rows of ``C2``
  (``u = Su u~``, ``y~ = Sy y``, so ``K = Su K~ Sy``);
- :func:`time_scale`: ``s = w0 s~`` (``A, B -> A/w0, B/w0``; ``K(s) = K~(s/w0)``);
- :func:`balance`: Gramian (square-root) balancing of a stable plant; a state
  transformation leaves ``K`` unchanged;
- :func:`balance_solution`: the same balancing with two positive definite matrices of a
  solved LMI (``R``, ``S`` of the projection LMI) in place of the Gramians: in the new
  coordinates both become the same diagonal matrix, which is what an interior-point solver
  handles best (unstable plants have no Gramians, but every solved LMI has ``R``, ``S``);
- :func:`schur_coordinates`: the orthogonal change to the real Schur form of ``A``
  (quasi-triangular ``A``, largely independent of the coordinates the plant came in);
- :func:`rotate_states`: a seeded random orthogonal change of state coordinates (same
  transfer function, same conditioning): a different numerical path through a solver, used
  by :func:`~servorepro.hinf.lmi_synthesis` as a retry and by the robustness tests as a
  stand-in for another CPU's rounding.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import control as ct
import numpy as np
from numpy.typing import NDArray
from scipy import linalg

from servorepro.hinf.plant import partition

__all__ = ["balance", "balance_solution", "normalise_io", "orthogonal_matrix",
           "rotate_states", "scale_plant", "schur_coordinates", "time_scale",
           "typical_frequency"]

Unscale = Callable[[ct.StateSpace], ct.StateSpace]


def _identity(k: ct.StateSpace) -> ct.StateSpace:
    return k


def normalise_io(plant: ct.StateSpace, nmeas: int,
                 ncon: int) -> tuple[ct.StateSpace, Unscale, dict]:
    """Scale controls and measurements so that ``B2`` has unit columns, ``C2`` unit rows.

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant, inputs ``[w; u]``, outputs ``[z; y]``.
    nmeas, ncon : int
        Number of measurements ``y`` and controls ``u`` (the last outputs and inputs).

    Returns
    -------
    scaled : control.StateSpace
        The plant with normalised control and measurement channels.
    unscale : callable
        Maps a controller of ``scaled`` to one of ``plant``.
    info : dict
        ``{"su": ..., "sy": ...}`` (the diagonal scalings).
    """
    p = partition(plant, nmeas, ncon)
    nb = np.linalg.norm(p.B2, axis=0)
    nc = np.linalg.norm(p.C2, axis=1)
    # Channels with no state coupling keep their units (scaling them is meaningless).
    su = np.where(nb > 0, 1.0 / np.where(nb > 0, nb, 1.0), 1.0)
    sy = np.where(nc > 0, 1.0 / np.where(nc > 0, nc, 1.0), 1.0)
    b = np.hstack([p.B1, p.B2 * su])
    c = np.vstack([p.C1, sy[:, None] * p.C2])
    d = np.block([[p.D11, p.D12 * su], [sy[:, None] * p.D21, sy[:, None] * p.D22 * su]])

    def unscale(k: ct.StateSpace) -> ct.StateSpace:
        return ct.ss(k.A, np.asarray(k.B) * sy, su[:, None] * np.asarray(k.C),
                     su[:, None] * np.asarray(k.D) * sy)

    return ct.ss(p.A, b, c, d), unscale, {"su": su, "sy": sy}


def typical_frequency(a: NDArray) -> float:
    """Geometric mean of the eigenvalue magnitudes of ``a`` within 1/100 of the largest.

    Parameters
    ----------
    a : ndarray, shape (n, n)
        A state matrix.

    Returns
    -------
    float
        The typical frequency [rad per time unit of ``a``]; 1 for a zero or empty matrix.
    """
    if a.size == 0:
        return 1.0
    mag = np.abs(np.linalg.eigvals(a))
    # Ignore near-integrators: a mode 100x slower than the fastest would set the time unit.
    mag = mag[mag >= 1e-2 * float(mag.max())]
    return float(np.exp(np.mean(np.log(mag)))) if mag.size else 1.0


def time_scale(plant: ct.StateSpace, w0: float | None = None, *, symmetric: bool = False
               ) -> tuple[ct.StateSpace, Unscale, dict]:
    """Rescale time by ``w0`` (rad/s): the scaled plant is ``P~(s~) = P(w0 s~)``.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous-time generalised plant.
    w0 : float, optional
        Default :func:`typical_frequency` of ``A``.
    symmetric : bool, optional
        Realise ``P~`` as ``(A/w0, B/sqrt(w0), C/sqrt(w0), D)`` instead of
        ``(A/w0, B/w0, C, D)``: the same transfer function in states scaled by
        ``sqrt(w0)``, which changes the relative size of the LMI variables and so how an
        interior-point solver fares on plants that cannot be Gramian-balanced.

    Returns
    -------
    scaled : control.StateSpace
        The plant in the time unit ``1/w0``.
    unscale : callable
        Maps a controller of ``scaled`` to one of ``plant``.
    info : dict
        ``{"w0": w0, "time_split": "symmetric" | "B"}`` (where the time scale went).

    Raises
    ------
    ValueError
        If ``w0`` is not finite and > 0.
    """
    w0 = typical_frequency(np.asarray(plant.A, float)) if w0 is None else float(w0)
    if not (np.isfinite(w0) and w0 > 0):
        raise ValueError(f"w0 must be finite and > 0, got {w0}")

    def unscale(k: ct.StateSpace) -> ct.StateSpace:
        return ct.ss(w0 * np.asarray(k.A), w0 * np.asarray(k.B), k.C, k.D)

    kb, kc = (math.sqrt(w0), math.sqrt(w0)) if symmetric else (w0, 1.0)
    scaled = ct.ss(np.asarray(plant.A) / w0, np.asarray(plant.B) / kb,
                   np.asarray(plant.C) / kc, plant.D)
    return scaled, unscale, {"w0": w0, "time_split": "symmetric" if symmetric else "B"}


def _balancing(p: NDArray, q: NDArray, reg: float = 0.0
               ) -> tuple[NDArray, NDArray, NDArray]:
    """``T`` with ``T p T^T = T^-T q T^-1 = diag(sigma)`` for positive definite ``p``, ``q``
    (square-root method, each first regularised by ``reg`` times its trace); returns
    ``T``, ``T^-1`` and ``sigma``."""
    n = p.shape[0]
    p = (p + p.T) / 2 + reg * np.trace(p) * np.eye(n)
    q = (q + q.T) / 2 + reg * np.trace(q) * np.eye(n)
    lp = linalg.cholesky(p, lower=True)
    lq = linalg.cholesky(q, lower=True)
    u, s, vt = linalg.svd(lq.T @ lp)
    t = (s ** -0.5)[:, None] * (u.T @ lq.T)
    ti = lp @ vt.T * (s ** -0.5)[None, :]
    return t, ti, s


def _transform(plant: ct.StateSpace, t: NDArray, ti: NDArray) -> ct.StateSpace:
    a, b, c = (np.asarray(m, float) for m in (plant.A, plant.B, plant.C))
    return ct.ss(t @ a @ ti, t @ b, c @ ti, plant.D)


def balance(plant: ct.StateSpace, max_cond: float = 1e4
            ) -> tuple[ct.StateSpace, Unscale, dict]:
    """Gramian (square-root) balancing of a stable plant's realisation.

    Non-minimal plants have singular Gramians; they are regularised by ``1e-12`` of their
    trace. The realisation is left unchanged when the plant is unstable (no Gramians) or the
    balancing transformation's condition number exceeds ``max_cond`` (nearly uncontrollable
    or unobservable modes, where balancing makes the LMI worse: ROC.jl's Gsyn3 case). Diagonal
    balancing is not used: it moved the LMI optimum of COMPleib AC4 47 % up.

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant (any channel partition: only the states change).
    max_cond : float, optional
        Largest accepted condition number of the balancing transformation.

    Returns
    -------
    scaled : control.StateSpace
        The plant in the balancing state coordinates.
    unscale : callable
        The identity (state transformations do not change the controller).
    info : dict
        ``{"balance": "gramian" | "none", "cond_T": ...}``.
    """
    a, b, c = (np.asarray(m, float) for m in (plant.A, plant.B, plant.C))
    n = a.shape[0]
    cond = 1.0
    if n and np.max(np.linalg.eigvals(a).real) < 0:
        try:
            wc = linalg.solve_continuous_lyapunov(a, -b @ b.T)
            wo = linalg.solve_continuous_lyapunov(a.T, -c.T @ c)
            t, ti, _ = _balancing(wc, wo, reg=1e-12)
            cond = float(np.linalg.cond(t))
            if np.isfinite(cond) and cond <= max_cond:
                return _transform(plant, t, ti), _identity, {"balance": "gramian",
                                                             "cond_T": cond}
        except (linalg.LinAlgError, ValueError):
            cond = np.inf
    return plant, _identity, {"balance": "none", "cond_T": cond}


def balance_solution(plant: ct.StateSpace, r: NDArray, s: NDArray
                     ) -> tuple[ct.StateSpace, Unscale, dict]:
    """State transformation that balances two LMI solution matrices.

    For the projection LMI (``A R + R A^T ...``, ``A^T S + S A ...``) the variables
    transform as ``R -> T R T^T`` and ``S -> T^-T S T^-1``; this ``T`` makes both equal to
    ``diag(sigma)``, so a re-solve in the new coordinates starts from a well-scaled
    solution (the conditioning of ``R`` and ``S`` drops to ``cond(R S)^(1/2)``).

    Parameters
    ----------
    plant : control.StateSpace
        The plant (``n`` states) in the coordinates ``r`` and ``s`` were solved for.
    r, s : ndarray, shape (n, n)
        Symmetric positive definite LMI solution matrices.

    Returns
    -------
    balanced : control.StateSpace
        ``(T A T^-1, T B, C T^-1, D)``.
    unscale : callable
        The identity.
    info : dict
        ``{"T": ..., "sigma": ..., "cond_T": ...}`` with ``T R T^T = diag(sigma)``.

    Raises
    ------
    ValueError
        If ``r`` or ``s`` is not a positive definite ``n x n`` matrix (``n`` the plant order).
    """
    n = plant.nstates
    r, s = np.asarray(r, float), np.asarray(s, float)
    if r.shape != (n, n) or s.shape != (n, n):
        raise ValueError(f"r and s must be {n}x{n}; got {r.shape} and {s.shape}")
    try:
        t, ti, sigma = _balancing(r, s)
    except linalg.LinAlgError as exc:
        raise ValueError(f"r and s must be positive definite ({exc})") from None
    return _transform(plant, t, ti), _identity, {"T": t, "sigma": sigma,
                                                 "cond_T": float(np.linalg.cond(t))}


def orthogonal_matrix(n: int, seed: int) -> NDArray:
    """Haar-distributed random orthogonal ``n x n`` matrix from ``numpy.random.default_rng``.

    QR factorisation of a Gaussian matrix with the signs of ``R``'s diagonal moved into
    ``Q`` (so the distribution is uniform); the same ``seed`` gives the same matrix on every
    machine up to the rounding of the QR factorisation.

    Parameters
    ----------
    n : int
        Dimension.
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    ndarray, shape (n, n)
        An orthogonal matrix (``Q Q^T = I``), the same for the same ``seed``.
    """
    if n == 0:
        return np.zeros((0, 0))
    g = np.random.default_rng(seed).standard_normal((n, n))
    q, r = np.linalg.qr(g)
    return q * np.where(np.diag(r) < 0, -1.0, 1.0)[None, :]


def rotate_states(plant: ct.StateSpace, seed: int
                  ) -> tuple[ct.StateSpace, Unscale, dict]:
    """Orthogonal change of state coordinates ``x~ = Q x`` by :func:`orthogonal_matrix`.

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant.
    seed : int
        Seed of the rotation.

    Returns
    -------
    rotated : control.StateSpace
        ``(Q A Q^T, Q B, C Q^T, D)``: the same transfer function and, ``Q`` being
        orthogonal, the same conditioning of every matrix; only the rounding differs.
    unscale : callable
        The identity (a state transformation does not change the controller).
    info : dict
        ``{"rotation_seed": seed}``.
    """
    q = orthogonal_matrix(plant.nstates, seed)
    return _transform(plant, q, q.T), _identity, {"rotation_seed": seed}


def schur_coordinates(plant: ct.StateSpace) -> tuple[ct.StateSpace, Unscale, dict]:
    """Orthogonal change of state coordinates to the real Schur form of ``A``.

    ``A = U T U^T`` with ``T`` quasi-upper-triangular (eigenvalues ordered as LAPACK's
    ``dgees`` returns them); whatever orthogonal coordinates the plant was given in, the
    realisation ``(T, U^T B, C U, D)`` is the same up to rounding, the signs of ``U``'s
    columns and a rotation within each 2 x 2 block of a complex pair.

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant.

    Returns
    -------
    transformed : control.StateSpace
        ``(U^T A U, U^T B, C U, D)`` with ``U^T A U`` in real Schur form.
    unscale : callable
        The identity.
    info : dict
        ``{"coordinates": "schur"}``.
    """
    a = np.asarray(plant.A, float)
    if a.size == 0:
        return plant, _identity, {"coordinates": "schur"}
    _, u = linalg.schur(a, output="real")
    return _transform(plant, u.T, u), _identity, {"coordinates": "schur"}


def scale_plant(plant: ct.StateSpace, nmeas: int, ncon: int, *, io: bool = True,
                time: bool = True, gramian: bool = True, symmetric_time: bool = False
                ) -> tuple[ct.StateSpace, Unscale, dict]:
    """Apply :func:`normalise_io`, :func:`time_scale` and :func:`balance` in that order.

    Parameters
    ----------
    plant : control.StateSpace
        Generalised plant.
    nmeas, ncon : int
        Control-channel sizes.
    io, time, gramian : bool, optional
        Switch the individual steps.
    symmetric_time : bool, optional
        Passed to :func:`time_scale` as ``symmetric``.

    Returns
    -------
    scaled : control.StateSpace
        The scaled plant (same channel partition).
    unscale : callable
        Maps a controller designed for ``scaled`` to one for ``plant``.
    info : dict
        The parameters of every step applied.

    Examples
    --------
    >>> import control as ct
    >>> P = ct.ss([[-100.0]], [[1.0, 50.0]], [[1.0], [0.0], [2.0]], [[0, 0], [0, 1], [1, 0]])
    >>> Ps, unscale, info = scale_plant(P, 1, 1)
    >>> round(info["w0"], 6)
    100.0
    """
    steps: list[Unscale] = []
    info: dict = {}
    cur = plant
    if io:
        cur, f, i = normalise_io(cur, nmeas, ncon)
        steps.append(f)
        info.update(i)
    if time:
        cur, f, i = time_scale(cur, symmetric=symmetric_time)
        steps.append(f)
        info.update(i)
    if gramian:
        cur, f, i = balance(cur)
        steps.append(f)
        info.update(i)

    def unscale(k: ct.StateSpace) -> ct.StateSpace:
        for f in reversed(steps):
            k = f(k)
        return k

    return cur, unscale, info
