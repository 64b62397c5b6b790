"""Builders of 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」.

``settings`` is the ``sensitivity`` section of ``config/config.yaml``. The numerics live in
:mod:`servorepro.sensitivity`; these functions only assemble tables, figures and the values
checked against ``config/reference/sensitivity.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .. import grids
from .. import sensitivity as sens
from ..figures import new_figure
from ..fileio import InputError
from ..registry import TargetResult, target

# Printed example values marked on Fig. 4 (section 4: |ds_j/dP| at P' = 0.4 and 0.8).
_PRINTED_FIG4_POINTS = {"ex1": 0.722, "ex2": 0.603}


def check_settings(settings: dict[str, Any], where: str = "sensitivity") -> None:
    """Raise :class:`InputError` naming the field when the (schema-valid) settings cannot
    be used: rise levels not increasing, or a section 4 example whose design chain is
    singular or unrealisable."""
    if "transient" in settings:
        lo, hi = settings["transient"]["rise_levels"]
        if not lo < hi:
            raise InputError(f"config field '{where}.transient.rise_levels': the lower level "
                             f"must be below the upper one, got {[lo, hi]}")
    for key, ex in settings["examples"].items():
        try:
            sens.design_lag_lead(ex["P_prime"], ex["K1_prime"], settings["xi0"], ex["KVN"])
        except ValueError as exc:
            raise InputError(f"config field '{where}.examples.{key}': {exc}") from None


def _designs(settings: dict[str, Any]) -> dict[str, tuple[dict[str, float], sens.LagLeadDesign]]:
    """The section 4 designs with the printed K1', keyed by example name."""
    check_settings(settings)
    out = {}
    for key, ex in settings["examples"].items():
        out[key] = (ex, sens.design_lag_lead(ex["P_prime"], ex["K1_prime"], settings["xi0"],
                                             ex["KVN"]))
    return out


def _omega0(ex: dict[str, float]) -> float:
    # P' = P/omega_0 fixes omega_0 once P is given.
    return ex["P"] / ex["P_prime"]


def _plant_label(ex: dict[str, float]) -> str:
    return f"G = {ex['K1']:g}/(s(s+{ex['P']:g}))"


def _entry_design(at: dict[str, Any]) -> sens.LagLeadDesign:
    """The design chain evaluated at an entry's own ``at:`` point."""
    return sens.design_lag_lead(at["P_prime"], at["K1_prime"], at["xi0"], at["KVN"])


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
        return sens.closed_loop_root_error(d)
    if out in ("fd_rel_error", "control_rel_error"):
        method = "numpy" if out == "fd_rel_error" else "control"
        fd = sens.finite_difference_sensitivity(d, at["fd_rel_step"], method=method)
        dsdp = sens.pole_sensitivity(d)
        return abs(fd - dsdp) / abs(dsdp)
    raise ValueError(f"sensitivity_table_examples: unknown output '{out}' in at:")


def _table_checks(settings: dict[str, Any], entries: dict[str, dict[str, Any]],
                  w: np.ndarray) -> tuple[dict[str, Any], dict[str, str]]:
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
    return obtained, notes


def _example_rows(key: str, ex: dict[str, float], design: sens.LagLeadDesign, h: float,
                  w: np.ndarray) -> list[dict[str, Any]]:
    """The printed-K1' and consistent-K1' rows of one section 4 example."""
    omega0 = _omega0(ex)
    dsdp = sens.pole_sensitivity(design)
    fd = sens.finite_difference_sensitivity(design, h, method="numpy")
    fd_ct = sens.finite_difference_sensitivity(design, h, method="control")
    ms, w_ms = sens.sensitivity_peak(design, w)
    rows = []
    for variant, K1p in (("printed K1'", ex["K1_prime"]),
                         ("consistent K1' = K1/omega0^2", ex["K1"] / omega0**2)):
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
            "closed_loop_root_error [-]": sens.closed_loop_root_error(design),
        })
    return rows


