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
from ..pipeline import TargetResult, target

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


@target("sensitivity_table_examples")
def table_examples(settings: dict[str, Any]) -> TargetResult:
    """Section 4 worked examples: design chain, |ds_j/dP|, cross-checks and Ms."""
    xi0 = settings["xi0"]
    h = settings["fd_rel_step"]
    w = _frequency_grid(settings)
    sj = sens.dominant_root(xi0)
    obtained: dict[str, Any] = {
        "sj_prime.real": sj.real, "sj_prime.imag": sj.imag,
        "eq3_4.three_sj2.real": (3 * sj * sj).real, "eq3_4.three_sj2.imag": (3 * sj * sj).imag,
        "eq3_4.two_sj.real": (2 * sj).real, "eq3_4.two_sj.imag": (2 * sj).imag,
    }
    notes: dict[str, str] = {}
    rows = []
    designs = _designs(settings)
    for key, (ex, design) in designs.items():
        omega0 = _omega0(ex)
        K1_consistent = ex["K1"] / omega0**2
        dsdp = sens.pole_sensitivity(design)
        fd = sens.finite_difference_sensitivity(design, h, method="numpy")
        fd_ct = sens.finite_difference_sensitivity(design, h, method="control")
        roots = sens.closed_loop_roots(design)
        expected_roots = np.array([sj, sj.conjugate(), -design.q3])
        # Distance of each computed root from its nearest target root (and vice versa).
        root_error = max(np.abs(roots[:, None] - expected_roots[None, :]).min(axis=0).max(),
                         np.abs(roots[:, None] - expected_roots[None, :]).min(axis=1).max())
        ms, w_ms = sens.sensitivity_peak(design, w)
        obtained.update({
            f"{key}.p3_prime": design.P3,
            f"{key}.q3_prime": design.q3,
            f"{key}.alpha_prime": design.alpha,
            f"{key}.k2": design.K2,
            f"{key}.abs_dsj_dp": abs(dsdp),
            f"{key}.k1_prime_consistency": K1_consistent,
            f"{key}.closed_loop_root_error": float(root_error),
            f"{key}.fd_rel_error": abs(fd - dsdp) / abs(dsdp),
            f"{key}.control_rel_error": abs(fd_ct - dsdp) / abs(dsdp),
        })
        notes[f"{key}.k2"] = (f"K1'K2 = {design.gain:.6g}; with the consistent K1' = "
                              f"{K1_consistent:.4g}: K2 = {design.gain / K1_consistent:.6g}")
        notes[f"{key}.abs_dsj_dp"] = f"ds_j/dP = {dsdp.real:.6f}{dsdp.imag:+.6f}j; Ms = {ms:.4f}"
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


