"""General H∞ toolkit: norms, checked Riccati synthesis and a scaled cvxpy LMI synthesis.

Every routine takes a generalised plant as a ``control.StateSpace`` with inputs ``[w; u]``
and outputs ``[z; y]`` (python-control's convention, the last ``ncon`` inputs and ``nmeas``
outputs are the control channels) and returns a controller ``K: y -> u`` for positive
feedback ``u = K y``. The achieved closed-loop norm is always recomputed by
:func:`hinf_norm`, never taken from a solver, and both syntheses return only *certified*
results (``HinfResult.certified``): every level they report is checked against that norm
(and, for the LMI, against the level its own solution certifies,
:mod:`servorepro.hinf.certificate`); otherwise they raise :class:`HinfSynthesisError`.
"""

from servorepro.hinf.lmi import lmi_synthesis
from servorepro.hinf.norms import hinf_norm, hinf_norm_peak, is_stable, sigma_max_grid
from servorepro.hinf.plant import (
    HinfResult,
    HinfSynthesisError,
    Partition,
    closed_loop,
    partition,
    undo_loop_shift,
)
from servorepro.hinf.riccati import central_controller, is_regular, riccati_synthesis
from servorepro.hinf.scaling import scale_plant

__all__ = [
    "HinfResult",
    "HinfSynthesisError",
    "Partition",
    "central_controller",
    "closed_loop",
    "hinf_norm",
    "hinf_norm_peak",
    "is_regular",
    "is_stable",
    "lmi_synthesis",
    "partition",
    "riccati_synthesis",
    "scale_plant",
    "sigma_max_grid",
    "undo_loop_shift",
]
