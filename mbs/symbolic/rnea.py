"""Symbolic recursive Newton-Euler: inverse dynamics Q = M(q) qdd + c(q, qd, frc, trq, g).

The recursive Newton-Euler algorithm (Featherstone, "Rigid Body Dynamics Algorithms",
Springer 2008, chapter 5, section 5.3; in Robotran's symbolic form, Samin & Fisette,
"Symbolic Modeling of Multibody Systems", Kluwer 2003): a forward pass gives the motion
of every node (:func:`~mbs.symbolic.kinematics.node_motion`), then a backward pass from
the leaves to the root sums, in each node frame, the force and moment (about the node's
origin) that the node's bodies need for that motion, minus the external forces applied
to them, plus what its children transmit. The generalised force of a coordinate is the
projection on its axis: the moment for a rotation joint, the force for a translation.
With qdd = 0 it gives the nonlinear terms c (gravity, Coriolis and centrifugal, external
forces), which is how the generator writes c.
"""
from __future__ import annotations

from .expressions import ZERO, Recorder, add, cross, dot, matvec, scale, sub
from .kinematics import body_in_node, joint_frames, node_id, node_motion, unit
from .tree import BodyAttach, Tree, identifier, smat

XYZ = "xyz"


def rnea(tree: Tree, rec: Recorder, qd, qdd, frc=True, gravity=True) -> list:
    """Generalised forces Q (one sympy scalar per coordinate) of inverse dynamics.

    qd, qdd: per coordinate symbols (None: zero). frc: include the force and torque
    inputs ``frc[b, k]``, ``trq[b, k]`` (body frame, at the centre of mass) of every body.
    """
    frames = joint_frames(tree, rec)
    motion = node_motion(tree, rec, frames, qd, qdd, gravity)
    nq = tree.nq
    F, N, Q = [None] * nq, [None] * nq, [None] * nq
    for i in reversed(range(nq)):
        node = tree.nodes[i]
        n = node_id(tree, i)
        f, m = [ZERO] * 3, [ZERO] * 3
        for b in node.bodies:
            fb, mb = body_wrench(rec, b, motion.om[i], motion.om_dot[i], motion.a[i], frc)
            f, m = add(f, fb), add(m, mb)
        for ch in node.children:
            R, r = frames.R[ch], frames.r[ch]
            fc = rec.vec(matvec(R, F[ch]), f"FR_{node_id(tree, ch)}")
            mc = matvec(R, N[ch])
            f = add(f, fc)
            m = add(m, mc, cross(r, fc))
        F[i] = rec.vec(f, f"F_{n}")
        N[i] = rec.vec(m, f"N_{n}")
        e = unit(node.axis)
        Q[i] = dot(e, N[i] if node.is_rotation else F[i])
    return Q


def body_wrench(rec: Recorder, b: BodyAttach, om, omp, a, frc: bool):
    """Force and moment about the node origin that body b needs (node frame): Newton's
    m a_G and Euler's I om_dot + om x I om, at the centre of mass G, less the applied
    frc and trq when asked."""
    bn = identifier(b.name)
    m, c, I = body_in_node(b)
    c = rec.vec(c, f"c_{bn}")
    wc = rec.vec(cross(om, c), f"WC_{bn}")
    acom = rec.vec(add(a, cross(omp, c), cross(om, wc)), f"AC_{bn}")
    f = scale(m, acom)
    Iw = rec.vec(matvec(I, om), f"Iw_{bn}")
    mom = add(matvec(I, omp), cross(om, Iw))
    if frc:
        Rb = smat(b.R)
        fx = [rec.input(f"frc_{bn}_{XYZ[k]}", f"frc[{b.index}, {k}]") for k in range(3)]
        tx = [rec.input(f"trq_{bn}_{XYZ[k]}", f"trq[{b.index}, {k}]") for k in range(3)]
        f = sub(f, matvec(Rb, fx))
        mom = sub(mom, matvec(Rb, tx))
    f = rec.vec(f, f"FB_{bn}")
    return f, add(mom, cross(c, f))
