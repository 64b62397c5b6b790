"""Normalised lag-lead series compensation and open-loop-pole sensitivity (Yanagihara).

Plant ``G(s) = K1 / (s (s + P))`` with a series lag-lead compensator
``H1(s) = K2 (s + alpha) / (s + P3)`` in a unity-feedback loop. Everything is normalised by
the desired closed-loop natural frequency ``omega_0``: ``s' = s/omega_0``,
``P' = P/omega_0``, ``P3' = P3/omega_0``, ``alpha' = alpha/omega_0``, ``q3' = q3/omega_0``,
``K1' = K1/omega_0**2`` and ``KVN = 2 xi_0 Kv / omega_0`` (the velocity constant as it enters
eqs 2-10 and 2-14; equal to ``Kv/omega_0`` at ``xi_0 = 0.5``).

Given ``P', K1', xi_0, KVN`` the design chain of section 3-1 places the closed-loop roots at
``s_j' = -xi_0 +- j sqrt(1 - xi_0**2)`` and ``-q3'`` (:func:`design_lag_lead`). The
first-order sensitivity of the dominant root to the plant pole ``P`` with the compensator
held fixed is eq. 2-24/2-25/3-4 (:func:`pole_sensitivity`); it is dimensionless, so
``ds_j/dP = ds_j'/dP'``. The remaining functions are independent checks and modern
complements: the exact roots of the perturbed loop (:func:`finite_difference_sensitivity`),
step-response metrics and the sensitivity-function peak ``Ms``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize_scalar


def _require_finite(**values: float) -> None:
    for name, value in values.items():
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value}")


def _require_positive(**values: float) -> None:
    _require_finite(**values)
    for name, value in values.items():
        if value <= 0:
            raise ValueError(f"{name} must be > 0, got {value}")


def _require_damping(xi0: float) -> None:
    _require_finite(xi0=xi0)
    # The dominant pair is complex only for 0 < xi0 < 1; the chain relies on it.
    if not 0 < xi0 < 1:
        raise ValueError(f"xi0 must satisfy 0 < xi0 < 1 (complex dominant pair), got {xi0}")


def dominant_root(xi0: float) -> complex:
    """Normalised dominant closed-loop root ``s_j' = -xi0 + j sqrt(1 - xi0**2)``.

    Parameters
    ----------
    xi0 : float
        Desired damping ratio, ``0 < xi0 < 1``.

    Returns
    -------
    complex
        The root in the upper half plane (``|s_j'| = 1`` by the normalisation).
    """
    _require_damping(xi0)
    return complex(-xi0, math.sqrt(1.0 - xi0 * xi0))


@dataclass(frozen=True)
class LagLeadDesign:
    """Result of the normalised design chain (all frequencies divided by ``omega_0``).

    Attributes
    ----------
    P, K1, xi0, KVN : float
        The given ``P'``, ``K1'``, ``xi_0`` and ``KVN``.
    P3, q3, alpha : float
        Compensator pole ``P3'``, third closed-loop root ``-q3'`` and compensator zero
        ``-alpha'``.
    gain : float
        Normalised loop gain ``K1' K2`` (eq. 2-15).
    """

    P: float
    K1: float
    xi0: float
    KVN: float
    P3: float
    q3: float
    alpha: float
    gain: float

    @property
    def K2(self) -> float:
        """Compensator gain ``K2 = (K1' K2) / K1'`` for the given ``K1'`` (dimensionless,
        as the normalised ``K1' = K1 / omega0^2`` and ``K1' K2``)."""
        return self.gain / self.K1

    @property
    def realisable(self) -> bool:
        """True for a stable compensator pole and a left-half-plane zero
        (``P3' > 0`` and ``alpha' > 0``)."""
        return bool(self.P3 > 0 and self.alpha > 0)

    @property
    def dominant_root(self) -> complex:
        """Normalised dominant closed-loop root ``s_j' = -xi0 + j sqrt(1 - xi0^2)``
        (unit ``omega0``)."""
        return dominant_root(self.xi0)

    def with_K1(self, K1: float) -> LagLeadDesign:
        """The same loop for another ``K1'``: only ``K2`` changes (the chain fixes K1'K2).

        Parameters
        ----------
        K1 : float
            Normalised plant gain ``K1' = K1 / omega0^2`` (dimensionless), > 0.

        Returns
        -------
        LagLeadDesign
            The design with ``K1`` replaced; every normalised pole, zero and ``K1'K2``
            unchanged.
        """
        _require_positive(K1=K1)
        return LagLeadDesign(self.P, K1, self.xi0, self.KVN, self.P3, self.q3, self.alpha,
                             self.gain)


def design_lag_lead(P: float, K1: float, xi0: float, KVN: float,
                    require_realisable: bool = True) -> LagLeadDesign:
    """Normalised lag-lead design chain of section 3-1 (eqs 3-1, 2-7/3-2, 3-3, 2-15).

    Parameters
    ----------
    P : float
        Normalised plant pole ``P' = P/omega_0`` (> 0).
    K1 : float
        Normalised plant gain ``K1' = K1/omega_0**2`` (> 0); only ``K2`` depends on it.
    xi0 : float
        Desired damping of the dominant pair, ``0 < xi0 < 1``.
    KVN : float
        Normalised velocity constant ``2 xi0 Kv / omega_0`` (> 0).
    require_realisable : bool, optional
        Raise when the design has ``P3' <= 0`` or ``alpha' <= 0`` (default). With False the
        design is returned with ``realisable == False`` (used for sweeps).

    Returns
    -------
    LagLeadDesign

    Raises
    ------
    ValueError
        For invalid inputs, a singular chain (``KVN P' = 2 xi0`` in eq. 3-1 or a zero
        denominator in eq. 3-3) or, with ``require_realisable``, an unrealisable design.
    """
    _require_positive(P=P, K1=K1, KVN=KVN)
    _require_damping(xi0)
    z = 2.0 * xi0
    den31 = 1.0 - KVN * P / z
    if den31 == 0.0:
        raise ValueError(f"eq. 3-1 is singular: KVN * P' = 2 xi0 (P' = {P}, KVN = {KVN}, "
                         f"xi0 = {xi0}); P3' is unbounded")
    P3 = (z - P) / den31                                   # (3-1): eqs 2-7 and 2-12
    q3 = KVN * P * P3 / z                                  # (2-7), (3-2)
    if require_realisable and not P3 > 0:
        raise ValueError(f"unrealisable design for P' = {P}, KVN = {KVN}, xi0 = {xi0}: "
                         f"needs P3' > 0 and alpha' > 0, got P3' = {P3:.6g}")
    den33 = KVN * (1.0 + z * q3) - z * q3
    if den33 == 0.0 or q3 == 0.0:
        raise ValueError(f"eq. 3-3 is singular for P' = {P}, KVN = {KVN}, xi0 = {xi0} "
                         f"(q3' = {q3}); alpha' is undefined")
    alpha = q3 * KVN / den33                               # (3-3) from Guillemin's (2-10)
    gain = P * P3 * KVN / (z * alpha)                      # (2-15): Kv = K1 K2 alpha/(P P3)
    design = LagLeadDesign(P, K1, xi0, KVN, P3, q3, alpha, gain)
    if require_realisable and not design.realisable:
        raise ValueError(f"unrealisable design for P' = {P}, KVN = {KVN}, xi0 = {xi0}: "
                         f"needs P3' > 0 and alpha' > 0, got P3' = {P3:.6g}, "
                         f"alpha' = {alpha:.6g}")
    return design


def closed_loop_polynomial(P: float, P3: float, alpha: float, gain: float) -> NDArray:
    """Characteristic polynomial of the normalised closed loop.

    Parameters
    ----------
    P, P3, alpha : float
        Normalised plant pole ``P'``, compensator pole ``P3'`` and zero ``alpha'``
        (frequencies divided by ``omega_0``).
    gain : float
        Normalised loop gain ``K1' K2``.

    Returns
    -------
    numpy.ndarray
        Coefficients (highest power first) of ``s (s+P) (s+P3) + gain (s+alpha)``.
    """
    _require_finite(P=P, P3=P3, alpha=alpha, gain=gain)
    return np.array([1.0, P + P3, P * P3 + gain, gain * alpha])


def closed_loop_roots(design: LagLeadDesign, P_factor: float = 1.0) -> NDArray:
    """Roots of the closed loop with the plant pole scaled to ``P_factor * P'``.

    The compensator (``P3', alpha', K1'K2``) stays as designed for the nominal ``P'``.

    Parameters
    ----------
    design : LagLeadDesign
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0; 1 is the nominal plant).

    Returns
    -------
    numpy.ndarray of complex
        The three normalised roots ``s'`` (``s/omega_0``).
    """
    _require_positive(P_factor=P_factor)
    return np.roots(closed_loop_polynomial(design.P * P_factor, design.P3, design.alpha,
                                           design.gain))


def pole_sensitivity(design: LagLeadDesign, root: complex | None = None) -> complex:
    """First-order sensitivity ``ds_j/dP`` of a closed-loop root (eq. 2-24, 2-25, 3-4).

    ``K (s_j + alpha) / ((s_j + P) (3 s_j**2 + 2 (P + P3) s_j + P P3 + K))`` with
    ``K = K1'K2``: implicit differentiation of the closed-loop polynomial with respect to
    ``P`` (compensator fixed), using the root condition to rewrite ``s_j (s_j + P3)``.

    Parameters
    ----------
    design : LagLeadDesign
    root : complex, optional
        Closed-loop root ``s_j'``; the dominant root of the design by default.

    Returns
    -------
    complex
        ``ds_j/dP``; the paper quotes its modulus.
    """
    s = design.dominant_root if root is None else complex(root)
    P, P3, alpha, K = design.P, design.P3, design.alpha, design.gain
    denominator = (s + P) * (3 * s * s + 2 * (P + P3) * s + P * P3 + K)
    if denominator == 0:
        raise ValueError(f"root {s} is a multiple root or equals -P' = {-P}: "
                         "the first-order sensitivity is undefined")
    return K * (s + alpha) / denominator


def _nearest(roots: ArrayLike, target: complex) -> complex:
    roots = np.asarray(roots, dtype=complex)
    return complex(roots[np.argmin(np.abs(roots - target))])


def finite_difference_sensitivity(design: LagLeadDesign, rel_step: float,
                                  root: complex | None = None,
                                  method: str = "numpy") -> complex:
    """Central-difference ``ds_j/dP`` from the exact roots of the perturbed closed loop.

    Parameters
    ----------
    design : LagLeadDesign
    rel_step : float
        Step relative to ``P'`` (``dP' = rel_step * P'``). The error is
        ``O(rel_step**2)`` (truncation) plus ``O(eps / rel_step)`` (rounding).
    root : complex, optional
        Root to follow; the dominant root by default.
    method : {"numpy", "control"}
        ``numpy``: companion-matrix roots of the closed-loop polynomial; ``control``:
        poles of python-control's feedback interconnection of the loop transfer function.

    Returns
    -------
    complex
    """
    _require_positive(rel_step=rel_step)
    if rel_step >= 0.5:
        raise ValueError(f"rel_step must be < 0.5 for a local derivative, got {rel_step}")
    s = design.dominant_root if root is None else complex(root)

    def follow(factor: float) -> complex:
        if method == "numpy":
            return _nearest(closed_loop_roots(design, factor), s)
        if method == "control":
            return _nearest(ct.poles(closed_loop(design, factor)), s)
        raise ValueError(f"method must be 'numpy' or 'control', got {method!r}")

    dP = rel_step * design.P
    return (follow(1.0 + rel_step) - follow(1.0 - rel_step)) / (2.0 * dP)


def loop_transfer(design: LagLeadDesign, P_factor: float = 1.0) -> ct.TransferFunction:
    """Normalised open loop ``K1'K2 (s'+alpha') / (s' (s'+P_factor P') (s'+P3'))``.

    Parameters
    ----------
    design : LagLeadDesign
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0).

    Returns
    -------
    control.TransferFunction
        In the normalised variable ``s' = s/omega_0``.
    """
    _require_positive(P_factor=P_factor)
    den = np.polymul([1.0, design.P * P_factor, 0.0], [1.0, design.P3])
    return ct.tf([design.gain, design.gain * design.alpha], den)


def closed_loop(design: LagLeadDesign, P_factor: float = 1.0) -> ct.TransferFunction:
    """Unity-feedback closed loop ``e_o/e_i`` with the plant pole scaled by ``P_factor``.

    Parameters
    ----------
    design : LagLeadDesign
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0).

    Returns
    -------
    control.TransferFunction
        Dimensionless ``e_o/e_i`` in ``s' = s/omega_0``.
    """
    return ct.feedback(loop_transfer(design, P_factor), 1)


def step_response(design: LagLeadDesign, t: ArrayLike, P_factor: float = 1.0) -> NDArray:
    """Unit-step response of the closed loop.

    Parameters
    ----------
    design : LagLeadDesign
    t : array_like
        Normalised time grid ``t' = omega_0 t`` (dimensionless), increasing.
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0).

    Returns
    -------
    numpy.ndarray
        ``e_o/e_i`` at ``t`` (dimensionless; final value 1).
    """
    t = np.asarray(t, dtype=float)
    return np.asarray(ct.step_response(closed_loop(design, P_factor), T=t).outputs)


@dataclass(frozen=True)
class StepMetrics:
    """Step-response figures of merit (time in the units of the input grid).

    Attributes
    ----------
    rise_time : float
        Time from the first crossing of the lower to the first crossing of the upper rise
        level (10 % and 90 % of the final value by default).
    overshoot_pct : float
        ``100 (y_max - y_final) / y_final``, 0 without overshoot.
    settling_time : float
        Last time the response is outside ``+-band`` of the final value.
    peak, peak_time : float
        Maximum of the response and its time.
    """

    rise_time: float
    overshoot_pct: float
    settling_time: float
    peak: float
    peak_time: float


def _crossing(t: NDArray, y: NDArray, level: float, what: str) -> float:
    # First sample at or above the level, then linear interpolation inside the interval.
    idx = np.flatnonzero(y >= level)
    if idx.size == 0:
        raise ValueError(f"the response never reaches the {what} level {level:g}; "
                         "extend the time grid (t_end)")
    i = int(idx[0])
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]))


def step_metrics(t: ArrayLike, y: ArrayLike, final_value: float = 1.0, band: float = 0.02,
                 rise_levels: Sequence[float] = (0.1, 0.9)) -> StepMetrics:
    """Rise time, overshoot and settling time of a sampled step response.

    Crossing times are linearly interpolated between samples, so the results are accurate
    to well below the sample spacing for a smooth response.

    Parameters
    ----------
    t, y : array_like
        Strictly increasing time grid and the response on it.
    final_value : float
        Steady-state value (1 for a type-1 unity-feedback loop).
    band : float
        Settling band relative to ``final_value`` (0.02 for the 2 % settling time).
    rise_levels : (float, float)
        Lower and upper rise levels relative to ``final_value``.

    Returns
    -------
    StepMetrics
        Times in the unit of ``t``, overshoot in percent.

    Raises
    ------
    ValueError
        For malformed grids or levels, or a response that does not reach the upper rise
        level or has not settled by the end of the grid.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.ndim != 1 or t.shape != y.shape or t.size < 3:
        raise ValueError(f"t and y must be 1-D of equal length >= 3, got {t.shape}, {y.shape}")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    _require_finite(final_value=final_value)
    if final_value == 0:
        raise ValueError("final_value must be non-zero")
    if not 0 < band < 1:
        raise ValueError(f"band must satisfy 0 < band < 1, got {band}")
    lo, hi = (float(v) for v in rise_levels)
    if not 0 <= lo < hi <= 1:
        raise ValueError(f"rise_levels must satisfy 0 <= low < high <= 1, got {rise_levels}")
    yn = y / final_value
    t_lo = _crossing(t, yn, lo, "lower rise")
    t_hi = _crossing(t, yn, hi, "upper rise")
    k = int(np.argmax(yn))
    outside = np.flatnonzero(np.abs(yn - 1.0) > band)
    if outside.size and outside[-1] == t.size - 1:
        raise ValueError(f"the response has not settled within +-{band:g} by t = {t[-1]:g}; "
                         "extend the time grid (t_end)")
    if outside.size == 0:
        settling = float(t[0])
    else:
        # Interpolate where |y - 1| returns to the band edge after the last excursion.
        i = int(outside[-1])
        e0, e1 = abs(yn[i] - 1.0), abs(yn[i + 1] - 1.0)
        settling = float(t[i] + (e0 - band) * (t[i + 1] - t[i]) / (e0 - e1))
    return StepMetrics(rise_time=t_hi - t_lo, overshoot_pct=max(0.0, 100.0 * (yn[k] - 1.0)),
                       settling_time=settling, peak=float(y[k]), peak_time=float(t[k]))


