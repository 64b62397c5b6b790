"""Figures of 002 檜崎「安定制御のための一計算法」 (NAL TM-80, 1966): 図1, 図2, 図3 and a
convergence-basin map beyond the paper. The method lives in :mod:`servorepro.rootshift`."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .. import grids
from ..figures import new_figure
from ..fileio import InputError
from ..progress import Progress
from ..registry import TargetResult, target
from ..rootshift import (
    AffinePolynomial,
    BasinMap,
    Increment,
    RootShiftError,
    RootShiftHistory,
    basin_of_convergence,
    match_roots,
    shift_roots,
)

log = logging.getLogger(__name__)

# A history counts as converged when the iterates are roots of the final polynomial:
# residual |g_i| at the printed level of case (a) (1e-10) and agreement with numpy.roots.
CONVERGED_RESIDUAL = 1e-10
ROOT_MATCH = 1e-8


# ------------------------------------------------------------------ config checks

def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _check_matrix(D: Any, where: str) -> tuple[int, int]:
    """``(n, P)`` of a coefficient map ``D`` (rows ``[D_i0, D_i1..D_iP]``), or InputError."""
    if not isinstance(D, list) or not D:
        raise InputError(f"config field '{where}': a non-empty list of rows "
                         "[constant, dC_i/dK_1, ...] is required")
    width = len(D[0]) if isinstance(D[0], list) else -1
    for i, row in enumerate(D):
        if not isinstance(row, list) or len(row) != width:
            raise InputError(f"config field '{where}[{i}]': every row needs the same length "
                             f"as row 0 ({width} numbers: constant and one per parameter); "
                             f"got {row!r}")
        for k, value in enumerate(row):
            if not _is_number(value):
                raise InputError(f"config field '{where}[{i}][{k}]': a number is required, "
                                 f"got {value!r}")
    if width < 2:
        raise InputError(f"config field '{where}': rows need at least 2 numbers (constant "
                         f"and one parameter), got {width}")
    return len(D), width - 1


def _check_length(values: Any, length: int, where: str, what: str) -> None:
    if not isinstance(values, list) or len(values) != length:
        raise InputError(f"config field '{where}': {length} numbers ({what}) are required, "
                         f"got {values!r}")
    for k, value in enumerate(values):
        if not _is_number(value):
            raise InputError(f"config field '{where}[{k}]': a number is required, "
                             f"got {value!r}")


def _check_increments(increments: Any, where: str) -> None:
    if not isinstance(increments, list) or not increments:
        raise InputError(f"config field '{where}': a non-empty list of increments is required")
    for k, value in enumerate(increments):
        try:
            Increment.parse(value)
        except (TypeError, ValueError):
            raise InputError(f"config field '{where}[{k}]': {value!r} is not an increment; "
                             "allowed: a number or '±<number>' (sign chosen per step)"
                             ) from None


def check_example1(ex1: dict[str, Any], where: str = "rootshift.example1") -> None:
    """Raise :class:`InputError` naming the field when example 1's config is malformed:
    ragged or non-numeric ``D``, ``K0`` or a case's ``alpha0`` of the wrong length,
    ``shifted_root`` outside ``1..n``, or an increment that is not a number / ``±x``."""
    n, P = _check_matrix(ex1["D"], f"{where}.D")
    _check_length(ex1["K0"], P, f"{where}.K0", f"one per parameter, P = {P}")
    r = ex1["shifted_root"]
    if not isinstance(r, int) or isinstance(r, bool) or not 1 <= r <= n:
        raise InputError(f"config field '{where}.shifted_root': a root number 1..{n} is "
                         f"required, got {r!r}")
    for case, spec in ex1["cases"].items():
        _check_length(spec["alpha0"], n, f"{where}.cases.{case}.alpha0",
                      f"one initial root per degree, n = {n}")
        _check_increments(spec["increments"], f"{where}.cases.{case}.increments")


def check_example2(ex2: dict[str, Any], where: str = "rootshift.example2") -> None:
    """Raise :class:`InputError` naming the field when example 2's config is malformed."""
    n, P = _check_matrix(ex2["D"], f"{where}.D")
    _check_length(ex2["K0"], P, f"{where}.K0", f"one per parameter, P = {P}")
    for key in ("alpha0_real", "alpha0_imag"):
        _check_length(ex2[key], n, f"{where}.{key}", f"one per root, n = {n}")


