"""The walk evaluation and the command line on tiny real walks: evaluate's terms,
crash handling, bad parameter files, a tiny tools/optimize.py run and its resume, the
trunk-push hook; the validate_gait tool (slow: it compiles the push loop)."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from coman_model import perturb
from coman_model.optimize import evaluate as ev
from coman_model.optimize.space import get_space, reflex_space
from controller import ParameterError, params as cparams

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))
import optimize as optimize_tool  # noqa: E402


def test_space_matches_table_5_2():
    sp = reflex_space()
    assert sp.dim == 27 and sp.names == cparams.REFLEX_PARAM_NAMES
    assert sp.lower[sp.names.index("G_VAS")] == 0.6 and sp.upper[sp.names.index("G_VAS")] == 15.0
    u = sp.to_unit(sp.defaults)
    assert u[sp.names.index("G_HAM_HFL")] == pytest.approx(85.8509 / 150.0)
    assert np.allclose(sp.from_unit(u), sp.defaults, rtol=0, atol=1e-12)
    assert np.array_equal(sp.from_unit(np.full(27, 1.2)), sp.upper)   # clipped
    with pytest.raises(ParameterError, match="k_p = 30.0 outside"):
        sp.to_dict(np.where(np.array(sp.names) == "k_p", 30.0, sp.defaults))


def test_evaluate_a_short_walk():
    s = ev.WalkSettings(t_end=0.3)
    r = ev.evaluate(get_space().defaults, s, seed=0)
    assert set(s.term_names) <= set(r)
    assert r["duration"] == pytest.approx(0.3, abs=1e-9) and not r["fell"] and not r["crashed"]
    # report stage 1 is the distance fraction; 0.3 s from rest moves a few cm at most
    assert r["stage"] == 1
    assert r["fitness"] == pytest.approx(100.0 * max(r["distance"], 0.0) / 0.6, rel=1e-12)
    assert r["total_activation"] > 0.0 and r["error"] == ""
    assert np.isnan(r["min_speed"])   # 0.3 s: no stall window after the 2 s grace time
    again = ev.evaluate(get_space().defaults, s, seed=0)
    same = lambda a, b: a == b or (isinstance(a, float) and np.isnan(a) and np.isnan(b))
    assert again.keys() == r.keys()
    assert all(same(again[k], r[k]) for k in r if k != "eval_wall")     # deterministic


def test_crashed_simulation_scores_as_fall(monkeypatch):
    import mbs.dirdyn

    def boom(*a, **k):
        raise mbs.dirdyn.SimulationError("non-finite state (q, qd or ux)", None)

    monkeypatch.setattr(mbs.dirdyn, "simulate", boom)
    r = ev.evaluate(get_space().defaults, ev.WalkSettings(t_end=1.0), seed=0)
    assert r["crashed"] and r["fell"] and "non-finite" in r["error"]
    assert r["fitness"] == 0.0 and r["stage"] == 1


def test_bad_init_file_and_config_name_the_culprit(tmp_path, capsys):
    bad = dict(cparams.REFLEX_DEFAULTS, S0_VAS=2.0)
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(bad))
    assert optimize_tool.main(["--init", str(f), "--out", str(tmp_path / "o"), "--workers", "1"]) == 2
    assert "S0_VAS = 2.0 outside bounds" in capsys.readouterr().err
    f.write_text(json.dumps({k: v for k, v in cparams.REFLEX_DEFAULTS.items() if k != "k_d"}))
    assert optimize_tool.main(["--init", str(f), "--out", str(tmp_path / "o")]) == 2
    assert "missing parameters: ['k_d']" in capsys.readouterr().err
    assert optimize_tool.main(["--config", "torque_limt=50", "--out", str(tmp_path / "o")]) == 2
    assert "torque_limt" in capsys.readouterr().err
    assert optimize_tool.main(["--config", "torque_limit=lots", "--out", str(tmp_path / "o")]) == 2
    assert "torque_limit='lots'" in capsys.readouterr().err
    assert not (tmp_path / "o" / "checkpoint.pkl").exists()


def _cli(*args):
    p = subprocess.run([sys.executable, str(TOOLS / "optimize.py"), *args, "--no-progress"],
                       capture_output=True, text=True, timeout=600,
                       env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})
    assert p.returncode == 0, p.stderr
    return p


def _eval_rows(folder):
    with open(folder / "evaluations.csv") as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k != "eval_wall"} for r in rows]


def test_tiny_walk_optimisation_and_resume(tmp_path):
    """2 CMA-ES candidates x 2 runs of 0.3 s walks, warm-started from Table 5.2:
    3 iterations at once == 2 iterations, then --resume to 3."""
    init = tmp_path / "t52.json"
    cparams.save_reflex_params(init, cparams.default_reflex_params())
    common = ["--method", "cmaes", "--particles", "2", "--evals", "2", "--t-end", "0.3",
              "--workers", "1", "--seed", "4", "--init", str(init), "--spread", "0.05",
              "--config", "torque_limit=50"]
    _cli(*common, "--iterations", "3", "--out", str(tmp_path / "a"))
    _cli(*common, "--iterations", "2", "--out", str(tmp_path / "b"))
    _cli("--resume", str(tmp_path / "b"), "--iterations", "3", "--workers", "1")
    a, b = tmp_path / "a", tmp_path / "b"
    assert _eval_rows(a) == _eval_rows(b) and len(_eval_rows(a)) == 3 * 2 * 2
    for f in ("history.csv", "evaluations.csv", "best_params.json", "checkpoint.pkl", "fitness.png"):
        assert (a / f).stat().st_size > 0
    best = json.loads((a / "best_params.json").read_text())
    prov = best["provenance"]
    assert prov["method"] == "cmaes" and prov["seed"] == 4 and prov["iterations"] == 3
    assert prov["evaluations"] == 12 and prov["controller_options"]["torque_limit"] == 50.0
    assert "tools/optimize.py" in prov["command"]
    assert cparams.validate_reflex_params(best["params"])       # loadable by tools/walk.py
    # the logged best is reproduced by evaluate on its noise seeds
    s = ev.WalkSettings(**prov["settings"])
    x = get_space().vector(best["params"])
    assert min(ev.evaluate(x, s, k)["fitness"] for k in best["noise_seeds"]) == best["fitness"]


def test_push_hook_adds_the_force_in_its_window():
    import mbs
    eq = mbs.load("coman_groundwalker")
    from coman_model.walking import walk
    data, hooks, meta = walk(push=dict(force=-30.0, t_start=1.0, duration=0.2))
    assert hooks.ext_forces is perturb.push_ext_forces
    assert meta["walk"]["push"]["force"] == -30.0
    user, k = hooks.user, eq.point_index("trunk_com")
    P = np.zeros((eq.npt, 3))
    P[:, 2] = 1.0                                   # all points in the air: no ground force
    R = np.zeros((eq.npt, 3, 3))
    V, OM = np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3))
    for t, expect in ((0.99, 0.0), (1.0, -30.0), (1.19, -30.0), (1.2, 0.0)):
        F = np.zeros((eq.npt, 6))
        perturb.push_ext_forces(t, P, R, V, OM, data.ux, user, F)
        assert F[k, 0] == expect
        F[k, 0] = 0.0
        assert not F.any()
    with pytest.raises(ValueError, match="no point 'nose'"):
        walk(push=dict(force=1.0, point="nose"))


def test_helping_hand_servoes_speed_and_pitch_and_lets_go():
    """The hand's force and torque against a separate computation of its law
    (perturb module docstring) at points of its ramp, hold, fade and after."""
    import math
    import mbs
    eq = mbs.load("coman_groundwalker")
    from coman_model.walking import walk
    hand = dict(share=0.5, gain=100.0, speed=0.8, t_accel=1.0, t_release=2.0, fade=0.5,
                k_pitch=120.0, d_pitch=12.0, pitch=0.2)
    data, hooks, meta = walk(hand=hand)
    assert hooks.ext_forces is perturb.push_ext_forces
    assert meta["walk"]["hand"]["share"] == 0.5 and meta["walk"]["push"] is None
    user, k = hooks.user, eq.point_index("trunk_com")
    P = np.zeros((eq.npt, 3))
    P[:, 2] = 1.0                                   # all points in the air: no ground force
    theta, om, vx = 0.35, -0.4, 0.3
    R = np.zeros((eq.npt, 3, 3))
    R[k] = [[math.cos(theta), 0.0, math.sin(theta)], [0.0, 1.0, 0.0],
            [-math.sin(theta), 0.0, math.cos(theta)]]   # a forward lean of theta about +y
    V, OM = np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3))
    V[k, 0], OM[k, 1] = vx, om
    for t, grip, v_ref in ((0.25, 1.0, 0.2), (1.5, 1.0, 0.8), (2.2, 0.6, 0.8), (2.5, 0.0, 0.8),
                           (3.0, 0.0, 0.8)):
        F = np.zeros((eq.npt, 6))
        perturb.push_ext_forces(t, P, R, V, OM, data.ux, user, F)
        w = 0.5 * grip
        assert F[k, 0] == pytest.approx(w * 100.0 * (v_ref - vx), rel=1e-12, abs=1e-12)
        assert F[k, 4] == pytest.approx(-w * (120.0 * (theta - 0.2) + 12.0 * om), rel=1e-12,
                                        abs=1e-12)
        F[k, 0] = F[k, 4] = 0.0
        assert not F.any()
    for bad, msg in ((dict(share=1.5), "share"), (dict(gain=-1.0), "gain"),
                     (dict(t_accel=3.0, t_release=2.0), "t_release")):
        with pytest.raises(ValueError, match=msg):
            walk(hand=bad)


@pytest.mark.slow
def test_validate_gait_tool(tmp_path):
    out = tmp_path / "val"
    params = tmp_path / "t52.json"
    cparams.save_reflex_params(params, cparams.default_reflex_params())
    p = subprocess.run([sys.executable, str(TOOLS / "validate_gait.py"), str(params), "--seeds", "2",
                        "--t-end", "1.0", "--push-N", "300", "--push-time", "0.2",
                        "--push-duration", "0.2", "--push-seeds", "1", "--workers", "1",
                        "--out", str(out)], capture_output=True, text=True, timeout=900,
                       env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(open(out / "validation.csv")))
    assert [r["condition"] for r in rows] == ["noise seeds", "forward push", "backward push"]
    runs = json.loads((out / "validation.json").read_text())["runs"]
    # a 300 N push for 0.2 s (60 N s on 28 kg: > 2 m/s) moves the robot the pushed way
    d = {r["condition"]: r["distance"] for r in runs if r["condition"] != "noise seeds"}
    assert d["forward push"] > 0.1 and d["backward push"] < -0.1
    assert (out / "validation.png").stat().st_size > 0
