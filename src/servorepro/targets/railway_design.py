"""Railway builders of the designs against the weight gain gamma: the shared gamma sweep
(a step), Fig. 5 (alpha_Km), Table 2 (the designs at the printed gammas and the eps study of
the regularised variant) and the weight study beyond the paper."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from .. import railway as rw
from ..figures import new_figure
from ..fileio import atomic_path
from ..hinf import HinfSynthesisError
from ..progress import Progress
from ..railway.design import controller_instability_threshold
from ..railway.store import DesignKey as StoredKey
from ..railway.store import load_designs
from ..registry import TargetResult, step, target
from .railway_common import (
    MEAS,
    TYPE_COLORS,
    _design_label,
    _load_sweep,
    _math_label,
    _primary,
    _sampling_variants,
    _stored_designs,
    _variant_column,
    _variant_weights,
    _vehicle,
    _weights,
    _weights_for,
    _weights_text,
)

log = logging.getLogger(__name__)


# ------------------------------------------------------------------ shared gamma sweep
def _sweep_row(settings: dict[str, Any], veh: rw.VehicleParameters, t: int, method: str,
               g: float, family: rw.DesignFamily | None) -> dict[str, Any]:
    """One design of the sweep: levels, alpha_Km, alpha_cm, sampled spectral radii."""
    row: dict[str, Any] = {"type": t, "method": method, "gamma": g,
                           "as_printed": method == _primary(settings, t),
                           "design": _design_label(settings, t, method)}
    try:
        if family is not None:
            d = family.design(g)
        else:
            d = rw.design_hinf(veh, t, g, _weights_for(settings, t, method), method=method,
                               backoff=settings["backoff"])
    except Exception as exc:  # a failed design is a data point, not a crash
        row.update({"status": f"failed: {exc}"[:300]})
        return row
    K = d.controller
    row.update({"status": "ok", "gamma_opt": d.gamma_opt, "gamma_achieved": d.gamma_achieved,
                "alpha_Km [1/s]": rw.controller_alpha(K),
                "alpha_cm [1/s]": rw.spectral_abscissa(rw.closed_loop(veh, K, MEAS[t])),
                "controller_states": K.nstates,
                "controller stable": bool(rw.controller_alpha(K) < 0)})
    for ts, m, delay in _sampling_variants(settings["sampling"]):
        Kd = rw.discretize(K, ts * 1e-3, m, delay)
        row[_variant_column(ts, m, delay)] = rw.spectral_radius(
            rw.sampled_closed_loop(veh, Kd, MEAS[t]))
    return row


def compute_gamma_sweep(settings: dict[str, Any], warm: bool = True) -> pd.DataFrame:
    """Designs of the sweep types and methods on the gamma grid, one row each.

    ``warm``: the Riccati designs of one type share a
    :class:`~servorepro.railway.levels.DesignFamily` (each optimal level bracketed from
    the previous designs); ``False`` bisects every level from scratch.
    """
    veh = _vehicle(settings)
    gs = settings["gamma_sweep"]
    gammas = grids.geometric(gs["gamma"])
    progress = Progress("railway gamma sweep",
                        len(gs["types"]) * len(settings["methods"]) * gammas.size, log)
    rows = []
    for t in gs["types"]:
        for method in settings["methods"]:
            family = None
            if warm and method == "riccati":
                family = rw.DesignFamily(veh, t, _weights_for(settings, t, method),
                                         settings["backoff"])
            for g in gammas:
                rows.append(_sweep_row(settings, veh, t, method, float(g), family))
                progress.advance()
    progress.done()
    return pd.DataFrame(rows)


@step("railway_gamma_sweep")
def gamma_sweep(settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """Designs of the sweep types on the gamma grid: levels, alpha_Km, alpha_cm and the
    spectral radius of every sampled-data variant."""
    table = compute_gamma_sweep(settings)
    with atomic_path(outputs["sweep"]) as tmp:
        table.to_csv(tmp, index=False)


def _threshold_from_grid(g: np.ndarray, alpha: np.ndarray) -> float:
    """Largest grid gamma with alpha > 0 interpolated (log gamma) to the crossing."""
    order = np.argsort(g)[::-1]
    g, alpha = g[order], alpha[order]
    for k in range(1, g.size):
        if alpha[k] > 0 >= alpha[k - 1]:
            return float(g[k])
    return float("nan")


# ------------------------------------------------------------------ Fig. 5
def _nearest_row(d: pd.DataFrame, gamma: float) -> pd.Series:
    """The sweep row whose gamma is nearest to ``gamma``."""
    return d.iloc[int(np.argmin(np.abs(d["gamma"].to_numpy() - gamma)))]


def _fig5_threshold(settings: dict[str, Any], ric: pd.DataFrame) -> float:
    """Calibration: the type-2 threshold by Brent's method between the grid points (the
    designs share a :class:`~servorepro.railway.levels.DesignFamily`: each level bracketed
    from the previous ones)."""
    t2 = ric[ric["type"] == 2]
    g_grid = _threshold_from_grid(t2["gamma"].to_numpy(), t2["alpha_Km [1/s]"].to_numpy())
    hi = float(t2["gamma"][t2["gamma"] > g_grid].min())
    veh, W = _vehicle(settings), _weights(settings)
    family = rw.DesignFamily(veh, 2, W, settings["backoff"])
    return controller_instability_threshold(veh, 2, W, g_grid, hi, backoff=settings["backoff"],
                                            xtol=1e-4, family=family)


def plot_fig5(sweep: Path, threshold: float) -> Any:
    """alpha_Km against gamma of every sweep design, the unstable region shaded."""
    fig, ax = new_figure(1, 1, width=7.5, height=5.0)
    for as_printed in (True, False):
        df = _load_sweep(sweep, as_printed)
        for t in sorted(df["type"].unique()):
            d = df[df["type"] == t]
            # Symmetric log scale: alpha_Km spans -1 ... 1e4 rad/s.
            ax.plot(d["gamma"], d["alpha_Km [1/s]"].to_numpy(), "-o" if as_printed else "--s",
                    color=TYPE_COLORS[int(t)], ms=3 if as_printed else 2,
                    lw=1.4 if as_printed else 0.8,
                    label=f"type {int(t)}: {_math_label(d['design'].iloc[0])}")
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhspan(0.0, ax.get_ylim()[1], color="#f4c7c3", alpha=0.35, zorder=0,
               label=r"$\alpha_{Km} > 0$: unstable controller")
    ax.set_xlabel(r"γ (inverse gain of $W_{yBL}$, $W_{yBR}$)")
    ax.set_ylabel(r"$\alpha_{Km}$  (max Re of controller poles)  [1/s]")
    ax.axvline(threshold, color="C3", ls=":", lw=1)
    ax.annotate(f"type 2 threshold γ = {threshold:.1f}", (threshold, 1e-2), fontsize=8,
                color="C3", xytext=(5, 0), textcoords="offset points")
    # Experimental limits of the paper (5 ms: type 4 at 40; 1 ms: type 4 at 10).
    ric = _load_sweep(sweep)
    t4 = ric[ric["type"] == 4]
    for g, mk, lab in ((40.0, "^", "type 4, 5 ms experimental limit (▲)"),
                       (10.0, "v", "type 4, 1 ms experimental limit (△)")):
        ax.plot([g], [_nearest_row(t4, g)["alpha_Km [1/s]"]], mk, color="k", mfc="none",
                ms=8, label=lab)
    ax.legend(fontsize=7.5, loc="upper right")
    return fig


def _fig5_checks(ric: pd.DataFrame, var: pd.DataFrame,
                 threshold: float) -> tuple[dict[str, Any], dict[str, str]]:
    """Obtained values and notes of the Fig. 5 entries."""
    t2, t4 = ric[ric["type"] == 2], ric[ric["type"] == 4]
    t4_stable = t4["alpha_Km [1/s]"].to_numpy() < 0
    below = t2[t2["gamma"] < threshold]["alpha_Km [1/s]"].to_numpy()
    a4_at40 = float(_nearest_row(t4, 40.0)["alpha_Km [1/s]"])
    a2_at95 = float(_nearest_row(t2, 95.0)["alpha_Km [1/s]"])
    v4 = var[var["type"] == 4]
    unstable4 = t4[~t4_stable]["gamma"].to_numpy()
    obtained = {
        "fig5.type2_threshold": threshold,
        "fig5.type2_unstable_below_threshold": bool(below.size > 0 and np.all(below > 0)),
        "fig5.type4_min_stable_gamma": rw.min_stable_level(t4["gamma"].to_numpy(), t4_stable),
        "fig5.type4_alpha_km_larger": bool(a4_at40 > a2_at95),
        "fig5.variant_type4_min_stable_gamma": rw.min_stable_level(
            v4["gamma"].to_numpy(), v4["alpha_Km [1/s]"].to_numpy() < 0),
        "fig5.type4_unstable_grid_designs": int(unstable4.size),
    }
    notes = {
        "fig5.type4_min_stable_gamma":
            f"alpha_Km of type 4 at gamma = {t4['gamma'].min():g}: "
            f"{t4['alpha_Km [1/s]'].iloc[int(np.argmin(t4['gamma'].to_numpy()))]:.4g} 1/s",
        "fig5.type4_alpha_km_larger":
            f"alpha_Km type 4 (gamma≈40, {t4['design'].iloc[0]}) = {a4_at40:.4g}, type 2 "
            f"(gamma≈95, Riccati central) = {a2_at95:.4g}",
        "fig5.type4_unstable_grid_designs":
            f"{t4['design'].iloc[0]}: unstable controllers at gamma = "
            + (", ".join(f"{g:.3g}" for g in sorted(unstable4)) or "none")
            + "; alpha_Km on the grid: "
            + ", ".join(f"{g:.3g}: {a:.3g}" for g, a in zip(
                t4["gamma"], t4["alpha_Km [1/s]"], strict=True)),
        "fig5.variant_type4_min_stable_gamma": f"{v4['design'].iloc[0]}; alpha_Km at gamma = "
            f"{v4['gamma'].min():g}: {v4['alpha_Km [1/s]'].iloc[int(np.argmin(v4['gamma']))]:.4g}",
    }
    return obtained, notes


@target("railway_fig5", inputs=("sweep",))
def fig5(settings: dict[str, Any], sweep: Path) -> TargetResult:
    """alpha_Km vs gamma for types 2 and 4 (Riccati central controller; LMI beside it)."""
    ric = _load_sweep(sweep)
    threshold = _fig5_threshold(settings, ric)
    obtained, notes = _fig5_checks(ric, _load_sweep(sweep, as_printed=False), threshold)
    return TargetResult(pd.read_csv(sweep), plot_fig5(sweep, threshold), obtained, notes,
                        _weights_text(settings))


# ------------------------------------------------------------------ Table 2
@dataclass
class Table2Data:
    """What Table 2 shows and checks (computed by :func:`compute_table2`)."""

    designs: pd.DataFrame                           # one row per design at the Table 2 gamma
    eps: pd.DataFrame                               # the eps study of types 3/4
    levels: dict[tuple[int, str], float]            # optimal level per (type, method)
    stab: dict[tuple[int, str], tuple[float, float]]  # (alpha_Km, alpha_cm) [1/s]
    eps_list: list[float]                           # the eps studied, decreasing
    shape: list[float]                              # y3 noise shape of the variant


def _table2_designs(settings: dict[str, Any], veh: rw.VehicleParameters,
                    store: dict[StoredKey, rw.HinfDesign]) -> tuple[
        pd.DataFrame, dict[tuple[int, str], float], dict[tuple[int, str], tuple[float, float]]]:
    """Every design of types 1-4 at the Table 2 gamma: table rows, levels, stabilities."""
    rows = []
    levels: dict[tuple[int, str], float] = {}
    stab: dict[tuple[int, str], tuple[float, float]] = {}
    for t in (1, 2, 3, 4):
        g = settings["design_gamma"][f"type{t}"]
        for m, d in _stored_designs(store, settings, veh, t, g).items():
            a_km = rw.controller_alpha(d.controller)
            a_cm = rw.spectral_abscissa(rw.closed_loop(veh, d.controller, MEAS[t]))
            levels[(t, m)] = d.gamma_opt
            stab[(t, m)] = (a_km, a_cm)
            rows.append({"part": "Table 2", "type": t, "gamma (Table 2)": g,
                         "design": _design_label(settings, t, m),
                         "as printed": m == _primary(settings, t),
                         "optimal level [-]": d.gamma_opt, "achieved norm [-]": d.gamma_achieved,
                         "alpha_Km [1/s]": a_km, "alpha_cm [1/s]": a_cm,
                         "controller": "stable" if a_km < 0 else "UNSTABLE",
                         "controller states": d.controller.nstates})
    return pd.DataFrame(rows), levels, stab


def _eps_study(settings: dict[str, Any], veh: rw.VehicleParameters, eps_list: list[float],
               levels: dict[tuple[int, str], float]) -> pd.DataFrame:
    """The regularised Riccati variant of types 3/4 at each eps against the as-printed (LMI)
    optimum; a failed synthesis is a row with its status."""
    shape = settings["weights"]["y3_variant"]["shape"]
    eps_rows = []
    for t in (3, 4):
        g = settings["design_gamma"][f"type{t}"]
        lmi_opt = levels.get((t, "lmi"), np.nan)
        for e in eps_list:
            head = {"part": "eps study", "type": t, "gamma (Table 2)": g,
                    "design": f"Riccati, ε = {e:g} on y3 (variant)", "eps": e,
                    "as printed": False}
            try:
                d = rw.design_hinf(veh, t, g, _variant_weights(settings, e), method="riccati",
                                   backoff=settings["backoff"])
            except HinfSynthesisError as exc:  # ill-conditioned as eps -> 0: a data point
                eps_rows.append({**head, "status": f"failed: {exc}"[:300]})
                continue
            eps_rows.append({**head, "status": "ok",
                             "optimal level [-]": d.gamma_opt,
                             "achieved norm [-]": d.gamma_achieved,
                             "level / LMI optimum (as printed)": d.gamma_opt / lmi_opt,
                             "alpha_Km [1/s]": rw.controller_alpha(d.controller),
                             "alpha_cm [1/s]": rw.spectral_abscissa(
                                 rw.closed_loop(veh, d.controller, MEAS[t])),
                             "-eps*shape_x2/sqrt(2) [1/s]": -e * shape[1] / np.sqrt(2)})
    return pd.DataFrame(eps_rows)


def compute_table2(settings: dict[str, Any], designs_file: Path) -> Table2Data:
    """The Table 2 designs (read from the designs step's file) and the eps -> 0 study of
    the regularised variant."""
    veh = _vehicle(settings)
    designs, levels, stab = _table2_designs(settings, veh, load_designs(designs_file))
    eps_list = sorted(settings["weights"]["y3_variant"]["eps_study"], reverse=True)
    return Table2Data(designs, _eps_study(settings, veh, eps_list, levels), levels, stab,
                      eps_list, settings["weights"]["y3_variant"]["shape"])


def _table2_checks(settings: dict[str, Any], entries: dict[str, dict[str, Any]],
                   data: Table2Data) -> tuple[dict[str, Any], dict[str, str]]:
    """Obtained values and notes of the Table 2 entries (eps study at the entries' ``at:``)."""
    levels, stab, eps_df = data.levels, data.stab, data.eps
    p = {t: stab[(t, _primary(settings, t))] for t in (1, 2, 3, 4)}
    obtained: dict[str, Any] = {
        "table2.type1_loop_stable": bool(p[1][1] < 0),
        "table2.type2_loop_stable": bool(p[2][1] < 0),
        "table2.type3_loop_stable": bool(p[3][1] < 0),
        "table2.type4_loop_stable": bool(p[4][1] < 0),
        "table2.type1_controller_stable": bool(p[1][0] < 0),
        "table2.type3_controller_stable": bool(p[3][0] < 0),
        "table2.type4_controller_stable": bool(p[4][0] < 0),
        "table2.type4_alpha_km": float(p[4][0]),
    }
    if "lmi" in settings["methods"]:
        # Same problem for both methods only where y2 carries the printed noise (types 1/2).
        diffs = [abs(levels[(t, "lmi")] / levels[(t, "riccati")] - 1) for t in (1, 2)
                 if (t, "lmi") in levels]
        obtained["table2.lmi_riccati_rel_diff"] = max(diffs) if len(diffs) == 2 else np.nan
    ok = eps_df[eps_df["status"] == "ok"]

    def at_eps(entry_id: str, column: str) -> float:
        """``column`` of the row at the entry's ``at: {eps, type}`` (nan if it failed)."""
        at = entries[entry_id]["at"]
        sel = ok[(ok["type"] == at["type"]) & np.isclose(ok["eps"], at["eps"], rtol=1e-9)]
        return float(sel[column].iloc[0]) if len(sel) else float("nan")

    for key, column in (("eps_type4_level_ratio", "level / LMI optimum (as printed)"),
                        ("eps_type4_alpha_cm", "alpha_cm [1/s]"),
                        ("eps_type4_breakdown_level_ratio", "level / LMI optimum (as printed)")):
        obtained[f"table2.{key}"] = at_eps(f"table2.{key}", column)
    # The smallest eps the Riccati synthesis still solves for type 4.
    obtained["table2.eps_smallest_solved"] = float(ok[ok["type"] == 4].iloc[-1]["eps"])
    eps_txt = "; ".join(
        f"type {int(r['type'])} ε = {r['eps']:g}: " + (
            f"level/LMI {r['level / LMI optimum (as printed)']:.5f}, alpha_cm "
            f"{r['alpha_cm [1/s]']:.3g}, alpha_Km {r['alpha_Km [1/s]']:.3g}"
            if r["status"] == "ok" else str(r["status"])[:160])
        for _, r in eps_df.iterrows())
    notes = {"table2.eps_type4_level_ratio": eps_txt, "table2.eps_type4_alpha_cm": eps_txt,
             "table2.eps_smallest_solved": eps_txt,
             "table2.eps_type4_breakdown_level_ratio": eps_txt,
             "table2.type4_alpha_km": "as printed (LMI): " + ", ".join(
                 f"type {t}: alpha_Km {a:.4g}, alpha_cm {c:.3g}" for t, (a, c) in p.items()),
             "table2.type4_controller_stable": "; ".join(
                 f"type {t} {m}: alpha_Km {a:.4g}" for (t, m), (a, _) in sorted(stab.items()))}
    return obtained, notes


TABLE2_SHOWN = {"alpha_Km [1/s]": r"$\alpha_{Km}$ [1/s]", "alpha_cm [1/s]": r"$\alpha_{cm}$ [1/s]"}


def _table2_axes_table(ax: Any, designs: pd.DataFrame) -> None:
    """The Table 2 designs as a drawn table, unstable controllers in red."""
    ax.axis("off")
    shown = designs.drop(columns=["part", "as printed"]).copy()
    for c in shown.columns:
        if shown[c].dtype.kind == "f":
            shown[c] = shown[c].map(lambda v: f"{v:.5g}")
    tab = ax.table(cellText=[[_math_label(str(v)) for v in row] for row in shown.values],
                   colLabels=[TABLE2_SHOWN.get(c, c) for c in shown.columns],
                   loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.0)
    tab.scale(1.0, 1.3)
    for k, ctrl in enumerate(shown["controller"], start=1):  # flag unstable controllers
        if ctrl == "UNSTABLE":
            for j in range(len(shown.columns)):
                tab[k, j].set_facecolor("#f4c7c3")
    ax.set_title("Table 2 designs (red: unstable controller); types 3/4 as printed = LMI "
                 "(no fictitious noise on $y_3$)", fontsize=9)


def plot_table2(data: Table2Data) -> Any:
    """The Table 2 designs (top) and the eps study (bottom)."""
    fig, (ax, ax2) = new_figure(2, 1, width=11.0, height=7.5,
                                gridspec_kw={"height_ratios": [1.1, 1.0]})
    _table2_axes_table(ax, data.designs)
    eps_df, shape = data.eps, data.shape
    for t, mk in ((3, "o"), (4, "s")):
        e = eps_df[(eps_df["type"] == t) & (eps_df["status"] == "ok")]
        ax2.loglog(e["eps"], e["level / LMI optimum (as printed)"], mk + "-",
                   color=TYPE_COLORS[t], label=f"type {t}: Riccati level / LMI optimum")
        ax2.loglog(e["eps"], -e["alpha_cm [1/s]"], mk + "--", color=TYPE_COLORS[t], mfc="none",
                   label=f"type {t}: " + r"$-\alpha_{cm}$ [1/s]")
    ax2.loglog(data.eps_list, [e * shape[1] / np.sqrt(2) for e in data.eps_list], "k:", lw=1,
               label=r"$\varepsilon\, d_{x_2}/\sqrt{2}$ (pinned pole)")
    ax2.set_xlabel(r"$\varepsilon$ (fictitious noise on $y_3$ = $\varepsilon\cdot$"
                   + str(tuple(shape)) + ")")
    ax2.set_title(r"regularised Riccati variant as $\varepsilon \to 0$ (Table 2 γ)", fontsize=9)
    ax2.legend(fontsize=7)
    return fig


@target("railway_table2", inputs=("designs",), entries=True)
def table2(settings: dict[str, Any], designs: Path,
           entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Table 2 gammas with the synthesis results at those gammas, and the regularised
    Riccati variant of types 3/4 as its fictitious disturbance eps -> 0."""
    data = compute_table2(settings, designs)
    obtained, notes = _table2_checks(settings, entries, data)
    return TargetResult(pd.concat([data.designs, data.eps], ignore_index=True),
                        plot_table2(data), obtained, notes, _weights_text(settings))


# ------------------------------------------------------------------ weight study (beyond)
def _study_variants(settings: dict[str, Any]) -> list[tuple[str, str, rw.Weights, float]]:
    """(factor, value label, weights, back-off): one factor at a time from the baseline.

    The study uses the Riccati central controller, so type 4 is the regularised variant
    (y3 noise ``eps * shape``), not the as-printed LMI design."""
    from dataclasses import replace

    base = _variant_weights(settings)
    st = settings["weight_study"]
    out = [("baseline", "—", base, settings["backoff"])]
    for r in st["roll_factor"]:
        out.append(("roll-weight factor", f"{r:g}", replace(base, roll_factor=r),
                    settings["backoff"]))
    for fb in st["corner_B_hz"]:
        out.append(("corner fB [Hz]", f"{fb:g}",
                    replace(base, corner_hz={**base.corner_hz, "B": fb}), settings["backoff"]))
    for shape in st["W_u_shapes"]:
        out.append(("W_u shape (zero, pole) [Hz]", f"({shape[0]:g}, {shape[1]:g})",
                    replace(base, wu_zero_hz=shape[0], wu_pole_hz=shape[1]),
                    settings["backoff"]))
    for k in st["noise_scale"]:
        out.append(("y3 noise scale", f"{k:g}",
                    replace(base, noise={**base.noise,
                                         "y3": tuple(k * d for d in base.noise["y3"])}),
                    settings["backoff"]))
    for b in st["backoff"]:
        out.append(("back-off", f"{b:g}", base, b))
    return out


@dataclass
class WeightStudy:
    """The thresholds of every weight variant and the ``1/cu`` scaling check."""

    table: pd.DataFrame
    cu_scaling: float       # threshold(cu / 2) / (2 threshold(cu)), exactly 1 in theory
    grid: np.ndarray


def compute_weight_study(settings: dict[str, Any], warm: bool = True) -> WeightStudy:
    """Type-2 threshold and type-4 limit of every variant of ``_study_variants``.

    ``warm``: the designs of one type and weights share a
    :class:`~servorepro.railway.levels.DesignFamily` (levels bracketed from the
    neighbouring designs, reused across back-offs and across variants that give the same
    generalised plant); ``False`` bisects every level from scratch.
    """
    from dataclasses import replace

    veh = _vehicle(settings)
    st = settings["weight_study"]
    grid = grids.geometric(st["grid"])
    target_t2 = settings["design_gamma"]["type2"]
    families: dict[str, rw.DesignFamily] = {}

    def threshold(ctype: int, W: rw.Weights, b: float) -> float:
        fam = None
        if warm:
            fam = families.setdefault(rw.family_key(ctype, W),
                                      rw.DesignFamily(veh, ctype, W, b))
        return rw.design.stability_threshold(veh, ctype, W, grid, b, xtol=st["xtol"],
                                             family=fam)

    variants = _study_variants(settings)
    progress = Progress("railway weight study", len(variants) + 1, log)
    rows = []
    for factor, label, W, b in variants:
        g2, g4 = threshold(2, W, b), threshold(4, W, b)
        rows.append({"factor": factor, "value": label, "backoff": b,
                     "gamma2 threshold (cu fixed)": g2, "gamma4 limit (cu fixed)": g4,
                     "type 4 stable on the whole grid": bool(g4 <= grid.min()),
                     "advantage gamma2/gamma4": g2 / g4,
                     "gamma4 limit (cu recalibrated to type 2 = 95)": target_t2 * g4 / g2})
        progress.advance()
    table = pd.DataFrame(rows)
    # Exact 1/cu scaling, checked once with halved cu.
    base = _variant_weights(settings)
    half = threshold(2, replace(base, wu_gain=base.wu_gain / 2), settings["backoff"])
    progress.advance()
    progress.done()
    return WeightStudy(table, half / (2 * table["gamma2 threshold (cu fixed)"].iloc[0]), grid)


def _study_labels(table: pd.DataFrame) -> list[str]:
    return [f"{f}: {v}" if f != "baseline" else "baseline"
            for f, v in zip(table["factor"], table["value"], strict=True)]


def plot_weight_study(study: WeightStudy, target_t2: float) -> Any:
    """Bars of the type-2 threshold and the recalibrated type-4 limit per variant."""
    table, grid = study.table, study.grid
    fig, (ax1, ax2) = new_figure(1, 2, width=12.0, height=5.2)
    y = np.arange(len(table))
    ax1.barh(y, table["gamma2 threshold (cu fixed)"], color="C3")
    ax1.set_yticks(y, [_math_label(lab) for lab in _study_labels(table)], fontsize=7)
    ax1.invert_yaxis()
    ax1.set_xscale("log")
    ax1.axvline(target_t2, color="k", ls=":", lw=1)
    ax1.set_xlabel("type-2 threshold γ ($c_u$ fixed at the calibrated value)")
    ax2.barh(y, table["gamma4 limit (cu recalibrated to type 2 = 95)"], color="C1")
    ax2.set_yticks(y, [""] * len(y))
    ax2.invert_yaxis()
    ax2.set_xscale("log")
    ax2.axvline(1.0, color="k", ls=":", lw=1)
    ax2.set_xlabel(f"type-4 stability limit γ, $c_u$ recalibrated (type 2 at {target_t2:g})\n"
                   f"(bar at {grid.min():g} = stable on the whole grid)")
    return fig


@target("railway_weight_study")
def weight_study(settings: dict[str, Any]) -> TargetResult:
    """How the type-2 threshold and the type-4 stability limit move with the weights.

    Both thresholds scale exactly as ``1/cu``, so their ratio (the type-4 advantage) does
    not depend on the calibration, and after recalibrating cu so that type 2 stays at 95
    the type-4 limit is ``95 * gamma4 / gamma2``.
    """
    st = settings["weight_study"]
    study = compute_weight_study(settings)
    table, grid = study.table, study.grid
    fig = plot_weight_study(study, settings["design_gamma"]["type2"])
    wu_var = table[(table["factor"] == "W_u shape (zero, pole) [Hz]")]
    obtained = {
        "study.cu_scaling": float(study.cu_scaling),
        "study.min_advantage": float(table["advantage gamma2/gamma4"].min()),
        "study.wu_variant_type4_limit": float(
            wu_var["gamma4 limit (cu recalibrated to type 2 = 95)"].min()),
    }
    notes = {"study.min_advantage": "; ".join(
        f"{lab}: {a:.3g}" for lab, a in zip(_study_labels(table),
                                            table["advantage gamma2/gamma4"], strict=True))}
    params = (f"Riccati central controllers; type 4 = regularised variant (y3 noise ε = "
              f"{settings['weights']['y3_variant']['eps']:g} × "
              f"{settings['weights']['y3_variant']['shape']}); "
              f"one factor at a time from the baseline; grid {grid.min():g}-{grid.max():g} "
              f"({grid.size} pts) + Brent (xtol {st['xtol']:g}); " + _weights_text(settings))
    return TargetResult(table, fig, obtained, notes, params)
