"""Constant description of a tree-structured multibody system (Robotran's .mbs in Python).

A :class:`Model` holds bodies, each hung from its parent (or the ground) through a
chain of elementary joints ``T1 T2 T3 R1 R2 R3`` (translations along / rotations about
the x, y, z axes of the preceding frame, Robotran's convention), starting at an anchor
point given in the parent body frame. The body frame is the frame after the last
joint of its chain. Named points live on bodies (or on the ground), links join two
points, and constraints close loops or couple coordinates.

Units are SI: m, kg, kg m^2, rad. Indices are 0-based (Robotran is 1-based).

This module only describes and validates; :mod:`mbs.symbolic` turns a Model into
equations, :mod:`mbs.data` holds run data.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

JOINT_TYPES = ("T1", "T2", "T3", "R1", "R2", "R3")
JOINT_NATURES = ("independent", "locked", "driven")
GROUND = "ground"
CONSTRAINT_KINDS = ("distance", "fixed", "coupling")
# Inertia checks are relative: a principal moment (or a + b - c) may be negative by
# INERTIA_RTOL times the body's largest principal moment, plus INERTIA_MODEL_RTOL times the
# largest principal moment in the model (for near-zero tensors such as iCub's 1e-20 ones).
# URDF files print inertias with a few significant digits, so a flat disc (a + b = c
# exactly) can come out a relative 1e-7 short.
INERTIA_RTOL = 1e-6
INERTIA_MODEL_RTOL = 1e-12


class ModelError(ValueError):
    """An invalid model description. The message names the offending item."""


def check_model_name(name) -> str:
    """A model name is a Python identifier: it names the generated package and its
    folder, so it may not be a path ('..', 'a/b') or hold spaces or dots."""
    if not isinstance(name, str) or not name.isidentifier() or name.startswith("__"):
        raise ModelError(f"model name {name!r} must be a Python identifier (letters, digits, "
                         "underscores; not starting with a digit or '__'): it names the "
                         "generated package and folder")
    return name


def _vec(value, n, what):
    arr = np.array(value, dtype=float).reshape(-1)
    if arr.size != n:
        raise ModelError(f"{what}: expected {n} numbers, got {arr.size}")
    return arr


@dataclass
class Joint:
    """One elementary joint of a body's chain.

    name: unique joint name; type: one of T1 T2 T3 R1 R2 R3;
    nature: 'independent', 'locked' (held at q0) or 'driven' (q(t) imposed by a hook);
    q0, qd0: initial position [m or rad] and velocity (locked value for locked joints).
    """
    name: str
    type: str
    nature: str = "independent"
    q0: float = 0.0
    qd0: float = 0.0

    @property
    def is_rotation(self) -> bool:
        return self.type.startswith("R")

    @property
    def axis(self) -> int:
        """0, 1 or 2: the axis of the preceding frame the joint moves along/about."""
        return int(self.type[1]) - 1


@dataclass
class Body:
    """A rigid body.

    parent: parent body name or 'ground'; anchor: origin of the joint chain in the
    parent body frame [m]; joints: elementary joints from parent to body;
    mass [kg]; com: centre of mass in the body frame [m]; inertia: 3x3 tensor about
    the centre of mass in the body frame [kg m^2].
    """
    name: str
    parent: str = GROUND
    anchor: np.ndarray = field(default_factory=lambda: np.zeros(3))
    joints: list = field(default_factory=list)
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))

    def __post_init__(self):
        self.anchor = _vec(self.anchor, 3, f"body '{self.name}' anchor")
        self.com = _vec(self.com, 3, f"body '{self.name}' com")
        inertia = np.array(self.inertia, dtype=float)
        if inertia.size == 6:  # ixx ixy ixz iyy iyz izz (URDF order)
            xx, xy, xz, yy, yz, zz = inertia.reshape(-1)
            inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        if inertia.shape != (3, 3):
            raise ModelError(f"body '{self.name}' inertia: expected a 3x3 tensor or 6 numbers")
        self.inertia = inertia
        self.mass = float(self.mass)
        self.joints = [j if isinstance(j, Joint) else Joint(**j) for j in self.joints]


@dataclass
class Point:
    """A named point fixed on a body (or on the ground), position in the body frame [m]."""
    name: str
    body: str
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self):
        self.position = _vec(self.position, 3, f"point '{self.name}' position")


@dataclass
class Link:
    """A pair of points; a link force acts along the line between them (positive = tension)."""
    name: str
    point1: str
    point2: str


@dataclass
class Constraint:
    """A constraint: closes a loop or couples two coordinates.

    kind 'distance': |P2 - P1| = length (one equation, written 0.5 (|d|^2 - length^2));
    kind 'fixed': point1 stays at `position` in the inertial frame (three equations);
    kind 'coupling': coordinate `joint` = ratio * coordinate `master` + offset (one linear
    equation, h = q_joint - ratio q_master - offset; URDF's ``<mimic>``: ratio is the
    multiplier [m/m, rad/rad, or m/rad], offset in the unit of `joint`).
    """
    name: str
    kind: str
    point1: str | None = None
    point2: str | None = None
    length: float = 0.0
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    joint: str | None = None
    master: str | None = None
    ratio: float = 1.0
    offset: float = 0.0

    def __post_init__(self):
        self.position = _vec(self.position, 3, f"constraint '{self.name}' position")
        self.length = float(self.length)
        self.ratio = float(self.ratio)
        self.offset = float(self.offset)

    @property
    def points(self) -> list:
        """Names of the points the constraint uses."""
        if self.kind == "coupling":
            return []
        return [self.point1] + ([self.point2] if self.kind == "distance" else [])

    def to_dict(self) -> dict:
        if self.kind == "coupling":
            return {"name": self.name, "kind": self.kind, "joint": self.joint,
                    "master": self.master, "ratio": self.ratio, "offset": self.offset}
        return {"name": self.name, "kind": self.kind, "point1": self.point1,
                "point2": self.point2, "length": self.length,
                "position": [float(v) for v in self.position]}

    @property
    def n_equations(self) -> int:
        return 3 if self.kind == "fixed" else 1


@dataclass
class Model:
    """A tree-structured multibody system. Call :meth:`validate` (done by the generator).

    freeze_locked: when True the generator replaces locked joints by their constant
    value q0, giving a smaller model without those coordinates.
    unphysical_ok: names of bodies allowed to be physically invalid without a ModelError
    (see :meth:`physical_problems`: an inertia not positive semi-definite or breaking the
    triangle inequality, or a moving chain ending in zero mass, which makes M singular);
    the URDF importer fills it (with one warning) for bodies as written in a file, which
    other tools such as Pinocchio accept.
    """
    name: str
    bodies: list = field(default_factory=list)
    points: list = field(default_factory=list)
    links: list = field(default_factory=list)
    constraints: list = field(default_factory=list)
    gravity: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -9.81]))
    freeze_locked: bool = False
    unphysical_ok: list = field(default_factory=list)

    def __post_init__(self):
        self.gravity = _vec(self.gravity, 3, f"model '{self.name}' gravity")
        self.unphysical_ok = list(self.unphysical_ok)

    # ---- building -------------------------------------------------------------
    def add_body(self, name, parent=GROUND, joints=(), anchor=(0, 0, 0), mass=0.0,
                 com=(0, 0, 0), inertia=np.zeros((3, 3))) -> Body:
        """Add a body; `joints` is a list of Joint or (name, type) pairs or dicts."""
        js = []
        for j in joints:
            if isinstance(j, Joint):
                js.append(j)
            elif isinstance(j, dict):
                js.append(Joint(**j))
            else:
                js.append(Joint(*j))
        body = Body(name, parent, anchor, js, mass, com, inertia)
        self.bodies.append(body)
        return body

    def add_point(self, name, body, position=(0, 0, 0)) -> Point:
        point = Point(name, body, position)
        self.points.append(point)
        return point

    def add_link(self, name, point1, point2) -> Link:
        link = Link(name, point1, point2)
        self.links.append(link)
        return link

    def add_constraint(self, name, kind, point1, point2=None, length=0.0,
                       position=(0, 0, 0)) -> Constraint:
        con = Constraint(name, kind, point1, point2, length, position)
        self.constraints.append(con)
        return con

    def add_coupling(self, name, joint, master, ratio=1.0, offset=0.0) -> Constraint:
        """Constrain coordinate `joint` to ratio * coordinate `master` + offset."""
        con = Constraint(name, "coupling", joint=joint, master=master, ratio=ratio, offset=offset)
        self.constraints.append(con)
        return con

    # ---- queries --------------------------------------------------------------
    def body(self, name) -> Body:
        for b in self.bodies:
            if b.name == name:
                return b
        raise ModelError(f"unknown body '{name}'")

    def joint(self, name) -> Joint:
        for b in self.bodies:
            for j in b.joints:
                if j.name == name:
                    return j
        raise ModelError(f"unknown joint '{name}'")

    def point(self, name) -> Point:
        for p in self.points:
            if p.name == name:
                return p
        raise ModelError(f"unknown point '{name}'")

    def ordered_bodies(self) -> list:
        """Bodies with every parent before its children (stable w.r.t. given order)."""
        self.validate_tree()
        placed, out = {GROUND}, []
        pending = list(self.bodies)
        while pending:
            rest = []
            for b in pending:
                if b.parent in placed:
                    out.append(b)
                    placed.add(b.name)
                else:
                    rest.append(b)
            pending = rest
        return out

    def is_frozen(self, joint: Joint) -> bool:
        return self.freeze_locked and joint.nature == "locked"

    def coordinates(self) -> list:
        """The joints that are generalised coordinates q, in q order."""
        return [j for b in self.ordered_bodies() for j in b.joints if not self.is_frozen(j)]

    @property
    def total_mass(self) -> float:
        return float(sum(b.mass for b in self.bodies))

    # ---- validation -----------------------------------------------------------
    def validate_tree(self):
        names = {}
        for b in self.bodies:
            if b.name == GROUND:
                raise ModelError(f"body name '{GROUND}' is reserved")
            if b.name in names:
                raise ModelError(f"duplicate body name '{b.name}'")
            names[b.name] = b
        for b in self.bodies:
            if b.parent != GROUND and b.parent not in names:
                raise ModelError(f"body '{b.name}' has unknown parent '{b.parent}'")
        for b in self.bodies:  # walk to the ground; a revisit means a cycle
            seen, cur = {b.name}, b
            while cur.parent != GROUND:
                if cur.parent in seen:
                    raise ModelError(f"body '{b.name}' is part of a cycle through '{cur.parent}'")
                seen.add(cur.parent)
                cur = names[cur.parent]

    def validate(self):
        """Raise ModelError naming the first offending item, or return self."""
        self.validate_tree()
        self._validate_numbers()
        self._validate_joints()
        self._validate_inertia()
        self._validate_masses()
        self._validate_points()
        return self

    def _validate_numbers(self):
        for b in self.bodies:
            for what, value in (("mass", b.mass), ("anchor", b.anchor), ("com", b.com),
                                ("inertia", b.inertia)):
                if not np.all(np.isfinite(value)):
                    raise ModelError(f"body '{b.name}' {what} is not finite: {value}")
            for j in b.joints:
                if not (math.isfinite(j.q0) and math.isfinite(j.qd0)):
                    raise ModelError(f"joint '{j.name}' initial value is not finite")
        for p in self.points:
            if not np.all(np.isfinite(p.position)):
                raise ModelError(f"point '{p.name}' position is not finite")
        for c in self.constraints:
            if not (np.all(np.isfinite(c.position)) and math.isfinite(c.length)
                    and math.isfinite(c.ratio) and math.isfinite(c.offset)):
                raise ModelError(f"constraint '{c.name}' has a non-finite number")
        if not np.all(np.isfinite(self.gravity)):
            raise ModelError("model gravity is not finite")

    def _validate_joints(self):
        seen = set()
        for b in self.bodies:
            for j in b.joints:
                if j.type not in JOINT_TYPES:
                    raise ModelError(f"joint '{j.name}' of body '{b.name}' has unknown type "
                                     f"'{j.type}' (expected one of {' '.join(JOINT_TYPES)})")
                if j.nature not in JOINT_NATURES:
                    raise ModelError(f"joint '{j.name}' has unknown nature '{j.nature}'")
                if j.name in seen:
                    raise ModelError(f"duplicate joint name '{j.name}'")
                seen.add(j.name)

    def inertia_problems(self) -> dict:
        """{body name: what is physically wrong with its inertia} (relative tolerances).

        Checks: positive semi-definite and the triangle inequality a + b >= c of the
        principal moments a <= b <= c, each violated only beyond
        INERTIA_RTOL * c + INERTIA_MODEL_RTOL * (largest principal moment of the model).
        """
        eigs = {b.name: np.linalg.eigvalsh(0.5 * (b.inertia + b.inertia.T)) for b in self.bodies}
        model_scale = max([float(np.abs(e).max()) for e in eigs.values()] + [0.0])
        out = {}
        for name, eig in eigs.items():
            a, bb, c = eig
            tol = INERTIA_RTOL * float(np.abs(eig).max()) + INERTIA_MODEL_RTOL * model_scale
            if a < -tol:
                out[name] = f"is not positive semi-definite (eigenvalues {eig})"
            elif a + bb < c - tol:
                out[name] = f"violates the triangle inequality (principal moments {eig})"
        return out

    def _validate_inertia(self):
        for b in self.bodies:
            inertia = b.inertia
            scale = max(1e-300, float(np.abs(inertia).max()))
            if not np.allclose(inertia, inertia.T, rtol=0, atol=1e-12 * scale):
                raise ModelError(f"body '{b.name}' inertia is not symmetric")
            if b.mass < 0:
                raise ModelError(f"body '{b.name}' has negative mass {b.mass}")
        allowed = set(self.unphysical_ok)
        for name, problem in self.inertia_problems().items():
            if name not in allowed:
                raise ModelError(f"body '{name}' inertia {problem}")

    def _validate_masses(self):
        """Every moving joint must carry positive mass, else M is singular."""
        allowed = set(self.unphysical_ok)
        for name, problem in self._massless_chain_ends().items():
            if name not in allowed:
                raise ModelError(f"body '{name}' {problem}")

    def _massless_chain_ends(self) -> dict:
        """{body: problem} for moving chains that carry zero total mass (M singular)."""
        children = {}
        for b in self.bodies:
            children.setdefault(b.parent, []).append(b)

        def subtree_mass(body):
            return body.mass + sum(subtree_mass(c) for c in children.get(body.name, []))

        out = {}
        for b in self.bodies:
            moving = [j for j in b.joints if not self.is_frozen(j)]
            if moving and subtree_mass(b) <= 0:
                out[b.name] = (f"ends a moving chain (joint '{moving[-1].name}') with zero or "
                               f"negative total mass {subtree_mass(b)}")
        return out

    def physical_problems(self) -> dict:
        """{body name: problem} of every physically invalid body, allowed or not."""
        out = {name: f"inertia {why}" for name, why in self.inertia_problems().items()}
        for name, why in self._massless_chain_ends().items():
            out[name] = f"{out[name]}; {why}" if name in out else why
        return out

    def _validate_points(self):
        bodies = {b.name for b in self.bodies} | {GROUND}
        names = set()
        for p in self.points:
            if p.name in names:
                raise ModelError(f"duplicate point name '{p.name}'")
            names.add(p.name)
            if p.body not in bodies:
                raise ModelError(f"point '{p.name}' is on unknown body '{p.body}'")
        for group, label in ((self.links, "link"), (self.constraints, "constraint")):
            seen = set()
            for item in group:
                if item.name in seen:
                    raise ModelError(f"duplicate {label} name '{item.name}'")
                seen.add(item.name)
                if label == "constraint" and item.kind not in CONSTRAINT_KINDS:
                    raise ModelError(f"constraint '{item.name}' has unknown kind '{item.kind}'")
                ends = [item.point1, item.point2] if label == "link" else item.points
                for pn in ends:
                    if pn not in names:
                        raise ModelError(f"{label} '{item.name}' uses unknown point '{pn}'")
        self._validate_couplings()

    def _validate_couplings(self):
        coords = {j.name for j in self.coordinates()}
        every = {j.name for b in self.bodies for j in b.joints}
        for c in self.constraints:
            if c.kind != "coupling":
                continue
            for role, jn in (("joint", c.joint), ("master", c.master)):
                if jn not in every:
                    raise ModelError(f"coupling '{c.name}' {role} '{jn}' is not a joint of the model")
                if jn not in coords:
                    raise ModelError(f"coupling '{c.name}' {role} '{jn}' is a frozen joint, "
                                     "not a coordinate")
            if c.joint == c.master:
                raise ModelError(f"coupling '{c.name}' couples joint '{c.joint}' to itself")

    # ---- persistence ----------------------------------------------------------
    def to_dict(self) -> dict:
        def arr(x):
            return [float(v) for v in np.asarray(x).reshape(-1)]
        out = {
            "name": self.name,
            "gravity": arr(self.gravity),
            "freeze_locked": self.freeze_locked,
            "bodies": [{
                "name": b.name, "parent": b.parent, "anchor": arr(b.anchor),
                "joints": [{"name": j.name, "type": j.type, "nature": j.nature,
                            "q0": float(j.q0), "qd0": float(j.qd0)} for j in b.joints],
                "mass": float(b.mass), "com": arr(b.com),
                "inertia": [arr(row) for row in b.inertia]} for b in self.bodies],
            "points": [{"name": p.name, "body": p.body, "position": arr(p.position)}
                       for p in self.points],
            "links": [{"name": l.name, "point1": l.point1, "point2": l.point2} for l in self.links],
            "constraints": [c.to_dict() for c in self.constraints],
        }
        if self.unphysical_ok:   # only when set: older descriptions keep their hash
            out["unphysical_ok"] = list(self.unphysical_ok)
        return out

    @classmethod
    def from_dict(cls, d: dict, source="model description") -> "Model":
        """A Model from its to_dict() form. ModelError names the first field of the wrong
        type (JSON types: numbers, strings, true/false, lists), e.g. bodies[2].mass."""
        check_description_types(d, source)
        try:
            return cls(
                name=d["name"], gravity=d.get("gravity", [0, 0, -9.81]),
                freeze_locked=d.get("freeze_locked", False),
                unphysical_ok=d.get("unphysical_ok", []),
                bodies=[Body(**b) for b in d.get("bodies", [])],
                points=[Point(**p) for p in d.get("points", [])],
                links=[Link(**l) for l in d.get("links", [])],
                constraints=[Constraint(**c) for c in d.get("constraints", [])])
        except (KeyError, TypeError) as exc:
            raise ModelError(f"malformed model description: {exc}") from exc

    def save(self, path):
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n")

    @classmethod
    def load(cls, path) -> "Model":
        try:
            data = json.loads(Path(path).read_bytes().decode("utf-8"))
        except OSError as exc:
            raise ModelError(f"{path}: cannot read the model file ({exc.strerror or exc})") from exc
        except UnicodeDecodeError as exc:
            raise ModelError(f"{path}: not a text (UTF-8 JSON) file: {exc.reason} at byte "
                             f"{exc.start}") from exc
        except json.JSONDecodeError as exc:
            raise ModelError(f"{path}: not valid JSON ({exc})") from exc
        return cls.from_dict(data, source=str(path))

    def description_hash(self) -> str:
        """SHA-256 of the canonical JSON description (what the generated code was made from)."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


