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

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import least_squares, linear_sum_assignment


class RootShiftError(RuntimeError):
    """The linearised system of a step is singular; ``step`` is the failing step."""

    step: int | None = None


class RootShiftDivergence(RootShiftError):
    """The iteration moves away from every root set (see :meth:`RootShiftHistory.divergence_step`);
    ``step`` is the step from which it diverges."""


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
        """Degree ``n`` of the polynomial (number of roots)."""
        return self.D.shape[0]

    @property
    def n_params(self) -> int:
        """Number ``P`` of affine parameters ``K``."""
        return self.D.shape[1] - 1

    def coefficients(self, K: ArrayLike) -> np.ndarray:
        """Coefficients of ``f(x; K)``.

        Parameters
        ----------
        K : array_like, length P
            Parameter values (their units are set by the columns of ``D``).

        Returns
        -------
        numpy.ndarray, length n + 1
            ``[1, C_1, ..., C_n]`` (highest power first, as ``numpy.roots`` expects);
            ``C_i`` in the unit of ``x`` to the power ``i``.
        """
        K = np.asarray(K, dtype=float)
        return np.concatenate(([1.0], self.D[:, 0] + self.D[:, 1:] @ K))

    def __call__(self, x: ArrayLike, K: ArrayLike) -> np.ndarray:
        """Value of ``f(x; K)``.

        Parameters
        ----------
        x : array_like
            Points of evaluation, real or complex (unit of the roots).
        K : array_like, length P
            Parameter values.

        Returns
        -------
        numpy.ndarray, shape of ``x``
            ``f(x; K)`` in the unit of the constant coefficient ``C_n`` (``x`` to the n).
        """
        return np.polyval(self.coefficients(K), x)

    def roots(self, K: ArrayLike) -> np.ndarray:
        """Roots of ``f(x; K)`` by ``numpy.roots`` (complex where needed; unit of ``x``).

        Parameters
        ----------
        K : array_like, length P
            Parameter values.

        Returns
        -------
        numpy.ndarray, length n
        """
        return np.roots(self.coefficients(K))


def elementary_symmetric(alpha: ArrayLike) -> np.ndarray:
    """Elementary symmetric polynomials of the roots, for one set or a stack of sets.

    Parameters
    ----------
    alpha : array_like, shape (..., n)
        Root magnitudes in the paper's sign convention (roots are ``-alpha``); real or
        complex, any unit.

    Returns
    -------
    numpy.ndarray, shape (..., n)
        ``[e_1, ..., e_n]``: the coefficients of ``prod(x + alpha_i)`` below the leading 1
        (``e_i`` in the unit of ``alpha`` to the power ``i``).
    """
    alpha = np.asarray(alpha)
    if np.iscomplexobj(alpha) and alpha.shape[-1] > 0:
        # numpy.poly's complex convolution; the iterations of a complex-root problem reach
        # exactly singular steps (example 2), so their rounding is kept as it is.
        flat = alpha.reshape(-1, alpha.shape[-1])
        return np.array([np.poly(-a)[1:] for a in flat]).reshape(alpha.shape)
    n = alpha.shape[-1]
    e = np.zeros((*alpha.shape[:-1], n + 1))
    e[..., 0] = 1.0
    # Multiply by (x + alpha_k) one factor at a time: the operations of numpy.poly, so the
    # result is the same to the last bit, for a whole stack of root sets at once.
    for k in range(n):
        e[..., 1:k + 2] = e[..., 1:k + 2] + e[..., 0:k + 1] * alpha[..., k:k + 1]
    return e[..., 1:]


def elementary_symmetric_jacobian(alpha: ArrayLike) -> np.ndarray:
    """Derivatives of the elementary symmetric polynomials with respect to the roots.

    Parameters
    ----------
    alpha : array_like, shape (..., n)
        Root magnitudes (roots are ``-alpha``), real or complex.

    Returns
    -------
    numpy.ndarray, shape (..., n, n)
        ``J[..., i, k] = d e_{i+1} / d alpha_k = e_i(alpha without alpha_k)``
        (``e_0 = 1``).
    """
    alpha = np.asarray(alpha)
    n = alpha.shape[-1]
    J = np.zeros((*alpha.shape, n), dtype=np.result_type(alpha, float))
    J[..., 0, :] = 1.0
    for k in range(n):
        J[..., 1:, k] = elementary_symmetric(np.delete(alpha, k, axis=-1))
    return J


