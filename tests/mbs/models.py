"""Hand-built test models (fixed descriptions) shared by several tests."""
import numpy as np

from mbs import Model


def walker(freeze_locked=False, name="walker"):
    """A small floating-base walker: waist on T1 T2 T3 R1 R2 R3, two 3-joint legs with a
    locked ankle roll, an arm with an anchor, points, a link and two constraints."""
    m = Model(name, freeze_locked=freeze_locked)
    base = [(f"base_{t}", t) for t in ("T1", "T2", "T3", "R1", "R2", "R3")]
    m.add_body("waist", joints=base, mass=6.0, com=(0.01, 0.0, 0.05),
               inertia=[[0.05, 0.001, -0.002], [0.001, 0.04, 0.0], [-0.002, 0.0, 0.03]])
    for side, y in (("l", 0.08), ("r", -0.08)):
        m.add_body(f"thigh_{side}", parent="waist", anchor=(0.0, y, -0.1),
                   joints=[(f"hip_{side}_pitch", "R2"), (f"hip_{side}_roll", "R1")],
                   mass=2.0, com=(0.0, 0.0, -0.15),
                   inertia=[[0.02, 0.0, 0.001], [0.0, 0.021, 0.0], [0.001, 0.0, 0.004]])
        m.add_body(f"shank_{side}", parent=f"thigh_{side}", anchor=(0.0, 0.0, -0.3),
                   joints=[(f"knee_{side}", "R2")], mass=1.5, com=(0.0, 0.01, -0.14),
                   inertia=np.diag([0.015, 0.016, 0.002]))
        m.add_body(f"foot_{side}", parent=f"shank_{side}", anchor=(0.0, 0.0, -0.28),
                   joints=[{"name": f"ankle_{side}_pitch", "type": "R2"},
                           {"name": f"ankle_{side}_roll", "type": "R1", "nature": "locked",
                            "q0": 0.1 if side == "l" else -0.05}],
                   mass=0.6, com=(0.04, 0.0, -0.03), inertia=np.diag([0.001, 0.003, 0.003]))
        m.add_point(f"heel_{side}", f"foot_{side}", (-0.05, 0.0, -0.05))
        m.add_point(f"toe_{side}", f"foot_{side}", (0.12, 0.0, -0.05))
    m.add_body("arm", parent="waist", anchor=(0.0, 0.15, 0.25),
               joints=[("shoulder", "R2"), {"name": "slide", "type": "T3", "nature": "locked",
                                             "q0": 0.02}, ("elbow", "R3")],
               mass=1.1, com=(0.0, 0.02, -0.12), inertia=np.diag([0.01, 0.01, 0.001]))
    m.add_point("hand", "arm", (0.0, 0.0, -0.25))
    m.add_point("wall", "ground", (0.5, 0.2, 0.9))
    m.add_link("hand_wall", "hand", "wall")
    m.add_constraint("heel_l_fixed", "fixed", "heel_l", position=(0.0, 0.08, 0.0))
    m.add_constraint("feet", "distance", "toe_l", "toe_r", length=0.16)
    return m


def double_pendulum(m1=1.2, m2=0.8, L1=0.9, lc1=0.4, lc2=0.35, I1=0.07, I2=0.03):
    model = Model("double_pendulum")
    # products of inertia do not enter a planar motion about y: give some anyway
    model.add_body("upper", joints=[("th1", "R2")], mass=m1, com=(0.0, 0.0, -lc1),
                   inertia=[[0.1, 0.01, 0.0], [0.01, I1, 0.0], [0.0, 0.0, 0.09]])
    model.add_body("lower", parent="upper", anchor=(0.0, 0.0, -L1), joints=[("th2", "R2")],
                   mass=m2, com=(0.0, 0.0, -lc2),
                   inertia=[[0.05, 0.0, 0.0], [0.0, I2, 0.0], [0.0, 0.0, 0.04]])
    model.add_point("tip", "lower", (0.0, 0.0, -0.7))
    return model
