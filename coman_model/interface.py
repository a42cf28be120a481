"""The controller <-> plant interface (the report's ``user_compute_output``, appendix A).

This is the only module that knows both worlds: the CoMan plant (:mod:`coman_model.plant`,
its ``user`` layout, q indices, SEA torque references) and the Hill-Geyer controller
(:mod:`controller`, its flat input / parameter / state / output arrays).

Compiled hooks (module-level ``@njit(cache=True)``, mbs.hooks signatures):

* :func:`walk_controller` ``(t, q, qd, ux, user)``, every controller period (1 ms):

  1. :func:`read_sensors` (the robot's sensors, ``controller.io`` SEN_* layout, the
     report's virtual sensors): sagittal joint angles and rates ``q[i], qd[i]`` of RHipSag RKneeSag RAnkSag LHipSag
     LKneeSag LAnkSag (q indices stored in ``user``), the vertical ground force per foot
     ``user[U_GRF], user[U_GRF + 1]`` [N] (written by ``plant_step_update`` at the last
     accepted step), and the trunk pitch ``theta = q[FB_R2] (+ q[WaistSag] in 3D)``
     and its rate. Sign: FB_R2 turns about +y (y to the left), which takes the trunk's
     z axis towards +x, so a positive FB_R2 is a forward lean, the controller's sign
     (``controller.io``: theta forward positive). The GroundWalker's upper body is
     frozen to the pelvis, so the pelvis pitch is the trunk pitch; the controller
     adds the 3.77 deg virtual-trunk offset itself.
     The measured joint torques are the SEA spring torques (report s.7.1.1).
  2. :func:`controller.io.sensors_to_inputs` (Geyer angles; the same function the robot
     runtime uses on the real sensors, foot force offsets zero here), on the first call
     :func:`controller.reset` with these very inputs and the stored seed (consistent
     initial muscle state and delay lines), then :func:`controller.step`;
  3. :func:`controller.io.outputs_to_robot` and the six references into
     ``user[ACT0 + k ACT_W + A_TFF]`` of the six sagittal SEA actuators (torque mode),
     held until the next period (zero-order hold).

  While ``t < user[U_HOLD_T]`` (optional start-up hold, report s.3.2.1: "a position
  controller on the sagittal joints ... stopped after 0.6 s") the controller runs but
  the actuators stay in their motor position loop; at the hold end they are switched to
  the torque loop.

* :func:`record_walk`: the plant channels (``plant_record``) followed by the controller
  channels of :func:`channels`.

``user`` layout: the controller's flags and joint tables inside the plant's free
controller area (:data:`CTRL`, nested in ``plant.CTRL``), then the controller's
parameters, state, inputs, outputs, sensors and the record columns of the controller
channels appended after the plant's layout (:data:`WALK`; ``print(WALK.describe())``
lists the whole walk array). The offsets are module constants derived from the layouts,
so the compiled hooks take no extra argument.
"""
from __future__ import annotations

import numpy as np
from numba import njit

import controller as _ctrl
from controller import hg_main as _hg
from controller.io import N_IN, N_OUT, ROBOT_JOINTS, IN_THETA, IN_DTHETA
from controller.io import (N_SEN, SEN_GRF, SEN_PITCH, SEN_PITCH_RATE, SEN_Q, SEN_QD, SEN_TAU,
                           outputs_to_robot, sensors_to_inputs)
from controller.params import N_PARAMS, N_MUSCLES

from . import plant, sea
from .plant import ACT0, U_GRF
from .sea import ACT_W, A_DP, A_KP, A_MODE, A_QREF, A_TFF, MODE_TORQUE, MODE_POSITION

N_STATE = _ctrl.N_STATE

