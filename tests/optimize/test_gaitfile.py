"""Gait files (coman_model.optimize.gaitfile): round trip and clear errors."""
import json

import pytest

from controller import ParameterError
from coman_model.human import walk_params
from coman_model.optimize.evaluate import WalkSettings
from coman_model.optimize.gaitfile import load_gait, save_gait


def _settings():
    return WalkSettings(walker="coman-morph", space="gh2010", fitness="paced",
                        bridge=dict(morph=dict(foot=1.0, trunk=1.0), actuation="sea"))


def test_round_trip(tmp_path):
    p = save_gait(tmp_path / "g.json", walk_params(), _settings(), dict(command="x"))
    reflex, settings, doc = load_gait(p)
    assert reflex == walk_params()
    assert settings == _settings()
    assert doc["rules"] == "gh2010" and doc["provenance"] == dict(command="x")


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("settings"), "not a gait file"),
    (lambda d: d.update(rules="coman2013"), "rules 'coman2013'"),
    (lambda d: d["settings"].update(walker="robot"), "bad 'settings'"),
    (lambda d: d["settings"].update(colour="red"), "bad 'settings'"),
    (lambda d: d["reflex"].pop("S0_BAL"), "S0_BAL"),
])
def test_bad_files_name_the_problem(tmp_path, change, message):
    p = save_gait(tmp_path / "g.json", walk_params(), _settings(), {})
    d = json.loads(p.read_text())
    change(d)
    p.write_text(json.dumps(d))
    with pytest.raises(ParameterError, match=message) as e:
        load_gait(p)
    assert "g.json" in str(e.value)


def test_unreadable(tmp_path):
    with pytest.raises(ParameterError, match="cannot read"):
        load_gait(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ParameterError, match="invalid JSON"):
        load_gait(tmp_path / "bad.json")


def test_walk_tool_set_changes_the_gait_files_walk():
    from coman_model.optimize.continuation import apply_sets
    s = WalkSettings(walker="coman-morph", bridge=dict(actuation="ideal", tau_max=50))
    out = apply_sets(s, ['bridge.start="home"', "bridge.initial_speed=0",
                         'bridge.config_changes={"double_support": "latched_start"}', "t_end=3"])
    assert out.bridge == dict(actuation="ideal", tau_max=50, start="home", initial_speed=0,
                              config_changes=dict(double_support="latched_start"))
    assert out.t_end == 3 and s.bridge == dict(actuation="ideal", tau_max=50)   # s unchanged
    for bad, msg in (("bridge.start=home", "not JSON"), ("t_end", "not PATH=VALUE"),
                     ("no_such_field=1", "no_such_field")):
        with pytest.raises(ValueError, match=msg):
            apply_sets(s, [bad])


def test_placement_space_round_trip_and_reaches_the_bridge_walker():
    """gh2010+placement: the shipped gait's vector has placement off (ControllerConfig's
    defaults); a candidate's placement lands in the gait's settings.config and from there
    in the params of the controller that the coman-morph walk builds."""
    import dataclasses
    import numpy as np
    from controller import ControllerConfig
    from controller.params import N_PARAMS, P_PLACE_ALPHA0, P_PLACE_C_V, P_PLACE_GAIN
    from coman_model import interface
    from coman_model.optimize.evaluate import build_walk
    from coman_model.optimize.gaitfile import SHIPPED, gait_inputs, gait_vector
    from coman_model.optimize.space import PLACEMENT_BOUNDS, get_space
    reflex, settings, _ = load_gait(SHIPPED)
    space = get_space("gh2010+placement")
    assert space.dim == 27 + len(PLACEMENT_BOUNDS)
    x = gait_vector(space, reflex, settings)
    base = ControllerConfig()
    assert list(x[27:]) == [getattr(base, n) for n in PLACEMENT_BOUNDS]
    assert base.place_gain == 0.0 and base.place_damp == 0.0     # off
    x[27:] = [1.5, 0.1, 0.3, 0.5, 0.2]
    searched = dataclasses.replace(settings, space="gh2010+placement")
    r2, s2 = gait_inputs(space, x, searched)
    assert r2 == reflex and s2.space == "gh2010"
    # the gait's own controller options (the shipped one's muscle_strength) stay
    assert s2.config == {**settings.config,
                         **dict(zip(PLACEMENT_BOUNDS, [1.5, 0.1, 0.3, 0.5, 0.2]))}
    np.testing.assert_array_equal(gait_vector(space, r2, s2), x)
    _, hooks, _, _ = build_walk(r2, s2, seed=0)
    params = hooks.user[interface.P0:interface.P0 + N_PARAMS]
    assert (params[P_PLACE_GAIN], params[P_PLACE_ALPHA0], params[P_PLACE_C_V]) == (1.5, 0.3, 0.2)
