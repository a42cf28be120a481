"""Test models for the URDF exchange and the peer cross-checks (Pinocchio, MuJoCo).

`humanoid29()`: a CoMan-like floating-base tree with 29 coordinates (6 elementary
floating-base joints, 3 waist, 2 x 6 leg, 2 x 4 arm), full (rotated) inertia tensors,
offset centres of mass, a massless intermediate body, frozen locked joints (rotated
joint frames) and bodies listed in a non depth-first order (so peers' coordinate
orders differ from ours and the permutation is exercised).

`random_tree(seed)`: random trees of random elementary chains.
"""
from __future__ import annotations

import numpy as np

from mbs.model import Joint, Model


def _rot(axis, a):
    c, s = np.cos(a), np.sin(a)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_inertia(rng, mass, size=0.1):
    """Inertia of a random box of `mass`, rotated randomly: full, valid tensor."""
    a, b, c = rng.uniform(0.3, 1.0, 3) * size
    d = mass / 12.0 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    R = _rot(2, rng.uniform(-3, 3)) @ _rot(1, rng.uniform(-3, 3)) @ _rot(0, rng.uniform(-3, 3))
    inertia = R @ np.diag(d) @ R.T
    return 0.5 * (inertia + inertia.T)


def humanoid29(seed=0) -> Model:
    rng = np.random.default_rng(seed)
    m = Model("humanoid29", freeze_locked=True)

    def body(name, parent, joints, anchor, mass, size=0.1):
        com = rng.uniform(-0.03, 0.03, 3) if mass > 0 else np.zeros(3)
        inertia = random_inertia(rng, mass, size) if mass > 0 else np.zeros((3, 3))
        return m.add_body(name, parent, joints, anchor=anchor, mass=mass, com=com, inertia=inertia)

    J = Joint
    body("pelvis", "ground", [J("base_x", "T1", q0=0.0), J("base_y", "T2"), J("base_z", "T3", q0=0.9),
                              J("base_yaw", "R3"), J("base_pitch", "R2"), J("base_roll", "R1")],
         (0, 0, 0), 6.0, 0.25)
    # waist: a massless intermediate body, then the torso with two joints
    body("waist_link", "pelvis", [J("waist_yaw", "R3")], (0.0, 0.0, 0.12), 0.0)
    body("torso", "waist_link", [J("waist_pitch", "R2"), J("waist_roll", "R1")], (0.0, 0.0, 0.05), 9.0, 0.3)
    for side, sgn in (("l", 1.0), ("r", -1.0)):
        body(f"{side}_hip", "pelvis", [J(f"{side}_hip_pitch", "R2"), J(f"{side}_hip_roll", "R1")],
             (0.0, sgn * 0.07, -0.05), 0.8)
    for side, sgn in (("l", 1.0), ("r", -1.0)):
        body(f"{side}_thigh", f"{side}_hip", [J(f"{side}_hip_yaw", "R3")], (0.0, 0.0, -0.06), 2.5, 0.3)
    for side, sgn in (("l", 1.0), ("r", -1.0)):
        body(f"{side}_shank", f"{side}_thigh", [J(f"{side}_knee", "R2")], (0.01, 0.0, -0.22), 1.8, 0.3)
        body(f"{side}_foot", f"{side}_shank",
             [J(f"{side}_ankle_pitch", "R2"), J(f"{side}_ankle_roll", "R1")], (0.0, 0.0, -0.21), 0.9, 0.15)
    for side, sgn in (("l", 1.0), ("r", -1.0)):
        # shoulder frame rolled by a constant 0.2 rad (a frozen locked joint), then an offset
        body(f"{side}_upper_arm", "torso",
             [J(f"{side}_sh_mount", "R1", nature="locked", q0=sgn * 0.2),
              J(f"{side}_sh_pitch", "R2"), J(f"{side}_sh_roll", "R1"),
              J(f"{side}_sh_drop", "T3", nature="locked", q0=-0.02), J(f"{side}_sh_yaw", "R3")],
             (0.0, sgn * 0.15, 0.25), 1.2, 0.25)
        body(f"{side}_forearm", f"{side}_upper_arm",
             [J(f"{side}_elbow", "R2"), J(f"{side}_wrist_fix", "R3", nature="locked", q0=0.3)],
             (0.0, 0.0, -0.2), 0.7, 0.2)
        body(f"{side}_hand", f"{side}_forearm", [], (0.0, 0.0, -0.18), 0.3)  # rigid
    for side in ("l", "r"):
        m.add_point(f"{side}_heel", f"{side}_foot", (-0.04, 0.0, -0.05))
        m.add_point(f"{side}_toe", f"{side}_foot", (0.12, 0.01, -0.05))
        m.add_point(f"{side}_palm", f"{side}_hand", (0.0, 0.0, -0.05))
    m.add_point("head", "torso", (0.0, 0.0, 0.4))
    m.add_point("imu", "pelvis", (0.02, 0.0, 0.03))
    m.add_point("origin_mark", "ground", (0.1, 0.2, 0.0))
    return m.validate()


def random_tree(seed, nbody=7, max_joints=3) -> Model:
    """A random tree: random parents (not in depth-first order), 0-3 random elementary joints
    per body (some locked and frozen), random anchors, masses, CoMs and full inertias;
    one body massless when it has a child."""
    rng = np.random.default_rng(1000 + seed)
    m = Model(f"rtree{seed}", freeze_locked=bool(seed % 2 == 0))
    names = []
    for i in range(nbody):
        parent = "ground" if i == 0 else names[int(rng.integers(0, len(names)))]
        nj = int(rng.integers(1 if i == 0 else 0, max_joints + 1))
        joints = []
        for k in range(nj):
            t = ["T1", "T2", "T3", "R1", "R2", "R3"][int(rng.integers(0, 6))]
            nature = "locked" if rng.random() < 0.15 else "independent"
            joints.append(Joint(f"j{i}_{k}", t, nature=nature, q0=float(rng.uniform(-1, 1))))
        mass = float(rng.uniform(0.2, 3.0))
        m.add_body(f"b{i}", parent, joints, anchor=rng.uniform(-0.3, 0.3, 3), mass=mass,
                   com=rng.uniform(-0.1, 0.1, 3), inertia=random_inertia(rng, mass))
        names.append(f"b{i}")
    # make one inner body massless (its subtree keeps mass)
    parents = {b.parent for b in m.bodies}
    inner = [b for b in m.bodies if b.name in parents]
    if inner:
        b = inner[int(rng.integers(0, len(inner)))]
        b.mass, b.com, b.inertia = 0.0, np.zeros(3), np.zeros((3, 3))
    for k in range(3):
        b = names[int(rng.integers(0, len(names)))]
        m.add_point(f"p{k}", b, rng.uniform(-0.2, 0.2, 3))
    return m.validate()
