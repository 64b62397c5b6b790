"""Builders of 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」 (spec 003_sensitivity.md).

``settings`` is the ``sensitivity`` section of ``config/config.yaml``. The numerics live in
:mod:`servorepro.sensitivity`; these functions only assemble tables, figures and the values
checked against ``config/reference/sensitivity.yaml``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .. import sensitivity as sens
from ..figures import new_figure
from ..registry import TargetResult, target

# Printed example values marked on Fig. 4 (section 4: |ds_j/dP| at P' = 0.4 and 0.8).
_PRINTED_FIG4_POINTS = {"ex1": 0.722, "ex2": 0.603}


def _designs(settings: dict[str, Any]) -> dict[str, tuple[dict[str, float], sens.LagLeadDesign]]:
    """The section 4 designs with the printed K1', keyed by example name."""
    out = {}
    for key, ex in settings["examples"].items():
        out[key] = (ex, sens.design_lag_lead(ex["P_prime"], ex["K1_prime"], settings["xi0"],
                                             ex["KVN"]))
    return out


def _omega0(ex: dict[str, float]) -> float:
    # P' = P/omega_0 fixes omega_0 once P is given.
    return ex["P"] / ex["P_prime"]


def _frequency_grid(settings: dict[str, Any]) -> np.ndarray:
    f = settings["frequency"]
    return np.logspace(f["log10_min"], f["log10_max"], f["num"])


def _plant_label(ex: dict[str, float]) -> str:
    return f"G = {ex['K1']:g}/(s(s+{ex['P']:g}))"


def _entry_design(at: dict[str, Any]) -> sens.LagLeadDesign:
    """The design chain evaluated at an entry's own ``at:`` point."""
    return sens.design_lag_lead(at["P_prime"], at["K1_prime"], at["xi0"], at["KVN"])


def _root_error(design: sens.LagLeadDesign) -> float:
    """Distance of the closed-loop roots from the designed set {s_j, conj s_j, -q3'}."""
    sj = design.dominant_root
    roots = sens.closed_loop_roots(design)
    expected = np.array([sj, sj.conjugate(), -design.q3])
    dist = np.abs(roots[:, None] - expected[None, :])
    return float(max(dist.min(axis=0).max(), dist.min(axis=1).max()))


def _table_value(at: dict[str, Any]) -> Any:
    """Evaluate one sensitivity_table_examples entry at its ``at:`` (dispatch on output)."""
    out = at["output"]
    if out == "K1_prime_from_plant":
        omega0 = at["P"] / at["P_prime"]
        return at["K1"] / omega0**2
    if out.startswith(("sj_", "three_sj2_", "two_sj_")):
        sj = sens.dominant_root(at["xi0"])
        value = {"sj": sj, "three_sj2": 3 * sj * sj, "two_sj": 2 * sj}[out.rsplit("_", 1)[0]]
        return value.real if out.endswith("_real") else value.imag
    d = _entry_design(at)
    if out == "P3_prime":
        return d.P3
    if out == "q3_prime":
        return d.q3
    if out == "alpha_prime":
        return d.alpha
    if out == "K2":
        return d.K2
    if out == "abs_dsj_dp":
        return abs(sens.pole_sensitivity(d))
    if out == "closed_loop_root_error":
        return _root_error(d)
    if out in ("fd_rel_error", "control_rel_error"):
        method = "numpy" if out == "fd_rel_error" else "control"
        fd = sens.finite_difference_sensitivity(d, at["fd_rel_step"], method=method)
        dsdp = sens.pole_sensitivity(d)
        return abs(fd - dsdp) / abs(dsdp)
    raise ValueError(f"sensitivity_table_examples: unknown output '{out}' in at:")


