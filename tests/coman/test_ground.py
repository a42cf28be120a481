"""Geyer ground contact: the law at one point (vertical force, stiction, sliding, the
switching) and the GroundWalker standing 5 s and dropped from 5 cm."""
import math

import numpy as np
import pytest
from numba import njit

from coman_model import ground, plant, scenarios
from mbs.dirdyn import simulate

G = 0
C = ground.GROUND_W


def _user(kind="coman", three_d=False, **ov):
    u = np.zeros(ground.GROUND_W + ground.CONTACT_W)
    u[:ground.GROUND_W] = ground.parameter_block(ground.ground_params(kind, **ov), three_d)
    return u


@njit(cache=True)
def _force(u, p, v):
    return ground.point_force(0, u, ground.GROUND_W, p[0], p[1], p[2], v[0], v[1], v[2])


def test_parameter_sets_table_4_1():
    c, g = ground.ground_params("coman"), ground.ground_params("geyer")
    assert (c["k_gz"], c["v_gz_max"], c["k_gx"], c["v_gx_max"]) == (27818.0, 0.1, 5000.0, 0.1)
    assert (g["k_gz"], g["v_gz_max"], g["k_gx"], g["v_gx_max"]) == (27818.0, 0.03, 2782.0, 0.03)
    for p in (c, g):
        assert (p["mu_stick"], p["mu_slide"], p["v_limit"]) == (0.9, 0.8, 0.01)
    assert ground.ground_params("geyer80")["k_gz"] == pytest.approx(80 * 9.81 / 0.01)
    with pytest.raises(ValueError):
        ground.ground_params("mud")
    with pytest.raises(ValueError):
        ground.ground_params("coman", k=1.0)


def test_vertical_law():
    u = _user(c_gz_max=math.inf)
    # static: -k z; compression speed adds force; rising faster than v_max: none
    assert _force(u, np.array([0, 0, -0.002]), np.zeros(3))[2] == pytest.approx(27818 * 0.002)
    fz = _force(u, np.array([0, 0, -0.002]), np.array([0, 0, -0.05]))[2]
    assert fz == pytest.approx(27818 * 0.002 * (1 + 0.05 / 0.1))
    assert _force(u, np.array([0, 0, -0.002]), np.array([0, 0, 0.1]))[2] == 0.0
    assert _force(u, np.array([0, 0, 0.001]), np.zeros(3)) == (0.0, 0.0, 0.0)
    # the damping cap (default 600 N s/m)
    u = _user()
    fz = _force(u, np.array([0, 0, -0.01]), np.array([0, 0, -0.2]))[2]
    assert fz == pytest.approx(27818 * 0.01 + 600 * 0.2)


def test_stiction_and_sliding_law():
    u = _user()
    c = ground.GROUND_W
    u[c + ground.C_AX] = 0.0
    p, v = np.array([0.001, 0, -0.002]), np.array([0.02, 0, 0])
    fx = _force(u, p, v)[0]
    assert fx == pytest.approx(-5000 * 0.001 * (1 + 0.02 / 0.1))
    u[c + ground.C_MODE] = ground.SLIDE
    fx, fy, fz = _force(u, p, v)
    assert fx == pytest.approx(-0.8 * fz)
    assert fy == 0.0  # 2D: no lateral force


@njit(cache=True)
def _update(u, P, V, grf):
    ground.step_update(P, V, u, 0, ground.GROUND_W, 1, grf)


