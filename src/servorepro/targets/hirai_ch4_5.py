"""Figures of 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」, chapters 4-5: the
relay servo with backlash (Figs 4.4-4.21) and the servo with Coulomb friction and backlash
(Figs 5.4-5.10).

The builders are thin: the closed forms live in :mod:`servorepro.nonlinear.backlash` and
:mod:`~servorepro.nonlinear.friction_backlash`; the event-driven simulations of
:mod:`~servorepro.nonlinear.backlash_sim` give the independent values that the reference
entries of kind ``derived`` compare with.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from ..figures import new_figure
from ..nonlinear import backlash as bl
from ..nonlinear import backlash_sim as sim
from ..nonlinear import friction_backlash as fb
from ..registry import TargetResult, target


def _lin(grid: dict[str, Any]) -> np.ndarray:
    return np.linspace(grid["start"], grid["stop"], grid["num"])


def _part(settings: dict[str, Any], key: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The rule passes ``{"ch4_5": {"motor": ..., key: ...}}`` (only the keys used)."""
    s = settings["ch4_5"]
    return s.get("motor", {}), s[key]


def _curves(p: dict[str, Any], family: str) -> list[dict[str, float]]:
    """One dict of scalar parameters per curve: the key ``family`` holds the list."""
    return [{**{k: v for k, v in p.items() if k in ("b", "h", "L")}, family: x}
            for x in p[family]]


def _decreasing(values: list[float]) -> bool:
    return bool(np.all(np.diff(values) < 0))


# ---------------------------------------------------------------- chapter 4: Fig 4.4
def _distortion(w: float, KM: float, T1: float) -> float:
    """max |z - z1| / max |z| over a period: how far (4.4) is from the exact (4.3)."""
    t = np.linspace(0, 2 * np.pi / w, 4001)
    z = bl.motor_waveform(t, w, KM, T1)
    P = bl.motor_fundamental(w, KM, T1)
    return float(np.max(np.abs(z - np.abs(P) * np.sin(w * t + np.angle(P))))
                 / np.max(np.abs(z)))


