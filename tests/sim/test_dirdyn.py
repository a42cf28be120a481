"""Direct dynamics: energy, accuracy, constraints, locked/driven joints, links, hooks,
stop conditions, the NaN guard, records and restarts."""
import numpy as np
import pytest

from mbs.data import MbsData
from mbs.dirdyn import SimulationError, simulate
from mbs.results import load_run, load_state, save_state, state_at

import sim_models as sm

G = 9.81


def energy(eq, q, qd):
    """Kinetic 1/2 qd^T M qd plus potential sum m g z of the bodies' CoM points."""
    s = eq.all_sensors(q, qd)
    pot = 0.0
    for b, name in enumerate(eq.bodies):
        k = eq.point_index(f"{name}_com")
        pot += eq.params[eq.meta["body_mass_params"][b]] * G * s["P"][k, 2]
    return 0.5 * qd @ eq.mass_matrix(q) @ qd + pot


def test_energy_conservation_rk4(load):
    """RK4's local error is O(dt^5): with the tree's fastest motion near 10 rad/s and
    dt = 1 ms, (w dt)^4 ~ 1e-8 per unit time, so 3 s may drift ~1e-7 relative, far above
    round-off; a wrong force term (e.g. a missing Coriolis term) drifts by percent."""
    eq = load(sm.spatial_tree("sim_tree_locked", locked=True))
    data = MbsData(eq)
    data.free("f3")
    rng = np.random.default_rng(0)
    data.q[:] = rng.normal(scale=0.5, size=eq.nq)
    data.qd[:] = rng.normal(scale=1.0, size=eq.nq)
    run = simulate(data, sm.hooks(sm.user()), t_end=3.0, dt=1e-3, save_every=100)
    E = np.array([energy(eq, q, qd) for q, qd in zip(run.q, run.qd)])
    scale = 0.5 * run.qd[0] @ eq.mass_matrix(run.q[0]) @ run.qd[0]
    assert np.abs(E - E[0]).max() < 1e-6 * scale
    # and the run does move: the base falls freely
    assert run.joint("bz")[-1] < run.joint("bz")[0] - 40


def test_double_pendulum_matches_dop853(load):
    eq = load(sm.linked_pendulum())
    d1, d2 = MbsData(eq), MbsData(eq)
    d1.q[:] = d2.q[:] = [1.0, -0.5]
    h = sm.hooks(sm.user())  # link stiffness 0: a plain double pendulum
    r1 = simulate(d1, h, t_end=2.0, dt=5e-4, save_every=20)
    r2 = simulate(d2, h, t_end=2.0, dt=5e-4, save_every=20, integrator="DOP853", rtol=1e-12, atol=1e-12)
    assert r1.t.shape == r2.t.shape and np.allclose(r1.t, r2.t)
    assert np.abs(r1.q - r2.q).max() < 1e-8
    assert np.abs(r1.q[-1] - r1.q[0]).max() > 0.5  # it swung


def test_rod_pendulum_keeps_constraint(load):
    eq = load(sm.rod_pendulum())
    data = MbsData(eq)
    data.set(x=0.45, pitch=0.2)  # off the circle: assembly moves z back onto it
    data.set_dependent("z")
    run = simulate(data, sm.hooks(sm.user()), t_end=10.0, dt=1e-3, save_every=10)
    h = np.array([eq.constraints(q, qd)[0] for q, qd in zip(run.q, run.qd)])
    Jqd = np.array([eq.constraints(q, qd)[1] @ qd for q, qd in zip(run.q, run.qd)])
    assert np.abs(h).max() < 1e-10 and np.abs(Jqd).max() < 1e-9
    assert np.ptp(run.joint("x")) > 0.5  # it swings
    E = np.array([energy(eq, q, qd) for q, qd in zip(run.q, run.qd)])
    assert np.abs(E - E[0]).max() < 1e-6 * np.ptp(run.joint("z")) * G
    assert run.meta["dependent"] == ["z"]


def test_locked_joint_equals_frozen_model(load):
    full = load(sm.spatial_tree("sim_tree_locked", locked=True))
    frozen = load(sm.spatial_tree("sim_tree_frozen", locked=True, freeze=True))
    assert frozen.nq == full.nq - 1
    d_full, d_frozen = MbsData(full), MbsData(frozen)
    assert d_full.nature[full.joint_index("f3")] == "locked"
    rng = np.random.default_rng(1)
    qf = rng.normal(scale=0.3, size=frozen.nq)
    keep = [full.joint_index(j) for j in frozen.joints]
    d_frozen.q[:] = qf
    d_full.q[keep] = qf
    d_full.q[full.joint_index("f3")] = 0.3
    r_full = simulate(d_full, sm.hooks(sm.user()), t_end=1.0, dt=1e-3, save_every=50)
    r_frozen = simulate(d_frozen, sm.hooks(sm.user()), t_end=1.0, dt=1e-3, save_every=50)
    assert np.abs(r_full.q[:, keep] - r_frozen.q).max() < 1e-10
    assert np.all(r_full.joint("f3") == 0.3)


