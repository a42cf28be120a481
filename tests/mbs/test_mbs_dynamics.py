"""Generated M, c and inverse dynamics vs the independent reference, on random trees."""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from helpers import assert_close, load_interpreted, reference_for
from reference import Reference
from strategies import random_state, random_trees

SETTINGS = settings(max_examples=30, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@SETTINGS
@given(random_trees())
def test_dynamics_match_reference(case):
    model, info = case
    eq = load_interpreted(model)
    assert eq.joints == [j.name for j in model.coordinates()]
    assert sorted(eq.bodies) == sorted(b.name for b in model.bodies)
    ref = reference_for(model, eq)
    q, qd, qdd, frc, trq = random_state(eq.nq, eq.nbody, info["seed"])
    # structural zeros: exactly the zero-valued parameters, never read by the generated code
    zeros = [k for k, v in enumerate(eq.params) if v == 0.0]
    assert sorted(eq.param_index(n) for n in eq.meta["structural_zeros"]) == zeros
    code = "".join(p.read_text() for p in eq.folder.glob("*.py"))
    assert not [k for k in zeros if f"params[{k}]" in code]

    M = eq.mass_matrix(q)
    M_ref = ref.mass_matrix(q)
    assert_close(M, M_ref, what="M")
    assert np.array_equal(M, M.T), "M not exactly symmetric"
    if info["spd"] and eq.nq:
        # positive definite: Cholesky succeeds and the smallest eigenvalue is positive
        np.linalg.cholesky(M)
        assert np.linalg.eigvalsh(M).min() > 0

    c = eq.nonlinear_terms(q, qd, frc, trq)
    assert_close(c, ref.nonlinear_terms(q, qd, frc, trq), what="c")
    c0 = eq.nonlinear_terms(q, np.zeros(eq.nq))
    assert_close(c0, ref.nonlinear_terms(q, np.zeros(eq.nq)), what="c (gravity only)")

    Q = eq.inverse_dynamics(q, qd, qdd, frc, trq)
    Q_ref = ref.inverse_dynamics(q, qd, qdd, frc, trq)
    assert_close(Q, Q_ref, what="inverse dynamics")
    # and the generated pieces are consistent with each other: Q = M qdd + c
    assert_close(Q, M @ qdd + c, rtol=1e-9, what="Q vs M qdd + c")


@settings(max_examples=15, deadline=None)
@given(random_trees(max_bodies=8, extras=False))
def test_reference_is_self_consistent(case):
    """The reference's RNEA and CRBA agree (Q(qdd) - Q(0) = M qdd), and its M matches
    the kinetic energy 1/2 qd^T M qd computed from body velocities directly."""
    model, info = case
    ref = Reference(model)
    nb = len(model.bodies)
    q, qd, qdd, frc, trq = random_state(ref.nq, nb, info["seed"])
    M = ref.mass_matrix(q)
    diff = ref.inverse_dynamics(q, qd, qdd, frc, trq) - ref.inverse_dynamics(q, qd, 0 * qdd, frc, trq)
    assert_close(diff, M @ qdd, rtol=1e-11, what="reference RNEA vs CRBA")
    kin, _ = ref.kinematics(q, qd)
    T = 0.0
    for name, k in kin.items():
        b = model.body(name)
        om, vO = k["V"][:3], k["V"][3:]
        vc = vO + np.cross(om, k["c"])
        Iw = k["R"] @ b.inertia @ k["R"].T
        T += 0.5 * b.mass * vc @ vc + 0.5 * om @ Iw @ om
    assert T == pytest.approx(0.5 * qd @ M @ qd, rel=1e-11, abs=1e-14)


def test_names_that_sanitize_to_the_same_identifier():
    """'leg-1' and 'leg_1' are distinct bodies; their parameters must stay distinct symbols
    (regression: both masses were read from one params slot, M silently wrong)."""
    from mbs import Model
    m = Model("collide")
    m.add_body("leg-1", joints=[("hip", "R2")], mass=1.0, com=(0, 0, -0.3),
               inertia=np.diag([0.1, 0.1, 0.05]))
    m.add_body("leg_1", parent="leg-1", anchor=(0, 0, -0.5), joints=[("hip-x", "R1"), ("hip_x", "R3")],
               mass=3.0, com=(0.1, 0, -0.2), inertia=np.diag([0.2, 0.2, 0.1]))
    m.add_point("p.1", "leg_1", (0, 0.1, -0.4))
    m.add_point("p_1", "leg-1", (0.2, 0, 0))
    eq = load_interpreted(m)
    ref = reference_for(m, eq)
    q, qd, qdd, frc, trq = random_state(eq.nq, eq.nbody, 5)
    assert_close(eq.mass_matrix(q), ref.mass_matrix(q), what="M")
    assert_close(eq.inverse_dynamics(q, qd, qdd, frc, trq), ref.inverse_dynamics(q, qd, qdd, frc, trq),
                 what="Q")
    for name in ("p.1", "p_1"):
        assert_close(eq.sensor(name, q, qd)["P"], ref.point(name, q, qd)["P"], what=name)
    p = eq.with_params(m_leg_1=5.0)  # changing one mass leaves the other
    m.body("leg_1").mass = 5.0
    assert_close(eq.mass_matrix(q, p), ref.mass_matrix(q), what="M after m_leg_1")