@dataclass(frozen=True)
class Increment:
    """One prescribed increment of the shifted component; ``choose_sign`` is the ± variant."""

    magnitude: float
    choose_sign: bool = False

    @classmethod
    def parse(cls, value: float | str) -> Increment:
        """Read one increment of a schedule.

        Parameters
        ----------
        value : float or str
            ``0.01`` / ``"1e-2"`` (fixed sign) or ``"±1e-2"`` / ``"+-1e-2"`` /
            ``"+/-1e-2"`` (sign chosen per step), in the unit of the shifted component.

        Returns
        -------
        Increment

        Raises
        ------
        ValueError
            When ``value`` is neither a number nor ``±<number>``.
        """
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
        """Iteration numbers ``j = 0..`` (0: the initial guess), one per iterate."""
        return np.arange(self.alpha.shape[0])

    @property
    def final_roots(self) -> np.ndarray:
        """Roots ``x = -alpha`` of the last iterate (unit of the roots), length n."""
        return -self.alpha[-1]

    def max_residual(self, j: int = -1) -> float:
        """Largest residual of iterate ``j``.

        Parameters
        ----------
        j : int
            Iterate index (0: the initial guess; -1: the last).

        Returns
        -------
        float
            ``max_i |g_i|`` in the unit of the coefficient ``C_n``.
        """
        return float(np.max(np.abs(self.g[j])))

    def max_correction(self, j: int = -1) -> float:
        """Largest solved correction of step ``j``.

        Parameters
        ----------
        j : int
            Step index (1-based; -1: the last step; 0 gives NaN, no step).

        Returns
        -------
        float
            Largest magnitude of the corrections of the unknown components (their units:
            those of ``K`` and of the roots).
        """
        return float(np.max(np.abs(self.correction[j])))

    def step_condition_numbers(self) -> np.ndarray:
        """Condition number of the step system at each iterate.

        Returns
        -------
        numpy.ndarray, one per iterate
            2-norm condition number (dimensionless) of the linearised system in the
            unknown components; a very large value marks a near-singular step.
        """
        return np.array([
            np.linalg.cond(_linear_system(self.poly, K, a, self.complex_roots)[1][:, self.unknowns])
            for K, a in zip(self.K, self.alpha, strict=True)])

    def polynomial_roots(self, j: int = -1) -> np.ndarray:
        """Roots of ``f(x; K[j])`` by ``numpy.roots`` (the independent cross-check).

        Parameters
        ----------
        j : int
            Iterate index (-1: the last).

        Returns
        -------
        numpy.ndarray, length n
            Roots ``x`` (unit of the roots), complex where needed.
        """
        return self.poly.roots(self.K[j])

    def root_mismatch(self, j: int = -1) -> float:
        """Distance between the iterate's roots and those of its polynomial.

        Parameters
        ----------
        j : int
            Iterate index (-1: the last).

        Returns
        -------
        float
            Max distance between ``-alpha[j]`` and ``numpy.roots`` of ``f(x; K[j])``,
            both sorted (unit of ``x``).
        """
        ours = np.sort_complex(-np.asarray(self.alpha[j], dtype=complex))
        ref = np.sort_complex(self.polynomial_roots(j).astype(complex))
        return float(np.max(np.abs(ours - ref)))

    def first_constant_iteration(self, tol: float) -> int:
        """First iterate from which the roots stay at their final values.

        Parameters
        ----------
        tol : float
            Largest allowed distance from the final iterate, max over the roots (unit of
            ``alpha``).

        Returns
        -------
        int
            First ``j`` from which every later iterate stays within ``tol``.
        """
        dev = np.max(np.abs(self.alpha - self.alpha[-1]), axis=1)
        later_max = np.maximum.accumulate(dev[::-1])[::-1]
        return int(np.argmax(later_max <= tol))

    def max_rise_factor(self, floor: float) -> tuple[float, int]:
        """Largest step-to-step ratio of ``max_i |g_i|`` and the number of rises.

        Parameters
        ----------
        floor : float
            Steps that end at or below it are left out (unit of ``g``; e.g. the float64
            noise level).

        Returns
        -------
        (float, int)
            The largest ratio ``max|g|_(j+1) / max|g|_j`` (dimensionless) and the number of
            ratios above 1; ``(0.0, 0)`` when no step ends above the floor.
        """
        g = np.max(np.abs(self.g), axis=1)
        ratios = [g[k + 1] / g[k] for k in range(g.size - 1) if g[k + 1] > floor]
        rises = sum(r > 1.0 for r in ratios)
        return (max(ratios) if ratios else 0.0), rises

    def rises_not_undone(self) -> list[tuple[int, int]]:
        """Rises of a residual ``|g_i|`` that the following step does not undo.

        A rise at step ``j`` (``|g_i|_j > |g_i|_(j-1)``) is undone when the next step takes
        ``|g_i|`` below its level before the rise (``|g_i|_(j+1) < |g_i|_(j-1)``); a rise at
        the last step is left standing. Rises that end at or below
        :meth:`residual_floor` (rounding of evaluating ``f`` itself) are not counted.
        Each residual ``g_i`` is followed separately.

        Returns
        -------
        list of (int, int)
            ``(i, j)`` for each rise left standing: residual index ``i`` (0-based) and the
            step ``j`` of the rise (1-based, as in :attr:`iterations`).
        """
        g = np.abs(self.g)
        floor = self.residual_floor()
        standing = []
        last = g.shape[0] - 1
        for i in range(g.shape[1]):
            for j in range(1, last + 1):
                if g[j, i] <= g[j - 1, i] or g[j, i] <= floor[j]:
                    continue
                if j == last or not g[j + 1, i] < g[j - 1, i]:
                    standing.append((i, j))
        return standing

    def rises(self) -> list[tuple[int, int, float]]:
        """Every rise of a residual ``|g_i|`` above :meth:`residual_floor`.

        Returns
        -------
        list of (int, int, float)
            ``(i, j, factor)``: residual index ``i`` (0-based), step ``j`` (1-based) and
            the rise factor ``|g_i|_j / |g_i|_(j-1)`` (dimensionless, > 1).
        """
        g = np.abs(self.g)
        floor = self.residual_floor()
        return [(i, j, float(g[j, i] / g[j - 1, i]) if g[j - 1, i] > 0 else np.inf)
                for i in range(g.shape[1]) for j in range(1, g.shape[0])
                if g[j, i] > g[j - 1, i] and g[j, i] > floor[j]]

    def residual_floor(self) -> np.ndarray:
        """Rounding bound of ``max_i |g_i|`` at each iterate (same unit as ``g``).

        ``8 n eps max_i sum_k |C_k| |alpha_i|^(n-k)``: a residual below it is the rounding
        of evaluating ``f(-alpha_i; K)`` itself, not a distance from a root.

        Returns
        -------
        numpy.ndarray, one per iterate
            The bound, in the unit of ``g`` (that of ``C_n``).
        """
        n = self.poly.degree
        floor = [np.max(np.polyval(np.abs(self.poly.coefficients(K)), np.abs(a)))
                 for K, a in zip(self.K, self.alpha, strict=True)]
        return 8.0 * n * np.finfo(float).eps * np.array(floor)

    def divergence_step(self) -> int | None:
        """First step of a divergence of the iteration, or None when it does not diverge.

        The iteration diverges at the first step whose iterate is not finite; and it ends
        diverging when its last step raised ``max_i |g_i|`` above the previous step's and
        above the initial guess's value (beyond :meth:`residual_floor`): each step is a
        Newton step on ``C(K) = e(alpha)``, which reduces the residual inside its region
        of contraction (eq. 2.9), so a run that ends above its start and still rising is
        moving away from every root set. The step returned is then the first of that
        final uninterrupted rise. Runs that do not converge within their steps but are
        still approaching a root set (cases (b), (c) of example 1) do not diverge.

        Returns
        -------
        int or None
            Step index ``j`` (1-based, as in :attr:`iterations`).
        """
        finite = np.all(np.isfinite(self.alpha), axis=1) & np.all(np.isfinite(self.K), axis=1)
        if not np.all(finite):
            return int(np.argmin(finite))
        g = np.max(np.abs(self.g), axis=1)
        floor = self.residual_floor()
        if g.size < 2 or not (g[-1] > g[-2] and g[-1] > g[0] and g[-1] > floor[-1]):
            return None
        first = g.size - 1
        while first > 1 and g[first - 1] > g[first - 2]:
            first -= 1
        return first


