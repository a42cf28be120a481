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
