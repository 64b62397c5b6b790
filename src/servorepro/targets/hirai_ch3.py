"""Figures of 001 平井, chapter 3: servos with Coulomb friction and dead time.

Part A (Figs 3.2-3.6, 3.10-3.13): dead time in the electrical part, closed forms of
:mod:`servorepro.nonlinear.deadtime`, checked against the stick-slip delay-equation
simulation of :mod:`servorepro.nonlinear.delay_sim`. Part B (Figs 3.16-3.24): relay with
switching dead time, closed forms checked against the exact event-driven relay simulation
(:class:`~servorepro.nonlinear.delay_sim.TransitRelayLoop`).

Every builder receives the ``{"ch3": {...}}`` slice of the config; the helpers take the
inner mapping.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from ..figures import new_figure
from ..fileio import InputError
from ..nonlinear import deadtime as dt
from ..nonlinear import sampled
from ..nonlinear.delay_sim import (
    dde_grows,
    dwells_after,
    friction_thresholds,
    locks_to_input,
    relay_delay_loop,
    relay_delay_response,
    reversal_extrema,
    simulate_friction_dde,
    sustains_oscillation,
    switching_frequency,
)
from ..nonlinear.loops import half_period_jacobian
from ..nonlinear.simulate import LoopMode
from ..registry import TargetResult, target


# ---------------------------------------------------------------------------- Part A
@target("hirai_fig3_2", entries=True)
def fig3_2(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.2: relation between ω and L.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``omega``.
    """
    w = grids.linear(settings["ch3"]["omega"])
    L = dt.df_delay(w)
    table = pd.DataFrame({"omega": w, "L": L})
    fig, ax = new_figure()
    ax.plot(L, w, "k-", label=r"$\cos\omega L = \omega^2$ (3.7), principal branch")
    ax.set_xlim(0, 4)
    ax.set_ylim(0, 1)
    ax.set_xlabel(r"$L = \omega_0 L'$")
    ax.set_ylabel(r"$\omega$ (normalised by $\omega_0$)")
    ax.legend(fontsize=8)
    # at: {omega} -> L on the curve; at: {L} -> ω interpolated on the grid
    obtained = {eid: float(dt.df_delay(e["at"]["omega"])) if "omega" in e["at"]
                else float(np.interp(e["at"]["L"], L[::-1], w[::-1]))
                for eid, e in entries.items()}
    return TargetResult(table, fig, obtained, parameters="independent of ζ and F (3.8)")


def _df_curve(w: np.ndarray, zeta: float) -> pd.DataFrame:
    """The describing-function self-oscillation curve of Fig 3.4 (where F/(Ka) >= 0) with
    the limit-cycle stability criterion (3.10)/(3.11) along it (its sign: F/K = a = 1)."""
    f = dt.df_friction_ratio(w, zeta)
    ok = f >= 0
    return pd.DataFrame({"zeta": zeta, "omega": w[ok], "L": dt.df_delay(w[ok]),
                         "F_over_Ka": f[ok],
                         "criterion": dt.limit_cycle_criterion(w[ok], 1.0, 1.0)})


