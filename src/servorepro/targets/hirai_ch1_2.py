"""Figures of 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」, chapters 1-2 and
Appendix 1: the Coulomb-friction servo (Figs 1.6-1.14), the relay servo with Coulomb
friction (Figs 2.5-2.14), the stability verdict of ch. 2 sec. 4 and 付第1表.

The builders are thin: the closed forms live in :mod:`servorepro.nonlinear.friction`,
:mod:`~servorepro.nonlinear.relay_servo` and :mod:`~servorepro.nonlinear.squarewave`; the
event-driven simulations of :mod:`~servorepro.nonlinear.loops` give the independent
values that some reference entries compare with (kind ``derived``).

Every builder receives the ``{"ch1_2": {...}}`` slice of the config (only the keys it
uses) and passes the inner mapping to the helpers.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from ..figures import new_figure
from ..fileio import InputError
from ..nonlinear import friction as fr
from ..nonlinear.loops import (
    SIM_TOL,
    coulomb_steady_state,
    coulomb_stuck_fraction,
    relay_floquet_jacobian,
    relay_forced_deviation,
    relay_period_deviation,
    relay_servo_loop,
    simulated_self_oscillation,
    third_order_stuck_fraction,
    wrap_angle,
)
from ..nonlinear.relay import relay_limit_cycle
from ..nonlinear.relay_servo import (
    FRICTION_GAIN_RULES,
    RelayServo,
    characteristic_cubic,
    floquet_roots,
    graphical_j1_phase,
    graphical_j2_phase,
    graphical_self_oscillation,
    j_functions,
)
from ..nonlinear.squarewave import TABLE1_ROWS, periodic_response, table1, table1_plant
from ..registry import TargetResult, target

# Every cross-check simulates with tolerances 1e-10/1e-12 (SIM_TOL of
# :mod:`~servorepro.nonlinear.loops`) to a steady state after many periods; the closed
# forms then agree to ~1e-10, so 1e-6 bounds are safe.


# ---------------------------------------------------------------------------- chapter 1
@target("hirai_fig1_6")
def fig1_6(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 1.6: output velocity waveform (calculated).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_6``.
    """
    settings = settings["ch1_2"]
    p = settings["fig1_6"]
    w, z, f = p["omega"], p["zeta"], p["f"]
    resp = fr.velocity_waveform(w, z, f)
    T = resp.half_period
    tau = np.linspace(0, 2 * T, p["n_points"])
    v = resp.velocity(tau)
    traj, t_up = coulomb_steady_state(w, z, f)
    v_sim = traj.evaluate(t_up + tau)[1]
    table = pd.DataFrame({"tau": tau, "theta_dot_over_A": v, "theta_dot_over_A_sim": v_sim,
                          "r_over_A": resp.input(tau)})
    fig, ax = new_figure()
    ax.plot(tau, v, "k-", label=r"$\dot{\theta}/A$, closed form (1.9)")
    ax.plot(tau[::25], v_sim[::25], "o", mfc="none", color="C3", ms=5,
            label="event-driven simulation")
    ax.plot(tau, resp.input(tau), "--", color="C0", lw=1,
            label=r"input $r/A = \sin(\omega\tau+\xi)$")
    ax.axvline(T, color="0.6", lw=0.8)
    ax.set_xlabel(r"$\tau = \omega_0 t$")
    ax.set_ylabel(r"$\dot{\theta}/A$")
    ax.set_xlim(0, 2 * T)
    ax.legend(fontsize=8, loc="lower left")
    obtained = {
        "ch1_fig1_6_xi_deg": float(np.degrees(resp.xi)),
        "ch1_fig1_6_vmax": float(fr.max_velocity(w, z, f)),
        "ch1_fig1_6_not_sticking": bool(f < float(fr.sticking_limit(w, z))),
        "ch1_fig1_6_sim_waveform": float(np.max(np.abs(v_sim - v))),
        "ch1_fig1_6_sim_xi": abs(wrap_angle(w * t_up) - resp.xi),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"ω = {w}, ζ = {z}, F/KA = {f} (printed)")


def _points(entries: dict[str, dict[str, Any]], prefix: str) -> dict[str, dict[str, Any]]:
    """The ``at:`` points of the entries whose id starts with ``prefix``."""
    return {eid: e["at"] for eid, e in entries.items() if eid.startswith(prefix)}


def _stuck_at(entry: dict[str, Any]) -> list[float]:
    """Stuck-time fractions of (1.4) at ``factor`` x the sticking limit, one per
    ``points: [[omega, zeta], ...]`` of the entry's ``at:``."""
    at = entry["at"]
    return [coulomb_stuck_fraction(w, z, at["factor"] * float(fr.sticking_limit(w, z)))
            for w, z in at["points"]]


def compute_fig1_7(p: dict[str, Any]) -> tuple[pd.DataFrame, float]:
    """Sticking limits (1.18) of every ζ, and (1.18) as printed at ``z_pr``.

    Parameters
    ----------
    p : dict
        The config block ``fig1_7``: ``omega`` (a geometric grid of ω = ω_a/ω0) and ``zeta``
        (list of damping ratios).

    Returns
    -------
    tuple
        The table (columns ``zeta, omega, F_over_KA_limit, form``) and ``z_pr``, the ζ of
        the printed curve (0.6 when listed, else the first ζ; none added for ζ >= 1).
    """
    w = grids.geometric(p["omega"])
    rows = [pd.DataFrame({"zeta": z, "omega": w, "F_over_KA_limit": fr.sticking_limit(w, z),
                          "form": "corrected (1.18)"}) for z in p["zeta"]]
    z_pr = 0.6 if 0.6 in p["zeta"] else p["zeta"][0]
    if z_pr < 1:
        rows.append(pd.DataFrame({"zeta": z_pr, "omega": w,
                                  "F_over_KA_limit": fr.sticking_limit_printed_c7(w, z_pr),
                                  "form": "printed (1.18)"}))
    return pd.concat(rows, ignore_index=True), z_pr