@target("sensitivity_table_examples", entries=True)
def table_examples(settings: dict[str, Any], entries: dict[str, dict[str, Any]]
                   ) -> TargetResult:
    """Section 4 worked examples: design chain, |ds_j/dP|, cross-checks and Ms."""
    xi0 = settings["xi0"]
    h = settings["fd_rel_step"]
    w = _frequency_grid(settings)
    obtained: dict[str, Any] = {eid: _table_value(e["at"]) for eid, e in entries.items()}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e["at"]
        if at["output"] == "K2":
            d = _entry_design(at)
            K1c = settings["examples"][at["example"]]["K1"] / _omega0(
                settings["examples"][at["example"]]) ** 2
            notes[eid] = (f"K1'K2 = {d.gain:.6g}; with the consistent K1' = {K1c:.4g}: "
                          f"K2 = {d.gain / K1c:.6g}")
        elif at["output"] == "abs_dsj_dp":
            d = _entry_design(at)
            dsdp = sens.pole_sensitivity(d)
            ms, _ = sens.sensitivity_peak(d, w)
            notes[eid] = f"ds_j/dP = {dsdp.real:.6f}{dsdp.imag:+.6f}j; Ms = {ms:.4f}"
    rows = []
    designs = _designs(settings)
    for key, (ex, design) in designs.items():
        omega0 = _omega0(ex)
        K1_consistent = ex["K1"] / omega0**2
        dsdp = sens.pole_sensitivity(design)
        fd = sens.finite_difference_sensitivity(design, h, method="numpy")
        fd_ct = sens.finite_difference_sensitivity(design, h, method="control")
        ms, w_ms = sens.sensitivity_peak(design, w)
        for variant, K1p in (("printed K1'", ex["K1_prime"]),
                             ("consistent K1' = K1/omega0^2", K1_consistent)):
            d = design.with_K1(K1p)
            rows.append({
                "example": key, "plant": _plant_label(ex), "K1_variant": variant,
                "K1_prime [K1/omega0^2]": K1p, "omega0 [rad/s] (P/P')": omega0,
                "P_prime [P/omega0]": d.P, "xi0 [-]": d.xi0, "KVN [2 xi0 Kv/omega0]": d.KVN,
                "P3_prime [P3/omega0]": d.P3, "q3_prime [q3/omega0]": d.q3,
                "alpha_prime [alpha/omega0]": d.alpha, "K1pK2 [K1 K2/omega0^2]": d.gain,
                "K2 [-]": d.K2, "P3 [rad/s]": d.P3 * omega0, "alpha [rad/s]": d.alpha * omega0,
                "q3 [rad/s]": d.q3 * omega0,
                "dsj_dP_real [-] (eq 3-4)": dsdp.real, "dsj_dP_imag [-] (eq 3-4)": dsdp.imag,
                "abs_dsj_dP [-] (eq 3-4)": abs(dsdp),
                "abs_dsj_dP_fd_numpy [-]": abs(fd), "abs_dsj_dP_fd_control [-]": abs(fd_ct),
                "Ms [-] max|1/(1+GH)|": ms, "w_Ms [w/omega0]": w_ms,
                "closed_loop_root_error [-]": _root_error(design),
            })
    table = pd.DataFrame(rows)
    fig = _examples_figure(designs, w)
    parameters = (f"xi0 = {xi0:g}; " + "; ".join(
        f"{k}: P' = {ex['P_prime']:g}, K1' = {ex['K1_prime']:g} (printed), KVN = {ex['KVN']:g}"
        for k, (ex, _) in designs.items()) + f"; finite-difference step dP'/P' = {h:g}")
    return TargetResult(table, fig, obtained, notes, parameters)


