"""Joint frames and the forward kinematic recursion of the generator's node tree.

Conventions (Robotran's, Samin & Fisette, "Symbolic Modeling of Multibody Systems",
Kluwer 2003, the book the report cites as [SF03] in its section 2.2): bodies form a tree
in relative coordinates; every quantity of a node is expressed in that node's own frame.
A node's pose in its parent frame is a rotation R_k and an origin r_k; its motion axis is
the unit vector e_n of its own frame. The recursion from the root to the leaves gives
om (angular velocity), v (origin velocity), om_dot and a (origin acceleration) of every
node, the forward pass of the recursive Newton-Euler algorithm (Featherstone, "Rigid Body
Dynamics Algorithms", Springer 2008, chapter 5, section 5.3, written here with 3-vectors
instead of spatial vectors); gravity enters as a base acceleration -g (ibid.).

Every non-trivial scalar is assigned at once to a named intermediate of the recorder
(:class:`~mbs.symbolic.expressions.Recorder`), as Robotran's symbolic generator does, so
expressions stay a handful of terms and generation time grows linearly with the tree.
All vectors are lists of 3 sympy scalars; every function here is a function of the tree
and the recorder (the recorder memoizes the inputs it reads: q, cos q, sin q, ...).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .expressions import (
    ZERO,
    Recorder,
    add,
    cross,
    mat_t_vec,
    matmul,
    matmul_t,
    matvec,
    scale,
)
from .tree import BodyAttach, Tree, identifier, rot, smat


def unit(axis):
    """e_axis as a 3-vector of sympy integers."""
    e = [ZERO, ZERO, ZERO]
    e[axis] = sp.Integer(1)
    return e


def recorder(tree: Tree, reads_trig: bool = False) -> Recorder:
    """A recorder for one generated function of `tree`: the parameter symbols are inputs
    (read from ``params``) and their names are taken. reads_trig: the function reads the
    sines and cosines of the joint angles from its argument ``trig`` (:func:`trig_table`)."""
    rec = Recorder()
    rec.reserve(tree.params.identifiers, tree.params.sources)
    rec.reads_trig = reads_trig
    return rec


# ---- inputs ----------------------------------------------------------------------------
def node_id(tree: Tree, i: int) -> str:
    """Identifier of node i (its joint name), used in intermediate names."""
    return identifier(tree.nodes[i].name)


def joint_position(tree: Tree, rec: Recorder, i: int):
    """Symbol of q[i]."""
    return rec.input(f"q_{node_id(tree, i)}", f"q[{i}]")


#: rows of the table ``trig`` (2, nq): trig[TRIG_SIN, i] = sin q[i], trig[TRIG_COS, i] = cos q[i]
TRIG_SIN, TRIG_COS = 0, 1


def trig_sources(i: int) -> tuple[str, str]:
    """(cos q[i], sin q[i]) as computed from q: the source text of the table's entries."""
    return f"cos(q[{i}])", f"sin(q[{i}])"


def joint_trig(tree: Tree, rec: Recorder, i: int):
    """(cos q[i], sin q[i]) as two input symbols, each computed once per function, or
    read from the table ``trig`` when the recorder says so (rec.reads_trig)."""
    n = node_id(tree, i)
    if rec.reads_trig:
        cos_src, sin_src = f"trig[{TRIG_COS}, {i}]", f"trig[{TRIG_SIN}, {i}]"
    else:
        cos_src, sin_src = trig_sources(i)
    return rec.input(f"C_{n}", cos_src), rec.input(f"S_{n}", sin_src)


def trig_table(tree: Tree, rec: Recorder) -> dict:
    """{(row, i): input symbol} of the table ``trig`` for every rotation coordinate i:
    sin q[i] in row TRIG_SIN, cos q[i] in row TRIG_COS, computed from q as the functions
    without a table compute them (same source text, hence the same bits). The entries of
    other coordinates are not written."""
    table = {}
    for i in range(tree.nq):
        if tree.nodes[i].is_rotation:
            n = node_id(tree, i)
            cos_src, sin_src = trig_sources(i)
            table[(TRIG_SIN, i)] = rec.input(f"S_{n}", sin_src)
            table[(TRIG_COS, i)] = rec.input(f"C_{n}", cos_src)
    return table


def coordinate_inputs(tree: Tree, rec: Recorder, array: str = "qd") -> list:
    """Symbols of array[0..nq-1] (qd or qdd), one per coordinate."""
    return [rec.input(f"{array}_{node_id(tree, i)}", f"{array}[{i}]") for i in range(tree.nq)]


# ---- joint frames ----------------------------------------------------------------------
@dataclass
class JointFrames:
    """Pose of every node in its parent frame: x_parent = r[i] + R[i] x_node."""
    R: list   # per node, 3x3 nested lists of sympy scalars
    r: list   # per node, 3-vector