def check_basin(settings: dict[str, Any], where: str = "rootshift.basin") -> None:
    """Raise :class:`InputError` when the basin map cannot run: case (a)'s schedule must
    have fixed signs (the map runs the unsigned method) and the grid is over roots 1 and 2
    of a cubic with the shifted root 3."""
    ex1 = settings["example1"]
    if len(ex1["D"]) != 3 or ex1["shifted_root"] != 3:
        raise InputError(f"config field '{where}': the basin maps α1_0 x α2_0 with α3 shifted;"
                         f" it needs a cubic (3 rows of rootshift.example1.D) and "
                         f"rootshift.example1.shifted_root = 3, got {len(ex1['D'])} rows and "
                         f"{ex1['shifted_root']}")
    for k, value in enumerate(ex1["cases"]["a"]["increments"]):
        if Increment.parse(value).choose_sign:
            raise InputError(f"config field 'rootshift.example1.cases.a.increments[{k}]': the "
                             f"basin map runs case (a)'s schedule with fixed signs; got {value!r}")


# ------------------------------------------------------------------ example 1 (図1, 図2)

def example1_history(ex1: dict[str, Any], case: str) -> RootShiftHistory:
    """Run one case (a)-(f) of example 1 (eq. 3.3): K and the non-shifted roots free."""
    poly = AffinePolynomial(ex1["D"])
    P, n = poly.n_params, poly.degree
    shifted = P + ex1["shifted_root"] - 1
    unknowns = [i for i in range(P + n) if i != shifted]
    spec = ex1["cases"][case]
    return shift_roots(poly, spec["alpha0"], ex1["K0"], shifted, unknowns, spec["increments"])


def is_converged(history: RootShiftHistory) -> bool:
    """The figures' verdict: residual at case (a)'s printed level and roots that match
    ``numpy.roots`` of the final polynomial."""
    return (history.max_residual() <= CONVERGED_RESIDUAL
            and history.root_mismatch() <= ROOT_MATCH)


def history_table(history: RootShiftHistory, case: str) -> pd.DataFrame:
    """One row per iteration: iterates, prescribed increment, corrections, residuals."""
    P, n = history.poly.n_params, history.poly.degree
    data: dict[str, Any] = {"case": case, "j": history.iterations}
    alpha = history.alpha
    for i in range(n):
        if history.complex_roots:
            data[f"alpha{i + 1}_re"] = alpha[:, i].real
            data[f"alpha{i + 1}_im"] = alpha[:, i].imag
        else:
            data[f"alpha{i + 1}"] = alpha[:, i]
    for t in range(P):
        data[f"K{t + 1}"] = history.K[:, t]
    data["delta_prescribed"] = history.delta
    for k, comp in enumerate(history.unknowns):
        name = history.labels[comp].replace(" ", "_").replace("a", "alpha", 1) \
            if comp >= P else history.labels[comp]
        data[f"correction_{name}"] = history.correction[:, k]
    for i in range(n):
        data[f"abs_g{i + 1}"] = np.abs(history.g[:, i])
        if history.complex_roots:
            data[f"g{i + 1}_re"] = history.g[:, i].real
            data[f"g{i + 1}_im"] = history.g[:, i].imag
    data["score_plus"] = history.sign_scores[:, 0]
    data["score_minus"] = history.sign_scores[:, 1]
    return pd.DataFrame(data)


def _positive(values: np.ndarray) -> np.ndarray:
    """|values| with exact zeros masked (log axes cannot show them)."""
    out = np.abs(np.asarray(values)).astype(float)
    return np.where(out > 0, out, np.nan)


