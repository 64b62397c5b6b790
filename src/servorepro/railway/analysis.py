"""Closed-loop analysis of the vehicle under a controller ``K: y -> u`` (``u = +K y``).

Continuous loops (:func:`closed_loop`), the stability measures of the paper (``alpha_Km``:
largest real part of the controller poles, :func:`controller_alpha`; ``alpha_cm``: of the
closed-loop poles, :func:`spectral_abscissa`), frequency responses ``|x2/x_R|``,
``|phi/x_R|`` (equal to ``|x2'/x_R'|``, ``|phi'/x_R'|`` of the velocity form), stability
ranges over the body mass, sampled-data loops with a discrete controller, and the zeros
of a discrete controller near ``z = 1`` (:func:`channel_zeros`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from .plant import STATE_NAMES, VehicleParameters, plant_matrices, state_space_plant
from .weights import MEASUREMENTS


def _abcd(sys: ct.StateSpace) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    return (np.atleast_2d(np.asarray(sys.A, dtype=float)),
            np.asarray(sys.B, dtype=float).reshape(sys.nstates, sys.ninputs),
            np.asarray(sys.C, dtype=float).reshape(sys.noutputs, sys.nstates),
            np.asarray(sys.D, dtype=float).reshape(sys.noutputs, sys.ninputs))


def measurement_matrix(measured: str) -> NDArray:
    """Rows of the identity selecting the accelerations of ``"y2"`` or ``"y3"``.

    Parameters
    ----------
    measured : str
        ``"y2"`` (body lateral and roll accelerations) or ``"y3"`` (with the bogie
        lateral acceleration).

    Returns
    -------
    ndarray
        ``(ny, 6)`` selection matrix of the vehicle states [-].

    Raises
    ------
    ValueError
        For another ``measured``.
    """
    if measured not in MEASUREMENTS:
        raise ValueError(f"measured must be one of {sorted(MEASUREMENTS)}, got {measured!r}")
    return np.eye(6)[[STATE_NAMES.index(n) for n in MEASUREMENTS[measured]]]


def _loop_matrices(A: NDArray, B: NDArray, K: tuple[NDArray, NDArray, NDArray, NDArray],
                   Cy: NDArray) -> tuple[NDArray, NDArray]:
    """State and disturbance matrices of the plant ``(A, [B1 B2])`` closed with ``u = K y``,
    ``y = Cy x`` (positive feedback), states ``[x; x_K]``."""
    B1, B2 = B[:, :1], B[:, 1:]
    Ak, Bk, Ck, Dk = K
    nk = Ak.shape[0]
    Acl = np.block([[A + B2 @ Dk @ Cy, B2 @ Ck], [Bk @ Cy, Ak]])
    return Acl, np.vstack([B1, np.zeros((nk, 1))])


def _controller(K: ct.StateSpace, measured: str) -> tuple[NDArray, ...]:
    """``A, B, C, D`` of ``K`` and the measurement matrix, the sizes checked."""
    Cy = measurement_matrix(measured)
    Ak, Bk, Ck, Dk = _abcd(K)
    if Bk.shape[1] != Cy.shape[0] or Ck.shape[0] != 1:
        raise ValueError(f"K must map the {Cy.shape[0]} measurements of {measured} to one "
                         f"input, got {K.ninputs} inputs and {K.noutputs} outputs")
    return Ak, Bk, Ck, Dk, Cy


def closed_loop(vehicle: VehicleParameters, K: ct.StateSpace, measured: str) -> ct.StateSpace:
    """Continuous closed loop ``w -> [x0; u]`` with ``u = K y`` (positive feedback).

    The vehicle has no feedthrough to the accelerations (they are states), so the loop is
    well posed for any ``D_K``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle.
    K : control.StateSpace
        Continuous controller ``y -> u``.
    measured : str
        ``"y2"`` or ``"y3"``: the accelerations ``K`` reads.

    Returns
    -------
    control.StateSpace
        Input ``w`` [m/s], outputs the six vehicle states and ``u``.
    """
    *k, Cy = _controller(K, measured)
    Acl, Bcl = _loop_matrices(*plant_matrices(vehicle), tuple(k), Cy)
    Ck, Dk = k[2], k[3]
    nk = k[0].shape[0]
    Ccl = np.vstack([np.hstack([np.eye(6), np.zeros((6, nk))]), np.hstack([Dk @ Cy, Ck])])
    return ct.ss(Acl, Bcl, Ccl, np.zeros((7, 1)), inputs=["w"],
                 outputs=list(STATE_NAMES) + ["u"])


def spectral_abscissa(sys: ct.StateSpace) -> float:
    """Largest real part of the poles (``alpha_cm`` of a closed loop).

    Parameters
    ----------
    sys : control.StateSpace
        A continuous system.

    Returns
    -------
    float
        ``max Re(eig(A))`` [1/s]; ``-inf`` for a static system.
    """
    A = _abcd(sys)[0]
    return float(np.linalg.eigvals(A).real.max()) if A.size else -np.inf


def controller_alpha(K: ct.StateSpace) -> float:
    """``alpha_Km``: largest real part of the controller poles.

    Parameters
    ----------
    K : control.StateSpace
        A continuous controller.

    Returns
    -------
    float
        ``max Re(eig(A_K))`` [1/s] (< 0: a stable controller).
    """
    return spectral_abscissa(K)


def frequency_response(sys: ct.StateSpace, f_hz: ArrayLike) -> NDArray:
    """``G(j 2 pi f)`` at every frequency (batched linear solves).

    Parameters
    ----------
    sys : control.StateSpace
        A continuous system.
    f_hz : array_like
        Frequencies [Hz].

    Returns
    -------
    ndarray
        Complex array ``(noutputs, ninputs, nf)`` in the system's units.
    """
    A, B, C, D = _abcd(sys)
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    n = A.shape[0]
    X = np.linalg.solve(s[:, None, None] * np.eye(n) - A, np.broadcast_to(B, (s.size, *B.shape)))
    return np.moveaxis(C @ X + D, 0, -1)


def displacement_responses(sys: ct.StateSpace, f_hz: ArrayLike) -> dict[str, NDArray]:
    """``|x2/x_R|`` and ``|phi/x_R|`` of a system with input ``w`` and the six vehicle
    states among its outputs (the velocity ratios equal the displacement ratios).

    Parameters
    ----------
    sys : control.StateSpace
        Input ``w`` first; outputs beginning with the six vehicle states
        (:func:`open_loop`, :func:`closed_loop`).
    f_hz : array_like
        Frequencies [Hz].

    Returns
    -------
    dict of str to ndarray
        ``"x2"``: ``|x2/x_R|`` [-]; ``"phi"``: ``|phi/x_R|`` [rad/m], per frequency.
    """
    H = frequency_response(sys, f_hz)
    i2, ip = STATE_NAMES.index("x2_dot"), STATE_NAMES.index("phi_dot")
    return {"x2": np.abs(H[i2, 0]), "phi": np.abs(H[ip, 0])}


def open_loop(vehicle: VehicleParameters) -> ct.StateSpace:
    """The uncontrolled vehicle ``w -> x0``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle.

    Returns
    -------
    control.StateSpace
        Input ``w`` [m/s], outputs the six states of eq (5).
    """
    veh = state_space_plant(vehicle)
    return ct.ss(veh.A, np.asarray(veh.B)[:, :1], np.eye(6), np.zeros((6, 1)))


def mass_sweep(vehicle: VehicleParameters, K: ct.StateSpace, measured: str,
               ratios: ArrayLike, roll_inertia: str = "fixed") -> NDArray:
    """``alpha_cm`` of the loop with the controller fixed and the body mass ``ratio * m2``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle ``K`` was designed for (its ``m2`` is the ratio 1).
    K : control.StateSpace
        Continuous controller ``y -> u``.
    measured : str
        ``"y2"`` or ``"y3"``.
    ratios : array_like
        Body-mass ratios [-] (> 0).
    roll_inertia : {"fixed", "scaled"}
        Whether the roll inertia stays or scales with the mass
        (:meth:`VehicleParameters.with_body_mass`).

    Returns
    -------
    ndarray
        Largest real part of the closed-loop poles [1/s] per ratio (one batched
        eigenvalue computation).
    """
    *k, Cy = _controller(K, measured)
    r = np.asarray(ratios, dtype=float).ravel()
    if r.size == 0:
        return np.zeros(0)
    mats = np.stack([_loop_matrices(*plant_matrices(
        vehicle.with_body_mass(x * vehicle.m2, roll_inertia)), tuple(k), Cy)[0] for x in r])
    return np.linalg.eigvals(mats).real.max(axis=1)


def stability_range(vehicle: VehicleParameters, K: ct.StateSpace, measured: str,
                    roll_inertia: str = "fixed", lo: float = 0.01, hi: float = 20.0,
                    num: int = 200) -> tuple[float, float]:
    """Mass-ratio interval around 1 on which the loop is stable.

    Bracketed on a log grid of ``num`` points from 1 to ``lo`` and from 1 to ``hi``, then
    refined by Brent's method (``xtol`` 1e-6).

    Parameters
    ----------
    vehicle, K, measured, roll_inertia
        As in :func:`mass_sweep`.
    lo, hi : float
        Smallest and largest mass ratio searched [-] (``lo < 1 < hi``).
    num : int
        Grid points on each side of 1.

    Returns
    -------
    tuple of float
        Lower and upper mass-ratio limit [-]; an end without a crossing is returned as the
        grid end (``lo`` or ``hi``); ``(nan, nan)`` when the nominal loop is unstable.
    """
    def alpha(r: float) -> float:
        return float(mass_sweep(vehicle, K, measured, [r], roll_inertia)[0])

    if alpha(1.0) >= 0:
        return (np.nan, np.nan)
    ends = []
    for end in (lo, hi):
        grid = np.geomspace(1.0, end, num)
        values = mass_sweep(vehicle, K, measured, grid[1:], roll_inertia)
        ends.append(_first_crossing(alpha, grid, values, end))
    return ends[0], ends[1]


def _first_crossing(fn: Callable[[float], float], grid: NDArray, values: NDArray,
                    end: float) -> float:
    """Root of ``fn`` by Brent's method between the last grid point with ``fn < 0`` and the
    first one with ``fn >= 0`` (``values = fn(grid[1:])``); ``end`` without a crossing."""
    hit = np.flatnonzero(values >= 0)
    if hit.size == 0:
        return float(end)
    k = int(hit[0]) + 1
    return float(brentq(fn, grid[k - 1], grid[k], xtol=1e-6))


# ---------------------------------------------------------------------- sampled data


@lru_cache(maxsize=64)
def zoh_vehicle(vehicle: VehicleParameters, Ts: float) -> tuple[NDArray, NDArray]:
    """The vehicle sampled with a zero-order hold on ``[w, u]`` (computed once per vehicle
    and period, shared by every controller closed around it).

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle.
    Ts : float
        Sampling period [s].

    Returns
    -------
    A, B : ndarray
        Discrete state matrix (6, 6) and input matrix (6, 2), read-only.
    """
    veh = ct.sample_system(state_space_plant(vehicle), Ts, method="zoh")
    A, B = np.array(veh.A, dtype=float), np.array(veh.B, dtype=float)
    A.flags.writeable = B.flags.writeable = False
    return A, B


def sampled_closed_loop(vehicle: VehicleParameters, Kd: ct.StateSpace,
                        measured: str) -> ct.StateSpace:
    """Discrete loop at the sampling instants: vehicle with zero-order hold on ``u``
    (exact), ``w`` held as well, discrete controller ``Kd`` (``u = +Kd y``).

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle (sampled at ``Kd.dt``, :func:`zoh_vehicle`).
    Kd : control.StateSpace
        Discrete controller ``y -> u``, sampling period ``Kd.dt`` [s].
    measured : str
        ``"y2"`` or ``"y3"``.

    Returns
    -------
    control.StateSpace
        Discrete system ``w -> x0`` (period ``Kd.dt``), states ``[x0; x_K]``.

    Raises
    ------
    ValueError
        If ``Kd`` is continuous or does not map ``measured`` to one input.
    """
    if not Kd.isdtime(strict=True):
        raise ValueError("Kd must be a discrete-time controller (control.StateSpace with dt)")
    Ts = float(Kd.dt)
    *k, Cy = _controller(Kd, measured)
    Acl, Bcl = _loop_matrices(*zoh_vehicle(vehicle, Ts), tuple(k), Cy)
    nk = k[0].shape[0]
    Ccl = np.hstack([np.eye(6), np.zeros((6, nk))])
    return ct.ss(Acl, Bcl, Ccl, np.zeros((6, 1)), Ts)


def spectral_radius(sys: ct.StateSpace) -> float:
    """Largest pole modulus of a discrete system (stable when < 1).

    Parameters
    ----------
    sys : control.StateSpace
        A discrete system.

    Returns
    -------
    float
        ``max |eig(A)|`` [-].
    """
    return float(np.abs(np.linalg.eigvals(_abcd(sys)[0])).max())


def sampled_response(vehicle: VehicleParameters, Kd: ct.StateSpace, measured: str,
                     f_hz: ArrayLike) -> dict[str, NDArray]:
    """``|x2/x_R|``, ``|phi/x_R|`` of the sampled-data loop, fundamental component.

    The continuous vehicle is driven by ``x_R`` and by the held controller output; the
    controller sees the sampled accelerations. Keeping only the fundamental (aliases of
    the sampled measurement dropped, valid well below the Nyquist frequency) the loop
    gain is ``H(jw) = Kd(e^{jwT}) (1 - e^{-jwT})/(jwT)`` and
    ``x = P_xw w + P_xu H (1 - P_yu H)^{-1} P_yw w``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The continuous vehicle.
    Kd : control.StateSpace
        Discrete controller ``y -> u``, sampling period ``Kd.dt`` [s].
    measured : str
        ``"y2"`` or ``"y3"``.
    f_hz : array_like
        Frequencies [Hz], well below the Nyquist frequency ``1/(2 Kd.dt)``.

    Returns
    -------
    dict of str to ndarray
        ``"x2"``: ``|x2/x_R|`` [-]; ``"phi"``: ``|phi/x_R|`` [rad/m] (meaningful only when
        the loop is stable, :func:`spectral_radius` < 1).
    """
    Ts = float(Kd.dt)
    f = np.asarray(f_hz, dtype=float)
    w = 2 * np.pi * f
    z = np.exp(1j * w * Ts)
    Ak, Bk, Ck, Dk = _abcd(Kd)
    nk = Ak.shape[0]
    Kz = Ck @ np.linalg.solve(z[:, None, None] * np.eye(nk) - Ak,
                              np.broadcast_to(Bk, (z.size, *Bk.shape))) + Dk  # (nf, 1, ny)
    hold = (1 - np.exp(-1j * w * Ts)) / (1j * w * Ts)
    Hs = Kz[:, 0, :] * hold[:, None]  # (nf, ny)
    veh = state_space_plant(vehicle)
    P = frequency_response(veh, f)  # (6, 2, nf)
    Cy = measurement_matrix(measured)
    Pyw = np.einsum("ij,jf->fi", Cy, P[:, 0, :])
    Pyu = np.einsum("ij,jf->fi", Cy, P[:, 1, :])
    u = (Hs * Pyw).sum(axis=1) / (1 - (Hs * Pyu).sum(axis=1))
    X = P[:, 0, :] + P[:, 1, :] * u[None, :]
    i2, ip = STATE_NAMES.index("x2_dot"), STATE_NAMES.index("phi_dot")
    return {"x2": np.abs(X[i2]), "phi": np.abs(X[ip])}


def band_mean_db(f_hz: ArrayLike, magnitude: ArrayLike, band: tuple[float, float]) -> float:
    """Mean of ``20 log10(magnitude)`` [dB] over the samples with ``band[0] <= f <= band[1]``.

    Parameters
    ----------
    f_hz : array_like
        Frequencies [Hz] of the samples.
    magnitude : array_like
        Magnitudes [-] at ``f_hz``.
    band : tuple of float
        Lower and upper band edge [Hz].

    Returns
    -------
    float
        The band mean [dB]; ``nan`` when a magnitude in the band is ``nan``.

    Raises
    ------
    ValueError
        When no sample lies in the band.
    """
    f = np.asarray(f_hz, dtype=float)
    sel = (f >= band[0]) & (f <= band[1])
    if not sel.any():
        raise ValueError(f"no frequency sample in the band {band} Hz")
    return float(np.mean(20 * np.log10(np.asarray(magnitude, dtype=float)[sel])))


@dataclass(frozen=True)
class SampledLoop:
    """A discrete controller closed around the ZOH-sampled vehicle (:func:`sampled_loop`).

    ``rho`` is the spectral radius of the loop, ``unstable_hz`` the frequencies [Hz] of
    its modes with ``|z| >= 1`` (rounded to 0.1 Hz), ``f_hz`` the frequency grid [Hz] and
    ``x2``, ``phi`` the responses ``|x2/x_R|`` [-], ``|phi/x_R|`` [rad/m] there
    (fundamental component; ``nan`` when the loop is unstable: no steady state).
    """

    rho: float
    unstable_hz: tuple[float, ...]
    f_hz: NDArray
    x2: NDArray
    phi: NDArray

    @property
    def stable(self) -> bool:
        """Whether every pole of the sampled loop lies inside the unit circle."""
        return self.rho < 1.0

    def band_mean_db(self, band: tuple[float, float]) -> float:
        """Band mean of ``x2`` [dB] (:func:`band_mean_db`).

        Parameters
        ----------
        band : tuple of float
            (low, high) frequency band [Hz].

        Returns
        -------
        float
            The band mean [dB]; ``nan`` when the loop is unstable.
        """
        return band_mean_db(self.f_hz, self.x2, band) if self.stable else float("nan")

    def describe(self) -> str:
        """The spectral radius as text (with the unstable modes' frequencies)."""
        if self.stable:
            return f"{self.rho:.7f} (1 − ρ = {1 - self.rho:.3g})"
        return (f"{self.rho:.3g}, UNSTABLE (modes with |z| ≥ 1 at "
                + ", ".join(f"{h:.1f}" for h in self.unstable_hz) + " Hz)")


def sampled_loop(vehicle: VehicleParameters, Kd: ct.StateSpace, measured: str,
                 f_hz: ArrayLike) -> SampledLoop:
    """Eigen-analysis and frequency response of the sampled-data loop with ``Kd``.

    Parameters
    ----------
    vehicle : VehicleParameters
        The vehicle (continuous; sampled with a zero-order hold at ``Kd.dt``).
    Kd : control.StateSpace
        Discrete controller ``y -> u`` (``u = +Kd y``), sampling period ``Kd.dt`` [s].
    measured : str
        ``"y2"`` or ``"y3"``.
    f_hz : array_like
        Frequencies [Hz] of the responses.

    Returns
    -------
    SampledLoop
        Spectral radius, unstable-mode frequencies [Hz] and, when stable, the responses.
    """
    Ts = float(Kd.dt)
    f = np.asarray(f_hz, dtype=float)
    ev = np.linalg.eigvals(np.asarray(sampled_closed_loop(vehicle, Kd, measured).A))
    rho = float(np.abs(ev).max())
    hz = sorted({round(float(abs(np.angle(e))) / (2 * np.pi * Ts), 1) for e in ev
                 if abs(e) >= 1.0})
    if rho >= 1.0:  # no steady-state response
        nan = np.full_like(f, np.nan)
        return SampledLoop(rho, tuple(hz), f, nan, nan)
    r = sampled_response(vehicle, Kd, measured, f)
    return SampledLoop(rho, (), f, r["x2"], r["phi"])


def min_stable_level(levels: Sequence[float], stable: Sequence[bool]) -> float:
    """Smallest level of a grid above which every level is stable: the paper's 'stable
    down to gamma = ...' read on a sweep.

    Parameters
    ----------
    levels : sequence of float
        The grid levels (e.g. the weight gain gamma [-]), in any order.
    stable : sequence of bool
        Whether the design at each level is stable.

    Returns
    -------
    float
        The smallest level of the unbroken stable run from the largest level down;
        ``nan`` when the largest level is unstable.
    """
    lv = np.asarray(levels, dtype=float)
    st = np.asarray(stable, dtype=bool)
    order = np.argsort(lv)[::-1]
    best = np.nan
    for k in order:
        if not st[k]:
            break
        best = lv[k]
    return float(best)


# ---------------------------------------------------------------------- controller zeros


@dataclass(frozen=True)
class ChannelZeros:
    """Zeros of one channel ``u/y_i`` of a discrete MISO controller, seen from ``z = 1``.

    ``nearest_real_zero`` is the real zero closest to ``z = 1`` (``nan`` when the channel
    has none), ``zero_distance`` its distance ``|1 - z|`` (``inf`` when none),
    ``nearest_pole`` the controller pole closest to that zero and ``pole_gap`` their
    distance (a small gap relative to ``zero_distance`` is a near cancellation).
    """

    channel: int
    zeros: NDArray
    nearest_real_zero: float
    zero_distance: float
    nearest_pole: complex
    pole_gap: float


def channel_zeros(Kd: ct.StateSpace, real_tol: float = 1e-3) -> list[ChannelZeros]:
    """Finite (invariant) zeros of every channel ``u/y_i`` of a discrete controller
    ``Kd: y -> u`` and the real zero of each channel nearest to ``z = 1``.

    A zero counts as real when ``|Im z| <= real_tol * |1 - z|``: a double real zero split
    by rounding into a pair with a negligible imaginary part stays real, at any distance
    from 1. The zeros of the realisation include decoupling zeros, which cancel a pole
    exactly (``pole_gap`` at rounding level).

    Parameters
    ----------
    Kd : control.StateSpace
        Discrete controller ``y -> u`` with one output.
    real_tol : float
        Relative imaginary part [-] below which a zero counts as real.

    Returns
    -------
    list of ChannelZeros
        One per measurement channel, in order.

    Raises
    ------
    ValueError
        If ``Kd`` is continuous, has more than one output, or ``real_tol`` is not in
        ``[0, 1)``.
    """
    if not Kd.isdtime(strict=True):
        raise ValueError("Kd must be a discrete-time controller (control.StateSpace with dt)")
    if Kd.noutputs != 1:
        raise ValueError(f"Kd must have one output (u), got {Kd.noutputs}")
    if not (0.0 <= real_tol < 1.0):
        raise ValueError(f"real_tol must be in [0, 1), got {real_tol}")
    A, B, C, D = _abcd(Kd)
    poles = np.linalg.eigvals(A) if A.size else np.array([], dtype=complex)
    out = []
    for i in range(B.shape[1]):
        zeros = np.sort_complex(np.asarray(
            ct.ss(A, B[:, i:i + 1], C, D[:, i:i + 1], Kd.dt).zeros(), dtype=complex))
        dist = np.abs(1.0 - zeros)
        real = np.abs(zeros.imag) <= real_tol * dist
        if not real.any():
            out.append(ChannelZeros(i, zeros, float("nan"), float("inf"), complex("nan"),
                                    float("nan")))
            continue
        k = np.flatnonzero(real)[np.argmin(dist[real])]
        z0 = float(zeros[k].real)
        pole = complex(poles[np.argmin(np.abs(poles - z0))]) if poles.size else complex("nan")
        out.append(ChannelZeros(i, zeros, z0, float(abs(1.0 - z0)), pole, float(abs(pole - z0))))
    return out


def tustin_to_s(z: ArrayLike, Ts: float) -> NDArray:
    """Continuous-time equivalent ``s = (2/Ts)(z - 1)/(z + 1)`` of a Tustin-mapped point.

    Parameters
    ----------
    z : array_like
        Points of the z-plane [-].
    Ts : float
        Sampling period [s].

    Returns
    -------
    ndarray
        The points ``s`` [1/s].
    """
    z = np.asarray(z)
    return 2.0 / Ts * (z - 1.0) / (z + 1.0)
