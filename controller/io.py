"""The controller's only contract with the simulator and the robot.

Inputs and outputs are flat float64 arrays with the index layout below, so compiled
code (the simulator's RK4 loop, a 1 kHz robot loop) can fill and read them; the
dataclasses are friendly Python views with ``to_array`` / ``from_array``.

Angle convention of the controller (Geyer's paper angles, radians;
geyer_reflex.md s.1):
  ankle phi_a = pi/2 at neutral, grows with plantarflexion,
  knee  phi_k = pi when straight, decreases with flexion,
  hip   phi_h = pi with thigh and trunk aligned, grows with extension.
Mapping from the CoMan joint angles (coman_controller.md s.1; robot: hip + =
extension, knee + = flexion, ankle + = plantarflexion, zero = straight leg, foot flat,
same signs on both legs; hip measured relative to the pelvis):
  phi_a = pi/2 + q_AnkSag,   phi_k = pi - q_KneeSag,   phi_h = pi + q_HipSag
  rates: dphi_a = qd_AnkSag, dphi_k = -qd_KneeSag,     dphi_h = qd_HipSag
Torque outputs are in the same paper convention (positive = towards a larger paper
angle); the robot references are tau_ank = tau_a, tau_knee = -tau_k, tau_hip = tau_h.

Other inputs: vertical ground reaction force under each foot [N] (>= 0 when loaded),
trunk pitch w.r.t. gravity [rad] (forward lean positive) and its rate [rad/s], as
measured (the controller adds the virtual-trunk offset itself, params.theta_offset).

Robot sensors (``SEN_*`` layout, :func:`sensors_to_inputs`): what the CoMan measures, in
robot units and signs, the same for the simulated robot (coman_model.interface reads
them from the plant, the report's virtual sensors, appendix A) and the real one (the
runtime decodes them from the robot's packets). :func:`sensors_to_inputs` is the one
mapping sensors -> controller inputs used by both (report s.6.2-6.3: only the interface
``user_compute_output`` / ``CoMan_compute`` changes between simulation and robot):
joint angles and rates in ROBOT_JOINTS order, the foot force sensors minus their
offsets (report s.6.2, 7.2.1: calibrated while the robot hangs; zero in simulation),
and the IMU trunk pitch and rate (the 3.77 deg virtual-trunk correction of report s.6.2
is added by the controller, params.theta_offset).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields

from .jit import jit as _jit  # the controller's njit options (controller.jit)
import numpy as np

from .layout import Offsets

# ---- input layout -------------------------------------------------------------------
INPUTS = Offsets("controller inputs")
IN_TIME = INPUTS.block("time", 1, "input time [s]")
IN_Q = INPUTS.block("q", 6, "angles: IN_Q + 3*leg + joint (joint 0 hip, 1 knee, 2 ankle) [rad]")
IN_Q_HIP_R, IN_Q_KNEE_R, IN_Q_ANK_R, IN_Q_HIP_L, IN_Q_KNEE_L, IN_Q_ANK_L = range(IN_Q, IN_Q + 6)
IN_QD = INPUTS.block("qd", 6, "rates: IN_QD + 3*leg + joint [rad/s]")
IN_QD_HIP_R, IN_QD_KNEE_R, IN_QD_ANK_R, IN_QD_HIP_L, IN_QD_KNEE_L, IN_QD_ANK_L = range(IN_QD, IN_QD + 6)
IN_GRF = INPUTS.block("grf", 2, "vertical foot force, IN_GRF + leg [N]")
IN_GRF_R, IN_GRF_L = IN_GRF, IN_GRF + 1
IN_THETA = INPUTS.block("theta", 1, "trunk pitch [rad], forward positive")
IN_DTHETA = INPUTS.block("dtheta", 1, "trunk pitch rate [rad/s]")
N_IN = INPUTS.size

# ---- output layout: torque references [N m], paper convention ----------------------
OUT_HIP_R, OUT_KNEE_R, OUT_ANK_R, OUT_HIP_L, OUT_KNEE_L, OUT_ANK_L = range(6)
N_OUT = 6         # OUT index = 3*leg + joint

# ---- robot sensor layout (robot convention, see the module docstring) ----------------
SENSORS = Offsets("robot sensors")
SEN_Q = SENSORS.block("q", 6, "joint angles [rad], ROBOT_JOINTS order")
SEN_QD = SENSORS.block("qd", 6, "joint rates [rad/s]")
SEN_TAU = SENSORS.block("tau", 6, "measured joint torques [N m] (logged, not a controller input)")
SEN_GRF = SENSORS.block("grf", 2, "raw vertical foot force sensors [N], right, left")
SEN_PITCH = SENSORS.block("pitch", 1, "IMU trunk pitch w.r.t. gravity [rad], forward lean positive")
SEN_PITCH_RATE = SENSORS.block("pitch_rate", 1, "its rate [rad/s]")
N_SEN = SENSORS.size

# robot joint order used by the mapping helpers
ROBOT_JOINTS = ("RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag")
#: names of the SEN_* entries (logs, plots)
SENSOR_NAMES = (tuple(f"q_{j}" for j in ROBOT_JOINTS) + tuple(f"qd_{j}" for j in ROBOT_JOINTS)
                + tuple(f"tau_{j}" for j in ROBOT_JOINTS) + ("grf_r", "grf_l", "pitch", "pitch_rate"))
assert len(SENSOR_NAMES) == N_SEN


@_jit
def robot_to_inputs(t, q_robot, qd_robot, grf_r, grf_l, theta, dtheta, inputs):
    """Fill ``inputs`` (length N_IN) from CoMan sagittal joint angles/rates.

    q_robot, qd_robot: [RHipSag, RKneeSag, RAnkSag, LHipSag, LKneeSag, LAnkSag] in
    rad and rad/s (robot convention). grf_*: vertical foot forces [N]; theta,
    dtheta: measured trunk pitch [rad] and rate [rad/s].
    """
    inputs[IN_TIME] = t
    for leg in range(2):
        j = 3 * leg
        inputs[IN_Q + j + 0] = math.pi + q_robot[j + 0]
        inputs[IN_Q + j + 1] = math.pi - q_robot[j + 1]
        inputs[IN_Q + j + 2] = 0.5 * math.pi + q_robot[j + 2]
        inputs[IN_QD + j + 0] = qd_robot[j + 0]
        inputs[IN_QD + j + 1] = -qd_robot[j + 1]
        inputs[IN_QD + j + 2] = qd_robot[j + 2]
    inputs[IN_GRF_R] = grf_r
    inputs[IN_GRF_L] = grf_l
    inputs[IN_THETA] = theta
    inputs[IN_DTHETA] = dtheta


@_jit
def sensors_to_inputs(t, sensors, grf_offset, inputs):
    """Fill ``inputs`` (N_IN) from robot ``sensors`` (N_SEN, SEN_* layout) at time t [s].

    grf_offset: (2,) foot force sensor offsets [N] subtracted from the raw readings
    (calibrated while the robot hangs, report s.7.2.1; zeros in simulation). The one
    mapping shared by the simulation interface and the robot runtime.
    """
    robot_to_inputs(t, sensors[SEN_Q:SEN_Q + 6], sensors[SEN_QD:SEN_QD + 6],
                    sensors[SEN_GRF] - grf_offset[0], sensors[SEN_GRF + 1] - grf_offset[1],
                    sensors[SEN_PITCH], sensors[SEN_PITCH_RATE], inputs)


@_jit
def outputs_to_robot(out, tau_robot):
    """Torque references (paper convention) -> robot [RHip, RKnee, RAnk, LHip, LKnee,
    LAnk]Sag references [N m] (positive = robot angle increases): knee sign flipped."""
    for leg in range(2):
        j = 3 * leg
        tau_robot[j + 0] = out[j + 0]
        tau_robot[j + 1] = -out[j + 1]
        tau_robot[j + 2] = out[j + 2]


@_jit
def robot_angles(inputs, q_robot):
    """Inverse of the angle part of robot_to_inputs (for logging/plots)."""
    for leg in range(2):
        j = 3 * leg
        q_robot[j + 0] = inputs[IN_Q + j + 0] - math.pi
        q_robot[j + 1] = math.pi - inputs[IN_Q + j + 1]
        q_robot[j + 2] = inputs[IN_Q + j + 2] - 0.5 * math.pi


@dataclass
class ControllerInputs:
    """Controller inputs, paper angle convention (see module docstring). Units: s, rad,
    rad/s, N."""
    time: float = 0.0
    hip_r: float = math.pi
    knee_r: float = math.pi
    ankle_r: float = 0.5 * math.pi
    hip_l: float = math.pi
    knee_l: float = math.pi
    ankle_l: float = 0.5 * math.pi
    dhip_r: float = 0.0
    dknee_r: float = 0.0
    dankle_r: float = 0.0
    dhip_l: float = 0.0
    dknee_l: float = 0.0
    dankle_l: float = 0.0
    grf_r: float = 0.0
    grf_l: float = 0.0
    theta: float = 0.0
    dtheta: float = 0.0

    def to_array(self, out: np.ndarray | None = None) -> np.ndarray:
        a = np.empty(N_IN) if out is None else out
        for i, f in enumerate(fields(self)):
            a[i] = getattr(self, f.name)
        return a

    @classmethod
    def from_array(cls, a) -> "ControllerInputs":
        a = np.asarray(a, dtype=float)
        if a.shape != (N_IN,):
            raise ValueError(f"expected shape ({N_IN},), got {a.shape}")
        return cls(*(float(v) for v in a))

    @classmethod
    def from_robot(cls, t, q_robot, qd_robot, grf_r, grf_l, theta, dtheta) -> "ControllerInputs":
        a = np.empty(N_IN)
        robot_to_inputs(float(t), np.asarray(q_robot, float), np.asarray(qd_robot, float),
                        float(grf_r), float(grf_l), float(theta), float(dtheta), a)
        return cls.from_array(a)


# field order must match the index constants
assert [f.name for f in fields(ControllerInputs)].index("grf_r") == IN_GRF_R
assert [f.name for f in fields(ControllerInputs)].index("dtheta") == IN_DTHETA


@dataclass
class ControllerOutputs:
    """Six sagittal torque references [N m], paper convention."""
    hip_r: float = 0.0
    knee_r: float = 0.0
    ankle_r: float = 0.0
    hip_l: float = 0.0
    knee_l: float = 0.0
    ankle_l: float = 0.0

    def to_array(self, out: np.ndarray | None = None) -> np.ndarray:
        a = np.empty(N_OUT) if out is None else out
        for i, f in enumerate(fields(self)):
            a[i] = getattr(self, f.name)
        return a

    @classmethod
    def from_array(cls, a) -> "ControllerOutputs":
        a = np.asarray(a, dtype=float)
        if a.shape != (N_OUT,):
            raise ValueError(f"expected shape ({N_OUT},), got {a.shape}")
        return cls(*(float(v) for v in a))

    def to_robot(self) -> np.ndarray:
        """Robot references [RHip, RKnee, RAnk, LHip, LKnee, LAnk]Sag [N m]."""
        t = np.empty(N_OUT)
        outputs_to_robot(self.to_array(), t)
        return t
