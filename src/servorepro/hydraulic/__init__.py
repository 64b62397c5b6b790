"""Non-linear hydraulic soft servo (000, 池谷・梶井, NAL TR-462, 1976).

The non-dimensional model of eqs (13), (15), (17) (with the OCR correction of eq 17: the
root holds C_L times the *acceleration*), the dimensional <-> non-dimensional conversion of
eqs (11)-(18), and two solvers of the braking transient that start at the end of valve
saturation (eq 19):

- :func:`solve_reference`: per case, scipy ``solve_ivp`` (stiff methods) with a signed
  event at the hydraulic lock and the exact local solution across it;
- :func:`solve_fast`: the whole parameter grid at once, either treatment (Strang
  splitting into exactly solvable parts, a step per lane, exact one-sided limits at the
  lock), checked against the reference in the tests.
"""

from .conversion import DimensionalServo, Scales, from_nondimensional, to_nondimensional
from .fast import solve_fast
from .model import TREATMENTS, SoftServo, initial_state, lock_ratio, rhs
from .solve import Outcome, SolverError, Trajectory, solve_reference

__all__ = [
    "TREATMENTS", "DimensionalServo", "Outcome", "Scales", "SoftServo", "SolverError",
    "Trajectory", "from_nondimensional", "initial_state", "lock_ratio", "rhs",
    "solve_fast", "solve_reference", "to_nondimensional",
]
