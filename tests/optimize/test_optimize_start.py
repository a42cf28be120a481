"""tools/optimize_start.py: a start-servo search of a fixed gait (tiny budget), its gait
file, and its errors."""
import json

import pytest

from coman_model.optimize.gaitfile import SHIPPED, load_gait
from tests.tools.test_tools_bad_input import tool


@pytest.fixture(scope="module")
def search(tmp_path_factory):
    out = tmp_path_factory.mktemp("start") / "s"
    ost = tool("optimize_start")
    assert ost.main([str(SHIPPED), "--out", str(out), "--population", "4", "--iterations", "1",
                     "--evals", "1", "--t-end", "0.3", "--workers", "1", "--no-progress"]) == 0
    return ost, out


def test_search_logs_and_resumes(search):
    ost, out = search
    best = json.loads((out / "best_params.json").read_text())
    assert best["space"] == "start_servo" and len(best["params"]) == 9
    assert ost.main(["--resume", str(out), "--iterations", "2", "--workers", "1",
                     "--no-progress"]) == 0
    rows = (out / "history.csv").read_text().strip().splitlines()
    assert len(rows) == 3        # header + 2 iterations


def test_ship_keeps_the_gait_and_adds_the_start(search, tmp_path):
    ost, out = search
    path = ost.ship(out, tmp_path / "g.json")
    reflex, settings, doc = load_gait(path)
    reflex0, settings0, doc0 = load_gait(SHIPPED)
    assert reflex == reflex0                       # the reflexes were not searched
    assert settings.bridge["start"] == "home" and settings.bridge["initial_speed"] == 0.0
    assert settings.t_end == settings0.t_end and settings.space == settings0.space
    best = json.loads((out / "best_params.json").read_text())["params"]
    assert settings.start_servo["t_release"] == best["t_release"]
    assert settings.start_servo["pose"]["RHipSag"] == best["pose_RHipSag"]
    assert doc["provenance"]["start"]["command"].startswith("python tools/optimize_start.py")
    # the shipped gait's own start searches stay in front, and every walk counts once
    start0, start = doc0["provenance"]["start"], doc["provenance"]["start"]
    assert start["legs"][:-1] == start0["legs"] and start["legs"][-1]["folder"] == out.name
    assert doc["provenance"]["evaluations"] == (doc0["provenance"]["evaluations"]
                                                + start["legs"][-1]["evaluations"])


def test_bad_init_is_named(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"params": {"x": 1}}))
    ost = tool("optimize_start")
    assert ost.main([str(SHIPPED), "--out", str(tmp_path / "o"), "--init", str(bad)]) == 2
    assert "bad.json" in capsys.readouterr().err


def test_a_search_starts_from_the_gaits_own_servo_unless_told(tmp_path):
    import dataclasses
    ost = tool("optimize_start")
    _, settings, _ = load_gait(SHIPPED)
    assert ost.first_servo(settings) == settings.start_servo
    bare = dataclasses.replace(settings, start_servo=None)
    assert ost.first_servo(bare) == ost.initial_servo(bare)
    other = dict(settings.start_servo, t_release=0.7)
    path = tmp_path / "g.json"
    doc = json.loads(SHIPPED.read_text())
    doc["settings"]["start_servo"] = other
    path.write_text(json.dumps(doc))
    assert ost.first_servo(settings, str(path))["t_release"] == 0.7
