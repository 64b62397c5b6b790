"""Builders of 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」 (NAL TR-462).

``settings`` is (part of) the ``hydraulic`` section of ``config/config.yaml``. The model
and solvers live in :mod:`servorepro.hydraulic`; the shared step ``hydraulic_sweep`` runs
the grid once, and every target reads it (refused unless complete for ``settings["grid"]``);
the step ``hydraulic_trajectories`` solves the reference time histories of Figs 7 and 9
once for both.
A figure is ``compute_<fig>`` (numerics through the library), ``plot_<fig>`` and
``<fig>_checks`` (the entries' values at their ``at:`` points), composed by the builder.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ..figures import new_figure
from ..fileio import InputError, atomic_path
from ..hydraulic import SoftServo, Trajectory, analysis, solve_reference
from ..hydraulic.analysis import (
    any_overshoot_rf,
    bisect_delta_y,
    bracket_rf,
    cube,
    lookup,
    min_rf_on_grid,
    monotone_violations,
    pair_ratio,
    rf_bisection,
    tau_bisection,
    threshold_scan,
)
from ..progress import Progress
from ..reference import agrees
from ..registry import TargetResult, step, target

log = logging.getLogger(__name__)

# Drawn names of the sweep columns shown as colour maps (the CSV keeps the column names).
_COLOUR_LABEL = {"G": "$G$", "max_abs_P": r"$\max|P|$"}
_LABEL = {"as_written": "model as written",
          "relief_clip": "relief-valve clip + valve saturation"}


def _fast_kwargs(settings: dict[str, Any]) -> dict[str, Any]:
    return dict(settings["fast"])


def _read_sweep(path: Path, settings: dict[str, Any]) -> pd.DataFrame:
    return analysis.read_sweep(path, settings["grid"])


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
    df = _read_sweep(sweep, settings)
    g = settings["grid"]
    fig, axes = new_figure(1, 2, width=11.0, height=4.6)
    r0 = df[np.isclose(df["R_f"], 0.0)]
    for ax, col, title in ((axes[0], "G", r"$G = \max|d^2Y/dT^2|$ at $R_f = 0$"),
                           (axes[1], "max_abs_P",
                            r"$\max|P| = C_L G$ at $R_f = 0$ (>1: cavitation)")):
        piv = r0.pivot(index="C_L", columns="tau", values=col)
        im = ax.pcolormesh(np.arange(piv.shape[1]), np.arange(piv.shape[0]),
                           np.log10(piv.to_numpy()), shading="nearest", cmap="viridis")
        fig.colorbar(im, ax=ax, label=f"log10 {_COLOUR_LABEL.get(col, col)}")
        ax.set_xticks(np.arange(piv.shape[1]), [f"{t:g}" for t in piv.columns], fontsize=7)
        ax.set_yticks(np.arange(piv.shape[0]), [f"{c:g}" for c in piv.index], fontsize=7)
        ax.set_xlabel("τ")
        ax.set_ylabel(r"$C_L$")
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


# Dense-output samples per segment of the reference trajectories (Figs 7 and 9).
_SAMPLES = 400


def fig7_cases(f7: dict[str, Any]) -> list[tuple[float, float, float]]:
    """``(C_L, tau, R_f)`` of the Fig 7 runs."""
    return [(f7["C_L"], tau, r) for tau in f7["tau"] for r in f7["R_f"]]


def fig9_cases(f9: dict[str, Any]) -> list[tuple[float, float, float]]:
    """``(C_L, tau, R_f)`` of the Fig 9 runs."""
    return [(c, tau, r) for c in f9["C_L"] for tau in f9["tau"] for r in f9["R_f"]]


@step("hydraulic_trajectories")
def run_trajectories(settings: dict[str, Any], outputs: dict[str, Path]) -> None:
    """Reference-solver time histories (exact lock crossing) of every Fig 7 and Fig 9 case,
    solved once for both figures: one row per sample, with the run's G, ΔY and settling."""
    cases = list(dict.fromkeys(fig7_cases(settings["fig7"]) + fig9_cases(settings["fig9"])))
    progress = Progress("Fig 7/9 trajectories (reference solver)", len(cases), log)
    frames = []
    for c, tau, r in cases:
        out, traj = solve_reference(SoftServo(tau, c, r, settings["treatment"]),
                                    samples_per_segment=_SAMPLES, **settings["reference"])
        samples = {k: np.concatenate(getattr(traj, k)) for k in ("T", "Y", "V", "X")}
        frames.append(pd.DataFrame({"C_L": c, "tau": tau, "R_f": r, **samples, "G": out.G,
                                    "delta_Y": out.delta_Y, "settled": out.settled}))
        progress.advance()
    progress.done()
    with atomic_path(outputs["sweep"]) as tmp:
        pd.concat(frames, ignore_index=True).to_csv(tmp, index=False)