@target("sensitivity_fig4")
def fig4(settings: dict[str, Any]) -> TargetResult:
    """Fig. 4: |ds_j/dP| against P' for a KVN family, realisable designs only."""
    xi0 = settings["xi0"]
    cfg = settings["fig4"]
    grid = cfg["P_prime_grid"]
    P_grid = np.linspace(grid["start"], grid["stop"], grid["num"])
    lo, hi = cfg["claim_range"]
    if not lo < hi:
        raise ValueError(f"sensitivity.fig4.claim_range must be increasing, got {[lo, hi]}")
    K1 = next(iter(settings["examples"].values()))["K1_prime"]  # only K2 depends on it
    example_kvn = {ex["KVN"] for ex in settings["examples"].values()}  # drawn bold
    rows = []
    spread: dict[float, float] = {}
    spread_full: dict[float, float] = {}
    fig, ax = new_figure(width=8.0, height=5.2)
    for KVN in cfg["KVN"]:
        values = np.full(P_grid.size, np.nan)
        for i, (P, d) in enumerate(zip(P_grid, sens.sensitivity_sweep(P_grid, K1, xi0, KVN),
                                       strict=True)):
            ok = d is not None and d.realisable
            if ok:
                values[i] = abs(sens.pole_sensitivity(d))
            rows.append({
                "KVN [2 xi0 Kv/omega0]": KVN, "P_prime [P/omega0]": P, "realisable": ok,
                "in_claim_range": bool(lo < P < hi),
                "P3_prime [P3/omega0]": d.P3 if d else np.nan,
                "q3_prime [q3/omega0]": d.q3 if d else np.nan,
                "alpha_prime [alpha/omega0]": d.alpha if d else np.nan,
                "K1pK2 [K1 K2/omega0^2]": d.gain if d else np.nan,
                "abs_dsj_dP [-] (eq 3-4)": values[i],
            })
        in_range = (P_grid > lo) & (P_grid < hi)
        spread[KVN] = sens.relative_spread(values[in_range])
        spread_full[KVN] = sens.relative_spread(values)
        ax.plot(P_grid, values, lw=1.8 if KVN in example_kvn else 1.1,
                label=f"KVN = {KVN:g}  (spread on {lo:g}<P′<{hi:g}: {100 * spread[KVN]:.1f} %)")
    for key, ex in settings["examples"].items():
        if key in _PRINTED_FIG4_POINTS:
            ax.plot(ex["P_prime"], _PRINTED_FIG4_POINTS[key], "k*", ms=10,
                    label="printed §4 example" if key == "ex1" else None)
    ax.axvspan(lo, hi, color="0.9", zorder=-1, lw=0, label="P′ range of the claim predicate")
    ax.set_xlabel("P′ = P/ω0")
    ax.set_ylabel("|ds_j/dP|  (s_j′ = −ξ0 + j√(1−ξ0²))")
    ax.set_xlim(0, P_grid.max())
    ax.legend(fontsize=7.5, loc="lower left")
    table = pd.DataFrame(rows)

    high = [k for k in cfg["KVN"] if k > 1]
    low = [k for k in cfg["KVN"] if k < 1]
    if not high or not low:
        raise ValueError("sensitivity.fig4.KVN needs values both above and below 1 for the claim")
    summary = ", ".join(f"{k:g}: {100 * spread[k]:.1f} %" for k in cfg["KVN"])
    summary_full = ", ".join(f"{k:g}: {100 * spread_full[k]:.1f} %" for k in cfg["KVN"])
    obtained = {
        "fig4.kvn_gt1_varies_strongly": all(spread[k] >= cfg["strong_min_spread"] for k in high),
        "fig4.kvn_lt1_nearly_constant": all(spread[k] <= cfg["flat_max_spread"] for k in low),
        "fig4.kvn_gt1_spread_exceeds_kvn_lt1": min(spread[k] for k in high)
        > max(spread[k] for k in low),
    }
    note = (f"spread (max-min)/mean on {lo:g} < P' < {hi:g}: {summary}; on the whole "
            f"realisable grid (incl. the branch P' > 1): {summary_full}")
    notes = dict.fromkeys(obtained, note)
    parameters = (f"xi0 = {xi0:g}; KVN family = {', '.join(f'{k:g}' for k in cfg['KVN'])} "
                  f"(assumed); P' grid {grid['start']:g}..{grid['stop']:g} ({grid['num']} pts); "
                  f"gaps: P3' <= 0 or alpha' <= 0 (unrealisable) or singular at P' = 2 xi0/KVN; "
                  f"|ds_j/dP| depends on K1'K2 only (K1' irrelevant)")
    return TargetResult(table, fig, obtained, notes, parameters)