def plot_fig1_7(table: pd.DataFrame, z_pr: float):
    """The sticking limits over ω (log axis), the printed curve dotted.

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_fig1_7`.
    z_pr : float
        ζ of the printed curve.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    for (z, form), g in table.groupby(["zeta", "form"], sort=False):
        if form.startswith("corrected"):
            ax.semilogx(g.omega, g.F_over_KA_limit, label=f"ζ = {z:g}")
        else:
            ax.semilogx(g.omega, g.F_over_KA_limit, ":", color="0.3",
                        label=f"ζ = {z_pr:g}, (1.18) as printed")
    w = table.omega.to_numpy()
    ax.axhline(2 / np.sqrt(4 + np.pi**2), color="0.5", lw=0.8, ls="--")
    ax.text(w[0], 2 / np.sqrt(4 + np.pi**2) + 0.01, r"$2/\sqrt{4+\pi^2}$ ($\omega \to \infty$)",
            fontsize=7)
    ax.set_xlabel(r"$\omega = \omega_a/\omega_0$")
    ax.set_ylabel("(F/KA) at the sticking limit")
    ax.text(0.15, 0.45, "sticking above the curves", fontsize=8)
    ax.legend(fontsize=8, loc="lower right")
    return fig


@target("hirai_fig1_7", entries=True)
def fig1_7(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 1.7: limit for the occurrence of output sticking.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_7``.
    """
    p = settings["ch1_2"]["fig1_7"]
    table, z_pr = compute_fig1_7(p)
    fig = plot_fig1_7(table, z_pr)
    w = grids.geometric(p["omega"])
    zs = np.array(p["zeta"])
    w_hi = entries["ch1_fig1_7_claim_high_freq_zeta_independent"]["at"]["omega"]
    w_lo = entries["ch1_fig1_7_claim_low_freq_smaller_zeta_wider"]["at"]["omega"]
    at = {x: np.array([float(fr.sticking_limit(x, z)) for z in zs]) for x in (w_lo, w_hi)}
    spread = float(np.ptp(at[w_hi]) / np.mean(at[w_hi]))
    # validity of the non-sticking solution on the limit, which the paper does not check:
    # velocity > 0 on (0, T)
    valid = all(fr.limit_solution_valid(w[:: max(1, w.size // 200)], float(z)) for z in zs)
    # L314-L320: sticking above the curves, none below (simulated within +-3 % of them)
    below = _stuck_at(entries["ch1_fig1_7_sim_below_no_stick"])
    above = _stuck_at(entries["ch1_fig1_7_sim_above_sticks"])
    obtained = {
        **{eid: float(fr.sticking_limit(at["omega"], at["zeta"]))
           for eid, at in _points(entries, "ch1_fig1_7_lim_").items()},
        "ch1_fig1_7_high_freq_asymptote": float(fr.sticking_limit(1e4, 0.6)),
        "ch1_fig1_7_low_freq_asymptote": float(fr.sticking_limit(0.01, 0.6) / (0.01**2 / 2)),
        "ch1_fig1_7_claim_high_freq_zeta_independent": spread,
        "ch1_fig1_7_claim_low_freq_smaller_zeta_wider": bool(np.all(np.diff(at[w_lo]) < 0)),
        "ch1_fig1_7_printed_c7_w2": float(fr.sticking_limit_printed_c7(2.0, 0.6)),
        "ch1_fig1_7_valid_nonsticking": valid,
        "ch1_fig1_7_sim_below_no_stick": max(below),
        "ch1_fig1_7_sim_above_sticks": min(above),
    }
    notes = {"ch1_fig1_7_claim_high_freq_zeta_independent":
             f"(max-min)/mean over ζ ∈ {list(zs)} at ω = {w_hi:g}; at ω = {w_lo:g} it is "
             f"{np.ptp(at[w_lo]) / np.mean(at[w_lo]):.3f}",
             "ch1_fig1_7_sim_below_no_stick": f"stuck fractions {[round(x, 5) for x in below]}",
             "ch1_fig1_7_sim_above_sticks": f"stuck fractions {[round(x, 5) for x in above]}"}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"ζ = {', '.join(f'{z:g}' for z in zs)} (assumed); "
                                   f"dotted: (1.18) as printed (ζ missing in one term) at "
                                   f"ζ = {z_pr:g}")


def _family_1_8_9(p: dict[str, Any]) -> tuple[np.ndarray, dict[float, np.ndarray],
                                             dict[float, np.ndarray]]:
    w = grids.geometric(p["omega"])
    z = p["zeta"]
    gain = {f: fr.max_velocity(w, z, f) for f in p["f"]}
    xi = {f: np.degrees(fr.phase(w, z, f)) for f in p["f"]}
    return w, gain, xi


@target("hirai_fig1_8", entries=True)
def fig1_8(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 1.8: amplitude characteristic of the servomechanism with Coulomb friction (ratio
    of the maximum output-velocity amplitude to the input amplitude).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``fig1_8_9``.
    entries : dict
        The target's reference entries by id; the checks are evaluated at their ``at:``
        points.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    settings = settings["ch1_2"]
    p = settings["fig1_8_9"]
    z = p["zeta"]
    w, gain, _ = _family_1_8_9(p)
    flim = fr.sticking_limit(w, z)
    boundary = np.array([float(fr.max_velocity(x, z, float(fl)))
                         for x, fl in zip(w, flim, strict=True)])
    fig, ax = new_figure()
    for f, g in gain.items():
        ax.semilogx(w, g, label=f"F/KA = {f:g}")
    ax.semilogx(w, boundary, "k--", lw=1, label="sticking limit")
    # below the boundary the friction ratio exceeds the limit: the output sticks
    ax.fill_between(w, 0, boundary, hatch="///", facecolor="none", edgecolor="0.6", lw=0)
    ax.set_ylim(0, None)
    ax.set_xlabel(r"$\omega = \omega_a/\omega_0$")
    ax.set_ylabel(r"$|\dot{\theta}_{\max}/A|$")
    ax.legend(fontsize=8)
    rows = [pd.DataFrame({"F_over_KA": f, "omega": w, "theta_dot_max_over_A": g})
            for f, g in gain.items()]
    rows.append(pd.DataFrame({"F_over_KA": flim, "omega": w, "theta_dot_max_over_A": boundary,
                              "curve": "sticking-limit boundary"}))
    table = pd.concat(rows, ignore_index=True)
    # claim L343: gain maximal near the natural frequency; drops as F/KA grows
    peaks = {f: float(w[np.nanargmax(g)]) for f, g in gain.items()}
    f_narrow = entries["ch1_fig1_8_peak_near_natural_narrowed"]["at"]["F_over_KA_max"]
    stacked = np.vstack([gain[f] for f in sorted(gain)])
    both = ~np.isnan(stacked[1:]) & ~np.isnan(stacked[:-1])
    drops = bool(np.all(np.diff(stacked, axis=0)[both] < 0))
    traj, t_up = coulomb_steady_state(1.0, z, 0.2)
    tt = np.linspace(0, np.pi, 2001)
    vmax_sim = float(np.max(traj.evaluate(t_up + tt)[1]))
    obtained = {
        **{eid: float(fr.max_velocity(entries[eid]["at"]["omega"], entries[eid]["at"]["zeta"],
                                      entries[eid]["at"]["F_over_KA"]))
           for eid in ("ch1_fig1_8_linear_peak", "ch1_fig1_8_f01_w1", "ch1_fig1_8_f02_w08",
                       "ch1_fig1_8_f04_w2")},
        "ch1_fig1_8_onset_f03": fr.sticking_onset(0.3, z),
        "ch1_fig1_8_boundary_w1": float(fr.max_velocity(1.0, z, float(fr.sticking_limit(1, z)))),
        "ch1_fig1_8_claim_peak_near_natural":
            float(np.max(np.abs(np.log(list(peaks.values()))))),
        "ch1_fig1_8_peak_near_natural_narrowed":
            float(max(abs(np.log(x)) for f, x in peaks.items() if f <= f_narrow)),
        "ch1_fig1_8_claim_gain_drops_with_friction": drops,
        "ch1_fig1_8_sim_vmax": abs(vmax_sim - float(fr.max_velocity(1.0, z, 0.2))),
    }
    notes = {"ch1_fig1_8_claim_peak_near_natural":
             "max |ln ω_peak| over the family; peaks at ω = "
             + ", ".join(f"{x:.3f} (F/KA = {f:g})" for f, x in peaks.items())}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"ζ = {z:g}, F/KA = {', '.join(f'{f:g}' for f in p['f'])} "
                                   "(assumed); hatched: output sticks")


def _stuck_near_circle(entry: dict[str, Any], zeta: float) -> list[float]:
    """Stuck fractions at ``factor`` x the sticking-onset frequency (the circle of
    Fig 1.9) of each ``F_over_KA`` of the entry's ``at:``."""
    at = entry["at"]
    return [coulomb_stuck_fraction(at["factor"] * fr.sticking_onset(f, zeta), zeta, f)
            for f in at["F_over_KA"]]


def compute_fig1_9(p: dict[str, Any]) -> tuple[pd.DataFrame, dict[float, tuple[float, float]]]:
    """Phase ξ (1.20) of the family, the sticking-limit locus, (1.20) as printed and the
    sticking-onset circles.

    Parameters
    ----------
    p : dict
        The config block ``fig1_8_9`` (``zeta``, the ω grid and the F/KA family).

    Returns
    -------
    tuple
        The table (columns ``F_over_KA, omega, xi_deg, curve``; ``curve`` empty for the
        family) and the circles ``{F/KA: (ω, ξ [deg])}``.
    """
    z = p["zeta"]
    w, _, xi = _family_1_8_9(p)
    circles = {}
    for f in xi:
        if f > 0:
            wc = fr.sticking_onset(f, z)
            circles[f] = (wc, float(np.degrees(fr.phase(wc * (1 + 1e-12), z, f))))
    f_pr = 0.2 if 0.2 in xi else max(xi)
    xi_pr = np.degrees(fr.phase_printed_c8(w, z, f_pr)) if z < 1 else np.full_like(w, np.nan)
    rows = [pd.DataFrame({"F_over_KA": f, "omega": w, "xi_deg": x}) for f, x in xi.items()]
    rows.append(pd.DataFrame({"F_over_KA": fr.sticking_limit(w, z), "omega": w,
                              "xi_deg": np.degrees(fr.sticking_limit_phase(w, z)),
                              "curve": "sticking-limit locus"}))
    rows.append(pd.DataFrame({"F_over_KA": f_pr, "omega": w, "xi_deg": xi_pr,
                              "curve": "(1.20) as printed"}))
    rows.append(pd.DataFrame({"F_over_KA": list(circles), "omega": [c[0] for c in circles.values()],
                              "xi_deg": [c[1] for c in circles.values()],
                              "curve": "sticking onset (circle)"}))
    return pd.concat(rows, ignore_index=True), circles


def plot_fig1_9(table: pd.DataFrame, circles: dict[float, tuple[float, float]]):
    """ξ over ω (log axis) per F/KA with its circle, the sticking limit and the printed
    (1.20).

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_fig1_9`.
    circles : dict
        ``{F/KA: (ω, ξ [deg])}`` of :func:`compute_fig1_9`.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    for f, g in table[table.curve.isna()].groupby("F_over_KA", sort=False):
        (line,) = ax.semilogx(g.omega, g.xi_deg, label=f"F/KA = {f:g}")
        if f in circles:
            ax.plot(*circles[f], "o", mfc="none", color=line.get_color(), ms=7)
    lim = table[table.curve == "sticking-limit locus"]
    ax.semilogx(lim.omega, lim.xi_deg, "k--", lw=1, label="sticking limit")
    pr = table[table.curve == "(1.20) as printed"]
    ax.semilogx(pr.omega, pr.xi_deg, ":", color="0.3",
                label=f"F/KA = {pr.F_over_KA.iloc[0]:g}, (1.20) as printed")
    ax.set_xlabel(r"$\omega = \omega_a/\omega_0$")
    ax.set_ylabel("ξ [deg]")
    ax.set_title("ξ: input phase at the upward zero crossing of the output velocity",
                 fontsize=8)
    ax.legend(fontsize=8)
    return fig


@target("hirai_fig1_9", entries=True)
def fig1_9(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 1.9: phase characteristic of the servomechanism with Coulomb friction.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_8_9``.
    """
    p = settings["ch1_2"]["fig1_8_9"]
    z = p["zeta"]
    table, circles = compute_fig1_9(p)
    fig = plot_fig1_9(table, circles)
    beta = np.sqrt(1 - z**2) if z < 1 else np.nan
    at_beta = [float(np.degrees(fr.phase(beta, z, f))) for f in p["f"]
               if f <= float(fr.sticking_limit(beta, z))]
    hi = [[float(np.degrees(fr.phase(x, z, f))) for f in sorted(p["f"])]
          for x in entries["ch1_fig1_9_claim_friction_leads_high_freq"]["at"]["omega"]]
    below = _stuck_near_circle(entries["ch1_fig1_9_claim_sticks_below_circle"], z)
    above = _stuck_near_circle(entries["ch1_fig1_9_no_stick_above_circle"], z)
    traj, t_up = coulomb_steady_state(3.0, z, 0.3)
    obtained = {
        "ch1_fig1_9_f02_w2": float(np.degrees(fr.phase(2.0, z, 0.2))),
        "ch1_fig1_9_f04_w5": float(np.degrees(fr.phase(5.0, z, 0.4))),
        "ch1_fig1_9_circle_f02_omega": circles[0.2][0] if 0.2 in circles else None,
        "ch1_fig1_9_circle_f02_xi": circles[0.2][1] if 0.2 in circles else None,
        "ch1_fig1_9_dashed_w20": float(np.degrees(fr.sticking_limit_phase(20.0, z))),
        "ch1_fig1_9_dashed_asymptote": float(np.degrees(fr.sticking_limit_phase(1e5, z))),
        "ch1_fig1_9_curves_cross_at_beta": float(np.ptp(at_beta)),
        "ch1_fig1_9_claim_friction_leads_high_freq": bool(np.all(np.diff(hi, axis=1) < 0)),
        "ch1_fig1_9_claim_sticks_below_circle": min(below),
        "ch1_fig1_9_no_stick_above_circle": max(above),
        "ch1_fig1_9_sim_xi": abs(wrap_angle(3.0 * t_up) - float(fr.phase(3.0, z, 0.3))),
        "ch1_fig1_9_printed_c8_w2": float(np.degrees(fr.phase_printed_c8(2.0, z, 0.2))),
    }
    obtained = {k: v for k, v in obtained.items() if v is not None}
    notes = {"ch1_fig1_9_claim_sticks_below_circle":
             f"stuck fractions {[round(x, 5) for x in below]}",
             "ch1_fig1_9_no_stick_above_circle": f"stuck fractions {[round(x, 5) for x in above]}"}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"ζ = {z:g}, F/KA = {', '.join(f'{f:g}' for f in p['f'])} "
                                   "(assumed); ξ plotted as defined; circles: sticking "
                                   "onset; dashed: sticking-limit locus; dotted: (1.20) as "
                                   "printed (factor B₁ instead of 1/B₁)")


def _theory_overlay(settings: dict[str, Any], quantity: str) -> TargetResult:
    p = settings["fig1_10_11"]
    w = grids.geometric(p["omega"])
    wa = w * p["omega0"]
    fig, ax = new_figure()
    rows = []
    for f in p["f"]:
        y = fr.max_velocity(w, p["zeta"], f) if quantity == "gain" \
            else np.degrees(fr.phase(w, p["zeta"], f))
        ax.semilogx(wa, y, label=f"theory, F/KA = {f:g}")
        rows.append(pd.DataFrame({"F_over_KA": f, "omega_a_rad_s": wa, "omega": w,
                                  quantity: y}))
    ax.set_xlabel(r"$\omega_a$ [rad/s]  ($\omega = \omega_a/18.8$)")
    ax.set_ylabel(r"$|\dot{\theta}_{\max}/A|$" if quantity == "gain" else r"$\xi$ [deg]")
    ax.set_title("THEORY OVERLAY ONLY — the measured points are not available", fontsize=9,
                 color="C3")
    ax.legend(fontsize=8)
    table = pd.concat(rows, ignore_index=True)
    lin = fr.max_velocity(w, p["zeta"], 0.0)
    obtained = {f"ch1_fig1_{'10' if quantity == 'gain' else '11'}_overlay_omega0":
                float(wa[np.argmax(lin)]) if quantity == "gain"
                else float(np.interp(0.0, np.degrees(fr.phase(w, p["zeta"], 0.0)), wa))}
    return TargetResult(table, fig, obtained,
                        parameters=f"ω₀ = {p['omega0']} rad/s (printed); ζ = {p['zeta']}, "
                                   f"F/KA = {', '.join(f'{f:g}' for f in p['f'])} (assumed: "
                                   "the rig's ζ and K′ are not given)")


@target("hirai_fig1_10")
def fig1_10(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 1.10: amplitude characteristic (experimental, ω0 = 18.8).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_10_11``.
    """
    settings = settings["ch1_2"]
    return _theory_overlay(settings, "gain")


@target("hirai_fig1_11")
def fig1_11(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 1.11: phase characteristic (experimental, ω0 = 18.8).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_10_11``.
    """
    settings = settings["ch1_2"]
    return _theory_overlay(settings, "xi_deg")


def _stuck_third_order(entry: dict[str, Any]) -> list[float]:
    """Stuck fractions of the third-order loop at ``factor`` x its sticking limit, one per
    ``points: [[zeta1, zeta2, omega], ...]`` of the entry's ``at:``."""
    at = entry["at"]
    return [third_order_stuck_fraction(
        z1, z2, at["factor"] * float(fr.third_order_sticking_limit(w, z1, z2)), w)
        for z1, z2, w in at["points"]]


@target("hirai_fig1_14", entries=True)
def fig1_14(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 1.14: limit for the occurrence of output sticking (third-order system).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``fig1_14``.
    """
    settings = settings["ch1_2"]
    p = settings["fig1_14"]
    w = grids.geometric(p["omega"])
    fig, ax = new_figure()
    rows = []
    for z1, z2 in p["cases"]:
        lim = fr.third_order_sticking_limit(w, z1, z2)
        pr = fr.third_order_sticking_limit(w, z1, z2, h1_rule="printed")
        (line,) = ax.semilogx(w, lim, label=rf"$\zeta_1 = {z1:g}$, $\zeta_2 = {z2:g}$")
        ax.semilogx(w, pr, ":", color=line.get_color(), lw=1,
                    label=r"  same with printed $h' = h/\sqrt{c}$ (instead of $h/c$)")
        rows.append(pd.DataFrame({"zeta1": z1, "zeta2": z2, "omega": w,
                                  "F_over_K2A_limit": lim, "F_over_K2A_limit_printed_h1": pr}))
    ax.set_xlabel(r"$\omega = \omega_a/\omega_0$")
    ax.set_ylabel(r"$F/(K_2 A)$ at the sticking limit")
    ax.legend(fontsize=8)
    fac = fr.third_order_factors(0.4, 0.5)
    # L470: sticking above the curves, none below (simulated within +-3 % of them)
    below = _stuck_third_order(entries["ch1_fig1_14_sim_below_no_stick"])
    above = _stuck_third_order(entries["ch1_fig1_14_sim_above_sticks"])
    obtained = {
        "ch1_fig1_14_a_case1": fac.a,
        "ch1_fig1_14_h1_equals_d_over_a": abs(fac.h1 - fac.d / fac.a),
        **{eid: float(fr.third_order_sticking_limit(at["omega"], at["zeta1"], at["zeta2"]))
           for eid, at in _points(entries, "ch1_fig1_14_case").items()},
        "ch1_fig1_14_low_freq_asymptote":
            float(fr.third_order_sticking_limit(0.02, 0.4, 0.5) / (0.02**2 / 2)),
        "ch1_fig1_14_large_zeta2_recovers_2nd_order":
            float(fr.third_order_sticking_limit(1.0, 0.4, 200.0)),
        "ch1_fig1_14_printed_h1_w1": float(fr.third_order_sticking_limit(1.0, 0.4, 0.5,
                                                                        "printed")),
        "ch1_fig1_14_sim_below_no_stick": max(below),
        "ch1_fig1_14_sim_above_sticks": min(above),
    }
    notes = {"ch1_fig1_14_sim_below_no_stick": f"stuck fractions {[round(x, 5) for x in below]}",
             "ch1_fig1_14_sim_above_sticks": f"stuck fractions {[round(x, 5) for x in above]}"}
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained, notes,
                        parameters="(ζ₁, ζ₂) = " + ", ".join(f"({a:g}, {b:g})"
                                                            for a, b in p["cases"])
                        + " (printed); dotted: printed h′ = h/√c")


# ---------------------------------------------------------------------------- chapter 2
def _servo(settings: dict[str, Any], h: float, alpha: float) -> RelayServo:
    r = settings["relay"]
    return RelayServo(KM=r["KM"], T1=r["T1"], h=h, alpha=alpha)


def _relay_params(settings: dict[str, Any]) -> str:
    r = settings["relay"]
    return f"KM = {r['KM']:g}, T₁ = {r['T1']:g}"


@target("hirai_fig2_5", entries=True)
def fig2_5(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.5: angular frequency and phase difference of the self-oscillation.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``relay``, ``fig2_5``. An entry whose id or ``at:`` point it
    cannot evaluate raises InputError.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_5"]
    alphas = grids.linear(p["alpha"])
    sols = [_servo(settings, p["h"], a).self_oscillation() for a in alphas]
    w0 = np.array([s.omega0 for s in sols])
    phi2 = np.degrees([s.phi2 for s in sols])
    fig, ax = new_figure()
    ax.plot(alphas, w0, "k-", label=r"$\omega_0$ (left axis)")
    ax.set_xlabel("F/M")
    ax.set_ylabel(r"$\omega_0$ [rad/s]")
    ax2 = ax.twinx()
    ax2.plot(alphas, phi2, "C3--", label=r"$\varphi_2$ (right axis)")
    ax2.set_ylabel(r"$\varphi_2$ [deg]")
    ax2.grid(False)
    # simulated points: period of the relay switching, delay to the velocity reversal
    sim_a = alphas[:: max(1, alphas.size // 8)]
    sim = [_simulate_self(settings, p["h"], a) for a in sim_a]
    ax.plot(sim_a, [s[0] for s in sim], "o", mfc="none", color="k", label="simulation")
    ax2.plot(sim_a, np.degrees([s[1] for s in sim]), "s", mfc="none", color="C3")
    fig.legend(fontsize=8, loc="upper right", bbox_to_anchor=(0.88, 0.88))
    table = pd.DataFrame({"F_over_M": alphas, "omega0_rad_s": w0, "phi2_deg": phi2})
    dw, dp = np.diff(w0), np.diff(phi2)
    obtained: dict[str, Any] = {
        "ch2_fig2_5_claim_omega0_decreasing_accelerating":
            bool(np.all(dw < 0) and np.all(np.diff(dw) < 0)),
        "ch2_fig2_5_claim_phi2_decreasing_fastest_at_small":
            bool(np.all(dp < 0) and np.all(np.diff(np.abs(dp)) < 0)),
    }
    simulated: dict[float, tuple[float, float]] = {}
    for eid, e in entries.items():
        if "at" in e:
            obtained[eid] = _fig2_5_value(eid, e["at"], settings, p["h"], simulated)
    return TargetResult(table, fig, obtained,
                        parameters=f"{_relay_params(settings)}, h = {p['h']:g} (printed); "
                                   "markers: event-driven simulation")


def _fig2_5_value(eid: str, at: dict[str, Any], settings: dict[str, Any], h: float,
                  simulated: dict[float, tuple[float, float]]) -> float:
    """The value of the Fig 2.5 entry ``eid`` at ``at.F_over_M``; ``simulated`` caches the
    simulated ``(omega0, phi2)`` per F/M."""
    alpha = at["F_over_M"]
    so = _servo(settings, h, alpha).self_oscillation()
    if eid.startswith("ch2_fig2_5_omega0_"):
        return so.omega0
    if eid.startswith("ch2_fig2_5_phi2_deg_"):
        return float(np.degrees(so.phi2))
    if eid.startswith("ch2_fig2_5_generic_relay_solver_"):
        if alpha != 0:
            raise InputError(f"reference entry {eid}: at.F_over_M = {alpha!r}; the generic "
                             "relay solver has no Coulomb friction, allowed: 0")
        r = settings["relay"]
        lc = relay_limit_cycle(([r["KM"]], [r["T1"], 1.0, 0.0]), M=1.0, h=h)
        return abs(lc.frequency - so.omega0)
    if eid.startswith("ch2_fig2_5_sim_"):
        if alpha not in simulated:
            simulated[alpha] = _simulate_self(settings, h, alpha)
        w_sim, phi_sim = simulated[alpha]
        if eid.startswith("ch2_fig2_5_sim_omega0_"):
            return abs(w_sim - so.omega0)
        if eid.startswith("ch2_fig2_5_sim_phi2_"):
            return abs(phi_sim - so.phi2)
    raise InputError(f"reference entry {eid}: no evaluation for this id with an at: point "
                     "(allowed prefixes: ch2_fig2_5_omega0_, ch2_fig2_5_phi2_deg_, "
                     "ch2_fig2_5_generic_relay_solver_, ch2_fig2_5_sim_omega0_, "
                     "ch2_fig2_5_sim_phi2_)")


def _simulate_self(settings: dict[str, Any], h: float, alpha: float) -> tuple[float, float]:
    """Self-oscillation (omega0, phi2) read off an event-driven simulation."""
    return simulated_self_oscillation(_servo(settings, h, alpha))


@target("hirai_fig2_6")
def fig2_6(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 2.6: output waveform of the self-oscillation (KM = 50, h = 10, T1 = 0.1, F/M =
    0.2).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``relay``, ``fig2_6``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_6"]
    servo = _servo(settings, p["h"], p["alpha"])
    so = servo.self_oscillation()
    t = np.linspace(0, 2 * so.T, 801)
    th, v = so.theta(t), so.velocity(t)
    traj = relay_servo_loop(servo).simulate([float(so.theta(0.0)), float(so.velocity(0.0))],
                                            20 * so.T, relay0=1, max_step=so.T / 25, **SIM_TOL)
    sw = traj.event_times("relay+")
    th_sim = traj.evaluate(sw[-2] + t)[0]
    fig, ax = new_figure()
    ax.plot(t, th, "k-", label="θ(t), closed form (2.7), (2.8)")
    ax.plot(t[::25], th_sim[::25], "o", mfc="none", color="C3", label="simulation")
    ax.axhline(p["h"] / 2, color="0.6", lw=0.8, ls=":")
    ax.axhline(-p["h"] / 2, color="0.6", lw=0.8, ls=":")
    ax.axvline(so.t2, color="C0", lw=0.8, ls="--")
    ax.text(so.t2, ax.get_ylim()[0], r" $t_2$", color="C0", fontsize=8, va="bottom")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("θ [rad]")
    ax.legend(fontsize=8)
    table = pd.DataFrame({"t_s": t, "theta": th, "theta_dot": v, "theta_sim": th_sim})
    eps = 1e-7   # one-sided differences: error ~ eps * (third derivative) / 2 ~ 3e-4
    acc_before = (float(so.velocity(so.t2)) - float(so.velocity(so.t2 - eps))) / eps
    acc_after = (float(so.velocity(so.t2 + eps)) - float(so.velocity(so.t2))) / eps
    obtained = {
        "ch2_fig2_6_omega0": so.omega0,
        "ch2_fig2_6_half_period": so.T,
        "ch2_fig2_6_t2": so.t2,
        "ch2_fig2_6_theta0": float(so.theta(0.0)),
        "ch2_fig2_6_theta_min": float(so.theta(so.t2)),
        "ch2_fig2_6_velocity_end": float(so.velocity(so.T * (1 - 1e-12))),
        "ch2_fig2_6_accel_before_t2": acc_before,
        "ch2_fig2_6_accel_after_t2": acc_after,
        "ch2_fig2_6_sim_waveform": float(np.max(np.abs(th_sim - th))),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"{_relay_params(settings)}, h = {p['h']:g}, "
                                   f"F/M = {p['alpha']:g} (printed)")


def _region(settings: dict[str, Any], key: str, log_y: bool
            ) -> tuple[np.ndarray, dict[float, np.ndarray], Any, Any]:
    p = settings[key]
    w = grids.geometric(p["omega"])
    amin = {a: _servo(settings, p["h"], a).A_min(w) for a in p["alpha"]}
    fig, ax = new_figure()
    for a, y in amin.items():
        ax.semilogx(w, np.where(y > 0, y, np.nan), label=f"F/M = {a:g}")
    if log_y:
        ax.set_yscale("log")
    else:  # linear: the notch at the self-oscillation frequency shows as a V
        ax.set_ylim(0, 4 * p["h"] if p["h"] > 0 else None)
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel(r"$A_{\min}$ [rad]")
    ax.text(0.6, 0.9, "fundamental harmonic above the curves", transform=ax.transAxes,
            fontsize=8, ha="center")
    ax.legend(fontsize=8, loc="lower left")
    return w, amin, fig, ax


@target("hirai_fig2_8", entries=True)
def fig2_8(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.8: region where the fundamental-harmonic oscillation occurs (1).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``relay``, ``fig2_8``.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_8"]
    w, amin, fig, ax = _region(settings, "fig2_8", log_y=False)
    table = pd.concat([pd.DataFrame({"F_over_M": a, "omega_rad_s": w, "A_min": y})
                       for a, y in amin.items()], ignore_index=True)
    notch_val = max(float(_servo(settings, p["h"], a).A_min(
        _servo(settings, p["h"], a).self_oscillation().omega0)) for a in amin)
    # L690-L697: the A = 0 frequency of (2.20) (the root of KM Φ(π/ω) = h/2) against the
    # self-oscillation frequency read off an event-driven simulation of the autonomous loop
    notch_err = max(abs(_servo(settings, p["h"], a).self_oscillation().omega0
                        - _simulate_self(settings, p["h"], a)[0])
                    for a in entries["ch2_fig2_8_claim_notch_at_omega0"]["at"]["F_over_M"])
    s02 = _servo(settings, p["h"], 0.2)
    # L731: with hysteresis an amplitude A < h/2 gives a fundamental only in a finite band
    A_band = 0.8 * p["h"] / 2
    inside = s02.A_min(w) <= A_band
    edges = np.flatnonzero(np.diff(inside.astype(int)))
    finite_band = bool(inside.any() and not inside[0] and not inside[-1] and edges.size == 2)
    obtained = {
        "ch2_fig2_8_claim_finite_band_with_hysteresis": finite_band,
        **_A_min_at(settings, p["h"], entries, "ch2_fig2_8_a0"),
        "ch2_fig2_8_claim_notch_at_omega0": notch_err,
        "ch2_fig2_8_notch_zero": notch_val,
        "ch2_fig2_8_high_freq_h_over_2": float(s02.A_min(1e4)),
        "ch2_fig2_8_sim_fundamental": _forced_sim_at(settings, p["h"],
                                                     entries["ch2_fig2_8_sim_fundamental"]),
        "ch2_fig2_8_claim_no_fundamental_below":
            _below_boundary_sim(settings, p["h"], entries["ch2_fig2_8_claim_no_fundamental_below"]),
        "ch2_fig2_8_claim_conditions_2_3_automatic":
            _conditions_2_3(settings, entries["ch2_fig2_8_claim_conditions_2_3_automatic"]),
        "ch2_fig2_8_conditions_2_3_away_from_boundary":
            _conditions_2_3(settings, entries["ch2_fig2_8_conditions_2_3_away_from_boundary"]),
    }
    notes = {"ch2_fig2_8_claim_notch_at_omega0":
             "max over F/M of |ω(A_min = 0) − ω₀ simulated| [rad/s]",
             "ch2_fig2_8_claim_finite_band_with_hysteresis":
             f"F/M = 0.2, A = {A_band:g}: fundamental for ω in "
             f"[{w[edges[0] + 1]:.3f}, {w[edges[-1]]:.3f}] rad/s" if edges.size else ""}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"h = {p['h']:g} (printed); {_relay_params(settings)}, "
                                   f"F/M = {', '.join(f'{a:g}' for a in p['alpha'])} (assumed)")


def _A_min_at(settings: dict[str, Any], h: float, entries: dict[str, dict[str, Any]],
              prefix: str) -> dict[str, float]:
    """(2.20) ``A_min`` at the ``{F_over_M, omega}`` of each entry whose id starts with
    ``prefix``."""
    return {eid: float(_servo(settings, h, at["F_over_M"]).A_min(at["omega"]))
            for eid, at in _points(entries, prefix).items()}


def _forced_sim_at(settings: dict[str, Any], h: float, entry: dict[str, Any]) -> float:
    """:func:`~servorepro.nonlinear.loops.relay_forced_deviation` at every
    ``A_over_Amin`` of the entry's ``at:``."""
    at = entry["at"]
    servo = _servo(settings, h, at["F_over_M"])
    return max(relay_forced_deviation(servo, k * float(servo.A_min(at["omega"])), at["omega"])
               for k in at["A_over_Amin"])


def _below_boundary_sim(settings: dict[str, Any], h: float, entry: dict[str, Any]) -> float:
    """:func:`~servorepro.nonlinear.loops.relay_period_deviation` at the input amplitude
    ``A_over_Amin`` x the (2.20) boundary."""
    at = entry["at"]
    servo = _servo(settings, h, at["F_over_M"])
    return relay_period_deviation(servo, at["A_over_Amin"] * float(servo.A_min(at["omega"])),
                             at["omega"])


def _conditions_2_3(settings: dict[str, Any], entry: dict[str, Any]) -> bool:
    """L688: wherever (2.20) admits φ1, the 2nd and 3rd conditions of (2.15) hold:
    x'(π/ω) < 0 and x(t) > −h/2 on (0, π/ω), on the grid of the entry's ``at:``."""
    at, ok = entry["at"], True
    for h in at["h"]:
        for a in at["F_over_M"]:
            servo = _servo(settings, h, a)
            for w in at["omega"]:
                for k in at["A_over_Amin"]:
                    A = k * float(servo.A_min(w))
                    if A <= 0:
                        continue
                    ok &= servo.forced(A, w).switching_conditions_hold()
    return ok


@target("hirai_fig2_9", entries=True)
def fig2_9(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.9: region where the fundamental-harmonic oscillation occurs (2).

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``relay``, ``fig2_9``.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_9"]
    w, amin, fig, ax = _region(settings, "fig2_9", log_y=True)
    r = settings["relay"]
    for a in p["alpha"]:
        asym = r["KM"] * ((1 - a) * (np.pi / (2 * w) - r["T1"])
                          + a * r["T1"] * np.log(2 / (1 + a)))
        ax.loglog(w[w < 3], asym[w < 3], ":", color="0.5", lw=1)
    table = pd.concat([pd.DataFrame({"F_over_M": a, "omega_rad_s": w, "A_min": y})
                       for a, y in amin.items()], ignore_index=True)
    mono = all(bool(np.all(np.diff(y) < 0)) for y in amin.values())
    s0 = _servo(settings, p["h"], 0.0)
    a, wl = 0.4, 0.3
    asym = r["KM"] * ((1 - a) * (np.pi / (2 * wl) - r["T1"]) + a * r["T1"] * np.log(2 / (1 + a)))
    obtained = {
        **_A_min_at(settings, p["h"], entries, "ch2_fig2_9_a0"),
        "ch2_fig2_9_no_notch_monotone": mono,
        "ch2_fig2_9_high_freq_to_zero": float(s0.A_min(1e4)),
        "ch2_fig2_9_low_freq_asymptote": float(_servo(settings, p["h"], a).A_min(wl)) / asym,
        "ch2_fig2_9_sim_fundamental": _forced_sim_at(settings, p["h"],
                                                     entries["ch2_fig2_9_sim_fundamental"]),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"h = {p['h']:g} (printed); {_relay_params(settings)}, "
                                   f"F/M = {', '.join(f'{a:g}' for a in p['alpha'])} (assumed);"
                                   " dotted: low-ω asymptote")


@target("hirai_fig2_10")
def fig2_10(settings: dict[str, Any]) -> TargetResult:
    """Build Fig 2.10: output-velocity waveform for a forced input (KM = 50, T1 = 0.1, F/M = 0.1, A
    = 10, ω = 20).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``relay``, ``fig2_10``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_10"]
    servo = _servo(settings, p["h"], p["alpha"])
    fo = servo.forced(p["A"], p["omega"])
    t = np.linspace(0, 2 * fo.T, 801)
    v = fo.velocity(t)
    loop = relay_servo_loop(servo, p["A"], p["omega"], fo.phi1)
    traj = loop.simulate([0.0, 0.0], 40 * fo.T, relay0=1, max_step=fo.T / 25, **SIM_TOL)
    sw = traj.event_times("relay+")
    t0 = sw[-2]
    v_sim = traj.evaluate(t0 + t)[1]
    fig, ax = new_figure()
    ax.plot(t, v, "k-", label="θ′(t), closed form (2.21)")
    ax.plot(t[::25], v_sim[::25], "o", mfc="none", color="C3", label="simulation (from rest)")
    ax2 = ax.twinx()
    ax2.plot(t, fo.input(t), "C0--", lw=1, label=f"input r(t) (h = {p['h']:g}, assumed)")
    ax2.set_ylabel("r [rad]")
    ax2.grid(False)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("θ′ [rad/s]")
    fig.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0.1, 0.9))
    table = pd.DataFrame({"t_s": t, "theta_dot": v, "theta_dot_sim": v_sim,
                          "r": fo.input(t)})
    obtained = {
        "ch2_fig2_10_t2": fo.t2,
        "ch2_fig2_10_phi2_deg": float(np.degrees(fo.phi2)),
        "ch2_fig2_10_velocity_end": float(fo.velocity(fo.T * (1 - 1e-12))),
        "ch2_fig2_10_phi1_deg": float(np.degrees(fo.phi1)),
        "ch2_fig2_10_sim_waveform": float(np.max(np.abs(v_sim - v))),
        "ch2_fig2_10_sim_phase": abs(wrap_angle(p["omega"] * t0)),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"{_relay_params(settings)}, F/M = {p['alpha']:g}, "
                                   f"A = {p['A']:g}, ω = {p['omega']:g} (printed); "
                                   f"h = {p['h']:g} (assumed, sets only the input phase)")


@target("hirai_fig2_11", entries=True)
def fig2_11(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.11: phase characteristic without relay hysteresis.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``relay``, ``fig2_11``. An entry whose id or ``at:`` point it
    cannot evaluate raises InputError.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_11"]
    w = grids.geometric(p["omega"])
    A = p["A"]
    fig, ax = new_figure()
    rows, circ = [], {}
    for a in p["alpha"]:
        servo = _servo(settings, p["h"], a)
        phi = np.degrees(servo.forced_phase(A, w))
        (line,) = ax.semilogx(w, phi, label=f"F/M = {a:g}")
        wc = servo.region_entry(A, w)
        circ[a] = (wc, float(np.degrees(servo.forced_phase(A, wc * (1 + 1e-12)))))
        ax.plot(*circ[a], "o", mfc="none", ms=7, color=line.get_color())
        ax.axhline(-90 * (1 - a), color=line.get_color(), lw=0.6, ls=":")
        rows.append(pd.DataFrame({"F_over_M": a, "omega_rad_s": w, "phi_deg": phi}))
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel(r"$\varphi = -(\varphi_1+\varphi_2)$ [deg] (velocity phase lead)")
    ax.legend(fontsize=8)
    table = pd.concat(rows, ignore_index=True)
    hi = [float(np.degrees(_servo(settings, p["h"], a).forced_phase(A, 1e5)))
          for a in sorted(p["alpha"])]
    circle_on_boundary = max(abs(float(_servo(settings, p["h"], a).A_min(c[0])) - A)
                             for a, c in circ.items())
    # L729: the linear 2nd-order servo KM/(s(1+T1 s)) in unity feedback: the velocity's
    # phase lead over the input runs from +90° to −90°
    r = settings["relay"]
    wl = np.geomspace(1e-3, 1e4, 400)
    g = r["KM"] / (1j * wl * (1 + 1j * r["T1"] * wl))
    lin = np.degrees(np.unwrap(np.angle(1j * wl * g / (1 + g))))
    obtained = {
        **{eid: _fig2_11_value(eid, e["at"], _servo(settings, p["h"], e["at"]["F_over_M"]), A,
                               circ)
           for eid, e in entries.items() if "at" in e},
        "ch2_fig2_11_claim_asymptote_above_minus90_increasing":
            bool(all(x > -90 for x in hi[1:]) and np.all(np.diff(hi) > 0)),
        "ch2_fig2_11_circles_on_fig2_9_boundary": circle_on_boundary,
        "ch2_fig2_11_claim_linear_servo_90_to_minus90":
            bool(abs(lin[0] - 90) < 1 and abs(lin[-1] + 90) < 1 and np.all(np.diff(lin) < 0)),
    }
    notes = {"ch2_fig2_11_claim_linear_servo_90_to_minus90":
             f"phase {lin[0]:.2f}° at ω = 1e-3, {lin[-1]:.2f}° at ω = 1e4 rad/s"}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"h = {p['h']:g} (printed); A = {A:g}, "
                                   f"{_relay_params(settings)}, F/M = "
                                   f"{', '.join(f'{a:g}' for a in p['alpha'])} (assumed); "
                                   "dotted: −90°(1−F/M) asymptotes")


def _roots_text(z: np.ndarray) -> str:
    return " ".join(f"{c.real:.6f}{c.imag:+.6f}j" for c in z)


def _stability_row(servo: RelayServo, kind: str, A: float, w: float | None) -> dict[str, Any]:
    """Roots of (2.55) under every friction-gain rule, the Jury third condition on the
    exact cubic and the simulated Floquet roots of one periodic oscillation."""
    sol = servo.self_oscillation() if kind == "self" else servo.forced(A, w)
    T = sol.T
    kw = {} if kind == "self" else {"A": A, "omega": w, "phi1": sol.phi1}
    phi1 = 0.0 if kind == "self" else sol.phi1
    row = {"case": kind, "A": A, "omega": w if w else np.pi / T, "F_over_M": servo.alpha,
           "h": servo.h}
    for rule in FRICTION_GAIN_RULES:
        z = np.sort_complex(floquet_roots(servo, T, rule, **kw))
        row[f"max_abs_Z_{rule}"] = float(np.max(np.abs(z)))
        row[f"min_abs_Z_{rule}"] = float(np.min(np.abs(z)))
        row[f"roots_{rule}"] = _roots_text(z)
    a0, a1, a2, a3 = characteristic_cubic(servo, T, "exact", **kw)
    row["jury_printed_3rd_exact_cubic"] = a0 * (a2 - a0) + (a3 - a0) * a3
    row["jury_corrected_3rd_exact_cubic"] = a0 * (a0 - a2) + a3 * (a1 - a3)
    zf = np.sort_complex(np.linalg.eigvals(relay_floquet_jacobian(servo, sol, A, w or 1.0,
                                                                  phi1)))
    row["roots_simulated_floquet"] = _roots_text(zf)
    row["max_abs_Z_simulated"] = float(np.max(np.abs(zf)))
    return row


def compute_stability(settings: dict[str, Any]) -> pd.DataFrame:
    """One :func:`_stability_row` per self-oscillation and forced case of the config.

    Parameters
    ----------
    settings : dict
        The inner ``ch1_2`` mapping with ``relay`` and ``stability`` (``self_alpha``,
        ``self_h``, ``forced`` as ``[A, ω, F/M, h]``).

    Returns
    -------
    pandas.DataFrame
        One row per case: its parameters, the roots and ``max_abs_Z`` of (2.55) per
        friction-gain rule and of the simulated Floquet matrix.
    """
    p = settings["stability"]
    cases = [("self", 0.0, None, a, p["self_h"]) for a in p["self_alpha"]]
    cases += [("forced", A, w, a, h) for A, w, a, h in p["forced"]]
    return pd.DataFrame([_stability_row(_servo(settings, h, a), kind, A, w)
                         for kind, A, w, a, h in cases])


# legend words for the friction-gain rules of (2.53)
RULE_LABELS = {"exact": "exact switching-time linearisation",
               "harmonic_mean": "(2.53) corrected (harmonic mean)",
               "printed": "(2.53) as printed"}


def plot_stability(table: pd.DataFrame):
    """Bars of max |Z| per case and friction-gain rule, against the simulated Floquet
    roots and the stability bound 1.

    Parameters
    ----------
    table : pandas.DataFrame
        The table of :func:`compute_stability`.

    Returns
    -------
    Figure
        The figure.
    """
    fig, ax = new_figure()
    x = np.arange(len(table))
    for k, rule in enumerate(FRICTION_GAIN_RULES):
        ax.bar(x + 0.2 * (k - 1.5), table[f"max_abs_Z_{rule}"], 0.2, label=RULE_LABELS[rule])
    ax.bar(x + 0.3, table["max_abs_Z_simulated"], 0.2, label="simulated Floquet", color="k")
    ax.axhline(1.0, color="C3", lw=1)
    ax.set_xticks(x, [f"{r.case}\nF/M={r.F_over_M:g}\nh={r.h:g}" for r in table.itertuples()],
                  fontsize=6)
    ax.set_ylabel("max |Z| of (2.55) (physical roots)")
    ax.legend(fontsize=7)
    return fig


def _fig2_11_value(eid: str, at: dict[str, Any], servo: RelayServo, A: float,
                   circ: dict[float, tuple[float, float]]) -> float:
    """The value of the Fig 2.11 entry ``eid`` at ``at.F_over_M``: the phase lead [deg]
    at ``at.omega`` [rad/s], or the circle (region entry) ``(ω [rad/s], phase [deg])`` of
    a plotted F/M (``circ``)."""
    if eid.startswith("ch2_fig2_11_circle_"):
        a = at["F_over_M"]
        if a not in circ:
            raise InputError(f"reference entry {eid}: at.F_over_M = {a!r} is not a plotted "
                             f"curve; allowed: {sorted(circ)} (config ch1_2.fig2_11.alpha)")
        if eid.endswith("_omega"):
            return circ[a][0]
        if eid.endswith("_phi"):
            return circ[a][1]
    elif "omega" in at:
        return float(np.degrees(servo.forced_phase(A, at["omega"])))
    raise InputError(f"reference entry {eid}: no evaluation for this id with this at: "
                     "(allowed: ch2_fig2_11_circle_*_omega, ch2_fig2_11_circle_*_phi, or an "
                     "at.omega)")


@target("hirai_text_ch2_stability")
def text_ch2_stability(settings: dict[str, Any]) -> TargetResult:
    """Build the stability verdict of ch. 2 sec. 4: stability of the synchronous oscillations
    (verdict 「stable」 from Eq. (2.56)).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``relay``, ``stability``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    settings = settings["ch1_2"]
    p = settings["stability"]
    table = compute_stability(settings)
    fig = plot_stability(table)
    self_rows, forced_rows = table[table.case == "self"], table[table.case == "forced"]
    f1 = forced_rows.iloc[0]
    z_sim = np.sort(np.abs(np.array([complex(s) for s in
                                     f1["roots_simulated_floquet"].split()])))
    servo = _servo(settings, p["forced"][0][3], p["forced"][0][2])
    fo = servo.forced(p["forced"][0][0], p["forced"][0][1])
    z_ex = np.sort(np.abs(floquet_roots(servo, fo.T, "exact", A=fo.A, omega=fo.omega,
                                        phi1=fo.phi1)))
    so = _servo(settings, p["self_h"], 0.2).self_oscillation()
    z_self = floquet_roots(so.servo, so.T, "exact")
    # Jury third condition, printed (2.56) vs corrected (correction c22_jury_third_condition),
    # on the exact cubic
    a0, a1, a2, a3 = characteristic_cubic(servo, fo.T, "exact", A=fo.A, omega=fo.omega,
                                          phi1=fo.phi1)
    obtained = {
        "ch2_stability_printed_verdict_stable": bool(table["max_abs_Z_printed"].max() < 1),
        "ch2_stability_exact_forced_stable": bool(forced_rows["max_abs_Z_exact"].max() < 1),
        "ch2_stability_exact_self_neutral_root":
            float(z_self[np.argmin(np.abs(z_self + 1))].real),
        "ch2_stability_exact_self_other_inside": bool(self_rows["min_abs_Z_exact"].max() < 1),
        "ch2_stability_harmonic_mean_flags_self_unstable":
            bool(self_rows["max_abs_Z_harmonic_mean"].min() > 1),
        "ch2_stability_floquet_matches_exact": float(np.max(np.abs(z_sim - z_ex))),
        "ch2_stability_forced1_largest_root": float(z_ex[-1]),
        "ch2_stability_jury_printed_wrong": float(a0 * (a2 - a0) + (a3 - a0) * a3),
        "ch2_stability_jury_corrected": float(a0 * (a0 - a2) + a3 * (a1 - a3)),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"{_relay_params(settings)}; self-oscillation h = "
                                   f"{p['self_h']:g}; forced cases [A, ω, F/M, h] = "
                                   f"{p['forced']}")


@target("hirai_fig2_13", entries=True)
def fig2_13(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.13: graphical solution of the self-oscillation.

    A builder (:func:`servorepro.registry.target`); ``settings`` is the config slice
    ``{"ch1_2": {...}}`` with ``relay``, ``fig2_13``. An entry whose id or ``at:`` point it
    cannot evaluate raises InputError.
    """
    settings = settings["ch1_2"]
    p = settings["fig2_13"]
    w = grids.geometric(p["omega"])
    fig, ax = new_figure()
    rows = []
    for a in p["alpha"]:
        servo = _servo(settings, p["h"], a)
        j2 = graphical_j2_phase(servo, w)
        j1 = graphical_j1_phase(servo, w)
        (line,) = ax.plot(w, np.degrees(j2), "-", label=f"$J_2$, F/M = {a:g}")
        if a == 0:
            wv, _ = graphical_self_oscillation(servo)
            ax.axvline(wv, color=line.get_color(), ls="--", lw=1)
        else:
            ax.plot(w, np.degrees(j1), "--", color=line.get_color())
        wx, px = graphical_self_oscillation(servo)
        ax.plot(wx, np.degrees(px), "o", color=line.get_color(), ms=4)
        rows.append(pd.DataFrame({"F_over_M": a, "omega0_rad_s": w, "phi2_J2_deg": np.degrees(j2),
                                  "phi2_J1_deg": np.degrees(j1)}))
    ax.set_xlabel(r"$\omega_0$ [rad/s]")
    ax.set_ylabel(r"$\varphi_2$ [deg]")
    ax.set_ylim(-10, 90)
    ax.legend(fontsize=7, title="solid: $J_2$ locus, dashed: $J_1$ locus", title_fontsize=7)
    obtained = {eid: _fig2_13_value(eid, e["at"], _servo(settings, p["h"], e["at"]["F_over_M"]))
                for eid, e in entries.items()}
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained,
                        parameters=f"{_relay_params(settings)}, n = 1 (printed); h = "
                                   f"{p['h']:g}, F/M = {', '.join(f'{a:g}' for a in p['alpha'])}"
                                   " (assumed); dots: intersections")


def _fig2_13_value(eid: str, at: dict[str, Any], servo: RelayServo) -> Any:
    """The value of the Fig 2.13 entry ``eid`` at its ``at:`` point (``omega0`` on one
    locus; ``omega0_J1``, ``omega0_J2`` for the residual of (2.69) on both loci)."""
    if eid.startswith("ch2_fig2_13_loci_satisfy_"):
        # generic (2.69) evaluation on the explicit loci: Im J1 = -h/2 and Im J2 = 0
        w1, w2 = float(at["omega0_J1"]), float(at["omega0_J2"])
        j1v, _ = j_functions(servo, w1, graphical_j1_phase(servo, w1))
        _, j2v = j_functions(servo, w2, graphical_j2_phase(servo, w2))
        return float(max(abs(j1v.imag + servo.h / 2), abs(j2v.imag)))
    w = float(at["omega0"])
    if eid.startswith("ch2_fig2_13_j2_"):
        return float(graphical_j2_phase(servo, w))
    if eid.endswith("_none_below_6"):
        return bool(np.isnan(graphical_j1_phase(servo, w)))
    if eid.startswith("ch2_fig2_13_j1_"):
        return float(graphical_j1_phase(servo, w))
    raise InputError(f"reference entry {eid}: no evaluation for this id (allowed prefixes: "
                     "ch2_fig2_13_j1_, ch2_fig2_13_j2_, ch2_fig2_13_loci_satisfy_)")


@target("hirai_fig2_14", entries=True)
def fig2_14(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Build Fig 2.14: self-oscillation angular frequency and phase difference (dotted: graphical
    solution; solid: exact calculation).

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``relay``, ``fig2_14``.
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
    settings = settings["ch1_2"]
    p = settings["fig2_14"]
    alphas = grids.linear(p["alpha"])
    ex = [_servo(settings, p["h"], a).self_oscillation() for a in alphas]
    gr = [graphical_self_oscillation(_servo(settings, p["h"], a)) for a in alphas]
    w_ex, w_gr = np.array([s.omega0 for s in ex]), np.array([g[0] for g in gr])
    p_ex, p_gr = np.degrees([s.phi2 for s in ex]), np.degrees([g[1] for g in gr])
    fig, ax = new_figure()
    ax.plot(alphas, w_ex, "k-", label=r"$\omega_0$ exact (Fig 2.5)")
    ax.plot(alphas, w_gr, "k:", label=r"$\omega_0$ graphical (n = 1)")
    ax.set_xlabel("F/M")
    ax.set_ylabel(r"$\omega_0$ [rad/s]")
    ax2 = ax.twinx()
    ax2.plot(alphas, p_ex, "C3-", label=r"$\varphi_2$ exact")
    ax2.plot(alphas, p_gr, "C3:", label=r"$\varphi_2$ graphical")
    ax2.set_ylabel(r"$\varphi_2$ [deg]", color="C3")
    ax2.grid(False)
    fig.legend(fontsize=8, loc="upper right", bbox_to_anchor=(0.88, 0.88))
    table = pd.DataFrame({"F_over_M": alphas, "omega0_exact": w_ex, "omega0_graphical": w_gr,
                          "phi2_exact_deg": p_ex, "phi2_graphical_deg": p_gr})
    obtained: dict[str, Any] = {
        "ch2_fig2_14_graphical_underestimates_omega0": bool(np.all(w_gr < w_ex)),
        "ch2_fig2_14_graphical_overestimates_phi2": bool(np.all(p_gr > p_ex)),
    }
    # the graphical (n = 1) solution (ω0 [rad/s], φ2 [rad]) at the entries' F/M
    for eid, e in entries.items():
        if "at" not in e:
            continue
        w0, phi2 = graphical_self_oscillation(_servo(settings, p["h"], e["at"]["F_over_M"]))
        if eid.startswith("ch2_fig2_14_graphical_omega0_"):
            obtained[eid] = w0
        elif eid.startswith("ch2_fig2_14_graphical_phi2_"):
            obtained[eid] = phi2
        else:
            raise InputError(f"reference entry {eid}: no evaluation for this id (allowed "
                             "prefixes: ch2_fig2_14_graphical_omega0_, "
                             "ch2_fig2_14_graphical_phi2_)")
    return TargetResult(table, fig, obtained,
                        parameters=f"{_relay_params(settings)}, n = 1 (printed); h = "
                                   f"{p['h']:g} (assumed)")


# ---------------------------------------------------------------------------- appendix
@target("hirai_table_appendix")
def table_appendix(settings: dict[str, Any]) -> TargetResult:
    """Build Appendix Table 1: appendix Table 1: steady-state responses z(τ), 0 ≤ τ ≤ T, of six
    transfer functions G(s) to a unit square wave.

    Parameters
    ----------
    settings : dict
        The config slice ``{"ch1_2": {...}}`` with ``appendix``.

    Returns
    -------
    TargetResult
        The table, the figure, the obtained value of every reference entry (with notes)
        and the parameters line of the caption.
    """
    settings = settings["ch1_2"]
    p = settings["appendix"]
    T, T1, w0, z = p["T"], p["T1"], p["omega0"], p["zeta"]
    tau = np.linspace(0, T, p["n_points"])
    rows = []
    fig, ax = new_figure()
    errs = {}
    for row in TABLE1_ROWS:
        closed = table1(row, tau, T, T1, w0, z)
        exact = periodic_response(table1_plant(row, T1, w0, z), tau, T)
        errs[row] = float(np.max(np.abs(closed - exact)))
        rows.append(pd.DataFrame({"G": row, "tau": tau, "z_table": closed,
                                  "z_periodic_state_space": exact}))
        (line,) = ax.plot(tau, closed, label=f"G = {row}")
        ax.plot(tau[::20], exact[::20], "o", mfc="none", color=line.get_color(), ms=4)
    ax.set_xlabel(r"$\tau$ ($0 \leq \tau \leq T$)")
    ax.set_ylabel("z(τ)")
    ax.legend(fontsize=7)
    ax.set_title("lines: 付第1表 closed forms; circles: exact periodic solution (state space)",
                 fontsize=8)
    table = pd.concat(rows, ignore_index=True)
    z0 = {row: float(table1(row, 0.0, T, T1, w0, z)) for row in TABLE1_ROWS}
    # App. 1 (iv), running text L2618: the same result as row 5 printed without the factor
    # exp(-alpha tau) (correction c27_appendix_T1); its error against the exact periodic solution
    a, b = z * w0, w0 * np.sqrt(1 - z**2)
    ea = np.exp(-a * T)
    iv_text = (2 / b) * (np.sin(b * tau) - np.sin(b * (T - tau)) * ea) / (
        1 + 2 * ea * np.cos(b * T) + ea**2)
    iv_exact = periodic_response(table1_plant(TABLE1_ROWS[4], T1, w0, z), tau, T)
    obtained = {
        "app_table1_row1_formula": errs[TABLE1_ROWS[0]],
        "app_table1_row2_formula": errs[TABLE1_ROWS[1]],
        "app_table1_row3_formula": errs[TABLE1_ROWS[2]],
        "app_table1_row4_formula": errs[TABLE1_ROWS[3]],
        "app_table1_row5_formula": errs[TABLE1_ROWS[4]],
        "app_table1_row6_formula": errs[TABLE1_ROWS[5]],
        "app_text_iv_printed_error": float(np.max(np.abs(iv_text - iv_exact))),
        "app_table1_row1_tau0": z0[TABLE1_ROWS[0]],
        "app_table1_row5_tau0": z0[TABLE1_ROWS[4]],
        "app_table1_row6_tau0": z0[TABLE1_ROWS[5]],
        "app_table1_antiperiodic": float(max(abs(float(table1(r, T, T, T1, w0, z)) + z0[r])
                                             for r in TABLE1_ROWS)),
    }
    notes: dict[str, str] = {}
    return TargetResult(table, fig, obtained, notes,
                        parameters=f"test point ω₀ = {w0}, ζ = {z}, T = {T}, T₁ = {T1} "
                                   "(chosen for the check; the table is symbolic)")
