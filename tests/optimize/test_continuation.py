"""The gait continuation (coman_model.optimize.continuation) on a synthetic homotopy,
and the two homotopies' walkers (coman_model.human) against independent references."""
import json

import numpy as np
import pytest

from coman_model.optimize.continuation import (STATE, Stage, midpoint, ramp_schedule,
                                               run_continuation, set_path)
from coman_model.optimize.evaluate import SyntheticSettings, WalkSettings
from coman_model.optimize.executors import SerialExecutor


def _schedule(offsets):
    return [Stage(f"o{o:g}", dict(offset=o)) for o in offsets]


def test_continuation_follows_a_moving_optimum(tmp_path):
    """The sphere's optimum moves 0 -> 1; the start (x = 0) scores -(dim * o^2) at
    offset o, so the predictor fails at o = 0.5 (-0.75 < -0.1) and the CMA-ES corrector
    must move x; at the end x sits within the target of the last optimum."""
    base = SyntheticSettings(function="sphere", dim=3, lower=-2, upper=2)
    state = run_continuation(tmp_path, base, _schedule([0.0, 0.5, 1.0]), np.zeros(3),
                             SerialExecutor(), evals=1, population=8, sigma=0.1,
                             max_iterations=80, target=-0.1, progress=False, log=lambda m: None)
    assert state["failed"] is None
    assert [d["name"] for d in state["done"]] == ["o0", "o0.5", "o1"]
    assert state["done"][0]["how"] == "predictor"
    assert state["done"][1]["how"] == "corrector"
    x = np.array(state["done"][-1]["x"])
    assert np.sum((x - 1.0) ** 2) <= 0.1
    assert json.loads((tmp_path / STATE).read_text())["done"][-1]["x"] == state["done"][-1]["x"]


def test_continuation_halves_a_step_it_cannot_take(tmp_path):
    """With a short, small-step corrector a jump 0 -> 2 fails; the step is halved
    (stages at 1, 0.5, ... are inserted, each with its own name and folder) and the
    chain moves on in smaller steps; every stage reached is one the returned parameters
    meet the target at, and the offsets reached increase."""
    base = SyntheticSettings(function="sphere", dim=2, lower=-3, upper=3)
    state = run_continuation(tmp_path, base, _schedule([0.0, 2.0]), np.zeros(2),
                             SerialExecutor(), evals=1, population=6, sigma=0.02,
                             max_iterations=5, target=-0.05, max_splits=3, progress=False,
                             log=lambda m: None)
    names = [d["name"] for d in state["done"]]
    assert names[0] == "o0" and len(names) >= 3
    assert all(n.startswith("o2_h") for n in names[1:-1])
    assert len(set(names)) == len(names)
    offsets = [d["settings"]["offset"] for d in state["done"]]
    assert offsets == sorted(offsets) and offsets[1] < 2.0
    for d in state["done"]:
        assert -np.sum((np.array(d["x"]) - d["settings"]["offset"]) ** 2) >= -0.05


def test_a_retry_draws_other_samples_than_the_failed_attempt(tmp_path, monkeypatch):
    """After a halving, the correctors of the half step and of the retried stage run
    with seed + splits, not the first attempt's seed (which, from the same start, would
    repeat its failed search)."""
    import coman_model.optimize.continuation as cont
    used = []
    make = cont.make_optimizer

    def spy(method, dim, population, seed, *a, **k):
        used.append(seed)
        return make(method, dim, population, seed, *a, **k)
    monkeypatch.setattr(cont, "make_optimizer", spy)
    base = SyntheticSettings(function="sphere", dim=2, lower=-3, upper=3)
    state = run_continuation(tmp_path, base, _schedule([0.0, 2.0]), np.zeros(2),
                             SerialExecutor(), evals=1, population=6, sigma=0.02,
                             max_iterations=5, target=-0.05, max_splits=3, seed=5,
                             progress=False, log=lambda m: None)
    assert state["halvings"] >= 1
    assert used[0] == 5 and set(used[1:]) <= {6, 7, 8} and len(used) > 1
    first = (tmp_path / "o2" / "evaluations.csv").read_text().splitlines()[1:3]
    retry = sorted(tmp_path.glob("*retry1"))[0]
    assert (retry / "evaluations.csv").read_text().splitlines()[1:3] != first


