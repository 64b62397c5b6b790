"""Railway builders of the body-mass variation: Fig. 8 (responses, a measurement in the
paper: the simulated counterpart), Fig. 9 (alpha_cm against the mass ratio) and Fig. 10
(the LQG controller beside the H∞ design)."""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from .. import railway as rw
from ..figures import new_figure
from ..railway.store import DesignKey as StoredKey
from ..railway.store import load_designs
from ..registry import TargetResult, target
from .railway_common import (
    ALTERNATIVE_BACKEND,
    ALTERNATIVE_LABEL,
    MEAS,
    METHOD_STYLE,
    SAMPLED_STYLE,
    _db,
    _design_label,
    _freq,
    _loop_styles,
    _math_label,
    _primary,
    _reference_variant,
    _sampled_loop,
    _stored_designs,
    _style_legend,
    _variant_text,
    _vehicle,
    _weights_text,
)

log = logging.getLogger(__name__)


# ------------------------------------------------------------------ Figs 8, 9 (mass)
def _mass_designs(settings: dict[str, Any], store: dict[StoredKey, rw.HinfDesign],
                  backend: str = "cvxpy") -> dict[float, dict[str, rw.HinfDesign]]:
    """The designs of every design mass [kg], per method, read from ``store``."""
    veh = _vehicle(settings)
    ms = settings["mass"]
    return {m2: _stored_designs(store, settings, veh.with_body_mass(m2, ms["roll_inertia"]),
                                ms["type"], ms["gamma"], backend) for m2 in ms["design_m2"]}


@dataclass
class Fig8Loop:
    """One design controlling one plant mass."""

    design_m2: float              # [kg]
    plant_m2: float               # [kg]
    color: str
    method: str
    alpha_cm: float               # max Re of the closed-loop poles [1/s]
    response: dict[str, np.ndarray]   # continuous loop: |x2/x_R| [-], |phi/x_R| [rad/m]
    sampled: rw.SampledLoop | None    # the sampled-data loop (as-printed design only)


@dataclass
class Fig8Data:
    """What Fig. 8 draws and checks (computed by :func:`compute_fig8`)."""

    f: np.ndarray                 # frequency grid [Hz]
    primary: str                  # the as-printed method
    ts_ms: float                  # sampling period [ms]
    loop_name: str                # the sampled-data variant, as text
    uncontrolled: dict[float, dict[str, np.ndarray]]  # per design mass [kg]
    loops: list[Fig8Loop]
    table: pd.DataFrame


def _fig8_rows(lp: Fig8Loop, f: np.ndarray, loop_name: str) -> list[dict[str, Any]]:
    """Table rows of one loop: sampled (if stable), then continuous (if stable)."""
    head = {"design m2 [kg]": lp.design_m2, "plant m2 [kg]": lp.plant_m2, "method": lp.method}
    rows = []
    if lp.sampled is not None and lp.sampled.stable:
        sl = lp.sampled
        rows += [{**head, "loop": loop_name, "spectral radius": sl.rho, "f [Hz]": fi,
                  "|x2/x_R| [-]": a, "|phi/x_R| [rad/m]": b}
                 for fi, a, b in zip(f, sl.x2, sl.phi, strict=True)]
    if lp.alpha_cm < 0:  # an unstable loop has no steady-state response
        rows += [{**head, "loop": "continuous", "f [Hz]": fi, "|x2/x_R| [-]": a,
                  "|phi/x_R| [rad/m]": b}
                 for fi, a, b in zip(f, lp.response["x2"], lp.response["phi"], strict=True)]
    return rows