@dataclass
class ReferenceRun:
    """One reference trajectory: the run's ``G``, ``delta_Y``, ``settled`` and the sampled
    columns of :meth:`servorepro.hydraulic.Trajectory.arrays`."""

    G: float
    delta_Y: float
    settled: bool
    arrays: dict[str, np.ndarray]


def read_trajectories(path: Path, cases: list[tuple[float, float, float]], treatment: str
                      ) -> dict[tuple[float, float, float], ReferenceRun]:
    """The runs ``cases`` (``(C_L, tau, R_f)``) of :func:`run_trajectories`, refused unless
    every one is in the file (values read back exactly)."""
    df = pd.read_csv(path)
    runs = {}
    for c, tau, r in cases:
        rows = df[np.isclose(df["C_L"], c) & np.isclose(df["tau"], tau) & np.isclose(df["R_f"], r)]
        if rows.empty:
            raise InputError(f"trajectory file {path} has no run at C_L = {c:g}, tau = {tau:g}, "
                             f"R_f = {r:g}; expected the Fig 7 and Fig 9 cases of the config")
        servo = SoftServo(tau, c, r, treatment)
        traj = Trajectory(*([rows[k].to_numpy()] for k in ("T", "Y", "V", "X")))
        first = rows.iloc[0]
        runs[(c, tau, r)] = ReferenceRun(float(first["G"]), float(first["delta_Y"]),
                                         bool(first["settled"]), traj.arrays(servo))
    return runs