def test_every_validation_draws_its_own_seeds(tmp_path, monkeypatch):
    """A candidate that fails its validation sends the corrector on; the next candidate
    validated is scored on other seeds than the first (one fixed validation set lets
    repeated validations take a candidate that passes those seeds by chance)."""
    import coman_model.optimize.continuation as cont
    calls = []
    real = cont.score

    def spy(x, settings, seeds, executor):
        worst, results = real(x, settings, seeds, executor)
        if len(seeds) == 2:                # validate=2; the predictor scores 1 + 2 seeds
            calls.append(list(seeds))
            if len(calls) == 1:
                worst = -np.inf            # the first validated candidate fails
        return worst, results
    monkeypatch.setattr(cont, "score", spy)
    base = SyntheticSettings(function="sphere", dim=2, lower=-3, upper=3)
    state = run_continuation(tmp_path, base, _schedule([0.0, 0.3]), np.zeros(2),
                             SerialExecutor(), evals=1, validate=2, population=6,
                             sigma=0.1, max_iterations=20, target=-0.05, max_splits=0,
                             progress=False, log=lambda m: None)
    assert [d["name"] for d in state["done"]] == ["o0", "o0.3"]
    assert len(calls) >= 2 and calls[0] != calls[1]


def test_continuation_resumes_to_the_same_result(tmp_path):
    """Stopped after its first stages and run again on the same folder, the
    continuation ends where an uninterrupted one ends (noise seeds are fixed by the
    stage names, the corrector resumes from its checkpoint)."""
    base = SyntheticSettings(function="sphere", dim=2, lower=-2, upper=2, noise_amp=0.01)
    kw = dict(evals=2, population=6, sigma=0.1, max_iterations=40, target=-0.1,
              progress=False, log=lambda m: None)
    full = run_continuation(tmp_path / "a", base, _schedule([0.0, 0.4, 0.8]), np.zeros(2),
                            SerialExecutor(), **kw)
    run_continuation(tmp_path / "b", base, _schedule([0.0, 0.4]), np.zeros(2),
                     SerialExecutor(), **kw)
    st = json.loads((tmp_path / "b" / STATE).read_text())
    st["todo"].append(["o0.8", {"offset": 0.8}, 0])
    (tmp_path / "b" / STATE).write_text(json.dumps(st))
    again = run_continuation(tmp_path / "b", base, [], np.zeros(2), SerialExecutor(), **kw)
    assert again["done"][-1]["x"] == full["done"][-1]["x"]


def test_midpoint_and_paths():
    a = Stage("a", dict(bridge=dict(morph=dict(foot=0.0, trunk=0.2), actuation="ideal")))
    b = Stage("b", dict(bridge=dict(morph=dict(foot=1.0, trunk=0.4), actuation="ideal")))
    m = midpoint(a, b)
    assert m.settings["bridge"]["morph"] == dict(foot=0.5, trunk=pytest.approx(0.3))
    assert m.settings["bridge"]["actuation"] == "ideal"
    d = set_path(dict(bridge=dict(actuation="ideal")), "bridge.tau_max", 50.0)
    assert d == dict(bridge=dict(actuation="ideal", tau_max=50.0))
    base = WalkSettings(walker="coman-morph", fitness="paced", space="gh2010")
    st = ramp_schedule(base, "fitness_settings.v_ref", [0.6, 0.4],
                       {"fitness_settings.v_margin": 0.05})
    assert [s.settings["fitness_settings"] for s in st] == [
        dict(v_ref=0.6, v_margin=0.05), dict(v_ref=0.4, v_margin=0.05)]
    with pytest.raises(ValueError, match="walker"):
        WalkSettings(walker="robot")


def test_a_stage_of_the_reflex_and_servo_space_is_stored_as_a_gait(tmp_path):
    """A continuation from the shipped gait with space gh2010+start_servo: a stage's x
    goes back into a gait file as the 27 reflex parameters and the settings' start
    servo (gait_inputs), and loads again to the same walk inputs."""
    import dataclasses
    from coman_model.optimize.gaitfile import SHIPPED, gait_inputs, load_gait, save_gait
    from coman_model.optimize.space import get_space, servo_values
    reflex, settings, _ = load_gait(SHIPPED)
    both = dataclasses.replace(settings, space="gh2010+start_servo")
    space = get_space(both.space)
    x = space.vector({**reflex, **servo_values(settings.start_servo)})
    x[space.names.index("t_release")] += 0.01          # a stage moved the servo ...
    x[space.names.index("k_p")] += 0.5                 # ... and a reflex gain
    got, s = gait_inputs(space, x, both)
    assert set(got) == set(reflex) and s.space == "gh2010" and s.fixed_reflex is None
    assert got["k_p"] == reflex["k_p"] + 0.5
    assert s.start_servo["t_release"] == settings.start_servo["t_release"] + 0.01
    assert s.start_servo["pose"] == settings.start_servo["pose"]
    assert s.start_servo["kp"] == settings.start_servo["kp"]
    path = save_gait(tmp_path / "g.json", got, s, {"method": "test"})
    again, s2, _ = load_gait(path)
    assert again == got and s2.start_servo == s.start_servo and s2.space == "gh2010"


