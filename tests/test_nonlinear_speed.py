"""The faster paths of the event-driven simulations give exactly the numbers of the plain
ones: a run without dense output has the same events and segments, and the peak search of
:func:`~servorepro.nonlinear.backlash_sim.cycle_approach` the same peaks as the generic
:meth:`~servorepro.nonlinear.simulate.Trajectory.evaluate` path."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from servorepro.nonlinear import backlash_sim as sim
from servorepro.nonlinear.loops import coulomb_servo_loop, stuck_fraction


def _same_run(a, b) -> None:
    assert a.events == b.events  # times, names and modes, exactly
    assert [(s[0], s[1], s[3]) for s in a.segments] == [(s[0], s[1], s[3]) for s in b.segments]


def test_servo_loop_without_dense_output_same_events_and_segments():
    opts = {"max_step": np.pi / 1.5 / 25, "rtol": 1e-10, "atol": 1e-12}
    loop = coulomb_servo_loop(0.3, 0.5, 1.5)  # sticks every half period
    dense = loop.simulate([0.0, 0.0], 12 * 2 * np.pi / 1.5, **opts)
    lean = loop.simulate([0.0, 0.0], 12 * 2 * np.pi / 1.5, dense_output=False, **opts)
    assert any(s[3].s == 0 for s in dense.segments)
    _same_run(dense, lean)
    assert stuck_fraction(dense, 20.0) == stuck_fraction(lean, 20.0)
    with pytest.raises(ValueError, match="dense output"):
        lean.evaluate(1.0)


def test_relay_backlash_without_dense_output_same_events_and_segments():
    loop = sim.RelayBacklashLoop(2.0, 0.5, b=0.1, h=0.05, L=0.02)
    dense = loop.simulate(0.4, 0.4, 8.0)
    lean = loop.simulate(0.4, 0.4, 8.0, dense_output=False)
    assert {n for _, n, _, _ in dense.events} >= {"relay+", "relay-", "release", "engage+"}
    _same_run(dense, lean)


def _peaks_generic(traj, n_grid: int) -> list[float]:
    """The peak search of ``cycle_approach`` on ``Trajectory.evaluate``, half cycle by
    half cycle."""
    t_sw = np.array([t for t, name, _, _ in traj.events if name.startswith("relay")])
    edges = np.concatenate([[0.0], t_sw, [traj.t_end]])
    peaks = []
    for t0, t1 in zip(edges[:-2], edges[1:-1], strict=True):
        tg = np.linspace(t0, t1, n_grid)
        zg = np.abs(traj.evaluate(tg)[0])
        i = int(np.argmax(zg))
        if 0 < i < n_grid - 1:
            opt = minimize_scalar(lambda t: -float(abs(traj.evaluate(t)[0, 0])),
                                  bounds=(tg[i - 1], tg[i + 1]), method="bounded",
                                  options={"xatol": 1e-12})
            peaks.append(max(float(zg[i]), -float(opt.fun)))
        else:
            peaks.append(float(zg[i]))
    return peaks


@pytest.mark.parametrize("b, h, L", [(0.1, 0.0, 0.0), (0.1, 0.05, 0.02), (0.0, 0.05, 0.0)])
def test_cycle_approach_peaks_equal_generic_evaluation(b, h, L):
    KM, T1, start, t_end = 2.0, 0.5, 0.6, 10.0
    got = sim.cycle_approach(KM, T1, b, h, L, start, t_end, n_grid=50)
    traj = sim.RelayBacklashLoop(KM, T1, b, h, L).simulate(start, start, t_end)
    want = _peaks_generic(traj, 50)
    assert len(want) > 6
    assert got.peaks.tolist() == want


def test_abs_position_equals_evaluate_at_boundaries_and_outside():
    traj = sim.RelayBacklashLoop(2.0, 0.5, b=0.1, h=0.05, L=0.02).simulate(0.4, 0.4, 5.0)
    edges = [s[0] for s in traj.segments] + [traj.t_end]
    t = np.concatenate([edges, np.linspace(-1.0, 6.0, 301)])
    absz = sim._abs_position(traj)
    assert [absz(float(x)) for x in t] == np.abs(traj.evaluate(t)[0]).tolist()
