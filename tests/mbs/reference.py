"""Independent numeric reference dynamics for `mbs.Model` (numpy only).

Written from the textbook, not from the generator: everything is expressed in the
*world* frame with Featherstone's spatial vectors in Plucker coordinates at the world
origin (motion vectors [omega; v_O], force vectors [n_O; f]), whereas the generator
recurses in local node frames with 3-vectors.

- forward kinematics walks the Model's bodies and their chains of elementary joints
  directly (anchors in the parent body frame, frozen locked joints at q0);
- each coordinate j has a world motion subspace S_j (6-vector);
- body spatial velocity V_b = sum_{j on path(b)} S_j qd_j,
  spatial acceleration A_b = A_0 + sum (S_j qdd_j + (V_pre(j) x S_j) qd_j), A_0 = [0; -g];
- RNEA: f_b = I_b A_b + V_b x* I_b V_b - f_ext,b ; Q_j = S_j . sum_{b below j} f_b;
- CRBA: composite inertia of the bodies below each coordinate (plain sums, all at the
  world origin), M_ij = S_i^T Ic_i S_j for j on the path to i.

Conventions from the mbs brief: frc/trq (nbody, 3) are a force and torque at each
body's CoM in the body frame; Q = M qdd + c; q ordered as the coordinate names given
(default `model.coordinates()`); sensors give R with x_inertial = R x_body and J rows
(v; omega).
"""
from __future__ import annotations

import numpy as np

GROUND = "ground"


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def elementary_rotation(axis: int, angle: float) -> np.ndarray:
    """Active rotation by `angle` about x (0), y (1) or z (2)."""
    c, s = np.cos(angle), np.sin(angle)
    if axis == 0:
        return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def crm(v):
    """Spatial motion cross product matrix: (v x) for motion vectors."""
    w, u = skew(v[:3]), skew(v[3:])
    out = np.zeros((6, 6))
    out[:3, :3] = w
    out[3:, :3] = u
    out[3:, 3:] = w
    return out


def crf(v):
    """Spatial force cross product matrix: (v x*) = -crm(v)^T."""
    return -crm(v).T


def spatial_inertia(mass, com_world, inertia_com_world):
    """Spatial inertia about the world origin of a body with CoM c (world coordinates)."""
    cx = skew(com_world)
    out = np.zeros((6, 6))
    out[:3, :3] = inertia_com_world + mass * cx @ cx.T
    out[:3, 3:] = mass * cx
    out[3:, :3] = mass * cx.T
    out[3:, 3:] = mass * np.eye(3)
    return out


