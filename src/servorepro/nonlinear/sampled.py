"""Sampled-data stability test of the periodic oscillations of the relay servo with
switching dead time (Hirai sec. 3.3, eqs. (3.45)-(3.67)), as printed and corrected.

Sampling with the half-period ``T = pi/omega`` (``z = e^{sT}``) at ``kT``, ``kT + L`` and
``kT + t0`` linearises the relay jumps (gains ``k_x``, ``k_L``) and the friction switching
(gain ``k_F``). The author's 3x3 determinant (3.64) and the corrected 2x2 one (the second
relay jump is caused by the same zero crossing, so its weight is ``k_x``) are
evaluated on the pulse transfer functions of ``g(t) = 1 - exp(-t/T1)``; their numerators
are the characteristic polynomials. Spurious roots (``z = 1`` of the 3x3, ``z = d``
cancellations) are removed; for a self-oscillation ``z = -1`` is the neutral time-shift
mode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .deadtime import RelayDeadTime

__all__ = ["PeriodicCase", "author_polynomial", "corrected_polynomial", "gains",
           "stability_roots", "verdicts"]


@dataclass(frozen=True)
class PeriodicCase:
    """A periodic oscillation: servo, input amplitude ``A`` (0: self-oscillation) and
    angular frequency ``omega`` [rad/s] (for ``A = 0`` the self-oscillation frequency)."""

    servo: RelayDeadTime
    A: float
    omega: float

    @property
    def phi1(self) -> float:
        """Input phase at the relay switch: ``arcsin(KM Q(omega)/A)``, 0 for a
        self-oscillation.

        Returns
        -------
        float
            ``phi1`` [rad].

        Raises
        ------
        ValueError
            If ``|KM Q/A| > 1`` (no fundamental-harmonic solution at this ``A``, ``omega``).
        """
        if self.A == 0:
            return 0.0
        q = self.servo.KM * float(self.servo.Q(self.omega)) / self.A
        if abs(q) > 1:
            raise ValueError(f"no fundamental-harmonic solution: |KM Q/A| = {abs(q):.4g} > 1 "
                             f"at A={self.A}, omega={self.omega}")
        return float(np.arcsin(q))


def gains(case: PeriodicCase, friction_gain: str = "author") -> dict[str, float]:
    """Loop gains ``k_x = KM/|x'(T)|``, ``k_L = KM/|x'(T+L)|`` and ``k_F``.

    Parameters
    ----------
    case : PeriodicCase
        The periodic oscillation.
    friction_gain : str
        ``"author"``: ``k_F = K F/|theta0''|`` with the "harmonic" combination (3.47),
        ``2 alpha T1/(1 - alpha^2)``; ``"after"``: ``theta''(t0+)``, i.e.
        ``2 alpha T1/(1 - alpha)`` (exact for the neutral mode of a self-oscillation).

    Returns
    -------
    dict of str to float
        ``k_x``, ``k_L`` (dimensionless), ``k_F`` [s], and the error slopes ``x_dot_T``,
        ``x_dot_TL`` [rad/s].

    Raises
    ------
    ValueError
        For another ``friction_gain``.
    """
    if friction_gain not in ("author", "after"):
        raise ValueError(f"friction_gain must be 'author' or 'after', got {friction_gain!r}")
    s, w, A = case.servo, case.omega, case.A
    phi1 = case.phi1
    v0, vL = s.waveform(np.array([0.0, s.L]), w)[1]
    xT = -A * w * np.cos(phi1) + v0
    xTL = -A * w * np.cos(w * s.L + phi1) + vL
    a = s.alpha
    kF = 2 * a * s.T1 / ((1 - a**2) if friction_gain == "author" else (1 - a))
    return {"k_x": s.KM / abs(xT), "k_L": s.KM / abs(xTL), "k_F": kF,
            "x_dot_T": float(xT), "x_dot_TL": float(xTL)}


def _pulse(case: PeriodicCase, sigma: float):
    s = case.servo
    T = np.pi / case.omega
    t0 = float(s.t0(case.omega))
    d, b, c = np.exp(-T / s.T1), np.exp(t0 / s.T1), np.exp(s.L / s.T1)
    T1 = s.T1
    return d, {
        "G": lambda z: z * (1 - d) / ((z - 1) * (z - d)),
        "G_-t0": lambda z: 1 / (z - 1) - d * b / (z - d),
        "G_-L": lambda z: 1 / (z - 1) - d * c / (z - d),
        "G_L": lambda z: z / (z - 1) - z / c / (z - d),
        "G_L-t0": lambda z: 1 / (z - 1) - d * b / c / (z - d),
        "sG": lambda z: sigma * z / (T1 * (z - d)),
        "sG_t0": lambda z: sigma * z / (b * T1 * (z - d)),
        "sG_t0-L": lambda z: sigma * c * z / (b * T1 * (z - d)),
    }


def _numerator(det, pole_factor, degree: int) -> np.ndarray:
    """Coefficients (highest first) of ``det(z) * pole_factor(z)``, a polynomial of
    ``degree``, from its values on a circle (exact interpolation)."""
    z = 1.7 * np.exp(2j * np.pi * (np.arange(degree + 1) + 0.37) / (degree + 1))
    vals = np.array([det(x) * pole_factor(x) for x in z])
    coef = np.linalg.solve(np.vander(z, degree + 1), vals)
    return np.real_if_close(coef, tol=1e6).real


def author_polynomial(case: PeriodicCase, sigma: float = 1.0,
                      friction_gain: str = "author") -> tuple[np.ndarray, float]:
    """Numerator ``N(z) = psi*(z) (z-1)^2 (z-d)^3`` of the author's determinant (3.64),
    the quintic (3.66).

    Parameters
    ----------
    case : PeriodicCase
        The periodic oscillation.
    sigma : float
        Sign of the three ``[sG]*``: Ch. 3 prints -1, the derivative of ``g(t)`` gives +1
        (correction ``ch3_c_s1_sigma_sign``).
    friction_gain : str
        ``k_F`` rule of :func:`gains`.

    Returns
    -------
    tuple
        Coefficients (highest power first, shape (6,)) and ``d = exp(-T/T1)``.
    """
    k = gains(case, friction_gain)
    d, P = _pulse(case, sigma)
    kx, kL, kF = k["k_x"], k["k_L"], k["k_F"]

    def det(z):
        m = np.array([[1 + kx * P["G"](z), kL * P["G_-L"](z), kF * P["G_-t0"](z)],
                      [kx * P["G_L"](z), 1 + kL * P["G"](z), kF * P["G_L-t0"](z)],
                      [kx * P["sG_t0"](z), kL * P["sG_t0-L"](z), 1 + kF * P["sG"](z)]])
        return np.linalg.det(m)

    return _numerator(det, lambda z: (z - 1) ** 2 * (z - d) ** 3, 5), d


def corrected_polynomial(case: PeriodicCase, friction_gain: str = "after"
                         ) -> tuple[np.ndarray, float]:
    """Numerator ``psi_c (z-1)(z-d)^2`` of the corrected 2x2 determinant (the second
    relay jump weighted by the same zero crossing, correction ``ch3_c_s1_second_jump``),
    degree 3, with ``sigma = +1``.

    Parameters
    ----------
    case : PeriodicCase
        The periodic oscillation.
    friction_gain : str
        ``k_F`` rule of :func:`gains`.

    Returns
    -------
    tuple
        Coefficients (highest power first, shape (4,)) and ``d = exp(-T/T1)``.
    """
    k = gains(case, friction_gain)
    d, P = _pulse(case, 1.0)
    kx, kF = k["k_x"], k["k_F"]

    def det(z):
        m = np.array([[1 + kx * (P["G"](z) + P["G_-L"](z)), kF * P["G_-t0"](z)],
                      [kx * (P["sG_t0"](z) + P["sG_t0-L"](z)), 1 + kF * P["sG"](z)]])
        return np.linalg.det(m)

    return _numerator(det, lambda z: (z - 1) * (z - d) ** 2, 3), d


def stability_roots(coef: np.ndarray, d: float, self_oscillation: bool,
                    tol: float = 1e-6) -> dict[str, np.ndarray | bool]:
    """Roots of a characteristic polynomial, the spurious ones (``z = 1``, ``z = d``)
    and, for a self-oscillation, the neutral root nearest ``z = -1`` set apart.

    Parameters
    ----------
    coef : numpy.ndarray
        Coefficients, highest power first.
    d : float
        ``exp(-T/T1)`` (dimensionless).
    self_oscillation : bool
        Whether to set the neutral time-shift root apart.
    tol : float
        Distance below which a root counts as ``z = 1`` or ``z = d``.

    Returns
    -------
    dict
        ``roots`` (all), ``modes`` (the remaining ones), ``neutral``, ``max_modulus`` of the
        modes (0 if none) and ``stable`` (every mode has ``|z| < 1``).
    """
    roots = np.roots(coef)
    spurious = (np.abs(roots - 1) < tol) | (np.abs(roots - d) < tol)
    neutral = np.zeros_like(spurious)
    if self_oscillation:
        rest = np.nonzero(~spurious)[0]
        neutral[rest[np.argmin(np.abs(roots[rest] + 1))]] = True
    keep = roots[~spurious & ~neutral]
    return {"roots": roots, "modes": keep, "neutral": roots[neutral],
            "max_modulus": float(np.max(np.abs(keep))) if keep.size else 0.0,
            "stable": bool(np.all(np.abs(keep) < 1))}


def verdicts(case: PeriodicCase) -> dict[str, object]:
    """Gains, roots and verdicts of one case: the author's 3x3 (``sigma = +1`` and the
    literal -1; the author's ``k_F``, and ``k_F`` from ``theta''(t0+)``) and the corrected
    2x2.

    Parameters
    ----------
    case : PeriodicCase
        The periodic oscillation.

    Returns
    -------
    dict
        The :func:`gains` and, under ``author``, ``author_sigma_minus``, ``author_kf_after``
        and ``corrected``, the :func:`stability_roots` of each polynomial.
    """
    selfosc = case.A == 0
    out: dict[str, object] = dict(gains(case))
    for key, sigma, kf in (("author", 1.0, "author"), ("author_sigma_minus", -1.0, "author"),
                           ("author_kf_after", 1.0, "after")):
        coef, d = author_polynomial(case, sigma, kf)
        # as printed the author knows no neutral mode: only z = 1 (and z = d) are removed
        res = stability_roots(coef, d, selfosc and key == "author_kf_after")
        out[key] = res
    coef, d = corrected_polynomial(case)
    out["corrected"] = stability_roots(coef, d, selfosc)
    return out
