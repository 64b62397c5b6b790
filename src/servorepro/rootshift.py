"""Iterative root shifting of a polynomial with affine parameters (Hinozaki, NAL TM-80, 1966).

The characteristic polynomial is monic with coefficients affine in ``P`` real parameters::

    f(x; K) = x^n + sum_{i=1..n} C_i(K) x^(n-i),   C_i(K) = D[i-1, 0] + sum_t D[i-1, t] K_t

and its roots are written ``x = -alpha_i`` so that ``C_i(K) = e_i(alpha)`` (elementary
symmetric polynomials). One root component is pushed by prescribed increments; the
parameters and a chosen set of other root components are solved from the linearisation
of ``C(K) = e(alpha)`` (eq. 1.5 for real roots, 2.4/2.5 for complex ones); the remaining
components stay fixed. Each step is therefore a Newton step on the coefficient-matching
equations with one component prescribed.

Unknowns are addressed by *components* of the real vector
``theta = [K_1..K_P, Re alpha_1..Re alpha_n, Im alpha_1..Im alpha_n]`` (the paper's
appendix numbering). For a real-root problem the imaginary components are absent and the
equations are the ``n`` real coefficient equations; for a complex one there are ``2n``
real equations (real and imaginary parts).

:func:`shift_roots` runs the method and returns the full iteration history;
:func:`place_root_least_squares` is a modern alternative (trust-region least squares on the
full nonlinear root-placement system) used to compare basins of convergence.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import least_squares


class RootShiftError(RuntimeError):
    """The linearised system of a step is singular; ``step`` is the failing step."""

    step: int | None = None


@dataclass(frozen=True)
class AffinePolynomial:
    """Monic polynomial whose coefficients are affine in the parameters ``K``.

    ``D`` has shape ``(n, P + 1)``: column 0 holds the constant parts ``D_i0`` of
    ``C_1..C_n``, column ``t`` the sensitivities ``D_it = dC_i/dK_t``.
    """

    D: np.ndarray

    def __post_init__(self) -> None:
        D = np.asarray(self.D, dtype=float)
        if D.ndim != 2 or D.shape[1] < 2:
            raise ValueError(f"D must have shape (n, P+1) with P >= 1, got {D.shape}")
        object.__setattr__(self, "D", D)

    @property
    def degree(self) -> int:
        return self.D.shape[0]

    @property
    def n_params(self) -> int:
        return self.D.shape[1] - 1

    def coefficients(self, K: ArrayLike) -> np.ndarray:
        """``[1, C_1, ..., C_n]`` (highest power first, as ``numpy.roots`` expects)."""
        K = np.asarray(K, dtype=float)
        return np.concatenate(([1.0], self.D[:, 0] + self.D[:, 1:] @ K))

    def __call__(self, x: ArrayLike, K: ArrayLike) -> np.ndarray:
        return np.polyval(self.coefficients(K), x)

    def roots(self, K: ArrayLike) -> np.ndarray:
        return np.roots(self.coefficients(K))


def elementary_symmetric(alpha: ArrayLike) -> np.ndarray:
    """``[e_1, ..., e_n]`` of ``alpha``: the coefficients of ``prod(x + alpha_i)``."""
    return np.poly(-np.asarray(alpha))[1:]


def elementary_symmetric_jacobian(alpha: ArrayLike) -> np.ndarray:
    """``J[i, k] = d e_{i+1} / d alpha_k = e_i(alpha without alpha_k)`` (``e_0 = 1``)."""
    alpha = np.asarray(alpha)
    n = alpha.size
    J = np.zeros((n, n), dtype=alpha.dtype)
    for k in range(n):
        J[:, k] = np.concatenate(([1.0], elementary_symmetric(np.delete(alpha, k))))
    return J


@dataclass(frozen=True)
class Increment:
    """One prescribed increment of the shifted component; ``choose_sign`` is the ± variant."""

    magnitude: float
    choose_sign: bool = False

    @classmethod
    def parse(cls, value: float | str) -> Increment:
        """``0.01`` / ``"1e-2"`` (fixed sign) or ``"±1e-2"`` / ``"+-1e-2"`` (sign chosen)."""
        if isinstance(value, int | float):
            return cls(float(value))
        text = str(value).strip().replace(" ", "")
        for prefix in ("±", "+-", "+/-"):
            if text.startswith(prefix):
                return cls(float(text[len(prefix):]), choose_sign=True)
        try:
            return cls(float(text))
        except ValueError as exc:
            raise ValueError(f"increment {value!r}: expected a number or '±<number>'") from exc


@dataclass
class RootShiftHistory:
    """Iteration history of :func:`shift_roots`; index 0 is the initial guess.

    ``alpha[j]``, ``K[j]`` are the values after step ``j``; ``correction[j]`` the solved
    changes of the unknown components at step ``j`` (NaN at j = 0); ``delta[j]`` the
    prescribed increment used; ``g[j, i] = f(-alpha_i; K)`` at ``(alpha[j], K[j])``
    (the paper's ``_{j-1}g_i``); ``sign_scores[j]`` the max correction magnitude
    (A_max, B_max) of the ± trial steps (NaN when the sign was fixed).
    """

    poly: AffinePolynomial
    shifted: int
    unknowns: list[int]
    complex_roots: bool
    alpha: np.ndarray
    K: np.ndarray
    delta: np.ndarray
    correction: np.ndarray
    g: np.ndarray
    sign_scores: np.ndarray
    labels: list[str] = field(default_factory=list)

    @property
    def iterations(self) -> np.ndarray:
        return np.arange(self.alpha.shape[0])

    @property
    def final_roots(self) -> np.ndarray:
        """Roots ``x = -alpha`` of the last iterate."""
        return -self.alpha[-1]

    def max_residual(self, j: int = -1) -> float:
        return float(np.max(np.abs(self.g[j])))

    def max_correction(self, j: int = -1) -> float:
        return float(np.max(np.abs(self.correction[j])))

    def step_condition_numbers(self) -> np.ndarray:
        """Condition number of the step system at each iterate (near-singular steps)."""
        return np.array([
            np.linalg.cond(_linear_system(self.poly, K, a, self.complex_roots)[1][:, self.unknowns])
            for K, a in zip(self.K, self.alpha, strict=True)])

    def polynomial_roots(self, j: int = -1) -> np.ndarray:
        """Roots of ``f(x; K[j])`` by ``numpy.roots`` (the independent cross-check)."""
        return self.poly.roots(self.K[j])


def component_labels(n_params: int, degree: int) -> list[str]:
    return ([f"K{t + 1}" for t in range(n_params)]
            + [f"Re a{i + 1}" for i in range(degree)] + [f"Im a{i + 1}" for i in range(degree)])


def _theta(K: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    return np.concatenate((K, alpha.real, alpha.imag))


def _split(theta: np.ndarray, P: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    return theta[:P], theta[P:P + n] + 1j * theta[P + n:]


def _linear_system(poly: AffinePolynomial, K: np.ndarray, alpha: np.ndarray,
                   complex_roots: bool) -> tuple[np.ndarray, np.ndarray]:
    """Residual ``r = C(K) - e(alpha)`` and its Jacobian in ``theta``, as real arrays."""
    P = poly.n_params
    r = poly.D[:, 0] + poly.D[:, 1:] @ K - elementary_symmetric(alpha)
    Je = elementary_symmetric_jacobian(alpha)
    # d r / d Re(alpha_k) = -de/dalpha_k ; d r / d Im(alpha_k) = -j de/dalpha_k
    J = np.hstack((poly.D[:, 1:].astype(complex), -Je, -1j * Je))
    if complex_roots:
        return np.concatenate((r.real, r.imag)), np.vstack((J.real, J.imag))
    n = poly.degree
    return r.real, J.real[:, :P + n]


def _solve_step(poly: AffinePolynomial, K: np.ndarray, alpha: np.ndarray, shifted: int,
                unknowns: Sequence[int], delta: float, complex_roots: bool,
                solver: str = "solve") -> np.ndarray:
    """Solve the linearised equations for the unknown components; return d(theta)."""
    r, J = _linear_system(poly, K, alpha, complex_roots)
    A = J[:, list(unknowns)]
    rhs = -r - J[:, shifted] * delta
    if solver == "lstsq":
        x = np.linalg.lstsq(A, rhs, rcond=None)[0]
    else:
        try:
            x = np.linalg.solve(A, rhs)
        except np.linalg.LinAlgError as exc:
            raise RootShiftError(
                f"singular step system (K={K}, alpha={alpha}, unknowns={list(unknowns)}); "
                "solver='lstsq' takes the minimum-norm step instead") from exc
    dtheta = np.zeros(J.shape[1])
    dtheta[list(unknowns)] = x
    dtheta[shifted] += delta
    return dtheta


def _apply(K: np.ndarray, alpha: np.ndarray, dtheta: np.ndarray,
           complex_roots: bool) -> tuple[np.ndarray, np.ndarray]:
    P, n = K.size, alpha.size
    theta = _theta(K, alpha)
    theta[:dtheta.size] += dtheta
    K_new, alpha_new = _split(theta, P, n)
    return K_new, (alpha_new if complex_roots else alpha_new.real.astype(complex))


def _step(poly: AffinePolynomial, K: np.ndarray, alpha: np.ndarray, shifted: int,
          unknowns: list[int], inc: Increment, complex_roots: bool, solver: str
          ) -> tuple[np.ndarray, np.ndarray, float, np.ndarray, tuple[float, float]]:
    """One iteration; for the ± variant, both signs are tried and scored."""
    P = poly.n_params
    if not (inc.choose_sign and inc.magnitude != 0.0):
        dtheta = _solve_step(poly, K, alpha, shifted, unknowns, inc.magnitude, complex_roots,
                             solver)
        return (*_apply(K, alpha, dtheta, complex_roots), inc.magnitude, dtheta,
                (np.nan, np.nan))
    trial = {}
    for sign in (+1.0, -1.0):
        d = _solve_step(poly, K, alpha, shifted, unknowns, sign * inc.magnitude,
                        complex_roots, solver)
        K_t, a_t = _apply(K, alpha, d, complex_roots)
        # The correction term of eq. 2.8 (delta_T = 0) at the trial point.
        follow = _solve_step(poly, K_t, a_t, shifted, unknowns, 0.0, complex_roots, solver)
        root_unknowns = [u for u in unknowns if u >= P]
        trial[sign] = (float(np.max(np.abs(follow[root_unknowns]))), d)
    sign = +1.0 if trial[+1.0][0] <= trial[-1.0][0] else -1.0
    dtheta = trial[sign][1]
    return (*_apply(K, alpha, dtheta, complex_roots), sign * inc.magnitude, dtheta,
            (trial[+1.0][0], trial[-1.0][0]))


def shift_roots(poly: AffinePolynomial, alpha0: ArrayLike, K0: ArrayLike, shifted: int,
                unknowns: Sequence[int], increments: Sequence[float | str | Increment],
                complex_roots: bool | None = None, solver: str = "solve"
                ) -> RootShiftHistory:
    """Run the iterative root-shifting method.

    Parameters
    ----------
    poly : AffinePolynomial
        The polynomial ``f(x; K)`` of degree ``n`` with ``P`` parameters.
    alpha0 : array_like, length n
        Initial root guesses in the paper's sign convention (roots are ``-alpha``); real or
        complex.
    K0 : array_like, length P
        Initial parameter values.
    shifted : int
        Index into ``theta = [K, Re alpha, Im alpha]`` of the component pushed by the
        increments (e.g. ``P + 2`` is ``Re alpha_3``).
    unknowns : sequence of int
        Indices into ``theta`` of the components solved at each step; their number must
        equal the number of real equations (``n`` for real roots, ``2n`` for complex).
        Every other component is held fixed.
    increments : sequence
        One prescribed increment per step (its length is the number of steps): numbers, or
        strings ``"±1e-2"`` for the sign-selection variant (d)-(f), which tries both signs
        and keeps the one whose following correction term (second term of eq. 2.8) has the
        smaller maximum magnitude over the unknown root components.
    complex_roots : bool, optional
        Treat roots as complex (2n real equations). Default: True if ``alpha0`` is complex.
    solver : {"solve", "lstsq"}
        ``"solve"`` (the paper's Cramer's rule, by LU) raises :class:`RootShiftError` on a
        singular step; ``"lstsq"`` takes the minimum-norm least-squares step.
    """
    if solver not in ("solve", "lstsq"):
        raise ValueError(f"solver={solver!r}: allowed values are 'solve', 'lstsq'")
    P, n = poly.n_params, poly.degree
    alpha = np.asarray(alpha0, dtype=complex)
    K = np.asarray(K0, dtype=float).copy()
    if alpha.shape != (n,) or K.shape != (P,):
        raise ValueError(f"alpha0 must have length n={n} and K0 length P={P}; got "
                         f"{alpha.shape} and {K.shape}")
    if complex_roots is None:
        complex_roots = bool(np.any(np.asarray(alpha0).imag != 0)) \
            if np.iscomplexobj(alpha0) else False
    n_theta = P + 2 * n if complex_roots else P + n
    n_eq = 2 * n if complex_roots else n
    unknowns = [int(u) for u in unknowns]
    if len(unknowns) != n_eq or len(set(unknowns)) != n_eq:
        raise ValueError(f"need {n_eq} distinct unknown components, got {unknowns}")
    if not 0 <= shifted < n_theta or shifted in unknowns \
            or any(not 0 <= u < n_theta for u in unknowns):
        raise ValueError(f"component indices must be in 0..{n_theta - 1} and the shifted "
                         f"component ({shifted}) must not be an unknown")
    steps = [inc if isinstance(inc, Increment) else Increment.parse(inc) for inc in increments]

    alphas, Ks, deltas, corrections, scores = [alpha], [K], [np.nan], [], [(np.nan, np.nan)]
    corrections.append(np.full(n_eq, np.nan))
    for step, inc in enumerate(steps, start=1):
        try:
            K_new, alpha_new, delta, dtheta, score = _step(
                poly, K, alpha, shifted, unknowns, inc, complex_roots, solver)
        except RootShiftError as exc:
            exc.step = step
            raise
        K, alpha = K_new, alpha_new
        alphas.append(alpha)
        Ks.append(K)
        deltas.append(delta)
        corrections.append(dtheta[unknowns])
        scores.append(score)
    alpha_arr = np.array(alphas)
    K_arr = np.array(Ks)
    g = np.array([poly(-a, k) for a, k in zip(alpha_arr, K_arr, strict=True)])
    return RootShiftHistory(
        poly=poly, shifted=shifted, unknowns=unknowns, complex_roots=complex_roots,
        alpha=alpha_arr if complex_roots else alpha_arr.real, K=K_arr,
        delta=np.array(deltas), correction=np.array(corrections), g=g,
        sign_scores=np.array(scores),
        labels=component_labels(P, n))


@dataclass(frozen=True)
class PlacementResult:
    K: np.ndarray
    alpha: np.ndarray
    converged: bool
    nfev: int
    cost: float
    status: int


def place_root_least_squares(poly: AffinePolynomial, alpha_target: float, target: int,
                             alpha0: ArrayLike, K0: ArrayLike, tol: float = 1e-12,
                             residual_tol: float = 1e-10) -> PlacementResult:
    """Place real root ``-alpha_target`` (index ``target``) by solving the full system.

    Unknowns are ``K`` and the other real roots; the equations ``C(K) = e(alpha)`` are
    solved by ``scipy.optimize.least_squares`` (trust region reflective) from the same
    initial guess the iterative method uses. ``converged`` requires a coefficient residual
    below ``residual_tol``.
    """
    P, n = poly.n_params, poly.degree
    others = [i for i in range(n) if i != target]
    if len(others) + P < n:
        raise ValueError("fewer unknowns than equations")

    def unpack(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        alpha = np.empty(n)
        alpha[target] = alpha_target
        alpha[others] = z[P:]
        return z[:P], alpha

    def residual(z: np.ndarray) -> np.ndarray:
        K, alpha = unpack(z)
        return poly.D[:, 0] + poly.D[:, 1:] @ K - elementary_symmetric(alpha)

    alpha0 = np.asarray(alpha0, dtype=float)
    z0 = np.concatenate((np.asarray(K0, dtype=float), alpha0[others]))
    sol = least_squares(residual, z0, xtol=tol, ftol=tol, gtol=tol, method="trf")
    K, alpha = unpack(sol.x)
    res = float(np.max(np.abs(residual(sol.x))))
    return PlacementResult(K=K, alpha=alpha, converged=bool(res < residual_tol),
                           nfev=int(sol.nfev), cost=res, status=int(sol.status))
