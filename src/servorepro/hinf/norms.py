"""H∞ norm of a continuous- or discrete-time LTI system (Bruinsma–Steinbuch).

The H∞ norm of a stable system ``G(s) = C (sI - A)^{-1} B + D`` is
``sup_w sigma_max(G(jw))``. :func:`hinf_norm_peak` implements the quadratically convergent
level-set algorithm of Bruinsma & Steinbuch (1990), an improvement of Boyd, Balakrishnan &
Kabamba (1989): ``gamma`` is a singular value of ``G(jw)`` exactly when ``jw`` is an
eigenvalue of the Hamiltonian ``H(gamma)``, so each iteration raises the lower bound to the
largest ``sigma_max`` at the midpoints of the intervals where ``sigma_max > gamma``, and stops
when ``H((1 + 2 rtol) gamma)`` has no imaginary eigenvalue. It is independent of slycot's
``ab13dd`` (a different implementation of the same idea, used in the tests as a cross-check)
and of the dense frequency sweep :func:`sigma_max_grid`.

Discrete-time systems are mapped to continuous time by the bilinear (Cayley) transform,
which maps the unit circle onto the imaginary axis and so preserves the H∞ norm exactly.
"""

from __future__ import annotations

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import linalg

__all__ = ["hinf_norm", "hinf_norm_peak", "is_stable", "sigma_max_grid", "spectral_abscissa"]


def _abcd(sys: ct.StateSpace) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    if not isinstance(sys, ct.StateSpace):
        raise ValueError(f"sys must be a control.StateSpace, got {type(sys).__name__}")
    return (np.asarray(sys.A, float), np.asarray(sys.B, float),
            np.asarray(sys.C, float), np.asarray(sys.D, float))


def spectral_abscissa(sys: ct.StateSpace) -> float:
    """Largest real part of the poles (``-inf`` for a static gain); continuous time only.

    Parameters
    ----------
    sys : control.StateSpace
        A continuous-time system.

    Returns
    -------
    float
        ``max Re(eig(A))`` [1/s, in the system's time unit].
    """
    a = np.asarray(sys.A, float)
    return float(np.max(np.linalg.eigvals(a).real)) if a.size else -np.inf


def is_stable(sys: ct.StateSpace) -> bool:
    """Whether every pole is in the open left half plane (continuous) or unit disc (discrete).

    Parameters
    ----------
    sys : control.StateSpace
        The system; ``sys.dt`` selects the stability region.

    Returns
    -------
    bool
        True if every pole is strictly inside the stability region.
    """
    a = np.asarray(sys.A, float)
    if a.size == 0:
        return True
    eig = np.linalg.eigvals(a)
    if sys.isdtime():
        return bool(np.max(np.abs(eig)) < 1.0)
    return bool(np.max(eig.real) < 0.0)


def _to_continuous(a, b, c, d):
    # Cayley transform z = (1 + s)/(1 - s); requires no pole at z = -1 (true when stable).
    n = a.shape[0]
    ipa = np.eye(n) + a
    m = np.linalg.solve(ipa, np.eye(n))
    ac = m @ (a - np.eye(n))
    bc = np.sqrt(2.0) * m @ b
    cc = np.sqrt(2.0) * c @ m
    dc = d - c @ m @ b
    return ac, bc, cc, dc


# Frequencies per batched solve: bounds the temporary (chunk, n, n) complex stack.
_CHUNK = 256


def _response(a: NDArray, b: NDArray, c: NDArray, d: NDArray, s: NDArray) -> NDArray:
    """``C (s I - A)^{-1} B + D`` at every complex point of ``s``, one batched solve.

    Parameters
    ----------
    a, b, c, d : ndarray
        State-space matrices, shapes ``(n, n)``, ``(n, m)``, ``(p, n)``, ``(p, m)``.
    s : ndarray, shape (k,)
        Complex evaluation points (``j w`` in rad/s, or ``e^{j w dt}``).

    Returns
    -------
    ndarray, shape (k, p, m)
        The complex frequency response.

    Raises
    ------
    numpy.linalg.LinAlgError
        If ``s I - A`` is numerically singular at one of the points.
    """
    n = a.shape[0]
    if n == 0:
        return np.broadcast_to(d.astype(complex), (len(s), *d.shape))
    # The same elementwise operations and the same LAPACK solve per point as a loop over
    # the points: the stacked results are identical to the per-point ones.
    m = s[:, None, None] * np.eye(n) - a
    return d + c @ np.linalg.solve(m, b)


