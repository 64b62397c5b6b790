"""Builders of 004 谷藤・永江「鉄道車両のアクティブ制振 … H∞制御則」 (spec 004_railway_hinf.md).

``settings`` is (a part of) the ``railway`` section of ``config/config.yaml``. The models and
solvers live in :mod:`servorepro.railway` and :mod:`servorepro.hinf`; these functions only
assemble tables, figures and the values checked against ``config/reference/railway.yaml``.
Figs 6-8 are measurements in the paper; the builders draw their simulated counterparts.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import railway as rw
from ..figures import new_figure
from ..fileio import InputError, atomic_path
from ..hinf import HinfSynthesisError
from ..progress import Progress
from ..railway.design import controller_instability_threshold
from ..railway.store import DesignKey as StoredKey
from ..railway.store import load_designs, save_designs
from ..registry import TargetResult, step, target

log = logging.getLogger(__name__)
MEAS = {1: "y2", 2: "y2", 3: "y3", 4: "y3"}
TYPE_COLORS = {1: "C0", 2: "C3", 3: "C2", 4: "C1"}
METHOD_STYLE = {"riccati": "-", "lmi": "--"}
SAMPLED_STYLE = "-."  # Riccati controller in the sampled-data loop


# ------------------------------------------------------------------ settings helpers
def _vehicle(settings: dict[str, Any]) -> rw.VehicleParameters:
    return rw.VehicleParameters(**settings["vehicle"])


def _weights(settings: dict[str, Any]) -> rw.Weights:
    return rw.Weights.from_config(settings["weights"])


def _variant_weights(settings: dict[str, Any], eps: float | None = None) -> rw.Weights:
    """The regularised Riccati variant of types 3/4 (an assumption, not the paper's
    design): fictitious disturbance ``d = eps * shape`` on y3 (default ``eps`` from config)."""
    from dataclasses import replace

    base = _weights(settings)
    v = settings["weights"]["y3_variant"]
    e = float(v["eps"] if eps is None else eps)
    return replace(base, noise={**base.noise, "y3": tuple(e * x for x in v["shape"])})


def _primary(settings: dict[str, Any], ctype: int) -> str:
    """The as-printed design of ``ctype``: the Riccati central controller where y carries
    the printed fictitious disturbance (types 1/2, eq 9), the LMI where it carries none
    (types 3/4: ``D21 = 0``, which the Riccati synthesis cannot take)."""
    return "riccati" if _weights(settings).has_noise(MEAS[ctype]) else "lmi"


def _weights_for(settings: dict[str, Any], ctype: int, method: str) -> rw.Weights:
    """Weights of a design: as printed, except the Riccati design of a type without
    fictitious disturbance, which gets the regularised variant."""
    W = _weights(settings)
    if method == "riccati" and not W.has_noise(MEAS[ctype]):
        return _variant_weights(settings)
    return W


def _design_label(settings: dict[str, Any], ctype: int, method: str) -> str:
    if method == "lmi":
        return "LMI, as printed" if _primary(settings, ctype) == "lmi" else "LMI"
    if _primary(settings, ctype) == "riccati":
        return "Riccati (central)"
    return f"Riccati, ε = {settings['weights']['y3_variant']['eps']:g} on y3 (variant)"


def _freq(settings: dict[str, Any]) -> np.ndarray:
    f = settings["frequency_hz"]
    return np.geomspace(f["min"], f["max"], f["num"])


def _weights_text(settings: dict[str, Any]) -> str:
    w = settings["weights"]
    wu = w["W_u"]
    return (f"W_yL = (1/γ)·wc/(s+wc), fA = {w['corner_hz']['A']:g} Hz, "
            f"fB = {w['corner_hz']['B']:g} Hz; W_yR = {w['roll_factor']:g}·W_yL; "
            f"W_yT = {w['bogie']:g}; W_u = {wu['gain']:.4g}·((s+2π·{wu['zero_hz']:g})/"
            f"(s+2π·{wu['pole_hz']:g}))^{wu['order']}; d(y2) = {w['noise']['y2']}, "
            f"d(y3) = {w['noise']['y3'] or 'none (as printed)'}; back-off "
            f"{settings['backoff']:g}")


def _sampling_variants(sampling: dict[str, Any]) -> list[tuple[float, str, bool]]:
    return [(ts, m, d) for ts in sampling["periods_ms"] for m in sampling["methods"]
            for d in sampling["delays"]]


def _variant_column(ts_ms: float, method: str, delay: bool) -> str:
    return f"rho_{ts_ms:g}ms_{method}{'_delay' if delay else ''}"


def _db(x: np.ndarray) -> np.ndarray:
    return 20 * np.log10(x)


def _math_label(text: str) -> str:
    """``text`` (a label or cell from the data) with its symbols in mathtext, for drawing
    only: ``W_yBL`` -> $W_{yBL}$, ``y3`` -> $y_3$, ``x2_ddot`` -> $\\ddot{x}_2$, ``fB`` ->
    $f_B$."""
    for pattern, math in ((r"\bW_(y[A-Z]+|u)\b", r"$W_{\1}$"), (r"\by([0-9])\b", r"$y_\1$"),
                          (r"\bx([0-9])_ddot\b", r"$\\ddot{x}_\1$"),
                          (r"\bphi_ddot\b", r"$\\ddot{\\varphi}$"), (r"\bfB\b", r"$f_B$")):
        text = re.sub(pattern, math, text)
    return text


# ------------------------------------------------------------------ Table 1
@target("railway_table1")
def table1(settings: dict[str, Any]) -> TargetResult:
    """Table 1 as used, with the plant of eq (5) and its cross-check."""
    veh = _vehicle(settings)
    W = _weights(settings)
    rows = []
    for n, t in rw.CONTROLLER_TYPES.items():
        gp = rw.generalized_plant(veh, n, 50.0, W)
        rows.append({
            "type": n, "measured": " ".join(t.outputs),
            "body weights": f"W_y{t.shape}L, W_y{t.shape}R = {W.roll_factor:g}·W_y{t.shape}L",
            "corner [Hz]": W.corner_hz[t.shape],
            "bogie weight": f"W_yT = {W.bogie:g}" if t.measured == "y3" else "",
            "control weight": "W_u",
            "fictitious noise d": ", ".join(f"{d:g}" for d in W.noise[t.measured])
            or "none (as printed)",
            "generalised plant states": gp.system.nstates,
            "w inputs (x_R' + noise)": gp.system.ninputs - 1,
            "z outputs": gp.system.noutputs - gp.nmeas,
        })
    table = pd.DataFrame(rows)
    ss = rw.state_space_plant(veh)
    modes = rw.open_loop_modes(veh)
    osc = [m for m in modes if abs(m.pole.imag) > 0]
    f = _freq(settings)
    # Independent check: the second-order model in displacement form.
    H_ss = rw.frequency_response(ss, f)
    H_2nd = rw.frequency_response(rw.second_order_model(veh), f)
    i2 = rw.STATE_NAMES.index("x2_dot")
    err_w = np.max(np.abs(H_ss[i2, 0] - H_2nd[1, 0]) / np.abs(H_2nd[1, 0]))
    err_u = np.max(np.abs(H_ss[i2, 1] - H_2nd[1, 1] / veh.As) / np.abs(H_2nd[1, 1] / veh.As))
    poles_ss = np.sort_complex(np.linalg.eigvals(ss.A))
    poles_2nd = np.sort_complex(np.linalg.eigvals(rw.second_order_model(veh).A))
    pole_err = np.max(np.abs(poles_ss - poles_2nd)) / np.max(np.abs(poles_2nd))
    A = np.asarray(ss.A)
    obtained = {
        "table1.type3_measured": " ".join(rw.controller_type(3).outputs),
        "table1.type2_shape": rw.controller_type(2).shape,
        "plant.a21": A[1, 0], "plant.a22": A[1, 1], "plant.a43": A[3, 2],
        "plant.a46": A[3, 5], "plant.a65": A[5, 4], "plant.a66": A[5, 5],
        "plant.b01_2": float(ss.B[1, 0]), "plant.b02_6": float(ss.B[5, 1]),
        "plant.f1_hz": osc[0].frequency_hz, "plant.zeta1": osc[0].damping,
        "plant.f2_hz": osc[1].frequency_hz,
        "plant.second_order_rel_error": float(max(err_w, err_u, pole_err)),
    }
    notes = {"plant.f1_hz": f"lower sway, x2/phi = {osc[0].x2_over_phi.real:.3f} m/rad",
             "plant.second_order_rel_error":
                 f"w->x2' vs x_R->x2 {err_w:.2e}, u->x2' vs (p_v->x2)/A_s {err_u:.2e}, "
                 f"poles {pole_err:.2e}"}
    params = ("vehicle as printed (section 2.2); " + _weights_text(settings)
              + f"; open-loop modes {', '.join(f'{m.frequency_hz:.2f} Hz' for m in osc)}")
    return TargetResult(table, plot_table1(table), obtained, notes, params)


def plot_table1(table: pd.DataFrame) -> Any:
    """The design columns of Table 1 as a drawn table."""
    fig, ax = new_figure(1, 1, width=10.0, height=3.2)
    ax.axis("off")
    shown = table[["type", "measured", "body weights", "corner [Hz]", "bogie weight",
                   "control weight", "fictitious noise d", "generalised plant states"]]
    tab = ax.table(cellText=[[_math_label(str(v)) for v in row] for row in shown.values],
                   colLabels=list(shown.columns), loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.5)
    tab.scale(1.0, 1.5)
    return fig


# ------------------------------------------------------------------ Fig. 4
@target("railway_fig4")
def fig4(settings: dict[str, Any]) -> TargetResult:
    """Weight magnitudes at gamma = 50 with the uncontrolled body-lateral acceleration."""
    veh = _vehicle(settings)
    W = _weights(settings)
    gamma = settings["fig4"]["gamma"]
    f = np.geomspace(0.1, 100.0, 600)
    w_AL = rw.weights.magnitude(W.body_lateral("A", gamma), f)
    w_BL = rw.weights.magnitude(W.body_lateral("B", gamma), f)
    w_u = rw.weights.magnitude(W.control(), f)
    ol = rw.frequency_response(rw.open_loop(veh), f)
    # x2''/x_R = (x2''/x_R') * j w.
    acc = np.abs(ol[rw.STATE_NAMES.index("x2_ddot"), 0]) * 2 * np.pi * f
    table = pd.DataFrame({"f [Hz]": f, "|W_yAL| [-]": w_AL, "|W_yBL| [-]": w_BL,
                          "|W_yT| [-]": W.bogie, "|W_u| [-]": w_u,
                          "|x2''/x_R| uncontrolled [1/s^2]": acc, "gamma [-]": gamma})
    fig, ax = new_figure(1, 1, width=7.5, height=5.0)
    ax.loglog(f, w_AL, "C0", label=r"$W_{yAL}$" + f" (γ = {gamma:g})")
    ax.loglog(f, w_BL, "C3", label=r"$W_{yBL}$" + f" (γ = {gamma:g})")
    ax.loglog(f, w_u, "C2", label=r"$W_u$")
    ax.loglog(f, np.full_like(f, W.bogie), "C7", ls=":", label=r"$W_{yT}$")
    ax.set_xlabel("Frequency (Hz)")
    ax.set_ylabel("Gain of weighting function")
    ax2 = ax.twinx()
    ax2.loglog(f, acc, "k--", lw=1, label=r"$|\ddot{x}_2/x_R|$ uncontrolled (right axis)")
    ax2.set_ylabel(r"$|\ddot{x}_2/x_R|$  (1/s²)")
    ax2.grid(False)
    lines = ax.get_lines() + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="lower left")
    k1 = np.argmax(acc * (f < 5))
    obtained = {"fig4.w_bl_dc": float(abs(W.body_lateral("B", gamma)(0.0))),
                "fig4.acc_peak_hz": float(f[k1]),
                "fig4.w_u_dc_over_hf": float(w_u[0] / w_u[-1])}
    return TargetResult(table, fig, obtained, {}, _weights_text(settings))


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
    gammas = np.geomspace(gs["min"], gs["max"], gs["num"])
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


def _load_sweep(path: Path, as_printed: bool = True) -> pd.DataFrame:
    """The successful designs of the sweep: as printed (default) or the other method."""
    df = pd.read_csv(path)
    return df[(df["as_printed"].astype(bool) == as_printed) & (df["status"] == "ok")]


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
    """Calibration: the type-2 threshold by Brent's method between the grid points."""
    t2 = ric[ric["type"] == 2]
    g_grid = _threshold_from_grid(t2["gamma"].to_numpy(), t2["alpha_Km [1/s]"].to_numpy())
    hi = float(t2["gamma"][t2["gamma"] > g_grid].min())
    return controller_instability_threshold(_vehicle(settings), 2, _weights(settings), g_grid,
                                            hi, backoff=settings["backoff"], xtol=1e-4)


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
            + ", ".join(f"{g:.3g}" for g in sorted(unstable4)) + "; alpha_Km on the grid: "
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