@target("hirai_fig3_3", entries=True)
def fig3_3(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.3: relation between ω and F/Ka.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``zeta``, ``omega``.
    """
    s = settings["ch3"]
    w = grids.linear(s["omega"])
    rows = []
    fig, ax = new_figure()
    for z in s["zeta"]:
        curve = _df_curve(w, z)[["zeta", "omega", "F_over_Ka"]]
        rows.append(curve)
        ax.plot(curve["omega"], curve["F_over_Ka"], label=f"ζ = {z:g}")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 3)
    ax.set_xlabel("ω (normalised)")
    ax.set_ylabel("F/(Ka)")
    ax.legend(fontsize=8)
    # at: {zeta, omega} -> F/(Ka) (3.9); at: {zeta} alone -> its zero crossing ω_c
    obtained = {eid: float(dt.df_friction_ratio(e["at"]["omega"], e["at"]["zeta"]))
                if "omega" in e["at"] else dt.critical_frequency(e["at"]["zeta"])
                for eid, e in entries.items()}
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed); √(1−ω⁴) form (3.9) corrected")


def compute_fig3_4(s: dict[str, Any]) -> pd.DataFrame:
    """The DF curves of Fig 3.4 with the sign of the stability criterion along them.

    Parameters
    ----------
    s : dict
        The inner ``ch3`` mapping with ``omega`` (grid of the normalised ω) and ``zeta``.

    Returns
    -------
    pandas.DataFrame
        Columns ``zeta, omega, L, F_over_Ka, criterion_sign``, one block per ζ.
    """
    w = grids.linear(s["omega"])
    rows = []
    for z in s["zeta"]:
        curve = _df_curve(w, z)
        rows.append(curve.assign(criterion_sign=np.sign(curve.pop("criterion"))))
    return pd.concat(rows)


def plot_fig3_4(table: pd.DataFrame, w: np.ndarray):
    """F/(Ka) over L per ζ, the OCR-literal (3.8)/(3.9) for ζ = 0.4 dotted and the
    printed claim L = 0.75.

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_fig3_4`.
    w : numpy.ndarray
        The normalised ω grid, shape (n,) (for the printed curve).

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    for z, curve in table.groupby("zeta", sort=False):
        ax.plot(curve["L"], curve["F_over_Ka"],
                label=f"ζ = {z:g}  ($L_c$ = {dt.critical_delay(z):.3f})")
    # the printed (OCR'd) formulas for ζ = 0.4, for comparison
    fp = dt.df_friction_ratio(w, 0.4, form="printed")
    okp = fp >= 0
    ax.plot(dt.df_delay(w[okp], form="printed"), fp[okp], ":", color="0.3",
            label="ζ = 0.4, (3.8)/(3.9) as printed (√(1−ω²))")
    ax.axvline(0.75, color="C3", lw=0.8, ls="--")
    ax.text(0.05, 2.05, "printed claim: ζ = 0.4, F = 0\nunstable for L > 0.75", fontsize=7,
            color="C3")
    ax.set_xlim(0, 4)
    ax.set_ylim(0, 3)
    ax.set_xlabel(r"$L = \omega_0 L'$")
    ax.set_ylabel("F/(Ka)")
    ax.text(2.9, 0.1, "right of / below: unstable", fontsize=8)
    ax.legend(fontsize=7, loc="upper right")
    return fig


def _right_unstable(at: dict[str, Any]) -> bool:
    """L1102: right of the F = 0 intercept unstable, left stable (at ``L_over_Lc`` x L_c)."""
    Lc = dt.critical_delay(at["zeta"])
    lo, hi = at["L_over_Lc"]
    return bool(not dde_grows(at["zeta"], lo * Lc, 0.0, at["eps0"], at["tau_end"])
                and dde_grows(at["zeta"], hi * Lc, 0.0, at["eps0"], at["tau_end"]))


def _fig3_4_value(eid: str, at: dict[str, Any]) -> Any:
    """The value of the Fig 3.4 entry ``eid`` at ``at.zeta``: the critical dead time
    ``L_c`` (exact, or from the OCR-literal (3.8)/(3.9) for ``*_ocr_formula``), the
    critical phase ``omega_c L_c``, or the simulated verdict of :func:`_right_unstable`."""
    z = at["zeta"]
    if eid == "ch3_fig3_4_right_unstable":
        return _right_unstable(at)
    if eid.startswith("ch3_fig3_4_phase_at_lc_"):
        return float(dt.critical_frequency(z) * dt.critical_delay(z))
    if eid.startswith("ch3_fig3_4_lc_") and eid.endswith("_ocr_formula"):
        return float(dt.df_delay(np.sqrt(1 / (1 + 4 * z**2)), form="printed"))
    if eid.startswith("ch3_fig3_4_lc_"):
        return dt.critical_delay(z)
    raise InputError(f"reference entry {eid}: no evaluation for this id (allowed: "
                     "ch3_fig3_4_right_unstable and the prefixes ch3_fig3_4_lc_, "
                     "ch3_fig3_4_phase_at_lc_)")


@target("hirai_fig3_4", entries=True)
def fig3_4(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.4: relation between L and F/Ka.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``zeta``, ``omega``. An entry whose id or ``at:`` point it
    cannot evaluate raises InputError.
    """
    s = settings["ch3"]
    table = compute_fig3_4(s)
    fig = plot_fig3_4(table, grids.linear(s["omega"]))
    obtained = {eid: _fig3_4_value(eid, e["at"]) for eid, e in entries.items()}
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed); F = 0 intercepts L_c(ζ)")


def _limit_curves(w: np.ndarray, zeta: float, eps0: float) -> tuple[np.ndarray, np.ndarray]:
    fk = dt.stability_limit(w, zeta, eps0)
    ok = fk >= 0
    return dt.df_delay(w[ok]), fk[ok]


def _thresholds(s: dict[str, Any], cases: list[tuple[float, float, float]]) -> list[float]:
    """Simulated thresholds of all ``(zeta, L, eps0)`` cases, searched on [0, 1.5 eps0]."""
    d = s["dde"]
    return friction_thresholds(cases, [1.5 * e for _, _, e in cases], n_grid=d["n_grid"],
                               n_pass=d["n_pass"], tau_end=d["tau_end"], dt=d["dt"])


def _df_at(L0: float, zeta: float, eps0: float, w: np.ndarray) -> float:
    L, fk = _limit_curves(w, zeta, eps0)
    return float(np.interp(L0, L[::-1], fk[::-1]))


def compute_limit_family(w: np.ndarray, family: list[tuple[Any, float, float]],
                         cases: list[tuple[float, float, float]], key: str,
                         s: dict[str, Any]) -> tuple[pd.DataFrame, list[float]]:
    """DF stability-limit curves of Figs 3.5/3.6 and the simulated thresholds of
    ``cases``.

    Parameters
    ----------
    w : numpy.ndarray
        Normalised ω grid, shape (n,).
    family : list of tuple
        ``(label, zeta, eps0)`` per curve.
    cases : list of tuple
        ``(zeta, L, eps0)`` per simulated threshold.
    key : str
        Column of the labels: ``"zeta"`` or ``"eps0"`` (a simulated row takes that value of
        its case).
    s : dict
        The inner ``ch3`` mapping (``dde`` settings of the threshold search).

    Returns
    -------
    tuple
        The table (columns ``key, L, F_over_K, source``; source ``DF`` or ``DDE
        simulation``) and the simulated thresholds ``F/K``, one per case.
    """
    rows = []
    for label, z, e in family:
        L, fk = _limit_curves(w, z, e)
        rows.append(pd.DataFrame({key: label, "L": L, "F_over_K": fk, "source": "DF"}))
    sims = _thresholds(s, cases)
    for (z, L0, e), fk in zip(cases, sims, strict=True):
        rows.append(pd.DataFrame({key: [z if key == "zeta" else e], "L": [L0], "F_over_K": [fk],
                                  "source": "DDE simulation"}))
    return pd.concat(rows), sims


def plot_limit_family(table: pd.DataFrame, key: str, sim_label: str):
    """The DF curves (one per label) and the simulated thresholds as circles.

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_limit_family`.
    key : str
        ``"zeta"`` or ``"eps0"``.
    sim_label : str
        Legend text of the simulated points.

    Returns
    -------
    tuple
        The figure and its axes (the caller sets limits and the legend).
    """
    fig, ax = new_figure()
    sym = r"$\zeta$" if key == "zeta" else r"$\varepsilon_0$"
    for label, g in table[table.source == "DF"].groupby(key, sort=False):
        ax.plot(g["L"], g["F_over_K"], label=f"{sym} = {label:g}")
    sim = table[table.source == "DDE simulation"]
    ax.plot(list(sim["L"]), list(sim["F_over_K"]), "o", mfc="none", color="k", label=sim_label)
    ax.set_xlim(0, 4)
    ax.set_xlabel(r"$L = \omega_0 L'$")
    ax.set_ylabel("F/K")
    return fig, ax


@target("hirai_fig3_5", entries=True)
def fig3_5(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.5: stability-limit curves (ε0 constant).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``zeta``, ``omega``, ``dde``, ``fig3_5``. An entry whose id or
    ``at:`` point it cannot evaluate raises InputError.
    """
    s = settings["ch3"]
    w = grids.linear(s["omega"])
    eps0 = s["fig3_5"]["eps0"]
    cases = [(z, L0, eps0) for z, L0 in s["fig3_5"]["sim"]]
    table, sims = compute_limit_family(w, [(z, z, eps0) for z in s["zeta"]], cases, "zeta", s)
    fig, ax = plot_limit_family(table, "zeta",
                                "○ stick-slip DDE simulation (replaces the analog computer)")
    ax.set_ylim(0, 2.0 * eps0 / 2)
    ax.text(0.2, 0.9 * eps0 / 2, "above: settles (stable)", fontsize=8)
    ax.legend(fontsize=7, loc="upper right")
    # L1151: the stable region grows with friction: the simulated limit F/K rises with L
    z04 = [fk for (z, _, _), fk in zip(cases, sims, strict=True) if z == 0.4]
    obtained: dict[str, Any] = {"ch3_fig3_5_stable_region_grows": bool(np.all(np.diff(z04) > 0))}
    simulated = dict(zip(cases, sims, strict=True))
    for eid, e in entries.items():
        if "at" in e:
            obtained[eid] = _fig3_5_value(eid, e["at"], w, simulated)
    return TargetResult(table, fig, obtained,
                        parameters=f"ε0 = {eps0}, ζ = {s['zeta']} (assumed); "
                                   "a = ε0ω (printed ε0 = aω read as ε0 = a/ω)")


def _fig3_5_value(eid: str, at: dict[str, Any], w: np.ndarray,
                  simulated: dict[tuple[float, float, float], float]) -> float:
    """The value of the Fig 3.5 entry ``eid`` at ``at = {zeta, L, eps0}``: the DF stability
    limit ``F/K`` (``*_df_*``) or its relative deviation from the simulated threshold of the
    same case (``*_sim_*``; ``simulated`` maps the config's ``(zeta, L, eps0)`` cases)."""
    z, L0, e = at["zeta"], at["L"], at["eps0"]
    df = _df_at(L0, z, e, w)
    if eid.startswith("ch3_fig3_5_df_"):
        return df
    if eid.startswith("ch3_fig3_5_sim_"):
        if (z, L0, e) not in simulated:
            raise InputError(f"reference entry {eid}: at (zeta, L, eps0) = {(z, L0, e)} is "
                             f"not a simulated case; allowed: {sorted(simulated)} (config "
                             "ch3.fig3_5.sim with ch3.fig3_5.eps0)")
        return abs(simulated[(z, L0, e)] - df) / df
    raise InputError(f"reference entry {eid}: no evaluation for this id (allowed prefixes: "
                     "ch3_fig3_5_df_, ch3_fig3_5_sim_)")


@target("hirai_fig3_6", entries=True)
def fig3_6(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.6: stability-limit curves (ζ constant).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``omega``, ``dde``, ``fig3_6``.
    """
    s = settings["ch3"]
    w = grids.linear(s["omega"])
    p = s["fig3_6"]
    z = p["zeta"]
    cases = [(z, L0, e) for e, L0 in p["sim"]]
    # homogeneity (3.3): the threshold of the first case at 2 eps0 (simulated with the rest)
    (_, L0, e) = cases[0]
    table, sims = compute_limit_family(w, [(e, z, e) for e in p["eps0"]],
                                       cases + [(z, L0, 2 * e)], "eps0", s)
    table = table.iloc[:-1]  # the scaling run is a check, not a point of the figure
    fig, ax = plot_limit_family(table, "eps0", "○ stick-slip DDE simulation")
    ax.legend(fontsize=8, loc="upper left")
    obtained = {eid: _df_at(e["at"]["L"], e["at"]["zeta"], e["at"]["eps0"], w)
                for eid, e in entries.items() if "at" in e}
    fk, fk2 = sims[0], sims[-1]
    obtained["ch3_fig3_6_sim_e1_l1"] = abs(fk - _df_at(L0, z, e, w)) / _df_at(L0, z, e, w)
    obtained["ch3_fig3_6_sim_scaling"] = abs(fk2 / fk - 2.0)
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {z}, ε0 = {p['eps0']} (assumed)")


def _delay_runs(p: dict[str, Any]) -> dict[float, dict[str, np.ndarray]]:
    out = {}
    for L in p["L"]:
        r = simulate_friction_dde(p["zeta"], L, 0.0, p["x0"], p["tau_end"], p["dt"],
                                  record_every=10)
        d = dt.delta_method(p["zeta"], L, p["x0"], p["dtau"], p["tau_end"])
        out[L] = {"tau": r["tau_rec"], "x": r["eps_rec"], "v": r["v_rec"], "delta": d}
    return out


def _delay_obtained(runs: dict[float, dict[str, np.ndarray]], entries: dict[str, Any]
                    ) -> dict[str, Any]:
    """Extrema of the runs at the entries' ``at.L`` (Figs 3.10, 3.12): by the id's ending,
    ``_x1``, ``_tau1``, ``_x2`` of the exact run, ``_delta_x1`` the relative difference of
    the δ method at the first extremum, ``_grows`` whether the third extremum exceeds the
    first."""
    obtained: dict[str, Any] = {}
    for eid, e in entries.items():
        if "at" not in e:
            continue
        L = e["at"]["L"]
        if L not in runs:
            raise InputError(f"reference entry {eid}: at.L = {L!r} is not a simulated dead "
                             f"time; allowed: {sorted(runs)} (config ch3.fig3_10.L)")
        r = runs[L]
        ex = reversal_extrema(r["tau"], r["x"], r["v"])
        if eid.endswith("_delta_x1"):
            exd = reversal_extrema(r["delta"]["tau"], r["delta"]["x"], r["delta"]["v"])
            obtained[eid] = abs(exd[0][1] - ex[0][1]) / abs(ex[0][1])
        elif eid.endswith("_x1"):
            obtained[eid] = ex[0][1]
        elif eid.endswith("_tau1"):
            obtained[eid] = ex[0][0]
        elif eid.endswith("_x2"):
            obtained[eid] = ex[1][1]
        elif eid.endswith("_grows"):
            obtained[eid] = bool(abs(ex[2][1]) > abs(ex[0][1]))
        else:
            raise InputError(f"reference entry {eid}: no evaluation for this id (allowed "
                             "endings: _x1, _tau1, _x2, _delta_x1, _grows)")
    return obtained


def plot_fig3_10(runs: dict[float, dict[str, np.ndarray]], p: dict[str, Any]):
    """Phase-plane trajectories, one panel per dead time: exact DDE integration and the
    δ method.

    Parameters
    ----------
    runs : dict
        ``{L: {"tau", "x", "v", "delta"}}`` of the runs (``delta``: the δ-method points).
    p : dict
        The config block ``fig3_10`` (``zeta``, ``dtau``).

    Returns
    -------
    Figure
        The figure.
    """
    fig, axes = new_figure(1, len(runs), width=9.0, height=4.6)
    for ax, (L, r) in zip(np.atleast_1d(axes), runs.items(), strict=True):
        d = r["delta"]
        ax.plot(r["x"], r["v"], "k-", lw=0.9, label="exact DDE integration")
        ax.plot(d["x"], d["v"], "o-", ms=2.5, color="C3", lw=0.6,
                label=f"δ method, Δτ = {p['dtau']}")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x")
        ax.set_ylabel(r"$\dot{x}$")
        ax.set_title(f"L = {L:g} ({'stable' if L < dt.critical_delay(p['zeta']) else 'unstable'})",
                     fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
    return fig


@target("hirai_fig3_10", entries=True)
def fig3_10(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.10: phase-plane trajectories of the system with dead time.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``fig3_10``. An entry whose id or ``at:`` point it cannot
    evaluate raises InputError.
    """
    p = settings["ch3"]["fig3_10"]
    runs = _delay_runs(p)
    rows = []
    for L, r in runs.items():
        d = r["delta"]
        rows.append(pd.DataFrame({"L": L, "method": "DDE", "tau": r["tau"], "x": r["x"],
                                  "x_dot": r["v"]}))
        rows.append(pd.DataFrame({"L": L, "method": "delta", "tau": d["tau"], "x": d["x"],
                                  "x_dot": d["v"]}))
    return TargetResult(pd.concat(rows), plot_fig3_10(runs, p), _delay_obtained(runs, entries),
                        parameters=f"ζ = {p['zeta']}, L = {p['L']}, x = {p['x0']} on [−L, 0], "
                                   f"Δτ = {p['dtau']} (printed)")


@target("hirai_fig3_12", entries=True)
def fig3_12(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.12: transient response of Eq. (3.12) (ζ = 0.4).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``fig3_10``. An entry whose id or ``at:`` point it cannot
    evaluate raises InputError.
    """
    p = settings["ch3"]["fig3_10"]
    runs = _delay_runs(p)
    fig, ax = new_figure()
    rows = []
    for k, (L, r) in enumerate(runs.items()):
        d = r["delta"]
        ax.plot(np.r_[-L, r["tau"]], np.r_[p["x0"], r["x"]], color=f"C{k}",
                label=f"L = {L:g}, exact DDE")
        ax.plot(d["tau"], d["x"], "o", ms=2.5, mfc="none", color=f"C{k}",
                label=f"L = {L:g}, δ method")
        rows.append(pd.DataFrame({"L": L, "tau": r["tau"], "x": r["x"]}))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"$\tau = \omega_0 t$")
    ax.set_ylabel("x(τ)")
    ax.legend(fontsize=8)
    obtained = _delay_obtained(runs, entries)
    obtained["ch3_fig3_12_delta_agrees"] = max(_delta_deviation(r, p["x0"])
                                               for r in runs.values())
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"ζ = {p['zeta']}, L = {p['L']}, x = {p['x0']} on [−L, 0]")


def _delta_deviation(r: dict[str, Any], scale: float) -> float:
    """max |x_δ(τ_k) − x_exact(τ_k)| / scale over the δ-method points: how far the
    graphical solution strays from the exact one on a plot scaled to the step."""
    d = r["delta"]
    return float(np.max(np.abs(d["x"] - np.interp(d["tau"], r["tau"], r["x"]))) / scale)


# the ids of Figs 3.11 and 3.13 (the same run), in the order of _friction_obtained
FRICTION_IDS = {
    "fig3_11": ("ch3_fig3_11_eps_final", "ch3_fig3_11_tau_stop", "ch3_fig3_11_first_reversal",
                "ch3_fig3_11_delta_eps_final", "ch3_fig3_11_within_band"),
    "fig3_13": ("ch3_fig3_13_eps_final", "ch3_fig3_13_tau_stop", "ch3_fig3_13_first_reversal",
                "ch3_fig3_13_delta_eps_final", "ch3_fig3_13_within_band"),
}


def _friction_run(p: dict[str, Any]) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    r = simulate_friction_dde(p["zeta"], p["L"], p["fk"], p["eps0"], p["tau_end"], p["dt"],
                              record_every=10)
    d = dt.delta_method(p["zeta"], p["L"], p["eps0"], p["dtau"], p["tau_end"], fk=p["fk"])
    return r, d


def _friction_obtained(r, d, fig_id: str) -> dict[str, Any]:
    ex = reversal_extrema(r["tau_rec"], r["eps_rec"], r["v_rec"])
    values = (float(r["eps"]), float(r["tau_stick"]), ex[0][1], float(d["x"][-1]),
              bool(abs(float(r["eps"])) <= 0.5))
    return dict(zip(FRICTION_IDS[fig_id], values, strict=True))


@target("hirai_fig3_11")
def fig3_11(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 3.11: phase-plane trajectory of the system with Coulomb friction and dead time.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``fig3_11``.
    """
    p = settings["ch3"]["fig3_11"]
    r, d = _friction_run(p)
    fig, ax = new_figure(width=6.0, height=5.0)
    ax.plot(r["eps_rec"], r["v_rec"], "k-", lw=0.9, label="exact stick-slip DDE")
    ax.plot(d["x"], d["v"], "o-", ms=2.5, lw=0.6, color="C3", label=f"δ method, Δτ = {p['dtau']}")
    ax.axvspan(-p["fk"], p["fk"], color="0.9", zorder=0, label=r"$|\varepsilon| \leq F/K$")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(r"$\varepsilon$")
    ax.set_ylabel(r"$\dot{\varepsilon}$")
    ax.legend(fontsize=7, loc="lower right")
    table = pd.concat([pd.DataFrame({"method": "DDE", "tau": r["tau_rec"], "eps": r["eps_rec"],
                                     "eps_dot": r["v_rec"]}),
                       pd.DataFrame({"method": "delta", "tau": d["tau"], "eps": d["x"],
                                     "eps_dot": d["v"]})])
    obtained = _friction_obtained(r, d, "fig3_11")
    # L1104/L1214: at L = 1.0 > L_c(0.4) the friction makes the step response come to rest
    obtained["ch3_fig3_11_settles"] = bool(r["stuck"] and not r["grown"]
                                           and np.isfinite(r["tau_stick"]))
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {p['zeta']}, F/K = {p['fk']}, L = {p['L']}, "
                                   f"ε = {p['eps0']} on [−L, 0], Δτ = {p['dtau']} (printed)")


@target("hirai_fig3_13")
def fig3_13(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 3.13: transient response of Eq. (3.3) (ζ = 0.4, F/K = 0.5, L = 1.0).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``fig3_11``.
    """
    p = settings["ch3"]["fig3_11"]
    r, d = _friction_run(p)
    fig, ax = new_figure()
    ax.plot(np.r_[-p["L"], r["tau_rec"]], np.r_[p["eps0"], r["eps_rec"]], "k-",
            label="exact stick-slip DDE")
    ax.plot(d["tau"], d["x"], "o", ms=2.5, mfc="none", color="C3", label="δ method")
    ax.axhspan(-p["fk"], p["fk"], color="0.92", zorder=0)
    ax.set_xlabel(r"$\tau = \omega_0 t$")
    ax.set_ylabel(r"$\varepsilon(\tau)$")
    ax.legend(fontsize=8)
    table = pd.DataFrame({"tau": r["tau_rec"], "eps": r["eps_rec"], "eps_dot": r["v_rec"]})
    obtained = _friction_obtained(r, d, "fig3_13")
    obtained["ch3_fig3_13_delta_agrees"] = _delta_deviation(
        {"tau": r["tau_rec"], "x": r["eps_rec"], "delta": d}, p["eps0"])
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {p['zeta']}, F/K = {p['fk']}, L = {p['L']}, "
                                   f"ε = {p['eps0']} on [−L, 0] (printed)")


# ---------------------------------------------------------------------------- Part B
def _servo(s: dict[str, Any], alpha: float, L: float | None = None) -> dt.RelayDeadTime:
    r = s["relay"]
    return dt.RelayDeadTime(r["KM"], r["T1"], r["L"] if L is None else L, alpha)


def _relay_params(s: dict[str, Any]) -> str:
    r = s["relay"]
    return f"KM = {r['KM']}, T1 = {r['T1']}, L = {r['L']}"


def _sustained(servo: dt.RelayDeadTime, at: dict[str, Any]) -> bool:
    """:func:`sustains_oscillation` from ``at["theta0"]`` over ``at["t_end"]`` with
    threshold ``at["v_min"]``."""
    return sustains_oscillation(servo, at["theta0"], at["t_end"], at["v_min"])


def compute_fig3_16(s: dict[str, Any]) -> pd.DataFrame:
    """A_min of both stagnation branches over the ω grid, one block per F/M.

    Parameters
    ----------
    s : dict
        The inner ``ch3`` mapping with ``relay`` and ``fig3_16`` (``alpha``, ``omega``).

    Returns
    -------
    pandas.DataFrame
        Columns ``alpha, omega`` [rad/s], ``A_min`` [rad], ``branch`` (``published`` or
        ``corrected``) and ``stagnation`` (ω > ω_stag).
    """
    w = grids.linear(s["fig3_16"]["omega"])
    rows = []
    for a in s["fig3_16"]["alpha"]:
        sv = _servo(s, a)
        ws = sv.omega_stag()
        for branch in ("published", "corrected"):
            A = sv.minimum_amplitude(w, branch)
            rows.append(pd.DataFrame({"alpha": a, "omega": w, "A_min": A, "branch": branch,
                                      "stagnation": w > ws}))
    return pd.concat(rows)


def plot_fig3_16(table: pd.DataFrame, s: dict[str, Any]):
    """A_min over ω (log axis) per F/M: published curves solid, the corrected
    stagnation branch dashed, ω_stag as circles.

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_fig3_16`.
    s : dict
        The inner ``ch3`` mapping (``relay``).

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    for k, (a, g) in enumerate(table.groupby("alpha", sort=False)):
        for branch, ls in (("published", "-"), ("corrected", "--")):
            b = g[g.branch == branch]
            sel = b.stagnation if branch == "corrected" else np.ones(len(b), bool)
            if branch == "corrected" and not sel.any():
                continue
            ax.semilogy(b.omega[sel], np.maximum(b.A_min[sel], 1e-4), ls, color=f"C{k}",
                        lw=1.1, label=f"F/M = {a:g}" if branch == "published" else None)
        sv = _servo(s, a)
        ws = sv.omega_stag()
        if ws < g.omega.iloc[-1]:
            ax.semilogy([ws], [float(sv.minimum_amplitude([ws * (1 - 1e-9)])[0])], "o",
                        mfc="none", color=f"C{k}")
    ax.plot([], [], "k-", label="(3.28) / (3.38) as published")
    ax.plot([], [], "k--", label=r"stagnation branch corrected ($A \geq |\theta_s|$)")
    ax.set_ylim(1e-3, 50)
    ax.set_xlim(0, np.pi / s["relay"]["L"])
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel(r"$A_{\min}$ [rad]")
    ax.text(3, 0.002, "fundamental harmonic above the curves; ○ stagnation limit", fontsize=7)
    ax.legend(fontsize=7, loc="upper right")
    return fig


def _fig3_16_closed_form(s: dict[str, Any], entries: dict[str, Any]
                         ) -> tuple[dict[str, Any], dict[str, str]]:
    """The jumps at ω_stag, printed values and the no-root statement of Fig 3.16."""
    obtained: dict[str, Any] = {}
    # the jump of A_min at ω_stag: published (3.38) ratio, corrected |ratio − 1|
    for eid, e in entries.items():
        if eid.startswith("ch3_fig3_16_jump_"):
            sv = _servo(s, e["at"]["alpha"])
            ws = sv.omega_stag()
            low = float(sv.minimum_amplitude([ws * (1 - 1e-9)])[0])
            if eid.startswith("ch3_fig3_16_jump_published_"):
                obtained[eid] = float(sv.minimum_amplitude([ws * (1 + 1e-9)], "published")[0]
                                      ) / low
            else:
                obtained[eid] = abs(float(
                    sv.minimum_amplitude([ws * (1 + 1e-9)], "corrected")[0]) / low - 1)
        elif eid.startswith("ch3_fig3_16_low_"):
            at = e["at"]
            obtained[eid] = float(_servo(s, at["alpha"]).minimum_amplitude([at["omega"]])[0])
    at = entries["ch3_fig3_16_a04_no_touch_no_stagnation"]["at"]
    obtained["ch3_fig3_16_a04_no_touch_no_stagnation"] = (
        _servo(s, at["alpha"]).self_oscillation() is None)
    at = entries["ch3_fig3_16_a03_touch"]["at"]
    obtained["ch3_fig3_16_a03_touch"] = float(_servo(s, at["alpha"]).self_oscillation()[0])
    # L1328: dead time shrinks the region against Fig 2.9 (L = 0): A_min is raised by L?
    at = entries["ch3_fig3_16_region_reduced_by_l"]["at"]
    A_L = float(_servo(s, at["alpha"]).minimum_amplitude([at["omega"]])[0])
    A_0 = float(_servo(s, at["alpha"], at["L_ref"]).minimum_amplitude([at["omega"]])[0])
    obtained["ch3_fig3_16_region_reduced_by_l"] = A_L > A_0
    note = (f"A_min = {A_L:.4g} with L = {s['relay']['L']} against {A_0:.4g} without "
            "dead time")
    return obtained, {"ch3_fig3_16_region_reduced_by_l": note}


def _fig3_16_simulated(s: dict[str, Any], entries: dict[str, Any]
                       ) -> tuple[dict[str, Any], dict[str, str]]:
    """The relay simulations that decide the branches of Fig 3.16."""
    obtained: dict[str, Any] = {}
    # L1443 as printed: no self-oscillation of any kind at F/M = 0.4 (relay simulation, A = 0)
    at = entries["ch3_fig3_16_a04_no_touch"]["at"]
    obtained["ch3_fig3_16_a04_no_touch"] = not _sustained(_servo(s, at["alpha"]), at)
    # low branch at 0.97/1.03 A_min, high branch below the published bound
    for eid in ("ch3_fig3_16_sim_low_locked", "ch3_fig3_16_sim_low_unlocked"):
        at = entries[eid]["at"]
        sv = _servo(s, at["alpha"])
        A_min = float(sv.minimum_amplitude([at["omega"]])[0])
        locked = locks_to_input(sv, at["A_over_Amin"] * A_min, at["omega"], at["t_end"])
        obtained[eid] = locked if eid == "ch3_fig3_16_sim_low_locked" else not locked
    at = entries["ch3_fig3_16_sim_high_locks_below_published"]["at"]
    sv, w = _servo(s, at["alpha"]), at["omega"]
    A_pub = float(sv.minimum_amplitude([w], "published")[0])
    A_cor = float(sv.minimum_amplitude([w], "corrected")[0])
    A_test = np.sqrt(A_pub * A_cor)  # geometric middle between the two bounds
    obtained["ch3_fig3_16_sim_high_locks_below_published"] = locks_to_input(sv, A_test, w)
    note = (f"ω = {w:g}, F/M = {at['alpha']:g}: simulated at A = {A_test:.4g} (published "
            f"bound {A_pub:.4g}, corrected {A_cor:.4g})")
    # L1410 as printed: below the published stagnation bound (3.38) no fundamental
    # harmonic; tested at 0.9 of that bound
    at = entries["ch3_fig3_16_high_branch_as_printed"]["at"]
    sv_h = _servo(s, at["alpha"])
    A_h = at["A_over_Apub"] * float(sv_h.minimum_amplitude([at["omega"]], "published")[0])
    obtained["ch3_fig3_16_high_branch_as_printed"] = not locks_to_input(sv_h, A_h, at["omega"],
                                                                        at["t_end"])
    # the corrected branch reaches A = 0 where theta_s = 0: a stagnating self-oscillation,
    # which the relay simulation with A = 0 finds as well
    at = entries["ch3_fig3_16_corrected_zero_a04"]["at"]
    obtained["ch3_fig3_16_corrected_zero_a04"] = (
        _servo(s, at["alpha"]).stagnating_self_oscillation())
    at = entries["ch3_fig3_16_sim_stagnating_selfosc_a04"]["at"]
    sv = _servo(s, at["alpha"])
    w_b7 = sv.stagnating_self_oscillation()
    _, sw = relay_delay_response(sv, 0.0, 1.0, [at["theta0"], 0.0], at["t_end"],
                                 dense_output=False)
    obtained["ch3_fig3_16_sim_stagnating_selfosc_a04"] = abs(switching_frequency(sw) / w_b7 - 1)
    return obtained, {"ch3_fig3_16_sim_high_locks_below_published": note}


@target("hirai_fig3_16", entries=True)
def fig3_16(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.16: region where the fundamental-harmonic oscillation occurs with dead time in
    relay switching.

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``relay``, ``fig3_16``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    table = compute_fig3_16(s)
    closed, notes = _fig3_16_closed_form(s, entries)
    simulated, sim_notes = _fig3_16_simulated(s, entries)
    obtained, notes = {**closed, **simulated}, {**sim_notes, **notes}
    return TargetResult(table, plot_fig3_16(table, s), obtained, notes,
                        parameters=f"{_relay_params(s)}, F/M = {s['fig3_16']['alpha']} "
                                   "(assumed)")


# the ids of Fig 3.17 (a), (b) (config fig3_17.alpha = 0.1, 0.4), in the order of the builder
FIG3_17_IDS = {
    "a": ("ch3_fig3_17a_t0", "ch3_fig3_17a_phi2_deg", "ch3_fig3_17a_phi1_deg", "ch3_fig3_17a_v0",
          "ch3_fig3_17a_vl", "ch3_fig3_17a_vt2", "ch3_fig3_17a_max_theta",
          "ch3_fig3_17a_sim_waveform", "ch3_fig3_17a_no_stagnation"),
    "b": ("ch3_fig3_17b_t0", "ch3_fig3_17b_phi2_deg", "ch3_fig3_17b_phi1_deg", "ch3_fig3_17b_v0",
          "ch3_fig3_17b_vl", "ch3_fig3_17b_vt2", "ch3_fig3_17b_max_theta",
          "ch3_fig3_17b_sim_waveform", "ch3_fig3_17b_no_stagnation"),
}


@target("hirai_fig3_17")
def fig3_17(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 3.17: output-velocity waveform for a forced input (KM = 50, T1 = 0.1, L = 0.05, A
    = 10, ω = 20).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``relay``, ``fig3_17``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    p = s["fig3_17"]
    A, w = p["A"], p["omega"]
    T = np.pi / w
    t = np.linspace(0, 2 * T, 801)
    fig, axes = new_figure(1, len(p["alpha"]), width=9.0, height=4.2)
    rows, obtained = [], {}
    for ax, a, lab in zip(np.atleast_1d(axes), p["alpha"], "ab", strict=False):
        sv = _servo(s, a)
        th, v = sv.waveform(t, w)
        traj, sw = relay_delay_response(sv, A, w, [0.0, 0.0], 8.0)
        v_sim = traj.evaluate(sw[-2] + t[:-1])[1]
        ax.plot(t, v, "k-", label="closed form (3.22)-(3.24)")
        ax.plot(t[:-1:20], v_sim[::20], "o", ms=3, mfc="none", color="C3",
                label="relay simulation")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_title(f"({lab}) F/M = {a:g}", fontsize=9)
        ax.set_xlabel("t [s] (frame A)")
        ax.set_ylabel("θ′ [rad/s]")
        ax.legend(fontsize=7, loc="lower right")
        rows.append(pd.DataFrame({"alpha": a, "t": t, "theta": th, "theta_dot": v}))
        t0 = float(sv.t0(w))
        phi1 = float(np.degrees(np.arcsin(sv.KM * float(sv.Q(w)) / A)))
        vv = sv.waveform(np.array([0.0, sv.L, T / 2]), w)[1]
        values = (t0, float(np.degrees(w * t0)), phi1, float(vv[0]), float(vv[1]), float(vv[2]),
                  float(np.max(np.abs(th))), float(np.max(np.abs(v_sim - v[:-1]))),
                  bool(t0 >= sv.L and w < sv.omega_stag()))
        obtained.update(zip(FIG3_17_IDS[lab], values, strict=True))
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, A = {A}, ω = {w} (printed)")


@target("hirai_fig3_19", entries=True)
def fig3_19(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.19: output-velocity waveform with stagnation (KM = 50, T1 = 0.1, L = 0.05, A =
    10, ω = 20).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``relay``, ``fig3_19``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    p = s["fig3_19"]
    A, w, a = p["A"], p["omega"], p["alpha"]
    sv = _servo(s, a)
    st = sv.stagnation(w)
    T = st["half_period"]
    t = np.linspace(0, 2 * T, 801)
    th, v = sv.stagnation_waveform(t, w)
    traj, sw = relay_delay_response(sv, A, w, [0.0, 0.0], 20.0)  # the dwell value converges slowly
    # frame B starts when the output reaches +M: L after an upward switching
    v_sim = traj.evaluate(sw[-2] + sv.L + t[:-1])[1]
    fig, ax = new_figure()
    ax.plot(t, v, "k-", label="closed form (3.30), (3.33) corrected")
    ax.plot(t[:-1:16], v_sim[::16], "o", ms=3, mfc="none", color="C3", label="relay simulation")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s] (frame B: output 0 → +M at t = 0)")
    ax.set_ylabel("θ′ [rad/s]")
    ax.legend(fontsize=8)
    table = pd.DataFrame({"t": t, "theta": th, "theta_dot": v})
    T_move = T - sv.L
    obtained = {"ch3_fig3_19_peak": float(sv.stagnation_waveform(T_move, w)[1]),
                "ch3_fig3_19_sim_theta_s": abs(abs(float(traj.evaluate(sw[-1])[0, 0]))
                                               - abs(st["theta_s"])),
                "ch3_fig3_19_sim_not_theta0": abs(abs(float(traj.evaluate(sw[-1])[0, 0]))
                                                  - abs(st["theta0"])),
                "ch3_fig3_19_t_stop": st["T_stop"],
                "ch3_fig3_19_theta0": st["theta0"], "ch3_fig3_19_theta_s": st["theta_s"],
                "ch3_fig3_19_v_013": float(sv.stagnation_waveform(
                    entries["ch3_fig3_19_v_013"]["at"]["t"], w)[1]),
                # L1414/L1418: the simulated steady response dwells (θ′ ≡ 0 segments)
                "ch3_fig3_19_stagnates": dwells_after(traj, 10.0),
                "ch3_fig3_19_stagnation_formulas_apply": bool(w > sv.omega_stag()
                                                              and st["T_stop"] <= sv.L),
                "ch3_fig3_19_sim_waveform": float(np.max(np.abs(v_sim - v[:-1])))}
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, A = {A}, ω = {w}, F/M = {a} (printed)")


@target("hirai_fig3_20", entries=True)
def fig3_20(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.20: limit for the occurrence of output stagnation (T1 = 0.1).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``relay``, ``L_family``, ``fig3_20``.
    """
    s = settings["ch3"]
    T1 = s["relay"]["T1"]
    fig, ax = new_figure()
    rows = []
    for L in s["L_family"]:
        e = np.exp(-L / T1)
        a = np.linspace(0, e, s["fig3_20"]["alpha_num"], endpoint=False)
        ws = np.array([_servo(s, x, L).omega_stag() for x in a])
        rows.append(pd.DataFrame({"L": L, "alpha": a, "omega_stag": ws}))
        ax.plot(a, ws, label=f"L = {L:g} s")
    ax.set_yscale("log")
    ax.set_ylim(1, 500)
    ax.set_xlim(0, 1)
    ax.set_xlabel("F/M")
    ax.set_ylabel("ω [rad/s]")
    ax.text(0.05, 2, "stagnation above the curves", fontsize=8)
    ax.legend(fontsize=8)
    obtained = {eid: _fig3_20_value(eid, e["at"], s) for eid, e in entries.items()}
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"T1 = {T1} (printed), L = {s['L_family']} (assumed)")


def _fig3_20_value(eid: str, at: dict[str, Any], s: dict[str, Any]) -> Any:
    """The value of the Fig 3.20 entry ``eid`` at ``at = {alpha, L}``: ``omega_stag``
    (3.40), for ``ch3_fig3_20_l005_a0`` as ``omega_stag L/pi``; for ``*_sim_*`` whether the
    simulated response at ``A`` and ``omega_over_stag`` x ``omega_stag`` dwells."""
    sv = _servo(s, at["alpha"], at["L"])
    if eid.startswith("ch3_fig3_20_sim_"):
        # simulation just below/above the curve: dwell with θ' ≡ 0?
        dwells = _dwells(sv, at["A"], at["omega_over_stag"] * sv.omega_stag())
        return not dwells if eid.endswith("_no_dwell") else dwells
    if eid == "ch3_fig3_20_l005_a0":
        return sv.omega_stag() * at["L"] / np.pi
    return sv.omega_stag()


def _dwells(sv: dt.RelayDeadTime, A: float, omega: float) -> bool:
    """Whether the simulated response from rest dwells (friction-stuck) after 4 s of 6."""
    return dwells_after(relay_delay_response(sv, A, omega, [0.0, 0.0], 6.0,
                                             dense_output=False)[0], 4.0)


@target("hirai_fig3_21", entries=True)
def fig3_21(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.21: region where self-oscillation occurs.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``relay``, ``fig3_21``.
    """
    s = settings["ch3"]
    T1 = s["relay"]["T1"]
    Ls = grids.linear(s["fig3_21"]["L"])
    astar = np.array([dt.self_oscillation_limit_alpha(L, T1) for L in Ls])
    fig, ax = new_figure()
    ax.plot(Ls, astar, "k-")
    ax.fill_between(Ls, 0, astar, color="0.9")
    ax.text(0.02, 0.05, "self-oscillation\n(no stagnation)", fontsize=8)
    ax.set_xlabel("L [s]")
    ax.set_ylabel("F/M")
    ax.set_xlim(0, Ls[-1])
    ax.set_ylim(0, 0.5)
    table = pd.DataFrame({"L": Ls, "alpha_star": astar})
    obtained: dict[str, Any] = {
        eid: dt.self_oscillation_limit_alpha(e["at"]["L"], T1)
        for eid, e in entries.items() if e.get("at", {}).keys() == {"L"}}
    obtained["ch3_fig3_21_monotone"] = bool(np.all(np.diff(astar) < 0))
    obtained["ch3_fig3_21_grows_then_shrinks"] = bool(np.argmax(astar) not in (0,))
    # α* at L = 0.05 vs Fig 3.16 and the relay simulation (A = 0): α = 0.3 oscillates
    obtained["ch3_fig3_21_sim_a03_omega"] = _simulated_self_frequency(
        s, entries["ch3_fig3_21_sim_a03_omega"]["at"])
    # L1476 as printed, at ±10 % of the boundary α*(L): below it the servo (A = 0)
    # self-oscillates, above it not; the narrowed statement: no root of (3.41) above
    for eid in ("ch3_fig3_21_below_selfosc", "ch3_fig3_21_above_no_selfosc",
                "ch3_fig3_21_above_no_selfosc_no_stagnation"):
        at = entries[eid]["at"]
        a = at["alpha_over_astar"] * dt.self_oscillation_limit_alpha(at["L"], T1)
        sv = _servo(s, a, at["L"])
        if eid == "ch3_fig3_21_below_selfosc":
            obtained[eid] = _sustained(sv, at)
        elif eid == "ch3_fig3_21_above_no_selfosc":
            obtained[eid] = not _sustained(sv, at)
        else:
            obtained[eid] = sv.self_oscillation() is None
    # L1484: without friction the dead time always brings a self-oscillation
    obtained["ch3_fig3_21_f0_always_selfosc"] = all(
        _servo(s, 0.0, float(L)).self_oscillation() is not None for L in Ls)
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {T1} (assumed as in all examples); α* depends on L/T1")


def _simulated_self_frequency(s: dict[str, Any], at: dict[str, Any]) -> float:
    """Switching frequency [rad/s] of the relay simulation with ``A = 0`` at ``at.alpha``
    (dead time of the config's relay), from ``theta = at.theta0`` over ``at.t_end`` s."""
    _, sw = relay_delay_response(_servo(s, at["alpha"]), 0.0, 1.0, [at["theta0"], 0.0],
                                 at["t_end"], dense_output=False)
    return switching_frequency(sw)


def _self_osc_family(s: dict[str, Any]) -> pd.DataFrame:
    T1 = s["relay"]["T1"]
    rows = []
    for L in s["L_family"]:
        astar = dt.self_oscillation_limit_alpha(L, T1)
        for a in np.linspace(0, astar, s["fig3_22_23"]["alpha_num"])[:-1]:
            res = _servo(s, float(a), L).self_oscillation()
            if res is not None:
                rows.append({"L": L, "alpha": a, "omega": res[0],
                             "phi2_deg": np.degrees(res[0] * res[1]), "curve": "solid"})
        sv = _servo(s, astar, L)
        rows.append({"L": L, "alpha": astar, "omega": sv.omega_s_limit(),
                     "phi2_deg": np.degrees(sv.omega_s_limit() * L), "curve": "limit"})
    # the dashed limit (its construction is not printed), read as the locus (α*(L), ω_s(L))
    # over L spanning the family (not the per-L curve (3.43))
    for L in np.geomspace(min(s["L_family"]), max(s["L_family"]), 40):
        astar = dt.self_oscillation_limit_alpha(float(L), T1)
        w_s = _servo(s, astar, float(L)).omega_s_limit()
        rows.append({"L": L, "alpha": astar, "omega": w_s,
                     "phi2_deg": np.degrees(w_s * L), "curve": "locus"})
    return pd.DataFrame(rows)


def _plot_family(table: pd.DataFrame, col: str, ylabel: str):
    fig, ax = new_figure()
    for k, (L, g) in enumerate(table[table.curve.isin(("solid", "limit"))].groupby("L")):
        g = g.sort_values("alpha")  # the curve ends at its limit point (t0 = L)
        ax.plot(g.alpha, g[col], color=f"C{k}", label=f"L = {L:g} s")
    loc = table[table.curve == "locus"].sort_values("alpha")
    ax.plot(loc.alpha, loc[col], "k--", lw=1,
            label=r"limit: locus ($\alpha^*(L)$, $\omega_s(L)$) over $L$")
    lim = table[table.curve == "limit"]
    ax.plot(lim.alpha, lim[col], "o", mfc="none", color="k", label=r"end points $\alpha^*(L)$")
    ax.set_xlabel("F/M")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="best")
    return fig, ax


@target("hirai_fig3_22", entries=True)
def fig3_22(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.22: self-oscillation angular frequency.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``relay``, ``L_family``, ``fig3_22_23``.
    """
    s = settings["ch3"]
    table = _self_osc_family(s)
    fig, ax = _plot_family(table, "omega", "ω [rad/s]")
    ax.set_yscale("log")
    obtained: dict[str, Any] = {
        eid: _servo(s, e["at"]["alpha"], e["at"]["L"]).self_oscillation()[0]
        for eid, e in entries.items() if "at" in e and eid != "ch3_fig3_22_sim_a03"}
    at = entries["ch3_fig3_22_sim_a03"]["at"]
    w_sim = _simulated_self_frequency(s, at)
    w_closed = _servo(s, at["alpha"]).self_oscillation()[0]
    obtained["ch3_fig3_22_sim_a03"] = abs(w_sim / w_closed - 1)
    obtained["ch3_fig3_22_increasing"] = bool(all(
        np.all(np.diff(g.omega) > 0) for _, g in table[table.curve == "solid"].groupby("L")))
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {s['relay']['T1']}, L = {s['L_family']} (assumed)")


@target("hirai_fig3_23", entries=True)
def fig3_23(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """Build Fig 3.23: phase difference between output velocity and error signal in self-
    oscillation.

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``relay``, ``L_family``, ``fig3_22_23``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    table = _self_osc_family(s)
    fig, ax = _plot_family(table, "phi2_deg", r"$\varphi_2 = \omega t_0$ [deg]")
    obtained = {}
    for eid, e in entries.items():
        at = e["at"]
        if "alpha" in at:  # φ2 = ω t0 of the self-oscillation at (L, F/M)
            w, t0 = _servo(s, at["alpha"], at["L"]).self_oscillation()
            obtained[eid] = float(np.degrees(w * t0))
        else:  # φ2 = ω_s L at the existence limit α*(L)
            lim = table[(table.curve == "limit") & np.isclose(table.L, at["L"])]
            obtained[eid] = float(lim.phi2_deg.iloc[0])
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {s['relay']['T1']}, L = {s['L_family']} (assumed); "
                                   "φ2 in degrees (unit not printed)")


@target("hirai_fig3_24")
def fig3_24(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 3.24: self-oscillation waveform (KM = 50, T1 = 0.1, L = 0.05, F/M = 0.1).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch3": {...}}`` with ``relay``, ``fig3_24``.
    """
    s = settings["ch3"]
    a = s["fig3_24"]["alpha"]
    sv = _servo(s, a)
    w, t0 = sv.self_oscillation()
    T = np.pi / w
    t = np.linspace(0, 2 * T, 801)
    th, v = sv.waveform(t, w)
    traj, sw = relay_delay_response(sv, 0.0, 1.0, [0.3, 0.0], 4.0)
    v_sim = traj.evaluate(sw[-2] + t[:-1])[1]
    fig, ax = new_figure()
    ax.plot(t, v, "k-", label="closed form, Q(ω) = 0 (3.41)")
    ax.plot(t[:-1:20], v_sim[::20], "o", ms=3, mfc="none", color="C3",
            label="relay simulation (A = 0, from θ = 0.3)")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s] (frame A)")
    ax.set_ylabel("θ′ [rad/s]")
    ax.legend(fontsize=8)
    vv = sv.waveform(np.array([0.0, sv.L, T / 2]), w)[1]
    obtained = {"ch3_fig3_24_omega": w, "ch3_fig3_24_phi2_deg": float(np.degrees(w * t0)),
                "ch3_fig3_24_v0": float(vv[0]), "ch3_fig3_24_vl": float(vv[1]),
                "ch3_fig3_24_max_theta": float(np.max(np.abs(th))),
                "ch3_fig3_24_sim_period": abs(float(sw[-1] - sw[-2]) / (2 * T) - 1),
                "ch3_fig3_24_sim_waveform": float(np.max(np.abs(v_sim - v[:-1])))}
    table = pd.DataFrame({"t": t, "theta": th, "theta_dot": v})
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, F/M = {a} (printed); ω = {w:.4f}")


# the entry ids of the sampled-data stability verdicts of sec. 3.3 per case (Fig 3.17(a), (b),
# Fig 3.24): quantity -> literal id
S1_IDS: dict[str, dict[str, str]] = {
    "a": {"k_x": "ch3_s1_a_k_x", "k_l": "ch3_s1_a_k_l", "author_stable": "ch3_s1_a_author_stable",
          "author_max_modulus": "ch3_s1_a_author_max_modulus",
          "sigma_minus_stable": "ch3_s1_a_sigma_minus_stable",
          "corrected_stable": "ch3_s1_a_corrected_stable",
          "corrected_max_modulus": "ch3_s1_a_corrected_max_modulus",
          "sim_floquet": "ch3_s1_a_sim_floquet"},
    "b": {"k_x": "ch3_s1_b_k_x", "k_l": "ch3_s1_b_k_l", "author_stable": "ch3_s1_b_author_stable",
          "author_max_modulus": "ch3_s1_b_author_max_modulus",
          "sigma_minus_stable": "ch3_s1_b_sigma_minus_stable",
          "corrected_stable": "ch3_s1_b_corrected_stable",
          "corrected_max_modulus": "ch3_s1_b_corrected_max_modulus",
          "sim_floquet": "ch3_s1_b_sim_floquet"},
    "24": {"k_x": "ch3_s1_24_k_x", "k_l": "ch3_s1_24_k_l",
           "author_stable": "ch3_s1_24_author_stable",
           "author_max_modulus": "ch3_s1_24_author_max_modulus",
           "sigma_minus_stable": "ch3_s1_24_sigma_minus_stable",
           "corrected_stable": "ch3_s1_24_corrected_stable",
           "corrected_max_modulus": "ch3_s1_24_corrected_max_modulus",
           "kf_after_neutral": "ch3_s1_24_kf_after_neutral",
           "kf_after_stable": "ch3_s1_24_kf_after_stable"},
}


def _s1_obtained(case: sampled.PeriodicCase) -> dict[str, Any]:
    """Sampled-data stability verdicts (sec. 3.3) of one periodic oscillation, by quantity."""
    v = sampled.verdicts(case)
    out = {"k_x": v["k_x"], "k_l": v["k_L"], "author_stable": v["author"]["stable"],
           "author_max_modulus": v["author"]["max_modulus"],
           "sigma_minus_stable": v["author_sigma_minus"]["stable"],
           "corrected_stable": v["corrected"]["stable"],
           "corrected_max_modulus": v["corrected"]["max_modulus"]}
    if case.A == 0:
        out["kf_after_neutral"] = float(np.min(np.abs(v["author_kf_after"]["neutral"] + 1)))
        out["kf_after_stable"] = v["author_kf_after"]["stable"]
    return out


@target("hirai_text_ch3_s0", entries=True)
def text_ch3_s0(settings: dict[str, Any], entries: dict[str, Any]) -> TargetResult:
    """The stability verdict of sec. 2.2: sign of the limit-cycle stability criterion
    (3.10)/(3.11) along the describing-function curves of Fig 3.4; negative everywhere means
    'unstable'.

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``zeta``, ``omega``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    w = grids.linear(s["omega"])
    rows = []
    fig, ax = new_figure()
    for z in s["zeta"]:
        curve = _df_curve(w, z)
        rows.append(curve)
        ax.plot(curve["L"], curve["criterion"], label=f"ζ = {z:g}")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_xlim(0, 4)
    ax.set_xlabel(r"$L = \omega_0 L'$ along the Fig 3.4 curve")
    ax.set_ylabel("stability criterion (3.10)/(3.11), F/K = a = 1")
    ax.text(0.05, 0.95, "< 0: the limit cycle is unstable", transform=ax.transAxes,
            fontsize=8, va="top")
    ax.legend(fontsize=7)
    table = pd.concat(rows)
    obtained: dict[str, Any] = {"ch3_s0_criterion_negative": bool(np.all(table["criterion"] < 0))}
    # L1130-L1132 by simulation: on the DF curve (F/K of amplitude ε0) a step slightly
    # larger than ε0 grows, a slightly smaller one comes to rest (the cycle is unstable)
    at = entries["ch3_s0_sim_unstable"]["at"]
    fk = _df_at(at["L"], at["zeta"], at["eps0"], w)
    lo, hi = (simulate_friction_dde(at["zeta"], at["L"], fk, f * at["eps0"], at["tau_end"],
                                    2e-3) for f in at["eps0_factor"])
    obtained["ch3_s0_sim_unstable"] = bool(lo["stuck"] and not lo["grown"] and hi["grown"])
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed); ω grid of Fig 3.4")


def _s1_rows(s: dict[str, Any]) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Sampled-data stability verdicts (sec. 3.3) of the periodic oscillations of Figs 3.17(a),
    3.17(b) and 3.24, with the Floquet multipliers of the simulated orbits (Jacobian of the
    half-period map) for the forced cases as the independent check."""
    p = s["fig3_17"]
    A, w = p["A"], p["omega"]
    T = np.pi / w
    rows, obtained = [], {}
    for a, lab in zip(p["alpha"], "ab", strict=False):
        sv = _servo(s, a)
        t0 = float(sv.t0(w))
        traj, sw = relay_delay_response(sv, A, w, [0.0, 0.0], 8.0)
        values = _s1_obtained(sampled.PeriodicCase(sv, A, w))
        # sampled where the output is +M and theta' > 0 (no transfer pending)
        t_mid = sw[-2] + (t0 + T) / 2
        loop = relay_delay_loop(sv.KM, sv.T1, sv.L, a, lambda x: A * np.sin(w * x))
        J = half_period_jacobian(loop, traj.evaluate(t_mid)[:, 0], LoopMode(1, 1, 1), t_mid, T,
                                 rtol=1e-11, atol=1e-13)
        z_sim = float(np.max(np.abs(np.linalg.eigvals(J))))
        values["sim_floquet"] = abs(z_sim - values["corrected_max_modulus"])
        obtained.update({S1_IDS[lab][k]: x for k, x in values.items()})
        rows.append({"case": f"Fig 3.17({lab})", "alpha": a, "A": A, "omega": w,
                     "author_max_modulus": values["author_max_modulus"],
                     "corrected_max_modulus": values["corrected_max_modulus"],
                     "simulated_max_modulus": z_sim})
    a = s["fig3_24"]["alpha"]
    sv = _servo(s, a)
    w24, _ = sv.self_oscillation()
    values = _s1_obtained(sampled.PeriodicCase(sv, 0.0, w24))
    obtained.update({S1_IDS["24"][k]: x for k, x in values.items()})
    rows.append({"case": "Fig 3.24", "alpha": a, "A": 0.0, "omega": w24,
                 "author_max_modulus": values["author_max_modulus"],
                 "corrected_max_modulus": values["corrected_max_modulus"],
                 "simulated_max_modulus": np.nan})
    return pd.DataFrame(rows), obtained


@target("hirai_text_ch3_s1")
def text_ch3_s1(settings: dict[str, Any]) -> TargetResult:
    """Build the stability verdict of ch. 3 sec. 3.3: stability of the periodic oscillations with
    relay switching dead time (verdict 「stable」).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch3": {...}}`` with ``relay``, ``fig3_17``, ``fig3_24``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    s = settings["ch3"]
    table, obtained = _s1_rows(s)
    fig, ax = new_figure()
    x = np.arange(len(table))
    for k, (col, label) in enumerate((("author_max_modulus", "author's 3×3 (as printed)"),
                                      ("corrected_max_modulus", "corrected 2×2"),
                                      ("simulated_max_modulus", "simulated orbit (Floquet)"))):
        ax.bar(x + (k - 1) * 0.27, table[col], width=0.25, label=label)
    ax.axhline(1.0, color="C3", lw=0.8, ls="--", label="|z| = 1 (stability limit)")
    ax.set_xticks(x, table["case"])
    ax.set_ylabel("largest |z| of the sampled-data characteristic equation")
    ax.legend(fontsize=7)
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}; cases of Figs 3.17(a), (b), 3.24")