def compute_fig8(settings: dict[str, Any], designs: Path) -> Fig8Data:
    """Every design mass's designs controlling every plant mass of ``mass.fig8_m2``:
    continuous loops, and the as-printed design in the sampled-data loop."""
    veh = _vehicle(settings)
    ms = settings["mass"]
    t, ts = ms["type"], ms["sampling_ms"]
    method, delay = _reference_variant(settings)
    loop_name = f"sampled {ts:g} ms, {_variant_text(method, delay)}"
    f = _freq(settings)
    prim = _primary(settings, t)
    uncontrolled: dict[float, dict[str, np.ndarray]] = {}
    loops: list[Fig8Loop] = []
    rows: list[dict[str, Any]] = []
    for m_design, by_method in _mass_designs(settings, load_designs(designs)).items():
        uncontrolled[m_design] = rw.displacement_responses(
            rw.open_loop(veh.with_body_mass(m_design, ms["roll_inertia"])), f)
        for k, m_plant in enumerate(sorted(ms["fig8_m2"], reverse=m_design > veh.m2)):
            pv = veh.with_body_mass(m_plant, ms["roll_inertia"])
            for m, d in by_method.items():
                cl = rw.closed_loop(pv, d.controller, MEAS[t])
                sl = (_sampled_loop(pv, d.controller, MEAS[t], ts, method, delay, f)
                      if m == prim else None)
                lp = Fig8Loop(m_design, m_plant, f"C{k}", m, rw.spectral_abscissa(cl),
                              rw.displacement_responses(cl, f), sl)
                loops.append(lp)
                rows += _fig8_rows(lp, f, loop_name)
    return Fig8Data(f, prim, ts, loop_name, uncontrolled, loops, pd.DataFrame(rows))


def _draw_fig8_loop(axes: Any, f: np.ndarray, lp: Fig8Loop, ts_ms: float) -> list[str]:
    """Draw one loop into the (x2, phi) ``axes``; returns the texts of undrawn loops."""
    unstable = []
    if lp.sampled is not None:
        if lp.sampled.stable:
            for ax, q in zip(axes, ("x2", "phi"), strict=True):
                ax.loglog(f, getattr(lp.sampled, q), SAMPLED_STYLE, color=lp.color, lw=1.4)
        else:
            unstable.append(f"$m_2$ = {lp.plant_m2:g} kg ({lp.method}, {ts_ms:g} ms sampled): "
                            f"UNSTABLE (ρ = {lp.sampled.rho:.3g}), not drawn")
    if lp.alpha_cm >= 0:  # no steady-state response: say so instead of drawing it
        unstable.append(f"$m_2$ = {lp.plant_m2:g} kg ({lp.method}, continuous): UNSTABLE, "
                        "not drawn")
    else:
        for ax, q in zip(axes, ("x2", "phi"), strict=True):
            ax.loglog(f, lp.response[q], METHOD_STYLE[lp.method], color=lp.color)
    return unstable


def plot_fig8(data: Fig8Data, ctype: int, gamma: float) -> Any:
    """|x2/x_R| (top) and |phi/x_R| (bottom) per design mass (columns)."""
    f = data.f
    designs = list(data.uncontrolled)
    fig, axes = new_figure(2, len(designs), width=11.0, height=8.6, sharex=True)
    axes = np.atleast_2d(axes).reshape(2, len(designs))
    for j, m_design in enumerate(designs):
        for i, q in enumerate(("x2", "phi")):
            axes[i, j].loglog(f, data.uncontrolled[m_design][q], "k:")
        colors: dict[str, str] = {}
        unstable: list[str] = []
        for lp in (lp for lp in data.loops if lp.design_m2 == m_design):
            colors[f"plant $m_2$ = {lp.plant_m2:g} kg"] = lp.color
            unstable += _draw_fig8_loop(axes[:, j], f, lp, data.ts_ms)
        axes[0, j].set_title(f"({'ab'[j]}) design $m_2$ = {m_design:g} kg, type {ctype}, "
                             f"γ = {gamma:g}", fontsize=9)
        axes[1, j].set_xlabel("Frequency (Hz)")
        styles = _loop_styles(f"as-printed design, {data.loop_name}")
        styles[f"uncontrolled, {m_design:g} kg"] = styles.pop("uncontrolled")
        _style_legend(axes[1, j], colors, styles, unstable, bbox_y=-0.16)
    axes[0, 0].set_ylabel(r"$|x_2/x_R|$")
    axes[1, 0].set_ylabel(r"$|\varphi/x_R|$  (rad/m)")
    return fig