# ------------------------------------------------------------------ designs at fixed gamma
def _designs(settings: dict[str, Any], veh: rw.VehicleParameters, ctype: int,
             gamma: float) -> dict[str, rw.HinfDesign]:
    """The as-printed design (first) and every other configured method at one gamma."""
    out = {}
    prim = _primary(settings, ctype)
    for m in dict.fromkeys([prim, *settings["methods"]]):
        try:
            out[m] = rw.design_hinf(veh, ctype, gamma, _weights_for(settings, ctype, m),
                                    method=m, backoff=settings["backoff"])
        except HinfSynthesisError:
            if m == prim:  # the as-printed design: its failure is an error
                raise
            log.warning("%s synthesis failed for type %d at gamma %g", m, ctype, gamma)
    return out


#: LMI backend of the second certified controller at the mass designs (Figs 9/10): the
#: same problem and level, another near-optimal controller.
ALTERNATIVE_BACKEND = "direct"


def design_requests(settings: dict[str, Any]) -> list[tuple[int, float, rw.VehicleParameters]]:
    """Every fixed-gamma design the figures use, as ``(type, gamma, vehicle)``: types 1-4
    at their Table 2 gamma, the Fig. 7 type at both periods' gamma, the mass-study type at
    its gamma for the nominal vehicle and every design mass (duplicates removed)."""
    veh = _vehicle(settings)
    f7, ms = settings["sampling"]["fig7"], settings["mass"]
    req = [(t, float(settings["design_gamma"][f"type{t}"]), veh) for t in (1, 2, 3, 4)]
    req += [(f7["type"], float(f7[k]), veh) for k in ("gamma_5ms", "gamma_1ms")]
    req.append((ms["type"], float(ms["gamma"]), veh))
    req += [(ms["type"], float(ms["gamma"]), veh.with_body_mass(m2, ms["roll_inertia"]))
            for m2 in ms["design_m2"]]
    return list(dict.fromkeys(req))


