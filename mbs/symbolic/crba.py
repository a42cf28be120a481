"""Symbolic composite-rigid-body algorithm: the joint-space mass matrix M(q).

Featherstone, "Rigid Body Dynamics Algorithms", Springer 2008, chapter 6, section 6.2,
written with 3-vectors in Robotran's node frames (Samin & Fisette, "Symbolic Modeling of
Multibody Systems", Kluwer 2003). A backward pass from the leaves accumulates, in every
node frame, the composite body of the subtree: mass, first moment h = m c and inertia J
about the node origin; a child's composite is carried into its parent frame by the
parallel-axis theorem. Then for every coordinate i the wrench (P, L) of a unit motion
along its axis is carried up through its ancestors k, and M[i, k] is its projection on
k's axis. Only the tree's structural non-zeros are formed (k an ancestor of i): the
branch-induced sparsity that :mod:`mbs.linalg` factorises without fill-in.
"""
from __future__ import annotations

from .expressions import (
    ZERO,
    Recorder,
    add,
    cross,
    dot,
    matmul,
    matmul_t,
    matvec,
    minus,
    mul,
    scale,
    total,
)
from .kinematics import JointFrames, body_in_node, joint_frames, node_id, unit
from .tree import Tree, identifier


def mass_matrix_lower(tree: Tree, rec: Recorder) -> dict:
    """Lower triangle of M as {(i, j): expr} with i >= j (tree-structural nonzeros)."""
    nq = tree.nq
    frames = joint_frames(tree, rec)
    mass, h, J = [None] * nq, [None] * nq, [None] * nq
    for i in reversed(range(nq)):
        node = tree.nodes[i]
        n = node_id(tree, i)
        m_i, h_i = ZERO, [ZERO] * 3
        J_i = [[ZERO] * 3 for _ in range(3)]
        for b in node.bodies:
            mb, c, I = body_in_node(b)
            c = rec.vec(c, f"c_{identifier(b.name)}")
            hb = scale(mb, c)
            J_i = _madd(J_i, I, _scaled_sq(mb, c))
            m_i, h_i = m_i + mb, add(h_i, hb)
        for ch in node.children:
            mc, hc, Jc = composite_in_parent(rec, frames, tree, ch, mass[ch], h[ch], J[ch])
            m_i, h_i, J_i = m_i + mc, add(h_i, hc), _madd(J_i, Jc)
        mass[i] = rec(m_i, f"MC_{n}")
        h[i] = rec.vec(h_i, f"HC_{n}")
        J[i] = _sym_rec(rec, J_i, f"JC_{n}")
    M = {}
    for i in range(nq):
        node = tree.nodes[i]
        e = unit(node.axis)
        if node.is_rotation:
            P, L = cross(e, h[i]), matvec(J[i], e)
        else:
            P, L = scale(mass[i], e), cross(h[i], e)
        k = i
        while k >= 0:
            nk = tree.nodes[k]
            ek = unit(nk.axis)
            M[(i, k)] = dot(ek, L if nk.is_rotation else P)
            if nk.parent < 0:
                break
            tag = f"{node_id(tree, i)}_{node_id(tree, k)}"
            P = rec.vec(matvec(frames.R[k], P), f"PF_{tag}")
            L = rec.vec(add(matvec(frames.R[k], L), cross(frames.r[k], P)), f"LF_{tag}")
            k = nk.parent
    return M


def composite_in_parent(rec: Recorder, frames: JointFrames, tree: Tree, ch: int, m, h, J):
    """Composite (mass, first moment, inertia about the origin) of node ch's subtree,
    carried into its parent's frame."""
    R, r = frames.R[ch], frames.r[ch]
    n = node_id(tree, ch)
    Rh = rec.vec(matvec(R, h), f"RH_{n}")
    RJ = matmul(R, J)
    RJ = [[rec(RJ[i][l], f"RJ_{n}_{i}{l}") for l in range(3)] for i in range(3)]
    JR = matmul_t(RJ, R, upper=True)
    for i in range(3):
        for l in range(i):
            JR[i][l] = JR[l][i]
    hp = add(Rh, scale(m, r))
    # J' = R J R^T - m [r][r] - ([r][Rh] + [Rh][r]);  [a][b] = b a^T - (a.b) I
    rr, rh = dot(r, r), dot(r, Rh)
    rh2 = mul(2, rh)
    Jp = [[minus(minus(JR[i][l], mul(m, minus(mul(r[i], r[l]), rr if i == l else ZERO))),
                 minus(total((mul(Rh[i], r[l]), mul(r[i], Rh[l]))), rh2 if i == l else ZERO))
           for l in range(3)] for i in range(3)]
    return m, hp, Jp


def _madd(*ms):
    return [[total(m[i][k] for m in ms) for k in range(3)] for i in range(3)]


def _scaled_sq(m, c):
    """m ([c]^T [c]) = m (|c|^2 I - c c^T): parallel-axis term."""
    cc = dot(c, c)
    return [[mul(m, minus(cc if i == k else ZERO, mul(c[i], c[k]))) for k in range(3)]
            for i in range(3)]


def _sym_rec(rec, J, name):
    """Record a symmetric 3x3 (upper triangle assigned once)."""
    out = [[None] * 3 for _ in range(3)]
    for i in range(3):
        for k in range(i, 3):
            out[i][k] = rec(J[i][k], f"{name}_{i}{k}")
            out[k][i] = out[i][k]
    return out
