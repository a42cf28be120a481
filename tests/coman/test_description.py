"""CoMan description and variants against the spec (spec/coman.md sections 2, 4, 5, 8, 9, 14).

Numeric checks use the generated equations as plain Python (mbs.load(..., jit=False)):
no numba compile of the 29-coordinate model here.
"""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import mbs  # noqa: E402
from coman_model import description as D  # noqa: E402
from coman_model import variants as V  # noqa: E402

VARIANTS = ["coman", "coman_groundwalker", "coman_skywalker", "coman_skywalker_ropes"]


@pytest.fixture(scope="module")
def eq3d():
    return mbs.load("coman", jit=False)


@pytest.fixture(scope="module")
def eqgw():
    return mbs.load("coman_groundwalker", jit=False)


def _sensors(eq, q=None):
    q = eq.q0 if q is None else q
    P = np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3, 3)), np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3))
    eq.compiled.point_kinematics(np.asarray(q, float), np.zeros(eq.nq), eq.params, *P)
    return {n: (P[0][k], P[1][k]) for k, n in enumerate(eq.points)}


# ---- description ------------------------------------------------------------------------

@pytest.mark.parametrize("name", VARIANTS)
def test_variants_validate_and_are_registered(name):
    model = getattr(V, name)()
    assert model.name == name
    model.validate()
    assert mbs.loader.registry()[name] == f"coman_model.variants:{name}"


@pytest.mark.parametrize("forearms,waist", [("none", "urdf"), ("locked", "robotran"), ("locked", "urdf")])
def test_other_body_sets_validate(forearms, waist):
    model = D.build_coman(forearms=forearms, waist_links=waist).validate()
    assert len(model.coordinates()) == 29


def test_total_mass_matches_spec():
    # spec 2: 28.893 kg (23-DOF no-forearms URDF), 30.864 kg (forearm bodies, no hands);
    # both include the 10 g IMU dummy.
    assert D.build_coman().total_mass == pytest.approx(28.893, abs=5e-4)
    assert D.build_coman(forearms="locked").total_mass == pytest.approx(30.864, abs=5e-4)
    assert V.coman_groundwalker().total_mass == pytest.approx(28.893, abs=5e-4)


def test_whole_body_com_matches_spec_forearm_model():
    # spec 2: CoM at zero pose of the forearm model (with the two 0.3 kg SoftHand
    # placeholders, spec 6) = (-0.0006, -0.0001, +0.0204) m in the Waist frame.
    model = D.build_coman(forearms="locked")
    m, c = D.whole_body_com(model)
    hands = [np.array([0.005305, s * 0.1558, -0.120351]) for s in (-1, 1)]  # spec 5, RSoftHand
    c_all = (m * c + 0.3 * sum(hands)) / (m + 0.6)
    assert m + 0.6 == pytest.approx(31.464, abs=5e-4)
    np.testing.assert_allclose(c_all, [-0.0006, -0.0001, 0.0204], atol=6e-5)
    assert c_all[2] + D.HIP_HEIGHT == pytest.approx(0.537, abs=5e-4)  # "0.537 m above the sole"


def test_left_right_tables_are_mirror_images():
    for name, (m, com, inertia) in D.LINKS.items():
        if not name.startswith("R"):
            continue
        m2, com2, in2 = D.LINKS["L" + name[1:]]
        assert m2 == m
        np.testing.assert_allclose(com2, np.array(com) * [1, -1, 1], atol=1e-10)
        np.testing.assert_allclose(in2, np.array(inertia) * [1, -1, 1, 1, -1, 1], atol=1e-12)


def test_trunk_leg_offset_is_2cm():
    # report 6.2 / spec 14: the waist joint axes are 0.020281504 m ahead of the hip axes.
    model = D.build_coman()
    origin, _ = D.zero_pose_frames(model)
    hip_x = origin["RThighUpLeg"][0]
    assert hip_x == 0.0 and origin["LThighUpLeg"][0] == 0.0
    for body in ("DWL", "DWS", "DWYTorso"):
        assert origin[body][0] - hip_x == pytest.approx(0.020281504, abs=1e-12)
        assert origin[body][0] == pytest.approx(0.02, abs=1e-3)
    np.testing.assert_allclose(origin["DWYTorso"], [0.020282, 0, 0.166621], atol=1e-6)  # spec 5