def _alternative_designs(settings: dict[str, Any]) -> dict[StoredKey, rw.HinfDesign]:
    """The LMI designs of the mass study by :data:`ALTERNATIVE_BACKEND` (a failure is
    logged and left out)."""
    ms = settings["mass"]
    if "lmi" not in settings["methods"]:
        return {}
    veh = _vehicle(settings)
    out = {}
    vehicles = [veh, *(veh.with_body_mass(m2, ms["roll_inertia"]) for m2 in ms["design_m2"])]
    for v in dict.fromkeys(vehicles):
        m2 = v.m2
        key = StoredKey(ms["type"], float(ms["gamma"]), v, "lmi", ALTERNATIVE_BACKEND)
        try:
            out[key] = rw.design_hinf(v, ms["type"], ms["gamma"],
                                      _weights_for(settings, ms["type"], "lmi"), method="lmi",
                                      backoff=settings["backoff"],
                                      lmi_backend=ALTERNATIVE_BACKEND)
        except HinfSynthesisError as exc:
            log.warning("LMI (%s) failed for the %g kg design: %s", ALTERNATIVE_BACKEND, m2,
                        exc)
    return out


@step("railway_designs")
def designs_step(settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """Every fixed-gamma design of :func:`design_requests` by every configured method, and
    the second certified LMI controller of the mass designs, written exactly."""
    store: dict[StoredKey, rw.HinfDesign] = {}
    requests = design_requests(settings)
    progress = Progress("railway designs", len(requests) + 1, log)
    for t, g, v in requests:
        for m, d in _designs(settings, v, t, g).items():
            store[StoredKey(t, g, v, m)] = d
            # Wall-clock time goes to the log (and the benchmarks), never into a result
            # file: reruns must give byte-identical outputs.
            log.info("type %d gamma %g m2 %g %s: synthesis %.3f s", t, g, v.m2, m,
                     sum(d.timings.values()))
        progress.advance()
    store.update(_alternative_designs(settings))
    progress.advance()
    progress.done()
    with atomic_path(outputs["sweep"]) as tmp:
        save_designs(tmp, store)


def _stored_designs(store: dict[StoredKey, rw.HinfDesign], settings: dict[str, Any],
                    vehicle: rw.VehicleParameters, ctype: int, gamma: float,
                    backend: str = "cvxpy") -> dict[str, rw.HinfDesign]:
    """The designs of :func:`_designs` read from the designs step's ``store``."""
    out = {}
    prim = _primary(settings, ctype)
    for m in dict.fromkeys([prim, *settings["methods"]]):
        key = StoredKey(ctype, float(gamma), vehicle, m, backend)
        if key in store:
            out[m] = store[key]
        elif m == prim and backend == "cvxpy":
            raise InputError(f"the designs file has no as-printed design of type {ctype} at "
                             f"gamma {gamma:g} for m2 = {vehicle.m2:g} kg ({m}): rebuild the "
                             "railway_designs step")
    return out


def _reference_variant(settings: dict[str, Any]) -> tuple[str, bool]:
    """The discretisation drawn and checked (``sampling.reference``)."""
    ref = settings["sampling"]["reference"]
    return ref["method"], bool(ref["delay"])


def _variant_text(method: str, delay: bool) -> str:
    return f"{method.capitalize()}{' + one-sample delay' if delay else ''}"


def _sampled_loop(vehicle: rw.VehicleParameters, K: Any, measured: str, ts_ms: float,
                  method: str, delay: bool, f: np.ndarray) -> rw.SampledLoop:
    """``K`` discretised at ``ts_ms`` [ms] and closed around the sampled vehicle."""
    return rw.sampled_loop(vehicle, rw.discretize(K, ts_ms * 1e-3, method, delay), measured, f)


def _loop_styles(sampled_label: str) -> dict[str, dict[str, Any]]:
    styles = {"uncontrolled": {"ls": ":", "color": "k"},
              "Riccati, continuous K (types 1/2: central, as printed; 3/4: ε-variant)":
                  {"ls": METHOD_STYLE["riccati"], "color": "0.3"},
              "LMI, continuous K (types 3/4: as printed)":
                  {"ls": METHOD_STYLE["lmi"], "color": "0.3"}}
    styles[sampled_label] = {"ls": SAMPLED_STYLE, "color": "0.3", "lw": 1.4}
    return styles


def _style_legend(ax: Any, colors: dict[str, str], styles: dict[str, dict[str, Any]],
                  extra: list[str], ncol: int = 2, bbox_y: float = -0.22) -> None:
    """Legend below ``ax``: one entry per colour, one per line style, then text lines."""
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=c, lw=2.5) for c in colors.values()]
    handles += [Line2D([], [], **kw) for kw in styles.values()]
    handles += [Line2D([], [], ls="none") for _ in extra]
    labels = list(colors) + list(styles) + extra
    ax.legend(handles, labels, fontsize=7, loc="upper center", ncol=ncol,
              bbox_to_anchor=(0.5, bbox_y), frameon=False)