def component_labels(n_params: int, degree: int) -> list[str]:
    """Names of the components of ``theta``.

    Parameters
    ----------
    n_params : int
        Number ``P`` of parameters.
    degree : int
        Degree ``n`` of the polynomial.

    Returns
    -------
    list of str
        ``K1..KP, Re a1..Re an, Im a1..Im an`` (length ``P + 2n``).
    """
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


def _check_components(P: int, n: int, shifted: int, unknowns: Sequence[int],
                      complex_roots: bool) -> list[int]:
    """The unknown component indices as ints, after checking them against ``theta``."""
    n_theta = P + 2 * n if complex_roots else P + n
    n_eq = 2 * n if complex_roots else n
    unknowns = [int(u) for u in unknowns]
    if len(unknowns) != n_eq or len(set(unknowns)) != n_eq:
        raise ValueError(f"need {n_eq} distinct unknown components, got {unknowns}")
    if not 0 <= shifted < n_theta or shifted in unknowns \
            or any(not 0 <= u < n_theta for u in unknowns):
        raise ValueError(f"component indices must be in 0..{n_theta - 1} and the shifted "
                         f"component ({shifted}) must not be an unknown")
    return unknowns


def _increments(increments: Sequence[float | str | Increment]) -> list[Increment]:
    return [inc if isinstance(inc, Increment) else Increment.parse(inc) for inc in increments]