def test_zero_pose_frames_match_spec_section5():
    origin, _ = D.zero_pose_frames(D.build_coman(forearms="locked"))
    spec5 = {  # spec 5, Waist frame
        "RHipMot": (0, -0.023, 0), "RThighUpLeg": (0, -0.0726, 0),
        "RThighLowLeg": (0, -0.0726, -0.1024), "RLowLeg": (0, -0.0726, -0.2258),
        "RFoot": (0, -0.0726, -0.4268), "RShp": (0.005305, -0.0825, 0.324329),
        "RShr": (0.005305, -0.1558, 0.324329), "RShy": (0.005305, -0.1558, 0.279521),
        "RElb": (0.020305, -0.1558, 0.144329), "RForearm": (0.005305, -0.1558, 0.036529),
        "RWrMot2": (0.005305, -0.1558, -0.050351), "LElb": (0.020305, 0.1558, 0.144329),
        "LFoot": (0, 0.0726, -0.4268), "imu_link": (-0.072, -0.0068, 0.044)}
    for body, xyz in spec5.items():
        np.testing.assert_allclose(origin[body], xyz, atol=1e-6, err_msg=body)


def test_point_positions_at_zero_pose(eqgw):
    s = _sensors(eqgw)
    base = np.array([0.0, 0.0, D.HIP_HEIGHT])
    assert D.HIP_HEIGHT == pytest.approx(0.5168, abs=1e-12)  # spec 2
    expect = {  # Waist frame (spec 5, 8, 9, 15)
        "r_ankle": (0, -0.0726, -0.4268), "l_ankle": (0, 0.0726, -0.4268),
        "r_leg_ft": (0, -0.0726, -0.4918), "l_leg_ft": (0, 0.0726, -0.4918),
        "r_sole": (0, -0.0726, -0.5168), "r_heel": (-0.06, -0.0726, -0.5168),
        "r_ball": (0.13, -0.0726, -0.5168), "l_heel": (-0.06, 0.0726, -0.5168),
        "l_ball": (0.13, 0.0726, -0.5168),
        "r_sole_front_left": (0.13, -0.0726 + 0.045, -0.5168),
        "r_sole_front_right": (0.13, -0.0726 - 0.045, -0.5168),
        "r_sole_back_left": (-0.06, -0.0726 + 0.045, -0.5168),
        "l_sole_back_right": (-0.06, 0.0726 - 0.045, -0.5168),
        "r_hip": (0, -0.0726, 0), "l_hip": (0, 0.0726, 0), "hip_centre": (0, 0, 0),
        "imu": (-0.072, -0.0068, 0.044),
        "trunk_com": (0.020281504 - 0.0358501, 1.8286043e-05, 0.16662052 + 0.117557148)}
    for name, xyz in expect.items():
        np.testing.assert_allclose(s[name][0] - base, xyz, atol=1e-6, err_msg=name)
    # foot length 19 cm (report 6.1), sole z = 0 at home: standing on the ground
    assert s["r_ball"][0][0] - s["r_heel"][0][0] == pytest.approx(0.19)
    # IMU axes (spec 9): IMU x along Waist +y, y along +z, z along +x
    np.testing.assert_allclose(s["imu"][1], [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-12)


def test_waist_lat_axis_is_tilted_20deg(eq3d):
    a = 0.3
    q = eq3d.q0.copy()
    q[eq3d.joint_index("WaistLat")] = a
    R = _sensors(eq3d, q)["trunk_com"][1]  # DWYTorso axes in the world
    u = np.array([math.cos(math.radians(20)), 0, math.sin(math.radians(20))])
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    R_expect = np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K
    np.testing.assert_allclose(R, R_expect, atol=1e-9)


def test_sign_conventions(eq3d):
    # spec 3: negative HipSag swings the leg forward, positive KneeSag flexes the knee
    q = eq3d.q0.copy()
    q[eq3d.joint_index("RHipSag")] = -0.3
    s = _sensors(eq3d, q)
    assert s["r_ankle"][0][0] > 0.1
    q = eq3d.q0.copy()
    q[eq3d.joint_index("RKneeSag")] = 0.3
    assert _sensors(eq3d, q)["r_ankle"][0][0] < -0.05


def test_composite_inertia_and_mass_in_generated_M(eq3d):
    # At the zero pose the base rotation joints R1 R2 R3 act about x, y, z through the
    # Waist origin: that block of M is the whole-body inertia about the Waist origin.
    model = V.coman()
    M = eq3d.mass_matrix(eq3d.q0)
    m, c = D.whole_body_com(model)
    np.testing.assert_allclose(M[:3, :3], m * np.eye(3), rtol=1e-12)
    I0 = D.composite_inertia(model)
    np.testing.assert_allclose(M[3:6, 3:6], I0, rtol=1e-9, atol=1e-12)
    # translation-rotation coupling: m [c]x (dp/dtheta of the CoM)
    cx = np.array([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
    np.testing.assert_allclose(M[:3, 3:6], -m * cx, atol=1e-10)
    # about the CoM: plausible for a 0.94 m, 29 kg child-size robot (y is the largest)
    Ic = D.composite_inertia(model, c)
    assert np.all(np.linalg.eigvalsh(Ic) > 0)
    assert 1.0 < Ic[1, 1] < 2.5 and Ic[2, 2] < 0.3


# ---- variants ---------------------------------------------------------------------------

def test_coordinates_of_each_variant():
    full = ["FB_T1", "FB_T2", "FB_T3", "FB_R1", "FB_R2", "FB_R3",
            "RHipSag", "RHipLat", "RHipYaw", "RKneeSag", "RAnkLat", "RAnkSag",
            "LHipSag", "LHipLat", "LHipYaw", "LKneeSag", "LAnkLat", "LAnkSag",
            "WaistLat", "WaistSag", "WaistYaw",
            "RShSag", "RShLat", "RShYaw", "RElbj", "LShSag", "LShLat", "LShYaw", "LElbj"]
    gw = ["FB_T1", "FB_T3", "FB_R2", "RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag"]
    sky = full[:6] + gw[3:]
    for name, names, nh, nl in (("coman", full, 0, 0), ("coman_groundwalker", gw, 0, 0),
                                ("coman_skywalker", sky, 2, 2), ("coman_skywalker_ropes", sky, 0, 2)):
        model = getattr(V, name)()
        assert [j.name for j in model.coordinates()] == names, name
        eq = mbs.load(name, jit=False)  # also checks generated/ matches the description
        assert eq.joints == names and eq.nq == len(names) and eq.nh == nh
        assert len(eq.meta["links"]) == nl
        # home: all joints 0 (report gives no angles), soles on the ground / hanging
        q0 = dict(zip(eq.joints, eq.q0))
        z0 = D.HIP_HEIGHT + (V.SKY_CLEARANCE if "sky" in name else 0.0)
        assert q0.pop("FB_T3") == pytest.approx(z0)
        assert all(v == 0.0 for v in q0.values())
    assert len(D.CORE_JOINTS) == 23


def test_groundwalker_frozen_joints_at_home():
    frozen = mbs.load("coman_groundwalker", jit=False).meta["frozen_joints"]
    for name in ["FB_T2", "FB_R1", "FB_R3", "RHipLat", "RHipYaw", "RAnkLat", "LHipLat",
                 "LHipYaw", "LAnkLat", "WaistLat", "WaistSag", "WaistYaw", "RShSag", "LElbj"]:
        assert frozen[name] == D.HOME.get(name, 0.0)
    # frozen at 0, WaistLat needs no tilt helpers; the 3D model keeps them (frozen)
    assert "WaistLat_tilt_in" not in frozen
    frozen3d = mbs.load("coman", jit=False).meta["frozen_joints"]
    assert frozen3d["WaistLat_tilt_in"] == pytest.approx(-math.radians(20), abs=1e-10)
    assert frozen3d["WaistLat_tilt_out"] == pytest.approx(math.radians(20), abs=1e-10)
    assert set(frozen3d) == {"WaistLat_tilt_in", "WaistLat_tilt_out", "imu_rz", "imu_rx"}


def test_groundwalker_compiled_mass_matrix_matches_interpreted(eqgw):
    eq = mbs.load("coman_groundwalker")  # numba (small model: fine to compile)
    q = eqgw.q0 + np.linspace(-0.3, 0.3, eqgw.nq)
    np.testing.assert_allclose(eq.mass_matrix(q), eqgw.mass_matrix(q), rtol=1e-12, atol=1e-14)


def test_groundwalker_M_equals_3d_M_restricted(eq3d, eqgw):
    rng = np.random.default_rng(0)
    for trial in range(2):
        q3 = eq3d.q0.copy()
        qg = eqgw.q0.copy()
        if trial:  # a non-home sagittal configuration as well
            for k, name in enumerate(eqgw.joints):
                v = qg[k] + rng.uniform(-0.4, 0.4)
                qg[k] = v
                q3[eq3d.joint_index(name)] = v
        idx = [eq3d.joint_index(n) for n in eqgw.joints]
        M3 = eq3d.mass_matrix(q3)
        Mg = eqgw.mass_matrix(qg)
        np.testing.assert_allclose(Mg, M3[np.ix_(idx, idx)], rtol=1e-10, atol=1e-12)
        c3 = eq3d.nonlinear_terms(q3, np.zeros(eq3d.nq))
        cg = eqgw.nonlinear_terms(qg, np.zeros(eqgw.nq))
        np.testing.assert_allclose(cg, c3[idx], rtol=1e-10, atol=1e-10)


def test_skywalker_ropes_at_home():
    sky = mbs.load("coman_skywalker", jit=False)
    h, J, _ = sky.constraints(sky.q0, np.zeros(sky.nq))
    np.testing.assert_allclose(h, 0.0, atol=1e-12)
    assert np.linalg.matrix_rank(J) == 2  # independent (not the redundant 2D pair)
    Z, _, _ = sky.link_kinematics(sky.q0, np.zeros(sky.nq))
    np.testing.assert_allclose(Z, V.ROPE_LENGTH, atol=1e-12)
    s = _sensors(sky)
    for side in "rl":
        assert s[f"{side}_heel"][0][2] == pytest.approx(V.SKY_CLEARANCE, abs=1e-12)
        fixed, neck = s[f"{side}_rope_fixed"][0], s[f"{side}_neck"][0]
        np.testing.assert_allclose(fixed - neck, [0, 0, V.ROPE_LENGTH], atol=1e-12)
    # the anchors are above the whole-body CoM: hanging at home is an equilibrium, so
    # gravity on the floating base (c[:6]) is balanced by the two vertical rope tensions
    # alone (the leg joints need their actuators' torque, as on the robot)
    m, com = D.whole_body_com(V.coman_skywalker())
    assert s["r_neck"][0][0] == pytest.approx(com[0], abs=1e-12)
    c = sky.nonlinear_terms(sky.q0, np.zeros(sky.nq))[:6]
    lam, res, *_ = np.linalg.lstsq(J[:, :6].T, c, rcond=None)
    np.testing.assert_allclose(J[:, :6].T @ lam, c, atol=1e-9)
    tension = np.abs(lam) * V.ROPE_LENGTH  # h = (|d|^2 - L^2)/2: rope force = lam d, |d| = L
    assert tension.sum() == pytest.approx(m * 9.81, rel=1e-9)
    assert np.all(tension > 0.45 * m * 9.81)
    ropes = mbs.load("coman_skywalker_ropes", jit=False)
    assert ropes.nh == 0 and ropes.points == sky.points


def test_generate_check_passes():
    out = subprocess.run([sys.executable, "-m", "mbs.generate", "--check", *VARIANTS],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr


def test_free_fall_and_positive_definite_M(eq3d, eqgw):
    # uniform gravity and no contact: the whole robot falls at -g, no joint accelerates
    for eq in (eq3d, eqgw):
        rng = np.random.default_rng(1)
        q = eq.q0 + rng.uniform(-0.3, 0.3, eq.nq)
        qdd = eq.forward_dynamics(q, np.zeros(eq.nq))
        expect = np.zeros(eq.nq)
        expect[eq.joint_index("FB_T3")] = -9.81
        np.testing.assert_allclose(qdd, expect, atol=1e-9)
        M = eq.mass_matrix(q)
        np.testing.assert_allclose(M, M.T, atol=1e-14)
        assert np.linalg.eigvalsh(M).min() > 0