# ------------------------------------------------------------------ Fig. 6
@dataclass
class Fig6Curve:
    """The continuous closed loop of one design at its Table 2 gamma."""

    ctype: int
    method: str
    gamma: float
    as_printed: bool
    x2: np.ndarray                # |x2/x_R| [-]
    alpha_km: float               # max Re of the controller poles [1/s]


@dataclass
class Fig6Data:
    """What Fig. 6 draws and checks (computed by :func:`compute_fig6`)."""

    f: np.ndarray                 # frequency grid [Hz]
    band: tuple[float, float]     # mid band [Hz]
    ts_ms: float                  # sampling period of the sampled loops [ms]
    loop_name: str                # the sampled-data variant, as text
    uncontrolled: np.ndarray      # |x2/x_R| of the open loop
    curves: list[Fig6Curve]
    sampled: dict[int, rw.SampledLoop]    # as-printed design of each type, sampled
    mid: dict[tuple[int, str], float]     # band mean [dB] per (type, method)
    table: pd.DataFrame


def compute_fig6(settings: dict[str, Any], designs: Path) -> Fig6Data:
    """Continuous loops of every design of types 1-4 at the Table 2 gamma and the
    as-printed designs in the sampled-data loop."""
    veh = _vehicle(settings)
    f = _freq(settings)
    band = tuple(settings["fig6"]["mid_band_hz"])
    ts = settings["fig6"]["sampling_ms"]
    method, delay = _reference_variant(settings)
    loop_name = f"sampled {ts:g} ms, {_variant_text(method, delay)}"
    ol = rw.displacement_responses(rw.open_loop(veh), f)["x2"]
    rows = [{"f [Hz]": fi, "controller": "uncontrolled", "method": "", "gamma": np.nan,
             "loop": "open", "|x2/x_R| [-]": v} for fi, v in zip(f, ol, strict=True)]
    curves: list[Fig6Curve] = []
    sampled: dict[int, rw.SampledLoop] = {}
    store = load_designs(designs)
    for t in (1, 2, 3, 4):
        g = settings["design_gamma"][f"type{t}"]
        for m, d in _stored_designs(store, settings, veh, t, g).items():
            cl = rw.closed_loop(veh, d.controller, MEAS[t])
            c = Fig6Curve(t, m, g, m == _primary(settings, t),
                          rw.displacement_responses(cl, f)["x2"],
                          rw.controller_alpha(d.controller))
            curves.append(c)
            head = {"controller": f"type {t}", "method": m, "gamma": g}
            rows += [{"f [Hz]": fi, **head, "loop": "continuous", "|x2/x_R| [-]": v,
                      "controller stable": bool(c.alpha_km < 0)}
                     for fi, v in zip(f, c.x2, strict=True)]
            if not c.as_printed:
                continue
            sl = _sampled_loop(veh, d.controller, MEAS[t], ts, method, delay, f)
            sampled[t] = sl
            if sl.stable:
                rows += [{"f [Hz]": fi, **head, "loop": loop_name, "spectral radius": sl.rho,
                          "|x2/x_R| [-]": v, "controller stable": bool(c.alpha_km < 0)}
                         for fi, v in zip(f, sl.x2, strict=True)]
    mid = {(c.ctype, c.method): rw.band_mean_db(f, c.x2, band) for c in curves}
    return Fig6Data(f, band, ts, loop_name, ol, curves, sampled, mid, pd.DataFrame(rows))


def plot_fig6(data: Fig6Data) -> Any:
    """|x2/x_R| of (a) types 1/2 and (b) types 3/4 against the uncontrolled vehicle."""
    f = data.f
    fig, axes = new_figure(1, 2, width=11.0, height=6.4, sharey=True)
    for ax, pair, label in zip(axes, ((1, 2), (3, 4)), ("(a) Type 1 and 2", "(b) Type 3 and 4"),
                               strict=True):
        ax.loglog(f, data.uncontrolled, "k:")
        colors = {}
        unstable_k: list[str] = []  # designs with an unstable controller (marked ×)
        for c in (c for c in data.curves if c.ctype in pair):
            color = TYPE_COLORS[c.ctype]
            colors[f"type {c.ctype}, γ = {c.gamma:g}"] = color
            ax.loglog(f, c.x2, METHOD_STYLE[c.method], color=color)
            if c.alpha_km >= 0:  # a stable loop around an unstable controller: say so
                unstable_k.append(f"type {c.ctype} {c.method}: UNSTABLE controller "
                                  rf"($\alpha_{{Km}}$ = {c.alpha_km:+.4g} 1/s), loop stable")
                k = int(np.argmax(c.x2))
                ax.plot([f[k]], [c.x2[k]], "x", color=color, ms=9, mew=2)
            if c.as_printed and data.sampled[c.ctype].stable:
                ax.loglog(f, data.sampled[c.ctype].x2, SAMPLED_STYLE, color=color, lw=1.4)
        ax.axvspan(*data.band, color="0.9", zorder=0)
        ax.set_xlabel("Frequency (Hz)")
        ax.set_title(label, fontsize=9)
        ax.set_xlim(f[0], f[-1])
        unstable = [f"type {t} {data.ts_ms:g} ms sampled: UNSTABLE "
                    f"(ρ = {data.sampled[t].rho:.3g}), not drawn"
                    for t in pair if not data.sampled[t].stable]
        unstable += [f"× {u}" for u in unstable_k]
        _style_legend(ax, colors, _loop_styles(f"as-printed design, {data.loop_name}"),
                      unstable, bbox_y=-0.14)
    axes[0].set_ylabel(r"$|x_2/x_R|$  (simulated counterpart)")
    return fig


