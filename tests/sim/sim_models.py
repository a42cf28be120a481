"""Small models and module-level numba hooks for the simulator tests."""
import numpy as np
from numba import njit

from mbs.model import Model


def double_pendulum(name="sim_pend2"):
    m = Model(name)
    m.add_body("l1", joints=[("j1", "R2")], mass=1.0, com=(0, 0, -0.5),
               inertia=np.diag([0.1, 0.1, 0.01]))
    m.add_body("l2", parent="l1", anchor=(0, 0, -1), joints=[("j2", "R2")], mass=2.0,
               com=(0, 0, -0.4), inertia=np.diag([0.2, 0.2, 0.02]))
    m.add_point("tip", "l2", (0, 0, -1))
    m.add_point("l1_com", "l1", (0, 0, -0.5))
    m.add_point("l2_com", "l2", (0, 0, -0.4))
    return m


def spatial_tree(name="sim_tree", locked=False, freeze=False):
    """A passive 3D tree with all joint types, CoM points for the potential energy."""
    rng = np.random.default_rng(3)

    def inertia():
        a = rng.uniform(0.04, 0.06, 3)
        Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        return Q @ np.diag(a) @ Q.T

    m = Model(name, freeze_locked=freeze)
    m.add_body("base", joints=[("bx", "T1"), ("by", "T2"), ("bz", "T3")], mass=2.0,
               com=(0.01, 0.02, 0.0), inertia=inertia())
    m.add_body("arm", "base", joints=[("a1", "R1"), ("a2", "R2")], anchor=(0.1, 0, 0), mass=1.0,
               com=(0, 0.05, -0.2), inertia=inertia())
    m.add_body("fore", "arm", joints=[("f3", "R3"), ("f1", "R1")], anchor=(0, 0, -0.4), mass=0.7,
               com=(0.05, 0, -0.15), inertia=inertia())
    m.add_body("side", "base", joints=[("s2", "R2")], anchor=(-0.1, 0.1, 0), mass=0.5,
               com=(0, 0, -0.1), inertia=inertia())
    if locked:
        m.joint("f3").nature = "locked"
        m.joint("f3").q0 = 0.3
    for b in m.bodies:
        m.add_point(f"{b.name}_com", b.name, b.com)
    return m


def rod_pendulum(name="sim_rod"):
    """A planar free body (T1 T3 R2) held at a point by a massless rod of length 1 m from a
    ground pivot: a distance constraint closes the loop (two degrees of freedom left)."""
    m = Model(name)
    m.add_body("bob", joints=[("x", "T1", "independent", 0.0), ("z", "T3", "independent", -1.0),
                              ("pitch", "R2")],
               mass=1.0, com=(0.0, 0, -0.1), inertia=np.diag([0.02, 0.02, 0.01]))
    m.add_point("pivot", "ground", (0, 0, 0))
    m.add_point("eye", "bob", (0, 0, 0))
    m.add_point("bob_com", "bob", (0.0, 0, -0.1))
    m.add_constraint("rod", "distance", "pivot", "eye", length=1.0)
    return m


def linked_pendulum(name="sim_link"):
    m = double_pendulum(name)
    m.add_point("anchor", "ground", (0.5, 0, 0.2))
    m.add_link("spring", "anchor", "tip")
    return m


# ---- hooks ---------------------------------------------------------------------------
@njit(cache=True)
def joint_springs(t, q, qd, ux, user, Qq):
    for i in range(q.shape[0]):
        Qq[i] = -user[0] * q[i] - user[1] * qd[i]


@njit(cache=True)
def link_spring(t, Z, Zd, ux, user, Fl):
    for k in range(Z.shape[0]):
        Fl[k] = user[0] * (Z[k] - user[1])


def link_spring_py(t, Z, Zd, ux, user, Fl):
    for k in range(Z.shape[0]):
        Fl[k] = user[0] * (Z[k] - user[1])


def joint_springs_py(t, q, qd, ux, user, Qq):
    for i in range(q.shape[0]):
        Qq[i] = -user[0] * q[i] - user[1] * qd[i]


@njit(cache=True)
def drive_first_joint(t, user, qc, qdc, qddc):
    w = user[0]
    qc[0] = 0.4 * np.sin(w * t)
    qdc[0] = 0.4 * w * np.cos(w * t)
    qddc[0] = -0.4 * w * w * np.sin(w * t)


@njit(cache=True)
def stop_when_first_below(t, q, qd, ux, user):
    return q[0] < user[0]


@njit(cache=True)
def explode_after(t, q, qd, ux, user, Qq):
    if t >= user[0]:
        Qq[0] = np.nan


@njit(cache=True)
def record_tip_height(t, q, qd, ux, user, row):
    row[0] = t
    row[1] = q[0] + q[1]


@njit(cache=True)
def first_order_lag(t, q, qd, ux, user, uxd):
    uxd[0] = (q[0] - ux[0]) / 0.05


@njit(cache=True)
def sample_and_hold(t, q, qd, ux, user):
    user[2] = q[0]
    user[3] += 1.0