def _examples_figure(designs: dict[str, tuple[dict[str, float], sens.LagLeadDesign]],
                     w: np.ndarray):
    fig, (ax_s, ax_w) = new_figure(1, 2, width=11.0, height=4.8)
    factors = np.linspace(0.7, 1.3, 61)
    for (key, (ex, d)), color in zip(designs.items(), ("C0", "C3"), strict=False):
        sj = d.dominant_root
        dsdp = sens.pole_sensitivity(d)
        # Exact path of the dominant root as the plant pole moves, compensator fixed ...
        path = np.array([sens.closed_loop_roots(d, f) for f in factors])
        exact = path[np.arange(factors.size), np.argmin(np.abs(path - sj), axis=1)]
        # ... against its first-order prediction s_j + (ds_j/dP) dP (eq. 3-4).
        linear = sj + dsdp * (factors - 1.0) * d.P
        ax_s.plot(exact.real, exact.imag, "-", color=color,
                  label=f"{key}: {_plant_label(ex)}, P′ = {d.P:g} — exact root")
        ax_s.plot(linear.real, linear.imag, "--", color=color, lw=1,
                  label=f"first order, |ds_j/dP| = {abs(dsdp):.3f}")
        for f, marker in ((0.7, "<"), (1.3, ">")):
            k = int(np.argmin(np.abs(factors - f)))
            ax_s.plot(exact[k].real, exact[k].imag, marker, color=color, ms=6)
        ax_w.semilogx(w, np.abs(sens.sensitivity_function(d, w)), color=color,
                      label=f"{key} (P′ = {d.P:g})")
        ms, w_ms = sens.sensitivity_peak(d, w)
        ax_w.plot([w_ms], [ms], "o", color=color)
        ax_w.annotate(f"Ms = {ms:.3f}", (w_ms, ms), textcoords="offset points",
                      xytext=(8, 4 if key == "ex1" else -12), color=color, fontsize=8)
    sj = next(iter(designs.values()))[1].dominant_root
    ax_s.plot(sj.real, sj.imag, "k*", ms=11, label=f"s_j′ = {sj.real:g} + j{sj.imag:.3f}")
    ax_s.set_xlabel("Re s′  (s′ = s/ω0)")
    ax_s.set_ylabel("Im s′")
    ax_s.set_title("Dominant root as P → f·P, f = 0.7 (◀) … 1.3 (▶), compensator fixed",
                   fontsize=9)
    ax_s.set_aspect("equal", adjustable="datalim")
    ax_s.legend(fontsize=7, loc="best")
    ax_w.set_xlabel("ω′ = ω/ω0")
    ax_w.set_ylabel("|S(jω′)| = |1/(1 + G H1)|")
    ax_w.set_title("Sensitivity function (modern comparison)", fontsize=9)
    ax_w.set_xlim(1e-2, 1e2)
    ax_w.legend(fontsize=8)
    return fig


def _curve(P_grid: np.ndarray, K1: float, xi0: float, KVN: float) -> np.ndarray:
    """|ds_j/dP| over the P' grid; NaN where the design is singular or unrealisable."""
    values = np.full(P_grid.size, np.nan)
    for i, d in enumerate(sens.sensitivity_sweep(P_grid, K1, xi0, KVN)):
        if d is not None and d.realisable:
            values[i] = abs(sens.pole_sensitivity(d))
    return values