# ---- types of a JSON description (Model.from_dict) -----------------------------------
# The JSON type of each field follows its dataclass annotation ("float" -> a number,
# not true/false; "str | None" -> a string or null; "np.ndarray" -> 3 numbers, or for
# an inertia a 3x3 list or 6 numbers); required fields are those without a default.
_KIND_OF_ANNOTATION = {"float": "number", "bool": "bool", "str": "name", "str | None": "name?",
                       "list": "list", "np.ndarray": "vector3"}


def _schema(cls) -> dict:
    from dataclasses import MISSING, fields
    out = {}
    for f in fields(cls):
        kind = "tensor3" if f.name == "inertia" else _KIND_OF_ANNOTATION.get(str(f.type), "any")
        out[f.name] = (kind, f.default is MISSING and f.default_factory is MISSING)
    return out


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _type_ok(kind, v) -> bool:
    if kind == "any":
        return True
    if kind == "number":
        return _is_number(v)
    if kind == "bool":
        return isinstance(v, bool)
    if kind == "name":
        return isinstance(v, str)
    if kind == "name?":
        return v is None or isinstance(v, str)
    if kind == "list":
        return isinstance(v, list)
    if kind == "vector3":
        return isinstance(v, list) and len(v) == 3 and all(map(_is_number, v))
    if kind == "tensor3":
        flat = [x for row in v for x in (row if isinstance(row, list) else [row])] \
            if isinstance(v, list) else None
        return flat is not None and len(flat) in (6, 9) and all(map(_is_number, flat)) and (
            len(flat) == 6 or (len(v) == 3 and all(isinstance(r, list) and len(r) == 3 for r in v)))
    raise AssertionError(kind)


