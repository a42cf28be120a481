"""The start servo (coman_model.interface.start_servo_spec / start_servo): the report's
first walk initiation (s.3.2.1), a joint PD servo of the sagittal joints that hands over
to the reflexes."""
import dataclasses

import numpy as np
import pytest

from controller.io import ROBOT_JOINTS
from coman_model import interface, walking
from coman_model.optimize.evaluate import WalkSettings
from coman_model.optimize.space import get_space, servo_values
from coman_model.sea import ACT_W, A_DP, A_KP, A_QREF, A_TFF
from mbs.dirdyn import simulate

#: a symmetric squat that keeps the trunk upright (hip + knee + ankle = 0 per leg)
SQUAT = {"RHipSag": -0.15, "RKneeSag": 0.3, "RAnkSag": -0.15,
         "LHipSag": -0.15, "LKneeSag": 0.3, "LAnkSag": -0.15}


def test_spec_names_what_is_wrong():
    with pytest.raises(ValueError, match="missing \\['LAnkSag'\\]"):
        interface.start_servo_spec({k: v for k, v in SQUAT.items() if k != "LAnkSag"})
    with pytest.raises(ValueError, match="unknown \\['RElbow'\\]"):
        interface.start_servo_spec({**SQUAT, "RElbow": 0.0})
    with pytest.raises(ValueError, match="fade"):
        interface.start_servo_spec(SQUAT, fade=0.0)
    with pytest.raises(ValueError, match="not finite"):
        interface.start_servo_spec({**SQUAT, "RKneeSag": float("nan")})
    with pytest.raises(ValueError, match="exclude"):
        walking.walk(start_servo=dict(pose=SQUAT), hold=0.6, actuation="ideal")


def _blocks(user):
    return [interface.plant.ACT0 + int(user[interface.C_IACT + j]) * ACT_W for j in range(6)]


def test_servo_schedule_by_hand():
    """q_ref along a smoothstep to the pose, gains fading out and the reflex torque
    fading in over [t_release, t_release + fade], then the servo switches itself off."""
    t_ramp, t_rel, fade, kp, dp = 0.4, 0.6, 0.2, 250.0, 7.0
    data, hooks, meta = walking.walk(actuation="ideal", noise=False,
                                     start_servo=dict(pose=SQUAT, t_ramp=t_ramp, t_release=t_rel,
                                                      fade=fade, kp=kp, dp=dp))
    user = hooks.user.copy()
    tau = np.arange(1.0, 7.0)
    for t, s, w in ((0.0, 0.0, 0.0), (0.1, 0.15625, 0.0), (0.2, 0.5, 0.0), (0.5, 1.0, 0.0),
                    (0.65, 1.0, 0.25), (0.75, 1.0, 0.75)):
        interface.start_servo(t, user, tau)
        for j, a in enumerate(_blocks(user)):
            pose = SQUAT[ROBOT_JOINTS[j]]
            assert user[a + A_QREF] == pytest.approx(s * pose, abs=1e-12)   # home: q = 0
            assert user[a + A_KP] == pytest.approx((1 - w) * kp)
            assert user[a + A_DP] == pytest.approx((1 - w) * dp)
            assert user[a + A_TFF] == pytest.approx(w * tau[j])
        assert user[interface.SV_ON] == 1.0
    interface.start_servo(0.8, user, tau)
    assert user[interface.SV_ON] == 0.0
    assert all(user[a + A_KP] == 0.0 and user[a + A_TFF] == tau[j]
               for j, a in enumerate(_blocks(user)))


def test_servo_holds_the_pose_then_the_reflexes_drive():
    """A stiff servo squats the standing GroundWalker to the pose (within load / K_p),
    trunk upright; after the release the controller's references are the joint torques."""
    data, hooks, meta = walking.walk(actuation="ideal", noise=False,
                                     start_servo=dict(pose=SQUAT, t_ramp=0.3, t_release=0.7,
                                                      fade=0.05, kp=600.0, dp=2.0))
    run = simulate(data, hooks, t_end=0.65, dt=5e-4, save_every=2, meta=meta, progress=False)
    assert run.t[-1] == pytest.approx(0.65)
    for j, pose in SQUAT.items():
        assert run.joint(j)[-1] == pytest.approx(pose, abs=0.03), j
    assert abs(run.joint("FB_R2")[-1]) < 0.05
    assert interface.walk_stop(0.0, data.q, data.qd, data.ux, hooks.user) is False
    data2, hooks2, meta2 = walking.walk(actuation="ideal", noise=False,
                                        start_servo=dict(pose=SQUAT, t_ramp=0.1, t_release=0.1,
                                                         fade=0.02, dp=2.0))
    run2 = simulate(data2, hooks2, t_end=0.2, dt=5e-4, save_every=2, meta=meta2, progress=False)
    assert run2.meta["stop_reason"] == "t_end reached"
    user = np.asarray(run2.meta["user_final"])
    assert user[interface.SV_ON] == 0.0
    last = interface.C_TAU
    for j, a in enumerate(_blocks(user)):
        assert user[a + A_KP] == 0.0 and user[a + A_DP] == 0.0
        assert user[a + A_TFF] == user[last + j]
    assert meta2["walk"]["start_servo"]["t_release"] == 0.1


def test_start_servo_space_applies_to_fixed_reflex():
    space = get_space("start_servo")
    spec = interface.start_servo_spec(SQUAT, t_ramp=0.3, t_release=0.5, fade=0.1, kp=123.0)
    x = space.vector(servo_values(spec))
    reflex = {"marker": 1.0}
    s = WalkSettings(walker="coman-morph", space="start_servo", fixed_reflex=reflex,
                     start_servo=spec)
    r, s2 = space.walk_inputs(x, s)
    assert r is reflex
    assert s2.start_servo["pose"] == SQUAT and s2.start_servo["kp"] == 123.0
    assert s2.start_servo["t_release"] == 0.5
    with pytest.raises(ValueError, match="fixed_reflex"):
        space.walk_inputs(x, dataclasses.replace(s, fixed_reflex=None))