@target("sensitivity_fig4", entries=True)
def fig4(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Fig. 4: |ds_j/dP| against P' for a KVN family, realisable designs only."""
    xi0 = settings["xi0"]
    cfg = settings["fig4"]
    grid = cfg["P_prime_grid"]
    P_grid = np.linspace(grid["start"], grid["stop"], grid["num"])
    K1 = next(iter(settings["examples"].values()))["K1_prime"]  # only K2 depends on it
    example_kvn = {ex["KVN"] for ex in settings["examples"].values()}  # drawn bold
    curves: dict[tuple[float, float], np.ndarray] = {}

    def curve(KVN: float, xi: float) -> np.ndarray:
        if (KVN, xi) not in curves:
            curves[KVN, xi] = _curve(P_grid, K1, xi, KVN)
        return curves[KVN, xi]

    def spread(KVN: float, xi: float, P_range: list[float]) -> float:
        lo, hi = P_range
        if not lo < hi:
            raise ValueError(f"sensitivity_fig4: P_range must be increasing, got {P_range}")
        inside = (P_grid > lo) & (P_grid <= hi)
        return sens.relative_spread(curve(KVN, xi)[inside])

    rows = []
    fig, ax = new_figure(width=8.0, height=5.2)
    full = [0.0, float(P_grid.max())]
    below1 = [0.0, 1.0]
    for KVN in cfg["KVN"]:
        values = curve(KVN, xi0)
        for P, d, v in zip(P_grid, sens.sensitivity_sweep(P_grid, K1, xi0, KVN), values,
                           strict=True):
            rows.append({
                "KVN [2 xi0 Kv/omega0]": KVN, "P_prime [P/omega0]": P,
                "realisable": bool(np.isfinite(v)),
                "P3_prime [P3/omega0]": d.P3 if d else np.nan,
                "q3_prime [q3/omega0]": d.q3 if d else np.nan,
                "alpha_prime [alpha/omega0]": d.alpha if d else np.nan,
                "K1pK2 [K1 K2/omega0^2]": d.gain if d else np.nan,
                "abs_dsj_dP [-] (eq 3-4)": v,
            })
        ax.plot(P_grid, values, lw=1.8 if KVN in example_kvn else 1.1,
                label=(f"KVN = {KVN:g}  (spread: all P′ {100 * spread(KVN, xi0, full):.1f} %, "
                       f"P′<1 {100 * spread(KVN, xi0, below1):.1f} %)"))
    for key, ex in settings["examples"].items():
        if key in _PRINTED_FIG4_POINTS:
            ax.plot(ex["P_prime"], _PRINTED_FIG4_POINTS[key], "k*", ms=10,
                    label="printed §4 example" if key == "ex1" else None)
    ax.set_xlabel("P′ = P/ω0")
    ax.set_ylabel("|ds_j/dP|  (s_j′ = −ξ0 + j√(1−ξ0²))")
    ax.set_xlim(0, P_grid.max())
    ax.legend(fontsize=7, loc="lower left")
    table = pd.DataFrame(rows)

    def spreads_note(kvns: list[float], xi: float) -> str:
        return "; ".join(f"{k:g}: all P' {spread(k, xi, full):.3f}, P'<1 "
                         f"{spread(k, xi, below1):.3f}" for k in kvns)

    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e["at"]
        if "min_spread" in at or "max_spread" in at:
            s = {k: spread(k, at["xi0"], at["P_range"]) for k in at["KVN"]}
            if "min_spread" in at:
                obtained[eid] = all(v >= at["min_spread"] for v in s.values())
                margin = min(s.values()) - at["min_spread"]
            else:
                obtained[eid] = all(v <= at["max_spread"] for v in s.values())
                margin = at["max_spread"] - max(s.values())
            notes[eid] = (f"spread on {at['P_range'][0]:g} < P' <= {at['P_range'][1]:g}: "
                          + ", ".join(f"{k:g}: {v:.3f}" for k, v in s.items())
                          + f"; margin {margin:+.3f}; both readings: "
                          + spreads_note(at["KVN"], at["xi0"]))
        else:
            verdicts = []
            for P_range in at["P_ranges"]:
                high = min(spread(k, at["xi0"], P_range) for k in at["KVN_high"])
                low = max(spread(k, at["xi0"], P_range) for k in at["KVN_low"])
                verdicts.append((P_range, high, low))
            obtained[eid] = all(high > low for _, high, low in verdicts)
            notes[eid] = "; ".join(f"{r[0]:g}<P'<={r[1]:g}: min high {hi:.3f} vs max low "
                                   f"{lo:.3f} (ratio {hi / lo:.2f})" for r, hi, lo in verdicts)
    parameters = (f"xi0 = {xi0:g}; KVN family = {', '.join(f'{k:g}' for k in cfg['KVN'])} "
                  f"(assumed); P' grid {grid['start']:g}..{grid['stop']:g} ({grid['num']} pts); "
                  f"gaps: P3' <= 0 or alpha' <= 0 (unrealisable) or singular at P' = 2 xi0/KVN; "
                  f"|ds_j/dP| depends on K1'K2 only (K1' irrelevant)")
    return TargetResult(table, fig, obtained, notes, parameters)


@target("sensitivity_transient", entries=True)
def transient(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Unit-step responses, nominal and with the plant pole P perturbed (compensator fixed)."""
    cfg = settings["transient"]
    t = np.linspace(0.0, cfg["t_end"], cfg["num"])
    band = cfg["settling_band"]
    w = _frequency_grid(settings)
    designs = _designs(settings)
    responses: dict[tuple[str, float], np.ndarray] = {}

    def response(key: str, f: float) -> np.ndarray:
        if (key, f) not in responses:
            responses[key, f] = sens.step_response(designs[key][1], t, f)
        return responses[key, f]

    def metrics(key: str, f: float, b: float) -> sens.StepMetrics:
        return sens.step_metrics(t, response(key, f), 1.0, b, cfg["rise_levels"])

    fig, axes = new_figure(1, len(designs), width=11.0, height=4.8, sharey=True)
    axes = np.atleast_1d(axes)
    rows = []
    factors = sorted({1.0, *cfg["P_factors"]})
    for ax, (key, (ex, d)) in zip(axes, designs.items(), strict=True):
        for f in factors:
            m = metrics(key, f, band)
            ts5 = metrics(key, f, 0.05).settling_time
            ms, _ = sens.sensitivity_peak(d, w, f)
            rows.append(pd.DataFrame({
                "example": key, "plant": _plant_label(ex), "P_factor [-]": f,
                "P_prime [P/omega0]": d.P * f, "t_norm [omega0 t]": t,
                "y [e_o/e_i]": response(key, f),
                "rise_time_10_90 [omega0 t]": m.rise_time, "overshoot [%]": m.overshoot_pct,
                f"settling_time_{100 * band:g}pct [omega0 t]": m.settling_time,
                "settling_time_5pct [omega0 t]": ts5, "Ms [-]": ms,
            }))
            name = "nominal P" if f == 1.0 else f"P × {f:g}"
            ax.plot(t, response(key, f), lw=1.8 if f == 1.0 else 1.2,
                    ls="-" if f == 1.0 else "--",
                    label=(f"{name} (P′ = {d.P * f:.3g}): t_r = {m.rise_time:.3f}, "
                           f"OS = {m.overshoot_pct:.1f} %, t_s = {m.settling_time:.2f}"))
        for level in (1 - band, 1 + band):
            ax.axhline(level, color="0.5", lw=0.6, ls=":")
        ax.set_title(f"{key}: {_plant_label(ex)}, P′ = {d.P:g} (ω0 = {_omega0(ex):g} rad/s)",
                     fontsize=9)
        ax.set_xlabel("t′ = ω0 t")
        ax.set_xlim(0, min(cfg["t_end"], 20.0))
        ax.legend(fontsize=7, loc="lower right")
    axes[0].set_ylabel("e_o / e_i  (unit step)")

    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e["at"]
        key, f = at["example"], at["P_factor"]
        if at["metric"] == "rise_worse":
            nom, per = metrics(key, 1.0, band), metrics(key, f, band)
            obtained[eid] = bool(per.rise_time > nom.rise_time)
            notes[eid] = (f"t_r {nom.rise_time:.4f} -> {per.rise_time:.4f} "
                          f"({100 * (per.rise_time / nom.rise_time - 1):+.1f} %); overshoot "
                          f"{nom.overshoot_pct:.2f} -> {per.overshoot_pct:.2f} %")
        elif at["metric"] == "settling_unchanged":
            b = at["settling_band"]
            nom, per = metrics(key, 1.0, b), metrics(key, f, b)
            rel = per.settling_time / nom.settling_time - 1
            obtained[eid] = bool(abs(rel) <= at["max_rel_change"])
            n5, p5 = metrics(key, 1.0, 0.05), metrics(key, f, 0.05)
            notes[eid] = (f"t_s ({100 * b:g} %) {nom.settling_time:.4f} -> "
                          f"{per.settling_time:.4f} ({100 * rel:+.1f} %, bound "
                          f"{100 * at['max_rel_change']:g} %); with 5 %: {n5.settling_time:.4f}"
                          f" -> {p5.settling_time:.4f}")
        else:
            raise ValueError(f"sensitivity_transient: unknown metric '{at['metric']}' ({eid})")
    table = pd.concat(rows, ignore_index=True)
    omegas = ", ".join(f"{k}: {_omega0(ex):g} rad/s" for k, (ex, _) in designs.items())
    parameters = (f"xi0 = {settings['xi0']:g}; compensators of §4 designed for the nominal P; "
                  f"P factors {', '.join(f'{f:g}' for f in factors)} (assumed); t_r 10–90 %, "
                  f"t_s ±{100 * band:g} % (dotted band); time t′ = ω0 t, t = t′/ω0 with "
                  f"ω0 = P/P′ ({omegas})")
    return TargetResult(table, fig, obtained, notes, parameters)
