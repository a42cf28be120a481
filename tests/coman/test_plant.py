"""plant.make_hooks: one wiring of the plant hooks, with or without the controller."""
import numpy as np
import pytest

import mbs
from controller.params import N_PARAMS
from coman_model import ground, interface, perturb, plant, scenarios


@pytest.fixture(scope="module")
def eq():
    return mbs.load("coman_groundwalker")


def _record_width(hooks, q, qd, ux):
    """Columns the record hook writes: a NaN row longer than the channels, filled."""
    width = sum(hooks.channels.values())
    row = np.full(width + 5, np.nan)
    hooks.record(0.0, q, qd, ux, hooks.user, row)
    return width, row


def test_plant_hooks_without_a_controller(eq):
    acts = scenarios._actuators(eq, "position", "hd")
    contacts = ground.contact_points(eq)
    hooks = plant.make_hooks(eq, acts, contacts, ground.ground_params(), links=True)
    assert hooks.controller is None and hooks.record is plant.plant_record
    assert hooks.stop is plant.plant_stop and hooks.link_forces is plant.plant_link_forces
    assert hooks.channels == plant.channels(len(acts), len(contacts))
    assert hooks.user.size == plant.USER_SIZE and hooks.n_ux == 2 * len(acts)
    ux = plant.initial_motor_states(hooks.user, eq.q0, hooks.n_ux)
    width, row = _record_width(hooks, eq.q0, np.zeros(eq.nq), ux)
    assert np.isfinite(row[:width]).all() and np.isnan(row[width:]).all()


def test_controller_hooks_and_extra_blocks(eq):
    acts = scenarios._actuators(eq, "torque", "hd")
    contacts = ground.contact_points(eq)
    params = np.arange(N_PARAMS, dtype=float)
    ctrl = interface.controller_hooks(eq, params, seed=7, hold_t=0.25, period=2e-3)
    hooks = plant.make_hooks(eq, acts, contacts, ground.ground_params(), controller=ctrl,
                             extra=perturb.PUSH_W, ext_forces=perturb.push_ext_forces)
    assert (hooks.controller, hooks.record, hooks.stop, hooks.ext_forces) == (
        interface.walk_controller, interface.record_walk, interface.walk_stop,
        perturb.push_ext_forces)
    assert hooks.controller_period == 2e-3 and hooks.link_forces is None
    assert hooks.user.size == perturb.LAYOUT.size == interface.WALK.size + perturb.PUSH_W
    u = hooks.user
    np.testing.assert_array_equal(u[interface.P0:interface.P0 + N_PARAMS], params)
    assert (u[interface.C_SEED], u[interface.C_HOLD_T], u[interface.C_ON]) == (7.0, 0.25, 1.0)
    assert hooks.channels == interface.channels(len(acts), len(contacts))
    ux = plant.initial_motor_states(u, eq.q0, hooks.n_ux, qd=np.full(eq.nq, 0.5))
    assert np.all(ux[1::2] == 0.5)   # motor rates follow the joints'
    width, row = _record_width(hooks, eq.q0, np.zeros(eq.nq), ux)
    assert np.isfinite(row[:width]).all() and np.isnan(row[width:]).all()


def test_ground_sink_carries_the_weight(eq):
    """n points pressed in by the sink carry m g: the mass from the mass matrix (the
    floating base's vertical translation), g from the model."""
    M = eq.mass_matrix(eq.q0)
    iz = eq.joint_index("FB_T3")
    gp = ground.ground_params()
    sink = plant.ground_sink(eq, 4, gp)
    assert 4 * gp["k_gz"] * sink == pytest.approx(M[iz, iz] * 9.81, rel=1e-12)
    assert plant.gravity(eq) == 9.81