def _fig6_checks(settings: dict[str, Any], data: Fig6Data) -> tuple[dict[str, Any],
                                                                    dict[str, str]]:
    """Obtained values and notes of the Fig. 6 entries."""
    mid, sampled, loop_name = data.mid, data.sampled, data.loop_name
    p = {t: mid[(t, _primary(settings, t))] for t in (1, 2, 3, 4)}
    smid = {t: sl.band_mean_db(data.band) for t, sl in sampled.items()}
    obtained = {
        "fig6.type2_minus_type1_mid_db": p[2] - p[1],
        "fig6.type4_minus_type3_mid_db": p[4] - p[3],
        # Headline (abstract, 4.1.2 end): adding the bogie acceleration (1 -> 3, 2 -> 4)
        # improves damping: the worse of the two band-mean changes.
        "fig6.bogie_observation_improves_damping": max(p[3] - p[1], p[4] - p[2]),
        "fig6.variant_bogie_observation_db": max(mid[(3, "riccati")] - p[1],
                                                 mid[(4, "riccati")] - p[2]),
        "fig6.variant_type4_minus_type3_mid_db": mid[(4, "riccati")] - mid[(3, "riccati")],
        "fig6.sampled_type2_minus_type1_mid_db": smid[2] - smid[1],
        "fig6.sampled_type4_minus_type3_mid_db": smid[4] - smid[3],
        "fig6.sampled_all_stable": bool(all(sl.stable for sl in sampled.values())),
    }
    cont_txt = "band means [dB]: " + ", ".join(f"type {t} {m}: {v:.2f}"
                                               for (t, m), v in sorted(mid.items()))
    samp_txt = (f"{loop_name}, band means [dB] (nan: unstable loop, no steady state): "
                + ", ".join(f"type {t}: {v:.2f}" for t, v in sorted(smid.items())))
    notes = {k: cont_txt for k in ("fig6.type2_minus_type1_mid_db",
                                   "fig6.type4_minus_type3_mid_db",
                                   "fig6.variant_type4_minus_type3_mid_db")}
    notes["fig6.bogie_observation_improves_damping"] = (
        f"as printed: type 3 − type 1 = {p[3] - p[1]:+.2f} dB, type 4 − type 2 = "
        f"{p[4] - p[2]:+.2f} dB; " + cont_txt)
    notes["fig6.variant_bogie_observation_db"] = (
        f"ε-variant Riccati for 3/4: type 3 − type 1 = {mid[(3, 'riccati')] - p[1]:+.2f} dB, "
        f"type 4 − type 2 = {mid[(4, 'riccati')] - p[2]:+.2f} dB")
    notes.update({k: samp_txt for k in ("fig6.sampled_type2_minus_type1_mid_db",
                                        "fig6.sampled_type4_minus_type3_mid_db")})
    notes["fig6.sampled_all_stable"] = f"{loop_name}, spectral radius: " + "; ".join(
        f"type {t}: {sl.describe()}" for t, sl in sorted(sampled.items()))
    return obtained, notes


@target("railway_fig6", inputs=("designs",))
def fig6(settings: dict[str, Any], designs: Path) -> TargetResult:
    """|x2/x_R| of types 1-4 at their Table 2 gamma vs uncontrolled: continuous controllers
    and the Riccati controllers discretised at the experiment's sampling period."""
    data = compute_fig6(settings, designs)
    obtained, notes = _fig6_checks(settings, data)
    band = data.band
    params = (f"Table 2 γ; mid band {band[0]:g}-{band[1]:g} Hz shaded; continuous "
              f"controllers and the Riccati controllers {data.loop_name} (ZOH plant, "
              "stability by spectral radius, response: fundamental component); "
              + _weights_text(settings))
    return TargetResult(data.table, plot_fig6(data), obtained, notes, params)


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
    r = settings["mass"]["ratio"]
    return np.geomspace(r["min"], r["max"], r["num"])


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


@dataclass
class Fig9Data:
    """What Fig. 9 draws and checks (computed by :func:`compute_fig9`)."""

    ratios: np.ndarray            # mass ratio grid [-]
    primary: str                  # the as-printed method
    curves: list[Fig9Curve]
    pinned_pole: float | None     # -d_x2/sqrt(2) of the eps-variant [1/s], if it is drawn


def compute_fig9(settings: dict[str, Any], designs: Path) -> Fig9Data:
    """alpha_cm over the mass-ratio grid and the stability ranges of every mass design."""
    veh = _vehicle(settings)
    ms = settings["mass"]
    t = ms["type"]
    ratios = _ratio_grid(settings)
    other = "scaled" if ms["roll_inertia"] == "fixed" else "fixed"
    curves = []
    for k, (m_design, by_method) in enumerate(_mass_designs(settings,
                                                            load_designs(designs)).items()):
        dv = veh.with_body_mass(m_design, ms["roll_inertia"])
        for m, d in by_method.items():
            K = d.controller
            curves.append(Fig9Curve(
                m_design, m, _design_label(settings, t, m), f"C{k}",
                rw.mass_sweep(dv, K, MEAS[t], ratios, ms["roll_inertia"]),
                rw.stability_range(dv, K, MEAS[t], ms["roll_inertia"], **ms["range_search"]),
                rw.stability_range(dv, K, MEAS[t], other, **ms["range_search"])))
    prim = _primary(settings, t)
    var = next((m for m in settings["methods"] if m != prim), None)
    pinned = None
    if "lmi" in (prim, var) and var is not None:
        y3v = settings["weights"]["y3_variant"]
        pinned = -y3v["eps"] * y3v["shape"][1] / np.sqrt(2)
    return Fig9Data(ratios, prim, curves, pinned)


def fig9_table(data: Fig9Data) -> pd.DataFrame:
    """One row per design and mass ratio."""
    return pd.DataFrame([{"design m2 [kg]": c.design_m2, "method": c.method, "design": c.label,
                          "mass ratio [-]": r, "plant m2 [kg]": r * c.design_m2,
                          "alpha_cm [1/s]": a}
                         for c in data.curves for r, a in zip(data.ratios, c.alpha, strict=True)])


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
    return obtained, {k: txt for k in obtained}


@target("railway_fig9", inputs=("designs",))
def fig9(settings: dict[str, Any], designs: Path) -> TargetResult:
    """alpha_cm vs mass ratio for the 30.2 and 50.2 kg designs (type 4, gamma = 10)."""
    ms = settings["mass"]
    data = compute_fig9(settings, designs)
    obtained, notes = _fig9_checks(settings, data)
    params = (f"type {ms['type']}, γ = {ms['gamma']:g}; roll inertia {ms['roll_inertia']}; "
              + _weights_text(settings))
    return TargetResult(fig9_table(data), plot_fig9(data), obtained, notes, params)