# ---- controller block inside the plant's free controller area ---------------------------
CTRL = plant.LAYOUT.within(plant.CTRL, "walk controller flags and tables")
C_ON = CTRL.field("on", "1: the hook drives the actuators")
C_RESET = CTRL.field("reset_done", "0 until the first call has reset the controller")
C_SEED = CTRL.field("seed", "noise seed (integer stored as float)")
C_HOLD_T = CTRL.field("hold_t", "end of the start-up position hold [s] (<= t0: none)")
C_IPITCH = CTRL.field("q_pitch", "q index of FB_R2 (-1: absent)")
C_IWAIST = CTRL.field("q_waist", "q index of WaistSag (-1: absent)")
C_HOLDING = CTRL.field("holding", "1 while the start-up hold lasts")
C_IQ = CTRL.block("q_index", 6, doc="q index of robot joint j "
                  "(controller.io.ROBOT_JOINTS order)").offset
C_IACT = CTRL.block("actuator", 6, doc="actuator block number of robot joint j").offset
C_TAU = CTRL.block("tau_ref", 6, doc="last torque references, robot convention [N m]").offset

#: the controller's recorded channels after the plant's, in order (widths: :func:`channels`)
CHANNELS = ("tau_ref_robot", "stim", "act", "f_mtu", "stance", "ds", "ctrl_in", "ctrl_out",
            "stimulation", "activation", "l_ce", "muscle_force", "trunk_angle")

# ---- blocks appended after the plant layout ---------------------------------------------
WALK = plant.LAYOUT.extend("CoMan walk (controller) blocks")
P0 = WALK.block("params", N_PARAMS, doc="controller params (controller.params)").offset
S0 = WALK.block("state", N_STATE, doc="controller state (controller.hg_main S_*)").offset
I0 = WALK.block("inputs", N_IN, doc="last controller inputs (controller.io IN_*)").offset
O0 = WALK.block("outputs", N_OUT, doc="last controller outputs (paper convention)").offset
SEN0 = WALK.block("sensors", N_SEN, doc="robot sensors of the period "
                  "(controller.io SEN_*)").offset
GRF_OFF0 = WALK.block("grf_offset", 2, doc="foot force sensor offsets (zero: the simulated "
                      "sensors have none)").offset
#: the start servo (:func:`start_servo_spec`): a joint PD servo of the six sagittal
#: joints from the initial posture to a start pose, handing over to the reflexes
SERVO = WALK.block("start_servo", fields=("on", "t_ramp", "t_release", "fade", "kp", "dp"),
                   doc="start servo settings (on: 1 while it acts) [s], [N m/rad], [N m s/rad]")
SV_ON, SV_T_RAMP, SV_T_RELEASE, SV_FADE, SV_KP, SV_DP = (
    SERVO[n] for n in ("on", "t_ramp", "t_release", "fade", "kp", "dp"))
SV_Q_START = WALK.block("start_servo_q_start", 6, doc="servo start posture of robot joint j "
                        "(its model coordinate) [rad]").offset
SV_Q_POSE = WALK.block("start_servo_q_pose", 6, doc="servo target pose of robot joint j "
                       "[rad]").offset
RECORD = WALK.block("record_columns", fields=CHANNELS,
                    doc="first record column of each controller channel of record_walk")
(R_TAU_REF_ROBOT, R_STIM, R_ACT, R_F_MTU, R_STANCE, R_DS, R_CTRL_IN, R_CTRL_OUT,
 R_STIMULATION, R_ACTIVATION, R_L_CE, R_MUSCLE_FORCE, R_TRUNK_ANGLE) = (RECORD[n] for n in CHANNELS)
#: number of floats appended to the plant's user array
WALK_EXTRA = WALK.width

# state offsets of the recorded controller quantities
_S_STIM = _hg.S_STIM
_S_ACT = _hg.S_ACT
_S_F_MTU = _hg.S_F_MTU
_S_STANCE = _hg.S_STANCE
_S_DS = _hg.S_DS
_S_L_CE = _hg.S_L_CE


