"""Builders of 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」 (NAL TR-462).

``settings`` is (part of) the ``hydraulic`` section of ``config/config.yaml``. The model
and solvers live in :mod:`servorepro.hydraulic`; the shared step ``hydraulic_sweep`` runs
the grid once, and these functions only assemble tables, figures and checked values.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..figures import new_figure
from ..fileio import atomic_path
from ..hydraulic import SoftServo, analysis, solve_reference
from ..hydraulic.analysis import (
    any_overshoot_rf,
    bracket_rf,
    critical_rf,
    lookup,
    min_rf_on_grid,
)
from ..pipeline import TargetResult, step, target

_LABEL = {"as_written": "model as written",
          "relief_clip": "relief-valve clip + valve saturation"}


def _fast_kwargs(settings: dict[str, Any]) -> dict[str, Any]:
    return dict(settings["fast"])


def _read_sweep(path: Path) -> pd.DataFrame:
    return pd.read_csv(path)


@step("hydraulic_sweep")
def run_sweep(settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """The Table 1 grid (plus tau 0.6, 0.8) solved once for all targets; one chunk of it
    when ``settings["chunk"] = {"index": i, "count": n}`` (scatter/gather over jobs)."""
    g = settings["grid"]
    chunk = settings.get("chunk", {"index": 0, "count": 1})
    df = analysis.sweep(g["tau"], g["C_L"], g["R_f"], settings["treatment"],
                        fast=_fast_kwargs(settings), reference=settings["reference"],
                        chunk=(chunk["index"], chunk["count"]))
    with atomic_path(outputs["sweep"]) as tmp:
        df.to_csv(tmp, index=False)


def _treatment_note(df: pd.DataFrame) -> str:
    t = str(df["treatment"].iloc[0])
    return f"treatment: {_LABEL[t]} ({t}); sweep solver: {df['solver'].iloc[0]}"


@target("hydraulic_table1", inputs=("sweep",))
def table1(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    g = settings["grid"]
    fig, axes = new_figure(1, 2, width=11.0, height=4.6)
    r0 = df[np.isclose(df["R_f"], 0.0)]
    for ax, col, title in ((axes[0], "G", "G = max|d²Y/dT²| at R_f = 0"),
                           (axes[1], "max_abs_P", "max|P| = C_L G at R_f = 0 (>1: cavitation)")):
        piv = r0.pivot(index="C_L", columns="tau", values=col)
        im = ax.pcolormesh(np.arange(piv.shape[1]), np.arange(piv.shape[0]),
                           np.log10(piv.to_numpy()), shading="nearest", cmap="viridis")
        fig.colorbar(im, ax=ax, label=f"log10 {col}")
        ax.set_xticks(np.arange(piv.shape[1]), [f"{t:g}" for t in piv.columns], fontsize=7)
        ax.set_yticks(np.arange(piv.shape[0]), [f"{c:g}" for c in piv.index], fontsize=7)
        ax.set_xlabel("τ")
        ax.set_ylabel("C_L")
        ax.set_title(title, fontsize=9)
        ax.grid(False)
    invalid = r0.pivot(index="C_L", columns="tau", values="valid").to_numpy() == 0
    yy, xx = np.nonzero(invalid)
    axes[1].plot(xx, yy, "wx", ms=4, label="|P| > 1")
    axes[1].legend(fontsize=7, loc="upper left")
    n_grid = len(g["tau"]) * len(g["C_L"]) * len(g["R_f"])
    obtained = {
        "table1.n_runs": int(len(df)),
        "table1.all_settled": bool(df["settled"].all()),
        "table1.n_cavitating": int((~df["valid"].astype(bool)).sum()),
        "table1.n_resaturating": int((df["max_abs_Z"] > 1.0 + 1e-9).sum()),
    }
    notes = {
        "table1.n_runs": f"config grid {len(g['tau'])} τ x {len(g['C_L'])} C_L x "
                         f"{len(g['R_f'])} R_f = {n_grid}",
        "table1.n_cavitating": f"max |P| up to {df['max_abs_P'].max():.3g} "
                               f"({_treatment_note(df)})",
    }
    params = (f"τ ∈ {g['tau']}, C_L ∈ {g['C_L']}, R_f ∈ {g['R_f']}; initial state eq (19); "
              + _treatment_note(df))
    return TargetResult(df, fig, obtained, notes, params)


def _trajectory(settings: dict[str, Any], tau: float, C_L: float, R_f: float, n: int = 400
                ) -> tuple[Any, dict[str, np.ndarray]]:
    servo = SoftServo(tau, C_L, R_f, settings["treatment"])
    out, traj = solve_reference(servo, samples_per_segment=n, **settings["reference"])
    return out, traj.arrays(servo)


@target("hydraulic_fig7", inputs=("sweep",))
def fig7(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    f7 = settings["fig7"]
    quantities = [("Z", "Z (valve input)"), ("X", "X (spool)"), ("Y", "Y (cylinder)"),
                  ("V", "Ẏ = V"), ("A", "Ÿ (acceleration)")]
    fig, axes = new_figure(len(quantities), len(f7["tau"]), width=5.2 * len(f7["tau"]),
                           height=10.5, sharex=True)
    axes = np.asarray(axes).reshape(len(quantities), len(f7["tau"]))
    rows, worst, z0_err, a0_err, settled = [], 0.0, 0.0, 0.0, True
    for col, tau in enumerate(f7["tau"]):
        for r in f7["R_f"]:
            out, a = _trajectory(settings, tau, f7["C_L"], r)
            keep = a["T"] <= f7["t_end"]
            for q, (key, label) in enumerate(quantities):
                axes[q, col].plot(a["T"][keep], a[key][keep], lw=1, label=f"R_f = {r:g}")
                axes[q, col].set_ylabel(label, fontsize=8)
            g_fast = lookup(df, "G", tau=tau, C_L=f7["C_L"], R_f=r)
            worst = max(worst, abs(g_fast / out.G - 1.0))
            z0_err = max(z0_err, abs(a["Z"][0] - 1.0))
            a0_err = max(a0_err, abs(a["A"][0]))
            settled &= out.settled
            rows.append(pd.DataFrame({"tau": tau, "C_L": f7["C_L"], "R_f": r,
                                      "T": a["T"], "Z": a["Z"], "X": a["X"], "Y": a["Y"],
                                      "V": a["V"], "dV_dT": a["A"]}))
        axes[0, col].set_title(f"図7({'ab'[col] if col < 2 else col}) C_L = {f7['C_L']:g}, "
                               f"τ = {tau:g}", fontsize=9)
        axes[-1, col].set_xlabel("T")
    axes[2, 0].legend(fontsize=7)
    obtained = {"fig7.z0_is_one": z0_err, "fig7.acc0_is_zero": a0_err,
                "fig7.settled": bool(settled), "fig7.fast_vs_reference_g": worst}
    notes = {"fig7.fast_vs_reference_g": "max relative difference of G between the sweep "
                                         "(fast solver) and these reference-solver runs"}
    params = (f"C_L = {f7['C_L']:g}, τ ∈ {f7['tau']}, R_f ∈ {f7['R_f']}; reference solver "
              f"{settings['reference']['method']} with exact lock crossing; "
              + _treatment_note(df))
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained, notes, params)


def _monotone(values: np.ndarray, decreasing: bool) -> bool:
    d = np.diff(values)
    return bool(np.all(d < 0) if decreasing else np.all(d > 0))


@target("hydraulic_fig8", inputs=("sweep",))
def fig8(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    f8 = settings["fig8"]
    rf = np.sort(df["R_f"].unique())
    ncol = max(len(f8["tau_fixed"]), len(f8["C_L_fixed"]))
    fig, axes = new_figure(2, ncol, width=4.0 * ncol, height=7.6, sharey="row")
    axes = np.asarray(axes).reshape(2, ncol)
    dec_rf, dec_tau, inc_cl = True, True, True
    tau_violations: list[str] = []
    for k, tau in enumerate(f8["tau_fixed"]):
        for c in f8["C_L_family"]:
            g = np.array([lookup(df, "G", tau=tau, C_L=c, R_f=r) for r in rf])
            dec_rf &= _monotone(g, decreasing=True)
            axes[0, k].plot(rf, g, "o-", ms=3, label=f"C_L = {c:g}")
        gs = np.array([[lookup(df, "G", tau=tau, C_L=c, R_f=r) for c in f8["C_L_family"]]
                       for r in rf])
        inc_cl &= all(_monotone(row, decreasing=False) for row in gs)
        axes[0, k].set_title(f"図8(a, {'i' * (k + 1) if k < 3 else k}) τ = {tau:g}", fontsize=9)
        axes[0, k].set_xlabel("R_f")
        axes[0, k].legend(fontsize=7)
    for k, c in enumerate(f8["C_L_fixed"]):
        for tau in f8["tau_family"]:
            g = np.array([lookup(df, "G", tau=tau, C_L=c, R_f=r) for r in rf])
            axes[1, k].plot(rf, g, "o-", ms=3, label=f"τ = {tau:g}")
        gs = np.array([[lookup(df, "G", tau=t, C_L=c, R_f=r) for t in f8["tau_family"]]
                       for r in rf])
        for r, row in zip(rf, gs, strict=True):
            if not _monotone(row, decreasing=True):
                dec_tau = False
                tau_violations.append(f"C_L={c:g}, R_f={r:g}: G = "
                                      + ", ".join(f"{g:.5f}" for g in row))
        axes[1, k].set_title(f"図8(b, {'i' * (k + 1) if k < 3 else k}) C_L = {c:g}", fontsize=9)
        axes[1, k].set_xlabel("R_f")
        axes[1, k].legend(fontsize=7)
    axes[0, 0].set_ylabel("G = |Ÿ|max")
    axes[1, 0].set_ylabel("G = |Ÿ|max")
    taus = sorted(set(f8["tau_fixed"]) | set(f8["tau_family"]))
    cls = sorted(set(f8["C_L_family"]) | set(f8["C_L_fixed"]))
    table = df[df["tau"].round(9).isin(np.round(taus, 9)) & df["C_L"].round(9).isin(
        np.round(cls, 9))].reset_index(drop=True)
    obtained = {"fig8.g_decreases_with_rf": dec_rf, "fig8.g_decreases_with_tau": dec_tau,
                "fig8.g_increases_with_cl": inc_cl}
    params = (f"(a) τ ∈ {f8['tau_fixed']}, C_L ∈ {f8['C_L_family']}; (b) C_L ∈ "
              f"{f8['C_L_fixed']}, τ ∈ {f8['tau_family']}; R_f grid of 表1; "
              + _treatment_note(df))
    notes = {"fig8.g_decreases_with_tau": (f"not monotone in τ = {f8['tau_family']} at "
                                           + "; ".join(tau_violations)) if tau_violations
             else f"monotone at every R_f, τ ∈ {f8['tau_family']}"}
    return TargetResult(table, fig, obtained, notes, params)


@target("hydraulic_fig9", inputs=("sweep",))
def fig9(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    f9 = settings["fig9"]
    nr, nc = len(f9["C_L"]), len(f9["tau"])
    fig, axes = new_figure(nr, nc, width=4.0 * nc, height=3.4 * nr)
    axes = np.asarray(axes).reshape(nr, nc)
    rows, peak = [], {}
    for i, c in enumerate(f9["C_L"]):
        for j, tau in enumerate(f9["tau"]):
            ax = axes[i, j]
            for r in f9["R_f"]:
                out, a = _trajectory(settings, tau, c, r)
                ax.plot(a["Y"], a["V"], lw=1, label=f"R_f = {r:g}")
                peak[(c, tau, r)] = out.delta_Y
                rows.append(pd.DataFrame({"C_L": c, "tau": tau, "R_f": r, "T": a["T"],
                                          "Y": a["Y"], "V": a["V"]}))
            ax.axvline(0.0, color="k", lw=0.6)
            ax.set_title(f"図9({'abc'[i] if i < 3 else i}, {'i' * (j + 1) if j < 3 else j}) "
                         f"C_L = {c:g}, τ = {tau:g}", fontsize=9)
            ax.set_xlabel("Y")
            ax.set_ylabel("Ẏ")
    axes[0, 0].legend(fontsize=7)
    thr = settings["table2"]["delta_y_max"]
    c_small, t_small, t_large = min(f9["C_L"]), min(f9["tau"]), max(f9["tau"])
    rf0 = min(f9["R_f"])
    small = max(peak[(c_small, t_small, r)] for r in f9["R_f"])
    dec = all(_monotone(np.array([peak[(c, t, r)] for r in sorted(f9["R_f"])
                                  if peak[(c, t, r)] > 0] or [0.0]), decreasing=True)
              or all(peak[(c, t, r)] == 0 for r in f9["R_f"])
              for c in f9["C_L"] for t in f9["tau"])
    obtained = {
        "fig9.small_cl_tau_no_visible_overshoot": small,
        "fig9.large_tau_overshoots": peak[(c_small, t_large, rf0)],
        "fig9.overshoot_decreases_with_rf": bool(dec),
        "fig9.fast_vs_reference_dy": max(abs(peak[k] - lookup(df, "delta_Y", tau=k[1],
                                                               C_L=k[0], R_f=k[2]))
                                         for k in peak),
    }
    notes = {"fig9.small_cl_tau_no_visible_overshoot":
             f"largest ΔY over the R_f family at C_L = {c_small:g}, τ = {t_small:g} "
             f"(visibility criterion ΔY <= {thr:g} of 表2)"}
    params = (f"C_L ∈ {f9['C_L']}, τ ∈ {f9['tau']}, R_f ∈ {f9['R_f']}; start Y = -1-R_f, "
              "Ẏ = 1; " + _treatment_note(df))
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained, notes, params)


# Printed Table 2 (rows tau, columns C_L): the minimum R_f without overshoot.
_TABLE2 = {0.3: [0.0, 0.0, 0.0, 0.0], 0.4: [0.2, 0.2, 0.2, 0.2],
           0.6: [0.2, 0.4, 0.4, 0.4], 0.8: [0.4, 0.6, 0.6, 0.6]}


def _cell_id(tau: float, c: float) -> str:
    return f"table2.tau{tau:g}_cl{c:g}".replace("0.", "0")


@target("hydraulic_table2", inputs=("sweep",))
def table2(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    t2 = settings["table2"]
    thr = t2["delta_y_max"]
    rf_grid = np.round(np.arange(0.0, t2["R_f_max"] + 1e-9, t2["R_f_step"]), 10)
    T, C = np.meshgrid(t2["tau"], t2["C_L"], indexing="ij")
    brackets = np.array([bracket_rf(df, t, c, thr) for t, c in zip(T.ravel(), C.ravel(),
                                                                    strict=True)])
    exact = critical_rf(T.ravel(), C.ravel(), thr, brackets[:, 0], brackets[:, 1],
                        **_fast_kwargs(settings)).reshape(T.shape)
    rows, obtained, notes = [], {}, {}
    for i, tau in enumerate(t2["tau"]):
        for j, c in enumerate(t2["C_L"]):
            got = min_rf_on_grid(df, tau, c, rf_grid, thr)
            printed = _TABLE2.get(round(tau, 9), [np.nan] * 4)[j] if j < 4 else np.nan
            dy_printed = (lookup(df, "delta_Y", tau=tau, C_L=c, R_f=printed)
                          if np.isfinite(printed) else np.nan)
            rows.append({"tau": tau, "C_L": c, "R_f_min_grid": got,
                         "R_f_critical_exact": float(exact[i, j]),
                         "R_f_any_overshoot": float(any_overshoot_rf(tau)),
                         "R_f_printed": printed, "delta_Y_at_printed_R_f": dy_printed,
                         "delta_Y_at_R_f0": lookup(df, "delta_Y", tau=tau, C_L=c, R_f=0.0),
                         "criterion": f"delta_Y <= {thr:g}, R_f grid step {t2['R_f_step']:g}"})
            cid = _cell_id(tau, c)
            obtained[cid] = got
            notes[cid] = (f"exact critical R_f (ΔY = {thr:g}) = {exact[i, j]:.4f}; ΔY at the "
                          f"printed R_f = {dy_printed:.4f}; any-overshoot bound "
                          f"2√τ-1 = {float(any_overshoot_rf(tau)):.4f}")
    table = pd.DataFrame(rows)
    fig, ax = new_figure(1, 1, width=7.5, height=4.8)
    for c in t2["C_L"]:
        sub = table[np.isclose(table["C_L"], c)]
        ax.plot(sub["tau"], sub["R_f_critical_exact"], "o-", label=f"exact, C_L = {c:g}")
    ax.plot(t2["tau"], [float(any_overshoot_rf(t)) for t in t2["tau"]], "k--",
            label="no overshoot at all: 2√τ - 1")
    for tau, vals in _TABLE2.items():
        ax.plot([tau] * len(vals), vals, "rs", mfc="none", ms=9)
    ax.plot([], [], "rs", mfc="none", label="表2 printed")
    ax.set_xlabel("τ")
    ax.set_ylabel(f"minimum R_f (ΔY <= {thr:g})")
    ax.legend(fontsize=7)
    params = (f"criterion ΔY <= {thr:g} on an R_f grid of step {t2['R_f_step']:g}; τ ∈ "
              f"{t2['tau']}, C_L ∈ {t2['C_L']}; " + _treatment_note(df))
    return TargetResult(table, fig, obtained, notes, params)


@target("hydraulic_text_values", inputs=("sweep",))
def text_values(settings: dict[str, Any], sweep: Path) -> TargetResult:
    df = _read_sweep(sweep)
    tv = settings["text_values"]
    base = {"tau": tv["tau"], "C_L": tv["C_L"], "R_f": tv["R_f"]}

    def ratio(key: str, pair: list[float], **fixed: float) -> float:
        p = {**base, **fixed}
        lo, hi = ({**p, key: v} for v in pair)
        return lookup(df, "G", **hi) / lookup(df, "G", **lo)

    def spread(key: str, pair: list[float], over: str) -> str:
        vals = {v: ratio(key, pair, **{over: v}) for v in np.sort(df[over].unique())}
        lo = min(vals, key=vals.get)
        hi = max(vals, key=vals.get)
        return (f"at {base}; spread over {over} in the sweep: {vals[lo]:.3f} ({over}={lo:g}) "
                f"to {vals[hi]:.3f} ({over}={hi:g})")

    sub = {k: v for k, v in base.items()}
    obtained = {
        "text.ratio_rf": ratio("R_f", tv["R_f_pair"]),
        "text.ratio_tau": ratio("tau", tv["tau_pair"]),
        "text.ratio_cl": ratio("C_L", tv["C_L_pair"]),
    }
    notes = {
        "text.ratio_rf": spread("R_f", tv["R_f_pair"], "tau"),
        "text.ratio_tau": spread("tau", tv["tau_pair"], "R_f"),
        "text.ratio_cl": spread("C_L", tv["C_L_pair"], "tau"),
    }
    rows = [{"quantity": k, "value": v, **sub} for k, v in obtained.items()]
    ref_diff = 0.0
    for tau, tag in ((tv["overshoot_tau"], "tau06"), (tv["caption_tau"], "tau08")):
        for c in tv["overshoot_C_L"]:
            eid = f"text.overshoot_cl{c:g}_{tag}".replace("0.", "0")
            dy = lookup(df, "delta_Y", tau=tau, C_L=c, R_f=0.0)
            out, _ = solve_reference(SoftServo(tau, c, 0.0, settings["treatment"]),
                                     **settings["reference"])
            ref_diff = max(ref_diff, abs(dy - out.delta_Y))
            obtained[eid] = dy
            rows.append({"quantity": eid, "value": dy, "tau": tau, "C_L": c, "R_f": 0.0})
    obtained["text.fast_vs_reference_dy"] = ref_diff
    table = pd.DataFrame(rows)
    fig, (ax1, ax2) = new_figure(1, 2, width=10.0, height=4.2)
    ids = list(obtained)[:3]
    printed = [0.6, 0.83, 1.25]
    ax1.bar(np.arange(3) - 0.2, printed, 0.4, label="printed (§5.1)")
    ax1.bar(np.arange(3) + 0.2, [obtained[i] for i in ids], 0.4, label="computed")
    ax1.set_xticks(np.arange(3), ["G(R_f=1)/G(0)", "G(τ=0.8)/G(0.3)", "G(C_L=1)/G(0.25)"],
                   fontsize=8)
    ax1.legend(fontsize=7)
    ax1.set_title("§5.1 ratios of G", fontsize=9)
    os_ids = [k for k in obtained if k.startswith("text.overshoot")]
    ax2.bar(np.arange(len(os_ids)), [obtained[k] for k in os_ids], 0.6)
    ax2.axhline(0.13, color="r", ls="--", lw=0.8, label="printed 0.13")
    ax2.axhline(0.19, color="m", ls="--", lw=0.8, label="printed 0.19")
    ax2.set_xticks(np.arange(len(os_ids)), [k.replace("text.overshoot_", "") for k in os_ids],
                   fontsize=7)
    ax2.set_ylabel("ΔY at R_f = 0")
    ax2.legend(fontsize=7)
    ax2.set_title("§5.2 overshoots", fontsize=9)
    params = (f"ratios at τ = {tv['tau']:g}, C_L = {tv['C_L']:g}, R_f = {tv['R_f']:g} (the "
              f"parameter not varied); overshoots at R_f = 0, τ = {tv['overshoot_tau']:g} "
              f"and {tv['caption_tau']:g}; " + _treatment_note(df))
    return TargetResult(table, fig, obtained, notes, params)