# ------------------------------------------------------------------ Fig. 10 (LQG)
@target("railway_fig10", inputs=("designs",))
def fig10(settings: dict[str, Any], designs: Path) -> TargetResult:
    """alpha_cm (alpha_max) vs mass ratio for the own LQG controller, with H-infinity type 4."""
    veh = _vehicle(settings)
    ms = settings["mass"]
    lq = settings["lqg"]
    tuning = rw.LQGTuning(lq["rho"], lq["roll_factor"], lq["w_intensity"],
                          tuple(lq["v_intensity"]))
    K = rw.lqg_controller(veh, lq["measured"], tuning)
    ratios = _ratio_grid(settings)
    alpha = rw.mass_sweep(veh, K, lq["measured"], ratios, ms["roll_inertia"])
    lo, hi = rw.stability_range(veh, K, lq["measured"], ms["roll_inertia"],
                                **ms["range_search"])
    prim_h = _primary(settings, ms["type"])
    hinf = _stored_designs(load_designs(designs), settings, veh, ms["type"],
                           ms["gamma"])[prim_h]
    alpha_h = rw.mass_sweep(veh, hinf.controller, MEAS[ms["type"]], ratios, ms["roll_inertia"])
    lo_h, hi_h = rw.stability_range(veh, hinf.controller, MEAS[ms["type"]], ms["roll_inertia"],
                                    **ms["range_search"])
    fig, ax = new_figure(1, 1, width=7.5, height=5.0)
    ax.plot(ratios * 100, alpha, "C4-",
            label=f"LQG ({_math_label(lq['measured'])}, own tuning)")
    ax.plot(ratios * 100, np.clip(alpha_h, -1e6, 1e6), "C1--", lw=1,
            label=f"H∞ type {ms['type']}, γ = {ms['gamma']:g} (Fig. 9, "
                  f"{_math_label(_design_label(settings, ms['type'], prim_h))})")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_xlabel("Mass ratio (controlled body mass / design mass)  (%)")
    ax.set_ylabel(r"$\alpha_\mathrm{max}$  (max Re of closed-loop poles)  [1/s]")
    ax.legend(fontsize=8)
    lo_c, hi_c = settings["fig9"]["flat_range"]
    sel = (ratios >= lo_c) & (ratios <= hi_c)
    best = float(ratios[sel][np.argmin(alpha[sel])])
    spread = float((alpha[sel].max() - alpha[sel].min()) / abs(np.median(alpha[sel])))
    obtained = {
        "fig10.best_ratio": best,
        "fig10.decrease_worse_than_increase": bool(
            np.interp(lo_c, ratios, alpha) > np.interp(hi_c, ratios, alpha)),
        # The lower limits coincide (structural, see fig9): compare them to 1e-6.
        "fig10.lqg_range_narrower_than_hinf": bool(lo >= lo_h * (1 - 1e-6) and hi < hi_h),
        "fig10.lower_limit_ratio": lo,
    }
    notes = {"fig10.best_ratio": f"alpha on [{lo_c:g}, {hi_c:g}]: {alpha[sel].min():.4g} … "
                                 f"{alpha[sel].max():.4g} 1/s (relative spread {spread:.3g})",
             "fig10.lqg_range_narrower_than_hinf":
                 f"LQG stable for mass ratio {lo:.3f} … {hi:.3f}; H∞ {lo_h:.3f} … {hi_h:.3f}"}
    table = pd.DataFrame({"mass ratio [-]": ratios, "alpha_max LQG [1/s]": alpha,
                          "alpha_cm Hinf type4 [1/s]": alpha_h})
    params = (f"LQG: cost ∫(ẍ2² + ({lq['roll_factor']:g}·φ̈)² + {lq['rho']:g}·u²)dt, "
              f"W = {lq['w_intensity']:g} on x_R', V = {lq['v_intensity']}; design m2 = "
              f"{veh.m2:g} kg; roll inertia {ms['roll_inertia']}")
    return TargetResult(table, fig, obtained, notes, params)


# ------------------------------------------------------------------ Fig. 7 (sampling)
def _zero_rows(K: Any, ctype: int, gamma: float, measured: str, ts_ms: float, method: str,
               delay: bool) -> list[dict[str, Any]]:
    """Per channel: the real zero of the discretised controller nearest to z = 1."""
    Ts = ts_ms * 1e-3
    rows = []
    for cz in rw.channel_zeros(rw.discretize(K, Ts, method, delay)):
        z = cz.nearest_real_zero
        s_eq = rw.tustin_to_s(z, Ts) if method == "tustin" else np.log(z + 0j) / Ts
        rows.append({"part": "controller zeros", "type": ctype, "gamma": gamma,
                     "Ts [ms]": ts_ms, "method": method, "delay": delay,
                     "channel": rw.MEASUREMENTS[measured][cz.channel],
                     "nearest real zero z": z, "zero distance |1 - z|": cz.zero_distance,
                     "equivalent s [1/s]": float(np.real(s_eq)),
                     "|1 - p|, pole nearest the zero": float(abs(1 - cz.nearest_pole)),
                     "zero-pole gap": cz.pole_gap})
    return rows


def _plot_zero_distances(ax: Any, zeros: pd.DataFrame) -> None:
    """Distance from z = 1 of each channel's nearest real zero (filled) and of the
    controller pole nearest to it (open), per controller and period."""
    from matplotlib.lines import Line2D

    markers = {"x1_ddot": "s", "x2_ddot": "o", "phi_ddot": "^"}
    names = {"x1_ddot": "bogie lateral acc.", "x2_ddot": "body lateral acc.",
             "phi_ddot": "body roll acc."}
    groups = list(zeros.groupby(["type", "gamma", "Ts [ms]"], sort=False))
    for k, ((ctype, _, _), grp) in enumerate(groups):
        for j, (_, r) in enumerate(grp.iterrows()):
            x = k - 0.2 + 0.2 * j
            mk = markers[r["channel"]]
            ax.plot([x], [r["zero distance |1 - z|"]], mk, color=TYPE_COLORS[ctype], ms=8)
            ax.plot([x], [r["|1 - p|, pole nearest the zero"]], mk, mfc="none",
                    color=TYPE_COLORS[ctype], ms=11)
    ax.set_xticks(range(len(groups)), [f"type {c}, γ = {g:g}\n{ts:g} ms"
                                       for (c, g, ts), _ in groups], fontsize=8)
    ax.set_xlim(-0.6, len(groups) - 0.4)
    ax.set_yscale("log")
    ax.set_ylabel("|1 − z|")
    ax.set_title("(c) nearest real controller zero to z = 1, per channel", fontsize=9)
    present = [ch for ch in markers if ch in set(zeros["channel"])]
    handles = [Line2D([], [], marker=markers[ch], ls="none", color="0.3", ms=7)
               for ch in present]
    handles += [Line2D([], [], marker="o", ls="none", color="0.3", ms=7),
                Line2D([], [], marker="o", ls="none", color="0.3", mfc="none", ms=10)]
    labels = [f"{names[ch]} channel" for ch in present]
    labels += ["filled: the zero", "open: the controller pole nearest to it"]
    ax.legend(handles, labels, fontsize=7, ncol=2, loc="upper center",
              bbox_to_anchor=(0.5, -0.17), frameon=False)