def test_driven_joint_follows_and_reports_force(load):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.drive("j1")
    w = 3.0
    run = simulate(data, sm.hooks(sm.user(DRIVE_W=w)), t_end=2.0, dt=1e-3, save_every=10)
    assert np.abs(run.joint("j1") - 0.4 * np.sin(w * run.t)).max() < 1e-14
    for k in range(0, len(run.t), 17):
        Q = eq.inverse_dynamics(run.q[k], run.qd[k], run.qdd[k])
        assert abs(run.Qc[k, 0] - Q[0]) < 1e-9 * (1 + abs(Q[0]))
        assert abs(Q[1]) < 1e-9  # the free joint needs no force
    assert np.ptp(run.joint("j2")) > 0.05


def test_link_force_equals_jacobian_transpose(load):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q[:] = [0.4, -0.3]
    data.qd[:] = [0.5, 1.0]
    k, z0 = 30.0, 0.5
    run = simulate(data, sm.hooks(sm.user(LINK_K=k, LINK_Z0=z0)), t_end=1e-3, dt=1e-3, integrator="euler")
    q, qd = run.q[0], run.qd[0]
    Z, Zd, JZ = eq.link_kinematics(q, qd)
    Fl = k * (Z - z0)
    # tension Fl resists lengthening: Q = -JZ^T Fl
    qdd = np.linalg.solve(eq.mass_matrix(q), -JZ.T @ Fl - eq.nonlinear_terms(q, qd))
    assert np.abs(run.qdd[0] - qdd).max() < 1e-10 * (1 + np.abs(qdd).max())
    free = np.linalg.solve(eq.mass_matrix(q), -eq.nonlinear_terms(q, qd))
    assert np.abs(free - qdd).max() > 1e-2  # the spring matters


def test_loop_structure_follows_the_partition(load):
    """Each compiled loop is specialised on what its runs can need (mbs.dirdyn.
    loop_structure): a tree without links none of the four parts, a locked or driven joint
    the reduced equations, a closed loop the loop closure, a link hook on a model with
    links the link forces; widened to what the model's own joint natures need, and served
    by a copy built before that has every flag needed. The structure is part of the
    loop's key and is bound in its copy of mbs.loop."""
    import mbs.dirdyn as dirdyn
    from mbs.dirdyn import loop_key, loop_module, loop_structure, make_workspace
    from mbs.hooks import Hooks

    def structure(eq, change=None, hooks=None):
        data = MbsData(eq)
        if change is not None:
            change(data)
        return loop_structure(make_workspace(data, sm.hooks(sm.user()) if hooks is None else hooks))

    off = dict(LOOPS=False, DRIVEN=False, REDUCED=False, LINKS=False)
    tree = load(sm.spatial_tree("sim_tree_locked", locked=True))
    assert structure(tree, lambda d: d.free("f3")) == off
    assert structure(tree) == dict(off, REDUCED=True)
    # independent coordinates out of order (iu not 0 ... n-1) go through the reduced
    # path too: without it, the loop copies y to q and qd as they stand (_load_state)
    freed = MbsData(tree)
    freed.free("f3")
    w = make_workspace(freed, sm.hooks(sm.user()))
    assert not loop_structure(w)["REDUCED"]
    assert loop_structure(w._replace(iu=w.iu[::-1].copy()))["REDUCED"]
    link = load(sm.linked_pendulum())
    assert structure(link) == dict(off, LINKS=True)
    assert structure(link, hooks=Hooks()) == off
    assert structure(link, lambda d: d.drive("j1")) == dict(off, LINKS=True, DRIVEN=True,
                                                            REDUCED=True)
    assert structure(load(sm.rod_pendulum())) == dict(off, LOOPS=True, REDUCED=True)
    hooks = sm.hooks(sm.user())
    assert len({loop_key(tree, hooks, s) for s in (None, off, dict(off, REDUCED=True))}) == 3
    # the model locks f3: its runs with f3 freed share the loop of the runs that lock it
    copy = loop_module(tree, hooks, off)
    assert (copy.LOOPS, copy.DRIVEN, copy.REDUCED, copy.LINKS) == (False, False, True, False)
    assert loop_module(tree, hooks, dict(off, REDUCED=True)) is copy
    # a copy built in this process serves every run that needs no flag it lacks
    wide = loop_module(link, hooks, dict(off, LINKS=True, DRIVEN=True, REDUCED=True))
    assert wide.LINKS and wide.DRIVEN and wide.REDUCED and not wide.LOOPS
    built = len(dirdyn._BUILT[loop_key(link, hooks)])
    assert loop_module(link, hooks, dict(off, LINKS=True)).LINKS
    assert loop_module(link, hooks, off) is not None
    assert len(dirdyn._BUILT[loop_key(link, hooks)]) == built
    with pytest.raises(ValueError, match="LOOPS, DRIVEN, REDUCED, LINKS"):
        loop_key(tree, hooks, dict(LOOPS=True))


