"""mbs.urdf: export -> import round trips (same M, c, sensors), conventions, errors, CLI."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "tests" / "peers"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

import mbs  # noqa: E402
from mbs.model import Joint, Model, ModelError  # noqa: E402
from mbs.data import MbsData  # noqa: E402
from mbs.urdf import (import_urdf, matrix_to_quat, matrix_to_rpy, read_urdf,  # noqa: E402
                      rpy_to_matrix, write_mjcf, write_urdf)
from peer_models import humanoid29, random_inertia, random_tree  # noqa: E402


def _states(nq, n, seed):
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-1.5, 1.5, nq), rng.uniform(-2, 2, nq)) for _ in range(n)]


def _compare(m1, m2, n=20, seed=0, sensors=True):
    e1, e2 = mbs.load(m1, jit=False), mbs.load(m2, jit=False)
    assert e1.joints == e2.joints
    for q, qd in _states(e1.nq, n, seed):
        M1, M2 = e1.mass_matrix(q), e2.mass_matrix(q)
        np.testing.assert_allclose(M2, M1, rtol=0, atol=1e-12 * max(1.0, np.abs(M1).max()))
        c1, c2 = e1.nonlinear_terms(q, qd), e2.nonlinear_terms(q, qd)
        np.testing.assert_allclose(c2, c1, rtol=0, atol=1e-12 * max(1.0, np.abs(c1).max()))
        if sensors:
            s1, s2 = e1.all_sensors(q, qd), e2.all_sensors(q, qd)
            for p in e1.points:
                i, k = e1.point_index(p), e2.point_index(p)
                for key in ("P", "R", "V", "OM", "J"):
                    np.testing.assert_allclose(s2[key][k], s1[key][i], rtol=0, atol=1e-12)
    return e1, e2


def test_rpy_helpers():
    rng = np.random.default_rng(3)
    for _ in range(200):
        rpy = rng.uniform(-3, 3, 3) * np.array([1, 0.5, 1])
        R = rpy_to_matrix(rpy)
        np.testing.assert_allclose(rpy_to_matrix(matrix_to_rpy(R)), R, atol=1e-14)
        w, x, y, z = matrix_to_quat(R)
        Rq = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                       [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                       [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        np.testing.assert_allclose(Rq, R, atol=1e-14)
    for R in (rpy_to_matrix([0.3, np.pi / 2, 0.1]), rpy_to_matrix([0, -np.pi / 2, 1.0]), -np.diag([1, -1, 1])):
        np.testing.assert_allclose(rpy_to_matrix(matrix_to_rpy(R)), R, atol=1e-14)


def test_humanoid_round_trip(tmp_path):
    m = humanoid29()
    path = tmp_path / "h.urdf"
    write_urdf(m, path)
    m2 = read_urdf(path)
    assert m2.name == "humanoid29" and m2.freeze_locked
    assert [j.name for j in m2.coordinates()] == [j.name for j in m.coordinates()]
    assert sorted(p.name for p in m2.points) == sorted(p.name for p in m.points)
    assert [b.name for b in m2.bodies] == [b.name for b in m.ordered_bodies()]
    e1, e2 = _compare(m, m2, n=20)
    assert e1.nq == 29
    np.testing.assert_array_equal(e2.q0, e1.q0)   # base_z q0 = 0.9 kept in <mbs_model>
    assert m2.joint("base_z").q0 == 0.9


@pytest.mark.parametrize("seed", range(8))
def test_random_tree_round_trip(seed):
    m = random_tree(seed)
    m2 = read_urdf(write_urdf(m), name=m.name)
    assert [j.name for j in m2.coordinates()] == [j.name for j in m.coordinates()]
    _compare(m, m2, n=10, seed=seed)


def test_export_is_idempotent():
    m = random_tree(3)
    text = write_urdf(m)
    text2 = write_urdf(read_urdf(text, name=m.name))
    m3 = read_urdf(text2, name=m.name)
    assert [j.name for j in m3.coordinates()] == [j.name for j in m.coordinates()]


def test_export_structure():
    m = humanoid29()
    import xml.etree.ElementTree as ET
    root = ET.fromstring(write_urdf(m))
    moving = [j for j in root.findall("joint") if j.get("type") != "fixed"]
    assert [j.get("name") for j in moving] == [j.name for j in m.coordinates()]
    assert all(j.get("type") in ("revolute", "prismatic") for j in moving)
    for j, c in zip(moving, m.coordinates()):
        e = np.zeros(3)
        e[c.axis] = 1
        np.testing.assert_array_equal([float(v) for v in j.find("axis").get("xyz").split()], e)
    assert root.find("link").get("name") == "world" and root.find("link").find("inertial") is None
    tiny = ET.fromstring(write_urdf(m, tiny_mass=1e-6, points=False))
    assert all(l.find("inertial") is not None for l in tiny.findall("link")[1:])
    assert "l_heel" not in {l.get("name") for l in tiny.findall("link")}


URDF_HEAD = '<robot name="r"><link name="base"/>'


def _link(name, mass=1.0, xyz="0 0 0", rpy="0 0 0", inertia=(0.02, 0.001, 0.002, 0.025, 0.003, 0.03)):
    ixx, ixy, ixz, iyy, iyz, izz = inertia
    return (f'<link name="{name}"><inertial><origin xyz="{xyz}" rpy="{rpy}"/><mass value="{mass}"/>'
            f'<inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/>'
            '</inertial></link>')


def _joint(name, jtype, parent, child, xyz="0 0 0", rpy="0 0 0", axis=None, extra=""):
    ax = f'<axis xyz="{axis}"/>' if axis else ""
    return (f'<joint name="{name}" type="{jtype}"><origin xyz="{xyz}" rpy="{rpy}"/>'
            f'<parent link="{parent}"/><child link="{child}"/>{ax}{extra}</joint>')


def _rot_axis(a, q):
    a = np.asarray(a, float) / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(q) * K + (1 - np.cos(q)) * K @ K


@pytest.mark.parametrize("axis", ["0 0 1", "0 0 -1", "-1 0 0", "0 -1 0", "1 2 -0.5", "0.6 0.8 0", "0 0 -2"])
def test_axes_and_rpy_kinematics(axis):
    """Imported kinematics = URDF semantics: child = origin(xyz, rpy) * Rot(axis, q)."""
    xyz1, rpy1 = np.array([0.1, -0.2, 0.3]), np.array([0.3, -0.4, 0.5])
    xyz2, rpy2 = np.array([0.0, 0.25, -0.1]), np.array([-0.2, 0.0, 1.1])
    text = (URDF_HEAD + '<link name="a"/>' + _link("b") + '<link name="tip"/>'
            + _joint("j1", "revolute", "base", "a", " ".join(map(str, xyz1)), " ".join(map(str, rpy1)), axis)
            + _joint("j2", "prismatic", "a", "b", " ".join(map(str, xyz2)), " ".join(map(str, rpy2)), axis)
            + _joint("jt", "fixed", "b", "tip", "0.1 0.2 0.3") + "</robot>")
    m = read_urdf(text, name="axes")
    assert [j.name for j in m.coordinates()] == ["j1", "j2"]
    assert [p.name for p in m.points] == ["tip"]
    eq = mbs.load(m, jit=False)
    a = np.array([float(v) for v in axis.split()])
    a /= np.linalg.norm(a)
    for q1, q2 in [(0.0, 0.0), (0.7, -0.3), (-2.0, 0.5)]:
        R1 = rpy_to_matrix(rpy1) @ _rot_axis(a, q1)
        p1 = xyz1
        R2 = R1 @ rpy_to_matrix(rpy2)
        p2 = p1 + R1 @ xyz2 + R2 @ (a * q2)
        s = eq.sensor("tip", [q1, q2], [0.0, 0.0])
        np.testing.assert_allclose(s["R"], R2, atol=1e-13)
        np.testing.assert_allclose(s["P"], p2 + R2 @ np.array([0.1, 0.2, 0.3]), atol=1e-13)


def test_inertial_rpy_and_heavy_root():
    I = np.diag([0.01, 0.02, 0.03])
    rpy = np.array([0.2, 0.3, -0.4])
    text = ('<robot name="h">' + _link("base", 5.0)
            + _link("b", 2.0, "0.1 0 0", " ".join(map(str, rpy)), (0.01, 0, 0, 0.02, 0, 0.03))
            + _joint("j", "continuous", "base", "b", axis="0 1 0") + "</robot>")
    m = read_urdf(text)
    assert m.body("base").parent == "ground" and m.body("base").joints == []
    R = rpy_to_matrix(rpy)
    np.testing.assert_allclose(m.body("b").inertia, R @ I @ R.T, atol=1e-15)
    np.testing.assert_allclose(m.body("b").com, [0.1, 0, 0])


def test_rotated_point_link_keeps_orientation():
    text = (URDF_HEAD + _link("b") + '<link name="cam"/>'
            + _joint("j", "revolute", "base", "b", axis="1 0 0")
            + _joint("cam_j", "fixed", "b", "cam", "0 0 0.1", "0 0.5 0") + "</robot>")
    m = read_urdf(text)
    eq = mbs.load(m, jit=False)
    s = eq.sensor("cam", [0.3], [0.0])
    np.testing.assert_allclose(s["R"], _rot_axis([1, 0, 0], 0.3) @ rpy_to_matrix([0, 0.5, 0]), atol=1e-14)


@pytest.mark.parametrize("body, message", [
    (_joint("f", "floating", "base", "b"), "joint 'f': unsupported joint type 'floating'"),
    (_joint("p", "planar", "base", "b"), "joint 'p': unsupported joint type 'planar'"),
    (_joint("s", "spherical", "base", "b"), "joint 's': unsupported joint type 'spherical'"),
    (_joint("z", "revolute", "base", "b", axis="0 0 0"), "joint 'z': axis"),
    (_joint("u", "revolute", "base", "nope", axis="0 0 1"), "joint 'u': unknown link 'nope'"),
    (_joint("a", "revolute", "base", "b", axis="0 0 1") + _joint("b2", "revolute", "base", "b", axis="0 0 1"),
     "link 'b' has two parent joints"),
    ("", "exactly one root link"),
    (_joint("x", "revolute", "base", "b", axis="0 0 1", extra="") .replace('xyz="0 0 0"', 'xyz="0 a 0"', 1),
     "origin xyz: not numbers"),
])
def test_errors(body, message):
    text = URDF_HEAD + _link("b") + body + "</robot>"
    with pytest.raises(ModelError, match=message.replace("(", r"\(").replace("'", "'")):
        read_urdf(text)


def test_more_errors(tmp_path):
    with pytest.raises(ModelError, match="not valid XML"):
        read_urdf("<robot name='r'><link></robot>")
    with pytest.raises(ModelError, match="expected <robot>"):
        read_urdf("<model/>")
    with pytest.raises(ModelError, match="cannot read"):
        read_urdf(tmp_path / "missing.urdf")
    # massless moving leaf: the Model's own validation, named
    text = URDF_HEAD + '<link name="b"/>' + _joint("j", "revolute", "base", "b", axis="0 0 1") + "</robot>"
    with pytest.raises(ModelError, match=r"physically invalid links \(strict\): 'b' ends a moving chain"):
        read_urdf(text, strict=True)
    with pytest.warns(UserWarning, match="1 links are physically invalid.*'b' ends a moving chain"):
        assert read_urdf(text).unphysical_ok == ["b"]
    with pytest.raises(ModelError, match="<mimic> needs joint"):
        read_urdf(URDF_HEAD + _link("b") + _joint("m", "revolute", "base", "b", axis="0 0 1",
                                                  extra="<mimic/>") + "</robot>")
    with pytest.raises(ModelError, match="mimic must be one of coupled, independent"):
        read_urdf(URDF_HEAD + "</robot>", mimic="ignore")
    # a loop: every link has a parent
    text = ('<robot name="r">' + _link("a") + _link("b") + _joint("j1", "revolute", "a", "b", axis="0 0 1")
            + _joint("j2", "revolute", "b", "a", axis="0 0 1") + "</robot>")
    with pytest.raises(ModelError, match="root link"):
        read_urdf(text)


def test_floating_elementary():
    text = URDF_HEAD + _link("b") + _joint("fb", "floating", "base", "b") + "</robot>"
    m = read_urdf(text, floating="elementary")
    assert [(j.name, j.type) for j in m.coordinates()] == [
        ("fb_x", "T1"), ("fb_y", "T2"), ("fb_z", "T3"), ("fb_yaw", "R3"), ("fb_pitch", "R2"), ("fb_roll", "R1")]


def test_gravity_kept_and_name_collisions():
    m = Model("coll", gravity=(0.5, 0.0, -3.0))
    m.add_body("world", "ground", [Joint("a", "R1")], mass=1.0, com=(0, 0.1, 0), inertia=np.eye(3) * 0.01)
    m.add_body("world__a", "world", [Joint("b", "T2"), Joint("c", "R3")], mass=1.0,
               inertia=random_inertia(np.random.default_rng(0), 1.0))
    m.add_point("world", "world__a", (0.1, 0, 0))     # point named like a body
    m2 = read_urdf(write_urdf(m), name="coll")
    np.testing.assert_array_equal(m2.gravity, m.gravity)
    assert [p.name for p in m2.points] == ["world__point"]   # point links share the link namespace
    assert [b.name for b in m2.bodies] == ["world", "world__a"]
    _compare(m, m2, n=5, sensors=False)


def test_mjcf_text():
    m = humanoid29()
    import xml.etree.ElementTree as ET
    root = ET.fromstring(write_mjcf(m))
    names = [j.get("name") for j in root.iter("joint")]
    assert sorted(names) == sorted(j.name for j in m.coordinates())
    assert {s.get("name") for s in root.iter("site")} == {p.name for p in m.points}


def test_cli(tmp_path):
    m = random_tree(1)
    js = tmp_path / "m.json"
    m.save(js)
    urdf = tmp_path / "m.urdf"
    env = {"PYTHONPATH": str(ROOT)}
    import os
    env = {**os.environ, **env}
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "export", str(js), "-o", str(urdf)],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "back.json"
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "import", str(urdf), "--name", "back", "-o", str(out)],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    back = Model.load(out)
    assert back.name == "back" and [j.name for j in back.coordinates()] == [j.name for j in m.coordinates()]
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "--help"], capture_output=True, text=True, env=env)
    assert r.returncode == 0 and "export" in r.stdout and "import" in r.stdout
    bad = tmp_path / "bad.urdf"
    bad.write_text(URDF_HEAD + _link("b") + _joint("f", "floating", "base", "b") + "</robot>")
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "import", str(bad), "-o", str(out)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "joint 'f'" in r.stderr


def test_coman_round_trip(tmp_path):
    from mbs.loader import build_registered, registry
    if "coman" not in registry():
        pytest.skip("model 'coman' not registered yet")
    m = build_registered("coman")
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "export", "coman", "-o", str(tmp_path / "coman.urdf")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    m2 = read_urdf(tmp_path / "coman.urdf", name="coman_rt")
    assert [j.name for j in m2.coordinates()] == [j.name for j in m.coordinates()]
    assert sorted(p.name for p in m2.points) == sorted(p.name for p in m.points)
    m2.name = "coman"  # same package name for the comparison
    _compare(m, m2, n=10)


# ---- robots written elsewhere: mimic joints, reserved names, unphysical inertias ------
def _mimic_robot(multiplier=-2.0, offset=0.25, dynamics=""):
    """base -> a (j1, about z) -> b (j2 about -y, mimics j1) -> c (j3, prismatic)."""
    return (URDF_HEAD + _link("a") + _link("b") + _link("c")
            + _joint("j1", "revolute", "base", "a", axis="0 0 1", extra=dynamics)
            + _joint("j2", "revolute", "a", "b", "0.3 0 0", axis="0 -1 0",
                     extra=f'<mimic joint="j1" multiplier="{multiplier}" offset="{offset}"/>' + dynamics)
            + _joint("j3", "prismatic", "b", "c", "0.2 0 0", axis="1 0 0", extra=dynamics) + "</robot>")


def _rot_fk(q1, q2, q3):
    """Position of link c's origin: z-rotation q1, then 0.3 x, rotation -q2 about y, 0.2 + q3 along x."""
    R1, R2 = _rot_axis([0, 0, 1], q1), _rot_axis([0, -1, 0], q2)
    return R1 @ (np.array([0.3, 0, 0]) + R2 @ np.array([0.2 + q3, 0, 0]))