def channels(n_act, n_cont):
    """Recorded channels of :func:`record_walk`: the plant's, then
    ``tau_ref_robot`` (6, robot convention, RHip..LAnk), ``stim``, ``act``, ``f_mtu``
    (14 each, index leg*7 + muscle, muscles controller.params.MUSCLE_NAMES, leg 0
    right), ``stance`` (2), ``ds`` (2, finishing stance in double support),
    ``ctrl_in`` (N_IN, controller.io layout), ``ctrl_out`` (6, paper convention); then
    the muscle channels under their full names: ``stimulation``, ``activation`` (the
    same values as ``stim``, ``act``, kept under both names: the optimizer and older
    records use the short ones), ``l_ce`` [m], ``muscle_force`` [N] (14 each, the MTU
    force F_se, same values as ``f_mtu``), and ``trunk_angle`` (1, trunk pitch
    q[FB_R2] (+ q[WaistSag]) [rad], forward +, the controller's sensor)."""
    ch = dict(plant.channels(n_act, n_cont))
    ch.update(zip(CHANNELS, (6, N_MUSCLES, N_MUSCLES, N_MUSCLES, 2, 2, N_IN, N_OUT,
                             N_MUSCLES, N_MUSCLES, N_MUSCLES, N_MUSCLES, 1)))
    return ch


def set_record_columns(user):
    """Write the record columns of the plant's and the controller's channels for the
    actuator and contact counts in `user` (after a change of those counts too); returns
    the channel widths {name: width}."""
    ch = channels(int(user[plant.U_NACT]), int(user[plant.U_NCONT]))
    cols = plant.set_record_columns(user, ch)
    RECORD.fill(user, {name: cols[name] for name in CHANNELS})
    return ch


def controller_hooks(eq, params, seed=0, hold_t=-1.0, period=1e-3) -> plant.ControllerHooks:
    """The reflex controller as :func:`coman_model.plant.make_hooks` takes it: the hooks
    of this module, its channels, its WALK_EXTRA floats and their set-up
    (:func:`setup_user` with the flat controller ``params``, noise ``seed`` and start-up
    hold end ``hold_t`` [s]); period: the controller period [s]."""
    return plant.ControllerHooks(
        controller=walk_controller, record=record_walk, stop=walk_stop, channels=channels,
        period=period, extra=WALK_EXTRA,
        setup=lambda user: setup_user(user, eq, params, seed=seed, hold_t=hold_t))


def setup_user(user, eq, params, seed=0, hold_t=-1.0):
    """Fill the controller blocks of a plant ``user`` array made with
    ``plant.make_user(..., extra=WALK_EXTRA)`` (or more)."""
    if user.size < WALK.size:
        raise ValueError("user array too small: make it with extra=interface.WALK_EXTRA")
    params = np.asarray(params, dtype=float)
    if params.shape != (N_PARAMS,):
        raise ValueError(f"controller params must have shape ({N_PARAMS},)")
    acts = plant.actuated_joints(eq)
    user[C_ON] = 1.0
    user[C_RESET] = 0.0
    user[C_SEED] = float(int(seed))
    user[C_HOLD_T] = float(hold_t)
    user[C_HOLDING] = 0.0
    user[C_IPITCH] = eq.joint_index("FB_R2") if "FB_R2" in eq.joints else -1
    user[C_IWAIST] = eq.joint_index("WaistSag") if "WaistSag" in eq.joints else -1
    for j, name in enumerate(ROBOT_JOINTS):
        user[C_IQ + j] = eq.joint_index(name)
        user[C_IACT + j] = acts.index(name)
        user[C_TAU + j] = 0.0
    user[P0:P0 + N_PARAMS] = params
    user[S0:S0 + N_STATE] = 0.0
    user[I0:I0 + N_IN] = 0.0
    user[O0:O0 + N_OUT] = 0.0
    user[SEN0:SEN0 + N_SEN] = 0.0
    user[GRF_OFF0:GRF_OFF0 + 2] = 0.0
    user[SERVO.slice] = 0.0
    user[SV_Q_START:SV_Q_START + 6] = 0.0
    user[SV_Q_POSE:SV_Q_POSE + 6] = 0.0
    set_record_columns(user)


