"""URDF exchange: export any Model to URDF (and MJCF), import URDF trees as Models.

Export (:func:`write_urdf`)
    Every *coordinate* (every elementary joint that is not a frozen locked joint) becomes
    one URDF joint of the same name: ``T1 T2 T3`` -> ``prismatic``, ``R1 R2 R3`` ->
    ``revolute`` with axis ``1 0 0`` / ``0 1 0`` / ``0 0 1`` and wide limits (+-1e6).
    ``continuous`` is deliberately not used: Pinocchio represents it with two
    configuration variables (cos, sin), which would break the one-to-one coordinate map.
    The floating base of a model is whatever elementary joints it has (e.g.
    ``T1 T2 T3 R3 R2 R1``), so other tools load exactly our coordinates.
    A body with several joints gets massless intermediate links named
    ``<body>__<joint>`` (no ``<inertial>`` element; every Model body's link has one, even
    with zero mass, which is how the importer tells them apart). Pinocchio accepts
    zero-mass links;
    pass ``tiny_mass`` for tools that do not, which perturbs the dynamics by that mass).
    Frozen locked joints (``freeze_locked``) and anchors fold into the ``<origin xyz rpy>``
    of the next URDF joint; a body with no moving joint hangs from a ``fixed`` joint
    ``<body>__fixed``. The root link is ``world`` (massless). Named points become massless
    links of the point's name on ``fixed`` joints ``<point>__fixed`` (``points=False``
    leaves them out). The gravity vector is kept in a non-standard top-level element
    ``<mbs_model name=... gravity="x y z">`` that URDF parsers ignore (Pinocchio's
    urdfdom does), with ``<coordinate name nature q0 qd0/>`` children for coordinates that
    are not independent or start away from zero (URDF has no such fields); read_urdf
    restores them (a locked coordinate of a model without ``freeze_locked`` comes back
    independent, since imported models freeze their locked joints). Frozen joints come
    back folded into origins (frozen joints of other names).
    Coordinate *order*: URDF tools number joints depth-first; ours is the Model's
    topological body order. The coordinates are the same, possibly permuted: map them by
    joint name (as ``PinocchioPeer``/``MujocoPeer`` in tools/bench_peers.py do).

Import (:func:`read_urdf`)
    ``revolute``, ``continuous`` (one angle, no limits) and ``prismatic`` joints become
    coordinates (independent, q0 = 0) with the URDF joint's name and sign; ``fixed``
    joints add no coordinate. ``floating``/``planar`` joints, loops, several roots and
    unknown links raise :class:`~mbs.model.ModelError` naming the item
    (``floating='elementary'`` maps a floating joint to ``T1 T2 T3 R3 R2 R1``).
    A ``<mimic joint=J multiplier=r offset=o>`` joint is a coupling of coordinates,
    q = r q_J + o. ``mimic='coupled'`` (default) keeps it as a coordinate and adds a
    ``coupling`` constraint ``<joint>__mimic`` (one linear equation), solved as a
    dependent coordinate by the simulator's coordinate partitioning (the mimic joints
    are the preferred dependent coordinates); ``mimic='independent'`` drops the coupling
    and leaves the joint a free coordinate, Pinocchio's default (``buildModelFromUrdf``
    with ``mimic=False``). Either way the unconstrained M, c, inverse dynamics are those
    of the full tree.
    A mimic tag on a fixed joint, or naming no moving joint, is dropped with one warning.
    Robustness for robots written elsewhere (the example-robot-data zoo): a link named
    like a reserved name (``ground``) is renamed ``<name>_link`` with a warning; inertias
    are checked with relative tolerances (:meth:`Model.inertia_problems`), and physically
    invalid links (inertia not positive semi-definite or breaking the triangle
    inequality, moving chains ending in zero mass: Pinocchio accepts them) give one
    warning naming the links and are kept (``Model.unphysical_ok``). ``strict=True``
    turns both warnings into a ModelError.
    Constant frames are written with frozen locked joints (the imported model has
    ``freeze_locked=True``): a joint origin ``xyz rpy`` becomes the body anchor (first
    joint of a body) or frozen ``T1 T2 T3`` joints (``<joint>__ox/oy/oz``), and frozen
    ``R3(yaw) R2(pitch) R1(roll)`` joints (``<joint>__yaw/pitch/roll``; URDF's
    ``R = Rz(yaw) Ry(pitch) Rx(roll)``). Axes: ``+e_k`` maps to ``R_k``/``T_k``; a
    negative axis ``-e_k`` keeps the URDF coordinate and sign through an intermediate
    frame: frozen ``R_m(pi)``, the joint ``R_k``/``T_k``, frozen ``R_m(-pi)`` with
    ``m = k+1 mod 3`` (``<joint>__flip``/``__unflip``), since
    ``Rm(pi) Rk(q) Rm(pi)^T = Rot(-e_k, q)``; any other unit axis ``a`` uses frozen
    ``R3(phi) R2(theta)`` before and ``R2(-theta) R3(-phi)`` after an ``R3``/``T3`` joint,
    with ``theta = acos(a_z)``, ``phi = atan2(a_y, a_x)`` (``<joint>__ax*``).
    Link ``<inertial>`` origins (``xyz rpy``) give the CoM and rotate the tensor into the
    link frame. A massless link with one child joint and no points is merged into its
    child's body (so our own exports come back with the same bodies); a massless leaf on a
    ``fixed`` joint becomes a named Point (with a massless body if its frame is rotated).
    A massless root link is the ground; a root with mass is a body welded to the ground.
    ``<dynamics damping/friction>`` is ignored with one warning naming the joints;
    geometry, limits and transmissions are ignored. :func:`import_urdf` also returns an
    :class:`ImportReport` of what was imported, renamed and ignored
    (``python -m mbs.urdf check FILE`` prints it).

MJCF (:func:`write_mjcf`)
    MuJoCo bodies carry several joints, so each Model body is one MJCF body holding its
    chain: constant transforms between joints are absorbed by conjugation (a joint after
    constant C moves about axis ``R_C e`` through point ``p_C``), the MJCF body frame
    being our body frame times the inverse of the chain's constants; inertia, children
    and sites are expressed in it. No massless intermediate bodies are needed.

CLI: ``python -m mbs.urdf export NAME -o FILE`` / ``python -m mbs.urdf import FILE --name
NAME -o model.json`` / ``python -m mbs.urdf check FILE`` (``--help``).
"""
from __future__ import annotations