def test_mimic_coupled():
    m, report = import_urdf(_mimic_robot())
    assert report.mimic_mode == "coupled" and report.mimic == [("j2", "j1", -2.0, 0.25)]
    (c,) = m.constraints
    assert (c.name, c.kind, c.joint, c.master, c.ratio, c.offset) == ("j2__mimic", "coupling", "j2", "j1", -2.0, 0.25)
    assert m.joint("j2").q0 == 0.25        # starts on the coupling
    assert any("j2 = -2 * j1 + 0.25" in line for line in report.lines())
    m.add_point("tip", "c")
    eq = mbs.load(m, jit=False)
    assert eq.nh == 1 and eq.meta["preferred_dependent"] == ["j2"]
    assert MbsData(eq).dependent == [eq.joint_index("j2")]
    q = np.array([0.4, -2.0 * 0.4 + 0.25, 0.1])
    qd = np.array([1.5, -3.0, 0.2])
    h, J, jd = eq.constraints(q, qd)
    np.testing.assert_allclose(h, [0.0], atol=1e-15)
    np.testing.assert_allclose(J, [[2.0, 1.0, 0.0]])
    np.testing.assert_allclose(eq.sensor("tip", q, qd)["P"], _rot_fk(*q), atol=1e-14)
    h, _, _ = eq.constraints(np.array([0.4, 0.0, 0.0]), qd)
    np.testing.assert_allclose(h, [0.0 + 2.0 * 0.4 - 0.25])


