"""The gait analysis tools: gait_sensitivity.py's one-at-a-time perturbations, its table
and one tiny run of the shipped gait through it; validate_gait.py's success interval,
its speed band, its seeds and its --refine check."""
import csv
import math
from pathlib import Path

import numpy as np
import pytest

from coman_model.optimize.space import get_space
from test_tools_bad_input import tool

sens = tool("gait_sensitivity")
ROOT = Path(__file__).resolve().parents[2]


def test_perturbations_move_one_parameter_and_clip_to_the_cube():
    space = get_space("gh2010")
    u0 = np.full(space.dim, 0.5)
    u0[0] = 0.97
    cases = sens.perturbations(space, u0, [space.names[0], space.names[3]], [-0.1, 0.1])
    assert [(n, s) for n, s, _ in cases] == [("gait", 0.0), (space.names[0], -0.1),
                                             (space.names[0], 0.1), (space.names[3], -0.1),
                                             (space.names[3], 0.1)]
    np.testing.assert_array_equal(cases[0][2], u0)
    assert cases[1][2][0] == pytest.approx(0.87) and cases[2][2][0] == 1.0   # clipped
    assert cases[4][2][3] == pytest.approx(0.6)
    for _, _, u in cases[1:]:
        assert np.count_nonzero(u != u0) == 1
    assert not np.shares_memory(cases[0][2], u0)


def test_table_means_over_seeds_and_speed_only_of_walks_that_did_not_fall():
    rows = [dict(param="a", step=0.1, walked=True, duration=10.0, mean_speed=0.6),
            dict(param="a", step=0.1, walked=False, duration=4.0, mean_speed=0.2),
            dict(param="a", step=-0.1, walked=False, duration=2.0, mean_speed=0.1)]
    cells = sens.table(rows, ["a"], [-0.1, 0.1])
    assert cells["a", 0.1] == (7.0, 0.6, 1, 2)
    d, v, ok, n = cells["a", -0.1]
    assert (d, ok, n) == (2.0, 0, 1) and math.isnan(v)