def _plot_history(ax_top, ax_bottom, history: RootShiftHistory, title: str) -> None:
    j = history.iterations
    P = history.poly.n_params
    for i in range(history.poly.degree):
        ax_top.semilogy(j, _positive(history.alpha[:, i]), "o-", ms=3,
                        label=rf"$|\alpha_{{{i + 1}}}|$")
    for t in range(P):
        ax_top.semilogy(j, _positive(history.K[:, t]), "s--", ms=3, label=rf"$|K_{{{t + 1}}}|$")
    ax_top.set_title(title, fontsize=9)
    ax_top.legend(fontsize=6, ncol=2)
    for k, comp in enumerate(history.unknowns):
        label = (rf"$|\delta K_{{{comp + 1}}}|$" if comp < P
                 else rf"$|\delta_{{{comp - P + 1}}}|$")
        ax_bottom.semilogy(j, _positive(history.correction[:, k]), "^-", ms=3, label=label)
    for i in range(history.poly.degree):
        ax_bottom.semilogy(j, _positive(history.g[:, i]), "x:", ms=4, label=rf"$|g_{{{i + 1}}}|$")
    ax_bottom.set_xlabel("iteration j")
    ax_bottom.legend(fontsize=6, ncol=2)


def compute_example1(ex1: dict[str, Any], cases: list[str]) -> dict[str, RootShiftHistory]:
    """The iteration histories of the given cases of example 1 (checked config)."""
    check_example1(ex1)
    return {case: example1_history(ex1, case) for case in cases}


def plot_example1(histories: dict[str, RootShiftHistory], labels: dict[str, str]) -> Figure:
    """One column per case: iterates and |K| above, corrections and residuals below."""
    cases = list(histories)
    fig, axes = new_figure(2, len(cases), width=4.0 * len(cases), height=6.2, sharex="col")
    for col, case in enumerate(cases):
        h = histories[case]
        verdict = "converges" if is_converged(h) else "does not converge"
        _plot_history(axes[0, col], axes[1, col], h, f"{labels[case]} case ({case}): {verdict}")
    axes[0, 0].set_ylabel(r"$|\alpha_i|$, $|K|$")
    axes[1, 0].set_ylabel(r"|corrections|, $|g_i|$")
    return fig


def example1_table(histories: dict[str, RootShiftHistory]) -> pd.DataFrame:
    return pd.concat([history_table(h, c) for c, h in histories.items()], ignore_index=True)


def _initial_residual(ex1: dict[str, Any], case: str) -> float:
    """max |f(-alpha_0; K_0)| at a case's printed initial guess (before any step)."""
    poly = AffinePolynomial(ex1["D"])
    alpha0 = np.asarray(ex1["cases"][case]["alpha0"], dtype=float)
    return float(np.max(np.abs(poly(-alpha0, ex1["K0"]))))


def _g0(history: RootShiftHistory, at: dict[str, Any], ex1: dict[str, Any], case: str
        ) -> float:
    """The printed 0g_i of cases (b)/(c) in the reading named by ``at['g_index']``.

    ``0``: the paper's index rule jg_i = f(-_{j+1}alpha_i; _{j+1}K) (line 353), i.e. the
    residual after the first step; ``initial_guess``: the residual at the guess itself."""
    if at["g_index"] == "initial_guess":
        return _initial_residual(ex1, case)
    return history.max_residual(int(at["g_index"]) + 1)


def _per_step(values: list[float]) -> str:
    return ", ".join(f"{v:.2g}" for v in values)


def _fig1_case_a(ex1: dict[str, Any], hs: dict[str, RootShiftHistory],
                 entries: dict[str, dict[str, Any]], obtained: dict[str, Any],
                 notes: dict[str, str]) -> None:
    """Entries of case (a): printed roots at j = 8, convergence, corrections, residuals."""
    at = entries["ex1_k0_approx_roots"]["at"]
    roots = AffinePolynomial(ex1["D"]).roots([at["K"]])
    obtained["ex1_k0_approx_roots"] = match_roots(at["printed_roots"], roots)
    notes["ex1_k0_approx_roots"] = ("roots of (3.3) at K = " f"{at['K']:g}: "
                                    + ", ".join(f"{r:.4f}" for r in roots))
    for eid in ("ex1a_alpha1_j8", "ex1a_alpha2_j8", "ex1a_alpha3_j8"):
        at = entries[eid]["at"]
        obtained[eid] = float(hs[at["case"]].alpha[at["j"], at["root"] - 1].real)
    at = entries["ex1a_constant_from_j"]["at"]
    obtained["ex1a_constant_from_j"] = hs[at["case"]].first_constant_iteration(
        at["constancy_tol"])
    at = entries["ex1a_corrections_j8"]["at"]
    h = hs[at["case"]]
    obtained["ex1a_corrections_j8"] = float(np.log10(h.max_correction(at["j"])))
    notes["ex1a_corrections_j8"] = (
        f"max correction at j = {at['j']}: {h.max_correction(at['j']):.3g}; per step: "
        + _per_step([h.max_correction(k) for k in range(1, at["j"] + 1)]))
    at = entries["ex1a_residual_j8"]["at"]
    h = hs[at["case"]]
    obtained["ex1a_residual_j8"] = float(np.log10(h.max_residual(at["j"])))
    notes["ex1a_residual_j8"] = (
        f"max |g_i| at j = {at['j']}: {h.max_residual(at['j']):.3g}; per step: "
        + _per_step([h.max_residual(k) for k in range(at["j"] + 1)]))
    at = entries["ex1a_alpha3_in_region"]["at"]
    lo, hi = at["region"]
    obtained["ex1a_alpha3_in_region"] = bool(lo < hs[at["case"]].alpha[-1, 2].real < hi)
    obtained["ex1a_k_exact"] = float(hs[entries["ex1a_k_exact"]["at"]["case"]].K[-1, 0])
    obtained["ex1a_roots_numpy"] = hs[entries["ex1a_roots_numpy"]["at"]["case"]
                                      ].root_mismatch()


