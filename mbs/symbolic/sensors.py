"""Symbolic sensors: position, orientation, velocity, angular velocity, Jacobian and
dJ/dt qd of every named point, in the inertial frame.

Robotran's sensor functions (report section 2.2; Samin & Fisette, "Symbolic Modeling of
Multibody Systems", Kluwer 2003): the forward recursion of
:mod:`mbs.symbolic.kinematics` gives each node's motion in its own frame, the world poses
rotate it to the inertial frame. The Jacobian column of an ancestor coordinate j is
axis_j x (P - p_j) over axis_j for a rotation joint and axis_j over zero for a
translation (the geometric Jacobian); the accelerations computed at qdd = 0 are dJ/dt qd.
"""
from __future__ import annotations

from .expressions import ZERO, Recorder, add, cross, matmul, matvec, sub
from .kinematics import joint_frames, node_motion, world_poses
from .tree import Tree, identifier, smat


def point_kinematics(tree: Tree, rec: Recorder, qd, jacobian=True, accelerations=True) -> list:
    """Per point: dict with P, R, V, OM (world) and optionally J columns, JdQd."""
    frames = joint_frames(tree, rec)
    motion = node_motion(tree, rec, frames, qd, None, gravity=False, accelerations=accelerations)
    OM, V, OMP, A = motion.om, motion.v, motion.om_dot, motion.a
    W, pos = world_poses(tree, rec, frames)
    out = []
    for pt in tree.points:
        pn = identifier(pt.name)
        res = {"name": pt.name}
        if pt.node < 0:
            res.update(P=list(pt.d), R=smat(pt.R), V=[ZERO] * 3, OM=[ZERO] * 3,
                       J={}, JdQd=[ZERO] * 6)
            out.append(res)
            continue
        k = pt.node
        Wk = W[k]
        d = rec.vec(pt.d, f"d_{pn}")
        P = rec.vec(add(pos[k], matvec(Wk, d)), f"PT_{pn}")
        Rb = smat(pt.R)
        res["P"] = P
        res["R"] = matmul(Wk, Rb)
        wd = rec.vec(cross(OM[k], d), f"WD_{pn}")
        res["V"] = matvec(Wk, add(V[k], wd))
        res["OM"] = matvec(Wk, OM[k])
        if accelerations:
            acc = add(A[k], cross(OMP[k], d), cross(OM[k], wd))
            res["JdQd"] = matvec(Wk, acc) + matvec(Wk, OMP[k])
        if jacobian:
            res["J"] = point_jacobian(tree, k, P, W, pos)
        out.append(res)
    return out


def point_jacobian(tree: Tree, k: int, P, W, pos) -> dict:
    """{coord: 6 entries (v; om)} for the ancestors of node k, at the world point P."""
    cols = {}
    for j in tree.ancestors(k):
        node = tree.nodes[j]
        axis = [W[j][a][node.axis] for a in range(3)]
        if node.is_rotation:
            cols[j] = cross(axis, sub(P, pos[j])) + axis
        else:
            cols[j] = axis + [ZERO] * 3
    return cols