def test_the_tool_runs_a_step_of_the_shipped_gait(tmp_path, capsys):
    out = tmp_path / "s"
    assert sens.main(["--params", "k_p", "--steps", "0.05", "--t-end", "0.3",
                      "--workers", "1", "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "sensitivity.csv")))
    assert [(r["param"], float(r["step"])) for r in rows] == [("gait", 0.0), ("k_p", 0.05)]
    space = get_space("gh2010")
    lo, hi = space.lower[space.names.index("k_p")], space.upper[space.names.index("k_p")]
    from coman_model.optimize.gaitfile import SHIPPED, load_gait
    k_p = load_gait(SHIPPED)[0]["k_p"]
    assert float(rows[1]["value"]) == pytest.approx(k_p + 0.05 * (hi - lo))
    assert all(r["walked"] == "True" for r in rows)     # 0.3 s from home: standing, upright
    assert (out / "sensitivity.png").stat().st_size > 0
    assert sens.main(["--params", "k_q", "--out", str(out)]) == 2
    assert "k_q" in capsys.readouterr().err


def test_the_tool_moves_placement_kept_among_controller_options(tmp_path, capsys):
    # R2's gait keeps its swing-leg placement in settings.config (space "gh2010");
    # --space gh2010+placement moves it in the unit cube of PLACEMENT_BOUNDS (0..0.6 rad)
    gait = ROOT / "docs" / "continuation" / "R2" / "walk_0p425_15s.json"
    out = tmp_path / "p"
    assert sens.main([str(gait), "--space", "gh2010+placement", "--params", "place_alpha0",
                      "--steps", "0.05", "--t-end", "0.2", "--workers", "1",
                      "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "sensitivity.csv")))
    from coman_model.optimize.gaitfile import load_gait
    alpha0 = load_gait(gait)[1].config["place_alpha0"]
    assert float(rows[1]["value"]) == pytest.approx(alpha0 + 0.05 * 0.6)
    assert sens.main([str(gait), "--space", "nope", "--out", str(out)]) == 2
    assert "nope" in capsys.readouterr().err
    assert sens.main([str(gait), "--space", "reflex+start_servo", "--out", str(out)]) == 2
    assert "reflex space" in capsys.readouterr().err


@pytest.mark.parametrize("k,n", [(19, 20), (55, 60), (0, 5), (5, 5), (1, 3)])
def test_validate_gait_success_interval_is_wilsons(k, n):
    """validate_gait's 95 % interval of a success rate against scipy's Wilson interval."""
    from scipy.stats import binomtest
    low, high = tool("validate_gait").wilson_interval(k, n)
    ci = binomtest(k, n).proportion_ci(0.95, method="wilson")
    assert low == pytest.approx(ci.low, abs=1e-12) and high == pytest.approx(ci.high, abs=1e-12)


def test_validate_gait_row_counts_the_band_among_walks_that_succeed():
    """The speed range and the band count come from the walks that last the run: a fall
    at 0.40 m/s, in the band, is not a walk in the band."""
    walk = lambda v, d=15.0: dict(duration=d, fell=d < 15.0, distance=v * d, mean_speed=v,
                                  max_abs_torque=40.0)
    results = [walk(0.36), walk(0.44), walk(0.46), walk(0.40, d=7.0)]
    row = tool("validate_gait")._summary("noise seeds", 0.0, results, 15.0, (0.35, 0.45))
    assert (row["successes"], row["in_band"]) == (3, 2)
    assert (row["speed_min"], row["speed_max"]) == (0.36, 0.46)
    none = tool("validate_gait")._summary("noise seeds", 0.0, results[3:], 15.0)
    assert none["in_band"] == -1 and math.isnan(none["speed_min"])


@pytest.mark.parametrize("args,name", [(["--band", "0.45", "0.35"], "--band"),
                                       (["--first-seed", "-1"], "--first-seed")])
def test_validate_gait_band_and_first_seed_are_checked(capsys, args, name):
    with pytest.raises(SystemExit) as e:
        tool("validate_gait").main(["coman_model/params/walk.json", *args])
    assert e.value.code == 2 and name in capsys.readouterr().err


@pytest.fixture
def tools_optimize(monkeypatch):
    """As a script, validate_gait has tools/ on sys.path, so its `optimize` is
    tools/optimize.py (parse_config), not the tests' optimize folder."""
    import importlib.util
    import sys
    spec = importlib.util.spec_from_file_location("optimize", ROOT / "tools" / "optimize.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    monkeypatch.setitem(sys.modules, "optimize", script)   # restored after the test


def test_validate_gait_set_changes_a_gait_files_walk(tmp_path, capsys, tools_optimize):
    """--set changes the walk a gait file describes (here: the noise on one muscle
    only), as tools/walk.py --set; a bad value names the field and the muscle."""
    import json
    out = tmp_path / "v"
    assert tool("validate_gait").main(["coman_model/params/walk.json", "--seeds", "1",
                                       "--t-end", "0.2", "--push-N", "--workers", "1",
                                       "--set", 'config.noise_muscles=["SOL"]',
                                       "--out", str(out)]) == 0
    ran = json.loads((out / "validation.json").read_text())["settings"]
    assert ran["config"]["noise_muscles"] == ["SOL"]
    with pytest.raises(SystemExit) as e:
        tool("validate_gait").main(["coman_model/params/walk.json",
                                    "--set", 'config.noise_muscles=["GLUT"]'])
    err = capsys.readouterr().err
    assert e.value.code == 2 and "--set" in err and "GLUT" in err


def test_validate_gait_refine_factor_is_checked(capsys):
    with pytest.raises(SystemExit) as e:
        tool("validate_gait").main(["coman_model/params/walk.json", "--refine", "0"])
    assert e.value.code == 2 and "--refine" in capsys.readouterr().err


def test_validate_gait_walks_a_best_params_file_with_its_whole_walk(tmp_path, tools_optimize):
    """A corrector's best_params.json carries the whole WalkSettings it was scored with
    (walker, bridge, step, start servo); validate_gait walks that, not the default walk
    with its rules (a coman-morph gait's best used to be read as coman2013 parameters)."""
    from coman_model.optimize.gaitfile import gait_vector, load_gait
    from coman_model.optimize.space import get_space as space_of
    gait = ROOT / "docs" / "continuation" / "R2" / "walk_0p425_15s.json"
    reflex, settings, _ = load_gait(gait)
    from dataclasses import replace
    settings = replace(settings, space="gh2010+placement")
    space = space_of(settings.space)
    x = gait_vector(space, reflex, settings)
    best = tmp_path / "best_params.json"
    import json
    best.write_text(json.dumps(dict(params=space.to_dict(x),
                                    provenance=dict(settings=settings.to_dict()))))
    out = tmp_path / "v"
    assert tool("validate_gait").main([str(best), "--seeds", "1", "--t-end", "0.3",
                                       "--push-N", "--workers", "1", "--first-seed", "7",
                                       "--out", str(out)]) == 0
    record = json.loads((out / "validation.json").read_text())
    assert [r["seed"] for r in record["runs"]] == [7] and record["first_seed"] == 7
    ran = record["settings"]
    assert ran["walker"] == "coman-morph" and ran["bridge"]["dt"] == settings.bridge["dt"]
    assert ran["config"]["place_alpha0"] == settings.config["place_alpha0"]
    assert ran["t_end"] == 0.3 and ran["noise"] is True