def shift_roots(poly: AffinePolynomial, alpha0: ArrayLike, K0: ArrayLike, shifted: int,
                unknowns: Sequence[int], increments: Sequence[float | str | Increment],
                complex_roots: bool | None = None, solver: str = "solve",
                check_divergence: bool = True) -> RootShiftHistory:
    """Run the iterative root-shifting method.

    Parameters
    ----------
    poly : AffinePolynomial
        The polynomial ``f(x; K)`` of degree ``n`` with ``P`` parameters.
    alpha0 : array_like, length n
        Initial root guesses in the paper's sign convention (roots are ``-alpha``); real or
        complex, in the unit of ``x``.
    K0 : array_like, length P
        Initial parameter values (the unit of each ``K_t`` is set by ``D``).
    shifted : int
        Index into ``theta = [K, Re alpha, Im alpha]`` of the component pushed by the
        increments (e.g. ``P + 2`` is ``Re alpha_3``).
    unknowns : sequence of int
        Indices into ``theta`` of the components solved at each step; their number must
        equal the number of real equations (``n`` for real roots, ``2n`` for complex).
        Every other component is held fixed.
    increments : sequence
        One prescribed increment per step (its length is the number of steps), in the unit
        of the shifted component: numbers, or strings ``"±1e-2"`` for the sign-selection
        variant (d)-(f), which tries both signs and keeps the one whose following
        correction term (second term of eq. 2.8) has the smaller maximum magnitude over
        the unknown root components.
    complex_roots : bool, optional
        Treat roots as complex (2n real equations). Default: True if ``alpha0`` is complex.
    solver : {"solve", "lstsq"}
        ``"solve"`` (the paper's Cramer's rule, by LU) raises :class:`RootShiftError` on a
        singular step; ``"lstsq"`` takes the minimum-norm least-squares step.
    check_divergence : bool, optional
        Raise :class:`RootShiftDivergence` when the run diverges
        (:meth:`RootShiftHistory.divergence_step`); default True. With False the history
        is returned as computed (used to map basins of convergence).

    Returns
    -------
    RootShiftHistory
        Every iterate, increment, correction and residual, from the initial guess on.

    Raises
    ------
    ValueError
        For inconsistent shapes, component indices or increments.
    RootShiftError
        On a singular step system with ``solver="solve"``.
    RootShiftDivergence
        When the iteration diverges (with ``check_divergence``).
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
    unknowns = _check_components(P, n, shifted, unknowns, complex_roots)
    steps = _increments(increments)

    alphas, Ks, deltas, corrections, scores = [alpha], [K], [np.nan], [], [(np.nan, np.nan)]
    corrections.append(np.full(len(unknowns), np.nan))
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
    with np.errstate(over="ignore", invalid="ignore"):
        g = np.array([poly(-a, k) for a, k in zip(alpha_arr, K_arr, strict=True)])
    history = RootShiftHistory(
        poly=poly, shifted=shifted, unknowns=unknowns, complex_roots=complex_roots,
        alpha=alpha_arr if complex_roots else alpha_arr.real, K=K_arr,
        delta=np.array(deltas), correction=np.array(corrections), g=g,
        sign_scores=np.array(scores),
        labels=component_labels(P, n))
    if check_divergence:
        _raise_if_diverging(history, alpha0, K0, increments)
    return history


def _raise_if_diverging(history: RootShiftHistory, alpha0: ArrayLike, K0: ArrayLike,
                        increments: Sequence[float | str | Increment]) -> None:
    step = history.divergence_step()
    if step is None:
        return
    g = np.max(np.abs(history.g), axis=1)
    J = g.size - 1
    if np.all(np.isfinite(history.alpha[step])) and np.all(np.isfinite(history.K[step])):
        how = (f"max |g_i| rose at every step from step {step} to step {J}, to {g[-1]:.3g} "
               f"(initial guess {g[0]:.3g})")
    else:
        how = f"the iterate of step {step} is not finite"
    shown = [inc if isinstance(inc, str | Increment) else float(inc) for inc in increments]
    exc = RootShiftDivergence(
        f"root shifting diverges ({J} steps): {how}; alpha0={np.asarray(alpha0).tolist()}, "
        f"K0={np.asarray(K0).tolist()}, increments={shown}; last iterate "
        f"alpha={history.alpha[-1].tolist()}, K={history.K[-1].tolist()}. Smaller increments "
        "or an initial guess nearer a root set (smaller |g_i| at the guess) may converge")
    exc.step = step
    raise exc


@dataclass(frozen=True)
class BatchShiftResult:
    """Final iterates of :func:`shift_roots_batch`, one row per initial guess.

    Attributes
    ----------
    alpha : numpy.ndarray, shape (N, n)
        Final root magnitudes (roots ``-alpha``); NaN where a step system was singular.
    K : numpy.ndarray, shape (N, P)
        Final parameters; NaN where singular.
    max_residual : numpy.ndarray, shape (N,)
        ``max_i |f(-alpha_i; K)|`` at the final iterate; NaN where singular.
    singular : numpy.ndarray of bool, shape (N,)
        A step system was exactly singular (the run stopped there).
    diverged : numpy.ndarray of bool, shape (N,)
        The run diverges by the rule of :meth:`RootShiftHistory.divergence_step` (an
        iterate not finite, or the last step raising ``max_i |g_i|`` above the previous
        and the initial value beyond the rounding floor).
    """

    alpha: np.ndarray
    K: np.ndarray
    max_residual: np.ndarray
    singular: np.ndarray
    diverged: np.ndarray


def shift_roots_batch(poly: AffinePolynomial, alpha0: ArrayLike, K0: ArrayLike, shifted: int,
                      unknowns: Sequence[int], increments: Sequence[float | str | Increment]
                      ) -> BatchShiftResult:
    """Run the real-root method from many initial guesses at once (basins of convergence).

    Every guess takes the steps of :func:`shift_roots` (``solver="solve"``, fixed-sign
    increments, ``check_divergence=False``), all guesses advanced together with stacked
    numpy operations; a guess whose step system is singular is stopped and marked. The
    final iterates equal :func:`shift_roots`'s row by row (to the last bit for ``P = 1``;
    for ``P > 1`` up to the summation order of ``D K``).

    Parameters
    ----------
    poly : AffinePolynomial
        Degree ``n``, ``P`` parameters.
    alpha0 : array_like, shape (N, n)
        Real initial root guesses (roots ``-alpha``), one row per run.
    K0 : array_like, length P
        Initial parameters, common to every run.
    shifted, unknowns : int, sequence of int
        Components of ``theta = [K, alpha]`` as in :func:`shift_roots` (real roots).
    increments : sequence of float
        The prescribed increments of the shifted component, one per step; the ``±``
        sign-selection variant is not supported here.

    Returns
    -------
    BatchShiftResult
        Final iterates, residuals, and the singular and diverged runs (not raised).
    """
    P, n = poly.n_params, poly.degree
    alpha0 = np.asarray(alpha0, dtype=float)
    K0 = np.asarray(K0, dtype=float)
    if alpha0.ndim != 2 or alpha0.shape[1] != n or K0.shape != (P,):
        raise ValueError(f"alpha0 must have shape (N, n={n}) and K0 length P={P}; got "
                         f"{alpha0.shape} and {K0.shape}")
    unknowns = _check_components(P, n, shifted, unknowns, complex_roots=False)
    steps = _increments(increments)
    if any(inc.choose_sign for inc in steps):
        raise ValueError("shift_roots_batch takes fixed-sign increments only; "
                         "use shift_roots for the ± variant")
    theta = np.hstack((np.broadcast_to(K0, (alpha0.shape[0], P)), alpha0))
    singular = np.zeros(alpha0.shape[0], dtype=bool)
    with np.errstate(over="ignore", invalid="ignore"):
        g = [_max_residual_batch(poly, theta)]
        not_finite = ~np.all(np.isfinite(theta), axis=1)
        for inc in steps:
            rows = np.flatnonzero(~singular)
            r, J = _linear_system_batch(poly, theta[rows])
            x, solved = _solve_batch(J[:, :, unknowns], -r - J[:, :, shifted] * inc.magnitude)
            dtheta = np.zeros((rows.size, P + n))
            dtheta[:, unknowns] = x
            dtheta[:, shifted] += inc.magnitude
            theta[rows[solved]] += dtheta[solved]
            singular[rows[~solved]] = True
            not_finite |= ~np.all(np.isfinite(theta), axis=1)
            g.append(_max_residual_batch(poly, theta))
        theta[singular] = np.nan
        g[-1][singular] = np.nan
        K, alpha = theta[:, :P], theta[:, P:]
        floor = 8.0 * n * np.finfo(float).eps * np.max(_horner(
            np.abs(np.hstack((np.ones((K.shape[0], 1)), _coefficients_batch(poly, K)))),
            np.abs(alpha)), axis=1)
        rising = (g[-1] > g[-2]) & (g[-1] > g[0]) & (g[-1] > floor) if steps else False
    return BatchShiftResult(alpha=alpha, K=K, max_residual=g[-1], singular=singular,
                            diverged=~singular & (not_finite | rising))


def _horner(coefficients: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Row-wise ``numpy.polyval``: ``coefficients`` (N, n+1) at points ``x`` (N, m)."""
    y = np.zeros_like(x)
    for c in coefficients.T:
        y = y * x + c[:, None]
    return y


