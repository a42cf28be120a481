"""The loop's point kinematics of the declared points only (mbs.hooks.Hooks.points).

References: the model's full generated point_kinematics kernel (every point), and runs
of the same hooks without a declaration (every point computed, as before)."""
from dataclasses import replace

import numpy as np
import pytest
from numba import njit

import mbs
from mbs.data import MbsData
from mbs.dirdyn import SimulationError, Stepper, simulate
from mbs.hooks import Hooks
from mbs.model import ModelError
from mbs.results import load_run

import sim_models as sm

K_GROUND = 2000.0  # [N/m] the test's one-sided ground spring


@njit(cache=True)
def spring_at_point(t, P, R, V, OM, ux, user, F):
    """A vertical spring at point user[1] (its P and V read) pulling towards z = 0, its
    force written at point user[0] (the same point, or another)."""
    i, at = int(user[0]), int(user[1])
    F[i, 2] -= K_GROUND * P[at, 2] + 5.0 * V[at, 2]


def _kinematics(fn, eq, q, qd, fill):
    trig = np.zeros((2, eq.nq))
    eq.compiled.joint_trig(q, trig)
    out = [np.full(s, fill) for s in ((eq.npt, 3), (eq.npt, 3, 3), (eq.npt, 3), (eq.npt, 3))]
    fn(q, trig, qd, eq.params, *out)
    return out


@pytest.mark.parametrize("which", ["spatial_tree", "coman_groundwalker"])
def test_subset_kernel_equals_full_kernel_on_its_points(load, which):
    eq = load(sm.spatial_tree()) if which == "spatial_tree" else mbs.load(which)
    rng = np.random.default_rng(7)
    full = eq.compiled.point_kinematics_trig
    assert eq.point_kinematics_for(None) is full
    for trial in range(4):
        names = list(rng.choice(eq.points, size=int(rng.integers(1, eq.npt)), replace=False))
        sub = eq.point_kinematics_for(names)
        assert sub is not full
        keep = sorted(eq.point_index(n) for n in names)
        other = [k for k in range(eq.npt) if k not in keep]
        for _ in range(5):
            q, qd = rng.uniform(-2, 2, eq.nq), rng.uniform(-3, 3, eq.nq)
            ref = _kinematics(full, eq, q, qd, 0.0)
            got = _kinematics(sub, eq, q, qd, np.nan)
            for a, b in zip(got, ref):
                assert a[keep].tobytes() == b[keep].tobytes()  # the same bits
                assert np.isnan(a[other]).all()  # not written
                assert np.isfinite(b).all()


def _pendulum_run(eq, write, read, points, out=None):
    """The double pendulum from q = (0.3, -0.2) for 0.05 s with the spring read at point
    `read` and its force written at point `write`, the hooks declaring `points`. The
    tests below run two loops alone (every point; l2_com declared)."""
    data = MbsData(eq)
    data.q[:] = [0.3, -0.2]
    user = np.array([float(eq.point_index(write)), float(eq.point_index(read))])
    hooks = Hooks(ext_forces=spring_at_point, user=user, points=points)
    return simulate(data, hooks, t_end=0.05, dt=1e-3, progress=False, out=out), data


def test_undeclared_point_read_fails_declared_is_bit_identical(load):
    eq = load(sm.double_pendulum())
    every, d_every = _pendulum_run(eq, "l2_com", "l2_com", None)
    declared, d_declared = _pendulum_run(eq, "l2_com", "l2_com", ("l2_com",))
    for k in ("t", "q", "qd", "qdd", "Qq", "Qc"):
        assert getattr(declared, k).tobytes() == getattr(every, k).tobytes(), k
    assert d_declared.q.tobytes() == d_every.q.tobytes()
    with pytest.raises(SimulationError) as err:  # the tip is read, not declared: NaN
        _pendulum_run(eq, "l2_com", "tip", ("l2_com",))
    msg = str(err.value)
    assert "ext_forces wrote F[l2_com, Fz] = nan" in msg, msg
    assert "not computed (NaN): tip, l1_com" in msg, msg  # in the model's order


