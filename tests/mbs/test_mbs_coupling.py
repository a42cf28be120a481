"""Coupling constraints (q_joint = ratio q_master + offset, URDF mimic joints) on random
trees: h, Jh, Jdot*qd against the direct formula, the numpy reference and finite
differences; mixed with the trees' own loop constraints; validation errors; the
preferred dependent coordinates of MbsData."""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from helpers import assert_close, load_interpreted, reference_for
from mbs import Model, ModelError
from mbs.data import MbsData
from strategies import random_state, random_trees
from test_mbs_kinematics import FD_TOL, fd_along, fd_atol, fd_columns

SETTINGS = settings(max_examples=15, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@st.composite
def coupled_trees(draw):
    model, info = draw(random_trees(max_bodies=10))
    coords = [j.name for j in model.coordinates()]
    if len(coords) < 2:
        return model, info, []
    couplings = []
    for k in range(draw(st.integers(1, min(3, len(coords) - 1)))):
        joint, master = draw(st.lists(st.sampled_from(coords), min_size=2, max_size=2, unique=True))
        ratio = draw(st.sampled_from([1.0, -1.0, 0.0, draw(st.floats(-3, 3))]))
        offset = draw(st.sampled_from([0.0, draw(st.floats(-1, 1))]))
        couplings.append(model.add_coupling(f"mimic{k}", joint, master, ratio, offset))
    return model, info, couplings


@SETTINGS
@given(coupled_trees())
def test_coupling_rows(case):
    model, info, couplings = case
    eq = load_interpreted(model)
    ref = reference_for(model, eq)
    q, qd, *_ = random_state(eq.nq, len(model.bodies), info["seed"])
    h, Jh, jd = eq.constraints(q, qd) if eq.nh else (np.zeros(0), np.zeros((0, eq.nq)), np.zeros(0))
    assert eq.nh == sum(c.n_equations for c in model.constraints)
    row = 0
    for con in model.constraints:
        if con.kind == "coupling":
            i, m = eq.joint_index(con.joint), eq.joint_index(con.master)
            assert_close(h[row], q[i] - con.ratio * q[m] - con.offset, rtol=1e-14, what="h coupling")
            expected = np.zeros(eq.nq)
            expected[i] += 1.0
            expected[m] -= con.ratio
            assert_close(Jh[row], expected, rtol=0, atol=0, what="Jh coupling")
            assert jd[row] == 0.0
        row += con.n_equations
    if eq.nh:
        hr, Jr, jdr = ref.constraints(q, qd)
        assert_close(h, hr, what="h vs reference")
        assert_close(Jh, Jr, what="Jh vs reference")
        assert_close(jd, jdr, what="jdqd vs reference")
        # nq columns of length nh; reshape keeps (nh, 0) for a tree without coordinates
        J_fd = np.array(fd_columns(lambda x: eq.constraints(x, qd)[0], q, eq.nq)).reshape(
            eq.nq, eq.nh).T
        assert_close(Jh, J_fd, rtol=FD_TOL, atol=fd_atol(h), what="Jh vs FD of h")
        jd_fd = fd_along(lambda x: eq.constraints(x, qd)[1], q, qd) @ qd
        assert_close(jd, jd_fd, rtol=FD_TOL, atol=fd_atol(Jh * np.abs(qd).sum()),
                     what="jdqd vs FD of Jh along qd")
    only_couplings = couplings and all(c.kind == "coupling" for c in model.constraints)
    expected_dep = [eq.joint_index(c.joint) for c in couplings] if only_couplings else []
    assert MbsData(eq).dependent == expected_dep


def _pendulum():
    m = Model("coupled")
    m.add_body("a", joints=[("j1", "R2")], mass=1.0, com=(0, 0, -0.3), inertia=np.diag([0.02, 0.02, 0.01]))
    m.add_body("b", "a", joints=[("j2", "R2")], anchor=(0, 0, -0.6), mass=0.5, com=(0, 0, -0.2),
               inertia=np.diag([0.01, 0.01, 0.005]))
    return m


def test_coupling_round_trip_and_hash():
    m = _pendulum()
    h0 = m.description_hash()
    m.add_coupling("mimic", "j2", "j1", ratio=-2.0, offset=0.25)
    back = Model.from_dict(m.to_dict())
    assert back.constraints[0].to_dict() == m.constraints[0].to_dict()
    assert back.description_hash() == m.description_hash() != h0
    assert back.constraints[0].n_equations == 1 and back.constraints[0].points == []


@pytest.mark.parametrize("joint, master, message", [
    ("j2", "nope", "coupling 'c' master 'nope' is not a joint"),
    ("nope", "j1", "coupling 'c' joint 'nope' is not a joint"),
    ("j1", "j1", "couples joint 'j1' to itself"),
])
def test_coupling_errors(joint, master, message):
    m = _pendulum()
    m.add_coupling("c", joint, master)
    with pytest.raises(ModelError, match=message):
        m.validate()


def test_coupling_to_frozen_joint():
    m = _pendulum()
    m.freeze_locked = True
    m.body("b").joints[0].nature = "locked"
    m.add_coupling("c", "j1", "j2")
    with pytest.raises(ModelError, match="master 'j2' is a frozen joint"):
        m.validate()


def test_relative_inertia_tolerance():
    """Rounding-level violations pass, scaled to the body and to the model; real ones fail."""
    m = _pendulum()
    m.body("b").inertia = np.diag([1e-20, -1e-20, 0.0])          # iCub-like near-zero tensor
    m.validate()
    m.body("b").inertia = np.diag([0.01, 0.01, 0.02 * (1 + 1e-8)])  # a + b = c, printed digits
    m.validate()
    m.body("b").inertia = np.diag([0.01, 0.01, 0.0201])             # a real violation
    with pytest.raises(ModelError, match="body 'b' inertia violates the triangle inequality"):
        m.validate()
    m.unphysical_ok = ["b"]
    m.validate()
    assert list(m.physical_problems()) == ["b"]
    assert Model.from_dict(m.to_dict()).unphysical_ok == ["b"]
    m.body("b").inertia = np.diag([0.01, 0.01, -1e-4])
    m.unphysical_ok = []
    with pytest.raises(ModelError, match="body 'b' inertia is not positive semi-definite"):
        m.validate()