def _max_residual_batch(poly: AffinePolynomial, theta: np.ndarray) -> np.ndarray:
    """``max_i |f(-alpha_i; K)|`` for stacked ``theta = [K, alpha]`` rows."""
    P = poly.n_params
    K, alpha = theta[:, :P], theta[:, P:]
    coefficients = np.hstack((np.ones((theta.shape[0], 1)), _coefficients_batch(poly, K)))
    return np.max(np.abs(_horner(coefficients, -alpha)), axis=1)


def _coefficients_batch(poly: AffinePolynomial, K: np.ndarray) -> np.ndarray:
    """``C(K)`` for a stack of parameter rows ``K`` (N, P): shape (N, n)."""
    return poly.D[:, 0] + K @ poly.D[:, 1:].T


def _linear_system_batch(poly: AffinePolynomial, theta: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Real-root :func:`_linear_system` for stacked ``theta = [K, alpha]`` rows."""
    P = poly.n_params
    K, alpha = theta[:, :P], theta[:, P:]
    r = _coefficients_batch(poly, K) - elementary_symmetric(alpha)
    D = np.broadcast_to(poly.D[:, 1:], (theta.shape[0], *poly.D[:, 1:].shape))
    return r, np.concatenate((D, -elementary_symmetric_jacobian(alpha)), axis=2)


def _solve_batch(A: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Solve stacked systems ``A x = b``; ``solved`` is False where ``A`` is singular."""
    try:
        return np.linalg.solve(A, b[..., None])[..., 0], np.ones(b.shape[0], dtype=bool)
    except np.linalg.LinAlgError:
        pass
    x = np.full(b.shape, np.nan)
    solved = np.ones(b.shape[0], dtype=bool)
    for i in range(b.shape[0]):
        try:
            x[i] = np.linalg.solve(A[i], b[i])
        except np.linalg.LinAlgError:
            solved[i] = False
    return x, solved


@dataclass(frozen=True)
class PlacementResult:
    """Outcome of :func:`place_root_least_squares` (``cost``: max coefficient residual)."""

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
    initial guess the iterative method uses. The Jacobian is the forward difference of
    ``least_squares``' default ``jac="2-point"``, its evaluations stacked into one call
    (:func:`forward_difference_jacobian`); the iterations are those of the default.

    Parameters
    ----------
    poly : AffinePolynomial
    alpha_target : float
        Required magnitude of the placed root (unit of ``x``).
    target : int
        Root index (0-based) of the placed root.
    alpha0 : array_like, length n
        Initial real root guesses (the entry ``target`` is ignored).
    K0 : array_like, length P
        Initial parameters.
    tol : float, optional
        ``xtol``, ``ftol`` and ``gtol`` of ``least_squares`` (relative).
    residual_tol : float, optional
        ``converged`` requires ``max_i |C_i(K) - e_i(alpha)|`` below it (unit of the
        coefficients).

    Returns
    -------
    PlacementResult
        Final ``K`` and roots, the verdict, function evaluations, the max coefficient
        residual (``cost``) and the solver status.
    """
    P, n = poly.n_params, poly.degree
    others = [i for i in range(n) if i != target]
    if len(others) + P < n:
        raise ValueError("fewer unknowns than equations")

    D = poly.D.tolist()

    def residual_rows(z: np.ndarray) -> np.ndarray:
        return _placement_residuals(D, alpha_target, target, z)

    def residual(z: np.ndarray) -> np.ndarray:
        return residual_rows(z[None, :])[0]

    def jacobian(z: np.ndarray) -> np.ndarray:
        return forward_difference_jacobian(residual_rows, z)

    alpha0 = np.asarray(alpha0, dtype=float)
    z0 = np.concatenate((np.asarray(K0, dtype=float), alpha0[others]))
    sol = least_squares(residual, z0, jac=jacobian, xtol=tol, ftol=tol, gtol=tol,
                        method="trf")
    K, alpha = sol.x[:P], np.empty(n)
    alpha[target] = alpha_target
    alpha[others] = sol.x[P:]
    res = float(np.max(np.abs(residual(sol.x))))
    return PlacementResult(K=K, alpha=alpha, converged=bool(res < residual_tol),
                           nfev=int(sol.nfev), cost=res, status=int(sol.status))


def _placement_residuals(D: list[list[float]], alpha_target: float, target: int,
                         points: np.ndarray) -> np.ndarray:
    """``C(K) - e(alpha)`` at stacked points ``[K, the other roots]``, shape (N, P + n - 1).

    Row by row on Python floats: ``C_i = D_i0 + (K_1 D_i1 + K_2 D_i2 + ...)`` summed in
    order and :func:`elementary_symmetric`'s operations in its order (the same numbers).
    A row's value does not depend on the other rows, so a finite difference of stacked
    evaluations is that of the one-point function.
    """
    P = len(D[0]) - 1
    out = []
    for z in points.tolist():
        alpha = z[P:]
        alpha.insert(target, alpha_target)
        e = [1.0] + [0.0] * len(alpha)
        for k, a in enumerate(alpha):   # multiply by (x + alpha_k), as numpy.poly
            e[1:k + 2] = [e[j] + e[j - 1] * a for j in range(1, k + 2)]
        row = []
        for d, e_i in zip(D, e[1:], strict=True):
            sensitivity = z[0] * d[1]
            for t in range(1, P):
                sensitivity = sensitivity + z[t] * d[t + 1]
            row.append(d[0] + sensitivity - e_i)
        out.append(row)
    return np.array(out)


_FORWARD_STEP = np.finfo(np.float64).eps ** 0.5


def forward_difference_jacobian(fun_rows: Callable[[np.ndarray], np.ndarray],
                                x: ArrayLike) -> np.ndarray:
    """Forward-difference Jacobian with all the evaluations in one stacked call.

    Component ``j`` is stepped by ``h_j = sqrt(eps) max(1, |x_j|)``, signed as ``x_j``
    (positive at 0), and the difference is divided by the step actually taken,
    ``(x_j + h_j) - x_j``: the rule of ``scipy.optimize.least_squares``' default
    ``jac="2-point"``, so for a function whose rows are evaluated independently the
    result is that Jacobian to the last bit (and ``least_squares`` takes the same steps).

    Parameters
    ----------
    fun_rows : callable
        Maps stacked points, shape (N, m), to stacked values, shape (N, k); row ``i``
        of the result may depend on row ``i`` of the input only.
    x : array_like, length m
        Point of evaluation (any unit).

    Returns
    -------
    numpy.ndarray, shape (k, m)
        ``d fun_j / d x_l`` (unit of ``fun`` per unit of ``x``).
    """
    x = np.asarray(x, dtype=float)
    h = _FORWARD_STEP * ((x >= 0).astype(float) * 2 - 1) * np.maximum(1.0, np.abs(x))
    points = np.tile(x, (x.size + 1, 1))
    diagonal = np.arange(x.size)
    points[diagonal + 1, diagonal] = x + h
    values = fun_rows(points)
    return ((values[1:] - values[0]) / ((x + h) - x)[:, None]).T


def match_roots(approx: ArrayLike, roots: ArrayLike) -> float:
    """Largest distance between approximate and exact roots paired one to one.

    The pairing minimises the total distance (Hungarian assignment,
    ``scipy.optimize.linear_sum_assignment``), so a root is never used twice.

    Parameters
    ----------
    approx, roots : array_like, length m
        Approximate and exact roots (real or complex, same unit).

    Returns
    -------
    float
        ``max_k |approx_k - roots_pi(k)|`` for the optimal pairing ``pi``.
    """
    approx = np.asarray(approx, dtype=complex).ravel()
    roots = np.asarray(roots, dtype=complex).ravel()
    if approx.size != roots.size:
        raise ValueError(f"match_roots needs as many approximate roots as roots, got "
                         f"{approx.size} and {roots.size}")
    cost = np.abs(approx[:, None] - roots[None, :])
    rows, cols = linear_sum_assignment(cost)
    return float(cost[rows, cols].max())


@dataclass(frozen=True)
class BasinMap:
    """Outcome of both methods from each initial guess of :func:`basin_of_convergence`.

    Attributes
    ----------
    alpha0 : numpy.ndarray, shape (N, n)
        The initial guesses.
    method : BatchShiftResult
        Final iterates of the iterative method.
    method_converged : numpy.ndarray of bool, shape (N,)
        Finite final roots with ``max_i |g_i| <= residual_tol``.
    lsq : list of PlacementResult
        Least-squares placement from the same guesses.
    """

    alpha0: np.ndarray
    method: BatchShiftResult
    method_converged: np.ndarray
    lsq: list[PlacementResult]


def basin_of_convergence(poly: AffinePolynomial, alpha0: ArrayLike, K0: ArrayLike,
                         shifted: int, increments: Sequence[float | str | Increment],
                         residual_tol: float, progress: Callable[[], None] | None = None
                         ) -> BasinMap:
    """Which initial guesses the iterative method and least squares converge from.

    The real root ``shifted`` (0-based root index) is pushed by ``increments``; ``K`` and
    the other roots are the unknowns. The iterative method runs for every guess at once
    (:func:`shift_roots_batch`); :func:`place_root_least_squares` places the same root at
    its final position ``alpha0[:, shifted] + sum(increments)`` from each guess.

    Parameters
    ----------
    poly : AffinePolynomial
        Degree ``n``, ``P`` parameters, real roots.
    alpha0 : array_like, shape (N, n)
        Initial root guesses (roots ``-alpha``, unit of ``x``); the shifted root must
        start at the same value in every row.
    K0 : array_like, length P
        Initial parameters.
    shifted : int
        Root index (0-based) of the pushed root.
    increments : sequence of float
        Fixed-sign increments of the pushed root (unit of ``alpha``).
    residual_tol : float
        Largest ``max_i |g_i|`` (and coefficient residual of least squares) counted as
        converged, in the unit of the coefficients.
    progress : callable, optional
        Called once per least-squares run (a progress counter).

    Returns
    -------
    BasinMap
    """
    alpha0 = np.asarray(alpha0, dtype=float)
    start = np.unique(alpha0[:, shifted])
    if start.size != 1:
        raise ValueError("the shifted root must start at one value in every guess, got "
                         f"{start.tolist()}")
    P, n = poly.n_params, poly.degree
    theta_shifted = P + shifted
    unknowns = [i for i in range(P + n) if i != theta_shifted]
    method = shift_roots_batch(poly, alpha0, K0, theta_shifted, unknowns, increments)
    converged = (method.max_residual <= residual_tol) & np.all(np.isfinite(method.alpha),
                                                                axis=1)
    target_alpha = float(start[0]) + float(np.sum([i.magnitude for i in
                                                   _increments(increments)]))
    lsq = []
    for guess in alpha0:
        lsq.append(place_root_least_squares(poly, target_alpha, shifted, guess, K0,
                                            residual_tol=residual_tol))
        if progress is not None:
            progress()
    return BasinMap(alpha0=alpha0, method=method, method_converged=converged, lsq=lsq)
