"""The non-dimensional soft-servo model, vectorised over parameter lanes.

State ``(Y, V, X)``: cylinder position, velocity ``V = dY/dT`` and spool position. With
the signed orifice law and ``P = C_L dV/dT = p_L / p_S`` (load over supply pressure)::

    P = s - V|V| / X^2        (s = sgn X, the branch of the current segment)
    dY/dT = V,   C_L dV/dT = P,   tau dX/dT = Z - X,   Z = -Y - R_f V   (I = 0)

Treatment ``"as_written"`` is the report's model; ``"relief_clip"`` clips P to [-1, 1] (a
relief valve: no chamber below zero pressure) and Z to [-1, 1] (valve saturation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TREATMENTS = ("as_written", "relief_clip")


@dataclass(frozen=True)
class SoftServo:
    """Parameters of the non-dimensional model (eqs 14, 16, 18).

    Parameters
    ----------
    tau : float
        Servo-valve time constant over the representative time, > 0.
    C_L : float
        Load coefficient (inertia), > 0.
    R_f : float
        Velocity-to-position feedback ratio, >= 0.
    treatment : str
        ``"as_written"`` or ``"relief_clip"`` (see the module docstring).
    """

    tau: float
    C_L: float
    R_f: float
    treatment: str = "as_written"

    def __post_init__(self) -> None:
        check_parameters(self.tau, self.C_L, self.R_f, self.treatment)


def check_parameters(tau, C_L, R_f, treatment: str) -> None:
    """Raise ValueError naming the first invalid parameter.

    Parameters
    ----------
    tau, C_L, R_f : float or array_like
        Non-dimensional valve time constant (> 0), load coefficient (> 0) and velocity
        feedback ratio (>= 0), all finite.
    treatment : str
        One of :data:`TREATMENTS`.

    Raises
    ------
    ValueError
        Naming the parameter, its value and the allowed values.
    """
    for name, val, ok, allowed in (("tau", tau, lambda v: v > 0, "> 0"),
                                   ("C_L", C_L, lambda v: v > 0, "> 0"),
                                   ("R_f", R_f, lambda v: v >= 0, ">= 0")):
        arr = np.asarray(val, dtype=float)
        if not np.all(np.isfinite(arr)) or not np.all(ok(arr)):
            raise ValueError(f"parameter {name}={val!r} invalid; allowed: finite, {allowed}")
    if treatment not in TREATMENTS:
        raise ValueError(f"parameter treatment={treatment!r} invalid; allowed: {TREATMENTS}")


def initial_state(R_f):
    """Eq (19): ``Y = -1 - R_f, V = 1, X = 1`` (then ``Z = 1``, ``dX/dT = dV/dT = 0``).

    Parameters
    ----------
    R_f : float or array_like
        Velocity feedback ratio (non-dimensional).

    Returns
    -------
    Y, V, X : ndarray
        Initial cylinder position, velocity and spool position (non-dimensional), shaped
        as ``R_f``.
    """
    R_f = np.asarray(R_f, dtype=float)
    return -1.0 - R_f, np.ones_like(R_f), np.ones_like(R_f)


def pressure(v, x, s, clip: bool):
    """Load pressure ``P = p_L/p_S`` on branch ``s``; ``x`` must not vanish.

    Parameters
    ----------
    v, x : array_like
        Cylinder velocity and spool position (non-dimensional).
    s : array_like
        Branch, +1 or -1 (the sign of ``x`` on the current segment).
    clip : bool
        Clip to [-1, 1] (relief valve).

    Returns
    -------
    ndarray
        ``P`` (load over supply pressure, non-dimensional).
    """
    p = s - v * np.abs(v) / (x * x)
    return np.clip(p, -1.0, 1.0) if clip else p


def valve_input(y, v, R_f, clip: bool):
    """Servo-valve input ``Z = -Y - R_f V`` (clipped to [-1, 1] under valve saturation).

    Parameters
    ----------
    y, v : array_like
        Cylinder position and velocity (non-dimensional).
    R_f : float or array_like
        Velocity feedback ratio (non-dimensional).
    clip : bool
        Clip to [-1, 1] (valve saturation).

    Returns
    -------
    ndarray
        ``Z`` (non-dimensional valve input).
    """
    z = -y - R_f * v
    return np.clip(z, -1.0, 1.0) if clip else z


def rhs(y, v, x, s, tau, C_L, R_f, clip: bool = False):
    """Right-hand side ``(dY/dT, dV/dT, dX/dT)`` and ``P`` on branch ``s`` (array-valued).

    Parameters
    ----------
    y, v, x : array_like
        State: cylinder position, velocity, spool position (non-dimensional).
    s : array_like
        Branch, +1 or -1.
    tau, C_L, R_f : float or array_like
        Model parameters (non-dimensional, see :class:`SoftServo`).
    clip : bool
        The ``"relief_clip"`` treatment (P and Z clipped to [-1, 1]).

    Returns
    -------
    dY, dV, dX, P : ndarray
        Time derivatives (per unit non-dimensional time T) and the load pressure.
    """
    p = pressure(v, x, s, clip)
    return v, p / C_L, (valve_input(y, v, R_f, clip) - x) / tau, p


def pressure_rate(v, x, dv, dx, s, clip: bool):
    """``dP/dT`` along the flow (zero where the relief clip is active).

    Parameters
    ----------
    v, x : array_like
        Cylinder velocity and spool position (non-dimensional).
    dv, dx : array_like
        Their time derivatives ``dV/dT``, ``dX/dT``.
    s : array_like
        Branch, +1 or -1.
    clip : bool
        The ``"relief_clip"`` treatment.

    Returns
    -------
    ndarray
        ``dP/dT`` (per unit non-dimensional time).
    """
    dp = -2.0 * np.abs(v) * dv / (x * x) + 2.0 * v * np.abs(v) * dx / (x * x * x)
    if clip:
        dp = np.where(np.abs(s - v * np.abs(v) / (x * x)) > 1.0, 0.0, dp)
    return dp


def lock_ratio(C_L, a):
    """Ratio ``rho = V/X`` approaching the hydraulic lock ``X = V = 0``.

    Near the crossing ``|dX/dT| = a`` and ``V = rho X`` exactly, with
    ``rho^2 - C_L a rho - 1 = 0`` on the approach and ``1/rho`` on the way out, so the
    acceleration jumps from ``rho a`` to ``a / rho``.

    Parameters
    ----------
    C_L : float or array_like
        Load coefficient (non-dimensional).
    a : float or array_like
        Spool speed ``|dX/dT|`` at the crossing (non-dimensional).

    Returns
    -------
    ndarray
        ``rho >= 1`` (non-dimensional).
    """
    ca = np.asarray(C_L) * np.asarray(a)
    return 0.5 * (ca + np.sqrt(ca * ca + 4.0))


def lock_crossing(y, v, x, s, tau, C_L, R_f, clip: bool, xi_out_factor: float = 10.0):
    """Exact local solution across the lock from ``|X| = xi`` on branch ``s``.

    The crossing is so short (``~xi/a``) that ``dX/dT = -s a`` is constant over it and ``V``
    stays on the slow manifold ``V = rho X`` (before) and ``V = X/rho`` (after). Returns the
    new state at ``|X| = xi_out_factor * xi`` on the other side, the time taken, ``Y`` at
    the crossing and the one-sided limits of ``|P|`` (before, after).

    Parameters
    ----------
    y, v, x : float or array_like
        State at ``|X| = xi`` just before the crossing (non-dimensional).
    s : float or array_like
        Branch before the crossing, +1 or -1.
    tau, C_L, R_f : float or array_like
        Model parameters (non-dimensional).
    clip : bool
        The ``"relief_clip"`` treatment (valve input clipped).
    xi_out_factor : float
        Exit distance ``|X|`` over entry distance ``xi``.

    Returns
    -------
    y_new, v_new, x_new : ndarray
        State after the crossing.
    dt : ndarray
        Time taken (non-dimensional).
    y_cross : ndarray
        ``Y`` at ``X = 0``.
    p_before, p_after : ndarray
        One-sided limits of ``|P|``: ``rho^2 - 1`` and ``1 - 1/rho^2``.
    """
    xi = s * x
    a = np.abs(valve_input(y, v, R_f, clip) - x) / tau
    rho = lock_ratio(C_L, a)
    xo = xi_out_factor * xi
    dt = (xi + xo) / a
    y_cross = y + s * rho * xi * xi / (2.0 * a)
    y_new = y_cross - s * xo * xo / (2.0 * a * rho)
    x_new = -s * xo
    v_new = x_new / rho
    return y_new, v_new, x_new, dt, y_cross, rho * rho - 1.0, 1.0 - 1.0 / (rho * rho)


def jacobian(y, v, x, s, tau, C_L, R_f, clip: bool = False) -> np.ndarray:
    """Analytic Jacobian of :func:`rhs` (scalar state) for the stiff scipy methods.

    Parameters
    ----------
    y, v, x : float
        State (non-dimensional); ``x`` must not vanish.
    s : float
        Branch, +1 or -1.
    tau, C_L, R_f : float
        Model parameters (non-dimensional).
    clip : bool
        The ``"relief_clip"`` treatment (clipped parts have zero derivative).

    Returns
    -------
    ndarray
        3 x 3 matrix ``d(dY, dV, dX)/d(Y, V, X)`` (per unit non-dimensional time).
    """
    x2 = x * x
    dvv = -2.0 * abs(v) / (C_L * x2)
    dvx = 2.0 * v * abs(v) / (C_L * x2 * x)
    if clip and abs(s - v * abs(v) / x2) > 1.0:
        dvv = dvx = 0.0
    zy, zv = -1.0, -R_f
    if clip and abs(-y - R_f * v) > 1.0:
        zy = zv = 0.0
    return np.array([[0.0, 1.0, 0.0],
                     [0.0, dvv, dvx],
                     [zy / tau, zv / tau, -1.0 / tau]])