#: start servo defaults: gains [N m/rad], [N m s/rad] and times [s]
SERVO_KP = 300.0
SERVO_DP = 10.0


def start_servo_spec(pose, t_ramp=0.4, t_release=0.6, fade=0.1, kp=SERVO_KP, dp=SERVO_DP):
    """Checked start-servo settings: the report's first walk initiation (s.3.2.1: "a
    position controller on the sagittal joints ... Geyer's model at the same time. After
    a short time (0.6 s), we stopped the position controller"), with a target pose that
    need not be the start posture. The six sagittal joints servo from the initial
    posture to ``pose`` ({robot joint name: angle [rad]}, model coordinates, all six of
    controller.io.ROBOT_JOINTS) along a smoothstep of duration ``t_ramp`` [s] with gains
    ``kp`` [N m/rad], ``dp`` [N m s/rad], while the reflex controller already runs; from
    ``t_release`` [s] the servo hands over to the reflex torques linearly over ``fade``
    [s] (:func:`start_servo`). The actuators' torque limit applies to the sum. The PD
    acts inside the RK4 step, so its damping must suit the step: on the GroundWalker's
    light feet D_p = 10 N m s/rad is stable at 0.25 ms with the 50 N m limit, and
    diverges within 10 ms at 0.5 ms without it (2 N m s/rad is stable there)."""
    if not isinstance(pose, dict):
        raise ValueError(f"start servo: pose must be a dict {{joint: angle}}, got {type(pose).__name__}")
    unknown = sorted(set(pose) - set(ROBOT_JOINTS))
    missing = [j for j in ROBOT_JOINTS if j not in pose]
    if unknown or missing:
        raise ValueError(f"start servo: pose joints must be {ROBOT_JOINTS}; unknown {unknown}, "
                         f"missing {missing}")
    t_ramp, t_release, fade, kp, dp = (float(v) for v in (t_ramp, t_release, fade, kp, dp))
    bad = [n for n, v in (("t_ramp", t_ramp), ("t_release", t_release), ("fade", fade),
                          ("kp", kp), ("dp", dp)) if not (v >= 0.0 and np.isfinite(v))]
    if bad or fade <= 0.0 or t_ramp <= 0.0:
        raise ValueError(f"start servo: need t_ramp > 0, fade > 0 and t_release, kp, dp >= 0, "
                         f"all finite (bad: {bad or ['t_ramp' if t_ramp <= 0 else 'fade']})")
    out = {}
    for j in ROBOT_JOINTS:
        v = float(pose[j])
        if not np.isfinite(v):
            raise ValueError(f"start servo: pose of {j} is not finite ({pose[j]!r})")
        out[j] = v
    return dict(pose=out, t_ramp=t_ramp, t_release=t_release, fade=fade, kp=kp, dp=dp)


def setup_start_servo(user, q0, servo: dict | None):
    """Switch on the start servo of a walk's user array (after :func:`setup_user`) from
    the initial state's q0; servo: :func:`start_servo_spec` arguments (None: off)."""
    if servo is None:
        user[SV_ON] = 0.0
        return
    sp = start_servo_spec(**servo)
    user[SV_ON] = 1.0
    user[SV_T_RAMP], user[SV_T_RELEASE], user[SV_FADE] = sp["t_ramp"], sp["t_release"], sp["fade"]
    user[SV_KP], user[SV_DP] = sp["kp"], sp["dp"]
    for j, name in enumerate(ROBOT_JOINTS):
        user[SV_Q_START + j] = q0[int(user[C_IQ + j])]
        user[SV_Q_POSE + j] = sp["pose"][name]