def _peak_rise_db(pk: dict[tuple[float, float], float], md: float) -> float:
    """Largest peak rise [dB] of design ``md`` against its nominal plant (nan if a loop is
    unstable)."""
    vals = [float(_db(np.array(pk[(md, mp)] / pk[(md, md)]))) for d_, mp in pk if d_ == md]
    return float("nan") if np.isnan(vals).any() else max(vals)


def _peak_text(pk: dict[tuple[float, float], float]) -> str:
    return "peaks |x2/x_R|: " + ", ".join(
        f"design {md:g}/plant {mp:g}: {v:.3f}" for (md, mp), v in sorted(pk.items()))


def _fig8_checks(data: Fig8Data) -> tuple[dict[str, Any], dict[str, str]]:
    """Obtained values and notes of the Fig. 8 entries (the claims are about the as-printed
    design; the other method is reported beside it)."""
    prim, loop_name = data.primary, data.loop_name
    alphas = {(lp.method, lp.design_m2, lp.plant_m2): lp.alpha_cm for lp in data.loops}
    ps = [lp for lp in data.loops if lp.method == prim]
    un = data.uncontrolled
    peaks = {(lp.design_m2, lp.plant_m2): float(lp.response["x2"].max()) if lp.alpha_cm < 0
             else np.nan for lp in ps}
    reduction = {lp.design_m2: float(np.mean(_db(lp.response["x2"] / un[lp.design_m2]["x2"])))
                 for lp in ps if lp.plant_m2 == lp.design_m2 and lp.alpha_cm < 0}
    sampled = {(lp.design_m2, lp.plant_m2): lp.sampled for lp in ps}
    peaks_s = {k: float(sl.x2.max()) for k, sl in sampled.items()}  # nan when unstable
    m_lo, m_hi = min(un), max(un)
    other = [(md, mp) for (m, md, mp) in alphas if m != prim]
    obtained = {"fig8.all_stable": bool(all(lp.alpha_cm < 0 for lp in ps)),
                "fig8.unstable_loops": int(sum(lp.alpha_cm >= 0 for lp in ps)),
                "fig8.variant_all_stable": bool(all(
                    alphas[(m, md, mp)] < 0 for (m, md, mp) in alphas if m != prim))
                if other else np.nan,
                "fig8.increase_peak_change_db": _peak_rise_db(peaks, m_lo),
                "fig8.decrease_peak_change_db": _peak_rise_db(peaks, m_hi),
                "fig8.heavy_design_less_effective": bool(reduction[m_hi] > reduction[m_lo])
                if len(reduction) == 2 else np.nan,
                "fig8.sampled_all_stable": bool(all(sl.stable for sl in sampled.values())),
                "fig8.sampled_increase_peak_change_db": _peak_rise_db(peaks_s, m_lo),
                "fig8.sampled_decrease_peak_change_db": _peak_rise_db(peaks_s, m_hi)}
    sampled_peaks = f"{loop_name}, " + _peak_text(peaks_s)
    alpha_txt = "alpha_cm [1/s] (as printed: " + prim + "): " + ", ".join(
        f"{m} {md:g}->{mp:g} kg: {a:.3g}" for (m, md, mp), a in sorted(alphas.items()))
    notes = {"fig8.all_stable": alpha_txt, "fig8.unstable_loops": alpha_txt,
             "fig8.variant_all_stable": alpha_txt,
             "fig8.increase_peak_change_db": _peak_text(peaks),
             "fig8.decrease_peak_change_db": _peak_text(peaks),
             "fig8.heavy_design_less_effective":
                 "mean dB(controlled/uncontrolled) on 1-40 Hz at the design mass: " + ", ".join(
                     f"{k:g} kg: {v:.2f}" for k, v in reduction.items()),
             "fig8.sampled_all_stable": f"{loop_name}, spectral radius: " + "; ".join(
                 f"{md:g}->{mp:g} kg: {sl.describe()}" for (md, mp), sl in sorted(
                     sampled.items())),
             "fig8.sampled_increase_peak_change_db": sampled_peaks,
             "fig8.sampled_decrease_peak_change_db": sampled_peaks}
    return obtained, notes


