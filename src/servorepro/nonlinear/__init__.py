"""Servos with nonlinear elements (Hirai 1962): describing functions, exact relay limit
cycles, Coulomb-friction closed forms and an event-driven simulator.

Modules: :mod:`.describing` (describing functions), :mod:`.relay` (exact relay limit
cycle of any strictly proper plant), :mod:`.friction` (second/third-order servo with
Coulomb friction, ch. 1), :mod:`.relay_servo` (relay servo with friction, ch. 2),
:mod:`.squarewave` (square-wave responses, Appendix 1), :mod:`.simulate` (event-driven
hybrid simulator), :mod:`.loops` (the loops and steady-state read-outs used as
independent checks), :mod:`.deadtime` (dead time, ch. 3: closed forms),
:mod:`.delay_sim` (the delay-equation and transit-relay simulators and their read-outs),
:mod:`.sampled` (sampled-data stability of the ch. 3 oscillations), :mod:`.periodic`
(antiperiodic folding).
"""

from .describing import describing_function
from .relay import RelayLimitCycle, relay_limit_cycle

__all__ = ["RelayLimitCycle", "describing_function", "relay_limit_cycle"]
