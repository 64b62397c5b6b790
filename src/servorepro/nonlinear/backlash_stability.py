"""Stability of the self-oscillations of the relay servo with backlash (Hirai, chapter 4,
L2068-2070, L2115, L2123): the author's method (Loeb's rule at each describing-function
intersection, :func:`~servorepro.nonlinear.backlash.loeb_stability`) side by side with the
simulated approach to the exact limit cycle from below and from above
(:func:`~servorepro.nonlinear.backlash_sim.cycle_approach`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from . import backlash as bl
from . import backlash_sim as sim

__all__ = ["StabilityProbes", "stability_case", "stability_family"]


@dataclass(frozen=True)
class StabilityProbes:
    """How one case is probed.

    Parameters
    ----------
    probe : float
        Loeb probes at ``a_P (1 -+ probe k/n_probe)``, ``k = 1..n_probe`` (0 < probe < 1).
    n_probe : int
        Probes on each side (>= 1).
    sim_start : tuple of float
        Simulation starts from rest at ``z = theta = s z_peak`` of the exact cycle, one
        below 1 and one above 1 (dimensionless).
    sim_periods : int
        Simulated periods of the exact cycle per start.
    sim_last : int
        Last periods compared with the exact cycle (< ``sim_periods``).
    sim_rtol : float
        Converged: the last peaks and periods within this relative deviation.
    """

    probe: float
    n_probe: int
    sim_start: tuple[float, float]
    sim_periods: int
    sim_last: int
    sim_rtol: float

    def __post_init__(self) -> None:
        if len(self.sim_start) != 2 or not self.sim_start[0] < 1 < self.sim_start[1]:
            raise ValueError(f"sim_start must be [below < 1, above > 1]; got "
                             f"{list(self.sim_start)}")
        if self.sim_last >= self.sim_periods:
            raise ValueError(f"sim_last={self.sim_last} must be < sim_periods="
                             f"{self.sim_periods}")

    @classmethod
    def from_config(cls, fam: dict[str, Any]) -> StabilityProbes:
        """From a config block with the keys of the fields.

        Parameters
        ----------
        fam : dict
            ``probe``, ``n_probe``, ``sim_start``, ``sim_periods``, ``sim_last``, ``sim_rtol``.

        Returns
        -------
        StabilityProbes
            The probes.

        Raises
        ------
        ValueError
            If ``sim_start`` is not ``[below 1, above 1]`` or ``sim_last >= sim_periods``.
        """
        return cls(fam["probe"], fam["n_probe"], tuple(fam["sim_start"]), fam["sim_periods"],
                   fam["sim_last"], fam["sim_rtol"])


def stability_case(b: float, h: float, KM: float, T1: float, L: float,
                   probes: StabilityProbes) -> dict[str, Any]:
    """Both stability verdicts for one case.

    Parameters
    ----------
    b : float
        Backlash half-width [rad] (>= 0).
    h : float
        Relay hysteresis width [rad] (>= 0).
    KM : float
        Motor gain times relay level [rad/s] (> 0).
    T1 : float
        Motor time constant [s] (> 0).
    L : float
        Switching dead time [s] (>= 0).
    probes : StabilityProbes
        The Loeb probes and the simulation starts.

    Returns
    -------
    dict
        ``b, h, L_s``; the first DF intersection ``omega_P`` [rad/s], ``a_P`` [rad], its
        point ``re_P, im_P`` on the loci and the loci gap ``gap_P``; ``n_intersections``;
        the Loeb counts ``loeb_below_enclosed, loeb_above_free`` (least over the
        intersections) and ``loeb_stable``; the exact cycle ``omega_exact`` [rad/s],
        ``peak_exact`` [rad]; the first simulated peaks over ``peak_exact``
        (``first_peak_below, first_peak_above``), the largest relative deviation of the
        last periods ``sim_deviation`` and ``sim_attracting``.
    """
    lo, hi = probes.sim_start
    verdicts = bl.loeb_stability(b, h, KM, T1, L, probes.probe, probes.n_probe)
    w_ex = bl.self_oscillation_exact(b, h, KM, T1, L)
    peak = bl.self_oscillation_peak(b, h, KM, T1, L)
    t_end = probes.sim_periods * 2 * np.pi / w_ex
    runs = [sim.cycle_approach(KM, T1, b, h, L, s * peak, t_end) for s in (lo, hi)]
    dev = [r.deviation(probes.sim_last, w_ex, peak) for r in runs]
    first = [r.peaks[0] / peak for r in runs]
    v0 = verdicts[0] if verdicts else None
    P = bl.amplitude_locus(v0.a, b, KM, L, v0.omega, h) if v0 else complex("nan")
    return {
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
        "sim_attracting": bool(max(dev) < probes.sim_rtol and first[0] < 1 < first[1]),
    }


def stability_family(KM: float, T1: float, L: float, b_values: Sequence[float],
                     h_values: Sequence[float], probes: StabilityProbes) -> pd.DataFrame:
    """:func:`stability_case` for ``(b, 0)``, ``b`` in ``b_values``, then every ``(b, h)``
    of the grid ``b_values x h_values``, one row each.

    Parameters
    ----------
    KM : float
        Motor gain times relay level [rad/s].
    T1 : float
        Motor time constant [s].
    L : float
        Switching dead time [s].
    b_values : sequence of float
        Backlash half-widths [rad].
    h_values : sequence of float
        Relay hysteresis widths [rad].
    probes : StabilityProbes
        The Loeb probes and the simulation starts.

    Returns
    -------
    pandas.DataFrame
        One row per case, the columns of :func:`stability_case`.
    """
    cases = [(b, 0.0) for b in b_values] + [(b, h) for b in b_values for h in h_values]
    return pd.DataFrame([stability_case(b, h, KM, T1, L, probes) for b, h in cases])