@target("railway_fig8", inputs=("designs",))
def fig8(settings: dict[str, Any], designs: Path) -> TargetResult:
    """|x2/x_R|, |phi/x_R| under body-mass variation, designs at 30.2 and 50.2 kg:
    continuous controllers and the Riccati controller in the sampled-data loop."""
    ms = settings["mass"]
    data = compute_fig8(settings, designs)
    obtained, notes = _fig8_checks(data)
    params = (f"type {ms['type']}, γ = {ms['gamma']:g}; continuous controllers and the "
              f"as-printed ({data.primary}) controller {data.loop_name} (ZOH plant, stability by "
              f"spectral radius, responses: fundamental component); roll inertia "
              f"{ms['roll_inertia']} when m2 varies; " + _weights_text(settings))
    return TargetResult(data.table, plot_fig8(data, ms["type"], ms["gamma"]), obtained, notes,
                        params)


def _ratio_grid(settings: dict[str, Any]) -> np.ndarray:
    return grids.geometric(settings["mass"]["ratio"])


@dataclass
class Fig9Curve:
    """alpha_cm over the mass-ratio grid of one design, with its stability ranges."""

    design_m2: float              # [kg]
    method: str
    label: str                    # the design, as text
    color: str
    alpha: np.ndarray             # alpha_cm per mass ratio [1/s]
    limits: tuple[float, float]   # stable mass-ratio range, configured roll inertia
    limits_other: tuple[float, float]  # the same with the other roll-inertia choice
    gamma_opt: float = float("nan")    # optimal level of the design [-]


@dataclass
class Fig9Data:
    """What Fig. 9 draws and checks (computed by :func:`compute_fig9`)."""

    ratios: np.ndarray            # mass ratio grid [-]
    primary: str                  # the as-printed method
    curves: list[Fig9Curve]
    pinned_pole: float | None     # -d_x2/sqrt(2) of the eps-variant [1/s], if it is drawn
    # The LMI designs made again by the other LMI backend (same problem, level and
    # controller stage), per design mass; empty when not designed.
    alternatives: list[Fig9Curve] = field(default_factory=list)


def _fig9_curve(settings: dict[str, Any], m_design: float, design: rw.HinfDesign, label: str,
                color: str) -> Fig9Curve:
    """alpha_cm on the ratio grid and the stability ranges of one design."""
    ms = settings["mass"]
    dv = _vehicle(settings).with_body_mass(m_design, ms["roll_inertia"])
    K, measured = design.controller, MEAS[ms["type"]]
    other = "scaled" if ms["roll_inertia"] == "fixed" else "fixed"
    return Fig9Curve(m_design, design.method, label, color,
                     rw.mass_sweep(dv, K, measured, _ratio_grid(settings), ms["roll_inertia"]),
                     rw.stability_range(dv, K, measured, ms["roll_inertia"],
                                        **ms["range_search"]),
                     rw.stability_range(dv, K, measured, other, **ms["range_search"]),
                     design.gamma_opt)


def compute_fig9(settings: dict[str, Any], designs: Path) -> Fig9Data:
    """alpha_cm over the mass-ratio grid and the stability ranges of every mass design,
    and of each design mass's LMI design made again by the other backend."""
    t = settings["mass"]["type"]
    store = load_designs(designs)
    curves, alternatives = [], []
    for k, (m_design, by_method) in enumerate(_mass_designs(settings, store).items()):
        for m, d in by_method.items():
            curves.append(_fig9_curve(settings, m_design, d, _design_label(settings, t, m),
                                      f"C{k}"))
    alt = _mass_designs(settings, store, ALTERNATIVE_BACKEND)
    for k, (m_design, by_method) in enumerate(alt.items()):
        if "lmi" in by_method:
            alternatives.append(_fig9_curve(settings, m_design, by_method["lmi"],
                                            ALTERNATIVE_LABEL, f"C{k}"))
    prim = _primary(settings, t)
    var = next((m for m in settings["methods"] if m != prim), None)
    pinned = None
    if "lmi" in (prim, var) and var is not None:
        y3v = settings["weights"]["y3_variant"]
        pinned = -y3v["eps"] * y3v["shape"][1] / np.sqrt(2)
    return Fig9Data(_ratio_grid(settings), prim, curves, pinned, alternatives)


