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
# One hook set for every test: the behaviour is chosen by entries of `user`, so that all
# tests on a model share one compiled loop (numba compiles one loop per model and hooks).
U_K, U_D, U_EXPLODE, U_LINK_K, U_LINK_Z0, U_DRIVE_W, U_STOP, U_STOP_ON, U_HOLD, U_COUNT = range(10)
N_USER = 10


def user(**values):
    """The user array with named entries set: user(K=2.0, STOP_ON=1, STOP=0.0)."""
    u = np.zeros(N_USER)
    u[U_EXPLODE] = np.inf
    for k, v in values.items():
        u[globals()[f"U_{k}"]] = v
    return u


@njit(cache=True)
def joint_forces(t, q, qd, ux, user, Qq):
    for i in range(q.shape[0]):
        Qq[i] = -user[U_K] * q[i] - user[U_D] * qd[i]
    if t >= user[U_EXPLODE]:
        Qq[0] = np.nan


@njit(cache=True)
def link_forces(t, Z, Zd, ux, user, Fl):
    for k in range(Z.shape[0]):
        Fl[k] = user[U_LINK_K] * (Z[k] - user[U_LINK_Z0])


@njit(cache=True)
def driven_joints(t, user, qc, qdc, qddc):
    w = user[U_DRIVE_W]
    for k in range(qc.shape[0]):
        qc[k] = 0.4 * np.sin(w * t)
        qdc[k] = 0.4 * w * np.cos(w * t)
        qddc[k] = -0.4 * w * w * np.sin(w * t)


@njit(cache=True)
def stop(t, q, qd, ux, user):
    return user[U_STOP_ON] > 0.0 and q[0] < user[U_STOP]


@njit(cache=True)
def record(t, q, qd, ux, user, row):
    row[0] = t
    row[1] = q[0] + q[1]


@njit(cache=True)
def derivatives(t, q, qd, ux, user, uxd):
    for k in range(ux.shape[0]):
        uxd[k] = (q[0] - ux[k]) / 0.05


@njit(cache=True)
def controller(t, q, qd, ux, user):
    user[U_HOLD] = q[0]
    user[U_COUNT] += 1.0


HOOKS = dict(joint_forces=joint_forces, link_forces=link_forces, driven_joints=driven_joints,
             stop=stop, record=record, derivatives=derivatives, controller=controller)
CHANNELS = {"time_copy": 1, "sum": 1}


def hooks(u, python=False, **options):
    """The test hook set (numba functions, or the same code as plain Python)."""
    from mbs.hooks import Hooks
    fns = {k: (f.py_func if python else f) for k, f in HOOKS.items()}
    return Hooks(**fns, user=u, channels=CHANNELS, **options)
