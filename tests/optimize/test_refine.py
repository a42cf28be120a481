"""WalkSettings.refined: the same model integrated with a smaller RK4 step (the
convergence check of tools/validate_gait.py --refine)."""
import pytest

from coman_model.optimize.evaluate import WalkSettings, build_walk
from coman_model.optimize.gaitfile import load_gait

# a gait file whose walk has no cap_dt of its own (its RK4 step sets its ground cap): the
# gait shipped until 2026-12-21 (the shipped one now runs refined, with cap_dt set)
GAIT = "docs/continuation/walk_0p7.json"


def test_refined_coman_morph_walk_halves_the_step_and_keeps_the_ground_law():
    reflex, settings, _ = load_gait(GAIT)
    assert settings.walker == "coman-morph"
    data0, _, meta0, dt0 = build_walk(reflex, settings, 0)
    fine = settings.refined(2)
    data1, _, meta1, dt1 = build_walk(reflex, fine, 0)
    assert dt1 == dt0 / 2
    # the damping cap depends on the step it is computed for: refined keeps the coarse one
    assert meta1["ground_params"]["c_gz_max"] == meta0["ground_params"]["c_gz_max"]
    assert meta1["ground_params"] == meta0["ground_params"]
    # ... where changing the step alone would change the model
    _, _, meta2, _ = build_walk(reflex, WalkSettings(**{**settings.to_dict(), "bridge": {
        **settings.bridge, "dt": dt0 / 2}}), 0)
    assert meta2["ground_params"]["c_gz_max"] > 1.5 * meta0["ground_params"]["c_gz_max"]
    # refining a refined walk keeps the original step's ground law
    _, _, meta4, dt4 = build_walk(reflex, fine.refined(2), 0)
    assert dt4 == dt0 / 4 and meta4["ground_params"] == meta0["ground_params"]
    assert settings.refined(1).bridge["dt"] == dt0


def test_refined_plain_walker_divides_dt():
    s = WalkSettings(walker="coman", dt=5e-4)
    assert s.refined(2).dt == 2.5e-4 and s.refined(1).dt == 5e-4


@pytest.mark.parametrize("k", [0, -1, 1.5])
def test_refined_bad_factor(k):
    with pytest.raises(ValueError, match="refine"):
        WalkSettings(walker="coman").refined(k)


def test_refined_names_unsupported_walker():
    with pytest.raises(ValueError, match="scaled-human"):
        WalkSettings(walker="scaled-human").refined(2)