def fig9_table(data: Fig9Data) -> pd.DataFrame:
    """One row per design and mass ratio (the other LMI backend's designs last)."""
    return pd.DataFrame([{"design m2 [kg]": c.design_m2, "method": c.method, "design": c.label,
                          "mass ratio [-]": r, "plant m2 [kg]": r * c.design_m2,
                          "alpha_cm [1/s]": a}
                         for c in data.curves + data.alternatives
                         for r, a in zip(data.ratios, c.alpha, strict=True)])


def plot_fig9(data: Fig9Data) -> Any:
    """alpha_cm against the mass ratio, the design masses marked at 100 %."""
    ratios = data.ratios
    fig, ax = new_figure(1, 1, width=7.5, height=5.0)
    for c in data.curves:
        prim = c.method == data.primary
        ax.plot(ratios * 100, np.clip(c.alpha, -1e6, 1e6), METHOD_STYLE[c.method],
                color=c.color, lw=1.4 if prim else 0.8,
                label=f"design $m_2$ = {c.design_m2:g} kg ({_math_label(c.label)})")
        if prim:
            ax.plot([100.0], [np.clip(np.interp(1.0, ratios, c.alpha), -1e6, 1e6)], "o",
                    color=c.color, mfc="none" if c.color == "C0" else c.color, ms=8)
    for c in data.alternatives:
        ax.plot(ratios * 100, np.clip(c.alpha, -1e6, 1e6), ":", color=c.color, lw=1.0,
                label=f"design $m_2$ = {c.design_m2:g} kg ({c.label})")
    if data.pinned_pole is not None:
        ax.axhline(data.pinned_pole, color="0.5", ls=":", lw=1,
                   label=r"$-d_{x_2}/\sqrt{2}$" + f" = {data.pinned_pole:.2e} "
                         r"(pinned pole of the $\varepsilon$-variant)")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_yscale("symlog", linthresh=1e-6)
    ax.set_xscale("log")
    ax.set_xlabel("Mass ratio (controlled body mass / design mass)  (%)")
    ax.set_ylabel(r"$\alpha_{cm}$  (max Re of closed-loop poles)  [1/s]")
    ax.legend(fontsize=7)
    return fig


def _plateau(c: Fig9Curve, sel: np.ndarray) -> dict[str, float]:
    """Spread, median and unstable points of alpha_cm on the ratios ``sel``, the limits."""
    a = c.alpha[sel]
    return {"spread": float((a.max() - a.min()) / abs(a.mean())), "lo": c.limits[0],
            "hi": c.limits[1], "plateau": float(np.median(a)), "n_unstable": int(np.sum(a >= 0))}


def _pair_text(c: Fig9Curve, o: Fig9Curve) -> str:
    """Levels and stability ranges of a design and of the other LMI backend's design."""
    return (f"design {c.design_m2:g} kg: level {c.gamma_opt:.9g} vs {o.gamma_opt:.9g} (rel. "
            f"{o.gamma_opt / c.gamma_opt - 1:.2g}), stable for mass ratio {c.limits[0]:.3f} … "
            f"{c.limits[1]:.3f} vs {o.limits[0]:.3f} … {o.limits[1]:.3f}")