@target("hydraulic_fig7", inputs=("sweep", "trajectories"))
def fig7(settings: dict[str, Any], sweep: Path, trajectories: Path) -> TargetResult:
    df = _read_sweep(sweep, settings)
    f7 = settings["fig7"]
    runs = read_trajectories(trajectories, fig7_cases(f7), settings["treatment"])
    quantities = [("Z", "Z (valve input)"), ("X", "X (spool)"), ("Y", "Y (cylinder)"),
                  ("V", r"$\dot{Y} = V$"), ("A", r"$\ddot{Y}$ (acceleration)")]
    fig, axes = new_figure(len(quantities), len(f7["tau"]), width=5.2 * len(f7["tau"]),
                           height=10.5, sharex=True)
    axes = np.asarray(axes).reshape(len(quantities), len(f7["tau"]))
    rows, worst, z0_err, a0_err, settled = [], 0.0, 0.0, 0.0, True
    for col, tau in enumerate(f7["tau"]):
        for r in f7["R_f"]:
            out = runs[(f7["C_L"], tau, r)]
            a = out.arrays
            keep = a["T"] <= f7["t_end"]
            for q, (key, label) in enumerate(quantities):
                axes[q, col].plot(a["T"][keep], a[key][keep], lw=1, label=rf"$R_f$ = {r:g}")
                axes[q, col].set_ylabel(label, fontsize=8)
            g_fast = lookup(df, "G", tau=tau, C_L=f7["C_L"], R_f=r)
            worst = max(worst, abs(g_fast / out.G - 1.0))
            z0_err = max(z0_err, abs(a["Z"][0] - 1.0))
            a0_err = max(a0_err, abs(a["A"][0]))
            settled &= out.settled
            rows.append(pd.DataFrame({"tau": tau, "C_L": f7["C_L"], "R_f": r,
                                      "T": a["T"], "Z": a["Z"], "X": a["X"], "Y": a["Y"],
                                      "V": a["V"], "dV_dT": a["A"]}))
        axes[0, col].set_title(f"図7({'ab'[col] if col < 2 else col}) $C_L$ = {f7['C_L']:g}, "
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


def _at(entries: dict[str, dict[str, Any]], eid: str) -> dict[str, Any]:
    if eid not in entries or "at" not in entries[eid]:
        raise KeyError(f"reference entry {eid!r} with an 'at:' evaluation point is missing")
    return entries[eid]["at"]


@dataclass
class Fig8Data:
    """G against R_f: ``curves[(tau, C_L)]`` on the sweep's ``rf`` grid."""

    rf: np.ndarray
    curves: dict[tuple[float, float], np.ndarray]


def compute_fig8(f8: dict[str, Any], df: pd.DataFrame) -> Fig8Data:
    """The G(R_f) curves of both Fig 8 rows, read from the sweep."""
    rf = np.sort(df["R_f"].unique())
    pairs = ([(t, c) for t in f8["tau_fixed"] for c in f8["C_L_family"]]
             + [(t, c) for c in f8["C_L_fixed"] for t in f8["tau_family"]])
    return Fig8Data(rf, {(t, c): np.array([lookup(df, "G", tau=t, C_L=c, R_f=r) for r in rf])
                         for t, c in dict.fromkeys(pairs)})


def plot_fig8(data: Fig8Data, f8: dict[str, Any]) -> Figure:
    """(a) G(R_f) per C_L at fixed tau; (b) per tau at fixed C_L."""
    ncol = max(len(f8["tau_fixed"]), len(f8["C_L_fixed"]))
    fig, axes = new_figure(2, ncol, width=4.0 * ncol, height=7.6, sharey="row")
    axes = np.asarray(axes).reshape(2, ncol)
    for k, tau in enumerate(f8["tau_fixed"]):
        for c in f8["C_L_family"]:
            axes[0, k].plot(data.rf, data.curves[(tau, c)], "o-", ms=3, label=f"$C_L$ = {c:g}")
        axes[0, k].set_title(f"図8(a, {'i' * (k + 1) if k < 3 else k}) τ = {tau:g}", fontsize=9)
    for k, c in enumerate(f8["C_L_fixed"]):
        for tau in f8["tau_family"]:
            axes[1, k].plot(data.rf, data.curves[(tau, c)], "o-", ms=3, label=f"τ = {tau:g}")
        axes[1, k].set_title(f"図8(b, {'i' * (k + 1) if k < 3 else k}) $C_L$ = {c:g}", fontsize=9)
    for row, n in ((0, len(f8["tau_fixed"])), (1, len(f8["C_L_fixed"]))):
        for k in range(n):
            axes[row, k].set_xlabel(r"$R_f$")
            axes[row, k].legend(fontsize=7)
        axes[row, 0].set_ylabel(r"$G = |\ddot{Y}|_{\max}$")
    return fig


def fig8_checks(data: Fig8Data, f8: dict[str, Any], df: pd.DataFrame,
                entries: dict[str, dict[str, Any]]) -> tuple[dict[str, Any], dict[str, str]]:
    """Monotonicity of G in R_f, C_L and tau on the Fig 8 curves, and the §5.1 saturation."""
    dec_rf = all(_monotone(data.curves[(t, c)], decreasing=True)
                 for t in f8["tau_fixed"] for c in f8["C_L_family"])
    inc_cl = all(_monotone(row, decreasing=False) for t in f8["tau_fixed"]
                 for row in np.array([data.curves[(t, c)] for c in f8["C_L_family"]]).T)
    tau_violations = []
    for c in f8["C_L_fixed"]:
        gs = np.array([data.curves[(t, c)] for t in f8["tau_family"]]).T
        for r, row in zip(data.rf, gs, strict=True):
            if not _monotone(row, decreasing=True):
                tau_violations.append(f"C_L={c:g}, R_f={r:g}: G = "
                                      + ", ".join(f"{g:.5f}" for g in row))
    # §5.1 "その低下傾向は次第に飽和しかける": the decrease of G per unit τ shrinks from one
    # interval of the τ list to the next, at the point of the τ ratio.
    sat = _at(entries, "fig8.g_tau_decrease_saturates")
    ts = np.asarray(sat["tau"], dtype=float)
    gt = np.array([lookup(df, "G", tau=t, C_L=sat["C_L"], R_f=sat["R_f"]) for t in ts])
    slope = -np.diff(gt) / np.diff(ts)
    obtained = {"fig8.g_decreases_with_rf": dec_rf,
                "fig8.g_decreases_with_tau": not tau_violations,
                "fig8.g_increases_with_cl": inc_cl,
                "fig8.g_tau_decrease_saturates": bool(np.all(slope > 0)
                                                      and np.all(np.diff(slope) < 0))}
    notes = {"fig8.g_decreases_with_tau": (f"not monotone in τ = {f8['tau_family']} at "
                                           + "; ".join(tau_violations)) if tau_violations
             else f"monotone at every R_f, τ ∈ {f8['tau_family']}",
             "fig8.g_tau_decrease_saturates":
                 f"-dG/dτ on τ = {[float(t) for t in ts]} at C_L = {sat['C_L']:g}, "
                 f"R_f = {sat['R_f']:g}: "
                 + ", ".join(f"{s:.4f}" for s in slope)}
    return obtained, notes


@target("hydraulic_fig8", inputs=("sweep",), entries=True)
def fig8(settings: dict[str, Any], sweep: Path, entries: dict[str, dict[str, Any]]
         ) -> TargetResult:
    df = _read_sweep(sweep, settings)
    f8 = settings["fig8"]
    data = compute_fig8(f8, df)
    obtained, notes = fig8_checks(data, f8, df, entries)
    taus = sorted(set(f8["tau_fixed"]) | set(f8["tau_family"]))
    cls = sorted(set(f8["C_L_family"]) | set(f8["C_L_fixed"]))
    table = df[df["tau"].round(9).isin(np.round(taus, 9)) & df["C_L"].round(9).isin(
        np.round(cls, 9))].reset_index(drop=True)
    params = (f"(a) τ ∈ {f8['tau_fixed']}, C_L ∈ {f8['C_L_family']}; (b) C_L ∈ "
              f"{f8['C_L_fixed']}, τ ∈ {f8['tau_family']}; R_f grid of 表1; "
              + _treatment_note(df))
    return TargetResult(table, plot_fig8(data, f8), obtained, notes, params)


def _max_dy(df: pd.DataFrame, tau: float, C_Ls: list[float]) -> tuple[float, str]:
    """Largest ΔY over the sweep's R_f grid at ``tau`` and the ``C_Ls``, and where."""
    rows = df[np.isclose(df["tau"], tau) & df["C_L"].round(9).isin(np.round(C_Ls, 9))]
    k = rows["delta_Y"].idxmax()
    where = f"C_L = {rows.loc[k, 'C_L']:g}, R_f = {rows.loc[k, 'R_f']:g}"
    return float(rows.loc[k, "delta_Y"]), where


@dataclass
class Fig9Data:
    """Reference trajectories of the Fig 9 panels and their overshoots."""

    trajectories: dict[tuple[float, float, float], dict[str, np.ndarray]]
    peak: dict[tuple[float, float, float], float]  # reference Delta Y per (C_L, tau, R_f)

    def table(self) -> pd.DataFrame:
        return pd.concat([pd.DataFrame({"C_L": c, "tau": tau, "R_f": r, "T": a["T"],
                                        "Y": a["Y"], "V": a["V"]})
                          for (c, tau, r), a in self.trajectories.items()], ignore_index=True)


def compute_fig9(settings: dict[str, Any], trajectories: Path) -> Fig9Data:
    """The reference trajectories (exact lock crossing) of every C_L x tau x R_f of Fig 9,
    read from the ``hydraulic_trajectories`` step's file."""
    cases = fig9_cases(settings["fig9"])
    runs = read_trajectories(trajectories, cases, settings["treatment"])
    return Fig9Data({k: runs[k].arrays for k in cases}, {k: runs[k].delta_Y for k in cases})


def plot_fig9(data: Fig9Data, f9: dict[str, Any]) -> Figure:
    """Y-Ẏ phase planes, one panel per (C_L, tau), one curve per R_f."""
    nr, nc = len(f9["C_L"]), len(f9["tau"])
    fig, axes = new_figure(nr, nc, width=4.0 * nc, height=3.4 * nr)
    axes = np.asarray(axes).reshape(nr, nc)
    for i, c in enumerate(f9["C_L"]):
        for j, tau in enumerate(f9["tau"]):
            ax = axes[i, j]
            for r in f9["R_f"]:
                a = data.trajectories[(c, tau, r)]
                ax.plot(a["Y"], a["V"], lw=1, label=rf"$R_f$ = {r:g}")
            ax.axvline(0.0, color="k", lw=0.6)
            ax.set_title(f"図9({'abc'[i] if i < 3 else i}, {'i' * (j + 1) if j < 3 else j}) "
                         f"$C_L$ = {c:g}, τ = {tau:g}", fontsize=9)
            ax.set_xlabel("Y")
            ax.set_ylabel(r"$\dot{Y}$")
    axes[0, 0].legend(fontsize=7)
    return fig


def _overshoot_falls_with_rf(df: pd.DataFrame, at: dict[str, Any]) -> tuple[bool, str]:
    """ΔY falls strictly with R_f until it is zero (and stays zero), on panels with at
    least ``at["min_positive"]`` positive values (Fig 9 "R_f を大きくすれば…")."""
    dec, parts = True, []
    for c, tau in at["panels"]:
        sub = df[np.isclose(df["tau"], tau) & np.isclose(df["C_L"], c)].sort_values("R_f")
        dy = sub["delta_Y"].to_numpy()
        npos = int(np.sum(dy > 0))
        ok = (npos >= at["min_positive"] and np.all(np.diff(dy[:npos]) < 0)
              and np.all(dy[npos:] == 0))
        dec &= bool(ok)
        parts.append(f"C_L = {c:g}, τ = {tau:g}: {npos} positive ΔY "
                     + ", ".join(f"{v:.4f}" for v in dy[:npos + 1]))
    return bool(dec), "on the 表1 R_f grid; " + "; ".join(parts)


def fig9_checks(data: Fig9Data, df: pd.DataFrame, entries: dict[str, dict[str, Any]],
                thr: float) -> tuple[dict[str, Any], dict[str, str]]:
    """Obtained values and notes of the Fig 9 entries (sweep values at their ``at:``)."""
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid in ("fig9.small_cl_tau_no_visible_overshoot", "fig9.larger_cl_no_visible_overshoot"):
        at = _at(entries, eid)
        obtained[eid], where = _max_dy(df, at["tau"], at["C_L"])
        notes[eid] = (f"largest ΔY over the 表1 R_f grid at τ = {at['tau']:g}, C_L ∈ "
                      f"{at['C_L']} ({where}); criterion ΔY <= {thr:g} (assumption "
                      "table2_criterion); exactly zero overshoot would fail here")
    eid = "fig9.larger_cl_no_overshoot"
    at = _at(entries, eid)
    obtained[eid], where = _max_dy(df, at["tau"], at["C_L"])
    notes[eid] = (f"largest ΔY over the 表1 R_f grid at τ = {at['tau']:g}, C_L ∈ {at['C_L']} "
                  f"({where}): the claim as printed (no ΔY at the report's two-decimal "
                  "resolution, or exactly zero) fails; it passes only under the visibility "
                  f"criterion ΔY <= {thr:g} (fig9.larger_cl_no_visible_overshoot, derived)")
    at = _at(entries, "fig9.large_tau_overshoots")
    obtained["fig9.large_tau_overshoots"] = lookup(df, "delta_Y", **at)
    eid = "fig9.overshoot_decreases_with_rf"
    obtained[eid], notes[eid] = _overshoot_falls_with_rf(df, _at(entries, eid))
    at = _at(entries, "fig9.overshoot_grows_with_cl_tau")
    lo = lookup(df, "delta_Y", R_f=at["R_f"], **at["from"])
    hi = lookup(df, "delta_Y", R_f=at["R_f"], **at["to"])
    obtained["fig9.overshoot_grows_with_cl_tau"] = hi - lo
    notes["fig9.overshoot_grows_with_cl_tau"] = (f"ΔY {lo:.4f} at {at['from']} -> {hi:.4f} at "
                                                 f"{at['to']} (R_f = {at['R_f']:g})")
    obtained["fig9.fast_vs_reference_dy"] = max(
        abs(v - lookup(df, "delta_Y", tau=k[1], C_L=k[0], R_f=k[2]))
        for k, v in data.peak.items())
    return obtained, notes


@target("hydraulic_fig9", inputs=("sweep", "trajectories"), entries=True)
def fig9(settings: dict[str, Any], sweep: Path, trajectories: Path,
         entries: dict[str, dict[str, Any]]) -> TargetResult:
    df = _read_sweep(sweep, settings)
    f9 = settings["fig9"]
    data = compute_fig9(settings, trajectories)
    obtained, notes = fig9_checks(data, df, entries, settings["table2"]["delta_y_max"])
    params = (f"C_L ∈ {f9['C_L']}, τ ∈ {f9['tau']}, R_f ∈ {f9['R_f']}; start Y = -1-R_f, "
              "Ẏ = 1; " + _treatment_note(df))
    return TargetResult(data.table(), plot_fig9(data, f9), obtained, notes, params)


@dataclass
class Table2Data:
    """Table 2 evaluated on the sweep: one row per printed cell, and the derived scans."""

    table: pd.DataFrame
    ids: list[str]
    rf_grid: np.ndarray
    threshold: float
    scan: list[tuple[float, float, int]]
    tau_star: np.ndarray
    tau_star_cl: list[float]
    tau_star_rf: float
    tau_upper: bool
    tau_min_spread: float


def _tau_brackets(df: pd.DataFrame, at: dict[str, Any], thr: float
                  ) -> tuple[bool, list[float], list[float]]:
    """Grid brackets of the ``tau`` at which ``delta_Y`` first exceeds ``thr`` per C_L, and
    whether it stays above on every larger grid ``tau``."""
    tgrid = np.sort(df["tau"].unique())
    upper, lo_t, hi_t = True, [], []
    for c in at["C_L"]:
        over = np.array([lookup(df, "delta_Y", tau=t, C_L=c, R_f=at["R_f"]) > thr
                         for t in tgrid])
        k = int(np.argmax(over))
        upper &= bool(over.any() and not over[0] and np.all(over[k:]))
        lo_t.append(tgrid[k - 1] if k > 0 else tgrid[0])
        hi_t.append(tgrid[k])
    return upper, lo_t, hi_t


def compute_table2(settings: dict[str, Any], df: pd.DataFrame,
                   entries: dict[str, dict[str, Any]]) -> Table2Data:
    """Minimum R_f per printed cell on the sweep grid, the exact critical R_f and the
    critical tau of the hard servo (both bisections share each fast-solver run)."""
    thr = settings["table2"]["delta_y_max"]
    # Table 2 is read on the computation grid that 表1 prints (0.1 steps to 0.4, then 0.2).
    rf_grid = np.sort(df["R_f"].unique())
    cells = [(eid, e) for eid, e in entries.items()
             if e["kind"] == "table" and set(e.get("at", {})) == {"tau", "C_L"}]
    taus = np.array([e["at"]["tau"] for _, e in cells], dtype=float)
    cls = np.array([e["at"]["C_L"] for _, e in cells], dtype=float)
    printed = np.array([e["value"] for _, e in cells], dtype=float)
    brackets = np.array([bracket_rf(df, t, c, thr) for t, c in zip(taus, cls, strict=True)])
    # §5.2 "γ がある値よりも大きければ必ず ΔY を生ずる" (R_f = 0, depending on C_L).
    at = _at(entries, "table2.hard_servo_tau_threshold")
    upper, lo_t, hi_t = _tau_brackets(df, at, thr)
    exact, tstar = bisect_delta_y(
        [rf_bisection(taus, cls, thr, brackets[:, 0], brackets[:, 1], iterations=14),
         tau_bisection(at["C_L"], at["R_f"], thr, lo_t, hi_t, iterations=20)],
        treatment=settings["treatment"], **_fast_kwargs(settings))
    dy_grid = np.array([[lookup(df, "delta_Y", tau=t, C_L=c, R_f=r) for r in rf_grid]
                        for t, c in zip(taus, cls, strict=True)])
    rows = []
    for n in range(len(cells)):
        rows.append({"tau": taus[n], "C_L": cls[n],
                     "R_f_min_grid": min_rf_on_grid(df, taus[n], cls[n], rf_grid, thr),
                     "R_f_critical_exact": float(exact[n]),
                     "R_f_any_overshoot": float(any_overshoot_rf(taus[n])),
                     "R_f_printed": printed[n],
                     "delta_Y_at_printed_R_f": lookup(df, "delta_Y", tau=taus[n], C_L=cls[n],
                                                      R_f=printed[n]),
                     "delta_Y_at_R_f0": dy_grid[n, 0],
                     "criterion": f"delta_Y <= {thr:g} on the 表1 R_f grid"})
    return Table2Data(pd.DataFrame(rows), [eid for eid, _ in cells], rf_grid, thr,
                      threshold_scan(dy_grid, rf_grid, printed), tstar, list(at["C_L"]),
                      at["R_f"], upper, at["min_spread"])


def table2_checks(data: Table2Data) -> tuple[dict[str, Any], dict[str, str]]:
    """Obtained values and notes of the Table 2 entries from :func:`compute_table2`."""
    table, thr = data.table, data.threshold
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, row in zip(data.ids, table.itertuples(index=False), strict=True):
        obtained[eid] = float(row.R_f_min_grid)
        notes[eid] = (f"exact critical R_f (ΔY = {thr:g}) = {row.R_f_critical_exact:.4f}; ΔY "
                      f"at the printed R_f = {row.delta_Y_at_printed_R_f:.4f}; any-overshoot "
                      f"bound 2√τ-1 = {row.R_f_any_overshoot:.4f}")
    best = max(m for _, _, m in data.scan)
    best_at = [f"[{lo:.4f}, {hi:.4f})" for lo, hi, m in data.scan if m == best]
    obtained["table2.cells_matching"] = _cells_matching(table)
    obtained["table2.best_threshold_cells"] = best
    obtained["table2.any_overshoot_cells"] = next(m for lo, _, m in data.scan if lo == 0.0)
    notes["table2.cells_matching"] = (f"criterion ΔY <= {thr:g} on R_f ∈ "
                                      f"{[float(r) for r in data.rf_grid]}")
    notes["table2.best_threshold_cells"] = ("best single criterion ΔY <= t on the 表1 grid "
                                            "(a derived scan, not the report's): t in "
                                            + ", ".join(best_at))
    spread = float(np.max(data.tau_star) - np.min(data.tau_star))
    obtained["table2.hard_servo_tau_threshold"] = bool(data.tau_upper
                                                       and spread > data.tau_min_spread)
    notes["table2.hard_servo_tau_threshold"] = (
        f"τ* (ΔY = {thr:g} at R_f = {data.tau_star_rf:g}) = "
        + ", ".join(f"{t:.4f} (C_L {c:g})"
                    for t, c in zip(data.tau_star, data.tau_star_cl, strict=True))
        + f"; ΔY > {thr:g} on every grid τ above τ*: {data.tau_upper}; without a threshold "
        "(any overshoot) τ* = 0.25 for every C_L")
    return obtained, notes


def _cells_matching(table: pd.DataFrame) -> int:
    return int(np.sum(np.isclose(table["R_f_min_grid"], table["R_f_printed"])))


def plot_table2(data: Table2Data) -> Figure:
    """Critical R_f against tau per C_L, the printed cells and the grid reading."""
    table, thr = data.table, data.threshold
    fig, ax = new_figure(1, 1, width=7.5, height=4.8)
    for c in np.unique(table["C_L"]):
        sub = table[np.isclose(table["C_L"], c)]
        ax.plot(sub["tau"], sub["R_f_critical_exact"], "o-", label=f"exact, $C_L$ = {c:g}")
    tt = np.unique(table["tau"])
    ax.plot(tt, [float(any_overshoot_rf(t)) for t in tt], "k--",
            label="no overshoot at all: 2√τ - 1")
    ax.plot(table["tau"], table["R_f_printed"], "rs", mfc="none", ms=9, label="表2 printed")
    ax.plot(table["tau"], table["R_f_min_grid"], "b+", ms=9, label=f"表1 grid, ΔY ≤ {thr:g}")
    ax.set_xlabel("τ")
    ax.set_ylabel(rf"minimum $R_f$ ($\Delta Y \leq {thr:g}$)")  # ≤ in mathtext's own font
    ax.legend(fontsize=7)
    return fig


@target("hydraulic_table2", inputs=("sweep",), entries=True)
def table2(settings: dict[str, Any], sweep: Path, entries: dict[str, dict[str, Any]]
           ) -> TargetResult:
    df = _read_sweep(sweep, settings)
    data = compute_table2(settings, df, entries)
    obtained, notes = table2_checks(data)
    params = (f"criterion ΔY <= {data.threshold:g} on the 表1 R_f grid "
              f"{[float(r) for r in data.rf_grid]}; {_cells_matching(data.table)} of "
              f"{len(data.table)} cells as printed; " + _treatment_note(df))
    return TargetResult(data.table, plot_table2(data), obtained, notes, params)


# Accuracy of the sweep (fast solver against the reference, tests): moves smaller than this
# are not resolved, so a monotonicity claim counts only larger moves against it.
_G_REL, _DY_ABS = 1e-4, 1e-4


def _ratio_check(df: pd.DataFrame, at: dict[str, Any]) -> tuple[float, str, dict[str, Any]]:
    """A §5.1 ratio of G at its point, and its spread over ``at["spread_over"]``."""
    fixed = {k: at[k] for k in ("tau", "C_L", "R_f") if k in at}
    lo, hi = (lookup(df, "G", **fixed, **{at["vary"]: v}) for v in at["pair"])
    over = at["spread_over"]
    vals = {v: lookup(df, "G", **{**fixed, over: v, at["vary"]: at["pair"][1]})
            / lookup(df, "G", **{**fixed, over: v, at["vary"]: at["pair"][0]})
            for v in np.sort(df[over].unique())}
    vmin, vmax = min(vals, key=vals.get), max(vals, key=vals.get)
    note = (f"at {fixed}; spread over {over}: {vals[vmin]:.3f} ({over}={vmin:g}) "
            f"to {vals[vmax]:.3f} ({over}={vmax:g})")
    return hi / lo, note, fixed


def _consistent_points(g_cube: tuple, ratios: list[dict[str, Any]]) -> list[tuple]:
    """Grid points (τ, C_L, R_f) at which every listed ratio meets its own tolerance."""
    ok = np.ones(g_cube[3].shape, dtype=bool)
    for q in ratios:
        r = pair_ratio(g_cube, _AXIS[q["at"]["vary"]], q["at"]["pair"])
        ok &= (np.zeros(ok.shape, dtype=bool) if r is None
               else np.vectorize(lambda v, q=q: agrees(q, float(v)), otypes=[bool])(r))
    return [(g_cube[0][i], g_cube[1][j], g_cube[2][k]) for i, j, k in np.argwhere(ok)]


_AXIS = {"tau": 0, "C_L": 1, "R_f": 2}


@dataclass
class TextValues:
    """The §5 values at their entries' points: table rows, obtained values and notes."""

    table: pd.DataFrame
    obtained: dict[str, Any]
    notes: dict[str, str]


def compute_text_values(settings: dict[str, Any], df: pd.DataFrame,
                        entries: dict[str, dict[str, Any]]) -> TextValues:
    """Every §5 value at the ``at:`` point of its entry (ratios, overshoots checked against
    the reference solver, monotonicity over the grid, consistency of the ratios)."""
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    rows = []
    ref_diff = 0.0
    cubes = {q: cube(df, q) for q in ("G", "delta_Y")}
    for eid, e in entries.items():
        at = e.get("at")
        if at is None:
            continue
        check = at["check"]
        if check == "ratio":
            obtained[eid], notes[eid], fixed = _ratio_check(df, at)
            rows.append({"quantity": eid, "value": obtained[eid], **fixed})
        elif check == "overshoot":
            p = {k: at[k] for k in ("tau", "C_L", "R_f")}
            dy = lookup(df, "delta_Y", **p)
            out, _ = solve_reference(SoftServo(p["tau"], p["C_L"], p["R_f"],
                                               settings["treatment"]), **settings["reference"])
            ref_diff = max(ref_diff, abs(dy - out.delta_Y))
            obtained[eid] = dy
            rows.append({"quantity": eid, "value": dy, **p})
        elif check == "monotone":
            is_g = at["quantity"] == "G"
            bad = monotone_violations(cubes[at["quantity"]][3], _AXIS[at["along"]],
                                      at["direction"] == "increasing",
                                      tol_abs=0.0 if is_g else _DY_ABS,
                                      tol_rel=_G_REL if is_g else 0.0,
                                      positive_only=not is_g)
            obtained[eid] = int(bad.sum())
            notes[eid] = _violation_note(cubes[at["quantity"]], bad, _AXIS[at["along"]])
            rows.append({"quantity": eid, "value": int(bad.sum())})
    for eid, e in entries.items():
        at = e.get("at", {})
        if at.get("check") == "ratio_consistency":
            hits = _consistent_points(cubes["G"], [entries[r] for r in at["ratios"]])
            obtained[eid] = len(hits)
            notes[eid] = "; ".join(f"τ {t:g}, C_L {c:g}, R_f {r:g}" for t, c, r in hits)
    obtained["text.fast_vs_reference_dy"] = ref_diff
    return TextValues(pd.DataFrame(rows), obtained, notes)


def plot_text_values(data: TextValues, entries: dict[str, dict[str, Any]]) -> Figure:
    """Printed against computed §5.1 ratios and §5.2 overshoots."""
    obtained = data.obtained
    fig, (ax1, ax2) = new_figure(1, 2, width=10.0, height=4.2)
    ratio_ids = [k for k in obtained if entries.get(k, {}).get("at", {}).get("check") == "ratio"]
    ax1.bar(np.arange(len(ratio_ids)) - 0.2, [entries[k]["value"] for k in ratio_ids], 0.4,
            label="printed (§5.1)")
    ax1.bar(np.arange(len(ratio_ids)) + 0.2, [obtained[k] for k in ratio_ids], 0.4,
            label="computed")
    ax1.set_xticks(np.arange(len(ratio_ids)), [k.replace("text.", "") for k in ratio_ids],
                   fontsize=8)
    ax1.legend(fontsize=7)
    ax1.set_title("§5.1 ratios of G", fontsize=9)
    os_ids = [k for k in obtained
              if entries.get(k, {}).get("at", {}).get("check") == "overshoot"]
    ax2.bar(np.arange(len(os_ids)), [obtained[k] for k in os_ids], 0.6, label="computed")
    ax2.plot(np.arange(len(os_ids)), [entries[k]["value"] for k in os_ids], "r_", ms=20,
             label="printed")
    ax2.set_xticks(np.arange(len(os_ids)), [k.replace("text.overshoot_", "") for k in os_ids],
                   fontsize=7)
    ax2.set_ylabel("ΔY")
    ax2.legend(fontsize=7)
    ax2.set_title("§5.2 overshoots", fontsize=9)
    return fig


@target("hydraulic_text_values", inputs=("sweep",), entries=True)
def text_values(settings: dict[str, Any], sweep: Path, entries: dict[str, dict[str, Any]]
                ) -> TargetResult:
    df = _read_sweep(sweep, settings)
    data = compute_text_values(settings, df, entries)
    params = ("every value at the 'at:' point of its reference entry; monotonicity over the "
              f"whole 表1 grid, moves below {_G_REL:g} (G, relative) / {_DY_ABS:g} (ΔY) not "
              "counted; " + _treatment_note(df))
    return TargetResult(data.table, plot_text_values(data, entries), data.obtained,
                        data.notes, params)


def _violation_note(c: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], bad: np.ndarray,
                    axis: int) -> str:
    taus, cls, rfs, vals = c
    idx = np.argwhere(bad)
    if idx.size == 0:
        return f"no violation in {bad.size} neighbouring pairs"
    moves = []
    for i, j, k in idx:
        a = vals[i, j, k]
        nxt = [i, j, k]
        nxt[axis] += 1
        b = vals[tuple(nxt)]
        moves.append((abs(b - a) / max(abs(a), 1e-300), abs(b - a), i, j, k))
    rel = max(moves)
    absolute = max(moves, key=lambda m: m[1])
    t_list = sorted({float(taus[m[2]]) for m in moves})

    def at(m: tuple) -> str:
        return f"τ = {taus[m[2]]:g}, C_L = {cls[m[3]]:g}, R_f = {rfs[m[4]]:g}"

    return (f"{len(idx)} of {bad.size} neighbouring pairs; at τ ∈ {t_list}; largest move "
            f"{absolute[1]:.4g} at {at(absolute)}; largest relative {100 * rel[0]:.2g} % "
            f"({rel[1]:.4g}) at {at(rel)}")