import argparse
import math
import re
import sys
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .model import GROUND, Joint, Model, ModelError

WIDE_LIMIT = 1e6
_TOL = 1e-12
MIMIC_MODES = ("coupled", "independent")
RESERVED_NAMES = (GROUND,)


# ---- small rigid-transform helpers -------------------------------------------------
def _rot(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rpy_to_matrix(rpy) -> np.ndarray:
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = (float(v) for v in rpy)
    return _rot(2, y) @ _rot(1, p) @ _rot(0, r)


def matrix_to_rpy(R) -> np.ndarray:
    """Inverse of :func:`rpy_to_matrix` (roll set to 0 at gimbal lock)."""
    R = np.asarray(R, float)
    cp = math.hypot(R[0, 0], R[1, 0])
    pitch = math.atan2(-R[2, 0], cp)
    if cp > 1e-12:
        roll = math.atan2(R[2, 1], R[2, 2])
        yaw = math.atan2(R[1, 0], R[0, 0])
    else:
        roll = 0.0
        yaw = math.atan2(-R[0, 1], R[1, 1])
    return np.array([roll, pitch, yaw])


def matrix_to_quat(R) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix."""
    R = np.asarray(R, float)
    tr = np.trace(R)
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(max(0.0, 1.0 + R[i, i] - R[j, j] - R[k, k]))
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def _elementary(jtype: str, value: float):
    """(R, p) of an elementary joint at `value`."""
    axis = int(jtype[1]) - 1
    if jtype[0] == "R":
        return _rot(axis, value), np.zeros(3)
    p = np.zeros(3)
    p[axis] = value
    return np.eye(3), p


def _compose(a, b):
    (Ra, pa), (Rb, pb) = a, b
    return Ra @ Rb, pa + Ra @ pb


def _is_identity(T) -> bool:
    R, p = T
    return bool(np.allclose(R, np.eye(3), rtol=0, atol=1e-15) and np.all(p == 0.0))


def _fmt(values) -> str:
    return " ".join(repr(float(v)) if float(v) != 0.0 else "0" for v in np.ravel(values))


class _Names:
    """Unique names in one namespace (suffix _1, _2, ... on collision)."""

    def __init__(self, taken=()):
        self.taken = set(taken)

    def __call__(self, name: str) -> str:
        out, k = name, 0
        while out in self.taken:
            k += 1
            out = f"{name}_{k}"
        self.taken.add(out)
        return out


# ---- export ------------------------------------------------------------------------
def _origin(parent, T):
    R, p = T
    el = ET.SubElement(parent, "origin")
    el.set("xyz", _fmt(p))
    el.set("rpy", _fmt(matrix_to_rpy(R)))
    return el


def _inertial(link, mass, com, inertia):
    el = ET.SubElement(link, "inertial")
    o = ET.SubElement(el, "origin")
    o.set("xyz", _fmt(com))
    o.set("rpy", "0 0 0")
    ET.SubElement(el, "mass").set("value", repr(float(mass)))
    I = np.asarray(inertia, float)
    ine = ET.SubElement(el, "inertia")
    for key, (i, k) in (("ixx", (0, 0)), ("ixy", (0, 1)), ("ixz", (0, 2)),
                        ("iyy", (1, 1)), ("iyz", (1, 2)), ("izz", (2, 2))):
        ine.set(key, repr(float(I[i, k])))


def _indent(elem, level=0):
    pad = "\n" + "  " * level
    if len(elem):
        if not (elem.text or "").strip():
            elem.text = pad + "  "
        for child in elem:
            _indent(child, level + 1)
        if not (child.tail or "").strip():
            child.tail = pad
    if level and not (elem.tail or "").strip():
        elem.tail = pad


def write_urdf(model: Model, path=None, points: bool = True, tiny_mass: float = 0.0,
               root: str = "world") -> str:
    """URDF text of `model` (written to `path` unless None). See the module docstring.

    tiny_mass > 0 gives every massless link that mass and an inertia tiny_mass * 1e-2 * I
    (for tools that reject massless moving links; it perturbs the dynamics).
    """
    model.validate()
    robot = ET.Element("robot", name=model.name)
    ext = ET.SubElement(robot, "mbs_model", name=model.name, gravity=_fmt(model.gravity),
                        freeze_locked=str(bool(model.freeze_locked)).lower())
    for j in model.coordinates():   # what URDF cannot say: nature and initial values
        if j.nature != "independent" or j.q0 != 0.0 or j.qd0 != 0.0:
            ET.SubElement(ext, "coordinate", name=j.name, nature=j.nature, q0=repr(float(j.q0)),
                          qd0=repr(float(j.qd0)))
    link_names = _Names([b.name for b in model.bodies] + [p.name for p in model.points])
    joint_names = _Names(j.name for b in model.bodies for j in b.joints)
    root = link_names(root)
    link_of = {GROUND: root}
    links, joints = [], []

    def new_link(name, mass=0.0, com=None, inertia=None):
        el = ET.Element("link", name=name)
        if inertia is not None:   # a Model body: always an <inertial>, even if massless
            if mass == 0.0 and tiny_mass > 0:
                mass, com, inertia = tiny_mass, np.zeros(3), tiny_mass * 1e-2 * np.eye(3)
            _inertial(el, mass, com, inertia)
        elif tiny_mass > 0:
            _inertial(el, tiny_mass, np.zeros(3), tiny_mass * 1e-2 * np.eye(3))
        links.append(el)
        return name

    def new_joint(name, jtype, parent, child, T, axis=None):
        el = ET.Element("joint", name=name, type=jtype)
        _origin(el, T)
        ET.SubElement(el, "parent", link=parent)
        ET.SubElement(el, "child", link=child)
        if axis is not None:
            e = np.zeros(3)
            e[axis] = 1.0
            ET.SubElement(el, "axis", xyz=_fmt(e))
            ET.SubElement(el, "limit", lower=repr(-WIDE_LIMIT), upper=repr(WIDE_LIMIT),
                          effort=repr(WIDE_LIMIT), velocity=repr(WIDE_LIMIT))
        joints.append(el)

    links.append(ET.Element("link", name=root))   # massless root = the ground (never tiny_mass)
    for b in model.ordered_bodies():
        current = link_of[b.parent]
        T = (np.eye(3), b.anchor.copy())            # constant transform before the next joint
        moving = [k for k, j in enumerate(b.joints) if not model.is_frozen(j)]
        last = moving[-1] if moving else -1
        trailing = (np.eye(3), np.zeros(3))          # frozen joints after the last moving one
        for j in b.joints[last + 1:]:
            trailing = _compose(trailing, _elementary(j.type, j.q0))
        for k, j in enumerate(b.joints[:last + 1]):
            if model.is_frozen(j):
                T = _compose(T, _elementary(j.type, j.q0))
                continue
            if k == last and _is_identity(trailing):
                child = b.name
                new_link(child, b.mass, b.com, b.inertia)
            else:
                child = new_link(link_names(f"{b.name}__{j.name}"))
            new_joint(j.name, "revolute" if j.is_rotation else "prismatic", current, child, T, j.axis)
            current, T = child, (np.eye(3), np.zeros(3))
        if current != b.name:
            new_link(b.name, b.mass, b.com, b.inertia)
            new_joint(joint_names(f"{b.name}__fixed"), "fixed", current, b.name,
                      _compose(T, trailing))
        link_of[b.name] = b.name
    if points:
        bodies = {b.name for b in model.bodies}
        for p in model.points:
            pl = new_link(link_names(f"{p.name}__point") if p.name in bodies else p.name)
            new_joint(joint_names(f"{p.name}__fixed"), "fixed", link_of[p.body], pl,
                      (np.eye(3), p.position))
    robot.extend(links)
    robot.extend(joints)
    _indent(robot)
    text = ('<?xml version="1.0"?>\n'
            f"<!-- Written by mbs.urdf.write_urdf from model '{model.name}': one URDF joint per "
            "coordinate, massless intermediate links. -->\n" + ET.tostring(robot, encoding="unicode") + "\n")
    if path is not None:
        Path(path).write_text(text)
    return text


# ---- MJCF export -------------------------------------------------------------------
def write_mjcf(model: Model, path=None, timestep: float = 5e-4, integrator: str = "RK4",
               sites: bool = True, tiny_mass: float = 1e-9) -> str:
    """MuJoCo MJCF text of `model`: one MJCF body per Model body carrying its joint chain.

    A massless body with exactly one child body and no points is merged into its child
    (MuJoCo rejects massless moving bodies); a massless moving body that cannot be merged
    gets `tiny_mass` (and inertia tiny_mass * 1e-2 * I), which perturbs the dynamics.
    No geoms (no contacts), no damping/armature/limits; `timestep`, `integrator` and the
    gravity go to <option>. Joint and site names are ours; MuJoCo numbers joints in
    depth-first body order (map by name).
    """
    model.validate()
    mj = ET.Element("mujoco", model=model.name)
    ET.SubElement(mj, "compiler", angle="radian", inertiafromgeom="false", autolimits="true")
    opt = ET.SubElement(mj, "option", timestep=repr(float(timestep)), integrator=integrator,
                        gravity=_fmt(model.gravity))
    ET.SubElement(opt, "flag", contact="disable")
    world = ET.SubElement(mj, "worldbody")
    ident = (np.eye(3), np.zeros(3))
    pts = {}
    for p in model.points:
        pts.setdefault(p.body, []).append(p)
    # chains as op lists: ("const", (R, p)) or ("joint", Joint)
    ordered = model.ordered_bodies()
    ops = {b.name: [("const", (np.eye(3), b.anchor))]
           + [("const", _elementary(j.type, j.q0)) if model.is_frozen(j) else ("joint", j)
              for j in b.joints] for b in ordered}
    parent = {b.name: b.parent for b in ordered}
    body = {b.name: b for b in ordered}
    children = {}
    for b in ordered:
        children.setdefault(b.parent, []).append(b.name)
    for b in ordered:   # merge massless single-child bodies into their child
        kids = children.get(b.name, [])
        if b.mass == 0.0 and not np.any(b.inertia) and len(kids) == 1 and b.name not in pts:
            kid = kids[0]
            ops[kid] = ops.pop(b.name) + ops[kid]
            parent[kid] = parent[b.name]
            siblings = children[parent[b.name]]
            siblings[siblings.index(b.name)] = kid
            del children[b.name]

    def add_sites(el, bname, C):
        if not sites:
            return
        for p in pts.get(bname, []):
            Rs, ps = _compose(C, (np.eye(3), p.position))
            ET.SubElement(el, "site", name=p.name, pos=_fmt(ps), quat=_fmt(matrix_to_quat(Rs)))

    def add(parent_el, name, Cp):
        chain = list(ops[name])
        A = Cp          # constants before the first joint: the MJCF body pose
        while chain and chain[0][0] == "const":
            A = _compose(A, chain.pop(0)[1])
        el = ET.SubElement(parent_el, "body", name=name, pos=_fmt(A[1]),
                           quat=_fmt(matrix_to_quat(A[0])))
        C = ident       # constants since the body pose: joints move about R_C e through p_C
        for kind, item in chain:
            if kind == "const":
                C = _compose(C, item)
                continue
            e = np.zeros(3)
            e[item.axis] = 1.0
            ET.SubElement(el, "joint", name=item.name, type="hinge" if item.is_rotation else "slide",
                          pos=_fmt(C[1]), axis=_fmt(C[0] @ e), limited="false")
        b = body[name]
        Rc, pc = C
        mass, com, inertia = b.mass, b.com, b.inertia
        if mass == 0.0 and not np.any(inertia) and any(k == "joint" for k, _ in chain):
            mass, com, inertia = tiny_mass, np.zeros(3), tiny_mass * 1e-2 * np.eye(3)
        if mass > 0.0 or np.any(inertia):
            I = Rc @ inertia @ Rc.T
            ET.SubElement(el, "inertial", pos=_fmt(pc + Rc @ com), mass=repr(float(mass)),
                          fullinertia=_fmt([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]))
        add_sites(el, name, C)
        for c in children.get(name, []):
            add(el, c, C)

    add_sites(world, GROUND, ident)
    for name in children.get(GROUND, []):
        add(world, name, ident)
    _indent(mj)
    text = ET.tostring(mj, encoding="unicode") + "\n"
    if path is not None:
        Path(path).write_text(text)
    return text


# ---- import ------------------------------------------------------------------------
def _floats(text, n, what, default=None):
    if text is None:
        if default is None:
            raise ModelError(f"{what}: missing")
        return np.array(default, float)
    try:
        vals = np.array([float(v) for v in text.split()], float)
    except ValueError:
        raise ModelError(f"{what}: not numbers: '{text}'") from None
    if vals.size != n:
        raise ModelError(f"{what}: expected {n} numbers, got '{text}'")
    return vals


def _parse_origin(el, what):
    o = el.find("origin")
    if o is None:
        return np.zeros(3), np.zeros(3)
    return (_floats(o.get("xyz"), 3, f"{what} origin xyz", (0, 0, 0)),
            _floats(o.get("rpy"), 3, f"{what} origin rpy", (0, 0, 0)))


def _parse_link(el):
    name = el.get("name")
    inertial = el.find("inertial")
    if inertial is None:
        return name, None, np.zeros(3), np.zeros((3, 3))
    xyz, rpy = _parse_origin(inertial, f"link '{name}' inertial")
    m = inertial.find("mass")
    mass = float(m.get("value")) if m is not None and m.get("value") is not None else 0.0
    I = np.zeros((3, 3))
    ine = inertial.find("inertia")
    if ine is not None:
        v = {k: float(ine.get(k, 0.0)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        I = np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]],
                      [v["ixz"], v["iyz"], v["izz"]]])
    if np.any(rpy != 0):
        R = rpy_to_matrix(rpy)
        I = R @ I @ R.T
        I = 0.5 * (I + I.T)
    return name, mass, xyz, I


class _Urdf:
    def __init__(self, root, source):
        self.source = source
        if root.tag != "robot":
            raise ModelError(f"{source}: root element is <{root.tag}>, expected <robot>")
        self.robot_name = root.get("name") or "robot"
        self.links = {}
        for el in root.findall("link"):
            name, mass, com, I = _parse_link(el)
            if not name:
                raise ModelError(f"{source}: a <link> has no name")
            if name in self.links:
                raise ModelError(f"{source}: duplicate link '{name}'")
            self.links[name] = (mass, com, I)
        link_names = _Names(self.links)
        self.renamed = {ln: link_names(f"{ln}_link") for ln in self.links if ln in RESERVED_NAMES}
        self.links = {self.renamed.get(ln, ln): v for ln, v in self.links.items()}
        self.damped = []   # joints whose <dynamics damping/friction> is ignored
        self.joints = []
        seen = set()
        for el in root.findall("joint"):
            name = el.get("name")
            if not name:
                raise ModelError(f"{source}: a <joint> has no name")
            if name in seen:
                raise ModelError(f"{source}: duplicate joint '{name}'")
            seen.add(name)
            self.joints.append(self._parse_joint(el, name))
        self.gravity = None
        self.coordinates = {}
        ext = root.find("mbs_model")
        if ext is not None and ext.get("gravity"):
            self.gravity = _floats(ext.get("gravity"), 3, "mbs_model gravity")
        if ext is not None:
            for c in ext.findall("coordinate"):
                try:
                    self.coordinates[c.get("name")] = dict(
                        nature=c.get("nature", "independent"), q0=float(c.get("q0", 0.0)),
                        qd0=float(c.get("qd0", 0.0)))
                except ValueError:
                    raise ModelError(f"{source}: mbs_model coordinate '{c.get('name')}': bad number") from None

    def _parse_joint(self, el, name):
        src = self.source
        jtype = el.get("type")
        what = f"{src}: joint '{name}'"
        mimic = el.find("mimic")
        if mimic is not None:
            if not mimic.get("joint"):
                raise ModelError(f"{what}: <mimic> needs joint=...")
            try:
                mimic = (mimic.get("joint"), float(mimic.get("multiplier", 1.0)),
                         float(mimic.get("offset", 0.0)))
            except ValueError:
                raise ModelError(f"{what}: <mimic> multiplier/offset: not numbers") from None
        if jtype in ("floating", "planar"):
            pass
        elif jtype not in ("revolute", "continuous", "prismatic", "fixed"):
            raise ModelError(f"{what}: unsupported joint type '{jtype}' "
                             "(supported: revolute, continuous, prismatic, fixed)")
        parent, child = el.find("parent"), el.find("child")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise ModelError(f"{what}: needs <parent link=...> and <child link=...>")
        parent, child = (self.renamed.get(e.get("link"), e.get("link")) for e in (parent, child))
        for ln in (parent, child):
            if ln not in self.links:
                raise ModelError(f"{what}: unknown link '{ln}'")
        if parent == child:
            raise ModelError(f"{what}: parent and child are the same link '{parent}'")
        xyz, rpy = _parse_origin(el, what)
        ax = el.find("axis")
        axis = _floats(ax.get("xyz") if ax is not None else None, 3, f"{what} axis", (1, 0, 0))
        if jtype in ("revolute", "continuous", "prismatic"):
            n = float(np.linalg.norm(axis))
            if not n > 0 or not np.isfinite(n):
                raise ModelError(f"{what}: axis {axis} has zero length")
            axis = axis / n
        dyn = el.find("dynamics")
        if dyn is not None and any(float(dyn.get(k, 0) or 0) != 0 for k in ("damping", "friction")):
            self.damped.append(name)
        return dict(name=name, type=jtype, parent=parent, child=child, xyz=xyz, rpy=rpy, axis=axis,
                    mimic=mimic)


@dataclass
class ImportReport:
    """What :func:`import_urdf` did with a URDF file: imported, renamed, ignored."""
    source: str
    robot: str
    model: str = ""
    mimic_mode: str = "coupled"
    links: int = 0
    joint_types: dict = field(default_factory=dict)    # URDF joint type -> count
    bodies: int = 0
    coordinates: int = 0
    points: int = 0
    merged: list = field(default_factory=list)          # massless links folded into a chain
    renamed: dict = field(default_factory=dict)         # link name -> new name
    mimic: list = field(default_factory=list)           # (joint, master, multiplier, offset)
    damped: list = field(default_factory=list)          # joints with ignored <dynamics>
    unphysical: dict = field(default_factory=dict)      # body -> what is physically wrong
    dropped_mimic: list = field(default_factory=list)   # (joint, why) mimic tags not applied
    ignored: dict = field(default_factory=dict)         # element tag -> count (geometry, ...)

    def lines(self) -> list:
        """Human-readable summary, one item per line."""
        types = ", ".join(f"{n} {t}" for t, n in sorted(self.joint_types.items()))
        out = [f"{self.source}: robot '{self.robot}' -> model '{self.model}'",
               f"  imported: {self.links} links, {sum(self.joint_types.values())} joints ({types})",
               f"  model: {self.bodies} bodies, {self.coordinates} coordinates, {self.points} points"
               + (f", {len(self.merged)} massless links merged into joint chains" if self.merged else "")]
        if self.mimic:
            how = ("coupled: the mimic joints stay coordinates, each held by a coupling "
                   "constraint <joint>__mimic as a dependent coordinate"
                   if self.mimic_mode == "coupled" else
                   "independent: couplings dropped, the mimic joints are free coordinates "
                   "(Pinocchio's default)")
            out.append(f"  mimic joints: {len(self.mimic)}, {how}")
            out += [f"    {j} = {r:g} * {m} + {o:g}" for j, m, r, o in self.mimic]
        else:
            out.append("  mimic joints: none")
        for jn, why in self.dropped_mimic:
            out.append(f"  ignored <mimic> of joint '{jn}': {why}")
        for old, new in self.renamed.items():
            out.append(f"  renamed: link '{old}' -> '{new}' (reserved name)")
        if self.unphysical:
            out.append(f"  physically invalid links kept as written: {len(self.unphysical)}")
            out += [f"    {b}: {why}" for b, why in self.unphysical.items()]
        if self.damped:
            out.append(f"  ignored <dynamics damping/friction> of {len(self.damped)} joints: "
                       + ", ".join(self.damped))
        if self.ignored:
            out.append("  ignored elements: " + ", ".join(f"{n} <{t}>" for t, n in sorted(self.ignored.items())))
        return out


IGNORED_ELEMENTS = ("visual", "collision", "limit", "safety_controller", "calibration",
                    "transmission", "gazebo", "material")


def _ignored_elements(root) -> dict:
    counts = {}
    for tag in IGNORED_ELEMENTS:
        n = sum(1 for _ in root.iter(tag))
        if n:
            counts[tag] = n
    return counts


def read_urdf(path, name=None, floating: str = "error", points: bool = True,
              merge_massless: bool = True, mimic: str = "coupled", strict: bool = False) -> Model:
    """Import a URDF file (or a string starting with '<') as a Model. See the module docstring.

    name: model name (default: the robot's name, made an identifier). floating: 'error'
    (default) or 'elementary' (a floating joint becomes T1 T2 T3 R3 R2 R1). points: turn
    massless leaf links on fixed joints into Points. merge_massless: fold massless links
    with one child joint into the child body's joint chain. mimic: 'coupled' (a coupling
    constraint per mimic joint) or 'independent' (mimic tags dropped, as Pinocchio does).
    strict: physically invalid inertias raise ModelError instead of one warning.
    """
    return import_urdf(path, name, floating, points, merge_massless, mimic, strict)[0]


def import_urdf(path, name=None, floating: str = "error", points: bool = True,
                merge_massless: bool = True, mimic: str = "coupled", strict: bool = False):
    """(Model, ImportReport) of a URDF file; arguments as :func:`read_urdf`."""
    text = str(path)
    if text.lstrip().startswith("<"):
        source, data = "<urdf string>", text
    else:
        source = str(path)
        try:
            data = Path(path).read_text()
        except OSError as exc:
            raise ModelError(f"{path}: cannot read ({exc})") from exc
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise ModelError(f"{source}: not valid XML ({exc})") from exc
    u = _Urdf(root, source)
    mname = name or re.sub(r"\W", "_", u.robot_name)
    if floating not in ("error", "elementary"):
        raise ModelError(f"floating must be 'error' or 'elementary', not '{floating}'")
    if mimic not in MIMIC_MODES:
        raise ModelError(f"mimic must be one of {', '.join(MIMIC_MODES)}, not '{mimic}'")
    report = ImportReport(source, u.robot_name, mname, mimic, links=len(u.links),
                          renamed=dict(u.renamed), damped=list(u.damped),
                          ignored=_ignored_elements(root))
    for j in u.joints:
        report.joint_types[j["type"]] = report.joint_types.get(j["type"], 0) + 1

    # tree structure
    incoming, outgoing = {}, {}
    for j in u.joints:
        if j["child"] in incoming:
            raise ModelError(f"{source}: link '{j['child']}' has two parent joints "
                             f"('{incoming[j['child']]['name']}', '{j['name']}'): URDF must be a tree")
        incoming[j["child"]] = j
        outgoing.setdefault(j["parent"], []).append(j)
    roots = [ln for ln in u.links if ln not in incoming]
    if len(roots) != 1:
        raise ModelError(f"{source}: expected exactly one root link, found "
                         f"{len(roots)}: {', '.join(roots) or '(none: the joints form a loop)'}")
    root_link = roots[0]
    reach, stack = set(), [root_link]
    while stack:
        ln = stack.pop()
        reach.add(ln)
        stack += [j["child"] for j in outgoing.get(ln, [])]
    if len(reach) != len(u.links):
        loose = sorted(set(u.links) - reach)
        raise ModelError(f"{source}: links not connected to root '{root_link}' (a loop?): "
                         f"{', '.join(loose)}")

    def massless(ln):
        """No <inertial> element (a link with an explicit zero mass is kept as a body)."""
        return u.links[ln][0] is None

    # massless leaves on fixed joints -> points
    point_joints = set()
    if points:
        for j in u.joints:
            if (j["type"] == "fixed" and massless(j["child"]) and not outgoing.get(j["child"])):
                point_joints.add(j["name"])
    has_points = {j["parent"] for j in u.joints if j["name"] in point_joints}
    real_out = {ln: [j for j in js if j["name"] not in point_joints] for ln, js in outgoing.items()}

    def merged(ln):
        return (merge_massless and ln != root_link and massless(ln) and ln not in has_points
                and len(real_out.get(ln, [])) == 1)

    ground_root = massless(root_link)
    body_of = {root_link: GROUND if ground_root else root_link}
    taken = _Names(j["name"] for j in u.joints)
    model = Model(mname, freeze_locked=True)
    if u.gravity is not None:
        model.gravity = u.gravity
    if not ground_root:
        mass, com, I = u.links[root_link]
        model.add_body(root_link, GROUND, [], mass=mass or 0.0, com=com, inertia=I)

    def chain_joints(j, first):
        """Elementary joints for URDF joint j (its origin, then its motion)."""
        out = []
        jn = j["name"]

        def frozen(suffix, jtype, value):
            if value != 0.0:
                out.append(Joint(taken(f"{jn}__{suffix}"), jtype, nature="locked", q0=float(value)))

        if not first:
            for k, suffix in enumerate(("ox", "oy", "oz")):
                frozen(suffix, f"T{k + 1}", j["xyz"][k])
        r, p, y = j["rpy"]
        frozen("yaw", "R3", y)
        frozen("pitch", "R2", p)
        frozen("roll", "R1", r)
        t = j["type"]
        if t == "fixed":
            return out
        if t in ("floating", "planar"):
            if floating != "elementary" or t == "planar":
                raise ModelError(f"{source}: joint '{jn}': unsupported joint type '{t}' (its "
                                 "coordinates differ between tools; write it as prismatic + revolute "
                                 "joints through massless links" +
                                 (", or read with floating='elementary'" if t == "floating" else "") + ")")
            for suffix, jt in (("x", "T1"), ("y", "T2"), ("z", "T3"),
                               ("yaw", "R3"), ("pitch", "R2"), ("roll", "R1")):
                out.append(Joint(taken(f"{jn}_{suffix}"), jt))
            return out
        rot = t in ("revolute", "continuous")
        a = j["axis"]
        k = int(np.argmax(np.abs(a)))
        if abs(abs(a[k]) - 1.0) < _TOL and np.sum(np.abs(a)) - abs(a[k]) < _TOL:
            if a[k] > 0:
                out.append(Joint(jn, ("R" if rot else "T") + str(k + 1)))
            else:
                m = (k + 1) % 3
                out.append(Joint(taken(f"{jn}__flip"), f"R{m + 1}", nature="locked", q0=math.pi))
                out.append(Joint(jn, ("R" if rot else "T") + str(k + 1)))
                out.append(Joint(taken(f"{jn}__unflip"), f"R{m + 1}", nature="locked", q0=-math.pi))
            return out
        theta = math.acos(max(-1.0, min(1.0, float(a[2]))))
        phi = math.atan2(float(a[1]), float(a[0]))
        frozen("ax_phi", "R3", phi)
        frozen("ax_theta", "R2", theta)
        out.append(Joint(jn, "R3" if rot else "T3"))
        frozen("ax_untheta", "R2", -theta)
        frozen("ax_unphi", "R3", -phi)
        return out

    pending = {}   # merged link -> (body, anchor, joints so far) at the end of that link

    def resolve(ln):
        """Body (or ground) that link ln belongs to, creating bodies on the way."""
        if ln in body_of:
            return body_of[ln]
        j = incoming[ln]
        parent_body, anchor, chain = start_chain(j["parent"])
        chain = chain + chain_joints(j, first=anchor is None)
        anchor = j["xyz"] if anchor is None else anchor
        if merged(ln):
            pending[ln] = (parent_body, anchor, chain)
            report.merged.append(ln)
            return None
        mass, com, I = u.links[ln]
        model.add_body(ln, parent_body, chain, anchor=anchor, mass=mass or 0.0, com=com, inertia=I)
        body_of[ln] = ln
        return ln

    def start_chain(ln):
        """(body, anchor or None, joints) at the end of link ln (merged links carry on)."""
        if ln in pending:
            return pending[ln]
        b = resolve(ln)
        if b is None:
            return pending[ln]
        return b, None, []

    for j in u.joints:
        if j["name"] in point_joints:
            continue
        resolve(j["child"])
    for j in u.joints:
        if j["name"] not in point_joints:
            continue
        owner = start_chain(j["parent"])
        body, anchor, chain = owner
        if chain or anchor is not None:   # cannot happen: links with points are not merged
            raise ModelError(f"{source}: point link '{j['child']}' on a merged link")
        if np.any(j["rpy"] != 0):
            jn = j["name"]
            rj = [Joint(taken(f"{jn}__{s}"), t, nature="locked", q0=float(v))
                  for s, t, v in (("yaw", "R3", j["rpy"][2]), ("pitch", "R2", j["rpy"][1]),
                                  ("roll", "R1", j["rpy"][0])) if v != 0.0]
            model.add_body(j["child"], body, rj, anchor=j["xyz"])
            model.add_point(j["child"], j["child"], (0, 0, 0))
        else:
            model.add_point(j["child"], body, j["xyz"])
    for b in model.bodies:   # natures and initial values kept by write_urdf
        for j in b.joints:
            if j.name in u.coordinates and j.nature != "locked":
                c = u.coordinates[j.name]
                # a locked coordinate of a model without freeze_locked stays a coordinate:
                # 'independent' here, as the imported model freezes its locked joints
                j.nature = "independent" if c["nature"] == "locked" else c["nature"]
                j.q0, j.qd0 = c["q0"], c["qd0"]
    _add_mimic(model, u, report, strict)
    _check_physical(model, report, strict)
    if report.renamed:
        warnings.warn(f"{source}: reserved link names renamed: "
                      + ", ".join(f"'{a}' -> '{b}'" for a, b in report.renamed.items()))
    if report.damped:
        warnings.warn(f"{source}: <dynamics damping/friction> ignored (the Model has none) on "
                      f"{len(report.damped)} joints: {', '.join(report.damped)}")
    try:
        model.validate()
    except ModelError as exc:
        raise ModelError(f"{source}: imported model is invalid: {exc}") from exc
    report.bodies, report.points = len(model.bodies), len(model.points)
    report.coordinates = len(model.coordinates())
    return model, report


def _add_mimic(model: Model, u: "_Urdf", report: ImportReport, strict: bool):
    """Record the mimic joints; with report.mimic_mode 'coupled' add their couplings.

    URDF: q_joint = multiplier * q_master + offset. The coupled joint starts on the
    coupling (q0 = multiplier * q0_master + offset, qd0 likewise). A mimic tag on a fixed
    joint, or naming no moving joint, is dropped with one warning (ModelError if strict):
    urdfdom ignores the first, Pinocchio's mimic=True refuses the second.
    """
    coords = {j.name: j for j in model.coordinates()}
    for j in u.joints:
        if j["mimic"] is None:
            continue
        master, ratio, offset = j["mimic"]
        if j["name"] not in coords:
            report.dropped_mimic.append((j["name"], f"a {j['type']} joint (no coordinate)"))
            continue
        if master not in coords:
            report.dropped_mimic.append((j["name"], f"mimics '{master}', not a moving joint"))
            continue
        report.mimic.append((j["name"], master, ratio, offset))
        if report.mimic_mode == "coupled":
            follower, lead = coords[j["name"]], coords[master]
            follower.q0 = ratio * lead.q0 + offset
            follower.qd0 = ratio * lead.qd0
            model.add_coupling(f"{j['name']}__mimic", j["name"], master, ratio, offset)
    if report.dropped_mimic:
        listing = "; ".join(f"'{jn}' {why}" for jn, why in report.dropped_mimic)
        if strict:
            raise ModelError(f"{u.source}: <mimic> tags that cannot apply (strict): {listing}")
        warnings.warn(f"{u.source}: {len(report.dropped_mimic)} <mimic> tags dropped (the "
                      f"joints stay as they are): {listing}")


def _check_physical(model: Model, report: ImportReport, strict: bool):
    """Physically invalid bodies: one warning naming the links (ModelError if strict)."""
    problems = model.physical_problems()
    if not problems:
        return
    listing = "; ".join(f"'{b}' {why}" for b, why in problems.items())
    if strict:
        raise ModelError(f"{report.source}: physically invalid links (strict): {listing}")
    report.unphysical = problems
    model.unphysical_ok = sorted(problems)
    warnings.warn(f"{report.source}: {len(problems)} links are physically invalid, kept as "
                  f"written (as Pinocchio does; strict=True/--strict to refuse): {listing}")


# ---- CLI ---------------------------------------------------------------------------
def add_import_options(parser):
    """The read_urdf options on an argparse parser (also used by mbs.generate --urdf)."""
    parser.add_argument("--floating", choices=("error", "elementary"), default="error",
                        help="floating joints: error (default) or T1 T2 T3 R3 R2 R1")
    parser.add_argument("--mimic", choices=MIMIC_MODES, default="coupled",
                        help="<mimic> joints: coupled (default: a coupling constraint each, "
                        "dependent coordinates) or independent (free coordinates, as Pinocchio)")
    parser.add_argument("--strict", action="store_true",
                        help="refuse physically invalid inertias and mimic tags that cannot apply")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m mbs.urdf",
                                 description="URDF export/import of mbs Models.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    ex = sub.add_parser("export", help="write a registered model (or a Model JSON) as URDF/MJCF")
    ex.add_argument("name", help="registered model name (pyproject [tool.mbs.models]) or a .json Model file")
    ex.add_argument("-o", "--output", required=True, metavar="FILE", help="output file")
    ex.add_argument("--format", choices=("urdf", "mjcf"), default="urdf")
    ex.add_argument("--no-points", action="store_true", help="URDF: do not write points as links")
    ex.add_argument("--tiny-mass", type=float, default=0.0,
                    help="URDF: mass given to massless links (default 0: none)")
    im = sub.add_parser("import", help="read a URDF file and save it as a Model JSON")
    im.add_argument("file", help="URDF file")
    im.add_argument("--name", help="model name (default: the robot name)")
    im.add_argument("-o", "--output", required=True, metavar="FILE", help="Model JSON to write")
    add_import_options(im)
    ck = sub.add_parser("check", help="import a URDF file and print what was imported, "
                        "renamed and ignored (writes nothing)",
                        description="Import a URDF file and print what was imported, renamed "
                        "and ignored; exit 2 if it cannot be imported.")
    ck.add_argument("file", help="URDF file")
    ck.add_argument("--name", help="model name (default: the robot name)")
    add_import_options(ck)
    args = ap.parse_args(argv)
    try:
        if args.cmd == "export":
            if args.name.endswith(".json"):
                model = Model.load(args.name)
            else:
                from .loader import build_registered
                model = build_registered(args.name)
            if args.format == "urdf":
                write_urdf(model, args.output, points=not args.no_points, tiny_mass=args.tiny_mass)
            else:
                write_mjcf(model, args.output)
            print(f"{model.name}: {len(model.coordinates())} coordinates -> {args.output}")
        else:
            with warnings.catch_warnings():   # the report says it all, once
                warnings.simplefilter("ignore")
                model, report = import_urdf(args.file, name=args.name, floating=args.floating,
                                            mimic=args.mimic, strict=args.strict)
            print("\n".join(report.lines()))
            if args.cmd == "import":
                model.save(args.output)
                print(f"-> {args.output}")
    except ModelError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