def _singular_values(a: NDArray, b: NDArray, c: NDArray, d: NDArray, s: NDArray) -> NDArray:
    """Singular values of the response at each point of ``s``, in decreasing order.

    Parameters
    ----------
    a, b, c, d : ndarray
        State-space matrices, shapes ``(n, n)``, ``(n, m)``, ``(p, n)``, ``(p, m)``.
    s : ndarray, shape (k,)
        Complex evaluation points.

    Returns
    -------
    ndarray, shape (k, min(p, m))
        A row of ``nan`` where ``s I - A`` is numerically singular.
    """
    out = np.empty((len(s), min(d.shape)))
    for lo in range(0, len(s), _CHUNK):
        chunk = s[lo:lo + _CHUNK]
        try:
            out[lo:lo + len(chunk)] = np.linalg.svd(_response(a, b, c, d, chunk),
                                                    compute_uv=False)
        except np.linalg.LinAlgError:
            # One singular point fails the whole batch: evaluate this chunk point by point.
            for i, si in enumerate(chunk, start=lo):
                try:
                    out[i] = np.linalg.svd(_response(a, b, c, d, np.array([si]))[0],
                                           compute_uv=False)
                except np.linalg.LinAlgError:
                    out[i] = np.nan
    return out


def _sigma_at(a: NDArray, b: NDArray, c: NDArray, d: NDArray, s: NDArray) -> NDArray:
    """Largest singular value of the response at each point of ``s``.

    Parameters
    ----------
    a, b, c, d : ndarray
        State-space matrices.
    s : ndarray, shape (k,)
        Complex evaluation points.

    Returns
    -------
    ndarray, shape (k,)
        ``sigma_max`` at each point (0 for an empty response); ``nan`` where ``s I - A``
        is numerically singular.
    """
    sv = _singular_values(a, b, c, d, s)
    return sv[:, 0] if sv.shape[1] else np.zeros(len(s))


def _freqresp_sigma(a: NDArray, b: NDArray, c: NDArray, d: NDArray,
                    omegas: NDArray) -> NDArray:
    """Largest singular value of ``C (jw I - A)^{-1} B + D`` at each ``w``.

    Parameters
    ----------
    a, b, c, d : ndarray
        State-space matrices of a continuous-time system.
    omegas : ndarray, shape (k,)
        Frequencies [rad/s].

    Returns
    -------
    ndarray, shape (k,)
        ``sigma_max(G(jw))``; ``nan`` where ``jw I - A`` is numerically singular (a stable
        pole within rounding of the axis, e.g. a near-integrator next to a pole at -1e9);
        callers skip those points.
    """
    return _sigma_at(a, b, c, d, 1j * np.asarray(omegas, float))


def sigma_max_grid(sys: ct.StateSpace, omega: ArrayLike) -> NDArray:
    """``sigma_max(G(jw))`` (continuous) or ``sigma_max(G(e^{jw dt}))`` on a frequency grid.

    Parameters
    ----------
    sys : control.StateSpace
        The system.
    omega : array_like
        Frequencies in rad/s.

    Returns
    -------
    ndarray, shape (len(omega),)
        The largest singular value at each frequency; ``nan`` where the frequency is
        numerically a pole (``jw I - A`` or ``e^{jw dt} I - A`` singular).
    """
    a, b, c, d = _abcd(sys)
    omega = np.atleast_1d(np.asarray(omega, float))
    if sys.isdtime(strict=True):
        return _sigma_at(a, b, c, d, np.exp(1j * omega * sys.dt))
    return _freqresp_sigma(a, b, c, d, omega)


def _hamiltonian_crossings(a, b, c, d, gamma: float, tol: float) -> NDArray:
    """Nonnegative frequencies where ``gamma`` may be a singular value of ``G(jw)``: the
    imaginary parts of the (numerically) imaginary eigenvalues of the Hamiltonian.

    On badly scaled loops (``|H|`` of 1e12, e.g. a controller pole at 1e8 rad/s on a
    plant at 1 rad/s) the eigenvalues are accurate only to about ``1e-3`` relative, so
    the frequencies are candidates, not exact crossings; the caller only uses them as
    probes of ``sigma_max`` (every lower bound it keeps is an evaluated ``sigma_max``).
    """
    nu, ny = b.shape[1], c.shape[0]
    r = d.T @ d - gamma**2 * np.eye(nu)
    s = d @ d.T - gamma**2 * np.eye(ny)
    rinv_dt = np.linalg.solve(r, d.T)
    h = np.block([
        [a - b @ rinv_dt @ c, -gamma * b @ np.linalg.solve(r, b.T)],
        [gamma * c.T @ np.linalg.solve(s, c), -a.T + c.T @ d @ np.linalg.solve(r, b.T)],
    ])
    eig = linalg.eigvals(h)
    # Candidates: real part small relative to the eigenvalue, or at rounding level of H.
    floor = 1e3 * np.finfo(float).eps * max(1.0, float(np.linalg.norm(h, 1)))
    cand = eig[(np.abs(eig.real) <= np.maximum(tol * np.abs(eig), floor)) & (eig.imag >= 0)]
    return np.unique(np.abs(cand.imag))