def _fig1_cases_bc(ex1: dict[str, Any], hs: dict[str, RootShiftHistory],
                   entries: dict[str, dict[str, Any]], obtained: dict[str, Any],
                   notes: dict[str, str]) -> None:
    """Entries of cases (b), (c): larger 0g_i, residuals and roots that do not settle."""
    for eid in ("ex1b_g0_larger", "ex1c_g0_larger", "ex1c_g0_larger_at_guess"):
        at = entries[eid]["at"]
        mine = _g0(hs[at["case"]], at, ex1, at["case"])
        ref = _g0(hs[at["compare_to"]], at, ex1, at["compare_to"])
        obtained[eid] = bool(mine > ref)
        notes[eid] = (f"max |0g_i| ({at['g_index']}): case ({at['case']}) {mine:.3g}, "
                      f"case ({at['compare_to']}) {ref:.3g}")
    for eid in ("ex1b_residual_not_small", "ex1c_g12_not_small"):
        at = entries[eid]["at"]
        h = hs[at["case"]]
        # (c) prints the claim for g_1, g_2 only; (b) for every g_i.
        g_last = np.abs(h.g[-1, :2] if eid == "ex1c_g12_not_small" else h.g[-1])
        obtained[eid] = bool(np.max(g_last) > at["residual_floor"])
        notes[eid] = f"max |g| at the last step = {np.max(g_last):.3g}"
    for eid in ("ex1b_alpha_not_converged", "ex1c_alpha_not_converged"):
        at = entries[eid]["at"]
        h = hs[at["case"]]
        last_step = float(np.max(np.abs(h.alpha[-1] - h.alpha[-2])))
        obtained[eid] = bool(last_step > at["step_floor"])
        notes[eid] = f"max |Δα_i| in the last step = {last_step:.3g}"


@target("rootshift_fig1", entries=True)
def fig1(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    ex1 = settings["example1"]
    hs = compute_example1(ex1, ["a", "b", "c"])
    fig = plot_example1(hs, {"a": "図1(a)", "b": "図1(b)", "c": "図1(c)"})
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}
    _fig1_case_a(ex1, hs, entries, obtained, notes)
    _fig1_cases_bc(ex1, hs, entries, obtained, notes)
    params = (f"f(x)=x^3+(-0.26+K)x^2+(-0.26+K/2)x+0.0013, K0={ex1['K0'][0]}; "
              + "; ".join(f"({k}) α0={ex1['cases'][k]['alpha0']}" for k in "abc")
              + "; δ3 schedules as printed; float64 arithmetic")
    return TargetResult(example1_table(hs), fig, obtained, notes, params)


def _rises_note(rises: list[tuple[int, int, float]], standing: list[tuple[int, int]]) -> str:
    """``g2 j3 ×1.40 (undone)``-style list of the rises of one case."""
    if not rises:
        return "no rise"
    return ", ".join(f"g{i + 1} j{j} ×{f:.2f} ({'standing' if (i, j) in standing else 'undone'})"
                     for i, j, f in rises)