@target("hirai_fig4_4", entries=True)
def fig4_4(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    motor, p = _part(settings, "fig4_4")
    KM, T1, w = motor["KM"], motor["T1"], p["omega"]
    T = np.pi / w
    t = np.linspace(0, 2 * T, p["n_points"])
    z = bl.motor_waveform(t, w, KM, T1)
    P = bl.motor_fundamental(w, KM, T1)
    z1 = np.abs(P) * np.sin(w * t + np.angle(P))
    t_sim, z_sim = sim.square_wave_motor(KM, T1, w)
    # numerical Fourier analysis of the exact waveform (trapezoid on a fine grid)
    tf = np.linspace(0, 2 * T, 20001)[:-1]
    c = 2 * np.mean(bl.motor_waveform(tf, w, KM, T1) * np.exp(-1j * w * tf))
    fourier = complex(c * 1j)  # sin-phasor: z ~ Im(P e^{jwt}) = Re(-jP e^{jwt})
    table = pd.DataFrame({"t_s": t, "z": z, "z1": z1,
                          "z_sim": np.interp(t, t_sim, z_sim)})
    fig, ax = new_figure()
    ax.plot(t, z, "k-", label="Z(t), exact (4.3)")
    ax.plot(t, z1, "--", color="C0", label="Z1(t), fundamental (4.4)")
    ax.plot(t_sim[::20], z_sim[::20], "o", mfc="none", color="C3", ms=5,
            label="simulation (20 periods from rest)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("motor position Z")
    ax.set_xlim(0, 2 * T)
    ax.legend(fontsize=8)
    obtained = {
        "ch4_fig4_4_z0": float(z[0]),
        "ch4_fig4_4_a": float(np.abs(P)),
        "ch4_fig4_4_phi": float(np.angle(P)),
        "ch4_fig4_4_fourier": abs(fourier - P) / abs(P),
        "ch4_fig4_4_sim": float(np.max(np.abs(z_sim - bl.motor_waveform(t_sim, w, KM, T1)))),
    }
    # L1736 "small ω": the distortion of the fundamental approximation, at the at: points
    for eid, e in entries.items():
        if e.get("at", {}).get("what") == "distortion":
            obtained[eid] = _distortion(e["at"]["omega"], KM, T1)
    return TargetResult(table, fig, obtained, parameters=f"KM = {KM}, T1 = {T1} s, "
                        f"ω = {w} rad/s (printed)")


# ---------------------------------------------------------------- Figs 4.6, 4.7, 4.11-4.16
def _bhl(at: dict[str, Any]) -> tuple[float, float, float]:
    return float(at.get("b", 0.0)), float(at.get("h", 0.0)), float(at.get("L", 0.0))


def _region_value(eid: str, at: dict[str, Any], KM: float, T1: float
                  ) -> tuple[Any, str | None]:
    """One region entry, evaluated at its ``at:`` point (dispatch on ``at.what``)."""
    what = at.get("what")
    family = what in ("limit_decreasing", "area_decreasing")
    b, h, L = (0.0, 0.0, 0.0) if family else _bhl(at)
    if what == "omega_dash":
        return bl.no_output_frequency(b, KM, T1, L), None
    if what == "ac_zero":
        return bl.self_oscillation_df(b, h, KM, T1, L)[0], None
    if what == "A_c":
        return float(bl.forced_boundary(at["omega"], b, h, KM, T1, L)), None
    if what == "period_one":
        w = at["omega"]
        ac = float(bl.forced_boundary(w, b, h, KM, T1, L))
        A = at["A"] if "A" in at else at["A_over_Ac"] * ac
        semi = float(bl.semi_exact_bound(w, b, h, KM, T1, L))
        return sim.is_period_one(KM, T1, b, h, L, A, w), (
            f"A = {A:.4f} = {A / ac:.3f} x A_c(DF) {ac:.4f}; semi-exact bound {semi:.4f}")
    if what in ("limit_decreasing", "area_decreasing"):
        fam = at["family"]
        vals = []
        for x in at[fam]:
            bb, hh, LL = _bhl({**at, fam: x})
            wd = bl.no_output_frequency(bb, KM, T1, LL)
            if what == "limit_decreasing":
                vals.append(wd)
                continue
            w = _lin(at["omega"])
            ac = np.where(w < wd, bl.forced_boundary(w, bb, hh, KM, T1, LL), 0.0)
            vals.append(float(np.trapezoid(np.nan_to_num(ac), w)))
        return _decreasing(vals), f"{fam} = {at[fam]}: " + ", ".join(f"{v:.4g}" for v in vals)
    raise ValueError(f"entry {eid}: unknown at.what = {what!r} for a region figure")


def _region(settings: dict[str, Any], key: str, entries: dict[str, dict]) -> TargetResult:
    motor, p = _part(settings, key)
    KM, T1 = motor["KM"], motor["T1"]
    family = "b" if isinstance(p["b"], list) else "L"
    w = _lin(p["omega"])
    fig, ax = new_figure(width=7.5, height=5.0)
    rows = []
    for i, c in enumerate(_curves(p, family)):
        b, h, L = c["b"], c["h"], c["L"]
        w_dash = bl.no_output_frequency(b, KM, T1, L)
        ok = w < w_dash
        ac = np.where(ok, bl.forced_boundary(w, b, h, KM, T1, L), np.nan)
        semi = np.where(ok, bl.semi_exact_bound(w, b, h, KM, T1, L), np.nan)
        rows.append(pd.DataFrame({"b": b, "h": h, "L_s": L, "omega_rad_s": w, "A_c": ac,
                                  "A_semi_exact": semi, "omega_dash": w_dash}))
        lab = f"b = {b}" if family == "b" else f"L = {L} s"
        ax.plot(w, ac, "-", color=f"C{i}", label=f"{lab}: A_c (DF)")
        ax.plot(w, semi, ":", color=f"C{i}", lw=1)
        if np.isfinite(w_dash) and w_dash <= w[-1]:
            ax.axvline(w_dash, color=f"C{i}", ls="--", lw=1)
    ax.plot([], [], "k:", lw=1, label="semi-exact bound |z(T) − b − h/2| (check)")
    ax.plot([], [], "k--", lw=1, label="no-output limit (dashed)")
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        at = e.get("at", {})
        obtained[eid], note = _region_value(eid, at, KM, T1)
        if note:
            notes[eid] = note
        if at.get("what") == "period_one":  # draw the simulated points
            b, h, L = _bhl(at)
            A = at.get("A", at.get("A_over_Ac", 1.0)
                       * float(bl.forced_boundary(at["omega"], b, h, KM, T1, L)))
            ax.plot(at["omega"], A, "o" if obtained[eid] else "x", color="k", ms=7,
                    mfc="none")
    ax.plot([], [], "ko", mfc="none", label="simulation: period-1")
    ax.plot([], [], "kx", label="simulation: not period-1")
    ax.set_yscale("log")
    ax.set_ylim(p["A_range"])
    ax.set_xlim(w[0], w[-1])
    ax.set_xlabel("input angular frequency ω [rad/s]")
    ax.set_ylabel("input amplitude A")
    ax.legend(fontsize=7, ncol=2, loc="lower left")
    fixed = {k: p[k] for k in ("b", "h", "L") if k != family}
    params = (f"KM = {KM}, T1 = {T1} s, " + ", ".join(f"{k} = {v}" for k, v in fixed.items())
              + f"; family {family} = {p[family]}; fundamental harmonic above the curve and "
              "left of the dashed line")
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained, notes,
                        parameters=params)


@target("hirai_fig4_6", entries=True)
def fig4_6(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_6", entries)


@target("hirai_fig4_7", entries=True)
def fig4_7(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_7", entries)


@target("hirai_fig4_11", entries=True)
def fig4_11(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_11", entries)


@target("hirai_fig4_12", entries=True)
def fig4_12(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_12", entries)


@target("hirai_fig4_13", entries=True)
def fig4_13(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_13", entries)


@target("hirai_fig4_14", entries=True)
def fig4_14(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_14", entries)


@target("hirai_fig4_15", entries=True)
def fig4_15(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_15", entries)


@target("hirai_fig4_16", entries=True)
def fig4_16(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _region(settings, "fig4_16", entries)


# ---------------------------------------------------------------- Figs 4.8, 4.17, 4.18
def _df_on_grid(b_grid: np.ndarray, h: float, L: float, KM: float, T1: float) -> np.ndarray:
    return np.array([bl.self_oscillation_df(b, h, KM, T1, L)[0] for b in b_grid])


def _sim_frequency(b: float, h: float, L: float, KM: float, T1: float) -> float:
    """Self-oscillation frequency of the simulated loop (spec 8.1 start z = 3, θ = 3 − b)."""
    traj = sim.RelayBacklashLoop(KM, T1, b, h, L).simulate(3.0, 3.0 - b, 4.0)
    return sim.switch_frequency(traj, "relay+", 2.0)


def _self_value(eid: str, at: dict[str, Any], KM: float, T1: float
                ) -> tuple[Any, str | None]:
    """One self-oscillation entry, evaluated at its ``at:`` point (dispatch on ``at.what``)."""
    what = at.get("what")
    b, h, L = (0.0, 0.0, 0.0) if isinstance(at.get("b"), dict) else _bhl(at)
    if what == "omega0_df":
        return bl.self_oscillation_df(b, h, KM, T1, L)[0], None
    if what == "omega0_exact":
        return bl.self_oscillation_exact(b, h, KM, T1, L), None
    if what == "sim_vs_exact":
        w_ex = bl.self_oscillation_exact(b, h, KM, T1, L)
        w_sim = _sim_frequency(b, h, L, KM, T1)
        return abs(w_sim - w_ex) / w_ex, f"simulated {w_sim:.5f}, exact {w_ex:.5f}"
    if what == "sim_hysteresis_equivalent":
        # L1857: backlash b (relay hysteresis h) against no backlash, hysteresis h + 2b
        h2 = h + 2 * b
        w1, w2 = _sim_frequency(b, h, L, KM, T1), _sim_frequency(0.0, h2, L, KM, T1)
        d1 = bl.self_oscillation_df(b, h, KM, T1, L)[0]
        d2 = bl.self_oscillation_df(0.0, h2, KM, T1, L)[0]
        return abs(w1 - w2) / w2, (f"simulated ω0: b = {b:g}, h = {h:g}: {w1:.5f}; b = 0, "
                                   f"h = {h2:g}: {w2:.5f} (DF {d1:.3f} / {d2:.3f})")
    if what == "exists":
        w0 = bl.self_oscillation_df(b, h, KM, T1, L)[0]
        return bool(np.isfinite(w0)), f"DF ω0 = {w0:.4f}"
    grid = _lin(at["b"])
    pos = grid > 0
    hs = at["h"] if isinstance(at["h"], list) else [at["h"]]
    Ls = at["L"] if isinstance(at["L"], list) else [at["L"]]
    curves = np.array([_df_on_grid(grid, hh, LL, KM, T1) for hh in hs for LL in Ls])
    if what == "decreasing_in_b":
        ok = all(_decreasing(list(c[pos][np.isfinite(c[pos])])) for c in curves)
        return ok, f"{curves.shape[0]} curves, {int(pos.sum())} b > 0 grid points"
    if what == "decreasing_in_family":
        ok = bool(np.all(np.diff(curves[:, pos], axis=0) < 0))
        return ok, f"family {at['family']} = {at[at['family']]} at every grid b > 0"
    if what == "needs_backlash":
        c = curves[0]
        return bool(np.isnan(c[0]) and np.all(np.isfinite(c[pos]))), (
            f"b = 0: {c[0]}; smallest grid b = {grid[pos][0]:g}: {c[pos][0]:.3f}")
    raise ValueError(f"entry {eid}: unknown at.what = {what!r} for a self-oscillation figure")


def _self_oscillation(settings: dict[str, Any], key: str, entries: dict[str, dict]
                      ) -> TargetResult:
    motor, p = _part(settings, key)
    KM, T1 = motor["KM"], motor["T1"]
    family = "h" if isinstance(p["h"], list) else "L"
    b_grid = _lin(p["b"])
    fig, ax = new_figure()
    rows = []
    for i, c in enumerate(_curves(p, family)):
        h, L = c["h"], c["L"]
        df = _df_on_grid(b_grid, h, L, KM, T1)
        ex = np.array([bl.self_oscillation_exact(b, h, KM, T1, L) for b in b_grid])
        rows.append(pd.DataFrame({"h": h, "L_s": L, "b": b_grid, "omega0_df": df,
                                  "omega0_exact": ex}))
        lab = f"h = {h}" if family == "h" else f"L = {L} s"
        ax.plot(b_grid, df, "-", color=f"C{i}", label=f"{lab} (DF, author's method)")
        ax.plot(b_grid, np.where(np.isfinite(ex), ex, np.nan), "--", color=f"C{i}", lw=1)
    ax.plot([], [], "k--", lw=1, label="exact periodic solution (check)")
    b_s, h_s, L_s = p["sim"]
    ax.plot(b_s, _sim_frequency(b_s, h_s, L_s, KM, T1), "k*", ms=10,
            label=f"simulation (b={b_s}, h={h_s}, L={L_s})")
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    for eid, e in entries.items():
        obtained[eid], note = _self_value(eid, e.get("at", {}), KM, T1)
        if note:
            notes[eid] = note
    ax.set_xlabel("backlash half-width b")
    ax.set_ylabel("self-oscillation angular frequency ω₀ [rad/s]")
    ax.set_ylim(0, p["omega_max"])
    ax.legend(fontsize=7)
    fixed = "h" if family == "L" else "L"
    params = (f"KM = {KM}, T1 = {T1} s, {fixed} = {p[fixed]}; family {family} = {p[family]}")
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained, notes,
                        parameters=params)


@target("hirai_fig4_8", entries=True)
def fig4_8(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _self_oscillation(settings, "fig4_8", entries)


@target("hirai_fig4_17", entries=True)
def fig4_17(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _self_oscillation(settings, "fig4_17", entries)


@target("hirai_fig4_18", entries=True)
def fig4_18(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    return _self_oscillation(settings, "fig4_18", entries)


# ---------------------------------------------------------------- Figs 4.20, 4.21
def _loci(settings: dict[str, Any], key: str, panels: int = 1) -> TargetResult:
    """The printed case; with ``panels = 2`` the figure has a free right-hand axes."""
    motor, p = _part(settings, key)
    KM, T1, b, L = motor["KM"], motor["T1"], p["b"], p.get("L", 0.0)
    w = _lin(p["omega"])
    a = _lin(p["a"])
    G = bl.frequency_locus(w, T1)
    w0, a0 = bl.self_oscillation_df(b, 0.0, KM, T1, L)
    omega_p = p.get("omega_p", [0.0])
    fig, axes = new_figure(1, panels, width=7.0 * panels - 1.0 * (panels - 1), height=5.5)
    ax = axes[0] if panels > 1 else axes
    ax.plot(G.real, G.imag, "k-", lw=1.8, label="G(jω) (frequency locus)")
    for wm in p["omega_marks"]:
        g = bl.frequency_locus(wm, T1)
        ax.plot(g.real, g.imag, "k.", ms=4)
        ax.annotate(f"ω={wm:g}", (g.real, g.imag), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    rows = [pd.DataFrame({"locus": "G", "parameter": w, "re": G.real, "im": G.imag})]
    for i, wp in enumerate(omega_p if L > 0 else [0.0]):
        N = bl.amplitude_locus(a, b, KM, L, wp)
        lab = "−1/KN₀(a)" if L == 0 else f"−1/KN₀L(a, ω={wp:g})"
        ax.plot(N.real, N.imag, "-", color=f"C{i}", lw=1, label=lab)
        rows.append(pd.DataFrame({"locus": f"amplitude omega_p={wp:g}", "parameter": a,
                                  "re": N.real, "im": N.imag}))
    for am in p["a_marks"]:
        N = bl.amplitude_locus(am, b, KM, L, w0 if L > 0 else 0.0)
        ax.plot(N.real, N.imag, "C3|", ms=6)
        ax.annotate(f"a={am:g}", (N.real, N.imag), fontsize=7, xytext=(0, -10),
                    textcoords="offset points", color="C3")
    P = bl.amplitude_locus(a0, b, KM, L, w0)
    if L > 0:
        Nw0 = bl.amplitude_locus(a, b, KM, L, w0)
        ax.plot(Nw0.real, Nw0.imag, "C3-", lw=1.5, label=f"matching locus ω_p = {w0:.2f}")
    ax.plot(P.real, P.imag, "ro", ms=7, label=f"P: ω = {w0:.2f}, a = {a0:.3f}")
    ax.set_xlim(p["re_range"])
    ax.set_ylim(p["im_range"])
    ax.set_aspect("equal")
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.legend(fontsize=7, loc="lower left")
    # Loeb's rule (L2068): enclosed below P in amplitude, not enclosed above -> stable
    G_dense = bl.frequency_locus(np.geomspace(1, 1e4, 20000), T1)
    below = bl.amplitude_locus(a0 - p["probe"], b, KM, L, w0)
    above = bl.amplitude_locus(a0 + p["probe"], b, KM, L, w0)
    stable = bool(bl.enclosed(below, G_dense) == 1 and bl.enclosed(above, G_dense) == 0)
    gap = abs(bl.frequency_locus(w0, T1) - P)
    return TargetResult(pd.concat(rows, ignore_index=True), fig,
                        {"omega": w0, "a": a0, "stable": stable, "gap": float(gap),
                         "a_formula": float(abs(bl.motor_fundamental(p["printed_omega"], KM,
                                                                      T1, L)))},
                        parameters=f"b = {b}, KM = {KM}, T1 = {T1} s"
                        + (f", L = {L} s; amplitude loci for ω_p = {omega_p}" if L else ""))


def _stability_family(KM: float, T1: float, L: float, fam: dict[str, Any]) -> pd.DataFrame:
    """One row per assumed case ``(b, 0)``, ``b`` in ``fam["b"]``, and ``(b, h)`` on the
    grid ``fam["b"] x fam["h"]`` (A-18): Loeb's rule at every DF intersection (the
    author's method) and the simulated approach to the exact cycle from below and above."""
    lo, hi = fam["sim_start"]
    if not lo < 1 < hi:
        raise ValueError(f"family.sim_start must be [below < 1, above > 1]; got "
                         f"{fam['sim_start']}")
    if fam["sim_last"] >= fam["sim_periods"]:
        raise ValueError(f"family.sim_last={fam['sim_last']} must be < family.sim_periods="
                         f"{fam['sim_periods']}")
    cases = [(b, 0.0) for b in fam["b"]] + [(b, h) for b in fam["b"] for h in fam["h"]]
    rows = []
    for b, h in cases:
        verdicts = bl.loeb_stability(b, h, KM, T1, L, fam["probe"], fam["n_probe"])
        w_ex = bl.self_oscillation_exact(b, h, KM, T1, L)
        peak = bl.self_oscillation_peak(b, h, KM, T1, L)
        t_end = fam["sim_periods"] * 2 * np.pi / w_ex
        runs = [sim.cycle_approach(KM, T1, b, h, L, s * peak, t_end) for s in (lo, hi)]
        dev = [r.deviation(fam["sim_last"], w_ex, peak) for r in runs]
        first = [r.peaks[0] / peak for r in runs]
        v0 = verdicts[0] if verdicts else None
        P = (bl.amplitude_locus(v0.a, b, KM, L, v0.omega, h) if v0 else complex("nan"))
        rows.append({
            "b": b, "h": h, "L_s": L, "n_intersections": len(verdicts),
            "omega_P": v0.omega if v0 else np.nan, "a_P": v0.a if v0 else np.nan,
            "re_P": P.real, "im_P": P.imag,
            "gap_P": float(abs(bl.frequency_locus(v0.omega, T1) - P)) if v0 else np.nan,
            "loeb_below_enclosed": min((v.below_enclosed for v in verdicts), default=0),
            "loeb_above_free": min((v.above_free for v in verdicts), default=0),
            "loeb_stable": bool(verdicts) and all(v.stable for v in verdicts),
            "omega_exact": w_ex, "peak_exact": peak,
            "first_peak_below": first[0], "first_peak_above": first[1],
            "sim_deviation": max(dev),
            "sim_attracting": bool(max(dev) < fam["sim_rtol"] and first[0] < 1 < first[1]),
        })
    return pd.DataFrame(rows)


def _family_notes(cases: pd.DataFrame, n_probe: int) -> tuple[str, str]:
    """Per-case summaries: (Loeb, simulation)."""
    loeb, simn = [], []
    for c in cases.itertuples():
        tag = f"b={c.b:g},h={c.h:g}"
        loeb.append(f"{tag}: P ω={c.omega_P:.3f} a={c.a_P:.3f}, enclosed below "
                    f"{c.loeb_below_enclosed}/{n_probe}, free above {c.loeb_above_free}/"
                    f"{n_probe} -> {'stable' if c.loeb_stable else 'NOT stable'}")
        simn.append(f"{tag}: starts {c.first_peak_below:.2f}x/{c.first_peak_above:.2f}x peak "
                    f"{c.peak_exact:.3f}, dev {c.sim_deviation:.1e} -> "
                    f"{'attracting' if c.sim_attracting else 'NOT attracting'}")
    return "; ".join(loeb), "; ".join(simn)


def _draw_family(ax, cases: pd.DataFrame, KM: float, T1: float, L: float,
                 a_grid: np.ndarray) -> pd.DataFrame:
    """Overview panel: G, the h = 0 family loci (at omega_p = omega_P) and every P, marked
    by its two verdicts; returns the drawn loci as tidy rows."""
    re_min = float(np.nanmin(cases.re_P)) * 1.25
    im_min = float(np.nanmin(cases.im_P)) * 1.15
    w = np.geomspace(1.0, 1e3, 3000)
    G = bl.frequency_locus(w, T1)
    ax.plot(G.real, G.imag, "k-", lw=1.4, label="G(jω)")
    rows = []
    bs = sorted(cases.b.unique())
    markers = dict(zip(sorted(cases.h.unique()), "os^Dv<>", strict=False))
    for i, b in enumerate(bs):
        c0 = cases[(cases.b == b) & (cases.h == 0)].iloc[0]
        a = b + (a_grid - 1.0) * max(1.0, b)  # a_grid starts just above 1
        N = bl.amplitude_locus(a, b, KM, L, c0.omega_P if L > 0 else 0.0)
        ax.plot(N.real, N.imag, "-", color=f"C{i}", lw=0.8, alpha=0.6,
                label=f"b = {b:g}: " + ("−1/KN₀L(a, ω_P) (h = 0)" if L else "−1/KN₀ (h = 0)"))
        rows.append(pd.DataFrame({"locus": f"family b={b:g} h=0", "parameter": a,
                                  "re": N.real, "im": N.imag}))
        for c in cases[cases.b == b].itertuples():
            ok = c.loeb_stable and c.sim_attracting
            ax.plot(c.re_P, c.im_P, markers[c.h], color=f"C{i}", ms=5,
                    mfc=f"C{i}" if ok else "none", mec="k" if ok else "r")
    for h, m in markers.items():
        ax.plot([], [], m, color="0.4", ms=5, label=f"P, h = {h:g}")
    ax.plot([], [], "o", mfc="none", mec="r", ms=5, label="open red: a verdict fails")
    ax.set_xlim(re_min, 0.0)
    ax.set_ylim(im_min, 0.0)
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.set_title("assumed family (A-18): filled = Loeb stable and simulation attracting",
                 fontsize=8)
    ax.legend(fontsize=6, loc="lower right")
    return pd.concat(rows, ignore_index=True)


def _loci_with_family(settings: dict[str, Any], key: str) -> TargetResult:
    """Figs 4.20, 4.21: the printed case (left) and the assumed b, h family (right)."""
    motor, p = _part(settings, key)
    KM, T1, L, fam = motor["KM"], motor["T1"], p.get("L", 0.0), p["family"]
    res = _loci(settings, key, panels=2)
    cases = _stability_family(KM, T1, L, fam)
    fig = res.figure
    drawn = _draw_family(fig.axes[1], cases, KM, T1, L, _lin(p["a"]))
    no_h, with_h = cases[cases.h == 0], cases[cases.h > 0]
    loeb_b, sim_b = _family_notes(no_h, fam["n_probe"])
    loeb_h, sim_h = _family_notes(with_h, fam["n_probe"])
    # generic keys; fig4_20 / fig4_21 map them to their literal entry ids
    obtained = {
        "stable_all_b": bool(no_h.loeb_stable.all()),
        "sim_attracting_all_b": bool(no_h.sim_attracting.all()),
        "stable_hysteresis": bool(with_h.loeb_stable.all()),
        "sim_attracting_hysteresis": bool(with_h.sim_attracting.all()),
        "family_gap": float(cases.gap_P.max()),
    }
    notes = {"stable_all_b": loeb_b, "sim_attracting_all_b": sim_b,
             "stable_hysteresis": loeb_h, "sim_attracting_hysteresis": sim_h}
    verdicts = cases.assign(locus="P family", parameter=cases.a_P, re=cases.re_P,
                            im=cases.im_P)
    table = pd.concat([res.table, drawn, verdicts], ignore_index=True)
    params = (res.parameters + f"; right: assumed family b = {fam['b']} (h = 0) and b x h, "
              f"h = {fam['h']}; Loeb probes a_P(1 ∓ {fam['probe']:g}k/{fam['n_probe']}), "
              f"simulation from rest at {fam['sim_start']} x exact peak")
    return TargetResult(table, fig, {**res.obtained, **obtained}, notes, parameters=params)


@target("hirai_fig4_20")
def fig4_20(settings: dict[str, Any]) -> TargetResult:
    res = _loci_with_family(settings, "fig4_20")
    o = res.obtained
    motor, p = _part(settings, "fig4_20")
    res.obtained = {"ch4_fig4_20_omega_df": o["omega"], "ch4_fig4_20_omega_exact":
                    bl.self_oscillation_exact(p["b"], 0.0, motor["KM"], motor["T1"]),
                    "ch4_fig4_20_a_df": o["a"], "ch4_fig4_20_a_of_printed_omega":
                    o["a_formula"], "ch4_fig4_20_stable": o["stable"],
                    "ch4_fig4_20_intersection_gap": o["gap"],
                    # L2060: 交点は唯1個 (every DF intersection in (0, omega_dash))
                    "ch4_fig4_20_one_intersection": len(bl.df_intersections(
                        p["b"], 0.0, motor["KM"], motor["T1"])),
                    "ch4_fig4_20_stable_all_b": o["stable_all_b"],
                    "ch4_fig4_20_sim_attracting_all_b": o["sim_attracting_all_b"],
                    "ch4_fig4_20_stable_hysteresis": o["stable_hysteresis"],
                    "ch4_fig4_20_sim_attracting_hysteresis": o["sim_attracting_hysteresis"],
                    "ch4_fig4_20_family_gap": o["family_gap"]}
    n = res.notes
    res.notes = {"ch4_fig4_20_stable_all_b": n["stable_all_b"],
                 "ch4_fig4_20_sim_attracting_all_b": n["sim_attracting_all_b"],
                 "ch4_fig4_20_stable_hysteresis": n["stable_hysteresis"],
                 "ch4_fig4_20_sim_attracting_hysteresis": n["sim_attracting_hysteresis"]}
    return res


@target("hirai_fig4_21")
def fig4_21(settings: dict[str, Any]) -> TargetResult:
    res = _loci_with_family(settings, "fig4_21")
    o = res.obtained
    motor, p = _part(settings, "fig4_21")
    res.obtained = {"ch4_fig4_21_omega_df": o["omega"], "ch4_fig4_21_omega_exact":
                    bl.self_oscillation_exact(p["b"], 0.0, motor["KM"], motor["T1"], p["L"]),
                    "ch4_fig4_21_a_df": o["a"], "ch4_fig4_21_stable": o["stable"],
                    "ch4_fig4_21_intersection_gap": o["gap"],
                    "ch4_fig4_21_stable_all_b": o["stable_all_b"],
                    "ch4_fig4_21_sim_attracting_all_b": o["sim_attracting_all_b"],
                    "ch4_fig4_21_stable_hysteresis": o["stable_hysteresis"],
                    "ch4_fig4_21_sim_attracting_hysteresis": o["sim_attracting_hysteresis"],
                    "ch4_fig4_21_family_gap": o["family_gap"]}
    n = res.notes
    res.notes = {"ch4_fig4_21_stable_all_b": n["stable_all_b"],
                 "ch4_fig4_21_sim_attracting_all_b": n["sim_attracting_all_b"],
                 "ch4_fig4_21_stable_hysteresis": n["stable_hysteresis"],
                 "ch4_fig4_21_sim_attracting_hysteresis": n["sim_attracting_hysteresis"]}
    return res


# ---------------------------------------------------------------- chapter 5 section 2
def _inertial(settings: dict[str, Any], key: str) -> tuple[fb.InertialBacklash, dict]:
    s = settings["ch4_5"]
    c, p = s["inertial"], s[key]
    return fb.InertialBacklash(c["zeta"], c["m"], c["n"], c["F_over_K"], c["FM_over_K"],
                               p["theta_B"]), p


def _phase_plane(prm: fb.InertialBacklash, p: dict[str, Any]):
    samples, events = fb.phase_plane_trajectory(prm, p["theta_L0"], p["tau_max"])
    fig, ax = new_figure(width=7.5, height=5.0)
    ax.plot(samples.theta_M, samples.dtheta_M, "k-", lw=1.2, label="motor θ_M (solid)")
    ax.plot(samples.theta_L, samples.dtheta_L, "C0--", lw=1.0, label="load θ_L (dashed)")
    imp = events[events.event == "impact"]
    ax.plot(imp.theta_M, imp.dtheta_M_after, "k.", ms=4)
    for d, sym in ((1, "⊕"), (-1, "⊖")):
        ax.annotate(sym, (prm.focus(d), 0), ha="center", va="center", fontsize=12, color="C3")
    lim = max(float(np.abs(samples.theta_L).max()), prm.F_over_K) + prm.theta_B / 2 + 0.3
    thL = np.linspace(prm.FM_over_K + 1e-3, lim, 200)
    for sgn in (1, -1):
        x, v = fb.separation_boundary(prm, sgn * thL, exact=True)
        ax.plot(x, v, color="0.5", lw=0.8, label="separated→engaged boundary (5.6)"
                if sgn == 1 else None)
        x, v = fb.separation_boundary(prm, sgn * thL, exact=False)
        ax.plot(x, v, ":", color="0.5", lw=0.8, label="parabolic approximation (5.10)"
                if sgn == 1 else None)
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xlabel("θ_M, θ_L")
    ax.set_ylabel("dθ/dτ")
    vmax = 1.15 * float(np.abs(samples.dtheta_M).max())
    ax.set_ylim(-vmax, vmax)
    ax.set_xlim(-lim, lim)
    ax.legend(fontsize=7, loc="upper right")
    return samples, events, fig


def _params_text(prm: fb.InertialBacklash, p: dict[str, Any]) -> str:
    return (f"θB = {prm.theta_B} (printed); assumed: ζ = {prm.zeta}, m = {prm.m}, n = {prm.n},"
            f" F/K = {prm.F_over_K}, F_M/K = {prm.FM_over_K}, start at rest θ_L0 = "
            f"{p['theta_L0']}, θ_M0 = θ_L0 + θB/2")


@target("hirai_fig5_4")
def fig5_4(settings: dict[str, Any]) -> TargetResult:
    prm, p = _inertial(settings, "fig5_4")
    samples, events, fig = _phase_plane(prm, p)
    last = events.iloc[-1]
    traj = sim.InertialBacklashLoop(prm).simulate(p["theta_L0"], p["tau_max"])
    x_end = traj.evaluate(traj.t_end)[:, 0]
    obtained = {
        "ch5_fig5_4_comes_to_rest": bool(last.event == "rest" and
                                         abs(last.theta_L) <= prm.F_over_K),
        "ch5_fig5_4_rest_theta_m": float(last.theta_M),
        "ch5_fig5_4_rest_theta_l": float(last.theta_L),
        "ch5_fig5_4_first_impact_speed": float(events.iloc[0].dtheta_M_before),
        "ch5_fig5_4_sim_rest": float(max(abs(x_end[0] - last.theta_M),
                                         abs(x_end[2] - last.theta_L))),
    }
    return TargetResult(samples, fig, obtained, parameters=_params_text(prm, p))


@target("hirai_fig5_5")
def fig5_5(settings: dict[str, Any]) -> TargetResult:
    prm, p = _inertial(settings, "fig5_5")
    shown = {**p, "tau_max": p["tau_plot"]}
    samples, events, fig = _phase_plane(prm, shown)
    rests = {}
    for x0 in p["theta_L0_all"]:
        ev = fb.phase_plane_trajectory(prm, x0, p["tau_max"])[1]
        stops = ev[ev.event == "stop"]
        rests[x0] = stops
    ref = rests[p["theta_L0"]]
    spread = max(abs(abs(r.theta_L.iloc[-1]) - abs(ref.theta_L.iloc[-1]))
                 for r in rests.values())
    half_period = float(np.diff(ref.tau.to_numpy())[-1])
    # independent check: numerical integration of the same hybrid model, same start
    traj = sim.InertialBacklashLoop(prm).simulate(p["theta_L0"], p["tau_sim"])
    t_stop = traj.event_times("stop")
    t_ref = ref.tau.to_numpy()[: t_stop.size]
    obtained = {
        "ch5_fig5_5_sustained": bool(ref.tau.iloc[-1] > p["tau_max"] - 2 * half_period),
        "ch5_fig5_5_attracting": spread,
        "ch5_fig5_5_load_rest": float(abs(ref.theta_L.iloc[-1])),
        "ch5_fig5_5_half_period": half_period,
        "ch5_fig5_5_sim_stop_times": float(np.max(np.abs(t_stop[: t_ref.size] - t_ref))),
    }
    return TargetResult(samples, fig, obtained, parameters=_params_text(prm, p)
                        + f"; limit cycle reached from θ_L0 = {p['theta_L0_all']}")


# ---------------------------------------------------------------- chapter 5 section 3
def _complex_plane(p: dict[str, Any], stability: bool) -> TargetResult:
    k, f = p["k"], p["F_over_KA"]
    u = np.geomspace(p["u"]["start"], p["u"]["stop"], p["u"]["num"])
    u = u[u > fb.stop_frequency(f)] if f > 0 else u
    d = _lin(p["delta"])
    G = fb.g_df(u, k, f)
    N = fb.minus_inv_gdb(d)
    pts = fb.intersections(k, f)
    fig, ax = new_figure(width=6.5, height=6.0)
    ax.plot(G.real, G.imag, "k-", lw=1.8, label=f"G_DF(ωT1), KK1T1 = {k}, F/KA = {f}")
    ax.plot(N.real, N.imag, "C0-", lw=1.3, label="−1/G_DB(b/Z_p) (amplitude locus)")
    for um in p["u_marks"]:
        g = fb.g_df(um, k, f)
        ax.plot(g.real, g.imag, "k.", ms=4)
        ax.annotate(f"ωT1={um:g}", (g.real, g.imag), fontsize=7, xytext=(4, 0),
                    textcoords="offset points")
    for dm in p["delta_marks"]:
        n = fb.minus_inv_gdb(dm)
        ax.plot(n.real, n.imag, "C0.", ms=4)
        ax.annotate(f"b/Zp={dm:g}", (n.real, n.imag), fontsize=7, xytext=(-48, -2),
                    textcoords="offset points", color="C0")
    for name, s in zip(("P1", "P2"), pts, strict=False):
        n = fb.minus_inv_gdb(s["delta"])
        ax.plot(n.real, n.imag, "ro", ms=6)
        ax.annotate(f"{name}: ωT1={s['u']:.3f}, b/Zp={s['delta']:.3f}", (n.real, n.imag),
                    fontsize=8, xytext=(8, -4), textcoords="offset points", color="r")
    G_dense = fb.g_df(np.geomspace(fb.stop_frequency(f) * 1.0001 if f > 0 else 1e-3, 1e3,
                                   20000), k, f)
    inside = bl.enclosed(N, G_dense)
    if stability and len(pts) == 2:
        seg = (d > pts[0]["delta"]) & (d < pts[1]["delta"])
        ax.plot(N.real[seg], N.imag[seg], "C3-", lw=3, alpha=0.5,
                label="enclosed segment (unstable amplitudes)")
        for name, dd, off in (("P1'", pts[0]["delta"] - 0.06, (-30, 6)),
                              ("P1''", 0.5 * (pts[0]["delta"] + pts[1]["delta"]), (8, 0))):
            n = fb.minus_inv_gdb(dd)
            ax.plot(n.real, n.imag, "C3s", ms=4)
            ax.annotate(name, (n.real, n.imag), fontsize=8, xytext=off,
                        textcoords="offset points", color="C3")
    ax.set_xlim(p["re_range"])
    ax.set_ylim(p["im_range"])
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.legend(fontsize=7, loc="lower left")
    table = pd.concat([pd.DataFrame({"locus": "G_DF", "parameter": u, "re": G.real,
                                     "im": G.imag}),
                       pd.DataFrame({"locus": "-1/G_DB", "parameter": d, "re": N.real,
                                     "im": N.imag, "enclosed": inside})], ignore_index=True)
    return TargetResult(table, fig, {"pts": pts, "inside": (d, inside)},
                        parameters=f"F/KA = {f}, KK1T1 = {k} (printed)")


@target("hirai_fig5_7")
def fig5_7(settings: dict[str, Any]) -> TargetResult:
    p = settings["ch4_5"]["fig5_7"]
    res = _complex_plane(p, stability=False)
    P1, P2 = res.obtained["pts"]
    at = fb.gain_curve(np.array(p["printed_u"]), p["F_over_KA"])
    obtained = {
        "ch5_fig5_7_n_intersections": len(res.obtained["pts"]),
        "ch5_fig5_7_p1_u": P1["u"], "ch5_fig5_7_p1_delta": P1["delta"],
        "ch5_fig5_7_p1_zp_over_a": P1["zp_over_a"], "ch5_fig5_7_p1_a_over_b": P1["a_over_b"],
        "ch5_fig5_7_p2_u": P2["u"], "ch5_fig5_7_p2_delta": P2["delta"],
        "ch5_fig5_7_p2_zp_over_a": P2["zp_over_a"], "ch5_fig5_7_p2_a_over_b": P2["a_over_b"],
        # the loci equation solved at the printed ωT1 (printed_u = [P1, P2])
        "ch5_fig5_7_p1_at_u_delta": float(at.delta[0]),
        "ch5_fig5_7_p1_at_u_zp_over_a": float(at.zp_over_a[0]),
        "ch5_fig5_7_p1_at_u_a_over_b": float(at.a_over_b[0]),
        "ch5_fig5_7_p1_at_u_k": float(at.k[0]),
        "ch5_fig5_7_p2_at_u_delta": float(at.delta[1]),
        "ch5_fig5_7_p2_at_u_zp_over_a": float(at.zp_over_a[1]),
        "ch5_fig5_7_p2_at_u_a_over_b": float(at.a_over_b[1]),
        # the author's arithmetic of L2437-2439 on the printed values
        "ch5_fig5_7_printed_arithmetic_p1": 1 / (0.745 * 3.14),
        "ch5_fig5_7_printed_arithmetic_p2": 1 / (0.908 * 8.57),
    }
    res.obtained = obtained
    return res


@target("hirai_fig5_9")
def fig5_9(settings: dict[str, Any]) -> TargetResult:
    p = settings["ch4_5"]["fig5_7"]
    res = _complex_plane(p, stability=True)
    P1, P2 = res.obtained["pts"]
    d, inside = res.obtained["inside"]
    between = inside[(d > P1["delta"] + 1e-3) & (d < P2["delta"] - 1e-3)]
    larger = inside[(d < P1["delta"] - 1e-3) & (d > P1["delta"] - 0.1)]
    smaller = inside[(d > P2["delta"] + 1e-3) & (d < P2["delta"] + 0.03)]
    # beyond the stop limit G_DF does not exist (motor stopped): only defined points count
    smaller = smaller[~np.isnan(smaller)]
    res.obtained = {
        # P1 stable: growing amplitude (smaller b/Zp) leaves the enclosed segment there
        "ch5_fig5_9_p1_stable": bool(np.all(between == 1) and np.all(larger == 0)),
        # P2 unstable: amplitudes just below P2 are not enclosed (decay away from P2)
        "ch5_fig5_9_p2_unstable": bool(np.all(between == 1) and smaller.size > 0
                                       and np.all(smaller == 0)),
    }
    return res


@target("hirai_fig5_8")
def fig5_8(settings: dict[str, Any]) -> TargetResult:
    p = settings["ch4_5"]["fig5_8"]
    u = np.geomspace(p["u"]["start"], p["u"]["stop"], p["u"]["num"])
    fig, ax = new_figure(width=7.5, height=5.0)
    rows, dots, stops = [], {}, []
    for i, f in enumerate(p["F_over_KA"]):
        uu = u[u > fb.stop_frequency(f)] if f > 0 else u
        c = fb.gain_curve(uu, f)
        rows.append(pd.DataFrame({"F_over_KA": f, "omega_T1": uu, "KK1T1": c.k,
                                  "A_over_b": c.a_over_b, "b_over_Zp": c.delta}))
        ax.plot(c.k, c.a_over_b, "-", color=f"C{i}", label=f"F/KA = {f}")
        dot = fb.stability_boundary(f)
        dots[f] = dot
        if dot is not None:
            ax.plot(dot["k"], dot["a_over_b"], "ko", ms=6)
        if f > 0:
            us = fb.stop_frequency(f)
            s = fb.gain_curve(us * (1 + 1e-9), f)
            stops.append((float(s.k[0]), float(s.a_over_b[0])))
            ax.plot(*stops[-1], "^", color=f"C{i}", ms=7, mfc="none")
    if stops:
        ax.plot(*zip(*stops, strict=True), "k--", lw=1, label="friction stop limit (5.37)")
    i_arrow = np.searchsorted(u, 1.5)
    c0 = fb.gain_curve(u[[i_arrow, i_arrow + 20]], 0.0)
    ax.annotate("", xy=(c0.k[1], c0.a_over_b[1]), xytext=(c0.k[0], c0.a_over_b[0]),
                arrowprops={"arrowstyle": "->", "color": "C0"})
    ax.plot([], [], "ko", label="● stable/unstable boundary (min KK1T1)")
    ax.set_xlim(0, p["k_max"])
    ax.set_ylim(0, p["a_max"])
    ax.set_xlabel("KK1T1")
    ax.set_ylabel("A/b")
    ax.legend(fontsize=7, loc="upper left")
    # cross-check: the fixed-F (here F = 0) simulation sustains oscillation below the DF
    # threshold, i.e. the DF is slightly optimistic (spec Fig 5.8)
    traj = sim.FrictionBacklashLoop(p["sim_k"], 0.0).simulate(4.0, 3.0, p["sim_t"])
    t_late = p["sim_t"] * 0.75
    late = traj.evaluate(np.linspace(t_late, p["sim_t"], 2000))[2]
    k_min = [dots[f]["k"] if dots[f] else np.inf for f in p["F_over_KA"]]
    obtained = {
        "ch5_fig5_8_threshold_f0": dots[0.0]["k"],
        "ch5_fig5_8_dot_f0_u": dots[0.0]["u"],
        "ch5_fig5_8_friction_raises_gain": _decreasing(k_min[::-1]),
        "ch5_fig5_8_sim_sustains_below_df": bool(np.ptp(late) > 0.1 and
                                                p["sim_k"] < dots[0.0]["k"]),
    }
    obtained["ch5_fig5_8_dot_k_f0"] = dots[0.0]["k"]
    obtained["ch5_fig5_8_dot_k_f0p1"] = dots[0.1]["k"]
    obtained["ch5_fig5_8_dot_k_f0p2"] = dots[0.2]["k"]
    return TargetResult(pd.concat(rows, ignore_index=True), fig, obtained,
                        parameters=f"family F/KA = {p['F_over_KA']} (assumed); T1 = b = 1 "
                        "normalisation; simulation check at F = 0, "
                        f"KK1T1 = {p['sim_k']}")


@target("hirai_fig5_10", entries=True)
def fig5_10(settings: dict[str, Any], entries: dict[str, dict]) -> TargetResult:
    p = settings["ch4_5"]["fig5_10"]
    u = np.geomspace(p["u"]["start"], p["u"]["stop"], p["u"]["num"])
    f = fb.stop_limit(u)
    fig, ax = new_figure()
    ax.plot(u, f, "k-", label="(5.37)")
    ax.axhline(1 / np.sqrt(1 + np.pi**2 / 4), color="0.5", ls=":", lw=1,
               label="ωT1 → ∞: 1/√(1+π²/4)")
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    brackets = []
    for eid, e in entries.items():
        at = e.get("at", {})
        if at.get("what") == "stop_limit":
            obtained[eid] = float(fb.stop_limit(at["u"]))
        elif at.get("what") == "sim_stop_onset":
            us = at["u"]
            f0 = float(fb.stop_limit(us))
            # asymmetric start bracket, so that (5.37) is not a bisection point itself
            lo, hi = sim.stop_onset(us, 0.93 * f0, 1.05 * f0)
            brackets.append((us, lo, hi))
            ax.errorbar(us, 0.5 * (lo + hi), yerr=0.5 * (hi - lo), fmt="o", color="C3",
                        mfc="none")
            obtained[eid] = bool(lo <= f0 <= hi)
            notes[eid] = f"simulated onset in [{lo:.5f}, {hi:.5f}], (5.37) {f0:.5f}"
    ax.plot([], [], "o", color="C3", mfc="none", label="simulation: sticking onset")
    ax.fill_between(u, f, 0.6, color="0.9", label="stop region")
    ax.set_xscale("log")
    ax.set_ylim(0, 0.6)
    ax.set_xlabel("ωT1")
    ax.set_ylabel("F/KA")
    ax.legend(fontsize=8, loc="upper left")
    obtained["ch5_fig5_10_monotone"] = bool(np.all(np.diff(f) > 0))
    table = pd.DataFrame({"omega_T1": u, "F_over_KA_stop": f})
    return TargetResult(table, fig, obtained, notes, parameters="closed form (5.37); simulation of "
                        "the motor alone with stiction at ωT1 = "
                        + ", ".join(f"{b[0]:g}" for b in brackets))