def hinf_norm_peak(sys: ct.StateSpace, rtol: float = 1e-8,
                   maxiter: int = 100) -> tuple[float, float]:
    """H∞ norm and a peak frequency of a stable LTI system.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous- or discrete-time system.
    rtol : float, optional
        Relative accuracy of the returned norm (the true norm lies in
        ``[norm, norm (1 + 2 rtol)]`` up to the eigenvalue accuracy).
    maxiter : int, optional
        Iteration limit of the level-set loop (it converges in a few iterations).

    Returns
    -------
    norm : float
        The H∞ norm; ``inf`` for an unstable system.
    omega_peak : float
        A frequency (rad/s) where ``sigma_max`` attains ``norm`` (``inf`` if unstable; for a
        discrete system in rad/s of the sampling period ``dt``).

    Raises
    ------
    ValueError
        If ``rtol`` is not in ``(0, 0.1]``.
    RuntimeError
        If the iteration does not converge in ``maxiter`` steps.
    """
    if not 0.0 < rtol <= 0.1:
        raise ValueError(f"rtol must be in (0, 0.1], got {rtol}")
    a, b, c, d = _abcd(sys)
    if not is_stable(sys):
        return np.inf, np.inf
    dt = sys.dt if sys.isdtime() else None
    if dt is not None and a.size:
        a, b, c, d = _to_continuous(a, b, c, d)
    if a.size == 0 or b.size == 0 or c.size == 0:
        return float(np.linalg.norm(d, 2)) if d.size else 0.0, 0.0

    # Balancing improves the accuracy of the Hamiltonian eigenvalues of badly scaled models.
    _, (sca, perm) = linalg.matrix_balance(a, permute=False, separate=True)
    a = a * (1.0 / sca)[:, None] * sca[None, :]
    b = b / sca[:, None]
    c = c * sca[None, :]

    poles = np.linalg.eigvals(a)
    # Initial lower bound (Bruinsma-Steinbuch use G(0) and the least damped pole): here
    # G(0), G(j|p|) and G(j Im p) at every pole, and a coarse log grid over the pole range.
    # The extra points cost O(n) solves and keep the iteration from missing a peak that
    # the Hamiltonian eigenvalues cannot resolve on badly scaled loops (poles from -1e-9 to
    # -1e9, e.g. control.hinfsyn's controller on ROC.jl's Gsyn3 case).
    mag = np.abs(poles)
    cand = [0.0, *mag, *np.abs(poles.imag)]
    pos = mag[mag > 0]
    if pos.size:
        # Three decades below the slowest pole: low-frequency plateaus can peak there
        # (COMPleib HE6's loop: 1.6e-7 above the plateau at 2.5e-5 rad/s).
        cand.extend(np.logspace(np.log10(pos.min()) - 3, np.log10(pos.max()) + 1, 60))
    cand = np.unique(np.asarray(cand, float))
    sig = np.nan_to_num(_freqresp_sigma(a, b, c, d, cand), nan=0.0)
    k = int(np.argmax(sig))
    lower, w_peak = float(sig[k]), float(cand[k])
    lower = max(lower, float(np.linalg.norm(d, 2)))
    if lower == 0.0:
        return 0.0, 0.0
    for _ in range(maxiter):
        gamma = (1.0 + 2.0 * rtol) * lower
        w = _hamiltonian_crossings(a, b, c, d, gamma, tol=1e-6)
        if len(w) == 0:
            break
        # sigma_max exceeds gamma only between consecutive crossings; 0 covers [-w1, w1].
        # The candidates themselves are probed too: where they are inaccurate, the
        # interval above gamma may lie around one of them rather than between two.
        probes = np.concatenate([[0.0], (w[:-1] + w[1:]) / 2, w])
        sig = np.nan_to_num(_freqresp_sigma(a, b, c, d, probes), nan=0.0)
        k = int(np.argmax(sig))
        if sig[k] <= gamma:
            # Near-imaginary eigenvalues that are not crossings: gamma is an upper bound.
            break
        lower, w_peak = float(sig[k]), float(probes[k])
    else:
        raise RuntimeError(f"hinf_norm: level-set iteration did not converge in {maxiter} "
                           f"steps (n={a.shape[0]}, last lower bound {lower})")
    if dt is not None:
        # Undo the Cayley map s = j tan(theta/2) -> theta = 2 arctan(w).
        w_peak = 2.0 * np.arctan(w_peak) / dt
    return lower, w_peak


def hinf_norm(sys: ct.StateSpace, rtol: float = 1e-8) -> float:
    """H∞ norm of an LTI system, ``inf`` if it is unstable.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous- or discrete-time system.
    rtol : float, optional
        Relative accuracy (see :func:`hinf_norm_peak`).

    Returns
    -------
    float
        The H∞ norm (peak gain, in the system's units); ``inf`` if unstable.

    Examples
    --------
    >>> import control as ct
    >>> round(hinf_norm(ct.ss(ct.tf([1], [1, 0.2, 1]))), 6)
    5.025189
    """
    return hinf_norm_peak(sys, rtol=rtol)[0]
