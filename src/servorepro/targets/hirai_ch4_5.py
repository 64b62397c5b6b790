"""Figures of 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」, chapters 4-5: the
relay servo with backlash (Figs 4.4-4.21) and the servo with Coulomb friction and backlash
(Figs 5.4-5.10).

Each figure is ``compute_* -> data``, ``plot_* -> Figure`` and checks evaluated at the
reference entries' ``at:`` points (dispatch on ``at.what``). Figures of one shape share one
builder made by a factory (``region_builder``, ``self_oscillation_builder``,
``loci_builder``), registered explicitly per target. The numerics live in
:mod:`servorepro.nonlinear.backlash`, :mod:`~servorepro.nonlinear.friction_backlash`,
:mod:`~servorepro.nonlinear.backlash_stability` and :mod:`~servorepro.nonlinear.fourier`;
the event-driven simulations of :mod:`~servorepro.nonlinear.backlash_sim` give the
independent values that the reference entries of kind ``derived`` compare with.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from .. import grids
from ..figures import new_figure
from ..fileio import InputError
from ..nonlinear import backlash as bl
from ..nonlinear import backlash_sim as sim
from ..nonlinear import backlash_stability as bs
from ..nonlinear import fourier
from ..nonlinear import friction_backlash as fb
from ..registry import TargetResult, target

if TYPE_CHECKING:
    from matplotlib.figure import Figure

Entries = dict[str, dict]
Builder = Callable[[dict[str, Any], Entries], TargetResult]


def _part(settings: dict[str, Any], key: str) -> tuple[float, float, dict[str, Any]]:
    """``KM, T1`` and the block ``key`` of ``{"ch4_5": {"motor": ..., key: ...}}``."""
    s = settings["ch4_5"]
    return s["motor"]["KM"], s["motor"]["T1"], s[key]


def _curves(p: dict[str, Any], family: str) -> list[dict[str, float]]:
    """One dict of scalar parameters per curve: the key ``family`` holds the list."""
    return [{**{k: v for k, v in p.items() if k in ("b", "h", "L")}, family: x}
            for x in p[family]]


def _bhl(at: dict[str, Any]) -> tuple[float, float, float]:
    return float(at.get("b", 0.0)), float(at.get("h", 0.0)), float(at.get("L", 0.0))


def _decreasing(values: list[float]) -> bool:
    return bool(np.all(np.diff(values) < 0))


def _evaluate(entries: Entries, value: Callable[[str, dict[str, Any]], tuple[Any, str | None]]
              ) -> tuple[dict[str, Any], dict[str, str]]:
    """``obtained`` and ``notes`` of every entry from ``value(id, at) -> (value, note)``."""
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        obtained[eid], note = value(eid, e.get("at", {}))
        if note:
            notes[eid] = note
    return obtained, notes


def _named(build: Builder, key: str) -> Builder:
    """Name a factory-made builder after its figure (tracebacks, profiles)."""
    build.__name__ = build.__qualname__ = key
    return build


def _unknown(eid: str, what: Any, allowed: str) -> InputError:
    return InputError(f"reference entry {eid}: at.what = {what!r} is not one of {allowed}")


# ---------------------------------------------------------------- chapter 4: Fig 4.4
@dataclass(frozen=True)
class MotorWave:
    """Exact (4.3) and fundamental (4.4) motor position over two half periods, and the
    last simulated period from rest."""

    omega: float
    t: np.ndarray
    z: np.ndarray
    z1: np.ndarray
    t_sim: np.ndarray
    z_sim: np.ndarray


@lru_cache(maxsize=8)
def _square_wave_sim(KM: float, T1: float, w: float) -> tuple[np.ndarray, np.ndarray]:
    return sim.square_wave_motor(KM, T1, w)


def compute_fig4_4(KM: float, T1: float, w: float, n_points: int) -> MotorWave:
    """Exact (4.3) and fundamental (4.4) motor position over one input period, and the
    last simulated period from rest.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    w : float
        Angular frequency of the relay square wave [rad/s].
    n_points : int
        Points of the period.

    Returns
    -------
    MotorWave
        ``t`` [s] and ``z``, ``z1`` [rad] of shape (n_points,), and the simulated ``t_sim``,
        ``z_sim``.
    """
    t = np.linspace(0, 2 * np.pi / w, n_points)
    t_sim, z_sim = _square_wave_sim(KM, T1, w)
    return MotorWave(w, t, bl.motor_waveform(t, w, KM, T1),
                     bl.motor_fundamental_waveform(t, w, KM, T1), t_sim, z_sim)


def plot_fig4_4(d: MotorWave) -> Figure:
    """Z(t), Z1(t) and every 20th simulated point.

    Parameters
    ----------
    d : MotorWave
        The data of :func:`compute_fig4_4`.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    ax.plot(d.t, d.z, "k-", label="Z(t), exact (4.3)")
    ax.plot(d.t, d.z1, "--", color="C0", label="Z1(t), fundamental (4.4)")
    ax.plot(d.t_sim[::20], d.z_sim[::20], "o", mfc="none", color="C3", ms=5,
            label="simulation (20 periods from rest)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("motor position Z")
    ax.set_xlim(0, d.t[-1])
    ax.legend(fontsize=8)
    return fig


def _fig4_4_value(eid: str, at: dict[str, Any], KM: float, T1: float
                  ) -> tuple[Any, str | None]:
    what, w = at.get("what"), at.get("omega")
    if what == "z":
        return float(bl.motor_waveform(np.asarray([at["t"]]), w, KM, T1)[0]), None
    P = bl.motor_fundamental(w, KM, T1)
    if what == "amplitude":
        return float(np.abs(P)), None
    if what == "phase":
        return float(np.angle(P)), None
    if what == "fourier":
        c = fourier.sine_phasor(lambda t: bl.motor_waveform(t, w, KM, T1), w, n=at["n"])
        return abs(c - P) / abs(P), None
    if what == "sim":
        t_sim, z_sim = _square_wave_sim(KM, T1, w)
        return float(np.max(np.abs(z_sim - bl.motor_waveform(t_sim, w, KM, T1)))), None
    if what == "distortion":  # L1736 "small ω"
        return bl.fundamental_distortion(w, KM, T1), None
    raise _unknown(eid, what, "z, amplitude, phase, fourier, sim, distortion")


@target("hirai_fig4_4", entries=True)
def fig4_4(settings: dict[str, Any], entries: Entries) -> TargetResult:
    """Build Fig 4.4: computed Z(t) and Z1(t) (KM = 50, T1 = 0.1, ω = 5).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``motor``, ``fig4_4``. An entry whose id or ``at:`` point it
    cannot evaluate raises InputError.
    """
    KM, T1, p = _part(settings, "fig4_4")
    d = compute_fig4_4(KM, T1, p["omega"], p["n_points"])
    table = pd.DataFrame({"t_s": d.t, "z": d.z, "z1": d.z1,
                          "z_sim": np.interp(d.t, d.t_sim, d.z_sim)})
    obtained, notes = _evaluate(entries, lambda eid, at: _fig4_4_value(eid, at, KM, T1))
    return TargetResult(table, plot_fig4_4(d), obtained, notes,
                        parameters=f"KM = {KM}, T1 = {T1} s, ω = {d.omega} rad/s (printed)")


# ---------------------------------------------------------------- Figs 4.6, 4.7, 4.11-4.16
@dataclass(frozen=True)
class Region:
    """A_c(ω) (DF) and the semi-exact bound per curve of the family, on the ω grid."""

    family: str
    omega: np.ndarray
    curves: list[pd.DataFrame]


def compute_region(KM: float, T1: float, p: dict[str, Any]) -> Region:
    """A_c(ω) (DF) and the semi-exact bound per curve of the family, left of each
    curve's no-output frequency ω' (NaN beyond it).

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    p : dict
        The config block of the figure: ``omega`` (grid [rad/s]), ``b``, ``h``, ``L`` [s];
        the one given as a list is the family.

    Returns
    -------
    Region
        The family key (``"b"`` or ``"L"``), the ω grid and one table per curve (columns
        ``b, h, L_s, omega_rad_s, A_c, A_semi_exact, omega_dash``).
    """
    family = "b" if isinstance(p["b"], list) else "L"
    w = grids.linear(p["omega"])
    curves = []
    for c in _curves(p, family):
        b, h, L = c["b"], c["h"], c["L"]
        w_dash = bl.no_output_frequency(b, KM, T1, L)
        ok = w < w_dash
        ac = np.where(ok, bl.forced_boundary(w, b, h, KM, T1, L), np.nan)
        semi = np.where(ok, bl.semi_exact_bound(w, b, h, KM, T1, L), np.nan)
        curves.append(pd.DataFrame({"b": b, "h": h, "L_s": L, "omega_rad_s": w, "A_c": ac,
                                    "A_semi_exact": semi, "omega_dash": w_dash}))
    return Region(family, w, curves)


def plot_region(d: Region, simulated: list[tuple[float, float, bool]],
                A_range: list[float]) -> Figure:
    """The family, its no-output limits and the simulated points ``(ω, A, period-1)``.

    Parameters
    ----------
    d : Region
        The data of :func:`compute_region`.
    simulated : list of tuple
        ``(ω [rad/s], A, period-1 verdict)`` of the simulated entries.
    A_range : list of float
        Limits of the (log) amplitude axis.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure(width=7.5, height=5.0)
    w = d.omega
    for i, c in enumerate(d.curves):
        x = c.iloc[0]
        lab = f"b = {x.b}" if d.family == "b" else f"L = {x.L_s} s"
        ax.plot(w, c.A_c, "-", color=f"C{i}", label=f"{lab}: $A_c$ (DF)")
        ax.plot(w, c.A_semi_exact, ":", color=f"C{i}", lw=1)
        if np.isfinite(x.omega_dash) and x.omega_dash <= w[-1]:
            ax.axvline(x.omega_dash, color=f"C{i}", ls="--", lw=1)
    ax.plot([], [], "k:", lw=1, label="semi-exact bound |z(T) − b − h/2| (check)")
    ax.plot([], [], "k--", lw=1, label="no-output limit (dashed)")
    for w_s, A, ok in simulated:
        ax.plot(w_s, A, "o" if ok else "x", color="k", ms=7, mfc="none")
    ax.plot([], [], "ko", mfc="none", label="simulation: period-1")
    ax.plot([], [], "kx", label="simulation: not period-1")
    ax.set_yscale("log")
    ax.set_ylim(A_range)
    ax.set_xlim(w[0], w[-1])
    ax.set_xlabel("input angular frequency ω [rad/s]")
    ax.set_ylabel("input amplitude A")
    ax.legend(fontsize=7, ncol=2, loc="lower left")
    return fig


def _family_trend(at: dict[str, Any], KM: float, T1: float) -> tuple[bool, str]:
    """``limit_decreasing``: ω_dash falls along the family; ``area_decreasing``: so does
    the area under A_c on the grid ``at.omega``."""
    fam = at["family"]
    vals = []
    for x in at[fam]:
        b, h, L = _bhl({**at, fam: x})
        wd = bl.no_output_frequency(b, KM, T1, L)
        if at["what"] == "limit_decreasing":
            vals.append(wd)
            continue
        w = grids.linear(at["omega"])
        ac = np.where(w < wd, bl.forced_boundary(w, b, h, KM, T1, L), 0.0)
        vals.append(float(np.trapezoid(np.nan_to_num(ac), w)))
    return _decreasing(vals), f"{fam} = {at[fam]}: " + ", ".join(f"{v:.4g}" for v in vals)


def _input_amplitude(at: dict[str, Any], KM: float, T1: float) -> tuple[float, float]:
    """The entry's input amplitude ``A`` (``at.A`` or ``at.A_over_Ac`` x A_c) and A_c."""
    b, h, L = _bhl(at)
    ac = float(bl.forced_boundary(at["omega"], b, h, KM, T1, L))
    return (at["A"] if "A" in at else at["A_over_Ac"] * ac), ac


def _period_one(at: dict[str, Any], KM: float, T1: float) -> tuple[bool, str]:
    """The simulated verdict at the entry's ``(ω, A)`` and a note."""
    b, h, L = _bhl(at)
    w = at["omega"]
    A, ac = _input_amplitude(at, KM, T1)
    semi = float(bl.semi_exact_bound(w, b, h, KM, T1, L))
    return sim.is_period_one(KM, T1, b, h, L, A, w), (
        f"A = {A:.4f} = {A / ac:.3f} x A_c(DF) {ac:.4f}; semi-exact bound {semi:.4f}")


def _region_value(eid: str, at: dict[str, Any], KM: float, T1: float
                  ) -> tuple[Any, str | None]:
    """One region entry, evaluated at its ``at:`` point (dispatch on ``at.what``)."""
    what = at.get("what")
    if what in ("limit_decreasing", "area_decreasing"):
        return _family_trend(at, KM, T1)
    b, h, L = _bhl(at)
    if what == "omega_dash":
        return bl.no_output_frequency(b, KM, T1, L), None
    if what == "ac_zero":
        return bl.self_oscillation_df(b, h, KM, T1, L)[0], None
    if what == "A_c":
        return float(bl.forced_boundary(at["omega"], b, h, KM, T1, L)), None
    if what == "period_one":
        return _period_one(at, KM, T1)
    raise _unknown(eid, what, "omega_dash, ac_zero, A_c, period_one, limit_decreasing, "
                   "area_decreasing")


def region_builder(key: str) -> Builder:
    """The builder of a region figure (Figs 4.6, 4.7, 4.11-4.16): the least input
    amplitude of the fundamental-harmonic forced oscillation.

    Parameters
    ----------
    key : str
        The config block of the figure (``"fig4_6"``, ...).

    Returns
    -------
    Builder
        ``build(settings, entries) -> TargetResult``, named after ``key``.
    """

    def build(settings: dict[str, Any], entries: Entries) -> TargetResult:
        KM, T1, p = _part(settings, key)
        d = compute_region(KM, T1, p)
        obtained, notes = _evaluate(entries, lambda eid, at: _region_value(eid, at, KM, T1))
        simulated = [(e["at"]["omega"], _input_amplitude(e["at"], KM, T1)[0], obtained[eid])
                     for eid, e in entries.items() if e.get("at", {}).get("what")
                     == "period_one"]
        fixed = {k: p[k] for k in ("b", "h", "L") if k != d.family}
        params = (f"KM = {KM}, T1 = {T1} s, " + ", ".join(f"{k} = {v}" for k, v in fixed.items())
                  + f"; family {d.family} = {p[d.family]}; fundamental harmonic above the "
                  "curve and left of the dashed line")
        return TargetResult(pd.concat(d.curves, ignore_index=True),
                            plot_region(d, simulated, p["A_range"]), obtained, notes,
                            parameters=params)

    return _named(build, key)


fig4_6 = target("hirai_fig4_6", entries=True)(region_builder("fig4_6"))
fig4_7 = target("hirai_fig4_7", entries=True)(region_builder("fig4_7"))
fig4_11 = target("hirai_fig4_11", entries=True)(region_builder("fig4_11"))
fig4_12 = target("hirai_fig4_12", entries=True)(region_builder("fig4_12"))
fig4_13 = target("hirai_fig4_13", entries=True)(region_builder("fig4_13"))
fig4_14 = target("hirai_fig4_14", entries=True)(region_builder("fig4_14"))
fig4_15 = target("hirai_fig4_15", entries=True)(region_builder("fig4_15"))
fig4_16 = target("hirai_fig4_16", entries=True)(region_builder("fig4_16"))


# ---------------------------------------------------------------- Figs 4.8, 4.17, 4.18
@lru_cache(maxsize=256)
def _df_omega(b: float, h: float, L: float, KM: float, T1: float) -> float:
    return bl.self_oscillation_df(b, h, KM, T1, L)[0]


def _df_on_grid(b_grid: np.ndarray, h: float, L: float, KM: float, T1: float) -> np.ndarray:
    return np.array([_df_omega(float(b), h, L, KM, T1) for b in b_grid])


@lru_cache(maxsize=16)
def _sim_frequency(b: float, h: float, L: float, KM: float, T1: float) -> float:
    """Self-oscillation frequency of the simulated loop (start z = 3, θ = 3 − b)."""
    traj = sim.RelayBacklashLoop(KM, T1, b, h, L).simulate(3.0, 3.0 - b, 4.0)
    return sim.switch_frequency(traj, "relay+", 2.0)


@dataclass(frozen=True)
class SelfOscillation:
    """ω0(b) per curve of the family (DF and exact) and one simulated point."""

    family: str
    b: np.ndarray
    curves: list[pd.DataFrame]
    sim_point: tuple[float, float, float, float]   # b, h, L, simulated ω0


def compute_self_oscillation(KM: float, T1: float, p: dict[str, Any]) -> SelfOscillation:
    """ω0(b) per curve of the family, by the DF (author's method) and the exact
    periodic solution, and one simulated point.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    p : dict
        The config block: ``b`` (grid of backlash half-widths), ``h``, ``L`` [s] (the one
        given as a list is the family) and ``sim = [b, h, L]``.

    Returns
    -------
    SelfOscillation
        The family key, the b grid, one table per curve (columns ``h, L_s, b, omega0_df,
        omega0_exact`` [rad/s]) and ``(b, h, L, simulated ω0)``.
    """
    family = "h" if isinstance(p["h"], list) else "L"
    b_grid = grids.linear(p["b"])
    curves = []
    for c in _curves(p, family):
        h, L = c["h"], c["L"]
        df = _df_on_grid(b_grid, h, L, KM, T1)
        ex = np.array([bl.self_oscillation_exact(b, h, KM, T1, L) for b in b_grid])
        curves.append(pd.DataFrame({"h": h, "L_s": L, "b": b_grid, "omega0_df": df,
                                    "omega0_exact": ex}))
    b_s, h_s, L_s = p["sim"]
    return SelfOscillation(family, b_grid, curves,
                           (b_s, h_s, L_s, _sim_frequency(b_s, h_s, L_s, KM, T1)))


def plot_self_oscillation(d: SelfOscillation, omega_max: float) -> Figure:
    """ω0 against b per curve (DF solid, exact dashed) and the simulated point.

    Parameters
    ----------
    d : SelfOscillation
        The data of :func:`compute_self_oscillation`.
    omega_max : float
        Upper limit of the ω0 axis [rad/s].

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    for i, c in enumerate(d.curves):
        x = c.iloc[0]
        lab = f"h = {x.h}" if d.family == "h" else f"L = {x.L_s} s"
        ax.plot(d.b, c.omega0_df, "-", color=f"C{i}", label=f"{lab} (DF, author's method)")
        ax.plot(d.b, np.where(np.isfinite(c.omega0_exact), c.omega0_exact, np.nan), "--",
                color=f"C{i}", lw=1)
    ax.plot([], [], "k--", lw=1, label="exact periodic solution (check)")
    b_s, h_s, L_s, w_s = d.sim_point
    ax.plot(b_s, w_s, "k*", ms=10, label=f"simulation (b={b_s}, h={h_s}, L={L_s})")
    ax.set_xlabel("backlash half-width b")
    ax.set_ylabel(r"self-oscillation angular frequency $\omega_0$ [rad/s]")
    ax.set_ylim(0, omega_max)
    ax.legend(fontsize=7)
    return fig


def _simulated_value(what: str, b: float, h: float, L: float, KM: float, T1: float
                     ) -> tuple[float, str]:
    if what == "sim_vs_exact":
        w_ex = bl.self_oscillation_exact(b, h, KM, T1, L)
        w_sim = _sim_frequency(b, h, L, KM, T1)
        return abs(w_sim - w_ex) / w_ex, f"simulated {w_sim:.5f}, exact {w_ex:.5f}"
    # L1857: backlash b (relay hysteresis h) against no backlash, hysteresis h + 2b
    h2 = h + 2 * b
    w1, w2 = _sim_frequency(b, h, L, KM, T1), _sim_frequency(0.0, h2, L, KM, T1)
    d1, d2 = _df_omega(b, h, L, KM, T1), _df_omega(0.0, h2, L, KM, T1)
    return abs(w1 - w2) / w2, (f"simulated ω0: b = {b:g}, h = {h:g}: {w1:.5f}; b = 0, "
                               f"h = {h2:g}: {w2:.5f} (DF {d1:.3f} / {d2:.3f})")


def _curve_trend(what: str, at: dict[str, Any], KM: float, T1: float) -> tuple[bool, str]:
    """The claims on the DF curves over the grid ``at.b`` (family ``at.h`` or ``at.L``)."""
    grid = grids.linear(at["b"])
    pos = grid > 0
    hs = at["h"] if isinstance(at["h"], list) else [at["h"]]
    Ls = at["L"] if isinstance(at["L"], list) else [at["L"]]
    curves = np.array([_df_on_grid(grid, hh, LL, KM, T1) for hh in hs for LL in Ls])
    if what == "decreasing_in_b":
        ok = all(_decreasing(list(c[pos][np.isfinite(c[pos])])) for c in curves)
        return ok, f"{curves.shape[0]} curves, {int(pos.sum())} b > 0 grid points"
    if what == "decreasing_in_family":
        ok = bool(np.all(np.diff(curves[:, pos], axis=0) < 0))
        return ok, f"family {at['family']} = {at[at['family']]} at every grid b > 0"
    c = curves[0]  # needs_backlash
    return bool(np.isnan(c[0]) and np.all(np.isfinite(c[pos]))), (
        f"b = 0: {c[0]}; smallest grid b = {grid[pos][0]:g}: {c[pos][0]:.3f}")


def _self_value(eid: str, at: dict[str, Any], KM: float, T1: float
                ) -> tuple[Any, str | None]:
    """One self-oscillation entry, evaluated at its ``at:`` point (dispatch on ``at.what``)."""
    what = at.get("what")
    if what in ("decreasing_in_b", "decreasing_in_family", "needs_backlash"):
        return _curve_trend(what, at, KM, T1)
    b, h, L = _bhl(at)
    if what == "omega0_df":
        return _df_omega(b, h, L, KM, T1), None
    if what == "omega0_exact":
        return bl.self_oscillation_exact(b, h, KM, T1, L), None
    if what in ("sim_vs_exact", "sim_hysteresis_equivalent"):
        return _simulated_value(what, b, h, L, KM, T1)
    if what == "exists":
        w0 = _df_omega(b, h, L, KM, T1)
        return bool(np.isfinite(w0)), f"DF ω0 = {w0:.4f}"
    raise _unknown(eid, what, "omega0_df, omega0_exact, sim_vs_exact, "
                   "sim_hysteresis_equivalent, exists, decreasing_in_b, decreasing_in_family, "
                   "needs_backlash")


def self_oscillation_builder(key: str) -> Builder:
    """The builder of a self-oscillation figure (Figs 4.8, 4.17, 4.18): ω0 against the
    backlash b for a family of h or L.

    Parameters
    ----------
    key : str
        The config block of the figure.

    Returns
    -------
    Builder
        ``build(settings, entries) -> TargetResult``, named after ``key``.
    """

    def build(settings: dict[str, Any], entries: Entries) -> TargetResult:
        KM, T1, p = _part(settings, key)
        d = compute_self_oscillation(KM, T1, p)
        obtained, notes = _evaluate(entries, lambda eid, at: _self_value(eid, at, KM, T1))
        fixed = "h" if d.family == "L" else "L"
        params = f"KM = {KM}, T1 = {T1} s, {fixed} = {p[fixed]}; family {d.family} = {p[d.family]}"
        return TargetResult(pd.concat(d.curves, ignore_index=True),
                            plot_self_oscillation(d, p["omega_max"]), obtained, notes,
                            parameters=params)

    return _named(build, key)


fig4_8 = target("hirai_fig4_8", entries=True)(self_oscillation_builder("fig4_8"))
fig4_17 = target("hirai_fig4_17", entries=True)(self_oscillation_builder("fig4_17"))
fig4_18 = target("hirai_fig4_18", entries=True)(self_oscillation_builder("fig4_18"))


# ---------------------------------------------------------------- Figs 4.20, 4.21
@dataclass(frozen=True)
class Loci:
    """The printed case: frequency locus, amplitude loci (one per ω_p), intersection P."""

    b: float
    L: float
    omega: np.ndarray
    a: np.ndarray
    G: np.ndarray
    omega_p: list[float]
    N: list[np.ndarray]
    w0: float
    a0: float


def compute_loci(KM: float, T1: float, p: dict[str, Any]) -> Loci:
    """The printed case of Figs 4.20, 4.21: frequency locus G(jω), the amplitude loci
    (one per ω_p) and the DF intersection P.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    p : dict
        The config block: ``b``, ``L`` [s] (default 0), ``omega`` and ``a`` grids,
        ``omega_p`` (used when L > 0).

    Returns
    -------
    Loci
        The loci and P's ``w0`` [rad/s] and ``a0``.
    """
    b, L = p["b"], p.get("L", 0.0)
    w, a = grids.linear(p["omega"]), grids.linear(p["a"])
    omega_p = p.get("omega_p", [0.0]) if L > 0 else [0.0]
    w0, a0 = bl.self_oscillation_df(b, 0.0, KM, T1, L)
    return Loci(b, L, w, a, bl.frequency_locus(w, T1), omega_p,
                [bl.amplitude_locus(a, b, KM, L, wp) for wp in omega_p], w0, a0)


def loci_table(d: Loci) -> pd.DataFrame:
    """The loci as tidy rows.

    Parameters
    ----------
    d : Loci
        The data of :func:`compute_loci`.

    Returns
    -------
    pandas.DataFrame
        Columns ``locus`` (``G`` or ``amplitude omega_p=...``), ``parameter`` (ω or a),
        ``re``, ``im``.
    """
    rows = [pd.DataFrame({"locus": "G", "parameter": d.omega, "re": d.G.real, "im": d.G.imag})]
    rows += [pd.DataFrame({"locus": f"amplitude omega_p={wp:g}", "parameter": d.a,
                           "re": N.real, "im": N.imag}) for wp, N in zip(d.omega_p, d.N,
                                                                         strict=True)]
    return pd.concat(rows, ignore_index=True)


def plot_loci(ax, d: Loci, KM: float, T1: float, p: dict[str, Any]) -> None:
    """Left panel: G(jω), the amplitude loci, the marks and P.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The panel.
    d : Loci
        The data of :func:`compute_loci`.
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    p : dict
        The config block (``omega_marks``, ``a_marks``, ``re_range``, ``im_range``).
    """
    ax.plot(d.G.real, d.G.imag, "k-", lw=1.8, label="G(jω) (frequency locus)")
    for wm in p["omega_marks"]:
        g = bl.frequency_locus(wm, T1)
        ax.plot(g.real, g.imag, "k.", ms=4)
        ax.annotate(f"ω={wm:g}", (g.real, g.imag), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    for i, (wp, N) in enumerate(zip(d.omega_p, d.N, strict=True)):
        lab = r"$-1/KN_0(a)$" if d.L == 0 else rf"$-1/KN_{{0L}}(a, \omega={wp:g})$"
        ax.plot(N.real, N.imag, "-", color=f"C{i}", lw=1, label=lab)
    for am in p["a_marks"]:
        N = bl.amplitude_locus(am, d.b, KM, d.L, d.w0 if d.L > 0 else 0.0)
        ax.plot(N.real, N.imag, "C3|", ms=6)
        ax.annotate(f"a={am:g}", (N.real, N.imag), fontsize=7, xytext=(0, -10),
                    textcoords="offset points", color="C3")
    if d.L > 0:
        Nw0 = bl.amplitude_locus(d.a, d.b, KM, d.L, d.w0)
        ax.plot(Nw0.real, Nw0.imag, "C3-", lw=1.5, label=rf"matching locus $\omega_p$ = {d.w0:.2f}")
    P = bl.amplitude_locus(d.a0, d.b, KM, d.L, d.w0)
    ax.plot(P.real, P.imag, "ro", ms=7, label=f"P: ω = {d.w0:.2f}, a = {d.a0:.3f}")
    ax.set_xlim(p["re_range"])
    ax.set_ylim(p["im_range"])
    ax.set_aspect("equal")
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.legend(fontsize=7, loc="lower left")


def _family_notes(cases: pd.DataFrame, n_probe: int) -> tuple[str, str]:
    """Per-case summaries: (Loeb, simulation)."""
    loeb, simn = [], []
    for c in cases.itertuples():
        tag = f"b={c.b:g},h={c.h:g}"
        loeb.append(f"{tag}: P ω={c.omega_P:.3f} a={c.a_P:.3f}, enclosed below "
                    f"{c.loeb_below_enclosed}/{n_probe}, free above {c.loeb_above_free}/"
                    f"{n_probe} -> {'stable' if c.loeb_stable else 'NOT stable'}")
        simn.append(f"{tag}: starts {c.first_peak_below:.2f}x/{c.first_peak_above:.2f}x peak "
                    f"{c.peak_exact:.3f}, dev {c.sim_deviation:.1e} -> "
                    f"{'attracting' if c.sim_attracting else 'NOT attracting'}")
    return "; ".join(loeb), "; ".join(simn)


def plot_family(ax, cases: pd.DataFrame, KM: float, T1: float, L: float,
                a_grid: np.ndarray) -> pd.DataFrame:
    """Overview panel: G, the h = 0 family loci (at omega_p = omega_P) and every P,
    marked by its two verdicts.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The panel.
    cases : pandas.DataFrame
        The stability family (rows of
        :func:`~servorepro.nonlinear.backlash_stability.stability_case`).
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    L : float
        Switching dead time [s].
    a_grid : numpy.ndarray
        Amplitude grid starting just above 1 (scaled per b).

    Returns
    -------
    pandas.DataFrame
        The drawn loci as tidy rows (``locus, parameter, re, im``).
    """
    G = bl.frequency_locus(np.geomspace(1.0, 1e3, 3000), T1)
    ax.plot(G.real, G.imag, "k-", lw=1.4, label="G(jω)")
    rows = []
    markers = dict(zip(sorted(cases.h.unique()), "os^Dv<>", strict=False))
    for i, b in enumerate(sorted(cases.b.unique())):
        c0 = cases[(cases.b == b) & (cases.h == 0)].iloc[0]
        a = b + (a_grid - 1.0) * max(1.0, b)  # a_grid starts just above 1
        N = bl.amplitude_locus(a, b, KM, L, c0.omega_P if L > 0 else 0.0)
        ax.plot(N.real, N.imag, "-", color=f"C{i}", lw=0.8, alpha=0.6,
                label=f"b = {b:g}: "
                + (r"$-1/KN_{0L}(a, \omega_P)$ (h = 0)" if L else r"$-1/KN_0$ (h = 0)"))
        rows.append(pd.DataFrame({"locus": f"family b={b:g} h=0", "parameter": a,
                                  "re": N.real, "im": N.imag}))
        for c in cases[cases.b == b].itertuples():
            ok = c.loeb_stable and c.sim_attracting
            ax.plot(c.re_P, c.im_P, markers[c.h], color=f"C{i}", ms=5,
                    mfc=f"C{i}" if ok else "none", mec="k" if ok else "r")
    for h, m in markers.items():
        ax.plot([], [], m, color="0.4", ms=5, label=f"P, h = {h:g}")
    ax.plot([], [], "o", mfc="none", mec="r", ms=5, label="open red: a verdict fails")
    ax.set_xlim(float(np.nanmin(cases.re_P)) * 1.25, 0.0)
    ax.set_ylim(float(np.nanmin(cases.im_P)) * 1.15, 0.0)
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.set_title("assumed family: filled = Loeb stable and simulation attracting",
                 fontsize=8)
    ax.legend(fontsize=6, loc="lower right")
    return pd.concat(rows, ignore_index=True)


def _loeb_printed(b: float, L: float, probe: float, KM: float, T1: float) -> bool:
    """Loeb's rule (L2068) at P: enclosed at ``a0 - probe``, not at ``a0 + probe``."""
    w0, a0 = bl.self_oscillation_df(b, 0.0, KM, T1, L)
    G_dense = bl.frequency_locus(np.geomspace(1, 1e4, 20000), T1)
    below = bl.amplitude_locus(a0 - probe, b, KM, L, w0)
    above = bl.amplitude_locus(a0 + probe, b, KM, L, w0)
    return bool(bl.enclosed(below, G_dense) == 1 and bl.enclosed(above, G_dense) == 0)


def _loci_value(eid: str, at: dict[str, Any], KM: float, T1: float, cases: pd.DataFrame,
                n_probe: int) -> tuple[Any, str | None]:
    """One loci entry at its ``at:`` point; ``family_*`` over the plotted family ``cases``."""
    what = at.get("what")
    b, h, L = _bhl(at)
    if what in ("family_loeb_stable", "family_sim_attracting"):
        sel = cases[cases.h > 0] if at["hysteresis"] else cases[cases.h == 0]
        loeb, simn = _family_notes(sel, n_probe)
        if what == "family_loeb_stable":
            return bool(sel.loeb_stable.all()), loeb
        return bool(sel.sim_attracting.all()), simn
    if what == "family_gap":
        return float(cases.gap_P.max()), None
    if what in ("omega0_df", "a_df", "intersection_gap"):
        w0, a0 = bl.self_oscillation_df(b, h, KM, T1, L)
        P = bl.amplitude_locus(a0, b, KM, L, w0)
        return {"omega0_df": w0, "a_df": a0,
                "intersection_gap": float(abs(bl.frequency_locus(w0, T1) - P))}[what], None
    if what == "omega0_exact":
        return bl.self_oscillation_exact(b, h, KM, T1, L), None
    if what == "a_of_omega":
        return float(abs(bl.motor_fundamental(at["omega"], KM, T1, L))), None
    if what == "loeb_stable":
        return _loeb_printed(b, L, at["probe"], KM, T1), None
    if what == "n_intersections":  # L2060: 交点は唯1個 (every DF intersection in (0, ω_dash))
        return len(bl.df_intersections(b, h, KM, T1, L)), None
    raise _unknown(eid, what, "omega0_df, a_df, intersection_gap, omega0_exact, a_of_omega, "
                   "loeb_stable, n_intersections, family_loeb_stable, family_sim_attracting, "
                   "family_gap")


def loci_builder(key: str) -> Builder:
    """The builder of Figs 4.20, 4.21: the printed case (left) and the assumed b, h family
    with both stability verdicts (right).

    Parameters
    ----------
    key : str
        The config block of the figure.

    Returns
    -------
    Builder
        ``build(settings, entries) -> TargetResult``, named after ``key``.
    """

    def build(settings: dict[str, Any], entries: Entries) -> TargetResult:
        KM, T1, p = _part(settings, key)
        fam = p["family"]
        d = compute_loci(KM, T1, p)
        cases = bs.stability_family(KM, T1, d.L, fam["b"], fam["h"],
                                    bs.StabilityProbes.from_config(fam))
        fig, axes = new_figure(1, 2, width=13.0, height=5.5)
        plot_loci(axes[0], d, KM, T1, p)
        drawn = plot_family(axes[1], cases, KM, T1, d.L, d.a)
        obtained, notes = _evaluate(entries, lambda eid, at: _loci_value(
            eid, at, KM, T1, cases, fam["n_probe"]))
        verdicts = cases.assign(locus="P family", parameter=cases.a_P, re=cases.re_P,
                                im=cases.im_P)
        params = (f"b = {d.b}, KM = {KM}, T1 = {T1} s"
                  + (f", L = {d.L} s; amplitude loci for ω_p = {p['omega_p']}" if d.L else "")
                  + f"; right: assumed family b = {fam['b']} (h = 0) and b x h, "
                  f"h = {fam['h']}; Loeb probes a_P(1 ∓ {fam['probe']:g}k/{fam['n_probe']}), "
                  f"simulation from rest at {fam['sim_start']} x exact peak")
        return TargetResult(pd.concat([loci_table(d), drawn, verdicts], ignore_index=True),
                            fig, obtained, notes, parameters=params)

    return _named(build, key)


fig4_20 = target("hirai_fig4_20", entries=True)(loci_builder("fig4_20"))
fig4_21 = target("hirai_fig4_21", entries=True)(loci_builder("fig4_21"))


# ---------------------------------------------------------------- chapter 5 section 2
def _inertial(settings: dict[str, Any], key: str) -> tuple[fb.InertialBacklash, dict]:
    s = settings["ch4_5"]
    c, p = s["inertial"], s[key]
    return fb.InertialBacklash(c["zeta"], c["m"], c["n"], c["F_over_K"], c["FM_over_K"],
                               p["theta_B"]), p


def plot_phase_plane(prm: fb.InertialBacklash, samples: pd.DataFrame, events: pd.DataFrame
                     ) -> Figure:
    """Motor (solid) and load (dashed) trajectories, the foci and the boundary (5.6).

    Parameters
    ----------
    prm : InertialBacklash
        The dimensionless parameters.
    samples : pandas.DataFrame
        Trajectory samples (``theta_M, dtheta_M, theta_L, dtheta_L``).
    events : pandas.DataFrame
        Impacts, stops and rest of the trajectory.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure(width=7.5, height=5.0)
    ax.plot(samples.theta_M, samples.dtheta_M, "k-", lw=1.2, label=r"motor $\theta_M$ (solid)")
    ax.plot(samples.theta_L, samples.dtheta_L, "C0--", lw=1.0, label=r"load $\theta_L$ (dashed)")
    imp = events[events.event == "impact"]
    ax.plot(imp.theta_M, imp.dtheta_M_after, "k.", ms=4)
    for d, sym in ((1, "⊕"), (-1, "⊖")):
        ax.annotate(sym, (prm.focus(d), 0), ha="center", va="center", fontsize=12, color="C3")
    lim = max(float(np.abs(samples.theta_L).max()), prm.F_over_K) + prm.theta_B / 2 + 0.3
    thL = np.linspace(prm.FM_over_K + 1e-3, lim, 200)
    for sgn in (1, -1):
        x, v = fb.separation_boundary(prm, sgn * thL, exact=True)
        ax.plot(x, v, color="0.5", lw=0.8, label="separated→engaged boundary (5.6)"
                if sgn == 1 else None)
        x, v = fb.separation_boundary(prm, sgn * thL, exact=False)
        ax.plot(x, v, ":", color="0.5", lw=0.8, label="parabolic approximation (5.10)"
                if sgn == 1 else None)
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xlabel(r"$\theta_M$, $\theta_L$")
    ax.set_ylabel(r"$d\theta/d\tau$")
    vmax = 1.15 * float(np.abs(samples.dtheta_M).max())
    ax.set_ylim(-vmax, vmax)
    ax.set_xlim(-lim, lim)
    ax.legend(fontsize=7, loc="upper right")
    return fig


def _params_text(prm: fb.InertialBacklash, p: dict[str, Any]) -> str:
    return (f"θB = {prm.theta_B} (printed); assumed: ζ = {prm.zeta}, m = {prm.m}, n = {prm.n},"
            f" F/K = {prm.F_over_K}, F_M/K = {prm.FM_over_K}, start at rest θ_L0 = "
            f"{p['theta_L0']}, θ_M0 = θ_L0 + θB/2")


@target("hirai_fig5_4")
def fig5_4(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 5.4: phase-plane trajectories (1) (θB = 0.5).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``inertial``, ``fig5_4``.
    """
    prm, p = _inertial(settings, "fig5_4")
    samples, events = fb.phase_plane_trajectory(prm, p["theta_L0"], p["tau_max"])
    last = events.iloc[-1]
    traj = sim.InertialBacklashLoop(prm).simulate(p["theta_L0"], p["tau_max"])
    x_end = traj.evaluate(traj.t_end)[:, 0]
    obtained = {
        "ch5_fig5_4_comes_to_rest": bool(last.event == "rest" and
                                         abs(last.theta_L) <= prm.F_over_K),
        "ch5_fig5_4_rest_theta_m": float(last.theta_M),
        "ch5_fig5_4_rest_theta_l": float(last.theta_L),
        "ch5_fig5_4_first_impact_speed": float(events.iloc[0].dtheta_M_before),
        "ch5_fig5_4_sim_rest": float(max(abs(x_end[0] - last.theta_M),
                                         abs(x_end[2] - last.theta_L))),
    }
    return TargetResult(samples, plot_phase_plane(prm, samples, events), obtained,
                        parameters=_params_text(prm, p))


@dataclass(frozen=True)
class LimitCycle:
    """Fig 5.5: the stops from every start, and the simulated stop times of the shown one."""

    stops: dict[float, pd.DataFrame]
    t_stop_sim: np.ndarray


def compute_fig5_5(prm: fb.InertialBacklash, p: dict[str, Any]) -> LimitCycle:
    """Fig 5.5: the stops from every start, and the simulated stop times of the shown
    one.

    Parameters
    ----------
    prm : InertialBacklash
        The dimensionless parameters.
    p : dict
        The config block ``fig5_5`` (``theta_L0_all``, ``theta_L0``, ``tau_max``,
        ``tau_sim``).

    Returns
    -------
    LimitCycle
        The stop events per start and the simulated stop times (dimensionless time).
    """
    stops = {}
    for x0 in p["theta_L0_all"]:
        ev = fb.phase_plane_trajectory(prm, x0, p["tau_max"])[1]
        stops[x0] = ev[ev.event == "stop"]
    # independent check: numerical integration of the same hybrid model, same start
    traj = sim.InertialBacklashLoop(prm).simulate(p["theta_L0"], p["tau_sim"],
                                                  dense_output=False)
    return LimitCycle(stops, traj.event_times("stop"))


@target("hirai_fig5_5")
def fig5_5(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 5.5: phase-plane trajectories (2) (θB = 2.5).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``inertial``, ``fig5_5``.
    """
    prm, p = _inertial(settings, "fig5_5")
    samples, events = fb.phase_plane_trajectory(prm, p["theta_L0"], p["tau_plot"])
    d = compute_fig5_5(prm, p)
    ref = d.stops[p["theta_L0"]]
    spread = max(abs(abs(r.theta_L.iloc[-1]) - abs(ref.theta_L.iloc[-1]))
                 for r in d.stops.values())
    half_period = float(np.diff(ref.tau.to_numpy())[-1])
    t_ref = ref.tau.to_numpy()[: d.t_stop_sim.size]
    obtained = {
        "ch5_fig5_5_sustained": bool(ref.tau.iloc[-1] > p["tau_max"] - 2 * half_period),
        "ch5_fig5_5_attracting": spread,
        "ch5_fig5_5_load_rest": float(abs(ref.theta_L.iloc[-1])),
        "ch5_fig5_5_half_period": half_period,
        "ch5_fig5_5_sim_stop_times": float(np.max(np.abs(d.t_stop_sim[: t_ref.size] - t_ref))),
    }
    return TargetResult(samples, plot_phase_plane(prm, samples, events), obtained,
                        parameters=_params_text(prm, p)
                        + f"; limit cycle reached from θ_L0 = {p['theta_L0_all']}")


# ---------------------------------------------------------------- chapter 5 section 3
@dataclass(frozen=True)
class ComplexPlane:
    """Fig 5.7 / 5.9: G_DF(ωT1), −1/G_DB(b/Z_p), their intersections, Loeb's test."""

    k: float
    f: float
    u: np.ndarray
    delta: np.ndarray
    G: np.ndarray
    N: np.ndarray
    pts: list[dict[str, float]]
    inside: np.ndarray


def compute_complex_plane(p: dict[str, Any]) -> ComplexPlane:
    """Fig 5.7 / 5.9: G_DF(ωT1) (above the friction stop frequency), −1/G_DB(b/Z_p),
    their intersections and which amplitude points G_DF encloses.

    Parameters
    ----------
    p : dict
        The config block ``fig5_7``: ``k`` (KK1T1), ``F_over_KA``, the ``u`` (ωT1) and
        ``delta`` (b/Z_p) grids.

    Returns
    -------
    ComplexPlane
        The loci, the intersections and the enclosure flags.
    """
    k, f = p["k"], p["F_over_KA"]
    u = grids.geometric(p["u"])
    u = u[u > fb.stop_frequency(f)] if f > 0 else u
    d = grids.linear(p["delta"])
    N = fb.minus_inv_gdb(d)
    G_dense = fb.g_df(np.geomspace(fb.stop_frequency(f) * 1.0001 if f > 0 else 1e-3, 1e3,
                                   20000), k, f)
    return ComplexPlane(k, f, u, d, fb.g_df(u, k, f), N, fb.intersections(k, f),
                        bl.enclosed(N, G_dense))


def complex_plane_table(d: ComplexPlane) -> pd.DataFrame:
    """Both loci as tidy rows.

    Parameters
    ----------
    d : ComplexPlane
        The data of :func:`compute_complex_plane`.

    Returns
    -------
    pandas.DataFrame
        Columns ``locus, parameter, re, im`` and ``enclosed`` (amplitude locus).
    """
    return pd.concat([pd.DataFrame({"locus": "G_DF", "parameter": d.u, "re": d.G.real,
                                    "im": d.G.imag}),
                      pd.DataFrame({"locus": "-1/G_DB", "parameter": d.delta, "re": d.N.real,
                                    "im": d.N.imag, "enclosed": d.inside})], ignore_index=True)


def _mark(ax, z: complex, style: str, text: str, offset: tuple[float, float], **kw) -> None:
    ax.plot(z.real, z.imag, style, ms=kw.pop("ms", 4))
    ax.annotate(text, (z.real, z.imag), xytext=offset, textcoords="offset points", **kw)


def plot_complex_plane(d: ComplexPlane, p: dict[str, Any], stability: bool) -> Figure:
    """Both loci with their marks and the intersections P1, P2; with ``stability`` also
    the enclosed (unstable) segment and the test points P1', P1''.

    Parameters
    ----------
    d : ComplexPlane
        The data of :func:`compute_complex_plane`.
    p : dict
        The config block (``u_marks``, ``delta_marks``, ``re_range``, ``im_range``).
    stability : bool
        Draw Loeb's test (Fig 5.9).

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure(width=6.5, height=6.0)
    ax.plot(d.G.real, d.G.imag, "k-", lw=1.8,
            label=rf"$G_{{DF}}(\omega T_1)$, $KK_1T_1$ = {d.k}, F/KA = {d.f}")
    ax.plot(d.N.real, d.N.imag, "C0-", lw=1.3, label=r"$-1/G_{DB}(b/Z_p)$ (amplitude locus)")
    for um in p["u_marks"]:
        _mark(ax, complex(fb.g_df(um, d.k, d.f)), "k.", rf"$\omega T_1$={um:g}", (4, 0), fontsize=7)
    for dm in p["delta_marks"]:
        _mark(ax, complex(fb.minus_inv_gdb(dm)), "C0.", f"$b/Z_p$={dm:g}", (-48, -2),
              fontsize=7, color="C0")
    for name, s in zip(("P1", "P2"), d.pts, strict=False):
        _mark(ax, complex(fb.minus_inv_gdb(s["delta"])), "ro",
              rf"{name}: $\omega T_1$={s['u']:.3f}, $b/Z_p$={s['delta']:.3f}", (8, -4), ms=6,
              fontsize=8, color="r")
    if stability and len(d.pts) == 2:
        d1, d2 = d.pts[0]["delta"], d.pts[1]["delta"]
        seg = (d.delta > d1) & (d.delta < d2)
        ax.plot(d.N.real[seg], d.N.imag[seg], "C3-", lw=3, alpha=0.5,
                label="enclosed segment (unstable amplitudes)")
        for name, dd, off in (("P1'", d1 - 0.06, (-30, 6)), ("P1''", 0.5 * (d1 + d2), (8, 0))):
            _mark(ax, complex(fb.minus_inv_gdb(dd)), "C3s", name, off, fontsize=8, color="C3")
    ax.set_xlim(p["re_range"])
    ax.set_ylim(p["im_range"])
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.legend(fontsize=7, loc="lower left")
    return fig


def _fig5_7_value(eid: str, at: dict[str, Any], pts: list[dict[str, float]]
                  ) -> tuple[Any, str | None]:
    what = at.get("what")
    if what == "n_intersections":
        return len(pts), None
    if what == "intersection":  # P1 (larger ωT1) or P2
        return pts[at["point"] - 1][at["quantity"]], None
    if what == "loci_at_u":  # the loci equation solved at the printed ωT1
        c = fb.gain_curve(np.array([at["omega_T1"]]), at["F_over_KA"])
        return float(getattr(c, at["quantity"])[0]), None
    if what == "printed_arithmetic":  # the author's arithmetic of L2437-2439
        return 1 / (at["b_over_Zp"] * at["Zp_over_A"]), None
    raise _unknown(eid, what, "n_intersections, intersection, loci_at_u, printed_arithmetic")


@target("hirai_fig5_7", entries=True)
def fig5_7(settings: dict[str, Any], entries: Entries) -> TargetResult:
    """Build Fig 5.7: complex-plane representation of Eq. (5.31) (F/KA = 0.2, KK1T1 = 7).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``fig5_7``. An entry whose id or ``at:`` point it cannot
    evaluate raises InputError.
    """
    p = settings["ch4_5"]["fig5_7"]
    d = compute_complex_plane(p)
    obtained, notes = _evaluate(entries, lambda eid, at: _fig5_7_value(eid, at, d.pts))
    return TargetResult(complex_plane_table(d), plot_complex_plane(d, p, stability=False),
                        obtained, notes, parameters=f"F/KA = {d.f}, KK1T1 = {d.k} (printed)")


def _fig5_9_value(eid: str, at: dict[str, Any], d: ComplexPlane) -> tuple[Any, str | None]:
    """Loeb's test on the δ grid: the segment P1-P2 (``at.margin`` inside its ends) is
    enclosed; the amplitudes beyond P1 (P2) within ``at.width`` are not."""
    what = at.get("what")
    (P1, P2), dd, inside, m = d.pts, d.delta, d.inside, at.get("margin", 0.0)
    between = inside[(dd > P1["delta"] + m) & (dd < P2["delta"] - m)]
    if what == "p1_stable":  # growing amplitude (smaller b/Zp) leaves the enclosed segment
        larger = inside[(dd < P1["delta"] - m) & (dd > P1["delta"] - at["width"])]
        return bool(np.all(between == 1) and np.all(larger == 0)), None
    if what == "p2_unstable":  # amplitudes just below P2 are not enclosed (decay away)
        smaller = inside[(dd > P2["delta"] + m) & (dd < P2["delta"] + at["width"])]
        # beyond the stop limit G_DF does not exist (motor stopped): only defined points
        smaller = smaller[~np.isnan(smaller)]
        return bool(np.all(between == 1) and smaller.size > 0 and np.all(smaller == 0)), None
    raise _unknown(eid, what, "p1_stable, p2_unstable")


@target("hirai_fig5_9", entries=True)
def fig5_9(settings: dict[str, Any], entries: Entries) -> TargetResult:
    """Build Fig 5.9: stability determination on the complex plane.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``fig5_7``. An entry whose id or ``at:`` point it cannot
    evaluate raises InputError.
    """
    p = settings["ch4_5"]["fig5_7"]
    d = compute_complex_plane(p)
    obtained, notes = _evaluate(entries, lambda eid, at: _fig5_9_value(eid, at, d))
    return TargetResult(complex_plane_table(d), plot_complex_plane(d, p, stability=True),
                        obtained, notes, parameters=f"F/KA = {d.f}, KK1T1 = {d.k} (printed)")


@dataclass(frozen=True)
class GainFamily:
    """Fig 5.8: one gain curve per F/KA, its black dot and its stop mark."""

    u: np.ndarray
    curves: list[pd.DataFrame]
    dots: dict[float, dict[str, float] | None]
    stops: dict[float, tuple[float, float]]


@lru_cache(maxsize=32)
def _dot(f: float) -> dict[str, float] | None:
    """The black dot of the F/KA = ``f`` line (computed once per process; read only)."""
    return fb.stability_boundary(f)


def compute_fig5_8(p: dict[str, Any]) -> GainFamily:
    """Fig 5.8: one gain curve per F/KA, its black dot (least gain) and its stop mark.

    Parameters
    ----------
    p : dict
        The config block ``fig5_8`` (``u`` grid of ωT1, ``F_over_KA`` family).

    Returns
    -------
    GainFamily
        The curves (columns ``F_over_KA, omega_T1, KK1T1, A_over_b, b_over_Zp``), the dots
        and the stop marks ``{F/KA: (KK1T1, A/b)}``.
    """
    u = grids.geometric(p["u"])
    curves, dots, stops = [], {}, {}
    for f in p["F_over_KA"]:
        uu = u[u > fb.stop_frequency(f)] if f > 0 else u
        c = fb.gain_curve(uu, f)
        curves.append(pd.DataFrame({"F_over_KA": f, "omega_T1": uu, "KK1T1": c.k,
                                    "A_over_b": c.a_over_b, "b_over_Zp": c.delta}))
        dots[f] = _dot(f)
        if f > 0:
            s = fb.gain_curve(fb.stop_frequency(f) * (1 + 1e-9), f)
            stops[f] = (float(s.k[0]), float(s.a_over_b[0]))
    return GainFamily(u, curves, dots, stops)


def plot_fig5_8(d: GainFamily, p: dict[str, Any]) -> Figure:
    """A/b against KK1T1 per F/KA, the dots, the stop limit (5.37) and the direction of
    increasing ωT1.

    Parameters
    ----------
    d : GainFamily
        The data of :func:`compute_fig5_8`.
    p : dict
        The config block (``k_max``, ``a_max``).

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure(width=7.5, height=5.0)
    for i, c in enumerate(d.curves):
        f = c.F_over_KA.iloc[0]
        ax.plot(c.KK1T1, c.A_over_b, "-", color=f"C{i}", label=f"F/KA = {f}")
        if d.dots[f] is not None:
            ax.plot(d.dots[f]["k"], d.dots[f]["a_over_b"], "ko", ms=6)
        if f in d.stops:
            ax.plot(*d.stops[f], "^", color=f"C{i}", ms=7, mfc="none")
    if d.stops:
        ax.plot(*zip(*d.stops.values(), strict=True), "k--", lw=1,
                label="friction stop limit (5.37)")
    i_arrow = np.searchsorted(d.u, 1.5)
    c0 = fb.gain_curve(d.u[[i_arrow, i_arrow + 20]], 0.0)
    ax.annotate("", xy=(c0.k[1], c0.a_over_b[1]), xytext=(c0.k[0], c0.a_over_b[0]),
                arrowprops={"arrowstyle": "->", "color": "C0"})
    ax.plot([], [], "ko", label=r"● stable/unstable boundary (min $KK_1T_1$)")
    ax.set_xlim(0, p["k_max"])
    ax.set_ylim(0, p["a_max"])
    ax.set_xlabel(r"$KK_1T_1$")
    ax.set_ylabel("A/b")
    ax.legend(fontsize=7, loc="upper left")
    return fig


def _sim_sustains(k: float, t_end: float) -> bool:
    """The fixed-F (F = 0) simulation at gain ``k`` still oscillates in its last quarter."""
    traj = sim.FrictionBacklashLoop(k, 0.0).simulate(4.0, 3.0, t_end)
    late = traj.evaluate(np.linspace(t_end * 0.75, t_end, 2000))[2]
    return bool(np.ptp(late) > 0.1)


def _fig5_8_value(eid: str, at: dict[str, Any], d: GainFamily) -> tuple[Any, str | None]:
    what = at.get("what")
    if what == "dot":
        return _dot(at["F_over_KA"])[at["quantity"]], None
    if what == "friction_raises_gain":  # over the plotted family
        k_min = [dot["k"] if dot else np.inf for dot in d.dots.values()]
        return _decreasing(k_min[::-1]), None
    if what == "sim_sustains_below_df":
        # the DF is slightly optimistic: oscillation below its threshold
        threshold = _dot(0.0)["k"]
        return _sim_sustains(at["k"], at["t_end"]) and at["k"] < threshold, None
    raise _unknown(eid, what, "dot, friction_raises_gain, sim_sustains_below_df")


@target("hirai_fig5_8", entries=True)
def fig5_8(settings: dict[str, Any], entries: Entries) -> TargetResult:
    """Build Fig 5.8: self-oscillation limits of the servomechanism with Coulomb friction and a
    backlash element.

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch4_5": {...}}`` with ``fig5_8``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.

    Raises
    ------
    InputError
        When an entry's id or ``at:`` point has no evaluation (the message names the entry
        and the allowed values).
    """
    p = settings["ch4_5"]["fig5_8"]
    d = compute_fig5_8(p)
    obtained, notes = _evaluate(entries, lambda eid, at: _fig5_8_value(eid, at, d))
    sims = [e["at"]["k"] for e in entries.values()
            if e.get("at", {}).get("what") == "sim_sustains_below_df"]
    return TargetResult(pd.concat(d.curves, ignore_index=True), plot_fig5_8(d, p), obtained,
                        notes, parameters=f"family F/KA = {p['F_over_KA']} (assumed); T1 = b = 1 "
                        "normalisation; simulation check at F = 0, "
                        f"KK1T1 = {', '.join(f'{k}' for k in sims)}")


def plot_fig5_10(u: np.ndarray, f: np.ndarray, onsets: list[tuple[float, float, float]]
                 ) -> Figure:
    """The motor stop limit (5.37) over ωT1 with the simulated sticking onsets.

    Parameters
    ----------
    u : numpy.ndarray
        ωT1 grid, shape (n,).
    f : numpy.ndarray
        F/KA of the limit on the grid, shape (n,).
    onsets : list of tuple
        ``(ωT1, lower, upper)`` brackets of the simulated onset of F/KA.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    ax.plot(u, f, "k-", label="(5.37)")
    ax.axhline(1 / np.sqrt(1 + np.pi**2 / 4), color="0.5", ls=":", lw=1,
               label=r"$\omega T_1 \to \infty$: $1/\sqrt{1+\pi^2/4}$")
    for us, lo, hi in onsets:
        ax.errorbar(us, 0.5 * (lo + hi), yerr=0.5 * (hi - lo), fmt="o", color="C3", mfc="none")
    ax.plot([], [], "o", color="C3", mfc="none", label="simulation: sticking onset")
    ax.fill_between(u, f, 0.6, color="0.9", label="stop region")
    ax.set_xscale("log")
    ax.set_ylim(0, 0.6)
    ax.set_xlabel(r"$\omega T_1$")
    ax.set_ylabel("F/KA")
    ax.legend(fontsize=8, loc="upper left")
    return fig


@target("hirai_fig5_10", entries=True)
def fig5_10(settings: dict[str, Any], entries: Entries) -> TargetResult:
    """Build Fig 5.10: motor stop limit.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch4_5": {...}}`` with ``fig5_10``.
    """
    u = grids.geometric(settings["ch4_5"]["fig5_10"]["u"])
    f = fb.stop_limit(u)
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    onsets = []
    for eid, e in entries.items():
        at = e.get("at", {})
        if at.get("what") == "stop_limit":
            obtained[eid] = float(fb.stop_limit(at["u"]))
        elif at.get("what") == "sim_stop_onset":
            us = at["u"]
            f0 = float(fb.stop_limit(us))
            # asymmetric start bracket, so that (5.37) is not a bisection point itself
            lo, hi = sim.stop_onset(us, 0.93 * f0, 1.05 * f0)
            onsets.append((us, lo, hi))
            obtained[eid] = bool(lo <= f0 <= hi)
            notes[eid] = f"simulated onset in [{lo:.5f}, {hi:.5f}], (5.37) {f0:.5f}"
    obtained["ch5_fig5_10_monotone"] = bool(np.all(np.diff(f) > 0))
    table = pd.DataFrame({"omega_T1": u, "F_over_KA_stop": f})
    return TargetResult(table, plot_fig5_10(u, f, onsets), obtained, notes,
                        parameters="closed form (5.37); simulation of the motor alone with "
                        "stiction at ωT1 = " + ", ".join(f"{o[0]:g}" for o in onsets))
