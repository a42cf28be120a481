"""From a Model to the generator's tree of moving frames and its parameter layout.

Each moving (not frozen) elementary joint becomes a node: a frame whose pose in its
parent node frame is ``x_parent = r + R_const (Rot(q) x)`` (rotation joints) or
``x_parent = r + R_const (e_n q + x)`` (translation joints). Frozen joints and anchor
offsets fold into the next node's constant part (r, R_const). Each body is attached to
the node that carries it through a constant transform (r_b, R_b).

Parameters stay symbolic and are read from one flat float64 array at run time; entries
whose description value is exactly zero are structural zeros, pruned at generation.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from ..model import GROUND, Model

INERTIA_KEYS = ("xx", "xy", "xz", "yy", "yz", "zz")
_INERTIA_INDEX = {"xx": (0, 0), "xy": (0, 1), "xz": (0, 2), "yy": (1, 1), "yz": (1, 2), "zz": (2, 2)}


def identifier(name: str) -> str:
    """A Python identifier made from a user name."""
    text = re.sub(r"\W", "_", name)
    return text if text and not text[0].isdigit() else "_" + text


class ParamLayout:
    """Names, default values and symbol sources of the flat parameter array."""

    def __init__(self):
        self.names: list[str] = []
        self.values: list[float] = []
        self.sources: dict[sp.Symbol, str] = {}  # symbol -> "params[k]"
        self.identifiers: set[str] = set()  # symbol names in use (distinct per parameter)

    def add(self, name: str, value: float) -> sp.Expr:
        index = len(self.names)
        self.names.append(name)
        self.values.append(float(value))
        # distinct user names can map to one identifier ('leg-1', 'leg_1'): keep symbols distinct
        ident, k = identifier(name), 1
        while ident in self.identifiers:
            k += 1
            ident = f"{identifier(name)}__{k}"
        self.identifiers.add(ident)
        sym = sp.Integer(0) if value == 0.0 else sp.Symbol(ident, real=True)
        if value != 0.0:
            self.sources[sym] = f"params[{index}]"
        return sym

    def vec(self, prefix: str, values, keys="xyz"):
        return [self.add(f"{prefix}_{k}", v) for k, v in zip(keys, values)]

    @property
    def structural_zeros(self) -> list[str]:
        return [n for n, v in zip(self.names, self.values) if v == 0.0]


def rot(axis: int, c, s):
    """Elementary rotation matrix about axis 0/1/2 with cosine c and sine s."""
    if axis == 0:
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == 1:
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


@dataclass
class BodyAttach:
    name: str
    index: int                 # body index (frc/trq row)
    node: int                  # carrying node, -1 = ground
    r: list                    # body origin in node frame (sympy)
    R: np.ndarray              # body axes in node frame (numeric)
    mass: sp.Expr
    com: list                  # in body frame (sympy)
    inertia: list              # 3x3 about the CoM, body frame (sympy)


@dataclass
class Node:
    index: int
    name: str                  # joint name
    parent: int                # parent node, -1 = ground
    coord: int                 # index in q
    type: str                  # T1..R3
    r: list                    # constant offset in parent node frame (sympy)
    R: np.ndarray              # constant rotation before the joint motion (numeric)
    bodies: list = field(default_factory=list)
    children: list = field(default_factory=list)

    @property
    def axis(self) -> int:
        return int(self.type[1]) - 1

    @property
    def is_rotation(self) -> bool:
        return self.type[0] == "R"


@dataclass
class PointAttach:
    name: str
    node: int
    body: int                  # body index, -1 = ground
    d: list                    # point position in node frame (sympy)
    R: np.ndarray              # body axes in node frame


class Tree:
    """The generator's view of a validated Model."""

    def __init__(self, model: Model):
        model.validate()
        self.model = model
        self.params = ParamLayout()
        self.nodes: list[Node] = []
        self.bodies: list[BodyAttach] = []
        self.points: list[PointAttach] = []
        self._build()

    def _build(self):
        P = self.params
        attach = {GROUND: (-1, [sp.Integer(0)] * 3, np.eye(3))}
        for b in self.model.ordered_bodies():
            node, r_p, R_p = attach[b.parent]
            d = P.vec(f"d_{b.name}", b.anchor)
            r = [r_p[i] + sum(snum(R_p[i, k]) * d[k] for k in range(3)) for i in range(3)]
            R = R_p.copy()
            for j in b.joints:
                e = np.zeros(3)
                e[j.axis] = 1.0
                if self.model.is_frozen(j):
                    if j.is_rotation:
                        R = _clean(R @ _rot_numeric(j.axis, j.q0))
                    else:
                        r = [r[i] + snum((R @ e)[i] * j.q0) for i in range(3)]
                    continue
                index = len(self.nodes)
                self.nodes.append(Node(index, j.name, node, index, j.type, r, _clean(R)))
                if node >= 0:
                    self.nodes[node].children.append(index)
                node, r, R = index, [sp.Integer(0)] * 3, np.eye(3)
            attach[b.name] = (node, r, R)
            mass = P.add(f"m_{b.name}", b.mass)
            com = P.vec(f"l_{b.name}", b.com)
            inertia_syms = {k: P.add(f"In_{b.name}_{k}", b.inertia[_INERTIA_INDEX[k]])
                            for k in INERTIA_KEYS}
            inertia = [[inertia_syms[_key(i, k)] for k in range(3)] for i in range(3)]
            att = BodyAttach(b.name, len(self.bodies), node, r, _clean(R), mass, com, inertia)
            self.bodies.append(att)
            if node >= 0:
                self.nodes[node].bodies.append(att)
        body_index = {b.name: b.index for b in self.bodies}
        for p in self.model.points:
            node, r, R = attach[p.body]
            dpt = P.vec(f"dpt_{p.name}", p.position)
            d = [r[i] + sum(snum(R[i, k]) * dpt[k] for k in range(3)) for i in range(3)]
            self.points.append(PointAttach(p.name, node, body_index.get(p.body, -1), d, R))
        self.constraint_params = []
        for c in self.model.constraints:
            if c.kind == "distance":
                self.constraint_params.append([P.add(f"len_{c.name}", c.length)])
            elif c.kind == "coupling":
                self.constraint_params.append([P.add(f"ratio_{c.name}", c.ratio),
                                               P.add(f"offset_{c.name}", c.offset)])
            else:
                self.constraint_params.append(P.vec(f"pos_{c.name}", c.position))
        self.gravity = P.vec("g", self.model.gravity)

    @property
    def nq(self) -> int:
        return len(self.nodes)

    def ancestors(self, node: int) -> list[int]:
        """Node indices from `node` up to the root (inclusive of `node`)."""
        out = []
        while node >= 0:
            out.append(node)
            node = self.nodes[node].parent
        return out

    def parent_coords(self) -> list[int]:
        """For each coordinate, the parent coordinate (-1 at a root): M's sparsity."""
        return [n.parent for n in self.nodes]


def _key(i, k):
    i, k = min(i, k), max(i, k)
    return "xyz"[i] + "xyz"[k]


def _rot_numeric(axis, angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array(rot(axis, c, s), dtype=float)


def _clean(R):
    """Round exact 0/1 entries so sympy prunes them (frozen angles of 0 or pi/2)."""
    R = np.array(R, dtype=float)
    R[np.abs(R) < 1e-15] = 0.0
    R[np.abs(R - 1) < 1e-15] = 1.0
    R[np.abs(R + 1) < 1e-15] = -1.0
    return R


def snum(x):
    """A numeric constant as a sympy number (exact 0, 1, -1 so products prune)."""
    x = float(x)
    if x == int(x) and abs(x) < 1e9:
        return sp.Integer(int(x))
    return sp.Float(x, 17)


def smat(R):
    """Numeric 3x3 matrix as nested lists of sympy numbers."""
    return [[snum(R[i, k]) for k in range(3)] for i in range(3)]
