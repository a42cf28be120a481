"""Every ModelError case names the offending item; JSON round trip keeps the hash."""
import json

import numpy as np
import pytest

from mbs import Model, ModelError
from mbs.symbolic import generate
from models import walker


def base():
    m = Model("base")
    m.add_body("upper", joints=[("shoulder", "R2")], mass=1.0, com=(0, 0, -0.2),
               inertia=np.diag([0.02, 0.02, 0.01]))
    m.add_body("lower", parent="upper", anchor=(0, 0, -0.4), joints=[("elbow", "R1")],
               mass=0.5, com=(0, 0, -0.1), inertia=np.diag([0.01, 0.01, 0.005]))
    m.add_point("tip", "lower", (0, 0, -0.3))
    m.add_point("origin", "ground")
    m.add_link("spring", "tip", "origin")
    m.add_constraint("hold", "fixed", "tip", position=(0, 0, -0.7))
    return m


def test_base_model_is_valid():
    assert base().validate() is not None
    assert walker().validate() is not None


def _body(name, **kw):
    def mutate(m):
        for k, v in kw.items():
            setattr(m.body(name), k, v)
    return mutate


def _inertia(name, I):
    def mutate(m):
        m.body(name).inertia = np.array(I, float)
    return mutate


CASES = {
    "unknown parent": (_body("lower", parent="forearm"), ["lower", "forearm"]),
    "self cycle": (_body("upper", parent="upper"), ["upper"]),
    "two-body cycle": (lambda m: (setattr(m.body("upper"), "parent", "lower")), ["cycle"]),
    "reserved name": (lambda m: m.add_body("ground", mass=1.0), ["ground"]),
    "duplicate body": (lambda m: m.add_body("lower", parent="upper", mass=1.0), ["lower"]),
    "duplicate joint": (lambda m: m.add_body("hand", parent="lower", joints=[("elbow", "R3")],
                                             mass=0.2, inertia=np.eye(3) * 0.01), ["elbow"]),
    "duplicate point": (lambda m: m.add_point("tip", "upper"), ["tip"]),
    "unknown joint type": (lambda m: m.body("lower").joints[0].__setattr__("type", "R4"),
                           ["elbow", "R4"]),
    "unknown joint nature": (lambda m: m.body("lower").joints[0].__setattr__("nature", "free"),
                             ["elbow", "free"]),
    "zero mass chain end": (_body("lower", mass=0.0, inertia=np.zeros((3, 3))), ["lower", "elbow"]),
    "negative mass": (_body("lower", mass=-1.0), ["lower"]),
    "non-symmetric inertia": (_inertia("lower", [[0.01, 0.001, 0], [0, 0.01, 0], [0, 0, 0.005]]),
                              ["lower", "symmetric"]),
    "inertia not PSD": (_inertia("upper", np.diag([0.02, 0.02, -0.01])), ["upper", "semi-definite"]),
    "triangle inequality": (_inertia("upper", np.diag([0.01, 0.01, 0.05])), ["upper", "triangle"]),
    "point on unknown body": (lambda m: m.add_point("elsewhere", "torso"), ["elsewhere", "torso"]),
    "link unknown point": (lambda m: m.add_link("rope", "tip", "nowhere"), ["rope", "nowhere"]),
    "duplicate link": (lambda m: m.add_link("spring", "tip", "origin"), ["spring"]),
    "constraint unknown point": (lambda m: m.add_constraint("c2", "distance", "tip", "nowhere", 1.0),
                                 ["c2", "nowhere"]),
    "constraint unknown kind": (lambda m: m.add_constraint("c3", "weld", "tip"), ["c3", "weld"]),
    "nan mass": (_body("upper", mass=float("nan")), ["upper", "mass"]),
    "inf anchor": (_body("lower", anchor=np.array([0.0, np.inf, 0.0])), ["lower", "anchor"]),
    "nan com": (_body("lower", com=np.array([np.nan, 0.0, 0.0])), ["lower", "com"]),
    "nan inertia": (_inertia("upper", [[np.nan, 0, 0], [0, 1, 0], [0, 0, 1]]), ["upper", "inertia"]),
    "nan q0": (lambda m: setattr(m.body("lower").joints[0], "q0", float("nan")), ["elbow"]),
    "inf qd0": (lambda m: setattr(m.body("lower").joints[0], "qd0", float("inf")), ["elbow"]),
    "inf point": (lambda m: setattr(m.point("tip"), "position", np.array([0, 0, np.inf])), ["tip"]),
    "nan gravity": (lambda m: setattr(m, "gravity", np.array([0, 0, np.nan])), ["gravity"]),
    "inf constraint": (lambda m: setattr(m.constraints[0], "position", np.array([np.inf, 0, 0])),
                       ["hold"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_model_error(case):
    mutate, words = CASES[case]
    m = base()
    mutate(m)
    with pytest.raises(ModelError) as err:
        m.validate()
    for w in words:
        assert w in str(err.value), f"{case}: message {str(err.value)!r} does not name {w!r}"
    # the generator validates too
    with pytest.raises(ModelError):
        generate(m, None)


def test_construction_errors_name_the_item():
    with pytest.raises(ModelError, match="knee"):
        Model("x").add_body("knee", anchor=(0, 0))
    with pytest.raises(ModelError, match="shin"):
        Model("x").add_body("shin", inertia=np.zeros((2, 2)))


def test_zero_mass_allowed_when_chain_is_frozen():
    def build(freeze):
        m = base()
        m.freeze_locked = freeze
        m.add_body("tool", parent="lower", joints=[{"name": "wrist", "type": "R3",
                                                     "nature": "locked", "q0": 0.3}])
        return m
    build(True).validate()  # no moving joint left on the massless body
    with pytest.raises(ModelError, match="tool"):
        build(False).validate()


def test_massless_intermediate_body_is_valid():
    m = base()
    m.body("upper").mass = 0.0
    m.body("upper").inertia = np.zeros((3, 3))
    m.validate()  # 'lower' carries the subtree mass


@pytest.mark.parametrize("factory", [base, walker, lambda: walker(freeze_locked=True)])
def test_json_round_trip(tmp_path, factory):
    m = factory()
    m.save(tmp_path / "m.json")
    m2 = Model.load(tmp_path / "m.json")
    assert m2.description_hash() == m.description_hash()
    assert m2.to_dict() == m.to_dict()
    assert m2.freeze_locked == m.freeze_locked
    if factory is base:  # and generates the same files
        assert generate(m2, None) == generate(m, None)
    # the hash sees a change of any number
    m2.body(m2.bodies[-1].name).com[0] += 1e-9
    assert m2.description_hash() != m.description_hash()


def test_inertia_six_numbers():
    b = Model("x").add_body("b", inertia=[1.0, 0.1, 0.2, 2.0, 0.3, 3.0])
    assert np.array_equal(b.inertia, [[1.0, 0.1, 0.2], [0.1, 2.0, 0.3], [0.2, 0.3, 3.0]])


def test_bad_json(tmp_path):
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ModelError, match="bad.json"):
        Model.load(tmp_path / "bad.json")
    (tmp_path / "bad2.json").write_text(json.dumps({"bodies": []}))
    with pytest.raises(ModelError, match="malformed"):
        Model.load(tmp_path / "bad2.json")