def test_a_pinned_reflex_parameter_overrides_the_candidate_and_goes_into_the_gait(tmp_path):
    """WalkSettings.pinned (a continuation in one reflex parameter): the walk of x with
    G_HAM_HFL pinned to b is the walk of x with G_HAM_HFL = b, a stage's gait holds b,
    and a bad name or an out-of-bounds value is refused by name."""
    import dataclasses
    from coman_model.optimize.evaluate import evaluate
    from coman_model.optimize.gaitfile import SHIPPED, gait_inputs, load_gait
    from coman_model.optimize.space import get_space
    reflex, settings, _ = load_gait(SHIPPED)
    short = dataclasses.replace(settings, t_end=0.8)
    space = get_space(settings.space)
    b = reflex["G_HAM_HFL"] + 2.0
    pinned = dataclasses.replace(short, pinned={"G_HAM_HFL": b})
    x = space.vector(reflex)
    xb = space.vector({**reflex, "G_HAM_HFL": b})
    keys = ("fitness", "distance", "duration", "total_activation", "torque_excess")
    got, want, base = (evaluate(x, pinned, 3), evaluate(xb, short, 3), evaluate(x, short, 3))
    assert [got[k] for k in keys] == [want[k] for k in keys]
    assert got["total_activation"] != base["total_activation"]   # the pin does something
    stored, s = gait_inputs(space, x, pinned)
    assert stored["G_HAM_HFL"] == b and s.pinned == {}
    with pytest.raises(ValueError, match="G_HAM_HFX"):
        dataclasses.replace(short, pinned={"G_HAM_HFX": 1.0})
    with pytest.raises(ValueError, match="G_HAM_HFL"):
        dataclasses.replace(short, pinned={"G_HAM_HFL": 50.0})


def test_final_gait_of_a_named_stage():
    """final_gait(folder, stage): a reached stage's gait, not only the last one's (the
    committed chain docs/continuation/L4; its last stage is walk_0p5.json)."""
    from pathlib import Path
    from coman_model.optimize.continuation import final_gait
    from coman_model.optimize.gaitfile import load_gait
    root = Path(__file__).resolve().parents[2] / "docs" / "continuation" / "L4"
    last, s_last, prov = final_gait(root)
    shipped, _, _ = load_gait(root / "walk_0p5.json")
    assert last == shipped and prov["stage"] == "v_ref=0.5"
    mid, s_mid, prov_mid = final_gait(root, "v_ref=0.6")
    assert prov_mid["stage"] == "v_ref=0.6" and mid != last
    assert s_mid.fitness_settings["v_ref"] == 0.6 and s_last.fitness_settings["v_ref"] == 0.5
    assert final_gait(root, "v_ref=0.5")[0] == last
    with pytest.raises(ValueError, match="v_ref=0.65, v_ref=0.6"):
        final_gait(root, "v_ref=0.7")


def test_chain_provenance_puts_the_origin_gaits_chain_in_front():
    """A chain started --from a gait file: with origin=that file's provenance, its legs
    come first, its start search is kept, and the totals count both (the committed
    chain docs/continuation/L4 and a made-up origin)."""
    from pathlib import Path
    from coman_model.optimize.continuation import chain_provenance
    root = Path(__file__).resolve().parents[2] / "docs" / "continuation" / "L4"
    alone = chain_provenance([root])
    origin = dict(legs=[dict(folder="A", command="python tools/continue_gait.py --out A",
                             evaluations=100, wall_time=10.0)],
                  start=dict(command="python tools/optimize_start.py --out S",
                             evaluations=30, wall_time=3.0))
    both = chain_provenance([root], origin=origin)
    assert [leg["folder"] for leg in both["legs"]] == ["A"] + [leg["folder"] for leg in alone["legs"]]
    assert both["start"] == origin["start"] and "start" not in alone
    assert both["evaluations"] == alone["evaluations"] + 100 + 30
    assert both["wall_time"] == pytest.approx(alone["wall_time"] + 13.0)


@pytest.mark.parametrize("how", ["worst", "mean"])
def test_stage_score_is_the_worst_or_the_mean_over_its_seeds(how):
    from coman_model.optimize.continuation import score
    s = SyntheticSettings(function="sphere", dim=2, noise_amp=0.3, over_seeds=how)
    x, seeds = np.array([0.5, -0.2]), [1, 2, 3, 4]
    value, results = score(x, s, seeds, SerialExecutor())
    f = [s.evaluate(x, k)["fitness"] for k in seeds]
    assert [r["fitness"] for r in results] == f
    assert value == pytest.approx(min(f) if how == "worst" else np.mean(f), abs=1e-12)