@target("sensitivity_transient")
def transient(settings: dict[str, Any]) -> TargetResult:
    """Unit-step responses, nominal and with the plant pole P perturbed (compensator fixed)."""
    cfg = settings["transient"]
    factors = list(cfg["P_factors"])
    claim = cfg["claim_factor"]
    if 1.0 not in factors or claim not in factors:
        raise ValueError(f"sensitivity.transient.P_factors = {factors} must contain 1.0 and "
                         f"claim_factor = {claim}")
    t = np.linspace(0.0, cfg["t_end"], cfg["num"])
    band = cfg["settling_band"]
    w = _frequency_grid(settings)
    designs = _designs(settings)
    fig, axes = new_figure(1, len(designs), width=11.0, height=4.8, sharey=True)
    axes = np.atleast_1d(axes)
    rows = []
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for ax, (key, (ex, d)) in zip(axes, designs.items(), strict=True):
        metrics = {}
        for f in factors:
            y = sens.step_response(d, t, f)
            m = sens.step_metrics(t, y, 1.0, band, cfg["rise_levels"])
            ts5 = sens.step_metrics(t, y, 1.0, 0.05, cfg["rise_levels"]).settling_time
            ms, _ = sens.sensitivity_peak(d, w, f)
            metrics[f] = m
            rows.append(pd.DataFrame({
                "example": key, "plant": _plant_label(ex), "P_factor [-]": f,
                "P_prime [P/omega0]": d.P * f, "t_norm [omega0 t]": t, "y [e_o/e_i]": y,
                "rise_time_10_90 [omega0 t]": m.rise_time, "overshoot [%]": m.overshoot_pct,
                f"settling_time_{100 * band:g}pct [omega0 t]": m.settling_time,
                "settling_time_5pct [omega0 t]": ts5, "Ms [-]": ms,
            }))
            name = "nominal P" if f == 1.0 else f"P × {f:g}"
            ax.plot(t, y, lw=1.8 if f == 1.0 else 1.2, ls="-" if f == 1.0 else "--",
                    label=(f"{name} (P′ = {d.P * f:.3g}): t_r = {m.rise_time:.3f}, "
                           f"OS = {m.overshoot_pct:.1f} %, t_s = {m.settling_time:.2f}"))
        for level in (1 - band, 1 + band):
            ax.axhline(level, color="0.5", lw=0.6, ls=":")
        ax.set_title(f"{key}: {_plant_label(ex)}, P′ = {d.P:g} (ω0 = {_omega0(ex):g} rad/s)",
                     fontsize=9)
        ax.set_xlabel("t′ = ω0 t")
        ax.set_xlim(0, min(cfg["t_end"], 20.0))
        ax.legend(fontsize=7, loc="lower right")
        nom, per = metrics[1.0], metrics[claim]
        d_rise = (per.rise_time - nom.rise_time) / nom.rise_time
        d_settle = (per.settling_time - nom.settling_time) / nom.settling_time
        obtained[f"transient.{key}.rise_worse"] = bool(per.rise_time > nom.rise_time)
        obtained[f"transient.{key}.settling_unchanged"] = bool(
            abs(d_settle) <= cfg["settling_max_rel_change"])
        notes[f"transient.{key}.rise_worse"] = (
            f"t_r {nom.rise_time:.4f} -> {per.rise_time:.4f} ({100 * d_rise:+.1f} %); "
            + "; ".join(f"x{f:g}: t_r {metrics[f].rise_time:.4f}" for f in factors if f != 1.0))
        notes[f"transient.{key}.settling_unchanged"] = (
            f"t_s ({100 * band:g} %) {nom.settling_time:.4f} -> {per.settling_time:.4f} "
            f"({100 * d_settle:+.1f} %); overshoot {nom.overshoot_pct:.2f} -> "
            f"{per.overshoot_pct:.2f} %")
    axes[0].set_ylabel("e_o / e_i  (unit step)")
    table = pd.concat(rows, ignore_index=True)
    omegas = ", ".join(f"{k}: {_omega0(ex):g} rad/s" for k, (ex, _) in designs.items())
    parameters = (f"xi0 = {settings['xi0']:g}; compensators of §4 designed for the nominal P; "
                  f"P factors {', '.join(f'{f:g}' for f in factors)} (assumed); t_r 10–90 %, "
                  f"t_s ±{100 * band:g} % (dotted band); time t′ = ω0 t, t = t′/ω0 with "
                  f"ω0 = P/P′ ({omegas})")
    return TargetResult(table, fig, obtained, notes, parameters)
