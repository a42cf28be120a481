"""Symbolic recursions on the node tree: kinematics, recursive Newton-Euler, composite
bodies, sensors, links and constraints. All vectors are lists of 3 sympy scalars.

Conventions (every frame's quantities are expressed in that frame, as Robotran does):
om (angular velocity), v (origin velocity), om_dot, a (origin acceleration); gravity
enters as a base acceleration -g. A node's motion axis is e_n of its own frame.
"""
from __future__ import annotations

import sympy as sp

from .expressions import ZERO, Recorder, add, cross, dot, matvec, mat_t_vec, scale, sub
from .tree import Tree, identifier, rot, smat

XYZ = "xyz"


def unit(axis):
    e = [ZERO, ZERO, ZERO]
    e[axis] = sp.Integer(1)
    return e


class Builder:
    """Builds one generated function's assignments in a Recorder."""

    def __init__(self, tree: Tree, rec: Recorder):
        self.tree = tree
        self.rec = rec
        rec._names.update(tree.params.identifiers)
        rec.inputs.update(tree.params.sources)
        self._q = {}
        self._trig = {}

    # ---- inputs ---------------------------------------------------------------
    def nid(self, i):
        return identifier(self.tree.nodes[i].name)

    def q(self, i):
        if i not in self._q:
            self._q[i] = self.rec.input(f"q_{self.nid(i)}", f"q[{i}]")
        return self._q[i]

    def trig(self, i):
        if i not in self._trig:
            n = self.nid(i)
            self._trig[i] = (self.rec.input(f"C_{n}", f"cos(q[{i}])"),
                             self.rec.input(f"S_{n}", f"sin(q[{i}])"))
        return self._trig[i]

    def array_input(self, array, i, name):
        return self.rec.input(name, f"{array}[{i}]")

    def rotation(self, i):
        """Pose rotation R_k of node i in its parent frame (sympy 3x3)."""
        node = self.tree.nodes[i]
        Rc = smat(node.R)
        if not node.is_rotation:
            return Rc
        c, s = self.trig(i)
        E = rot(node.axis, c, s)
        return [[sum((Rc[a][k] * E[k][b] for k in range(3)), ZERO) for b in range(3)]
                for a in range(3)]

    def offset(self, i):
        """Origin r_k of node i in its parent frame."""
        node = self.tree.nodes[i]
        if node.is_rotation:
            return list(node.r)
        e = matvec(smat(node.R), unit(node.axis))
        return add(node.r, scale(self.q(i), e))

    # ---- local-frame kinematics ---------------------------------------------------
    def kinematics(self, qd=None, qdd=None, gravity=True, accelerations=True):
        """om, v, om_dot, a of every node (lists of 3-vectors), local frames.

        qd, qdd: lists of symbols (or zeros) per coordinate; None means zero.
        """
        rec, T = self.rec, self.tree
        nq = T.nq
        qd = qd or [ZERO] * nq
        qdd = qdd or [ZERO] * nq
        g = [-x for x in T.gravity] if gravity else [ZERO] * 3
        OM, V, OMP, A = [None] * nq, [None] * nq, [None] * nq, [None] * nq
        self.R = [self.rotation(i) for i in range(nq)]
        self.r = [self.offset(i) for i in range(nq)]
        for i, node in enumerate(T.nodes):
            n = self.nid(i)
            if node.parent < 0:
                om_p, v_p, omp_p, a_p = [ZERO] * 3, [ZERO] * 3, [ZERO] * 3, g
            else:
                p = node.parent
                om_p, v_p, omp_p, a_p = OM[p], V[p], OMP[p], A[p]
            R, r = self.R[i], self.r[i]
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
        return OM, V, OMP, A

    # ---- body quantities in node frames ---------------------------------------------
    def body_in_node(self, b):
        """(mass, com in node frame, inertia about CoM in node frame)."""
        Rb = smat(b.R)
        c = add(b.r, matvec(Rb, b.com))
        I = b.inertia
        if any(Rb[i][k] != (1 if i == k else 0) for i in range(3) for k in range(3)):
            RI = [[sum((Rb[i][k] * I[k][l] for k in range(3)), ZERO) for l in range(3)]
                  for i in range(3)]
            I = [[sum((RI[i][k] * Rb[l][k] for k in range(3)), ZERO) for l in range(3)]
                 for i in range(3)]
        return b.mass, c, I

    # ---- recursive Newton-Euler -------------------------------------------------------
    def rnea(self, qd, qdd, frc=True, gravity=True):
        """Generalised forces Q (list per coordinate) of inverse dynamics."""
        rec, T = self.rec, self.tree
        OM, V, OMP, A = self.kinematics(qd, qdd, gravity)
        nq = T.nq
        F, N = [None] * nq, [None] * nq
        Q = [None] * nq
        for i in reversed(range(nq)):
            node = T.nodes[i]
            n = self.nid(i)
            f, m = [ZERO] * 3, [ZERO] * 3
            for b in node.bodies:
                fb, mb = self._body_wrench(b, OM[i], OMP[i], A[i], frc)
                f, m = add(f, fb), add(m, mb)
            for ch in node.children:
                fc = rec.vec(matvec(self.R[ch], F[ch]), f"FR_{self.nid(ch)}")
                mc = matvec(self.R[ch], N[ch])
                f = add(f, fc)
                m = add(m, mc, cross(self.r[ch], fc))
            F[i] = rec.vec(f, f"F_{n}")
            N[i] = rec.vec(m, f"N_{n}")
            e = unit(node.axis)
            Q[i] = dot(e, N[i] if node.is_rotation else F[i])
        return Q

    def _body_wrench(self, b, om, omp, a, frc):
        """Force and moment about the node origin that body b needs (node frame)."""
        rec = self.rec
        bn = identifier(b.name)
        m, c, I = self.body_in_node(b)
        c = rec.vec(c, f"c_{bn}")
        wc = rec.vec(cross(om, c), f"WC_{bn}")
        acom = rec.vec(add(a, cross(omp, c), cross(om, wc)), f"AC_{bn}")
        f = scale(m, acom)
        Iw = rec.vec(matvec(I, om), f"Iw_{bn}")
        mom = add(matvec(I, omp), cross(om, Iw))
        if frc:
            Rb = smat(b.R)
            fx = [self.array_input("frc", f"{b.index}, {k}", f"frc_{bn}_{XYZ[k]}") for k in range(3)]
            tx = [self.array_input("trq", f"{b.index}, {k}", f"trq_{bn}_{XYZ[k]}") for k in range(3)]
            f = sub(f, matvec(Rb, fx))
            mom = sub(mom, matvec(Rb, tx))
        f = rec.vec(f, f"FB_{bn}")
        return f, add(mom, cross(c, f))

    # ---- composite-body mass matrix -------------------------------------------------------
    def crba(self):
        """Lower triangle of M as {(i, j): expr} with i >= j (tree-structural nonzeros)."""
        rec, T = self.rec, self.tree
        nq = T.nq
        self.R = [self.rotation(i) for i in range(nq)]
        self.r = [self.offset(i) for i in range(nq)]
        mass, h, J = [None] * nq, [None] * nq, [None] * nq
        for i in reversed(range(nq)):
            node = T.nodes[i]
            n = self.nid(i)
            m_i, h_i = ZERO, [ZERO] * 3
            J_i = [[ZERO] * 3 for _ in range(3)]
            for b in node.bodies:
                mb, c, I = self.body_in_node(b)
                c = rec.vec(c, f"c_{identifier(b.name)}")
                hb = scale(mb, c)
                J_i = _madd(J_i, I, _scaled_sq(mb, c))
                m_i, h_i = m_i + mb, add(h_i, hb)
            for ch in node.children:
                mc, hc, Jc = self._transform_composite(ch, mass[ch], h[ch], J[ch])
                m_i, h_i, J_i = m_i + mc, add(h_i, hc), _madd(J_i, Jc)
            mass[i] = rec(m_i, f"MC_{n}")
            h[i] = rec.vec(h_i, f"HC_{n}")
            J[i] = _sym_rec(rec, J_i, f"JC_{n}")
        M = {}
        for i in range(nq):
            node = T.nodes[i]
            e = unit(node.axis)
            if node.is_rotation:
                P, L = cross(e, h[i]), matvec(J[i], e)
            else:
                P, L = scale(mass[i], e), cross(h[i], e)
            k = i
            while k >= 0:
                nk = T.nodes[k]
                ek = unit(nk.axis)
                M[(i, k)] = dot(ek, L if nk.is_rotation else P)
                if nk.parent < 0:
                    break
                tag = f"{self.nid(i)}_{self.nid(k)}"
                P = rec.vec(matvec(self.R[k], P), f"PF_{tag}")
                L = rec.vec(add(matvec(self.R[k], L), cross(self.r[k], P)), f"LF_{tag}")
                k = nk.parent
        return M

    def _transform_composite(self, ch, m, h, J):
        """Composite (mass, first moment, inertia about origin) of node ch in parent frame."""
        rec = self.rec
        R, r = self.R[ch], self.r[ch]
        n = self.nid(ch)
        Rh = rec.vec(matvec(R, h), f"RH_{n}")
        RJ = [[sum((R[i][k] * J[k][l] for k in range(3)), ZERO) for l in range(3)] for i in range(3)]
        RJ = [[rec(RJ[i][l], f"RJ_{n}_{i}{l}") for l in range(3)] for i in range(3)]
        JR = [[sum((RJ[i][k] * R[l][k] for k in range(3)), ZERO) if l >= i else None
               for l in range(3)] for i in range(3)]
        for i in range(3):
            for l in range(i):
                JR[i][l] = JR[l][i]
        hp = add(Rh, scale(m, r))
        # J' = R J R^T - m [r][r] - ([r][Rh] + [Rh][r]);  [a][b] = b a^T - (a.b) I
        rr, rh = dot(r, r), dot(r, Rh)
        Jp = [[JR[i][l] - m * (r[i] * r[l] - (rr if i == l else 0))
               - (Rh[i] * r[l] + r[i] * Rh[l] - (2 * rh if i == l else 0))
               for l in range(3)] for i in range(3)]
        return m, hp, Jp

    # ---- world-frame poses -----------------------------------------------------------------
    def world_poses(self):
        """World rotation W (3x3) and origin position p of every node."""
        rec, T = self.rec, self.tree
        W, p = [None] * T.nq, [None] * T.nq
        for i, node in enumerate(T.nodes):
            n = self.nid(i)
            R, r = self.R[i], self.r[i]
            if node.parent < 0:
                Wi, pi = R, r
            else:
                Wp = W[node.parent]
                Wi = [[sum((Wp[a][k] * R[k][b] for k in range(3)), ZERO) for b in range(3)]
                      for a in range(3)]
                pi = add(p[node.parent], matvec(Wp, r))
            W[i] = [[rec(Wi[a][b], f"W_{n}_{a}{b}") for b in range(3)] for a in range(3)]
            p[i] = rec.vec(pi, f"P_{n}")
        return W, p

    def point_kinematics(self, qd, jacobian=True, accelerations=True):
        """Per point: dict with P, R, V, OM (world) and optionally J columns, JdQd."""
        rec, T = self.rec, self.tree
        OM, V, OMP, A = self.kinematics(qd, None, gravity=False, accelerations=accelerations)
        W, pos = self.world_poses()
        out = []
        for pt in T.points:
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
            res["R"] = [[sum((Wk[a][c] * Rb[c][b] for c in range(3)), ZERO) for b in range(3)]
                        for a in range(3)]
            wd = rec.vec(cross(OM[k], d), f"WD_{pn}")
            res["V"] = matvec(Wk, add(V[k], wd))
            res["OM"] = matvec(Wk, OM[k])
            if accelerations:
                acc = add(A[k], cross(OMP[k], d), cross(OM[k], wd))
                res["JdQd"] = matvec(Wk, acc) + matvec(Wk, OMP[k])
            if jacobian:
                res["J"] = self._point_jacobian(k, P, W, pos)
            out.append(res)
        return out

    def _point_jacobian(self, k, P, W, pos):
        """{coord: 6 entries (v; om)} for the ancestors of node k."""
        cols = {}
        for j in self.tree.ancestors(k):
            node = self.tree.nodes[j]
            axis = [W[j][a][node.axis] for a in range(3)]
            if node.is_rotation:
                cols[j] = cross(axis, sub(P, pos[j])) + axis
            else:
                cols[j] = axis + [ZERO] * 3
        return cols


def _madd(*ms):
    return [[sum((m[i][k] for m in ms), ZERO) for k in range(3)] for i in range(3)]


def _scaled_sq(m, c):
    """m ([c]^T [c]) = m (|c|^2 I - c c^T): parallel-axis term."""
    cc = dot(c, c)
    return [[m * ((cc if i == k else 0) - c[i] * c[k]) for k in range(3)] for i in range(3)]


def _sym_rec(rec, J, name):
    """Record a symmetric 3x3 (upper triangle assigned once)."""
    out = [[None] * 3 for _ in range(3)]
    for i in range(3):
        for k in range(i, 3):
            out[i][k] = rec(J[i][k], f"{name}_{i}{k}")
            out[k][i] = out[i][k]
    return out