def test_switching_and_anchor():
    u = _user()
    u = np.concatenate([u, np.zeros(2)])
    grf = u.size - 2
    c = ground.GROUND_W
    P, V = np.zeros((1, 3)), np.zeros((1, 3))
    P[0] = (0.3, 0.0, 0.01)
    _update(u, P, V, grf)  # in the air: anchor follows
    assert u[c + ground.C_CONTACT] == 0 and u[c + ground.C_AX] == 0.3
    P[0] = (0.31, 0.0, -0.002)
    _update(u, P, V, grf)  # touch-down: anchored there, stiction
    assert u[c + ground.C_CONTACT] == 1 and u[c + ground.C_AX] == 0.31
    assert u[c + ground.C_MODE] == ground.STICK
    assert u[grf] == pytest.approx(27818 * 0.002)
    P[0, 0] = 0.31 + 0.011  # 5000 * 11 mm = 55 N > 0.9 * 55.6 N: slide
    _update(u, P, V, grf)
    assert u[c + ground.C_MODE] == ground.SLIDE
    V[0, 0] = 0.05
    P[0, 0] += 0.001
    _update(u, P, V, grf)  # sliding fast: stays, anchor follows
    assert u[c + ground.C_MODE] == ground.SLIDE and u[c + ground.C_AX] == P[0, 0]
    V[0, 0] = 0.005
    _update(u, P, V, grf)  # below v_limit: stiction at the current point
    assert u[c + ground.C_MODE] == ground.STICK and u[c + ground.C_AX] == P[0, 0]
    P[0, 2] = 0.001
    _update(u, P, V, grf)
    assert u[c + ground.C_CONTACT] == 0 and u[grf] == 0.0


@pytest.fixture(scope="module")
def stand5():
    data, hooks, meta = scenarios.stand()
    run = simulate(data, hooks, t_end=5.0, save_every=10, meta=meta, progress=False)
    return run, meta, data.eq


def test_stand_force_balance(stand5):
    run, meta, eq = stand5
    assert run.stop_reason == "t_end reached"
    late = run.t > 1.0
    mg = meta["total_mass"] * 9.81
    total = run["grf"][late].sum(axis=1)
    assert np.abs(total - mg).max() < 0.01 * mg
    assert np.abs(total.mean() - mg) < 0.002 * mg
    # symmetric 2D robot: both feet carry half
    assert np.abs(run["grf"][late, 0] - run["grf"][late, 1]).max() < 1e-6 * mg


def test_stand_no_sliding_and_constant_height(stand5):
    run, meta, eq = stand5
    late = np.flatnonzero(run.t > 1.0)
    z = run["waist_pos"][late, 2]
    assert np.ptp(z) < 1e-3
    assert not run["contact_slide"][late].any()
    pts = [eq.point_index(p) for p in meta["contact_points"]]
    P = np.array([eq.all_sensors(run.q[k], run.qd[k])["P"][pts] for k in late[::5]])
    assert (P[:, :, 2] <= 0).all()  # all four points stay on the ground
    assert np.abs(P[:, :, 0] - P[0, :, 0]).max() < 1e-3  # no sliding beyond 1 mm


def test_drop_settles():
    data, hooks, meta = scenarios.drop()
    run = simulate(data, hooks, t_end=2.0, save_every=10, meta=meta, progress=False)
    assert run.stop_reason == "t_end reached"
    assert meta["drop_height"] == 0.05
    g = run["grf"].sum(axis=1)
    first = np.argmax(g > 0)
    assert 0.09 < run.t[first] < 0.11  # free fall of 5 cm: sqrt(2 h / g) = 0.101 s
    assert g.max() > 3 * meta["total_mass"] * 9.81  # impact
    late = run.t > 1.5
    assert np.abs(g[late] - meta["total_mass"] * 9.81).max() < 0.01 * meta["total_mass"] * 9.81
    assert np.ptp(run["waist_pos"][late, 2]) < 1e-3
    # what is left is the slow (1.4 s) rocking of the feet on the ground springs
    assert np.abs(run.qd[late]).max() < 0.2


def test_no_allocation_in_hooks(stand5):
    """numba functions that allocate call NRT_MemInfo_alloc; recompile the hooks fresh
    (inspection of cached code is disabled) and look at their LLVM IR."""
    from numba import njit as _njit
    for f in (plant.plant_ext_forces, plant.plant_step_update, plant.plant_joint_forces,
              plant.plant_derivatives, plant.plant_record, plant.plant_stop):
        for sig in f.signatures:
            fresh = _njit(f.py_func)
            fresh.compile(sig)
            assert "NRT_MemInfo_alloc" not in fresh.inspect_llvm(sig), f.__name__