def sensitivity_function(design: LagLeadDesign, w: ArrayLike, P_factor: float = 1.0
                         ) -> NDArray:
    """Sensitivity function ``S(jw') = 1 / (1 + G H1 (jw'))``.

    Parameters
    ----------
    design : LagLeadDesign
    w : array_like
        Normalised frequencies ``w' = w/omega_0`` (dimensionless).
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0).

    Returns
    -------
    numpy.ndarray of complex
        ``S(jw')`` (dimensionless).
    """
    w = np.asarray(w, dtype=float)
    s = 1j * w
    P, P3, alpha, K = design.P * P_factor, design.P3, design.alpha, design.gain
    loop = K * (s + alpha) / (s * (s + P) * (s + P3))
    return 1.0 / (1.0 + loop)


def sensitivity_peak(design: LagLeadDesign, w: ArrayLike, P_factor: float = 1.0
                     ) -> tuple[float, float]:
    """Peak ``Ms = max_w |S(jw')|`` and its normalised frequency.

    The maximum on the grid ``w`` (strictly positive, increasing) is refined by a bounded
    scalar search between its grid neighbours, so the grid only has to bracket the peak.

    Parameters
    ----------
    design : LagLeadDesign
    w : array_like
        Normalised frequency grid ``w' = w/omega_0``, positive and strictly increasing.
    P_factor : float, optional
        Dimensionless factor on the plant pole (> 0).

    Returns
    -------
    (float, float)
        ``Ms`` (dimensionless) and its normalised frequency ``w'``.
    """
    w = np.asarray(w, dtype=float)
    if w.ndim != 1 or w.size < 3 or np.any(w <= 0) or np.any(np.diff(w) <= 0):
        raise ValueError("w must be a strictly increasing 1-D grid of positive frequencies")
    mag = np.abs(sensitivity_function(design, w, P_factor))
    k = int(np.argmax(mag))
    if k in (0, w.size - 1):
        raise ValueError(f"|S| peaks at the grid end w' = {w[k]:g}; widen the grid")
    res = minimize_scalar(lambda x: -abs(sensitivity_function(design, [x], P_factor)[0]),
                          bounds=(w[k - 1], w[k + 1]), method="bounded",
                          options={"xatol": 1e-10 * w[k]})
    return float(-res.fun), float(res.x)


