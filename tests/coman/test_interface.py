"""Controller <-> plant interface (coman_model.interface, walking, tools/walk.py).

Fast (< 60 s warm): one hook call on a hand-made state, a 0.5 s noise-free walk start
replayed through controller.step, the fall stop, the CLI on a short run.
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import controller
from controller import io
from coman_model import interface, plant, sea, walking
from mbs.dirdyn import simulate

ROOT = Path(__file__).resolve().parents[2]


def _hook_once(q_vals, qd_vals, grf, t=0.0):
    data, hooks, meta = walking.walk(noise=False)
    eq = data.eq
    user = hooks.user.copy()
    q = np.zeros(eq.nq)
    qd = np.zeros(eq.nq)
    for name, v in q_vals.items():
        q[eq.joint_index(name)] = v
    for name, v in qd_vals.items():
        qd[eq.joint_index(name)] = v
    user[plant.U_GRF], user[plant.U_GRF + 1] = grf
    interface.walk_controller(t, q, qd, data.ux, user)
    return eq, user, meta


def test_mapping_round_trip_by_hand():
    qv = dict(FB_R2=0.05, RHipSag=-0.3, RKneeSag=0.5, RAnkSag=0.1,
              LHipSag=0.2, LKneeSag=0.05, LAnkSag=-0.25)
    qdv = dict(FB_R2=-0.4, RHipSag=1.0, RKneeSag=-2.0, RAnkSag=0.5,
               LHipSag=-0.7, LKneeSag=0.3, LAnkSag=0.9)
    eq, user, meta = _hook_once(qv, qdv, (180.0, 60.0), t=0.25)
    inp = user[interface.I0:interface.I0 + io.N_IN]
    # hand computation: phi_h = pi + q_hip, phi_k = pi - q_knee, phi_a = pi/2 + q_ank
    expect = np.zeros(io.N_IN)
    expect[io.IN_TIME] = 0.25
    expect[io.IN_Q_HIP_R], expect[io.IN_Q_KNEE_R], expect[io.IN_Q_ANK_R] = math.pi - 0.3, math.pi - 0.5, math.pi / 2 + 0.1
    expect[io.IN_Q_HIP_L], expect[io.IN_Q_KNEE_L], expect[io.IN_Q_ANK_L] = math.pi + 0.2, math.pi - 0.05, math.pi / 2 - 0.25
    expect[io.IN_QD_HIP_R], expect[io.IN_QD_KNEE_R], expect[io.IN_QD_ANK_R] = 1.0, 2.0, 0.5
    expect[io.IN_QD_HIP_L], expect[io.IN_QD_KNEE_L], expect[io.IN_QD_ANK_L] = -0.7, -0.3, 0.9
    expect[io.IN_GRF_R], expect[io.IN_GRF_L] = 180.0, 60.0
    expect[io.IN_THETA], expect[io.IN_DTHETA] = 0.05, -0.4   # FB_R2 > 0 = forward lean
    np.testing.assert_allclose(inp, expect, rtol=0, atol=1e-15)
    # the same controller period called directly
    params = controller.build_params(None, controller.ControllerConfig(noise_amp=0.0))
    state = np.zeros(controller.N_STATE)
    out = np.zeros(io.N_OUT)
    controller.reset(expect, state, params, 0)
    controller.step(expect, state, params, out)
    np.testing.assert_array_equal(user[interface.O0:interface.O0 + 6], out)
    assert np.abs(out).max() > 0.0
    # torque references of the six SEAs: hip and ankle as is, knee sign flipped
    acts = meta["actuated_joints"]
    sign = {"HipSag": 1.0, "KneeSag": -1.0, "AnkSag": 1.0}
    for k, name in enumerate(io.ROBOT_JOINTS):
        a = plant.ACT0 + acts.index(name) * sea.ACT_W
        assert user[a + sea.A_MODE] == sea.MODE_TORQUE
        assert user[a + sea.A_TFF] == sign[name[1:]] * out[k]
        assert user[interface.C_TAU + k] == sign[name[1:]] * out[k]


@pytest.fixture(scope="module")
def short_walk():
    data, hooks, meta = walking.walk(noise=False)
    run = simulate(data, hooks, t_end=0.5, dt=5e-4, save_every=2, meta=meta, progress=False)
    return run


def test_walk_start_finite_and_reproducible(short_walk):
    run = short_walk
    assert run.meta["stop_reason"] == "t_end reached"
    for arr in (run.q, run.qd, run["tau_ref_robot"], run["act"], run["f_mtu"]):
        assert np.isfinite(arr).all()
    assert run["waist_pos"][:, 2].min() > 0.45
    assert run["grf"][0].sum() == pytest.approx(run.meta["total_mass"] * 9.81, rel=0.05)
    # one record per controller period (1 ms); replay the recorded inputs
    inputs = run["ctrl_in"]
    np.testing.assert_allclose(np.diff(inputs[:, io.IN_TIME]), 1e-3, atol=1e-12)
    params = controller.build_params(None, controller.ControllerConfig(noise_amp=0.0))
    state = np.zeros(controller.N_STATE)
    out = np.zeros((len(inputs), io.N_OUT))
    controller.reset(inputs[0], state, params, 0)
    for i in range(len(inputs)):
        controller.step(inputs[i], state, params, out[i])
    np.testing.assert_array_equal(run["ctrl_out"], out)
    tau = np.zeros_like(out)
    for i in range(len(out)):
        io.outputs_to_robot(out[i], tau[i])
    np.testing.assert_array_equal(run["tau_ref_robot"], tau)
    # the SEA torque loops get these references (torque_ref channel: the clipped loop
    # reference; the controller of period k runs before the record at t = k ms)
    acts = run.meta["actuated_joints"]
    cols = [acts.index(j) for j in io.ROBOT_JOINTS]
    np.testing.assert_allclose(run["torque_ref"][:, cols], np.clip(tau, -50, 50), atol=1e-9)


def test_fall_stop_condition():
    data, hooks, meta = walking.walk(noise=False)
    hooks.user[interface.C_ON] = 0.0      # no controller: limp joints, the robot collapses
    run = simulate(data, hooks, t_end=3.0, dt=5e-4, save_every=10, meta=meta, progress=False)
    assert run.meta["stop_reason"] == "stop condition"
    assert run.meta["t_stop"] < 3.0
    z_final = run.meta["final_state"]["q"][data.eq.joint_index("FB_T3")]
    assert z_final < plant.FALL_Z
    assert run["waist_pos"][:, 2].min() >= plant.FALL_Z - 0.01   # stopped right there


def test_cli_short_run(tmp_path):
    out = tmp_path / "walk"
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "walk.py"), "--t-end", "0.3",
                        "--no-noise", "--out", str(out)], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    for png in ("walk_overview.png", "walk_torques.png", "walk_muscles.png", "walk_sticks.png"):
        assert (out / png).stat().st_size > 1000
    s = json.loads((out / "summary.json").read_text())
    assert s["stop_reason"] == "t_end reached" and not s["fell"]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["walk"]["noise"] is False


def test_cli_help_and_bad_params(tmp_path):
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "walk.py"), "--help"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "--params" in r.stdout and "--seed" in r.stdout
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"G_SOL": 1.0}))
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "walk.py"), "--t-end", "0.1",
                        "--params", str(bad), "--out", str(tmp_path / "x")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "missing parameters" in r.stderr