def _alternative_checks(data: Fig9Data, sel: np.ndarray) -> tuple[dict[str, Any], str]:
    """How far the other LMI backend's design moves the as-printed results: the lower
    limit of the lightest design [kg] and the unstable grid points on ``sel`` (both
    designs); ``nan`` when that design is missing."""
    lmi = {c.design_m2: c for c in data.curves if c.method == "lmi"}
    alt = {c.design_m2: c for c in data.alternatives}
    if not lmi or set(alt) != set(lmi):
        return {"fig9.lmi_other_controller_lower_limit_kg_shift": np.nan,
                "fig9.lmi_other_controller_unstable_points_shift": np.nan}, ""
    m_lo = min(lmi)
    n = {k: sum(_plateau(c, sel)["n_unstable"] for c in cs.values())
         for k, cs in (("lmi", lmi), ("alt", alt))}
    shift = (alt[m_lo].limits[0] - lmi[m_lo].limits[0]) * m_lo
    txt = (f"the same LMI design by the {ALTERNATIVE_BACKEND} backend: "
           + "; ".join(_pair_text(lmi[m], alt[m]) for m in sorted(lmi))
           + f"; lower limit of the {m_lo:g} kg design {lmi[m_lo].limits[0] * m_lo:.3f} vs "
           f"{alt[m_lo].limits[0] * m_lo:.3f} kg; unstable grid points {n['lmi']} vs "
           f"{n['alt']}")
    return {"fig9.lmi_other_controller_lower_limit_kg_shift": float(shift),
            "fig9.lmi_other_controller_unstable_points_shift": n["alt"] - n["lmi"]}, txt


def _fig9_checks(settings: dict[str, Any], data: Fig9Data) -> tuple[dict[str, Any],
                                                                    dict[str, str]]:
    """Obtained values and notes of the Fig. 9 entries."""
    ms = settings["mass"]
    lo_claim, hi_claim = settings["fig9"]["flat_range"]
    sel = (data.ratios >= lo_claim) & (data.ratios <= hi_claim)
    res = {(c.design_m2, c.method): _plateau(c, sel) for c in data.curves}
    other = "scaled" if ms["roll_inertia"] == "fixed" else "fixed"
    txt = "; ".join(
        f"design {c.design_m2:g} kg, {c.label}: alpha_cm on [{lo_claim:g}, {hi_claim:g}]: "
        f"{c.alpha[sel].min():.4g} … {c.alpha[sel].max():.4g} 1/s; stable for mass ratio "
        f"{c.limits[0]:.3f} … {c.limits[1]:.3f} (nan: nominal loop unstable; roll inertia "
        f"{ms['roll_inertia']}; with I {other}: {c.limits_other[0]:.3f} … "
        f"{c.limits_other[1]:.3f})" for c in data.curves)
    prim = data.primary
    m_lo, m_hi = min(c.design_m2 for c in data.curves), max(c.design_m2 for c in data.curves)
    var = next((m for m in settings["methods"] if m != prim), None)
    a, b = res[(m_lo, prim)], res[(m_hi, prim)]
    obtained = {
        "fig9.m30_2_flat_spread": a["spread"], "fig9.m50_2_flat_spread": b["spread"],
        "fig9.m30_2_lower_limit_ratio": a["lo"], "fig9.m50_2_lower_limit_ratio": b["lo"],
        "fig9.m30_2_lower_limit_kg": a["lo"] * m_lo, "fig9.m50_2_lower_limit_kg": b["lo"] * m_hi,
        "fig9.m30_2_upper_limit_ratio": a["hi"], "fig9.m50_2_upper_limit_ratio": b["hi"],
        "fig9.unstable_grid_points": a["n_unstable"] + b["n_unstable"],
    }
    if var is not None:
        va, vb = res[(m_lo, var)], res[(m_hi, var)]
        obtained.update({
            "fig9.variant_m30_2_plateau": va["plateau"],
            "fig9.variant_m50_2_plateau": vb["plateau"],
            "fig9.variant_m30_2_lower_limit_kg": va["lo"] * m_lo,
            "fig9.variant_m30_2_upper_limit_ratio": va["hi"],
            "fig9.variant_m30_2_flat_spread": va["spread"],
        })
    notes = {k: txt for k in obtained}
    alt_obtained, alt_txt = _alternative_checks(data, sel)
    obtained.update(alt_obtained)
    notes.update({k: alt_txt for k in alt_obtained})
    return obtained, notes


