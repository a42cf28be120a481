"""Freezing locked joints gives the same dynamics and kinematics as the full model
restricted to the remaining coordinates, with locked q = q0 and qd = qdd = 0."""
import numpy as np
from hypothesis import HealthCheck, given, settings

from helpers import assert_close, load_interpreted
from mbs import Model
from models import walker
from strategies import random_state, random_trees


def compare_frozen(full_model, seed):
    d = full_model.to_dict()
    d["freeze_locked"] = False
    full = load_interpreted(Model.from_dict(d))
    d["freeze_locked"] = True
    frozen = load_interpreted(Model.from_dict(d))
    assert frozen.bodies == full.bodies
    keep = [full.joint_index(n) for n in frozen.joints]
    locked = [i for i, n in enumerate(full.meta["joint_natures"]) if n == "locked"]
    assert sorted(keep + locked) == list(range(full.nq))
    assert set(frozen.meta["frozen_joints"]) == {full.joints[i] for i in locked}
    q, qd, qdd, frc, trq = random_state(frozen.nq, frozen.nbody, seed)
    Q, QD, QDD = full.q0.copy(), np.zeros(full.nq), np.zeros(full.nq)
    Q[keep], QD[keep], QDD[keep] = q, qd, qdd
    assert_close(frozen.mass_matrix(q), full.mass_matrix(Q)[np.ix_(keep, keep)], what="M frozen")
    assert_close(frozen.nonlinear_terms(q, qd, frc, trq),
                 full.nonlinear_terms(Q, QD, frc, trq)[keep], what="c frozen")
    assert_close(frozen.inverse_dynamics(q, qd, qdd, frc, trq),
                 full.inverse_dynamics(Q, QD, QDD, frc, trq)[keep], what="ID frozen")
    if frozen.npt:
        a, b = frozen.all_sensors(q, qd), full.all_sensors(Q, QD)
        for key in ("P", "R", "V", "OM", "JdQd"):
            assert_close(a[key], b[key], what=f"sensor {key} frozen")
        assert_close(a["J"], b["J"][:, :, keep], what="sensor J frozen")
    return full, frozen


def test_walker_frozen():
    full, frozen = compare_frozen(walker(), 7)
    assert full.nq == 6 + 2 * 5 + 3 and frozen.nq == full.nq - 3
    # the frozen model is smaller
    ops = lambda eq: sum(eq.meta["operations"]["mass_matrix"].values())
    assert ops(frozen) < ops(full)


@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(random_trees(max_bodies=10))
def test_random_frozen(case):
    model, info = case
    if not any(j.nature == "locked" for b in model.bodies for j in b.joints):
        b = model.bodies[-1]
        if b.joints:
            b.joints[0].nature = "locked"
            b.joints[0].q0 = 0.7
    compare_frozen(model, info["seed"])
