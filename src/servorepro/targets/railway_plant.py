"""Railway builders of the plant and the weights: Table 1 and Fig. 4."""

from __future__ import annotations

import logging
from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from .. import railway as rw
from ..figures import new_figure
from ..registry import TargetResult, target
from .railway_common import (
    _freq,
    _math_label,
    _vehicle,
    _weights,
    _weights_text,
)

log = logging.getLogger(__name__)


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
    f = grids.geometric(settings["fig4"]["frequency_hz"])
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
