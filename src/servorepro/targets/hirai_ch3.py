"""Figures of 001 平井, chapter 3: servos with Coulomb friction and dead time.

Part A (Figs 3.2-3.6, 3.10-3.13): dead time in the electrical part, closed forms of
:mod:`servorepro.nonlinear.deadtime`, checked against the stick-slip delay-equation
simulation of :mod:`servorepro.nonlinear.delay_sim`. Part B (Figs 3.16-3.24): relay with
switching dead time, closed forms checked against the exact event-driven relay simulation
(:class:`~servorepro.nonlinear.delay_sim.TransitRelayLoop`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from ..figures import new_figure
from ..nonlinear import deadtime as dt
from ..nonlinear import sampled
from ..nonlinear.delay_sim import (
    friction_threshold,
    relay_delay_loop,
    simulate_friction_dde,
    switching_times,
)
from ..nonlinear.loops import half_period_jacobian
from ..nonlinear.simulate import LoopMode
from ..pipeline import TargetResult, target

SIM = {"rtol": 1e-10, "atol": 1e-12}


def _grid(g: dict[str, Any]) -> np.ndarray:
    return np.linspace(g["start"], g["stop"], g["num"])


def _s(settings: dict[str, Any]) -> dict[str, Any]:
    return settings["ch3"]  # the rule passes {"ch3": {only the keys used}}


def _zeta_tag(z: float) -> str:
    return f"{z:g}".replace(".", "")


# ---------------------------------------------------------------------------- Part A
@target("hirai_fig3_2")
def fig3_2(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["omega"])
    L = dt.df_delay(w)
    table = pd.DataFrame({"omega": w, "L": L})
    fig, ax = new_figure()
    ax.plot(L, w, "k-", label="cos ωL = ω² (3.7), principal branch")
    ax.set_xlim(0, 4)
    ax.set_ylim(0, 1)
    ax.set_xlabel("L = ω₀L′")
    ax.set_ylabel("ω (normalised by ω₀)")
    ax.legend(fontsize=8)
    probe = {"w04": 0.4, "w07": 0.7, "w09": 0.9}
    obtained = {f"ch3_fig3_2_l_{k}": float(dt.df_delay(v)) for k, v in probe.items()}
    obtained["ch3_fig3_2_l1_omega"] = float(np.interp(1.0, L[::-1], w[::-1]))
    return TargetResult(table, fig, obtained, parameters="independent of ζ and F (3.8)")


def _df_curve(w: np.ndarray, zeta: float) -> pd.DataFrame:
    """The describing-function self-oscillation curve of Fig 3.4 (where F/(Ka) >= 0) with
    the limit-cycle stability criterion (3.10)/(3.11) along it (its sign: F/K = a = 1)."""
    f = dt.df_friction_ratio(w, zeta)
    ok = f >= 0
    return pd.DataFrame({"zeta": zeta, "omega": w[ok], "L": dt.df_delay(w[ok]),
                         "F_over_Ka": f[ok],
                         "criterion": dt.limit_cycle_criterion(w[ok], 1.0, 1.0)})


@target("hirai_fig3_3")
def fig3_3(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["omega"])
    rows = []
    fig, ax = new_figure()
    for z in s["zeta"]:
        curve = _df_curve(w, z)[["zeta", "omega", "F_over_Ka"]]
        rows.append(curve)
        ax.plot(curve["omega"], curve["F_over_Ka"], label=f"ζ = {z:g}")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 3)
    ax.set_xlabel("ω (normalised)")
    ax.set_ylabel("F/(Ka)")
    ax.legend(fontsize=8)
    obtained = {f"ch3_fig3_3_z{_zeta_tag(z)}_w{_zeta_tag(x)}": float(dt.df_friction_ratio(x, z))
                for z in (0.2, 0.4) for x in (0.3, 0.5, 0.7, 0.8)}
    obtained["ch3_fig3_3_omega_c_z04"] = dt.critical_frequency(0.4)
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed, A4); √(1−ω⁴) form (3.9) corrected")


@target("hirai_fig3_4")
def fig3_4(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["omega"])
    rows = []
    fig, ax = new_figure()
    for z in s["zeta"]:
        curve = _df_curve(w, z)
        rows.append(curve.assign(criterion_sign=np.sign(curve.pop("criterion"))))
        ax.plot(curve["L"], curve["F_over_Ka"],
                label=f"ζ = {z:g}  (L_c = {dt.critical_delay(z):.3f})")
    # the printed (OCR'd) formulas for ζ = 0.4, for comparison
    fp = dt.df_friction_ratio(w, 0.4, form="printed")
    okp = fp >= 0
    ax.plot(dt.df_delay(w[okp], form="printed"), fp[okp], ":", color="0.3",
            label="ζ = 0.4, (3.8)/(3.9) as printed (√(1−ω²))")
    ax.axvline(0.75, color="C3", lw=0.8, ls="--")
    ax.text(0.05, 2.05, "printed (L1104): ζ = 0.4, F = 0\nunstable for L > 0.75", fontsize=7,
            color="C3")
    ax.set_xlim(0, 4)
    ax.set_ylim(0, 3)
    ax.set_xlabel("L = ω₀L′")
    ax.set_ylabel("F/(Ka)")
    ax.text(2.9, 0.1, "right of / below: unstable", fontsize=8)
    ax.legend(fontsize=7, loc="upper right")
    table = pd.concat(rows)
    lc_printed = float(dt.df_delay(np.sqrt(1 / (1 + 4 * 0.4**2)), form="printed"))
    obtained = {
        "ch3_fig3_4_lc_z04_printed": dt.critical_delay(0.4),
        "ch3_fig3_4_lc_z04": dt.critical_delay(0.4),
        "ch3_fig3_4_lc_z04_ocr_formula": lc_printed,
        "ch3_fig3_4_lc_z02": dt.critical_delay(0.2),
        "ch3_fig3_4_lc_z10": dt.critical_delay(1.0),
        "ch3_fig3_4_phase_at_lc_z04": float(dt.critical_frequency(0.4) * dt.critical_delay(0.4)),
    }
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed, A4); F = 0 intercepts L_c(ζ)")


def _limit_curves(w: np.ndarray, zeta: float, eps0: float) -> tuple[np.ndarray, np.ndarray]:
    fk = dt.stability_limit(w, zeta, eps0)
    ok = fk >= 0
    return dt.df_delay(w[ok]), fk[ok]


def _thresholds(s: dict[str, Any], cases: list[tuple[float, float, float]]) -> list[float]:
    d = s["dde"]
    return [friction_threshold(z, L, e, fk_max=1.5 * e, n_grid=d["n_grid"], n_pass=d["n_pass"],
                               tau_end=d["tau_end"], dt=d["dt"]) for z, L, e in cases]


def _df_at(L0: float, zeta: float, eps0: float, w: np.ndarray) -> float:
    L, fk = _limit_curves(w, zeta, eps0)
    return float(np.interp(L0, L[::-1], fk[::-1]))


@target("hirai_fig3_5")
def fig3_5(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["omega"])
    eps0 = s["fig3_5"]["eps0"]
    fig, ax = new_figure()
    rows = []
    for z in s["zeta"]:
        L, fk = _limit_curves(w, z, eps0)
        rows.append(pd.DataFrame({"zeta": z, "L": L, "F_over_K": fk, "source": "DF"}))
        ax.plot(L, fk, label=f"ζ = {z:g}")
    cases = [(z, L0, eps0) for z, L0 in s["fig3_5"]["sim"]]
    sims = _thresholds(s, cases)
    for (z, L0, _), fk in zip(cases, sims, strict=True):
        rows.append(pd.DataFrame({"zeta": [z], "L": [L0], "F_over_K": [fk],
                                  "source": "DDE simulation"}))
    ax.plot([c[1] for c in cases], sims, "o", mfc="none", color="k",
            label="○ stick-slip DDE simulation (replaces the analog computer)")
    ax.set_xlim(0, 4)
    ax.set_ylim(0, 2.0 * eps0 / 2)
    ax.set_xlabel("L = ω₀L′")
    ax.set_ylabel("F/K")
    ax.text(0.2, 0.9 * eps0 / 2, "above: settles (stable)", fontsize=8)
    ax.legend(fontsize=7, loc="upper right")
    obtained = {}
    for (z, L0, e), fk in zip(cases, sims, strict=True):
        tag = f"z{_zeta_tag(z)}_l{_zeta_tag(L0)}"
        df = _df_at(L0, z, e, w)
        obtained[f"ch3_fig3_5_df_{tag}"] = df
        obtained[f"ch3_fig3_5_sim_{tag}"] = abs(fk - df) / df
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"ε0 = {eps0}, ζ = {s['zeta']} (assumed, A4); a = ε0ω (A2)")


@target("hirai_fig3_6")
def fig3_6(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["omega"])
    p = s["fig3_6"]
    z = p["zeta"]
    fig, ax = new_figure()
    rows = []
    for e in p["eps0"]:
        L, fk = _limit_curves(w, z, e)
        rows.append(pd.DataFrame({"eps0": e, "L": L, "F_over_K": fk, "source": "DF"}))
        ax.plot(L, fk, label=f"ε0 = {e:g}")
    cases = [(z, L0, e) for e, L0 in p["sim"]]
    sims = _thresholds(s, cases)
    for (_, L0, e), fk in zip(cases, sims, strict=True):
        rows.append(pd.DataFrame({"eps0": [e], "L": [L0], "F_over_K": [fk],
                                  "source": "DDE simulation"}))
    ax.plot([c[1] for c in cases], sims, "o", mfc="none", color="k",
            label="○ stick-slip DDE simulation")
    ax.set_xlim(0, 4)
    ax.set_xlabel("L = ω₀L′")
    ax.set_ylabel("F/K")
    ax.legend(fontsize=8, loc="upper left")
    obtained = {f"ch3_fig3_6_df_e1_l{_zeta_tag(L0)}": _df_at(L0, z, 1.0, w)
                for L0 in (1.0, 1.5, 2.0, 3.0)}
    (_, L0, e), fk = cases[0], sims[0]
    obtained["ch3_fig3_6_sim_e1_l1"] = abs(fk - _df_at(L0, z, e, w)) / _df_at(L0, z, e, w)
    # homogeneity (3.3): the simulated threshold scales with eps0 (spec 6.1 property)
    fk2 = _thresholds(s, [(z, L0, 2 * e)])[0]
    obtained["ch3_fig3_6_sim_scaling"] = abs(fk2 / fk - 2.0)
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"ζ = {z}, ε0 = {p['eps0']} (assumed, A4)")


def _extrema(tau: np.ndarray, x: np.ndarray, v: np.ndarray) -> list[tuple[float, float]]:
    """(τ, x) where the velocity changes sign (the first, trivial start point excluded),
    located by linear interpolation of v between the recorded points (x by the parabola
    through the extremum: x changes by O(h²) there)."""
    i = np.nonzero((np.sign(v[:-1]) != np.sign(v[1:])) & (v[1:] != 0) & (tau[1:] > 0.5))[0]
    out = []
    for k in i:
        f = v[k] / (v[k] - v[k + 1]) if v[k] != v[k + 1] else 0.0
        h = tau[k + 1] - tau[k]
        # x(τ) ≈ x_k + v_k s + a s²/2 with a = (v_{k+1} - v_k)/h, extremum at s = f h
        a = (v[k + 1] - v[k]) / h
        out.append((float(tau[k] + f * h), float(x[k] + v[k] * f * h + 0.5 * a * (f * h) ** 2)))
    return out


def _delay_runs(p: dict[str, Any]) -> dict[float, dict[str, np.ndarray]]:
    out = {}
    for L in p["L"]:
        r = simulate_friction_dde(p["zeta"], L, 0.0, p["x0"], p["tau_end"], p["dt"],
                                  record_every=10)
        d = dt.delta_method(p["zeta"], L, p["x0"], p["dtau"], p["tau_end"])
        out[L] = {"tau": r["tau_rec"], "x": r["eps_rec"], "v": r["v_rec"], "delta": d}
    return out


def _delay_obtained(runs: dict[float, dict[str, np.ndarray]], fig_id: str) -> dict[str, Any]:
    obtained = {}
    for L, r in runs.items():
        tag = _zeta_tag(L)
        ex = _extrema(r["tau"], r["x"], r["v"])
        exd = _extrema(r["delta"]["tau"], r["delta"]["x"], r["delta"]["v"])
        obtained[f"ch3_{fig_id}_l{tag}_x1"] = ex[0][1]
        obtained[f"ch3_{fig_id}_l{tag}_tau1"] = ex[0][0]
        obtained[f"ch3_{fig_id}_l{tag}_x2"] = ex[1][1]
        obtained[f"ch3_{fig_id}_l{tag}_delta_x1"] = abs(exd[0][1] - ex[0][1]) / abs(ex[0][1])
        obtained[f"ch3_{fig_id}_l{tag}_grows"] = bool(abs(ex[2][1]) > abs(ex[0][1]))
    return obtained


@target("hirai_fig3_10")
def fig3_10(settings: dict[str, Any]) -> TargetResult:
    p = _s(settings)["fig3_10"]
    runs = _delay_runs(p)
    fig, axes = new_figure(1, len(runs), width=9.0, height=4.6)
    rows = []
    for ax, (L, r) in zip(np.atleast_1d(axes), runs.items(), strict=True):
        d = r["delta"]
        ax.plot(r["x"], r["v"], "k-", lw=0.9, label="exact DDE integration")
        ax.plot(d["x"], d["v"], "o-", ms=2.5, color="C3", lw=0.6,
                label=f"δ method, Δτ = {p['dtau']}")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x")
        ax.set_ylabel("ẋ")
        ax.set_title(f"L = {L:g} ({'stable' if L < dt.critical_delay(p['zeta']) else 'unstable'})",
                     fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
        rows.append(pd.DataFrame({"L": L, "method": "DDE", "tau": r["tau"], "x": r["x"],
                                  "x_dot": r["v"]}))
        rows.append(pd.DataFrame({"L": L, "method": "delta", "tau": d["tau"], "x": d["x"],
                                  "x_dot": d["v"]}))
    return TargetResult(pd.concat(rows), fig, _delay_obtained(runs, "fig3_10"),
                        parameters=f"ζ = {p['zeta']}, L = {p['L']}, x = {p['x0']} on [−L, 0], "
                                   f"Δτ = {p['dtau']} (printed, A5)")


@target("hirai_fig3_12")
def fig3_12(settings: dict[str, Any]) -> TargetResult:
    p = _s(settings)["fig3_10"]
    runs = _delay_runs(p)
    fig, ax = new_figure()
    rows = []
    for k, (L, r) in enumerate(runs.items()):
        d = r["delta"]
        ax.plot(np.r_[-L, r["tau"]], np.r_[p["x0"], r["x"]], color=f"C{k}",
                label=f"L = {L:g}, exact DDE")
        ax.plot(d["tau"], d["x"], "o", ms=2.5, mfc="none", color=f"C{k}",
                label=f"L = {L:g}, δ method")
        rows.append(pd.DataFrame({"L": L, "tau": r["tau"], "x": r["x"]}))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("τ = ω₀t")
    ax.set_ylabel("x(τ)")
    ax.legend(fontsize=8)
    return TargetResult(pd.concat(rows), fig, _delay_obtained(runs, "fig3_12"),
                        parameters=f"ζ = {p['zeta']}, L = {p['L']}, x = {p['x0']} on [−L, 0]")


def _friction_run(p: dict[str, Any]) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    r = simulate_friction_dde(p["zeta"], p["L"], p["fk"], p["eps0"], p["tau_end"], p["dt"],
                              record_every=10)
    d = dt.delta_method(p["zeta"], p["L"], p["eps0"], p["dtau"], p["tau_end"], fk=p["fk"])
    return r, d


def _friction_obtained(r, d, fig_id: str) -> dict[str, Any]:
    ex = _extrema(r["tau_rec"], r["eps_rec"], r["v_rec"])
    return {f"ch3_{fig_id}_eps_final": float(r["eps"]),
            f"ch3_{fig_id}_tau_stop": float(r["tau_stick"]),
            f"ch3_{fig_id}_first_reversal": ex[0][1],
            f"ch3_{fig_id}_delta_eps_final": float(d["x"][-1]),
            f"ch3_{fig_id}_within_band": bool(abs(float(r["eps"])) <= 0.5)}


@target("hirai_fig3_11")
def fig3_11(settings: dict[str, Any]) -> TargetResult:
    p = _s(settings)["fig3_11"]
    r, d = _friction_run(p)
    fig, ax = new_figure(width=6.0, height=5.0)
    ax.plot(r["eps_rec"], r["v_rec"], "k-", lw=0.9, label="exact stick-slip DDE")
    ax.plot(d["x"], d["v"], "o-", ms=2.5, lw=0.6, color="C3", label=f"δ method, Δτ = {p['dtau']}")
    ax.axvspan(-p["fk"], p["fk"], color="0.9", zorder=0, label="|ε| ≤ F/K")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("ε")
    ax.set_ylabel("ε̇")
    ax.legend(fontsize=7, loc="lower right")
    table = pd.concat([pd.DataFrame({"method": "DDE", "tau": r["tau_rec"], "eps": r["eps_rec"],
                                     "eps_dot": r["v_rec"]}),
                       pd.DataFrame({"method": "delta", "tau": d["tau"], "eps": d["x"],
                                     "eps_dot": d["v"]})])
    return TargetResult(table, fig, _friction_obtained(r, d, "fig3_11"),
                        parameters=f"ζ = {p['zeta']}, F/K = {p['fk']}, L = {p['L']}, "
                                   f"ε = {p['eps0']} on [−L, 0], Δτ = {p['dtau']} (printed)")


@target("hirai_fig3_13")
def fig3_13(settings: dict[str, Any]) -> TargetResult:
    p = _s(settings)["fig3_11"]
    r, d = _friction_run(p)
    fig, ax = new_figure()
    ax.plot(np.r_[-p["L"], r["tau_rec"]], np.r_[p["eps0"], r["eps_rec"]], "k-",
            label="exact stick-slip DDE")
    ax.plot(d["tau"], d["x"], "o", ms=2.5, mfc="none", color="C3", label="δ method")
    ax.axhspan(-p["fk"], p["fk"], color="0.92", zorder=0)
    ax.set_xlabel("τ = ω₀t")
    ax.set_ylabel("ε(τ)")
    ax.legend(fontsize=8)
    table = pd.DataFrame({"tau": r["tau_rec"], "eps": r["eps_rec"], "eps_dot": r["v_rec"]})
    return TargetResult(table, fig, _friction_obtained(r, d, "fig3_13"),
                        parameters=f"ζ = {p['zeta']}, F/K = {p['fk']}, L = {p['L']}, "
                                   f"ε = {p['eps0']} on [−L, 0] (printed)")


# ---------------------------------------------------------------------------- Part B
def _servo(s: dict[str, Any], alpha: float, L: float | None = None) -> dt.RelayDeadTime:
    r = s["relay"]
    return dt.RelayDeadTime(r["KM"], r["T1"], r["L"] if L is None else L, alpha)


def _locks(servo: dt.RelayDeadTime, A: float, omega: float, t_end: float = 10.0) -> bool:
    """Whether the simulated response from rest locks to the input period (the last five
    upward switching intervals equal 2π/ω to 1e-4 relative; unlocked responses deviate
    by 1e-2 or more, locked ones converge geometrically, 1e-5 after 10 s at 1.1 A_min)."""
    loop = relay_delay_loop(servo.KM, servo.T1, servo.L, servo.alpha,
                            lambda t: A * np.sin(omega * t))
    sw = switching_times(loop.simulate([0.0, 0.0], t_end, **SIM), upward=True)
    if sw.size < 7:
        return False
    return bool(np.all(np.abs(np.diff(sw[-6:]) * omega / (2 * np.pi) - 1) < 1e-4))


@target("hirai_fig3_16")
def fig3_16(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    w = _grid(s["fig3_16"]["omega"])
    fig, ax = new_figure()
    rows = []
    for k, a in enumerate(s["fig3_16"]["alpha"]):
        sv = _servo(s, a)
        ws = sv.omega_stag()
        for branch, ls in (("published", "-"), ("corrected", "--")):
            A = sv.minimum_amplitude(w, branch)
            rows.append(pd.DataFrame({"alpha": a, "omega": w, "A_min": A, "branch": branch,
                                      "stagnation": w > ws}))
            sel = w > ws if branch == "corrected" else np.ones_like(w, bool)
            if branch == "corrected" and not sel.any():
                continue
            ax.semilogy(w[sel], np.maximum(A[sel], 1e-4), ls, color=f"C{k}", lw=1.1,
                        label=f"F/M = {a:g}" if branch == "published" else None)
        if ws < w[-1]:
            ax.semilogy([ws], [float(sv.minimum_amplitude([ws * (1 - 1e-9)])[0])], "o",
                        mfc="none", color=f"C{k}")
    ax.plot([], [], "k-", label="(3.28) / (3.38) as published")
    ax.plot([], [], "k--", label="stagnation branch corrected (A ≥ |θ_s|, B1)")
    ax.set_ylim(1e-3, 50)
    ax.set_xlim(0, np.pi / s["relay"]["L"])
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel("A_min [rad]")
    ax.text(3, 0.002, "fundamental harmonic above the curves; ○ stagnation limit", fontsize=7)
    ax.legend(fontsize=7, loc="upper right")
    obtained: dict[str, Any] = {}
    for a in (0.1, 0.2, 0.4):
        sv = _servo(s, a)
        ws = sv.omega_stag()
        tag = _zeta_tag(a)
        low = float(sv.minimum_amplitude([ws * (1 - 1e-9)])[0])
        obtained[f"ch3_fig3_16_jump_published_a{tag}"] = float(
            sv.minimum_amplitude([ws * (1 + 1e-9)], "published")[0]) / low
        obtained[f"ch3_fig3_16_jump_corrected_a{tag}"] = abs(float(
            sv.minimum_amplitude([ws * (1 + 1e-9)], "corrected")[0]) / low - 1)
    obtained["ch3_fig3_16_low_a01_w10"] = float(_servo(s, 0.1).minimum_amplitude([10.0])[0])
    obtained["ch3_fig3_16_low_a0_w5"] = float(_servo(s, 0.0).minimum_amplitude([5.0])[0])
    obtained["ch3_fig3_16_a04_no_touch"] = _servo(s, 0.4).self_oscillation() is None
    obtained["ch3_fig3_16_a03_touch"] = float(_servo(s, 0.3).self_oscillation()[0])
    # simulation decides the branches: low branch at 0.97/1.03 A_min, high branch below
    # the published bound
    sv = _servo(s, 0.1)
    A10 = float(sv.minimum_amplitude([10.0])[0])
    obtained["ch3_fig3_16_sim_low_locked"] = _locks(sv, 1.10 * A10, 10.0)
    obtained["ch3_fig3_16_sim_low_unlocked"] = not _locks(sv, 0.97 * A10, 10.0)
    sv = _servo(s, 0.4)
    A_pub = float(sv.minimum_amplitude([35.0], "published")[0])
    A_cor = float(sv.minimum_amplitude([35.0], "corrected")[0])
    A_test = np.sqrt(A_pub * A_cor)  # geometric middle between the two bounds
    obtained["ch3_fig3_16_sim_high_locks_below_published"] = _locks(sv, A_test, 35.0)
    # the corrected branch reaches A = 0 where theta_s = 0: a stagnating self-oscillation
    # (spec B7), which the relay simulation with A = 0 finds as well
    w_b7 = brentq(lambda x: sv.stagnation(x)["theta_s"], sv.omega_stag() * 1.001,
                  np.pi / sv.L * 0.999)
    obtained["ch3_fig3_16_corrected_zero_a04"] = float(w_b7)
    _, sw = _sim_period(sv, 0.0, 1.0, [0.1, 0.0], 6.0)
    obtained["ch3_fig3_16_sim_stagnating_selfosc_a04"] = abs(
        2 * np.pi / float(np.mean(np.diff(sw[-4:]))) / w_b7 - 1)
    notes = {"ch3_fig3_16_sim_high_locks_below_published":
             f"ω = 35, F/M = 0.4: simulated at A = {A_test:.4g} (published bound "
             f"{A_pub:.4g}, corrected {A_cor:.4g})"}
    return TargetResult(pd.concat(rows), fig, obtained, notes,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, F/M = {s['fig3_16']['alpha']} "
                                   "(assumed, B2)")


def _sim_period(servo: dt.RelayDeadTime, A: float, omega: float, x0, t_end: float):
    """Simulated trajectory and the start of its last full frame-A period."""
    loop = relay_delay_loop(servo.KM, servo.T1, servo.L, servo.alpha,
                            lambda t: A * np.sin(omega * t))
    traj = loop.simulate(x0, t_end, **SIM)
    sw = switching_times(traj, upward=True)
    return traj, sw


@target("hirai_fig3_17")
def fig3_17(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    p = s["fig3_17"]
    A, w = p["A"], p["omega"]
    T = np.pi / w
    t = np.linspace(0, 2 * T, 801)
    fig, axes = new_figure(1, len(p["alpha"]), width=9.0, height=4.2)
    rows, obtained = [], {}
    for ax, a, lab in zip(np.atleast_1d(axes), p["alpha"], "ab", strict=False):
        sv = _servo(s, a)
        th, v = sv.waveform(t, w)
        traj, sw = _sim_period(sv, A, w, [0.0, 0.0], 8.0)
        v_sim = traj.evaluate(sw[-2] + t[:-1])[1]
        ax.plot(t, v, "k-", label="closed form (3.22)-(3.24)")
        ax.plot(t[:-1:20], v_sim[::20], "o", ms=3, mfc="none", color="C3",
                label="relay simulation")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_title(f"({lab}) F/M = {a:g}", fontsize=9)
        ax.set_xlabel("t [s] (frame A)")
        ax.set_ylabel("θ′ [rad/s]")
        ax.legend(fontsize=7, loc="lower right")
        rows.append(pd.DataFrame({"alpha": a, "t": t, "theta": th, "theta_dot": v}))
        t0 = float(sv.t0(w))
        phi1 = float(np.degrees(np.arcsin(sv.KM * float(sv.Q(w)) / A)))
        vv = sv.waveform(np.array([0.0, sv.L, T / 2]), w)[1]
        obtained.update({
            f"ch3_fig3_17{lab}_t0": t0, f"ch3_fig3_17{lab}_phi2_deg": np.degrees(w * t0),
            f"ch3_fig3_17{lab}_phi1_deg": phi1, f"ch3_fig3_17{lab}_v0": float(vv[0]),
            f"ch3_fig3_17{lab}_vl": float(vv[1]), f"ch3_fig3_17{lab}_vt2": float(vv[2]),
            f"ch3_fig3_17{lab}_max_theta": float(np.max(np.abs(th))),
            f"ch3_fig3_17{lab}_sim_waveform": float(np.max(np.abs(v_sim - v[:-1]))),
            f"ch3_fig3_17{lab}_no_stagnation": bool(t0 >= sv.L and w < sv.omega_stag()),
        })
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, A = {A}, ω = {w} (printed)")


@target("hirai_fig3_19")
def fig3_19(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    p = s["fig3_19"]
    A, w, a = p["A"], p["omega"], p["alpha"]
    sv = _servo(s, a)
    st = sv.stagnation(w)
    T = st["half_period"]
    t = np.linspace(0, 2 * T, 801)
    th, v = sv.stagnation_waveform(t, w)
    traj, sw = _sim_period(sv, A, w, [0.0, 0.0], 20.0)  # the dwell value converges slowly
    # frame B starts when the output reaches +M: L after an upward switching
    v_sim = traj.evaluate(sw[-2] + sv.L + t[:-1])[1]
    fig, ax = new_figure()
    ax.plot(t, v, "k-", label="closed form (3.30), (3.33) corrected")
    ax.plot(t[:-1:16], v_sim[::16], "o", ms=3, mfc="none", color="C3", label="relay simulation")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s] (frame B: output 0 → +M at t = 0)")
    ax.set_ylabel("θ′ [rad/s]")
    ax.legend(fontsize=8)
    table = pd.DataFrame({"t": t, "theta": th, "theta_dot": v})
    T_move = T - sv.L
    obtained = {"ch3_fig3_19_peak": float(sv.stagnation_waveform(T_move, w)[1]),
                "ch3_fig3_19_sim_theta_s": abs(abs(float(traj.evaluate(sw[-1])[0, 0]))
                                               - abs(st["theta_s"])),
                "ch3_fig3_19_sim_not_theta0": abs(abs(float(traj.evaluate(sw[-1])[0, 0]))
                                                  - abs(st["theta0"])),
                "ch3_fig3_19_t_stop": st["T_stop"],
                "ch3_fig3_19_theta0": st["theta0"], "ch3_fig3_19_theta_s": st["theta_s"],
                "ch3_fig3_19_v_013": float(sv.stagnation_waveform(0.13, w)[1]),
                "ch3_fig3_19_stagnates": bool(w > sv.omega_stag() and st["T_stop"] <= sv.L),
                "ch3_fig3_19_sim_waveform": float(np.max(np.abs(v_sim - v[:-1])))}
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, A = {A}, ω = {w}, F/M = {a} (printed)")


@target("hirai_fig3_20")
def fig3_20(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    T1 = s["relay"]["T1"]
    fig, ax = new_figure()
    rows = []
    for L in s["L_family"]:
        e = np.exp(-L / T1)
        a = np.linspace(0, e, s["fig3_20"]["alpha_num"], endpoint=False)
        ws = np.array([_servo(s, x, L).omega_stag() for x in a])
        rows.append(pd.DataFrame({"L": L, "alpha": a, "omega_stag": ws}))
        ax.plot(a, ws, label=f"L = {L:g} s")
    ax.set_yscale("log")
    ax.set_ylim(1, 500)
    ax.set_xlim(0, 1)
    ax.set_xlabel("F/M")
    ax.set_ylabel("ω [rad/s]")
    ax.text(0.05, 2, "stagnation above the curves", fontsize=8)
    ax.legend(fontsize=8)
    obtained = {f"ch3_fig3_20_l{_zeta_tag(L)}_a{_zeta_tag(a)}": _servo(s, a, L).omega_stag()
                for L, a in ((0.05, 0.1), (0.05, 0.4), (0.01, 0.5), (0.1, 0.3))}
    obtained["ch3_fig3_20_l005_a0"] = _servo(s, 0.0).omega_stag() * s["relay"]["L"] / np.pi
    # simulation just below/above the curve (α = 0.4, L = 0.05): dwell with θ' ≡ 0?
    sv = _servo(s, 0.4)
    w_st = sv.omega_stag()
    obtained["ch3_fig3_20_sim_below_no_dwell"] = not _dwells(sv, 10.0, 0.95 * w_st)
    obtained["ch3_fig3_20_sim_above_dwell"] = _dwells(sv, 10.0, 1.05 * w_st)
    return TargetResult(pd.concat(rows), fig, obtained,
                        parameters=f"T1 = {T1} (printed), L = {s['L_family']} (assumed, B3)")


def _dwells(sv: dt.RelayDeadTime, A: float, omega: float) -> bool:
    """Whether the simulated steady response has a dwell (friction-stuck segment)."""
    traj, _ = _sim_period(sv, A, omega, [0.0, 0.0], 6.0)
    return any(m.s == 0 and t1 - t0 > 1e-9 and t0 > 4.0 for t0, t1, _, m in traj.segments)


@target("hirai_fig3_21")
def fig3_21(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    T1 = s["relay"]["T1"]
    Ls = _grid(s["fig3_21"]["L"])
    astar = np.array([dt.self_oscillation_limit_alpha(L, T1) for L in Ls])
    fig, ax = new_figure()
    ax.plot(Ls, astar, "k-")
    ax.fill_between(Ls, 0, astar, color="0.9")
    ax.text(0.02, 0.05, "self-oscillation\n(no stagnation)", fontsize=8)
    ax.set_xlabel("L [s]")
    ax.set_ylabel("F/M")
    ax.set_xlim(0, Ls[-1])
    ax.set_ylim(0, 0.5)
    table = pd.DataFrame({"L": Ls, "alpha_star": astar})
    obtained = {f"ch3_fig3_21_astar_l{_zeta_tag(L)}": dt.self_oscillation_limit_alpha(L, T1)
                for L in (0.01, 0.05, 0.1, 0.2)}
    obtained["ch3_fig3_21_monotone"] = bool(np.all(np.diff(astar) < 0))
    obtained["ch3_fig3_21_grows_then_shrinks"] = bool(np.argmax(astar) not in (0,))
    # α* at L = 0.05 vs Fig 3.16 and the relay simulation (A = 0): α = 0.3 oscillates
    sv = _servo(s, 0.3)
    traj, sw = _sim_period(sv, 0.0, 1.0, [0.3, 0.0], 4.0)
    obtained["ch3_fig3_21_sim_a03_omega"] = float(2 * np.pi / np.mean(np.diff(sw[-4:])))
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {T1} (assumed as in all examples); α* depends on L/T1")


def _self_osc_family(s: dict[str, Any]) -> pd.DataFrame:
    T1 = s["relay"]["T1"]
    rows = []
    for L in s["L_family"]:
        astar = dt.self_oscillation_limit_alpha(L, T1)
        for a in np.linspace(0, astar, s["fig3_22_23"]["alpha_num"])[:-1]:
            res = _servo(s, float(a), L).self_oscillation()
            if res is not None:
                rows.append({"L": L, "alpha": a, "omega": res[0],
                             "phi2_deg": np.degrees(res[0] * res[1]), "curve": "solid"})
        sv = _servo(s, astar, L)
        rows.append({"L": L, "alpha": astar, "omega": sv.omega_s_limit(),
                     "phi2_deg": np.degrees(sv.omega_s_limit() * L), "curve": "limit"})
    # the dashed limit as a locus over L spanning the family (reading B3)
    for L in np.geomspace(min(s["L_family"]), max(s["L_family"]), 40):
        astar = dt.self_oscillation_limit_alpha(float(L), T1)
        w_s = _servo(s, astar, float(L)).omega_s_limit()
        rows.append({"L": L, "alpha": astar, "omega": w_s,
                     "phi2_deg": np.degrees(w_s * L), "curve": "locus"})
    return pd.DataFrame(rows)


def _plot_family(table: pd.DataFrame, col: str, ylabel: str):
    fig, ax = new_figure()
    for k, (L, g) in enumerate(table[table.curve.isin(("solid", "limit"))].groupby("L")):
        g = g.sort_values("alpha")  # the curve ends at its limit point (t0 = L)
        ax.plot(g.alpha, g[col], color=f"C{k}", label=f"L = {L:g} s")
    loc = table[table.curve == "locus"].sort_values("alpha")
    ax.plot(loc.alpha, loc[col], "k--", lw=1, label="limit: locus (α*(L), ω_s(L)) over L")
    lim = table[table.curve == "limit"]
    ax.plot(lim.alpha, lim[col], "o", mfc="none", color="k", label="end points α*(L)")
    ax.set_xlabel("F/M")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="best")
    return fig, ax


@target("hirai_fig3_22")
def fig3_22(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    table = _self_osc_family(s)
    fig, ax = _plot_family(table, "omega", "ω [rad/s]")
    ax.set_yscale("log")
    obtained = {f"ch3_fig3_22_l{_zeta_tag(L)}_a{_zeta_tag(a)}":
                _servo(s, a, L).self_oscillation()[0]
                for L, a in ((0.05, 0.1), (0.05, 0.3), (0.01, 0.4), (0.1, 0.2))}
    sv = _servo(s, 0.3)
    traj, sw = _sim_period(sv, 0.0, 1.0, [0.3, 0.0], 4.0)
    w_sim = float(2 * np.pi / np.mean(np.diff(sw[-4:])))
    obtained["ch3_fig3_22_sim_a03"] = abs(w_sim / sv.self_oscillation()[0] - 1)
    obtained["ch3_fig3_22_increasing"] = bool(all(
        np.all(np.diff(g.omega) > 0) for _, g in table[table.curve == "solid"].groupby("L")))
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {s['relay']['T1']}, L = {s['L_family']} (assumed, B3)")


@target("hirai_fig3_23")
def fig3_23(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    table = _self_osc_family(s)
    fig, ax = _plot_family(table, "phi2_deg", "φ2 = ω t0 [deg]")
    obtained = {}
    for L, a in ((0.05, 0.1), (0.01, 0.3), (0.1, 0.2)):
        w, t0 = _servo(s, a, L).self_oscillation()
        obtained[f"ch3_fig3_23_l{_zeta_tag(L)}_a{_zeta_tag(a)}"] = float(np.degrees(w * t0))
    lim = table[(table.curve == "limit") & np.isclose(table.L, 0.05)]
    obtained["ch3_fig3_23_limit_l005"] = float(lim.phi2_deg.iloc[0])
    return TargetResult(table, fig, obtained,
                        parameters=f"T1 = {s['relay']['T1']}, L = {s['L_family']} (assumed, B3); "
                                   "φ2 in degrees (unit not printed)")


@target("hirai_fig3_24")
def fig3_24(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    a = s["fig3_24"]["alpha"]
    sv = _servo(s, a)
    w, t0 = sv.self_oscillation()
    T = np.pi / w
    t = np.linspace(0, 2 * T, 801)
    th, v = sv.waveform(t, w)
    traj, sw = _sim_period(sv, 0.0, 1.0, [0.3, 0.0], 4.0)
    v_sim = traj.evaluate(sw[-2] + t[:-1])[1]
    fig, ax = new_figure()
    ax.plot(t, v, "k-", label="closed form, Q(ω) = 0 (3.41)")
    ax.plot(t[:-1:20], v_sim[::20], "o", ms=3, mfc="none", color="C3",
            label="relay simulation (A = 0, from θ = 0.3)")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s] (frame A)")
    ax.set_ylabel("θ′ [rad/s]")
    ax.legend(fontsize=8)
    vv = sv.waveform(np.array([0.0, sv.L, T / 2]), w)[1]
    obtained = {"ch3_fig3_24_omega": w, "ch3_fig3_24_phi2_deg": float(np.degrees(w * t0)),
                "ch3_fig3_24_v0": float(vv[0]), "ch3_fig3_24_vl": float(vv[1]),
                "ch3_fig3_24_max_theta": float(np.max(np.abs(th))),
                "ch3_fig3_24_sim_period": abs(float(sw[-1] - sw[-2]) / (2 * T) - 1),
                "ch3_fig3_24_sim_waveform": float(np.max(np.abs(v_sim - v[:-1])))}
    table = pd.DataFrame({"t": t, "theta": th, "theta_dot": v})
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}, F/M = {a} (printed); ω = {w:.4f}")


def _s1_obtained(case: sampled.PeriodicCase, prefix: str) -> dict[str, Any]:
    """S-1 (sec. 3.3) verdicts of one periodic oscillation, for the reference entries."""
    v = sampled.verdicts(case)
    out = {f"{prefix}_k_x": v["k_x"], f"{prefix}_k_l": v["k_L"],
           f"{prefix}_author_stable": v["author"]["stable"],
           f"{prefix}_author_max_modulus": v["author"]["max_modulus"],
           f"{prefix}_sigma_minus_stable": v["author_sigma_minus"]["stable"],
           f"{prefix}_corrected_stable": v["corrected"]["stable"],
           f"{prefix}_corrected_max_modulus": v["corrected"]["max_modulus"]}
    if case.A == 0:
        out[f"{prefix}_kf_after_neutral"] = float(np.min(np.abs(
            v["author_kf_after"]["neutral"] + 1)))
        out[f"{prefix}_kf_after_stable"] = v["author_kf_after"]["stable"]
    return out


@target("hirai_text_ch3_s0")
def text_ch3_s0(settings: dict[str, Any]) -> TargetResult:
    """S-0 (sec. 2.2): sign of the limit-cycle stability criterion (3.10)/(3.11) along the
    describing-function curves of Fig 3.4; negative everywhere means 'unstable'."""
    s = _s(settings)
    w = _grid(s["omega"])
    rows = []
    fig, ax = new_figure()
    for z in s["zeta"]:
        curve = _df_curve(w, z)
        rows.append(curve)
        ax.plot(curve["L"], curve["criterion"], label=f"ζ = {z:g}")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_xlim(0, 4)
    ax.set_xlabel("L = ω₀L′ along the Fig 3.4 curve")
    ax.set_ylabel("stability criterion (3.10)/(3.11), F/K = a = 1")
    ax.text(0.05, 0.95, "< 0: the limit cycle is unstable", transform=ax.transAxes,
            fontsize=8, va="top")
    ax.legend(fontsize=7)
    table = pd.concat(rows)
    obtained = {"ch3_s0_criterion_negative": bool(np.all(table["criterion"] < 0))}
    return TargetResult(table, fig, obtained,
                        parameters=f"ζ = {s['zeta']} (assumed, A4); ω grid of Fig 3.4")


def _s1_rows(s: dict[str, Any]) -> tuple[pd.DataFrame, dict[str, Any]]:
    """S-1 verdicts of the periodic oscillations of Figs 3.17(a), 3.17(b) and 3.24, with the
    Floquet multipliers of the simulated orbits (Jacobian of the half-period map) for the
    forced cases as the independent check."""
    p = s["fig3_17"]
    A, w = p["A"], p["omega"]
    T = np.pi / w
    rows, obtained = [], {}
    for a, lab in zip(p["alpha"], "ab", strict=False):
        sv = _servo(s, a)
        t0 = float(sv.t0(w))
        traj, sw = _sim_period(sv, A, w, [0.0, 0.0], 8.0)
        values = _s1_obtained(sampled.PeriodicCase(sv, A, w), f"ch3_s1_{lab}")
        # sampled where the output is +M and theta' > 0 (no transfer pending)
        t_mid = sw[-2] + (t0 + T) / 2
        loop = relay_delay_loop(sv.KM, sv.T1, sv.L, a, lambda x: A * np.sin(w * x))
        J = half_period_jacobian(loop, traj.evaluate(t_mid)[:, 0], LoopMode(1, 1, 1), t_mid, T,
                                 rtol=1e-11, atol=1e-13)
        z_sim = float(np.max(np.abs(np.linalg.eigvals(J))))
        values[f"ch3_s1_{lab}_sim_floquet"] = abs(
            z_sim - values[f"ch3_s1_{lab}_corrected_max_modulus"])
        obtained.update(values)
        rows.append({"case": f"Fig 3.17({lab})", "alpha": a, "A": A, "omega": w,
                     "author_max_modulus": values[f"ch3_s1_{lab}_author_max_modulus"],
                     "corrected_max_modulus": values[f"ch3_s1_{lab}_corrected_max_modulus"],
                     "simulated_max_modulus": z_sim})
    a = s["fig3_24"]["alpha"]
    sv = _servo(s, a)
    w24, _ = sv.self_oscillation()
    values = _s1_obtained(sampled.PeriodicCase(sv, 0.0, w24), "ch3_s1_24")
    obtained.update(values)
    rows.append({"case": "Fig 3.24", "alpha": a, "A": 0.0, "omega": w24,
                 "author_max_modulus": values["ch3_s1_24_author_max_modulus"],
                 "corrected_max_modulus": values["ch3_s1_24_corrected_max_modulus"],
                 "simulated_max_modulus": np.nan})
    return pd.DataFrame(rows), obtained


@target("hirai_text_ch3_s1")
def text_ch3_s1(settings: dict[str, Any]) -> TargetResult:
    s = _s(settings)
    table, obtained = _s1_rows(s)
    fig, ax = new_figure()
    x = np.arange(len(table))
    for k, (col, label) in enumerate((("author_max_modulus", "author's 3×3 (as printed)"),
                                      ("corrected_max_modulus", "corrected 2×2"),
                                      ("simulated_max_modulus", "simulated orbit (Floquet)"))):
        ax.bar(x + (k - 1) * 0.27, table[col], width=0.25, label=label)
    ax.axhline(1.0, color="C3", lw=0.8, ls="--", label="|z| = 1 (stability limit)")
    ax.set_xticks(x, table["case"])
    ax.set_ylabel("largest |z| of the sampled-data characteristic equation")
    ax.legend(fontsize=7)
    return TargetResult(table, fig, obtained,
                        parameters=f"KM = {s['relay']['KM']}, T1 = {s['relay']['T1']}, "
                                   f"L = {s['relay']['L']}; cases of Figs 3.17(a), (b), 3.24")