class Reference:
    """Reference dynamics of one Model. `freeze`: None = model.freeze_locked."""

    def __init__(self, model, coords=None, freeze=None, bodies=None):
        """coords: q order (joint names); bodies: frc/trq row order (body names)."""
        self.model = model
        self.freeze = model.freeze_locked if freeze is None else bool(freeze)
        self.bodies = {b.name: b for b in model.bodies}
        # own parent-first order (depth-first from the ground)
        children = {}
        for b in model.bodies:
            children.setdefault(b.parent, []).append(b.name)
        order, stack = [], list(reversed(children.get(GROUND, [])))
        while stack:
            name = stack.pop()
            order.append(name)
            stack.extend(reversed(children.get(name, [])))
        assert len(order) == len(model.bodies), "reference: not a tree hung from the ground"
        self.order = order
        moving = [j.name for b in model.bodies for j in b.joints if not self._frozen(j)]
        if coords is None:
            coords = [j.name for j in model.coordinates()] if self.freeze == model.freeze_locked \
                else None
        if coords is None:  # a freeze choice differing from the model's: own order
            coords = [j.name for n in order for j in self.bodies[n].joints if not self._frozen(j)]
        assert sorted(coords) == sorted(moving), "reference: coordinates do not match the model"
        self.coords = list(coords)
        self.index = {n: i for i, n in enumerate(self.coords)}
        self.nq = len(self.coords)
        bodies = [b.name for b in model.bodies] if bodies is None else list(bodies)
        assert sorted(bodies) == sorted(self.bodies)
        self.body_row = {n: i for i, n in enumerate(bodies)}  # frc/trq row

    def _frozen(self, joint):
        return self.freeze and joint.nature == "locked"

    # ---- forward kinematics ---------------------------------------------------------
    def kinematics(self, q, qd=None, qdd=None, gravity=True):
        """Per body: world R, origin p, CoM c, path coords, V, A (spatial, world).

        Also per coordinate: S (6,) and Sdot*qd contribution. qd/qdd None = zero.
        """
        q = np.asarray(q, float)
        qd = np.zeros(self.nq) if qd is None else np.asarray(qd, float)
        qdd = np.zeros(self.nq) if qdd is None else np.asarray(qdd, float)
        g = np.asarray(self.model.gravity, float)
        A0 = np.zeros(6)
        if gravity:
            A0[3:] = -g
        S = np.zeros((self.nq, 6))
        out = {}
        for name in self.order:
            b = self.bodies[name]
            if b.parent == GROUND:
                R, p, path, V, A = np.eye(3), np.zeros(3), [], np.zeros(6), A0.copy()
            else:
                par = out[b.parent]
                R, p, path = par["R"], par["p"], list(par["path"])
                V, A = par["V"].copy(), par["A"].copy()
            p = p + R @ b.anchor
            for j in b.joints:
                e = np.zeros(3)
                e[j.axis] = 1.0
                frozen = self._frozen(j)
                value = j.q0 if frozen else q[self.index[j.name]]
                axis = R @ e
                if not frozen:
                    k = self.index[j.name]
                    if j.type[0] == "R":
                        s = np.concatenate([axis, np.cross(p, axis)])  # v_O = -axis x p
                    else:
                        s = np.concatenate([np.zeros(3), axis])
                    S[k] = s
                    A = A + crm(V) @ s * qd[k] + s * qdd[k]
                    V = V + s * qd[k]
                    path.append(k)
                if j.type[0] == "R":
                    R = R @ elementary_rotation(j.axis, value)
                else:
                    p = p + axis * value
            c = p + R @ b.com
            out[name] = {"R": R, "p": p, "c": c, "path": path, "V": V, "A": A,
                         "I": spatial_inertia(b.mass, c, R @ b.inertia @ R.T)}
        return out, S

    # ---- dynamics ---------------------------------------------------------------------
    def inverse_dynamics(self, q, qd, qdd, frc=None, trq=None):
        """Q = M qdd + c by world-frame spatial RNEA."""
        kin, S = self.kinematics(q, qd, qdd)
        nb = len(self.model.bodies)
        frc = np.zeros((nb, 3)) if frc is None else np.asarray(frc, float)
        trq = np.zeros((nb, 3)) if trq is None else np.asarray(trq, float)
        fsum = np.zeros((self.nq, 6))
        for name, k in kin.items():
            V, A, I = k["V"], k["A"], k["I"]
            f = I @ A + crf(V) @ (I @ V)
            row = self.body_row[name]
            F = k["R"] @ frc[row]
            f = f - np.concatenate([k["R"] @ trq[row] + np.cross(k["c"], F), F])
            for j in k["path"]:
                fsum[j] += f
        return np.einsum("jk,jk->j", S, fsum)

    def nonlinear_terms(self, q, qd, frc=None, trq=None):
        return self.inverse_dynamics(q, qd, np.zeros(self.nq), frc, trq)

    def mass_matrix(self, q):
        """Composite-rigid-body M (world frame composites)."""
        kin, S = self.kinematics(q)
        Ic = np.zeros((self.nq, 6, 6))
        for k in kin.values():
            for j in k["path"]:
                Ic[j] += k["I"]
        M = np.zeros((self.nq, self.nq))
        # ancestors of each coordinate: the coordinates preceding it on any body path
        for k in kin.values():
            path = k["path"]
            for a, i in enumerate(path):
                F = Ic[i] @ S[i]
                for j in path[:a + 1]:
                    M[i, j] = M[j, i] = S[j] @ F
        return M

    # ---- points -----------------------------------------------------------------------
    def point(self, name, q, qd):
        """P, R, V, OM, J (6 x nq, rows v then omega) and JdQd of a named point."""
        pt = self.model.point(name)
        qd = np.asarray(qd, float)
        if pt.body == GROUND:
            z = np.zeros(3)
            return {"P": np.array(pt.position, float), "R": np.eye(3), "V": z, "OM": z,
                    "J": np.zeros((6, self.nq)), "JdQd": np.zeros(6)}
        kin, S = self.kinematics(q, qd, None, gravity=False)
        k = kin[pt.body]
        P = k["p"] + k["R"] @ pt.position
        J = np.zeros((6, self.nq))
        for j in k["path"]:
            J[:3, j] = S[j, 3:] + np.cross(S[j, :3], P)
            J[3:, j] = S[j, :3]
        V = k["V"]
        om, vP = V[:3], V[3:] + np.cross(V[:3], P)
        A = k["A"]  # spatial acceleration at qdd = 0, no gravity
        aP = A[3:] + np.cross(A[:3], P) + np.cross(om, vP)
        return {"P": P, "R": k["R"], "V": vP, "OM": om, "J": J,
                "JdQd": np.concatenate([aP, A[:3]])}

    def link(self, link, q, qd):
        """Z = |P2 - P1|, Zd, JZ of a Link."""
        a, b = self.point(link.point1, q, qd), self.point(link.point2, q, qd)
        d = b["P"] - a["P"]
        Z = np.linalg.norm(d)
        u = d / Z
        return Z, u @ (b["V"] - a["V"]), u @ (b["J"][:3] - a["J"][:3])

    def constraint(self, con, q, qd):
        """(h, Jh, jdqd) rows of a Constraint."""
        if con.kind == "coupling":   # q_joint = ratio q_master + offset
            i, m = self.index[con.joint], self.index[con.master]
            J = np.zeros((1, self.nq))
            J[0, i] += 1.0
            J[0, m] -= con.ratio
            return np.array([q[i] - con.ratio * q[m] - con.offset]), J, np.zeros(1)
        a = self.point(con.point1, q, qd)
        if con.kind == "distance":
            b = self.point(con.point2, q, qd)
            d, dv = b["P"] - a["P"], b["V"] - a["V"]
            h = np.array([0.5 * (d @ d - con.length ** 2)])
            J = (d @ (b["J"][:3] - a["J"][:3]))[None, :]
            jd = np.array([dv @ dv + d @ (b["JdQd"][:3] - a["JdQd"][:3])])
            return h, J, jd
        return a["P"] - con.position, a["J"][:3], a["JdQd"][:3]

    def constraints(self, q, qd):
        rows = [self.constraint(c, q, qd) for c in self.model.constraints]
        if not rows:
            return np.zeros(0), np.zeros((0, self.nq)), np.zeros(0)
        return (np.concatenate([r[0] for r in rows]), np.vstack([r[1] for r in rows]),
                np.concatenate([r[2] for r in rows]))