def test_mimic_independent_and_dropped():
    m, report = import_urdf(_mimic_robot(), mimic="independent")
    assert not m.constraints and m.joint("j2").q0 == 0.0 and len(report.mimic) == 1
    assert any("independent" in line for line in report.lines())
    # a mimic tag on a fixed joint, and one naming a missing joint: one warning for both
    text = (URDF_HEAD + _link("a") + _link("b") + _link("c")
            + _joint("j1", "revolute", "base", "a", axis="0 0 1")
            + _joint("f", "fixed", "a", "b", extra='<mimic joint="j1"/>')
            + _joint("j3", "revolute", "b", "c", axis="0 0 1", extra='<mimic joint="nope"/>') + "</robot>")
    with pytest.warns(UserWarning) as record:
        m, report = import_urdf(text)
    assert len(record) == 1 and "'f' a fixed joint" in str(record[0].message) and "'nope'" in str(record[0].message)
    assert not m.constraints and [jn for jn, _ in report.dropped_mimic] == ["f", "j3"]
    with pytest.raises(ModelError, match=r"<mimic> tags that cannot apply \(strict\)"):
        read_urdf(text, strict=True)


def test_one_warning_for_dynamics(recwarn):
    m, report = import_urdf(_mimic_robot(dynamics='<dynamics damping="0.5" friction="0.1"/>'))
    msgs = [str(w.message) for w in recwarn.list]
    assert len(msgs) == 1 and "on 3 joints: j1, j2, j3" in msgs[0]
    assert report.damped == ["j1", "j2", "j3"]


