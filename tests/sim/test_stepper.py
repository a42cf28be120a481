"""mbs.dirdyn.Stepper (a run advanced by its caller, the simulated robot's clock) passes
through the states of simulate() bit for bit, hooks included."""
import numpy as np
import pytest

from mbs.data import MbsData
from mbs.dirdyn import Stepper, simulate
from mbs.model import ModelError

import sim_models as sm


@pytest.mark.parametrize("integrator", ["rk4", "euler"])
def test_stepper_equals_simulate(load, integrator):
    eq = load(sm.linked_pendulum())
    runs = []
    for _ in range(2):
        d = MbsData(eq)
        d.q[:] = [0.3, -0.2]
        runs.append((d, sm.user(K=2.0, D=0.1)))
    (d1, u1), (d2, u2) = runs
    ref = simulate(d1, sm.hooks(u1, controller_period=0.01, n_ux=1), t_end=1.0, dt=1e-3,
                   integrator=integrator, save_every=10)
    st = Stepper(d2, sm.hooks(u2, controller_period=0.01, n_ux=1), dt=1e-3, integrator=integrator)
    qs, uxs = [st.q.copy()], [st.ux.copy()]
    for _ in range(100):
        assert st.advance(10) == 0
        qs.append(st.q.copy())
        uxs.append(st.ux.copy())
    assert st.t == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_array_equal(np.array(qs), ref.q)
    np.testing.assert_array_equal(np.array(uxs), ref.ux)
    assert u2[sm.U_COUNT] == u1[sm.U_COUNT] == 101     # controller at t0 and every 10 steps
    assert np.abs(ref.q[-1] - ref.q[0]).max() > 0.1    # it moved


def test_stepper_stops_and_stays_stopped(load):
    eq = load(sm.linked_pendulum())
    d = MbsData(eq)
    d.q[:] = [0.3, 0.0]
    st = Stepper(d, sm.hooks(sm.user(STOP=0.25, STOP_ON=1.0)), dt=1e-3)
    status = 0
    for _ in range(2000):
        status = st.advance(1)
        if status:
            break
    assert status == 1 and st.advance(5) == 1 and st.q[0] < 0.25
    with pytest.raises(ModelError, match="integrator"):
        Stepper(d, sm.hooks(sm.user()), integrator="DOP853")
