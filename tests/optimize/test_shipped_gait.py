"""The shipped CoMan gait (coman_model/params/walk.json): it loads, it runs the walk it
was tuned for, and it walks (issue 12)."""
import numpy as np
import pytest

from coman_model.optimize.evaluate import evaluate
from coman_model.optimize.gaitfile import SHIPPED, load_gait
from coman_model.optimize.space import get_space
from dataclasses import replace


def _gait():
    reflex, settings, doc = load_gait(SHIPPED)
    return get_space(settings.space).vector(reflex), settings, doc


def test_shipped_gait_loads_with_provenance():
    x, settings, doc = _gait()
    assert settings.walker == "coman-morph"
    assert settings.bridge.get("morph", {}) in ({}, {"foot": 1.0, "trunk": 1.0})  # the real CoMan
    legs = doc["provenance"]["legs"]
    assert legs and all(leg["command"] for leg in legs)
    start = doc["provenance"].get("start", {})
    assert doc["provenance"]["evaluations"] == (sum(leg["evaluations"] for leg in legs)
                                                + start.get("evaluations", 0))
    # issue 12: the gait starts from home position, motionless, through its start servo
    # (report s.3.2.1), its search recorded
    assert settings.bridge.get("start") == "home" and settings.bridge.get("initial_speed") == 0.0
    assert settings.start_servo is not None and start["command"].startswith("python tools/")


def test_shipped_gait_stays_upright_and_moves_forward_3s():
    """One noisy 3 s walk with a seed the optimisation never saw: upright (trunk within
    40 deg), on the 0.3 m/s pace line, and stepping (at least 4 alternating strikes)."""
    x, settings, _ = _gait()
    r = evaluate(x, replace(settings, t_end=3.0), seed=987654)
    assert not r["fell"] and r["duration"] == pytest.approx(3.0, abs=1e-6)
    assert r["max_abs_pitch"] < np.radians(40)
    assert r["distance"] > 0.3 * (3.0 - 2.0)
    assert r["n_alternating"] >= 4


@pytest.mark.slow
def test_shipped_gait_walks_15s_at_0p4_on_5_fresh_seeds():
    """python -m pytest -m slow tests/optimize/test_shipped_gait.py"""
    x, settings, _ = _gait()
    s = replace(settings, t_end=15.0)
    for seed in range(424242, 424247):
        r = evaluate(x, s, seed=seed)
        assert not r["fell"] and r["t_ok"] == pytest.approx(15.0), (seed, r["fail_reason"])
        # issue 12: the report's 0.4 +- 0.05 m/s (Table 5.1), mean over the 15 s from home
        assert 0.35 <= r["mean_speed"] <= 0.45, (seed, r["mean_speed"])


@pytest.mark.slow
def test_shipped_gait_walks_at_half_its_step():
    """The gait is a solution of the model, not of its integration error: with the RK4
    step halved and the model unchanged (WalkSettings.refined) it walks 15 s on the same
    5 seeds at the same speed to within 0.05 m/s (docs/gait.md, "Integration error")."""
    x, settings, _ = _gait()
    s = replace(settings, t_end=15.0)
    for seed in range(424242, 424247):
        coarse, fine = evaluate(x, s, seed=seed), evaluate(x, s.refined(2), seed=seed)
        assert not fine["fell"] and fine["t_ok"] == pytest.approx(15.0), (seed, fine["fail_reason"])
        assert abs(fine["mean_speed"] - coarse["mean_speed"]) < 0.05, seed