def _fig2_checks(ex1: dict[str, Any], hs: dict[str, RootShiftHistory],
                 entries: dict[str, dict[str, Any]]) -> tuple[dict[str, Any], dict[str, str]]:
    """Entries of cases (d)-(f): convergence, larger change of α3, decreasing g, stability."""
    obtained: dict[str, Any] = {}
    notes: dict[str, str] = {}

    def change(case: str) -> float:
        return abs(float(hs[case].alpha[-1, 2].real) - float(ex1["cases"][case]["alpha0"][2]))

    for eid in ("ex1d_converged", "ex1e_converged", "ex1f_converged"):
        at = entries[eid]["at"]
        h = hs[at["case"]]
        obtained[eid] = bool(h.max_residual() <= at["residual_tol"]
                             and h.root_mismatch() <= at["root_match"])
        signs = "".join("+" if d > 0 else "-" if d < 0 else "0" for d in h.delta[1:])
        notes[eid] = (f"max |g_i| = {h.max_residual():.3g}, roots vs numpy.roots "
                      f"{h.root_mismatch():.2g}; chosen signs {signs}; final α3 = "
                      f"{h.alpha[-1, 2].real:.6f}")
    for eid in ("ex1e_alpha3_change_larger", "ex1f_alpha3_change_larger"):
        at = entries[eid]["at"]
        obtained[eid] = bool(change(at["case"]) > change(at["compare_to"]))
        notes[eid] = (f"|Δα3|: ({at['case']}) {change(at['case']):.5f}, "
                      f"({at['compare_to']}) {change(at['compare_to']):.5f}")
    at = entries["ex1def_g_decreasing"]["at"]
    standing = {c: hs[c].rises_not_undone() for c in at["cases"]}
    obtained["ex1def_g_decreasing"] = sum(len(s) for s in standing.values())
    notes["ex1def_g_decreasing"] = "; ".join(
        f"({c}) " + _rises_note(hs[c].rises(), standing[c]) for c in at["cases"])
    for eid in ("ex1d_stable", "ex1e_stable", "ex1f_stable"):
        obtained[eid] = bool(np.all(hs[entries[eid]["at"]["case"]].alpha[-1].real > 0))
    return obtained, notes