def sensitivity_sweep(P_grid: ArrayLike, K1: float, xi0: float, KVN: float
                      ) -> list[LagLeadDesign | None]:
    """Designs of the chain over a grid of plant poles.

    Parameters
    ----------
    P_grid : array_like
        Normalised plant poles ``P'`` (> 0).
    K1, xi0, KVN : float
        As in :func:`design_lag_lead` (``K1'``, damping, normalised velocity constant).

    Returns
    -------
    list of LagLeadDesign or None
        One per ``P'``, unrealisable designs included; ``None`` where the chain is
        singular (eq. 3-1/3-3).
    """
    designs: list[LagLeadDesign | None] = []
    for P in np.asarray(P_grid, dtype=float):
        try:
            designs.append(design_lag_lead(float(P), K1, xi0, KVN, require_realisable=False))
        except ValueError:
            designs.append(None)
    return designs


def relative_spread(values: ArrayLike) -> float:
    """How far positive values are from constant.

    Parameters
    ----------
    values : array_like
        Positive values, any unit; NaNs are ignored.

    Returns
    -------
    float
        ``(max - min) / mean`` (dimensionless).
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        raise ValueError("relative_spread needs at least one finite value")
    if np.any(v <= 0):
        raise ValueError("relative_spread needs positive values")
    return float((v.max() - v.min()) / v.mean())


def sensitivity_curve(P_grid: ArrayLike, K1: float, xi0: float, KVN: float) -> NDArray:
    """``|ds_j/dP|`` of the design chain over a grid of plant poles (Fig. 4's curves).

    Parameters
    ----------
    P_grid : array_like
        Normalised plant poles ``P' = P/omega_0`` (> 0).
    K1, xi0, KVN : float
        As in :func:`design_lag_lead`; the curve does not depend on ``K1'``.

    Returns
    -------
    numpy.ndarray
        ``|ds_j/dP|`` (dimensionless) at each ``P'``; NaN where the chain is singular or
        the design unrealisable (``P3' <= 0`` or ``alpha' <= 0``).
    """
    P_grid = np.asarray(P_grid, dtype=float)
    values = np.full(P_grid.size, np.nan)
    for i, d in enumerate(sensitivity_sweep(P_grid, K1, xi0, KVN)):
        if d is not None and d.realisable:
            values[i] = abs(pole_sensitivity(d))
    return values


def spread_on(P_grid: ArrayLike, values: ArrayLike, P_range: Sequence[float]) -> float:
    """:func:`relative_spread` of ``values`` at the grid points with ``lo < P' <= hi``.

    Parameters
    ----------
    P_grid, values : array_like
        Normalised plant poles ``P'`` and the values there (NaN where not defined).
    P_range : (float, float)
        ``(lo, hi)`` in the unit of ``P'``, ``lo < hi``.

    Returns
    -------
    float
        ``(max - min) / mean`` over the finite values inside the range (dimensionless).
    """
    lo, hi = P_range
    if not lo < hi:
        raise ValueError(f"P_range must be increasing, got {list(P_range)}")
    P_grid = np.asarray(P_grid, dtype=float)
    inside = (P_grid > lo) & (P_grid <= hi)
    return relative_spread(np.asarray(values, dtype=float)[inside])


def closed_loop_root_error(design: LagLeadDesign) -> float:
    """Distance of the closed-loop roots from the designed set ``{s_j, conj s_j, -q3'}``.

    Parameters
    ----------
    design : LagLeadDesign

    Returns
    -------
    float
        Largest distance (normalised frequency) from a root to the nearest designed root
        or from a designed root to the nearest root.
    """
    sj = design.dominant_root
    roots = closed_loop_roots(design)
    expected = np.array([sj, sj.conjugate(), -design.q3])
    dist = np.abs(roots[:, None] - expected[None, :])
    return float(max(dist.min(axis=0).max(), dist.min(axis=1).max()))


def dominant_root_path(design: LagLeadDesign, P_factors: ArrayLike) -> NDArray:
    """The exact closed-loop root nearest the designed ``s_j'`` as the plant pole moves.

    Parameters
    ----------
    design : LagLeadDesign
        Its compensator is held fixed.
    P_factors : array_like
        Dimensionless factors on the plant pole (> 0).

    Returns
    -------
    numpy.ndarray of complex
        The normalised root ``s'`` nearest ``s_j'`` for each factor.
    """
    factors = np.asarray(P_factors, dtype=float)
    sj = design.dominant_root
    path = np.array([closed_loop_roots(design, f) for f in factors])
    return path[np.arange(factors.size), np.argmin(np.abs(path - sj), axis=1)]