@target("sensitivity_table_examples", entries=True)
def table_examples(settings: dict[str, Any], entries: dict[str, dict[str, Any]]
                   ) -> TargetResult:
    """Section 4 worked examples: design chain, |ds_j/dP|, cross-checks and Ms."""
    designs = _designs(settings)
    h = settings["fd_rel_step"]
    w = grids.log10(settings["frequency"])
    obtained, notes = _table_checks(settings, entries, w)
    table = pd.DataFrame([row for key, (ex, d) in designs.items()
                          for row in _example_rows(key, ex, d, h, w)])
    parameters = (f"ξ0 = {settings['xi0']:g}; " + "; ".join(
        f"{k}: P' = {ex['P_prime']:g}, K1' = {ex['K1_prime']:g} (printed), KVN = {ex['KVN']:g}"
        for k, (ex, _) in designs.items()) + f"; finite-difference step dP'/P' = {h:g}")
    return TargetResult(table, _examples_figure(designs, w), obtained, notes, parameters)


def _examples_figure(designs: dict[str, tuple[dict[str, float], sens.LagLeadDesign]],
                     w: np.ndarray) -> Figure:
    fig, (ax_s, ax_w) = new_figure(1, 2, width=11.0, height=4.8)
    factors = np.linspace(0.7, 1.3, 61)
    for (key, (ex, d)), color in zip(designs.items(), ("C0", "C3"), strict=False):
        sj = d.dominant_root
        dsdp = sens.pole_sensitivity(d)
        # Exact path of the dominant root as the plant pole moves, compensator fixed ...
        exact = sens.dominant_root_path(d, factors)
        # ... against its first-order prediction s_j + (ds_j/dP) dP (eq. 3-4).
        linear = sj + dsdp * (factors - 1.0) * d.P
        ax_s.plot(exact.real, exact.imag, "-", color=color,
                  label=f"{key}: {_plant_label(ex)}, P′ = {d.P:g} — exact root")
        ax_s.plot(linear.real, linear.imag, "--", color=color, lw=1,
                  label=f"first order, $|ds_j/dP|$ = {abs(dsdp):.3f}")
        for f, marker in ((0.7, "<"), (1.3, ">")):
            k = int(np.argmin(np.abs(factors - f)))
            ax_s.plot(exact[k].real, exact[k].imag, marker, color=color, ms=6)
        ax_w.semilogx(w, np.abs(sens.sensitivity_function(d, w)), color=color,
                      label=f"{key} (P′ = {d.P:g})")
        ms, w_ms = sens.sensitivity_peak(d, w)
        ax_w.plot([w_ms], [ms], "o", color=color)
        ax_w.annotate(f"$M_s$ = {ms:.3f}", (w_ms, ms), textcoords="offset points",
                      xytext=(8, 4 if key == "ex1" else -12), color=color, fontsize=8)
    sj = next(iter(designs.values()))[1].dominant_root
    ax_s.plot(sj.real, sj.imag, "k*", ms=11, label=f"$s_j'$ = {sj.real:g} + j{sj.imag:.3f}")
    ax_s.set_xlabel(r"Re $s'$  ($s' = s/\omega_0$)")
    ax_s.set_ylabel(r"Im $s'$")
    ax_s.set_title("Dominant root as P → f·P, f = 0.7 (◀) … 1.3 (▶), compensator fixed",
                   fontsize=9)
    ax_s.set_aspect("equal", adjustable="datalim")
    ax_s.legend(fontsize=7, loc="best")
    ax_w.set_xlabel(r"$\omega' = \omega/\omega_0$")
    ax_w.set_ylabel(r"$|S(j\omega')| = |1/(1 + G H_1)|$")
    ax_w.set_title("Sensitivity function (modern comparison)", fontsize=9)
    ax_w.set_xlim(1e-2, 1e2)
    ax_w.legend(fontsize=8)
    return fig