@njit(cache=True)
def trunk_pitch(q, qd, user):
    """(pitch [rad], rate [rad/s]) of the trunk: q[FB_R2] (+ q[WaistSag] in 3D), the
    simulated IMU (see the module docstring for the sign)."""
    theta = 0.0
    dtheta = 0.0
    ip = int(user[C_IPITCH])
    if ip >= 0:
        theta += q[ip]
        dtheta += qd[ip]
    iw = int(user[C_IWAIST])
    if iw >= 0:
        theta += q[iw]
        dtheta += qd[iw]
    return theta, dtheta


@njit(cache=True)
def read_sensors(q, qd, ux, user, sensors):
    """The robot's sensors (controller.io SEN_* layout) from the plant state: sagittal
    joint angles and rates (q indices user[C_IQ + j]), SEA spring torques, the foot
    force sensors user[U_GRF] (plant step_update) and the trunk pitch
    q[FB_R2] (+ q[WaistSag] in 3D) and its rate, the IMU of the simulated robot."""
    for j in range(6):
        i = int(user[C_IQ + j])
        sensors[SEN_Q + j] = q[i]
        sensors[SEN_QD + j] = qd[i]
        sensors[SEN_TAU + j] = sea.measured_torque(user, ACT0 + int(user[C_IACT + j]) * ACT_W,
                                                   q, ux)
    theta, dtheta = trunk_pitch(q, qd, user)
    sensors[SEN_GRF] = user[U_GRF]
    sensors[SEN_GRF + 1] = user[U_GRF + 1]
    sensors[SEN_PITCH] = theta
    sensors[SEN_PITCH_RATE] = dtheta


@njit(cache=True)
def fill_inputs(t, q, qd, ux, user, inputs):
    """Controller inputs (controller.io layout) from the plant state: read_sensors, then
    controller.io.sensors_to_inputs (the mapping the robot runtime uses too)."""
    sensors = user[SEN0:SEN0 + N_SEN]
    read_sensors(q, qd, ux, user, sensors)
    sensors_to_inputs(t, sensors, user[GRF_OFF0:GRF_OFF0 + 2], inputs)


@njit(cache=True)
def walk_controller(t, q, qd, ux, user):
    """mbs controller hook: one Hill-Geyer period, torque references into the SEAs."""
    if user[C_ON] == 0.0:
        return
    inputs = user[I0:I0 + N_IN]
    params = user[P0:P0 + N_PARAMS]
    state = user[S0:S0 + N_STATE]
    out = user[O0:O0 + N_OUT]
    fill_inputs(t, q, qd, ux, user, inputs)
    if user[C_RESET] == 0.0:
        _ctrl.reset(inputs, state, params, int(user[C_SEED]))
        user[C_RESET] = 1.0
        if t < user[C_HOLD_T]:
            user[C_HOLDING] = 1.0
    _ctrl.step(inputs, state, params, out)
    tau = user[C_TAU:C_TAU + 6]
    outputs_to_robot(out, tau)
    holding = user[C_HOLDING] > 0.0
    if holding and t >= user[C_HOLD_T]:
        holding = False
        user[C_HOLDING] = 0.0
        for j in range(6):
            a = ACT0 + int(user[C_IACT + j]) * ACT_W
            user[a + A_MODE] = MODE_TORQUE
            user[a + A_KP] = 0.0
            user[a + A_DP] = 0.0
    if user[SV_ON] > 0.0:
        start_servo(t, user, tau)
        return
    for j in range(6):
        if not holding:
            user[ACT0 + int(user[C_IACT + j]) * ACT_W + A_TFF] = tau[j]