@target("rootshift_fig2", entries=True)
def fig2(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    ex1 = settings["example1"]
    hs = compute_example1(ex1, ["d", "e", "f"])
    fig = plot_example1(hs, {"d": "図2(a)", "e": "図2(b)", "f": "図2(c)"})
    obtained, notes = _fig2_checks(ex1, hs, entries)
    params = (f"as 図1(a) (α0 = {ex1['cases']['d']['alpha0']}, K0 = {ex1['K0'][0]}); "
              "± steps keep the sign whose following correction is smaller")
    return TargetResult(example1_table(hs), fig, obtained, notes, params)


# ------------------------------------------------------------------ example 2 (図3)

def example2_history(ex2: dict[str, Any], solver: str = "lstsq") -> RootShiftHistory:
    """Example 2 (eq. 3.5) as printed: δ on Re α_A, Im α_C held at 0, the rest free."""
    poly = AffinePolynomial(ex2["D"])
    P, n = poly.n_params, poly.degree
    alpha0 = np.asarray(ex2["alpha0_real"]) + 1j * np.asarray(ex2["alpha0_imag"])
    shifted = P  # Re alpha_A  (the paper's alpha_1)
    held = P + 2 * n - 1  # Im alpha_C: alpha_C is a real root
    unknowns = [i for i in range(P + 2 * n) if i not in (shifted, held)]
    increments = [10.0 ** -(j + 1) for j in range(1, ex2["steps"] + 1)]
    return shift_roots(poly, alpha0, ex2["K0"], shifted, unknowns, increments,
                       complex_roots=True, solver=solver)


@dataclass(frozen=True)
class Example2:
    """図3's data: the minimum-norm history, its step conditioning, and the step at
    which the literal LU solve meets a singular system (0: never)."""

    history: RootShiftHistory
    cond: np.ndarray
    literal_fails_at: int


def compute_fig3(ex2: dict[str, Any]) -> Example2:
    """Example 2 with minimum-norm steps, and where the literal LU solve fails."""
    check_example2(ex2)
    h = example2_history(ex2, solver="lstsq")
    try:
        example2_history(ex2, solver="solve")
        literal_fails_at = 0
    except RootShiftError as exc:
        literal_fails_at = exc.step or 0
    return Example2(h, h.step_condition_numbers(), literal_fails_at)


def plot_fig3(data: Example2) -> Figure:
    h, cond = data.history, data.cond
    fig, (ax_g, ax_k) = new_figure(1, 2, width=10.0, height=4.6)
    j = h.iterations
    for i, name in enumerate("ABC"):
        ax_g.semilogy(j, _positive(h.g[:, i].real), "o-", ms=3, label=f"$|g_{{{name}R}}|$")
        ax_g.semilogy(j, _positive(h.g[:, i].imag), "x--", ms=4, label=f"$|g_{{{name}I}}|$")
    ax_g.set_xlabel("iteration j")
    ax_g.set_ylabel("|g|")
    ax_g.set_title(r"図3: residuals $f(-\alpha)$ (real and imaginary parts)", fontsize=9)
    ax_g.legend(fontsize=7, ncol=2)
    for t in range(h.poly.n_params):
        ax_k.plot(j, h.K[:, t], "s-", ms=3, label=f"$K_{{{t + 1}}}$")
    ax_k.set_xlabel("iteration j")
    ax_k.set_ylabel("K")
    ax_k2 = ax_k.twinx()
    ax_k2.semilogy(j, cond, "k:", label="cond(step matrix)")
    ax_k2.set_ylabel("condition number of the step system")
    ax_k.legend(fontsize=7, loc="center right")
    ax_k.set_title("parameters and step-system conditioning", fontsize=9)
    return fig


def _fig3_checks(data: Example2, entries: dict[str, dict[str, Any]]
                 ) -> tuple[dict[str, Any], dict[str, str]]:
    h = data.history
    total_shift = float(np.sum(np.abs(h.delta[1:])))
    dK = float(np.max(np.abs(h.K[-1] - h.K[0])))
    obtained = {
        "ex2_g_to_zero": h.max_residual(),
        "ex2_k_varies": dK / total_shift,
        "ex2_conjugate_limit": bool(abs(h.alpha[-1, 0] - np.conj(h.alpha[-1, 1]))
                                    < entries["ex2_conjugate_limit"]["at"]["conjugate_tol"]),
        "ex2_singular_limit": float(data.cond[-1]),
    }
    notes = {
        "ex2_k_varies": f"max |K_final - K_0| = {dK:.4f} against a total prescribed shift "
                        f"{total_shift:.4f} of Re α_A",
        "ex2_singular_limit": ("the literal solve (LU/Cramer) hits an exactly singular step at "
                               f"j = {data.literal_fails_at}; the figure uses minimum-norm steps"
                               if data.literal_fails_at else "the literal solve never failed"),
        "ex2_conjugate_limit": f"final α_A = {h.alpha[-1, 0]:.6f}, α_B = {h.alpha[-1, 1]:.6f}",
    }
    return obtained, notes


@target("rootshift_fig3", entries=True)
def fig3(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    check_example2(settings["example2"])
    steps = {e["at"]["steps"] for e in entries.values()}
    if len(steps) != 1:
        raise ValueError(f"rootshift_fig3 entries disagree on the step count: {sorted(steps)}")
    ex2 = {**settings["example2"], "steps": steps.pop()}
    data = compute_fig3(ex2)
    table = history_table(data.history, "example2")
    table["step_matrix_cond"] = data.cond
    obtained, notes = _fig3_checks(data, entries)
    params = (f"f(x)=x^3+(2+K1/2+K2/2)x^2+(3+K1/2+K2)x+0.021; K0={ex2['K0']}; "
              f"α0 = {list(ex2['alpha0_real'])} + j{list(ex2['alpha0_imag'])}; "
              f"jδ1 = 10^-(j+1), j = 1..{ex2['steps']}")
    return TargetResult(table, plot_fig3(data), obtained, notes, params)


# ------------------------------------------------------------------ basin (beyond the paper)

def compute_basin(settings: dict[str, Any]) -> BasinMap:
    """Both methods from every initial guess (α1_0, α2_0) of the grid, α3_0 fixed."""
    ex1, spec = settings["example1"], settings["basin"]
    check_example1(ex1)
    check_basin(settings)
    a1, a2 = grids.linear(spec["alpha1"]), grids.linear(spec["alpha2"])
    guesses = np.array([[x, y, spec["alpha3_0"]] for x in a1 for y in a2])
    progress = Progress("rootshift basin (least squares)", total=len(guesses), log=log)
    basin = basin_of_convergence(AffinePolynomial(ex1["D"]), guesses, ex1["K0"],
                                 ex1["shifted_root"] - 1, ex1["cases"]["a"]["increments"],
                                 spec["residual_tol"], progress=progress.advance)
    progress.done()
    return basin


def basin_table(settings: dict[str, Any]) -> pd.DataFrame:
    """Classify initial guesses (α1_0, α2_0) by convergence of both methods (case (a))."""
    basin = compute_basin(settings)
    method_alpha = np.sort(basin.method.alpha, axis=1)
    return pd.DataFrame({
        "alpha1_0": basin.alpha0[:, 0], "alpha2_0": basin.alpha0[:, 1],
        "alpha3_0": basin.alpha0[:, 2],
        "method_converged": basin.method_converged,
        "method_alpha_min": method_alpha[:, 0], "method_alpha_max": method_alpha[:, -1],
        "lsq_converged": [ls.converged for ls in basin.lsq],
        "lsq_nfev": [ls.nfev for ls in basin.lsq],
        "lsq_alpha_min": [float(np.min(ls.alpha)) for ls in basin.lsq],
        "lsq_alpha_max": [float(np.max(ls.alpha)) for ls in basin.lsq],
    })


def plot_basin(table: pd.DataFrame, settings: dict[str, Any]) -> Figure:
    ex1, spec = settings["example1"], settings["basin"]
    a1, a2 = grids.linear(spec["alpha1"]), grids.linear(spec["alpha2"])
    fig, axes = new_figure(1, 2, width=10.0, height=4.8, sharey=True)
    for ax, col, title in ((axes[0], "method_converged", "iterative root shifting (TM-80)"),
                           (axes[1], "lsq_converged", "scipy least_squares (full system)")):
        grid = table[col].to_numpy().reshape(a1.size, a2.size).T.astype(float)
        ax.pcolormesh(a1, a2, grid, cmap="Greens", vmin=-0.2, vmax=1.2, shading="nearest")
        ax.plot(*ex1["cases"]["a"]["alpha0"][:2], "r*", ms=10, label="case (a) guess")
        ax.set_title(f"{title}: {table[col].mean():.0%} converge", fontsize=9)
        ax.set_xlabel(r"initial $\alpha_{1,0}$")
        ax.legend(fontsize=7, loc="upper left")
    axes[0].set_ylabel(r"initial $\alpha_{2,0}$")
    return fig


def _basin_checks(table: pd.DataFrame, entries: dict[str, dict[str, Any]]
                  ) -> tuple[dict[str, Any], dict[str, str]]:
    at = entries["basin_case_a_converges"]["at"]
    near = table.iloc[((table["alpha1_0"] - at["alpha1_0"]) ** 2
                       + (table["alpha2_0"] - at["alpha2_0"]) ** 2).idxmin()]
    method, lsq = table["method_converged"].mean(), table["lsq_converged"].mean()
    obtained = {"basin_case_a_converges": bool(near["method_converged"]),
                "basin_lsq_at_least_as_large": bool(lsq >= method)}
    notes = {"basin_lsq_at_least_as_large": (f"converged fraction: method {method:.3f}, "
                                             f"least squares {lsq:.3f}")}
    return obtained, notes


@target("rootshift_basin", entries=True)
def basin(settings: dict[str, Any], entries: dict[str, dict[str, Any]]) -> TargetResult:
    ex1, spec = settings["example1"], settings["basin"]
    table = basin_table(settings)
    obtained, notes = _basin_checks(table, entries)
    params = (f"case (a) schedule, initial α3 = {spec['alpha3_0']}, K0 = {ex1['K0'][0]}; grid "
              f"{spec['alpha1']['num']}x{spec['alpha2']['num']}; converged: max |g_i| <= "
              f"{spec['residual_tol']:g}")
    return TargetResult(table, plot_basin(table, settings), obtained, notes, params)