_EXPECTED = {"number": "a number", "bool": "true or false", "name": "a string",
             "name?": "a string or null", "list": "a list", "vector3": "a list of 3 numbers",
             "tensor3": "a 3x3 list of numbers or 6 numbers"}


def _check_fields(obj, fields, where, source):
    if not isinstance(obj, dict):
        raise ModelError(f"{source}: malformed model description: {where} must be an object, got {type(obj).__name__}")
    unknown = sorted(set(obj) - set(fields))
    if unknown:
        raise ModelError(f"{source}: malformed model description: {where} has unknown field(s) {', '.join(unknown)} "
                         f"(known: {', '.join(fields)})")
    for key, (kind, required) in fields.items():
        if key not in obj:
            if required:
                raise ModelError(f"{source}: malformed model description: {where} has no '{key}'")
            continue
        if not _type_ok(kind, obj[key]):
            raise ModelError(f"{source}: malformed model description: {where}.{key} must be {_EXPECTED[kind]}, got {obj[key]!r}")


#: the point and joint fields a constraint kind does not use (they must be null)
_UNUSED_BY_KIND = {"distance": ("joint", "master"), "fixed": ("point2", "joint", "master"),
                   "coupling": ("point1", "point2")}


def check_description_types(d, source="model description"):
    """Raise ModelError naming the first field of `d` (a Model.to_dict() form, e.g. read
    from JSON) whose JSON type is wrong: "bodies[2] ('thigh').mass must be a number"."""
    groups = {"bodies": Body, "points": Point, "links": Link, "constraints": Constraint}
    _check_fields(d, _schema(Model), "model", source)
    for group, cls in groups.items():
        for i, item in enumerate(d.get(group, [])):
            label = f"{group}[{i}]" + _quoted_name(item)
            _check_fields(item, _schema(cls), label, source)
            if group == "constraints":
                unused = _UNUSED_BY_KIND.get(item.get("kind"), ())
                extra = [k for k in unused if item.get(k) is not None]
                if extra:
                    raise ModelError(f"{source}: malformed model description: {label}.{extra[0]}: "
                                     f"a {item['kind']} constraint takes no {extra[0]} "
                                     f"(got {item[extra[0]]!r})")
            for k, joint in enumerate(item.get("joints", []) if group == "bodies" else []):
                _check_fields(joint, _schema(Joint), f"{label}.joints[{k}]" + _quoted_name(joint),
                              source)


def _quoted_name(item) -> str:
    name = item.get("name") if isinstance(item, dict) else None
    return f" ('{name}')" if isinstance(name, str) else ""