def test_numba_and_python_hooks_identical(load):
    eq = load(sm.linked_pendulum())
    out = []
    for python in (False, True):
        data = MbsData(eq)
        data.q[:] = [0.4, -0.3]
        u = sm.user(K=5.0, D=0.2, LINK_K=20.0, LINK_Z0=0.3)
        out.append(simulate(data, sm.hooks(u, python=python), t_end=0.5, dt=1e-3))
    assert out[0].meta["compiled_hooks"] and not out[1].meta["compiled_hooks"]
    assert np.array_equal(out[0].q, out[1].q) and np.array_equal(out[0].qdd, out[1].qdd)


def test_stop_condition_keeps_steps(load, tmp_path):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q[:] = [1.0, 0.0]
    run = simulate(data, sm.hooks(sm.user(STOP_ON=1.0, STOP=0.0)), t_end=5.0, dt=1e-3, out=tmp_path / "run")
    assert run.stop_reason == "stop condition"
    assert run.q[-1, 0] < 0.0 <= run.q[-2, 0]  # stopped at the first step below
    assert np.all(np.diff(run.t) > 0) and np.allclose(np.diff(run.t), 1e-3)
    assert np.array_equal(run["time_copy"], run.t)
    back = load_run(tmp_path / "run")
    assert np.array_equal(back.q, run.q) and back.meta["stop_reason"] == "stop condition"
    assert np.allclose(back["sum"], run.q.sum(axis=1))


def test_nan_guard_names_time_and_keeps_record(load, tmp_path):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q[:] = [0.5, 0.0]
    with pytest.raises(SimulationError) as err:
        simulate(data, sm.hooks(sm.user(EXPLODE=0.25)), t_end=1.0, dt=1e-3, out=tmp_path / "bad")
    msg = str(err.value)
    # the NaN force enters in the last RK4 stage of step 249 (at t = 0.25 s): the guard
    # blames the hook output as it is written, not the state it spoils a step later
    assert "step 249" in msg and "joint_forces wrote Qq[j1] = nan at t=0.25 s" in msg
    run = err.value.result
    assert len(run.t) == 250 and np.isclose(run.t[-1], 0.249)
    assert np.all(np.isfinite(run.q)) and load_run(tmp_path / "bad").q.shape == run.q.shape


def test_save_load_state_continues_bit_identically(load, tmp_path):
    eq = load(sm.linked_pendulum())
    hooks = sm.hooks(sm.user(K=2.0, D=0.1))
    d = MbsData(eq)
    d.q[:] = [1.0, -0.5]
    whole = simulate(d, hooks, t_end=1.0, dt=1e-3)
    d = MbsData(eq)
    d.q[:] = [1.0, -0.5]
    simulate(d, hooks, t_end=0.4, dt=1e-3)
    save_state(tmp_path / "s.npz", d)
    d2 = load_state(tmp_path / "s.npz", MbsData(eq))
    rest = simulate(d2, hooks, t_end=1.0, dt=1e-3)
    assert np.array_equal(rest.q, whole.q[400:]) and np.array_equal(rest.t, whole.t[400:])
    d3 = state_at(whole, MbsData(eq), 700)
    tail = simulate(d3, hooks, t_end=1.0, dt=1e-3)
    assert np.array_equal(tail.q, whole.q[700:])


def test_user_states_controller_and_euler(load):
    eq = load(sm.linked_pendulum())
    user = sm.user()
    d = MbsData(eq)
    d.q[:] = [0.3, 0.0]
    hooks = sm.hooks(user, controller_period=0.01, n_ux=1)
    run = simulate(d, hooks, t_end=1.0, dt=1e-3, integrator="euler")
    assert user[sm.U_COUNT] == 101  # at t = 0 and after every 10 steps
    lag = run.ux[:, 0]
    assert abs(lag[-1] - run.q[-50:, 0].mean()) < 0.1 and lag[0] == 0.0
    assert np.isclose(user[sm.U_HOLD], run.q[-1, 0])


def test_bad_inputs_are_named(load):
    eq = load(sm.linked_pendulum())
    with pytest.raises(Exception, match="nope"):
        MbsData(eq).set(nope=1.0)
    with pytest.raises(Exception, match="controller_period"):
        simulate(MbsData(eq), sm.hooks(sm.user(), controller_period=0.0015), t_end=0.01, dt=1e-3)


def test_split_channels_copies_each_column_group():
    """mbs.results.split_channels against numpy's slices of the record block: the same
    bits, (n, width) C-contiguous arrays ((n,) for width 1), for every row count
    including none, and arrays that no longer share memory with the block."""
    from mbs.results import split_channels
    widths = {"a": 3, "b": 1, "c": 6, "d": 2}
    rng = np.random.default_rng(1)
    block = rng.standard_normal((40, 12))
    block[3, 4] = np.nan
    block[5, 0] = -0.0
    for n in (40, 7, 1, 0):
        out = split_channels(block[:n], widths)
        assert list(out) == list(widths)
        col = 0
        for name, w in widths.items():
            want = block[:n, col] if w == 1 else block[:n, col:col + w]
            got = out[name]
            assert got.shape == want.shape and got.flags.c_contiguous
            assert got.tobytes() == np.ascontiguousarray(want).tobytes()
            assert not np.shares_memory(got, block)
            col += w
    assert split_channels(block[:5, :0], {}) == {}
