"""Railway builders of the frequency responses: Fig. 6 (types 1-4, continuous and sampled)
and Fig. 7 (the sampling period: responses, stability limits, controller zeros). Figs 6 and
7 are measurements in the paper; the builders draw their simulated counterparts."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import railway as rw
from ..figures import new_figure
from ..fileio import InputError
from ..railway.store import load_designs
from ..registry import TargetResult, target
from .railway_common import (
    MEAS,
    METHOD_STYLE,
    SAMPLED_STYLE,
    TYPE_COLORS,
    _design_label,
    _freq,
    _load_sweep,
    _loop_styles,
    _primary,
    _reference_variant,
    _sampled_loop,
    _sampling_variants,
    _stored_designs,
    _style_legend,
    _variant_column,
    _variant_text,
    _vehicle,
    _weights_text,
)

log = logging.getLogger(__name__)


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
        # Compared only between loops with a steady state: an unstable loop (mean inf) has
        # no response to be better than, and against it the claim would hold by convention.
        "fig7.1ms_better_response": bool(np.isfinite(mid[5.0]) and mid[1.0] < mid[5.0]),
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