@dataclass
class Fig7Data:
    """What Fig. 7 draws and checks (computed by :func:`compute_fig7`)."""

    f: np.ndarray                 # frequency grid [Hz]
    uncontrolled: np.ndarray      # |x2/x_R| of the open loop
    continuous: list[tuple[float, float, np.ndarray]]  # (Ts [ms], gamma, |x2/x_R|)
    responses: pd.DataFrame       # sampled-data responses of every variant ("response")
    limits: pd.DataFrame          # smallest stable gamma per type and variant
    zeros: pd.DataFrame           # nearest real controller zeros to z = 1
    mid: dict[float, float]       # band mean [dB] of the reference variant per Ts [ms]
    loops_type: list[str]         # spectral radius of the type-t sampled loops, as text
    loops_type2: str              # the same for the type-2 controller


FIG7_COLORS = {5.0: "C0", 1.0: "C3"}
FIG7_STYLES = {("tustin", False): "-", ("tustin", True): "--", ("zoh", False): "-.",
               ("zoh", True): ":"}


def _fig7_limits(ric: pd.DataFrame, variants: list[tuple[float, str, bool]]) -> pd.DataFrame:
    """Smallest stable gamma on the sweep grid per type and sampled-data variant."""
    limits = []
    for ctype in sorted(ric["type"].unique()):
        d = ric[ric["type"] == ctype]
        for ts, m, delay in variants:
            rho = d[_variant_column(ts, m, delay)].to_numpy()
            limits.append({"part": "stability limit", "type": int(ctype), "Ts [ms]": ts,
                           "method": m, "delay": delay,
                           "min stable gamma": rw.min_stable_level(d["gamma"].to_numpy(),
                                                                   rho < 1.0)})
    return pd.DataFrame(limits)


def compute_fig7(settings: dict[str, Any], sweep: Path, designs: Path) -> Fig7Data:
    """Sampled-data responses of type ``fig7.type`` at 5 ms and 1 ms, the stability limits
    of the sweep, and the controller zeros near z = 1 of type 2 and that type."""
    veh = _vehicle(settings)
    sp = settings["sampling"]
    cfg7 = sp["fig7"]
    t = cfg7["type"]
    ref_m, ref_d = _reference_variant(settings)
    f = _freq(settings)
    lim = _fig7_limits(_load_sweep(sweep), _sampling_variants(sp))
    band = tuple(settings["fig6"]["mid_band_hz"])
    g2 = settings["design_gamma"]["type2"]
    store = load_designs(designs)
    K2 = _stored_designs(store, settings, veh, 2, g2)[_primary(settings, 2)].controller
    rows: list[dict[str, Any]] = []
    zero_rows: list[dict[str, Any]] = []
    continuous, loops4, mid = [], [], {}
    for ts, g in ((5.0, cfg7["gamma_5ms"]), (1.0, cfg7["gamma_1ms"])):
        d = _stored_designs(store, settings, veh, t, g)[_primary(settings, t)]
        loops4.append(f"{ts:g} ms, γ = {g:g}: " + _sampled_loop(
            veh, d.controller, MEAS[t], ts, ref_m, ref_d, f).describe())
        zero_rows += _zero_rows(K2, 2, g2, MEAS[2], ts, ref_m, ref_d)
        zero_rows += _zero_rows(d.controller, t, g, MEAS[t], ts, ref_m, ref_d)
        continuous.append((ts, g, rw.displacement_responses(
            rw.closed_loop(veh, d.controller, MEAS[t]), f)["x2"]))
        for m in sp["methods"]:
            for delay in sp["delays"]:
                Kd = rw.discretize(d.controller, ts * 1e-3, m, delay)
                rho = rw.spectral_radius(rw.sampled_closed_loop(veh, Kd, MEAS[t]))
                x2 = rw.sampled_response(veh, Kd, MEAS[t], f)["x2"]
                if (m, delay) == (ref_m, ref_d):
                    mid[ts] = rw.band_mean_db(f, x2, band) if rho < 1 else np.inf
                rows += [{"part": "response", "Ts [ms]": ts, "gamma": g, "method": m,
                          "delay": delay, "spectral radius": rho, "f [Hz]": fi,
                          "|x2/x_R| [-]": v} for fi, v in zip(f, x2, strict=True)]
    loops2 = "; ".join(
        f"{ts:g} ms: {_sampled_loop(veh, K2, MEAS[2], ts, ref_m, ref_d, f).describe()}"
        for ts in (5.0, 1.0))
    return Fig7Data(f, rw.displacement_responses(rw.open_loop(veh), f)["x2"], continuous,
                    pd.DataFrame(rows), lim, pd.DataFrame(zero_rows), mid, loops4, loops2)


def plot_fig7(data: Fig7Data) -> Any:
    """(a) sampled-data responses, (b) smallest stable gamma, (c) controller zeros."""
    f = data.f
    fig, (ax, ax2, ax3) = new_figure(1, 3, width=15.5, height=6.0)
    ax.loglog(f, data.uncontrolled, "k:", label="uncontrolled")
    resp = data.responses
    for ts, g, cont in data.continuous:
        color = FIG7_COLORS[ts]
        ax.loglog(f, cont, color=color, lw=0.8, alpha=0.5, label=f"γ = {g:g}, continuous K")
        sel = resp[(resp["Ts [ms]"] == ts) & (resp["gamma"] == g)]
        for (m, delay), grp in sel.groupby(["method", "delay"], sort=False):
            if grp["spectral radius"].iloc[0] < 1:
                ax.loglog(f, grp["|x2/x_R| [-]"].to_numpy(), FIG7_STYLES[(m, delay)],
                          color=color,
                          label=f"{ts:g} ms, γ = {g:g}, {m}{' + delay' if delay else ''}")
    ax.set_xlabel("Frequency (Hz)")
    ax.set_ylabel(r"$|x_2/x_R|$  (sampled-data, fundamental)")
    ax.set_xlim(f[0], f[-1])
    ax.set_title("(a) type 4, sampled-data responses", fontsize=9)
    ax.legend(fontsize=6.5, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.17),
              frameon=False)
    for (ctype, ts), grp in data.limits.groupby(["type", "Ts [ms]"]):
        labels = [f"{m}{'+d' if dl else ''}" for m, dl in zip(grp["method"], grp["delay"],
                                                               strict=True)]
        ax2.plot(labels, grp["min stable gamma"], "o-" if ts == 1.0 else "s--",
                 color=TYPE_COLORS[int(ctype)], label=f"type {int(ctype)}, {ts:g} ms")
    ax2.set_yscale("log")
    ax2.set_ylabel("smallest stable γ on the sweep grid")
    ax2.set_xlabel("discretisation")
    ax2.set_title("(b) smallest stable γ", fontsize=9)
    ax2.legend(fontsize=7.5, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.17),
               frameon=False)
    _plot_zero_distances(ax3, data.zeros)
    return fig