def test_reserved_link_name_renamed():
    text = ('<robot name="r"><link name="ground"/>' + _link("arm")
            + _joint("j", "revolute", "ground", "arm", axis="0 1 0") + "</robot>")
    with pytest.warns(UserWarning, match="'ground' -> 'ground_link'"):
        m, report = import_urdf(text)
    assert report.renamed == {"ground": "ground_link"} and [b.name for b in m.bodies] == ["arm"]
    heavy = ('<robot name="r">' + _link("ground") + _link("ground_link") + _link("arm")
             + _joint("f", "fixed", "ground", "ground_link")
             + _joint("j", "revolute", "ground_link", "arm", axis="0 1 0") + "</robot>")
    with pytest.warns(UserWarning, match="'ground' -> 'ground_link_1'"):
        m = read_urdf(heavy)
    assert [b.name for b in m.bodies] == ["ground_link_1", "ground_link", "arm"]


def test_unphysical_inertias_one_warning():
    bad1 = (0.0, 0.0, 0.0, 0.0, 0.0, 3e-6)            # ANYmal's base: Ixx = Iyy = 0 < Izz
    bad2 = (0.01, 0.0, 0.0, 0.01, 0.0, -0.001)        # negative principal moment
    tiny = (1e-20, 0.0, 0.0, -1e-20, 0.0, 0.0)        # iCub: rounding-level, no warning
    text = (URDF_HEAD + _link("a", inertia=bad1) + _link("b", inertia=bad2) + _link("c", inertia=tiny)
            + _joint("j1", "revolute", "base", "a", axis="0 0 1")
            + _joint("j2", "revolute", "a", "b", axis="0 1 0")
            + _joint("j3", "revolute", "b", "c", axis="1 0 0") + "</robot>")
    with pytest.warns(UserWarning) as record:
        m, report = import_urdf(text)
    assert len(record) == 1
    msg = str(record[0].message)
    assert "2 links are physically invalid" in msg and "'a' inertia violates the triangle" in msg
    assert "'b' inertia is not positive semi-definite" in msg and "'c'" not in msg
    assert m.unphysical_ok == ["a", "b"] and sorted(report.unphysical) == ["a", "b"]
    with pytest.raises(ModelError, match="physically invalid links.*'a'.*'b'"):
        read_urdf(text, strict=True)
    # kept as written: at q = 0 every CoM is on the z axis of j1, so M[0, 0] is the sum of
    # the three Izz (3e-6 - 0.001 + 0): negative, as the file says
    eq = mbs.load(m, jit=False)
    np.testing.assert_allclose(eq.mass_matrix(np.zeros(3))[0, 0], 3e-6 - 0.001, rtol=1e-12)


def test_check_cli(tmp_path):
    import os
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    path = tmp_path / "r.urdf"
    path.write_text(_mimic_robot(dynamics='<dynamics damping="0.5"/>')
                    .replace('name="base"', 'name="ground"').replace('link="base"', 'link="ground"'))
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "check", str(path)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "3 bodies, 3 coordinates" in out and "mimic joints: 1, coupled" in out
    assert "j2 = -2 * j1 + 0.25" in out and "renamed: link 'ground' -> 'ground_link'" in out
    assert "ignored <dynamics damping/friction> of 3 joints: j1, j2, j3" in out
    assert "Warning" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "check", str(path), "--mimic", "independent"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0 and "independent: couplings dropped" in r.stdout
    path.write_text(URDF_HEAD + '<link name="b"/>' + _joint("j", "revolute", "base", "b", axis="0 0 1") + "</robot>")
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "check", str(path), "--strict"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "'b' ends a moving chain" in r.stderr
    r = subprocess.run([sys.executable, "-m", "mbs.urdf", "check", "--help"], capture_output=True, text=True, env=env)
    assert r.returncode == 0 and "--mimic" in r.stdout and "--strict" in r.stdout
