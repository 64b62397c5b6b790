"""Shared pieces of the builders of 004 谷藤・永江 (railway H∞ active suspension).

``settings`` is (a part of) the ``railway`` section of ``config/config.yaml``. This module
reads it (vehicle, weights, the as-printed method of each type, grids, labels), makes the
fixed-gamma designs once (the ``railway_designs`` step) and gives them to the figures, and
holds the drawing helpers the figures share. The models and solvers live in
:mod:`servorepro.railway` and :mod:`servorepro.hinf`.
"""

from __future__ import annotations

import logging
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import grids
from .. import railway as rw
from ..fileio import InputError, atomic_path
from ..hinf import HinfSynthesisError
from ..progress import Progress
from ..railway.store import DesignKey as StoredKey
from ..railway.store import save_designs
from ..registry import step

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
    return grids.geometric(settings["frequency_hz"])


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


def _load_sweep(path: Path, as_printed: bool = True) -> pd.DataFrame:
    """The successful designs of the sweep: as printed (default) or the other method."""
    df = pd.read_csv(path)
    return df[(df["as_printed"].astype(bool) == as_printed) & (df["status"] == "ok")]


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


#: The other LMI backend, which designs the mass designs of Figs 9/10 again: the same
#: problem, level and controller stage solved through other solver data, a cross-check
#: that the drawn results do not depend on how the LMIs reach the solver.
ALTERNATIVE_BACKEND = "direct"
ALTERNATIVE_LABEL = f"LMI, the same design by the {ALTERNATIVE_BACKEND} backend"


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
    the mass designs again by the other LMI backend, written exactly."""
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