def _fig7_checks(settings: dict[str, Any], data: Fig7Data) -> tuple[dict[str, Any],
                                                                    dict[str, str]]:
    """Obtained values and notes of the Fig. 7 entries."""
    t = settings["sampling"]["fig7"]["type"]
    ref_m, ref_d = _reference_variant(settings)
    lim, zeros, mid = data.limits, data.zeros, data.mid

    def limit(ctype: int, ts: float, m: str = ref_m, delay: bool = ref_d) -> float:
        sel = lim[(lim["type"] == ctype) & (lim["Ts [ms]"] == ts) & (lim["method"] == m)
                  & (lim["delay"] == delay)]
        return float(sel["min stable gamma"].iloc[0])

    def nearest(ctype: int, ts: float) -> pd.Series:
        """The channel row with the real zero nearest to z = 1."""
        sel = zeros[(zeros["type"] == ctype) & (zeros["Ts [ms]"] == ts)]
        return sel.loc[sel["zero distance |1 - z|"].idxmin()]

    z2_1, z2_5, z4_1 = nearest(2, 1.0), nearest(2, 5.0), nearest(t, 1.0)
    obtained = {
        "fig7.type4_5ms_min_gamma": limit(4, 5.0),
        "fig7.type4_1ms_min_gamma": limit(4, 1.0),
        "fig7.type4_1ms_helps": bool(limit(4, 1.0) < limit(4, 5.0)),
        "fig7.type2_1ms_no_help": bool(limit(2, 1.0) >= limit(2, 5.0)),
        "fig7.1ms_better_response": bool(mid[1.0] < mid[5.0]),
        "fig7.type2_zero_distance_1ms": float(z2_1["zero distance |1 - z|"]),
        "fig7.type2_zero_distance_5ms": float(z2_5["zero distance |1 - z|"]),
        "fig7.type2_zero_closer_than_type4": bool(z2_1["zero distance |1 - z|"]
                                                  < z4_1["zero distance |1 - z|"]),
    }
    rng = {k: (lim[(lim["type"] == k[0]) & (lim["Ts [ms]"] == k[1])]["min stable gamma"])
           for k in ((4, 5.0), (4, 1.0), (2, 5.0), (2, 1.0))}
    summary_txt = "; ".join(f"type {k[0]} {k[1]:g} ms: {v.min():.3g}-{v.max():.3g}"
                            for k, v in rng.items())
    variant = _variant_text(ref_m, ref_d)
    notes = {k: "all variants: " + summary_txt
             for k in ("fig7.type4_5ms_min_gamma", "fig7.type4_1ms_min_gamma",
                       "fig7.type4_1ms_helps", "fig7.type2_1ms_no_help")}
    notes["fig7.1ms_better_response"] = (f"mid-band means ({variant}) [dB]: 5 ms "
                                         f"{mid[5.0]:.2f}, 1 ms {mid[1.0]:.2f}")

    def zero_txt(r: pd.Series) -> str:
        return (f"type {r['type']} γ = {r['gamma']:g}, {r['Ts [ms]']:g} ms: z = 1 − "
                f"{r['zero distance |1 - z|']:.3g} in the {r['channel']} channel "
                f"(s = {r['equivalent s [1/s]']:.4g} 1/s; nearest controller pole at "
                f"1 − {r['|1 - p|, pole nearest the zero']:.3g}, gap {r['zero-pole gap']:.3g})")

    g2 = settings["design_gamma"]["type2"]
    zero_note = (f"as-printed controllers (type 2: Riccati central; type {t}: "
                 f"{_design_label(settings, t, _primary(settings, t))}), {variant} (the delay "
                 "adds a pole at z = 0 "
                 "only); nearest real zero to z = 1 over the channels: "
                 + "; ".join(zero_txt(r) for r in (z2_5, z2_1, nearest(t, 5.0), z4_1))
                 + f". Type-2 sampled loop at γ = {g2:g}, spectral radius: {data.loops_type2}"
                 + f"; type-{t} sampled loops, spectral radius: " + "; ".join(data.loops_type))
    for k in ("fig7.type2_zero_distance_1ms", "fig7.type2_zero_distance_5ms",
              "fig7.type2_zero_closer_than_type4"):
        notes[k] = zero_note
    notes["fig7.type2_1ms_no_help"] += "; controller zeros: see fig7.type2_zero_closer_than_type4"
    return obtained, notes


@target("railway_fig7", inputs=("sweep", "designs"))
def fig7(settings: dict[str, Any], sweep: Path, designs: Path) -> TargetResult:
    """Type 4 discretised at 5 ms (gamma = 40) and 1 ms (gamma = 10): sampled-data
    |x2/x_R| (fundamental component), the smallest stable gamma per variant, and the
    zeros near z = 1 of the discretised type-2 (Table 2 gamma) and type-4 controllers."""
    sp = settings["sampling"]
    ref_m, ref_d = _reference_variant(settings)
    if ref_m not in sp["methods"] or ref_d not in sp["delays"]:
        raise InputError(f"railway.sampling.reference ({ref_m}, delay {ref_d}) must be one "
                         f"of sampling.methods {sp['methods']} x sampling.delays "
                         f"{sp['delays']}")
    data = compute_fig7(settings, sweep, designs)
    obtained, notes = _fig7_checks(settings, data)
    table = pd.concat([data.responses, data.limits.assign(**{"f [Hz]": np.nan}), data.zeros],
                      ignore_index=True)
    t = sp["fig7"]["type"]
    params = (f"type {t}; reference variant {_variant_text(ref_m, ref_d)} (sampling.reference);"
              " sampled loop: ZOH plant, stability by spectral radius; responses: fundamental "
              f"component; controller zeros of type 2 (γ = {settings['design_gamma']['type2']:g})"
              f" and type {t} at both periods; " + _weights_text(settings))
    return TargetResult(table, plot_fig7(data), obtained, notes, params)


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
    grid = np.geomspace(st["grid"]["min"], st["grid"]["max"], st["grid"]["num"])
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