@njit(cache=True)
def start_servo(t, user, tau):
    """One controller period of the start servo (:func:`start_servo_spec`) on the six
    sagittal actuators: joint PD about q_ref(t) = q_start + s(t) (q_pose - q_start), s
    the smoothstep 3r^2 - 2r^3 of r = t / t_ramp (clipped to 1), with gains (1 - w) K_p,
    (1 - w) D_p, plus the share w of the reflex torques ``tau`` (robot convention); w
    rises linearly from 0 to 1 over [t_release, t_release + fade]. From then on the
    reflexes alone drive the joints, and the servo switches itself off."""
    t_rel = user[SV_T_RELEASE]
    fade = user[SV_FADE]
    w = 1.0
    if t < t_rel:
        w = 0.0
    elif t < t_rel + fade:
        w = (t - t_rel) / fade
    r = 1.0
    if t < user[SV_T_RAMP]:
        r = t / user[SV_T_RAMP]
    s = r * r * (3.0 - 2.0 * r)
    if w >= 1.0:
        user[SV_ON] = 0.0
    for j in range(6):
        a = ACT0 + int(user[C_IACT + j]) * ACT_W
        q0 = user[SV_Q_START + j]
        user[a + A_QREF] = q0 + s * (user[SV_Q_POSE + j] - q0)
        user[a + A_KP] = (1.0 - w) * user[SV_KP]
        user[a + A_DP] = (1.0 - w) * user[SV_DP]
        user[a + A_TFF] = w * tau[j]


@njit(cache=True)
def record_walk(t, q, qd, ux, user, row):
    """plant_record, then the controller channels (see :func:`channels`) at the columns
    of :data:`RECORD`."""
    plant.plant_record(t, q, qd, ux, user, row)
    c = int(user[R_TAU_REF_ROBOT])
    for j in range(6):
        row[c + j] = user[C_TAU + j]
    c_stim, c_act, c_f = int(user[R_STIM]), int(user[R_ACT]), int(user[R_F_MTU])
    for i in range(N_MUSCLES):
        row[c_stim + i] = user[S0 + _S_STIM + i]
        row[c_act + i] = user[S0 + _S_ACT + i]
        row[c_f + i] = user[S0 + _S_F_MTU + i]
    c_st, c_ds = int(user[R_STANCE]), int(user[R_DS])
    for leg in range(2):
        row[c_st + leg] = user[S0 + _S_STANCE + leg]
        row[c_ds + leg] = user[S0 + _S_DS + leg]
    c = int(user[R_CTRL_IN])
    for i in range(N_IN):
        row[c + i] = user[I0 + i]
    c = int(user[R_CTRL_OUT])
    for i in range(N_OUT):
        row[c + i] = user[O0 + i]
    c_stim, c_act = int(user[R_STIMULATION]), int(user[R_ACTIVATION])
    c_l, c_f = int(user[R_L_CE]), int(user[R_MUSCLE_FORCE])
    for i in range(N_MUSCLES):
        row[c_stim + i] = user[S0 + _S_STIM + i]
        row[c_act + i] = user[S0 + _S_ACT + i]
        row[c_l + i] = user[S0 + _S_L_CE + i]
        row[c_f + i] = user[S0 + _S_F_MTU + i]
    row[int(user[R_TRUNK_ANGLE])] = trunk_pitch(q, qd, user)[0]


@njit(cache=True)
def walk_stop(t, q, qd, ux, user):
    """Fall: waist below user[U_FALL_Z] (plant_stop), or a non-finite torque reference."""
    for j in range(6):
        v = user[C_TAU + j]
        if not (v == v) or abs(v) > 1e6:
            return True
    return plant.plant_stop(t, q, qd, ux, user)


def robot_torques(run):
    """(n, 6) torque references of a run, robot convention (recorded channel)."""
    return run["tau_ref_robot"]


__all__ = ["walk_controller", "record_walk", "walk_stop", "channels", "setup_user",
           "fill_inputs", "read_sensors", "WALK_EXTRA", "SEN0", "P0", "S0", "I0", "O0", "N_STATE", "MODE_POSITION",
           "IN_THETA", "IN_DTHETA", "sea"]
