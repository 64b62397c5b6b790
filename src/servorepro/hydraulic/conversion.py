"""Dimensional <-> non-dimensional conversion (eqs 11-18 of the report).

Units as in the report's symbol table: cm, sec, kgf, mA, mV. The representative values
(eq 12) are the valve gain ``k_S = (k_v w x_0 / a) sqrt(p_S / 2)`` (= the saturation
velocity of the cylinder), the time ``t_bar = z_0 / (k_S k_a k_fy)``, the length
``y_bar = z_0 / (k_a k_fy)`` and the acceleration ``k_S^2 k_a k_fy / z_0``; the three
parameters are ``tau = tau_valve / t_bar`` (eq 16), ``R_f = r_f / t_bar`` with
``r_f = k_fv / k_fy`` (eq 14) and ``C_L = m k_S^2 k_a k_fy / (a z_0 p_S)`` (eq 18).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from .model import SoftServo


@dataclass(frozen=True)
class DimensionalServo:
    """A real valve, cylinder and amplifier (report units).

    Parameters
    ----------
    a : float
        Piston area [cm^2].
    k_v : float
        Spool-valve flow coefficient ``k_i sqrt(2/rho)`` [cm^2/(sec kgf^(1/2))].
    w : float
        Port width (circumferential opening) [cm].
    x_0 : float
        Rated spool displacement [cm].
    p_S : float
        Supply pressure [kgf/cm^2].
    z_0 : float
        Rated valve input [mA].
    k_a : float
        Servo-amplifier gain [mA/mV].
    k_fy : float
        Position feedback gain [mV/cm].
    k_fv : float
        Velocity feedback gain [mV sec/cm].
    tau_valve : float
        Valve time constant ``a_1/a_2`` [sec].
    m : float
        Load mass [kgf sec^2/cm].
    """

    a: float
    k_v: float
    w: float
    x_0: float
    p_S: float
    z_0: float
    k_a: float
    k_fy: float
    k_fv: float
    tau_valve: float
    m: float

    def __post_init__(self) -> None:
        for name in ("a", "k_v", "w", "x_0", "p_S", "z_0", "k_a", "k_fy", "tau_valve", "m"):
            val = getattr(self, name)
            if not (math.isfinite(val) and val > 0):
                raise ValueError(f"parameter {name}={val!r} invalid; allowed: finite, > 0")
        if not (math.isfinite(self.k_fv) and self.k_fv >= 0):
            raise ValueError(f"parameter k_fv={self.k_fv!r} invalid; allowed: finite, >= 0")


@dataclass(frozen=True)
class Scales:
    """Representative values of eq (12): multiply a non-dimensional result by these."""

    k_S: float       # valve gain = saturation velocity [cm/sec]
    t_bar: float     # time [sec]
    y_bar: float     # length (control range of the valve without velocity loop) [cm]
    acc_bar: float   # acceleration [cm/sec^2]: a_g = G * acc_bar


def scales(servo: DimensionalServo) -> Scales:
    """The representative values of eq (12).

    Parameters
    ----------
    servo : DimensionalServo
        Valve, cylinder and amplifier (report units, see :class:`DimensionalServo`).

    Returns
    -------
    Scales
        Saturation velocity [cm/sec], time [sec], length [cm] and acceleration
        [cm/sec^2] scales.
    """
    k_S = servo.k_v * servo.w * servo.x_0 / servo.a * math.sqrt(servo.p_S / 2.0)
    t_bar = servo.z_0 / (k_S * servo.k_a * servo.k_fy)
    return Scales(k_S=k_S, t_bar=t_bar, y_bar=servo.z_0 / (servo.k_a * servo.k_fy),
                  acc_bar=k_S / t_bar)


def to_nondimensional(servo: DimensionalServo,
                      treatment: str = "as_written") -> tuple[SoftServo, Scales]:
    """Non-dimensional parameters (tau, C_L, R_f) of a dimensional servo, and its scales.

    Parameters
    ----------
    servo : DimensionalServo
        Valve, cylinder and amplifier (report units).
    treatment : str
        ``"as_written"`` or ``"relief_clip"`` (see :mod:`.model`).

    Returns
    -------
    params : SoftServo
        ``tau``, ``C_L``, ``R_f`` (non-dimensional).
    scales : Scales
        The representative values of eq (12) (units as :func:`scales`).

    Examples
    --------
    >>> s = DimensionalServo(a=10.0, k_v=0.5, w=1.0, x_0=0.05, p_S=70.0, z_0=10.0,
    ...                      k_a=0.5, k_fy=20.0, k_fv=0.5, tau_valve=0.005, m=0.05)
    >>> p, sc = to_nondimensional(s)
    >>> round(p.R_f / (s.k_fv / s.k_fy / sc.t_bar), 12)
    1.0
    """
    sc = scales(servo)
    tau = servo.tau_valve / sc.t_bar
    R_f = (servo.k_fv / servo.k_fy) / sc.t_bar
    C_L = servo.m * sc.k_S ** 2 * servo.k_a * servo.k_fy / (servo.a * servo.z_0 * servo.p_S)
    return SoftServo(tau=tau, C_L=C_L, R_f=R_f, treatment=treatment), sc


def from_nondimensional(params: SoftServo, base: DimensionalServo) -> DimensionalServo:
    """The servo ``base`` with ``tau_valve``, ``m`` and ``k_fv`` set to realise ``params``.

    Valve, cylinder, supply and position loop of ``base`` fix the scales; the valve time
    constant, the load mass and the velocity feedback gain are what the three
    non-dimensional parameters then determine.

    Parameters
    ----------
    params : SoftServo
        Non-dimensional ``tau``, ``C_L``, ``R_f`` to realise.
    base : DimensionalServo
        The servo whose other values are kept (report units).

    Returns
    -------
    DimensionalServo
        ``base`` with ``tau_valve`` [sec], ``m`` [kgf sec^2/cm] and ``k_fv`` [mV sec/cm]
        replaced.
    """
    sc = scales(base)
    m = params.C_L * base.a * base.z_0 * base.p_S / (sc.k_S ** 2 * base.k_a * base.k_fy)
    return replace(base, tau_valve=params.tau * sc.t_bar, m=m,
                   k_fv=params.R_f * sc.t_bar * base.k_fy)
