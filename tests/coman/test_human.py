"""Geyer & Herr's 80 kg human walker (coman_model.human): the model against Geyer's
segment table, the initial state, the plant soft limits against the controller's law,
gait events on synthetic records, a 3 s walk (upright, forward, two GRF humps per
stance) and, marked slow, the 20 s walk at a human speed. CLI of the scenario and of the
gait study."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import mbs
from coman_model import gait, human, plant
from coman_model.walking import run_walk
from controller.hg_main import soft_limit_torque
from mbs.results import Run

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def eq():
    return mbs.load("human_walker")


def test_segments_and_points_are_geyers(eq):
    p = eq.params
    mass = sum(p[i] for i in eq.meta["body_mass_params"])
    assert mass == pytest.approx(80.0)                        # [GM] 53.5 + 2 (8.5 + 3.5 + 1.25)
    q = np.zeros(eq.nq)
    S = eq.all_sensors(q, np.zeros(eq.nq))
    P = {n: S["P"][eq.point_index(n)] for n in eq.points}
    assert P["r_hip"][2] - P["r_knee"][2] == pytest.approx(0.5)     # thigh
    assert P["r_knee"][2] - P["r_ankle"][2] == pytest.approx(0.5)   # shank
    assert P["r_ball"][0] - P["r_heel"][0] == pytest.approx(0.20)   # foot, ball to heel
    assert P["r_ball"][0] - P["r_ankle"][0] == pytest.approx(0.16)  # ankle 0.16 m from ball
    assert P["r_ankle"][2] == pytest.approx(P["r_heel"][2])          # on the ball-heel line
    assert P["trunk_com"][2] - P["hip_centre"][2] == pytest.approx(0.35)
    # HAT pitch moves the trunk forward: controller sign (forward lean positive)
    q[eq.joint_index("FB_R2")] = 0.1
    S = eq.all_sensors(q, np.zeros(eq.nq))
    assert S["P"][eq.point_index("trunk_com")][0] == pytest.approx(0.35 * math.sin(0.1))


def test_initial_state_is_geyers_mid_stride(eq):
    q, qd = human.initial_state(eq, speed=1.3, sink=0.005)
    from controller.io import robot_to_inputs, N_IN
    inp = np.zeros(N_IN)
    qr = np.array([q[eq.joint_index(n)] for n in
                   ("RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag")])
    robot_to_inputs(0.0, qr, np.zeros(6), 0.0, 0.0, 0.0, 0.0, inp)
    deg = np.degrees(inp[1:7])
    assert deg == pytest.approx([140, 175, 90, 175, 175, 85])   # [GC]: right swing, left stance
    S = eq.all_sensors(q, qd)
    for p in ("l_heel", "l_ball"):                 # stance foot flat, pressed in, at rest
        assert S["P"][eq.point_index(p)][2] == pytest.approx(-0.005, abs=1e-12)
        assert np.abs(S["V"][eq.point_index(p)]).max() < 1e-12
    assert min(S["P"][eq.point_index(p)][2] for p in ("r_heel", "r_ball")) > 0.1  # swing foot up
    assert qd[eq.joint_index("FB_T1")] == 1.3 and qd[eq.joint_index("FB_R2")] == 0.0
    assert math.degrees(q[eq.joint_index("FB_R2")]) == pytest.approx(5.0)


def test_plant_soft_limits_follow_geyers_law_in_robot_coordinates(eq):
    """plant_joint_forces adds -c (phi - up)(1 + dphi/omega) in Geyer's angle, mapped to
    the robot joint with its sign (knee: phi = 180 deg - q)."""
    from controller.params import gh2010_config
    rows = human.plant_soft_limits(gh2010_config())
    user = np.zeros(plant.USER_SIZE)
    plant.set_soft_limits(user, eq, rows)
    q = np.zeros(eq.nq)
    qd = np.zeros(eq.nq)
    j = eq.joint_index
    q[j("LKneeSag")] = math.radians(10.0)             # knee 170 deg: inside its limit
    q[j("RKneeSag")], qd[j("RKneeSag")] = math.radians(-3.0), -0.004  # 183 deg > 175
    q[j("LAnkSag")], qd[j("LAnkSag")] = math.radians(45.0), 0.1        # ankle 135 > 130
    q[j("RHipSag")] = math.radians(-30.0)            # hip 150 deg: no lower hip limit
    Qq = np.zeros(eq.nq)
    plant.plant_joint_forces(0.0, q, qd, np.zeros(0), user, Qq)
    c, om = 0.3 / math.radians(1), math.radians(1)
    knee_phi, knee_dphi = math.pi - q[j("RKneeSag")], -qd[j("RKneeSag")]
    want_knee = -(-c * (knee_phi - math.radians(175)) * (1 + knee_dphi / om))
    ank_phi = math.pi / 2 + q[j("LAnkSag")]
    want_ank = -c * (ank_phi - math.radians(130)) * (1 + qd[j("LAnkSag")] / om)
    want = np.zeros(eq.nq)
    want[j("RKneeSag")], want[j("LAnkSag")] = want_knee, want_ank
    assert Qq == pytest.approx(want, rel=1e-12, abs=1e-15)
    assert Qq[j("RKneeSag")] > 0     # pushes the knee back into flexion (robot + = flexion)
    assert want_ank == pytest.approx(soft_limit_torque(
        ank_phi, qd[j("LAnkSag")], math.radians(70), math.radians(130), c, om))


def _synthetic_run(grf_r, grf_l, dt=0.002, mass=80.0):
    n = len(grf_r)
    t = np.arange(n) * dt
    z = np.zeros((n, 1))
    return Run(t=t, q=z, qd=z, qdd=z, Qq=z, Qc=z, ux=z, channels={
        "grf": np.stack([grf_r, grf_l], 1), "waist_pos": np.stack([1.2 * t, 0 * t, 0 * t], 1)},
        meta={"total_mass": mass})


def test_gait_events_merge_brushes_and_drop_scuffs():
    n = 1000
    r = np.zeros(n)
    r[100:105] = 50.0      # heel brush, 8 ms before the strike: merged into the stance
    r[109:400] = 800.0
    r[600:610] = 50.0      # a 20 ms toe scuff in swing: dropped
    r[700:990] = 800.0
    run = _synthetic_run(r, np.zeros(n))
    st = [s for s in gait.stances(run) if s.leg == 0]
    assert [(s.i_on, s.i_off) for s in st] == [(100, 400), (700, 990)]
    (a, b, c), = gait.cycles(run, 0)
    assert (a, b) == (100, 700) and c.t_off == pytest.approx(0.8)


def test_stimulation_at_ceiling_counts_stance_and_swing_time():
    """Right leg in stance for samples 100-399 of 1000, left never; SOL (right) at the
    ceiling for 150 of those stance samples, HFL (left) at it for 250 of its swing
    samples, everything else at 0.5."""
    n = 1000
    r = np.zeros(n)
    r[100:400] = 800.0
    run = _synthetic_run(r, np.zeros(n))
    stim = np.full((n, 14), 0.5)
    stim[100:250, 0] = 1.0           # right SOL, half of the right stance
    stim[500:750, 7 + 6] = 1.0       # left HFL, in the left leg's swing
    run.channels["stim"] = stim
    sat = gait.stimulation_at_ceiling(run, t_from=0.0)
    # stance samples: 300 (right); swing samples: 700 (right) + 1000 (left)
    assert sat["stance"]["SOL"] == pytest.approx(100 * 150 / 300)
    assert sat["swing"]["HFL"] == pytest.approx(100 * 250 / 1700)
    assert sat["swing"]["SOL"] == 0 and sat["stance"]["HFL"] == 0
    late = gait.stimulation_at_ceiling(run, t_from=0.4)   # from sample 200 on
    assert late["stance"]["SOL"] == pytest.approx(100 * 50 / 200)


def test_grf_humps_on_a_synthetic_stance():
    n = 600
    x = np.linspace(0, 1, 300)
    f = 785 * (0.7 * np.sin(np.pi * x) + 0.6 * np.exp(-((x - 0.25) / 0.08) ** 2)
               + 0.6 * np.exp(-((x - 0.75) / 0.08) ** 2))
    r = np.zeros(n)
    r[100:400] = f
    run = _synthetic_run(r, np.zeros(n))
    h = gait.grf_humps(run, 0, t_from=0.0)
    assert h.shape == (1, 3)
    assert h[0, 0] > 785 and h[0, 2] > 785 and h[0, 1] < min(h[0, 0], h[0, 2])


@pytest.fixture(scope="module")
def walk3(tmp_path_factory):
    out = tmp_path_factory.mktemp("human3")
    data, hooks, meta = human.walk_human(seed=0, noise=True)
    run, s = run_walk(data, hooks, meta, 4.0, dt=human.DT, out=out)
    return out, run, s


def test_four_second_walk_upright_forward_with_two_grf_humps(walk3):
    out, run, s = walk3
    assert s["walked"] and not s["fell"]
    z = run["waist_pos"][:, 2]
    assert z.min() > 0.9                           # hip stays high (leg 1 m)
    assert s["distance"] > 3.6                     # 1.3 m/s start, forward throughout
    assert np.all(np.diff(run["waist_pos"][:, 0]) > 0)
    assert np.abs(np.degrees(run.q[:, 2])).max() < 20   # trunk upright
    assert s["n_strikes"] >= 4
    bw = 80 * 9.81
    humps = np.concatenate([gait.grf_humps(run, leg, t_from=1.0) for leg in range(2)])
    assert len(humps) >= 3
    assert np.all(humps[:, 0] > bw) and np.all(humps[:, 2] > bw)
    assert np.all(humps[:, 1] < humps[:, 0]) and np.all(humps[:, 1] < humps[:, 2])
    summary = json.loads((out / "summary.json").read_text())
    assert {"fell", "distance", "mean_speed"} <= set(summary)


def test_gait_study_cli_reads_the_run(walk3, tmp_path):
    out, run, s = walk3
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "human_study.py"), "gait",
                        str(out), "--t-from", "0.1", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "cadence" in r.stdout and (tmp_path / "gait_cycle.png").stat().st_size > 10_000
    g = json.loads((tmp_path / "gait.json").read_text())
    assert 0.9 < g["speed"] < 1.6


def test_human_walk_cli(tmp_path):
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "simulate.py"), "--help"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "human-walk" in r.stdout and "--no-noise" in r.stdout
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "simulate.py"), "human-walk",
                        "--t-end", "0.3", "--no-plots", "--out", str(tmp_path / "h")],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "h" / "summary.json").read_text())
    assert s["fell"] is False and s["distance"] > 0.3
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"S0_BAL": 0.05}))
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "simulate.py"), "human-walk",
                        "--params", str(bad), "--out", str(tmp_path / "x")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "missing parameters" in r.stderr
    for opt, val in (("--dt", "inf"), ("--dt", "3e-4"), ("--t-end", "nan")):
        r = subprocess.run([sys.executable, str(ROOT / "tools" / "simulate.py"), "human-walk",
                            opt, val, "--out", str(tmp_path / "y")],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and opt in r.stderr, (opt, val, r.stderr)


@pytest.mark.slow
def test_twenty_second_walk_at_human_speed():
    """20 s from Geyer's initial state, with noise: no fall, mean speed 1.1-1.5 m/s, two
    GRF humps above body weight in every stance after the start transient."""
    data, hooks, meta = human.walk_human(seed=1, noise=True)
    run, s = run_walk(data, hooks, meta, 20.0, dt=human.DT)
    assert s["walked"], s["outcome"]
    assert 1.1 <= s["mean_speed"] <= 1.5
    g = gait.summary(run, t_from=5.0)
    assert g["grf_two_humps_above_bw"] == 1.0
    assert 95 <= g["cadence"] <= 125 and 55 <= g["stance_percent"] <= 65


# ---- the continuation's walkers (issue 12) ---------------------------------------------------
def test_blend_segments_ends_and_bad_fraction():
    from coman_model import human
    assert human.blend_segments({}) == human.scaled_segments()
    full = human.blend_segments({k: 1.0 for k in human.SEGMENTS})
    coman = human.coman_segments()
    for k in human.SEGMENTS:
        for n, v in coman[k].items():
            assert full[k][n] == pytest.approx(float(v), rel=1e-12)
    with pytest.raises(ValueError, match="foot"):
        human.blend_segments({"foot": 1.5})


def test_coman_segments_are_the_bodies_each_joint_turns():
    """The CoMan's foot is the one body AnkSag turns (RFoot); the ankle's lateral motor
    housing (RFootmot, behind the locked AnkLat) belongs to the shank: two legs of
    thigh + shank + foot plus the HAT weigh the whole GroundWalker."""
    import mbs
    from coman_model import human, plant
    eq = mbs.load("coman_groundwalker")
    seg = human.coman_segments()
    assert seg["foot"]["mass"] == pytest.approx(eq.params[eq.param_index("m_RFoot")])
    legs = 2 * sum(seg[k]["mass"] for k in ("thigh", "shank", "foot"))
    assert legs + seg["hat"]["mass"] == pytest.approx(plant.total_mass(eq), rel=1e-12)


def test_morphed_coman_at_zero_is_the_scaled_walker_b2():
    """The CoMan GroundWalker with morph 0 (Geyer's foot shape and foot CoM, upper body
    CoM on the hip vertical) has the dynamics of the scaled human walker with the
    CoMan's segments (B2), up to the CoMan's millimetre CoM offsets off the leg axes:
    mass matrix and nonlinear terms within 1e-3 (relative) at random states, contact
    points equal."""
    import mbs
    from coman_model import human
    eh, eg = mbs.load("human_walker"), mbs.load("coman_groundwalker")
    assert eh.joints == eg.joints
    ph = human.model_params(eh, human.blend_segments({k: 1.0 for k in human.SEGMENTS}))
    pg = human.coman_morph_params(eg, dict(foot=0.0, trunk=0.0))
    rng = np.random.default_rng(3)
    for _ in range(5):
        q, qd = rng.uniform(-0.6, 0.6, eh.nq), rng.uniform(-2, 2, eh.nq)
        Mh, Mg = eh.mass_matrix(q, params=ph), eg.mass_matrix(q, params=pg)
        assert np.abs(Mh - Mg).max() <= 1e-3 * np.abs(Mh).max()
        ch, cg = eh.nonlinear_terms(q, qd, params=ph), eg.nonlinear_terms(q, qd, params=pg)
        assert np.abs(ch - cg).max() <= 1e-3 * np.abs(ch).max()
        Ph, Pg = eh.all_sensors(q, qd, ph)["P"], eg.all_sensors(q, qd, pg)["P"]
        for n in ("r_heel", "r_ball", "l_heel", "l_ball", "r_ankle"):
            np.testing.assert_allclose(Ph[eh.point_index(n)][[0, 2]],
                                       Pg[eg.point_index(n)][[0, 2]], atol=1e-12)


def test_morph_one_is_the_coman_and_trunk_zero_centres_the_upper_body():
    """morph 1 leaves the CoMan's parameters; trunk 0 moves the whole body's CoM forward
    by the upper body's offset (read from the generated mass matrix: M[z, pitch] =
    -sum m_i x_i about the base, an independent route to the CoM)."""
    import mbs
    from coman_model import human
    eq = mbs.load("coman_groundwalker")
    np.testing.assert_array_equal(human.coman_morph_params(eq, {}), eq.params)
    p0 = human.coman_morph_params(eq, dict(trunk=0.0))
    z, th = eq.joint_index("FB_T3"), eq.joint_index("FB_R2")
    q = np.zeros(eq.nq)
    shift = (eq.mass_matrix(q, params=eq.params)[z, th] - eq.mass_matrix(q, params=p0)[z, th])
    mass, dx = human.upper_body_com_offset()
    assert abs(shift) == pytest.approx(abs(dx) * mass, rel=1e-9)
    with pytest.raises(ValueError, match="trunk"):
        human.coman_morph_params(eq, dict(trunk=-0.1))