def joint_rotation(tree: Tree, rec: Recorder, i: int):
    """Pose rotation R_k of node i in its parent frame: the constant part times the
    elementary rotation of a rotation joint (Robotran's R1 R2 R3)."""
    node = tree.nodes[i]
    Rc = smat(node.R)
    if not node.is_rotation:
        return Rc
    c, s = joint_trig(tree, rec, i)
    E = rot(node.axis, c, s)
    return matmul(Rc, E)


def joint_offset(tree: Tree, rec: Recorder, i: int):
    """Origin r_k of node i in its parent frame (moves along e_n for T1 T2 T3)."""
    node = tree.nodes[i]
    if node.is_rotation:
        return list(node.r)
    e = matvec(smat(node.R), unit(node.axis))
    return add(node.r, scale(joint_position(tree, rec, i), e))


def joint_frames(tree: Tree, rec: Recorder) -> JointFrames:
    """R_k and r_k of every node (rotations first, in node order, then offsets)."""
    R = [joint_rotation(tree, rec, i) for i in range(tree.nq)]
    r = [joint_offset(tree, rec, i) for i in range(tree.nq)]
    return JointFrames(R, r)


# ---- forward recursion -----------------------------------------------------------------
@dataclass
class NodeMotion:
    """Per node, local frame: angular velocity, origin velocity, angular acceleration,
    origin acceleration (the last two None when accelerations were not asked for)."""
    om: list
    v: list
    om_dot: list
    a: list


def node_motion(tree: Tree, rec: Recorder, frames: JointFrames, qd=None, qdd=None,
                gravity=True, accelerations=True) -> NodeMotion:
    """Velocities and accelerations of every node from the root to the leaves.

    qd, qdd: per coordinate, symbols or zeros; None means all zero. gravity: the root
    accelerates by -g (so that the backward pass of RNEA includes weight).
    """
    nq = tree.nq
    qd = qd or [ZERO] * nq
    qdd = qdd or [ZERO] * nq
    g = [-x for x in tree.gravity] if gravity else [ZERO] * 3
    OM, V, OMP, A = [None] * nq, [None] * nq, [None] * nq, [None] * nq
    for i, node in enumerate(tree.nodes):
        n = node_id(tree, i)
        if node.parent < 0:
            om_p, v_p, omp_p, a_p = [ZERO] * 3, [ZERO] * 3, [ZERO] * 3, g
        else:
            p = node.parent
            om_p, v_p, omp_p, a_p = OM[p], V[p], OMP[p], A[p]
        R, r = frames.R[i], frames.r[i]
        e = unit(node.axis)
        om_in = rec.vec(mat_t_vec(R, om_p), f"OMp_{n}")
        om = rec.vec(add(om_in, scale(qd[i], e)) if node.is_rotation else om_in, f"OM_{n}")
        v_o = add(v_p, cross(om_p, r))
        v = mat_t_vec(R, v_o)
        if not node.is_rotation:
            v = add(v, scale(qd[i], e))
        V[i] = rec.vec(v, f"V_{n}")
        OM[i] = om
        if not accelerations:
            continue
        omp = rec.vec(mat_t_vec(R, omp_p), f"OMPp_{n}")
        if node.is_rotation:
            omp = add(omp, cross(om, scale(qd[i], e)), scale(qdd[i], e))
        OMP[i] = rec.vec(omp, f"OMP_{n}")
        a_o = add(a_p, cross(omp_p, r), cross(om_p, rec.vec(cross(om_p, r), f"WR_{n}")))
        a = rec.vec(mat_t_vec(R, a_o), f"Ap_{n}")
        if not node.is_rotation:
            a = add(a, scale(2, cross(om_in, scale(qd[i], e))), scale(qdd[i], e))
        A[i] = rec.vec(a, f"A_{n}")
    return NodeMotion(OM, V, OMP, A)


def world_poses(tree: Tree, rec: Recorder, frames: JointFrames):
    """World rotation W (3x3) and origin position p of every node (x_world = p + W x)."""
    W, p = [None] * tree.nq, [None] * tree.nq
    for i, node in enumerate(tree.nodes):
        n = node_id(tree, i)
        R, r = frames.R[i], frames.r[i]
        if node.parent < 0:
            Wi, pi = R, r
        else:
            Wp = W[node.parent]
            Wi = matmul(Wp, R)
            pi = add(p[node.parent], matvec(Wp, r))
        W[i] = [[rec(Wi[a][b], f"W_{n}_{a}{b}") for b in range(3)] for a in range(3)]
        p[i] = rec.vec(pi, f"P_{n}")
    return W, p


# ---- bodies ----------------------------------------------------------------------------
def body_in_node(b: BodyAttach):
    """(mass, centre of mass in the node frame, inertia about the CoM in the node frame)
    of a body carried by a node through the constant rotation b.R (I' = R I R^T)."""
    Rb = smat(b.R)
    c = add(b.r, matvec(Rb, b.com))
    I = b.inertia
    if any(Rb[i][k] != (1 if i == k else 0) for i in range(3) for k in range(3)):
        I = matmul_t(matmul(Rb, I), Rb)
    return b.mass, c, I