def test_a_force_at_an_undeclared_point_is_named_and_the_record_kept(load, tmp_path):
    """The loop clears and applies the force rows of the declared points alone
    (mbs.workspace: force_rows): a finite force written at another point on a body (the
    spring read at l2_com, written at the tip) is not applied, and the run ends with a
    SimulationError that names that point (the first entry and every such point), its
    record saved; with every point declared it is applied. A Stepper raises the same
    after the advance."""
    eq = load(sm.double_pendulum())
    applied, _ = _pendulum_run(eq, "tip", "l2_com", None)
    with pytest.raises(SimulationError) as err:
        _pendulum_run(eq, "tip", "l2_com", ("l2_com",), out=tmp_path / "r")
    msg = str(err.value)
    assert "ran to t=0.05 s" in msg and "ext_forces wrote F[tip, Fz] = " in msg, msg
    assert "do not declare (tip)" in msg and str(tmp_path / "r") in msg, msg
    kept = load_run(tmp_path / "r")
    assert kept.t[-1] == pytest.approx(0.05) and "F[tip, Fz]" in kept.stop_reason
    assert not np.array_equal(applied.q, kept.q)  # there the spring acted, here not
    user = np.array([float(eq.point_index("tip")), float(eq.point_index("l2_com"))])
    stepper = Stepper(MbsData(eq), Hooks(ext_forces=spring_at_point, user=user,
                                         points=("l2_com",)), dt=1e-3)
    with pytest.raises(SimulationError, match=r"ext_forces wrote F\[tip, Fz\]"):
        stepper.advance(3)  # the Stepper checks after every advance


def test_no_point_declared_computes_none(load):
    """Hooks that read no point (points=(), e.g. a free fall or joint forces alone): the
    loop's point kinematics write nothing, so P, R, V, OM stay NaN all run, and the
    run is the one of the plain-Python loop, which computes every point."""
    eq = load(sm.double_pendulum())
    rng = np.random.default_rng(5)
    q, qd = rng.uniform(-2, 2, eq.nq), rng.uniform(-3, 3, eq.nq)
    assert all(np.isnan(a).all() for a in _kinematics(eq.point_kinematics_for(()), eq, q, qd, np.nan))
    data = MbsData(eq)
    data.q[:] = [0.3, -0.2]
    stepper = Stepper(data, Hooks(points=()), dt=1e-3)
    assert stepper.advance(50) == 0 and stepper.t == pytest.approx(0.05)  # Status.T_END
    assert all(np.isnan(getattr(stepper.w, a)).all() for a in ("P", "R", "V", "OM"))
    data.q[:], data.qd[:] = [0.3, -0.2], 0.0
    every = simulate(data, Hooks(), t_end=0.05, dt=1e-3, python_hooks=True, progress=False)
    assert every.t[-1] == pytest.approx(0.05) and np.abs(every.q[-1] - [0.3, -0.2]).max() > 1e-3
    assert stepper.q.tobytes() == every.q[-1].tobytes()
    assert stepper.qd.tobytes() == every.qd[-1].tobytes()


def test_unknown_point_is_named(load):
    eq = load(sm.double_pendulum())
    with pytest.raises(ModelError, match="no point 'knee'"):
        simulate(MbsData(eq), Hooks(ext_forces=spring_at_point, user=np.zeros(2),
                                    points=("tip", "knee")), t_end=1e-3, dt=1e-3)


def test_plant_declares_the_points_its_hooks_read():
    from coman_model import ground, perturb, plant, scenarios, walking
    data, hooks, _ = walking.walk(seed=0)
    eq = data.eq
    contacts = ground.contact_points(eq)
    assert hooks.points == tuple(c[0] for c in contacts) + ground.FOOT_REF
    assert set(hooks.points) == {"r_heel", "r_ball", "l_heel", "l_ball", "r_sole", "l_sole"}
    _, pushed, _ = walking.walk(seed=0, push=dict(force=10.0))
    assert pushed.points == hooks.points + ("trunk_com",)
    custom = plant.make_hooks(eq, scenarios._actuators(eq, "position", "hd"), contacts, ground.COMAN,
                              extra=perturb.PUSH_W, ext_forces=perturb.push_ext_forces)
    assert custom.points is None  # a hook of the caller's, its points not given: every point
    assert replace(hooks, points=None).points is None


def test_walk_with_the_plant_points_is_bit_identical_to_every_point():
    """The GroundWalker walk (reflex controller, ground contact) with the plant's
    declaration (6 of 25 points) against the same hooks computing every point."""
    from coman_model import walking
    runs = []
    for every in (False, True):
        data, hooks, _ = walking.walk(seed=0)
        if every:
            hooks = replace(hooks, points=None)
        run = simulate(data, hooks, t_end=0.3, dt=5e-4, progress=False)
        runs.append((run, data, hooks))
    (a, da, ha), (b, db, hb) = runs
    assert ha.points is not None and hb.points is None
    for k in ("t", "q", "qd", "qdd", "Qq", "Qc", "ux"):
        assert getattr(a, k).tobytes() == getattr(b, k).tobytes(), k
    for k in a.channels:
        assert a.channels[k].tobytes() == b.channels[k].tobytes(), k
    assert da.q.tobytes() == db.q.tobytes() and ha.user.tobytes() == hb.user.tobytes()
