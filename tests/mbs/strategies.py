"""Hypothesis strategies: random valid `mbs.Model` trees.

Trees of 1-30 bodies using all six joint types, random parents and anchors, masses,
COMs and physically valid full inertia tensors (random rotation of principal moments
built from second moments, so the triangle inequality holds), bodies with several
joints, optionally a floating base T1 T2 T3 R1 R2 R3, zero-valued parameters
(structural zeros: anchors, COMs, diagonal inertias, massless intermediate bodies),
locked joints (frozen or not), points, links and constraints.
"""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from mbs import Model

JOINT_TYPES = ("T1", "T2", "T3", "R1", "R2", "R3")
FLOATING = ("T1", "T2", "T3", "R1", "R2", "R3")


coord = st.one_of(st.just(0.0), st.just(0.0), st.floats(-1.0, 1.0, allow_subnormal=False))


@st.composite
def vec3(draw, elem=coord):
    return np.array([draw(elem) for _ in range(3)])


def quat_rotation(qv):
    n = np.linalg.norm(qv)
    if n < 0.1:
        return np.eye(3)
    w, x, y, z = qv / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


@st.composite
def inertia_tensor(draw):
    """Full, physically valid inertia about the CoM (or diagonal: structural zeros)."""
    second = [draw(st.floats(0.01, 1.0)) for _ in range(3)]  # sum m x^2 etc.
    x, y, z = second
    principal = np.diag([y + z, x + z, x + y])  # triangle inequality by construction
    if draw(st.booleans()) and draw(st.booleans()):
        return principal
    R = quat_rotation(np.array([draw(st.floats(-1.0, 1.0)) for _ in range(4)]))
    inertia = R @ principal @ R.T
    return 0.5 * (inertia + inertia.T)


@st.composite
def random_trees(draw, min_bodies=1, max_bodies=30, extras=True, floating=None,
                 allow_massless=True):
    """(Model, info). info['spd'] is True when M must be positive definite."""
    n = draw(st.integers(min_bodies, max_bodies))
    float_base = draw(st.booleans()) if floating is None else floating
    model = Model(f"rand{n}", freeze_locked=draw(st.booleans()))
    if draw(st.booleans()):
        model.gravity = draw(vec3(st.floats(-10.0, 10.0)))
    spd = True
    specs = []
    parents = []
    for i in range(n):
        parent = -1 if i == 0 else draw(st.integers(-1, i - 1))
        parents.append(parent)
        if i == 0 and float_base:
            types = list(FLOATING)
        else:
            k = draw(st.sampled_from([0, 1, 1, 1, 2, 2, 3]))
            types = list(draw(st.permutations(JOINT_TYPES)))[:k]
        joints = []
        for t in types:
            nature = draw(st.sampled_from(["independent"] * 5 + ["locked", "driven"]))
            q0 = draw(st.one_of(st.just(0.0), st.floats(-2.0, 2.0)))
            joints.append({"name": f"j{i}_{t}", "type": t, "nature": nature, "q0": q0})
        specs.append({"name": f"b{i}", "joints": joints, "anchor": draw(vec3()),
                      "com": draw(vec3()), "mass": draw(st.floats(0.1, 5.0)),
                      "inertia": draw(inertia_tensor())})
    has_child = {p for p in parents if p >= 0}
    for i, s in enumerate(specs):
        # massless intermediate bodies (children give the subtree mass): structural zeros
        if allow_massless and i in has_child and draw(st.integers(0, 9)) == 0:
            s["mass"], s["com"], s["inertia"] = 0.0, np.zeros(3), np.zeros((3, 3))
            spd = False
    order = draw(st.permutations(range(n)))  # list order need not be parent-first
    for i in order:
        s = specs[i]
        model.add_body(s["name"], parent="ground" if parents[i] < 0 else f"b{parents[i]}",
                       joints=s["joints"], anchor=s["anchor"], mass=s["mass"],
                       com=s["com"], inertia=s["inertia"])
    if extras:
        bodies = ["ground"] + [f"b{i}" for i in range(n)]
        npt = draw(st.integers(1, 4))
        for k in range(npt):
            body = bodies[-1] if k == 0 else draw(st.sampled_from(bodies))
            model.add_point(f"p{k}", body, draw(vec3()))
        for k in range(draw(st.integers(0, 2))):
            a, b = draw(st.permutations(range(npt)))[:2] if npt > 1 else (0, 0)
            if a != b:
                model.add_link(f"l{k}", f"p{a}", f"p{b}")
        for k in range(draw(st.integers(0, 2))):
            if draw(st.booleans()) and npt > 1:
                a, b = list(draw(st.permutations(range(npt))))[:2]
                model.add_constraint(f"c{k}", "distance", f"p{a}", f"p{b}",
                                     length=draw(st.floats(0.0, 2.0)))
            else:
                model.add_constraint(f"c{k}", "fixed", f"p{draw(st.integers(0, npt - 1))}",
                                     position=draw(vec3()))
    model.validate()
    return model, {"spd": spd, "seed": draw(st.integers(0, 2**32 - 1))}


def random_state(eq_or_nq, nbody, seed, scale=1.0):
    """q, qd, qdd, frc, trq from a numpy generator."""
    nq = eq_or_nq if isinstance(eq_or_nq, int) else eq_or_nq.nq
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, nq), scale * rng.normal(size=nq), rng.normal(size=nq),
            rng.normal(size=(nbody, 3)), rng.normal(size=(nbody, 3)))