@dataclass
class Fig4Data:
    """Fig. 4's curves: ``|ds_j/dP|`` over ``P_grid`` for each ``(KVN, xi0)`` needed."""

    P_grid: np.ndarray
    K1: float
    xi0: float
    family: list[float]
    curves: dict[tuple[float, float], np.ndarray]

    def spread(self, KVN: float, xi: float, P_range: list[float]) -> float:
        return sens.spread_on(self.P_grid, self.curves[KVN, xi], P_range)


def compute_fig4(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> Fig4Data:
    """The configured KVN family at xi0, and every (KVN, xi0) an entry's at: names."""
    check_settings(settings)
    xi0, cfg = settings["xi0"], settings["fig4"]
    P_grid = grids.linear(cfg["P_prime_grid"])
    K1 = next(iter(settings["examples"].values()))["K1_prime"]  # only K2 depends on it
    wanted = [(k, xi0) for k in cfg["KVN"]]
    for e in entries.values():
        at = e["at"]
        for key in ("KVN", "KVN_high", "KVN_low"):
            wanted += [(k, at["xi0"]) for k in at.get(key, [])]
    curves = {}
    for KVN, xi in wanted:
        if (KVN, xi) not in curves:
            curves[KVN, xi] = sens.sensitivity_curve(P_grid, K1, xi, KVN)
    return Fig4Data(P_grid, K1, xi0, list(cfg["KVN"]), curves)


def fig4_table(data: Fig4Data) -> pd.DataFrame:
    rows = []
    for KVN in data.family:
        designs = sens.sensitivity_sweep(data.P_grid, data.K1, data.xi0, KVN)
        for P, d, v in zip(data.P_grid, designs, data.curves[KVN, data.xi0], strict=True):
            rows.append({
                "KVN [2 xi0 Kv/omega0]": KVN, "P_prime [P/omega0]": P,
                "realisable": bool(np.isfinite(v)),
                "P3_prime [P3/omega0]": d.P3 if d else np.nan,
                "q3_prime [q3/omega0]": d.q3 if d else np.nan,
                "alpha_prime [alpha/omega0]": d.alpha if d else np.nan,
                "K1pK2 [K1 K2/omega0^2]": d.gain if d else np.nan,
                "abs_dsj_dP [-] (eq 3-4)": v,
            })
    return pd.DataFrame(rows)


def plot_fig4(data: Fig4Data, settings: dict[str, Any]) -> Figure:
    P_grid = data.P_grid
    example_kvn = {ex["KVN"] for ex in settings["examples"].values()}  # drawn bold
    full, below1 = [0.0, float(P_grid.max())], [0.0, 1.0]
    fig, ax = new_figure(width=8.0, height=5.2)
    for KVN in data.family:
        ax.plot(P_grid, data.curves[KVN, data.xi0], lw=1.8 if KVN in example_kvn else 1.1,
                label=(f"KVN = {KVN:g}  (spread: all P′ "
                       f"{100 * data.spread(KVN, data.xi0, full):.1f} %, "
                       f"P′<1 {100 * data.spread(KVN, data.xi0, below1):.1f} %)"))
    for key, ex in settings["examples"].items():
        if key in _PRINTED_FIG4_POINTS:
            ax.plot(ex["P_prime"], _PRINTED_FIG4_POINTS[key], "k*", ms=10,
                    label="printed §4 example" if key == "ex1" else None)
    ax.set_xlabel(r"$P' = P/\omega_0$")
    ax.set_ylabel(r"$|ds_j/dP|$  ($s_j' = -\xi_0 + j\sqrt{1-\xi_0^2}$)")
    ax.set_xlim(0, P_grid.max())
    ax.legend(fontsize=7, loc="lower left")
    return fig


def _fig4_checks(data: Fig4Data, entries: dict[str, dict[str, Any]]
                 ) -> tuple[dict[str, Any], dict[str, str]]:
    """Threshold entries (min_spread / max_spread) and the threshold-free comparison."""
    full, below1 = [0.0, float(data.P_grid.max())], [0.0, 1.0]

    def spreads_note(kvns: list[float], xi: float) -> str:
        return "; ".join(f"{k:g}: all P' {data.spread(k, xi, full):.3f}, P'<1 "
                         f"{data.spread(k, xi, below1):.3f}" for k in kvns)

    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e["at"]
        if "min_spread" in at or "max_spread" in at:
            s = {k: data.spread(k, at["xi0"], at["P_range"]) for k in at["KVN"]}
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
                high = min(data.spread(k, at["xi0"], P_range) for k in at["KVN_high"])
                low = max(data.spread(k, at["xi0"], P_range) for k in at["KVN_low"])
                verdicts.append((P_range, high, low))
            obtained[eid] = all(high > low for _, high, low in verdicts)
            notes[eid] = "; ".join(f"{r[0]:g}<P'<={r[1]:g}: min high {hi:.3f} vs max low "
                                   f"{lo:.3f} (ratio {hi / lo:.2f})" for r, hi, lo in verdicts)
    return obtained, notes


@target("sensitivity_fig4", entries=True)
def fig4(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Fig. 4: |ds_j/dP| against P' for a KVN family, realisable designs only."""
    data = compute_fig4(settings, entries)
    obtained, notes = _fig4_checks(data, entries)
    grid = settings["fig4"]["P_prime_grid"]
    parameters = (f"ξ0 = {data.xi0:g}; KVN family = {', '.join(f'{k:g}' for k in data.family)} "
                  f"(assumed); P' grid {grid['start']:g}..{grid['stop']:g} ({grid['num']} pts); "
                  f"gaps: P3' <= 0 or alpha' <= 0 (unrealisable) or singular at P' = 2 xi0/KVN; "
                  f"|ds_j/dP| depends on K1'K2 only (K1' irrelevant)")
    return TargetResult(fig4_table(data), plot_fig4(data, settings), obtained, notes,
                        parameters)


@dataclass
class TransientData:
    """Step responses of each section 4 design for each plant-pole factor."""

    t: np.ndarray
    designs: dict[str, tuple[dict[str, float], sens.LagLeadDesign]]
    factors: list[float]
    responses: dict[tuple[str, float], np.ndarray]
    rise_levels: list[float]

    def response(self, key: str, f: float) -> np.ndarray:
        if (key, f) not in self.responses:
            self.responses[key, f] = sens.step_response(self.designs[key][1], self.t, f)
        return self.responses[key, f]

    def metrics(self, key: str, f: float, band: float) -> sens.StepMetrics:
        return sens.step_metrics(self.t, self.response(key, f), 1.0, band, self.rise_levels)


def compute_transient(settings: dict[str, Any]) -> TransientData:
    cfg = settings["transient"]
    designs = _designs(settings)
    data = TransientData(np.linspace(0.0, cfg["t_end"], cfg["num"]), designs,
                         sorted({1.0, *cfg["P_factors"]}), {}, cfg["rise_levels"])
    for key in designs:
        for f in data.factors:
            data.response(key, f)
    return data


def transient_table(data: TransientData, settings: dict[str, Any]) -> pd.DataFrame:
    band = settings["transient"]["settling_band"]
    w = grids.log10(settings["frequency"])
    rows = []
    for key, (ex, d) in data.designs.items():
        for f in data.factors:
            m = data.metrics(key, f, band)
            ms, _ = sens.sensitivity_peak(d, w, f)
            rows.append(pd.DataFrame({
                "example": key, "plant": _plant_label(ex), "P_factor [-]": f,
                "P_prime [P/omega0]": d.P * f, "t_norm [omega0 t]": data.t,
                "y [e_o/e_i]": data.response(key, f),
                "rise_time_10_90 [omega0 t]": m.rise_time, "overshoot [%]": m.overshoot_pct,
                f"settling_time_{100 * band:g}pct [omega0 t]": m.settling_time,
                "settling_time_5pct [omega0 t]": data.metrics(key, f, 0.05).settling_time,
                "Ms [-]": ms,
            }))
    return pd.concat(rows, ignore_index=True)


def plot_transient(data: TransientData, settings: dict[str, Any]) -> Figure:
    cfg = settings["transient"]
    band = cfg["settling_band"]
    fig, axes = new_figure(1, len(data.designs), width=11.0, height=4.8, sharey=True)
    axes = np.atleast_1d(axes)
    for ax, (key, (ex, d)) in zip(axes, data.designs.items(), strict=True):
        for f in data.factors:
            m = data.metrics(key, f, band)
            name = "nominal P" if f == 1.0 else f"P × {f:g}"
            ax.plot(data.t, data.response(key, f), lw=1.8 if f == 1.0 else 1.2,
                    ls="-" if f == 1.0 else "--",
                    label=(f"{name} (P′ = {d.P * f:.3g}): $t_r$ = {m.rise_time:.3f}, "
                           f"OS = {m.overshoot_pct:.1f} %, $t_s$ = {m.settling_time:.2f}"))
        for level in (1 - band, 1 + band):
            ax.axhline(level, color="0.5", lw=0.6, ls=":")
        ax.set_title(f"{key}: {_plant_label(ex)}, P′ = {d.P:g} "
                     rf"($\omega_0$ = {_omega0(ex):g} rad/s)",
                     fontsize=9)
        ax.set_xlabel(r"$t' = \omega_0 t$")
        ax.set_xlim(0, min(cfg["t_end"], 20.0))
        ax.legend(fontsize=7, loc="lower right")
    axes[0].set_ylabel(r"$e_o/e_i$  (unit step)")
    return fig


def _transient_checks(data: TransientData, band: float, entries: dict[str, dict[str, Any]]
                      ) -> tuple[dict[str, Any], dict[str, str]]:
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e["at"]
        key, f = at["example"], at["P_factor"]
        if at["metric"] == "rise_worse":
            nom, per = data.metrics(key, 1.0, band), data.metrics(key, f, band)
            obtained[eid] = bool(per.rise_time > nom.rise_time)
            notes[eid] = (f"t_r {nom.rise_time:.4f} -> {per.rise_time:.4f} "
                          f"({100 * (per.rise_time / nom.rise_time - 1):+.1f} %); overshoot "
                          f"{nom.overshoot_pct:.2f} -> {per.overshoot_pct:.2f} %")
        elif at["metric"] == "settling_unchanged":
            b = at["settling_band"]
            nom, per = data.metrics(key, 1.0, b), data.metrics(key, f, b)
            rel = per.settling_time / nom.settling_time - 1
            obtained[eid] = bool(abs(rel) <= at["max_rel_change"])
            n5, p5 = data.metrics(key, 1.0, 0.05), data.metrics(key, f, 0.05)
            notes[eid] = (f"t_s ({100 * b:g} %) {nom.settling_time:.4f} -> "
                          f"{per.settling_time:.4f} ({100 * rel:+.1f} %, bound "
                          f"{100 * at['max_rel_change']:g} %); with 5 %: {n5.settling_time:.4f}"
                          f" -> {p5.settling_time:.4f}")
        else:
            raise ValueError(f"sensitivity_transient: unknown metric '{at['metric']}' ({eid})")
    return obtained, notes


@target("sensitivity_transient", entries=True)
def transient(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    """Unit-step responses, nominal and with the plant pole P perturbed (compensator fixed)."""
    band = settings["transient"]["settling_band"]
    data = compute_transient(settings)
    obtained, notes = _transient_checks(data, band, entries)
    omegas = ", ".join(f"{k}: {_omega0(ex):g} rad/s" for k, (ex, _) in data.designs.items())
    parameters = (f"ξ0 = {settings['xi0']:g}; compensators of §4 designed for the nominal P; "
                  f"P factors {', '.join(f'{f:g}' for f in data.factors)} (assumed); t_r 10–90 "
                  f"%, t_s ±{100 * band:g} % (dotted band); time t′ = ω0 t, t = t′/ω0 with "
                  f"ω0 = P/P′ ({omegas})")
    return TargetResult(transient_table(data, settings), plot_transient(data, settings),
                        obtained, notes, parameters)
