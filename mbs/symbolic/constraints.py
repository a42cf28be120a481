"""Symbolic links and loop constraints from the point kinematics of
:mod:`mbs.symbolic.sensors`.

A link is Robotran's force element between two points (a rope, a spring): its length
Z = |P2 - P1|, rate Zd = u . (V2 - V1) and Jacobian u^T (J2 - J1), u the unit vector
from P1 to P2. A constraint h(q) = 0 closes a loop or couples two joints (Samin &
Fisette, "Symbolic Modeling of Multibody Systems", Kluwer 2003, solved by coordinate
partitioning in :mod:`mbs.constraints`): for each, the residual h, the Jacobian row
dh/dq and Jdot qd (the acceleration terms at qdd = 0):

- distance between two points: h = (|P2 - P1|^2 - length^2) / 2;
- fixed point: h = P1 - position (three rows);
- coupling (URDF mimic): h = q_joint - ratio q_master - offset.

Both are generators, one link or one constraint at a time, so that the caller records
each one's outputs before the next one's intermediates (the order of the recorder, and
so the generated text, is that of the model).
"""
from __future__ import annotations

import sympy as sp

from .expressions import ZERO, Recorder, dot, minus, mul, sub, total
from .kinematics import coordinate_inputs, joint_position
from .sensors import point_kinematics
from .tree import Tree, identifier


def point_pairs(tree: Tree, rec: Recorder, names) -> list:
    """Point kinematics (with Jacobian) of the given points, by name."""
    if not names:
        return []
    pts = {p["name"]: p for p in point_kinematics(tree, rec, coordinate_inputs(tree, rec))}
    return [pts[n] for n in names]


def _jv(pt, nq):
    """The translational rows of a point's Jacobian, as 3 lists of nq entries."""
    return [[pt["J"].get(c, [ZERO] * 6)[r] for c in range(nq)] for r in range(3)]


def link_rows(tree: Tree, rec: Recorder):
    """Per link, in model order: (name, Z symbol, Zd expression, JZ row expressions)."""
    links = tree.model.links
    pts = point_pairs(tree, rec, [n for l in links for n in (l.point1, l.point2)])
    for k, link in enumerate(links):
        p1, p2 = pts[2 * k], pts[2 * k + 1]
        ln = identifier(link.name)
        dx = rec.vec(sub(p2["P"], p1["P"]), f"DX_{ln}")
        dv = rec.vec(sub(p2["V"], p1["V"]), f"DV_{ln}")
        Z = rec(sp.sqrt(dot(dx, dx)), f"Z_{ln}")
        inv = rec(1 / Z, f"IZ_{ln}")
        u = rec.vec([x * inv for x in dx], f"U_{ln}")
        J1, J2 = _jv(p1, tree.nq), _jv(p2, tree.nq)
        jz = (total(mul(u[r], minus(J2[r][c], J1[r][c])) for r in range(3))
              for c in range(tree.nq))
        yield ln, Z, dot(u, dv), jz


def constraint_rows(tree: Tree, rec: Recorder):
    """Per constraint, in model order: its rows [(h, Jacobian row, Jdot qd)]."""
    cons = tree.model.constraints
    pts = iter(point_pairs(tree, rec, [n for c in cons for n in c.points]))
    column = {node.name: node.index for node in tree.nodes}
    for c, cpar in zip(cons, tree.constraint_params):
        cn = identifier(c.name)
        if c.kind == "coupling":
            i, m = column[c.joint], column[c.master]
            ratio, offset = cpar
            jrow = [ZERO] * tree.nq
            jrow[i], jrow[m] = sp.Integer(1), -ratio
            h = joint_position(tree, rec, i) - ratio * joint_position(tree, rec, m) - offset
            yield [(h, jrow, ZERO)]
        elif c.kind == "distance":
            p1, p2 = next(pts), next(pts)
            dx = rec.vec(sub(p2["P"], p1["P"]), f"DX_{cn}")
            dv = rec.vec(sub(p2["V"], p1["V"]), f"DV_{cn}")
            da = sub(p2["JdQd"][:3], p1["JdQd"][:3])
            L = cpar[0]
            J1, J2 = _jv(p1, tree.nq), _jv(p2, tree.nq)
            jrow = [total(mul(dx[r], minus(J2[r][k], J1[r][k])) for r in range(3))
                    for k in range(tree.nq)]
            yield [((dot(dx, dx) - L * L) / 2, jrow, dot(dv, dv) + dot(dx, da))]
        else:
            p1 = next(pts)
            Jv = _jv(p1, tree.nq)
            yield [(p1["P"][a] - cpar[a], Jv[a], p1["JdQd"][a]) for a in range(3)]