@target("railway_fig9", inputs=("designs",))
def fig9(settings: dict[str, Any], designs: Path) -> TargetResult:
    """alpha_cm vs mass ratio for the 30.2 and 50.2 kg designs (type 4, gamma = 10)."""
    ms = settings["mass"]
    data = compute_fig9(settings, designs)
    obtained, notes = _fig9_checks(settings, data)
    params = (f"type {ms['type']}, γ = {ms['gamma']:g}; roll inertia {ms['roll_inertia']}; "
              + _weights_text(settings))
    if data.alternatives:
        params += ("; dotted: another certified LMI controller at the same level (backend "
                   f"{ALTERNATIVE_BACKEND}): the LMI results depend on which one the solver "
                   "returns")
    return TargetResult(fig9_table(data), plot_fig9(data), obtained, notes, params)


# ------------------------------------------------------------------ Fig. 10 (LQG)
@dataclass
class Fig10Data:
    """What Fig. 10 draws and checks (computed by :func:`compute_fig10`)."""

    ratios: np.ndarray            # mass ratio grid [-]
    alpha: np.ndarray             # alpha_max of the LQG loop per ratio [1/s]
    limits: tuple[float, float]   # stable mass-ratio range of the LQG loop [-]
    hinf: Fig9Curve               # the as-printed H-infinity design of the mass study
    hinf_other: Fig9Curve | None  # the same design by the other LMI backend, if designed


def compute_fig10(settings: dict[str, Any], designs: Path) -> Fig10Data:
    """The own LQG controller and the as-printed H-infinity design of the mass study over
    the mass-ratio grid (the design mass is the nominal vehicle's)."""
    veh, ms, lq = _vehicle(settings), settings["mass"], settings["lqg"]
    tuning = rw.LQGTuning(lq["rho"], lq["roll_factor"], lq["w_intensity"],
                          tuple(lq["v_intensity"]))
    K = rw.lqg_controller(veh, lq["measured"], tuning)
    ratios = _ratio_grid(settings)
    alpha = rw.mass_sweep(veh, K, lq["measured"], ratios, ms["roll_inertia"])
    limits = rw.stability_range(veh, K, lq["measured"], ms["roll_inertia"],
                                **ms["range_search"])
    store = load_designs(designs)
    prim = _primary(settings, ms["type"])
    hinf = _stored_designs(store, settings, veh, ms["type"], ms["gamma"])[prim]
    curve = _fig9_curve(settings, veh.m2, hinf, _design_label(settings, ms["type"], prim), "C1")
    other = None
    if prim == "lmi":
        alt = _stored_designs(store, settings, veh, ms["type"], ms["gamma"], ALTERNATIVE_BACKEND)
        if "lmi" in alt:
            other = _fig9_curve(settings, veh.m2, alt["lmi"], ALTERNATIVE_LABEL, "C1")
    return Fig10Data(ratios, alpha, limits, curve, other)


def plot_fig10(data: Fig10Data, settings: dict[str, Any]) -> Any:
    """alpha_max of the LQG loop and alpha_cm of the H-infinity loop against the ratio."""
    ms, lq = settings["mass"], settings["lqg"]
    r = data.ratios * 100
    fig, ax = new_figure(1, 1, width=7.5, height=5.0)
    ax.plot(r, data.alpha, "C4-", label=f"LQG ({_math_label(lq['measured'])}, own tuning)")
    ax.plot(r, np.clip(data.hinf.alpha, -1e6, 1e6), "C1--", lw=1,
            label=f"H∞ type {ms['type']}, γ = {ms['gamma']:g} (Fig. 9, "
                  f"{_math_label(data.hinf.label)})")
    if data.hinf_other is not None:
        ax.plot(r, np.clip(data.hinf_other.alpha, -1e6, 1e6), "C1:", lw=1,
                label=f"H∞ type {ms['type']}, {data.hinf_other.label}")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_xlabel("Mass ratio (controlled body mass / design mass)  (%)")
    ax.set_ylabel(r"$\alpha_\mathrm{max}$  (max Re of closed-loop poles)  [1/s]")
    ax.legend(fontsize=8)
    return fig


