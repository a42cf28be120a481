"""Direct dynamics of a coupled (URDF mimic) joint: the coupling is a dependent coordinate
of the existing partitioning, and the run follows the reduced one-degree-of-freedom
equation G^T M G thdd = -G^T c (G = [1, ratio]: the coupling is linear, so Gdot = 0),
integrated independently with scipy."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import mbs
from mbs.data import MbsData
from mbs.dirdyn import simulate

import sim_models as sm

RATIO, OFFSET = -0.5, 0.3


def coupled_pendulum(name="sim_coupled"):
    m = sm.double_pendulum(name)
    m.add_coupling("j2__mimic", "j2", "j1", ratio=RATIO, offset=OFFSET)
    return m


@pytest.mark.slow
def test_coupled_pendulum_follows_reduced_equation(load, tmp_path):
    eq = load(coupled_pendulum())
    data = MbsData(eq)
    assert data.dependent == [eq.joint_index("j2")]
    data.q[:] = [0.8, RATIO * 0.8 + OFFSET]
    run = simulate(data, sm.hooks(sm.user()), t_end=2.0, dt=1e-3, save_every=10)
    assert run.meta["dependent"] == ["j2"]
    np.testing.assert_allclose(run.joint("j2"), RATIO * run.joint("j1") + OFFSET, rtol=0, atol=1e-10)
    plain = mbs.load(coupled_pendulum("sim_coupled_plain"), jit=False, folder=tmp_path)
    G = np.array([1.0, RATIO])

    def reduced(t, y):
        q = np.array([y[0], RATIO * y[0] + OFFSET])
        qd = G * y[1]
        return [y[1], -(G @ plain.nonlinear_terms(q, qd)) / (G @ plain.mass_matrix(q) @ G)]

    ref = solve_ivp(reduced, (0.0, 2.0), [0.8, 0.0], method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=run.t)
    assert np.ptp(run.joint("j1")) > 0.5        # it swings
    np.testing.assert_allclose(run.joint("j1"), ref.y[0], rtol=0, atol=1e-8)
