"""Railway designs written and read back exactly, the batched mass sweep against the
closed loop built one mass at a time, and the designs the figures request."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from servorepro import railway as rw
from servorepro.fileio import InputError
from servorepro.railway.store import DesignKey, load_designs, save_designs

P = rw.VehicleParameters()


def _lqg() -> ct.StateSpace:
    tuning = rw.LQGTuning(1e-6, 20.0, 1.0, (1e-4, 1e-4, 1e-4))
    return rw.lqg_controller(P, "y3", tuning)


def test_store_round_trip_is_bit_identical(tmp_path):
    rng = np.random.default_rng(3)
    K = ct.ss(rng.normal(size=(5, 5)) / 3, rng.normal(size=(5, 3)), rng.normal(size=(1, 5)),
              rng.normal(size=(1, 3)) * 1e-17)
    d = rw.HinfDesign(K, 763.4334588091544, 769.6868930483008, "lmi", 4, 10.0)
    heavy = P.with_body_mass(50.2)
    designs = {DesignKey(4, 10.0, P, "lmi"): d,
               DesignKey(4, 10.0, heavy, "lmi", "direct"): d}
    save_designs(tmp_path / "d.json", designs)
    back = load_designs(tmp_path / "d.json")
    assert list(back) == list(designs)
    for key, got in back.items():
        for name in ("A", "B", "C", "D"):
            np.testing.assert_array_equal(getattr(got.controller, name), getattr(K, name))
        assert (got.gamma_opt, got.gamma_achieved, got.method, got.ctype, got.weight_gamma) \
            == (d.gamma_opt, d.gamma_achieved, "lmi", 4, 10.0)
        assert key.vehicle in (P, heavy)


def test_load_designs_refuses_other_content(tmp_path):
    (tmp_path / "x.json").write_text('{"type": 4}')
    with pytest.raises(InputError, match="list of design records"):
        load_designs(tmp_path / "x.json")


@pytest.mark.parametrize("roll_inertia", ["fixed", "scaled"])
def test_mass_sweep_equals_loops_built_one_at_a_time(roll_inertia):
    K = _lqg()
    ratios = np.geomspace(0.2, 4.0, 17)
    one = [rw.spectral_abscissa(rw.closed_loop(P.with_body_mass(r * P.m2, roll_inertia), K,
                                               "y3")) for r in ratios]
    np.testing.assert_array_equal(rw.mass_sweep(P, K, "y3", ratios, roll_inertia), one)


def test_stability_range_limits_are_crossings():
    K = _lqg()
    lo, hi = rw.stability_range(P, K, "y3", "fixed", lo=0.05, hi=10.0)
    assert 0.05 < lo < 1.0 < hi < 10.0

    def alpha(r: float) -> float:
        return float(rw.mass_sweep(P, K, "y3", [r])[0])

    for limit, inside, outside in ((lo, 1 + 1e-4, 1 - 1e-4), (hi, 1 - 1e-4, 1 + 1e-4)):
        assert alpha(limit * inside) < 0 <= alpha(limit * outside)


def test_mass_sweep_refuses_a_controller_of_the_wrong_size():
    with pytest.raises(ValueError, match="measurements of y2"):
        rw.mass_sweep(P, _lqg(), "y2", [1.0])


def test_design_requests_cover_the_figures_once(config):
    from servorepro.targets.railway_common import design_requests

    settings = config["railway"]
    req = design_requests(settings)
    assert len(req) == len(set(req))
    veh = rw.VehicleParameters(**settings["vehicle"])
    ms = settings["mass"]
    assert (2, float(settings["design_gamma"]["type2"]), veh) in req
    assert (ms["type"], float(ms["gamma"]), veh) in req
    for m2 in ms["design_m2"]:
        assert (ms["type"], float(ms["gamma"]), veh.with_body_mass(m2, ms["roll_inertia"])) in req