def _other_controller_check(data: Fig10Data) -> tuple[Any, str]:
    """Whether the other LMI backend's design is stable at the same grid ratios as the
    as-printed one (``nan`` without it), and the values behind it as text."""
    o = data.hinf_other
    if o is None:
        return np.nan, ""
    a, b = data.hinf.alpha, o.alpha
    k = int(np.argmax(np.where(a < 0, b, -np.inf)))  # worst where the first is stable
    flips = data.ratios[(a < 0) != (b < 0)]
    return bool(flips.size == 0), (
        f"the same LMI design by the {ALTERNATIVE_BACKEND} backend, level "
        f"{o.gamma_opt:.9g} vs {data.hinf.gamma_opt:.9g}: stability differs at "
        f"{flips.size} of {a.size} grid ratios"
        + (f" ({flips.min():.3f} … {flips.max():.3f})" if flips.size else "")
        + f"; largest alpha_cm of the other backend's where the first is stable: at ratio "
        f"{data.ratios[k]:.3f}, {a[k]:.4g} -> {b[k]:.4g} 1/s; stable for mass ratio "
        f"{data.hinf.limits[0]:.3f} … {data.hinf.limits[1]:.3f} vs {o.limits[0]:.3f} … "
        f"{o.limits[1]:.3f}")


def _fig10_checks(settings: dict[str, Any], data: Fig10Data) -> tuple[dict[str, Any],
                                                                      dict[str, str]]:
    """Obtained values and notes of the Fig. 10 entries."""
    ratios, alpha, (lo, hi) = data.ratios, data.alpha, data.limits
    lo_h, hi_h = data.hinf.limits
    lo_c, hi_c = settings["fig9"]["flat_range"]
    sel = (ratios >= lo_c) & (ratios <= hi_c)
    spread = float((alpha[sel].max() - alpha[sel].min()) / abs(np.median(alpha[sel])))
    same, same_txt = _other_controller_check(data)
    obtained = {
        "fig10.best_ratio": float(ratios[sel][np.argmin(alpha[sel])]),
        "fig10.decrease_worse_than_increase": bool(
            np.interp(lo_c, ratios, alpha) > np.interp(hi_c, ratios, alpha)),
        # The lower limits coincide (structural, see fig9): compare them to 1e-6.
        "fig10.lqg_range_narrower_than_hinf": bool(lo >= lo_h * (1 - 1e-6) and hi < hi_h),
        "fig10.lower_limit_ratio": lo,
        "fig10.lmi_other_controller_same_stability": same,
    }
    notes = {"fig10.best_ratio": f"alpha on [{lo_c:g}, {hi_c:g}]: {alpha[sel].min():.4g} … "
                                 f"{alpha[sel].max():.4g} 1/s (relative spread {spread:.3g})",
             "fig10.lqg_range_narrower_than_hinf":
                 f"LQG stable for mass ratio {lo:.3f} … {hi:.3f}; H∞ {lo_h:.3f} … {hi_h:.3f}",
             "fig10.lmi_other_controller_same_stability": same_txt}
    return obtained, notes


@target("railway_fig10", inputs=("designs",))
def fig10(settings: dict[str, Any], designs: Path) -> TargetResult:
    """alpha_cm (alpha_max) vs mass ratio for the own LQG controller, with H-infinity type 4."""
    ms, lq = settings["mass"], settings["lqg"]
    data = compute_fig10(settings, designs)
    obtained, notes = _fig10_checks(settings, data)
    table = pd.DataFrame({"mass ratio [-]": data.ratios, "alpha_max LQG [1/s]": data.alpha,
                          "alpha_cm Hinf type4 [1/s]": data.hinf.alpha})
    if data.hinf_other is not None:
        table[f"alpha_cm Hinf type4, LMI {ALTERNATIVE_BACKEND} backend [1/s]"] = (
            data.hinf_other.alpha)
    params = (f"LQG: cost ∫(ẍ2² + ({lq['roll_factor']:g}·φ̈)² + {lq['rho']:g}·u²)dt, "
              f"W = {lq['w_intensity']:g} on x_R', V = {lq['v_intensity']}; design m2 = "
              f"{_vehicle(settings).m2:g} kg; roll inertia {ms['roll_inertia']}")
    return TargetResult(table, plot_fig10(data, settings), obtained, notes, params)
