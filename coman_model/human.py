"""Geyer & Herr's 80 kg human walker: the reference model the reflex controller was
designed for (Geyer & Herr 2010, IEEE TNSRE 18(3):263; mechanics of Geyer's 2006 model
files, ``nms_model_MechInit.m`` / ``nms_model_ControlInit.m``, "H.Geyer, 5 October 2006").

Why it lives here: it is built from exactly the pieces of the CoMan runs (an
:class:`mbs.Model`, Geyer's ground contact of :mod:`coman_model.ground`, the plant
hooks, the controller interface of :mod:`coman_model.interface`), so a walk of the human
and a walk of the CoMan differ only in the model and its numbers. That is what makes it a
validation of the engine and the controller, and what the bridge study (human -> CoMan,
:func:`bridge_model`) needs. ``mbs`` stays robot-agnostic and ``controller`` stays free of
mechanics; the model is registered as ``human_walker`` in ``pyproject.toml``.

The model (planar, 7 segments, 9 coordinates, all lengths and masses [GM]):

======  ========  ========  ============================  ===========
segment length m  mass kg   centre of mass                I kg m^2
======  ========  ========  ============================  ===========
HAT     0.80      53.5      0.35 m above the hip          3.0
thigh   0.50      8.5       0.30 m above the knee         0.15
shank   0.50      3.5       0.30 m above the ankle        0.05
foot    0.20      1.25      0.14 m behind the ball        0.005
======  ========  ========  ============================  ===========

* Coordinates as the GroundWalker's, so the controller interface is the same: FB_T1
  (forward x), FB_T3 (height z of the hip), FB_R2 (HAT pitch about +y: forward lean
  positive, = the controller's trunk angle, the HAT's CoM being on the hip-trunk line),
  then RHipSag RKneeSag RAnkSag LHipSag LKneeSag LAnkSag, all about +y: hip positive =
  extension (Geyer's hip angle 180 deg + q), knee positive = flexion (180 deg - q),
  ankle positive = plantarflexion (90 deg + q); controller.io's mapping.
* Foot [GM]: the ball (fore-foot contact) and the heel 0.20 m apart, the ankle on the
  ball-heel line 0.16 m behind the ball (4 cm in front of the heel), the CoM 0.14 m
  behind the ball. So with the foot flat, the ankle is at ground level.
* The hips sit side by side at the base (their lateral offset is only for drawing; the
  model is planar).
* Points: ``{r,l}_heel``, ``{r,l}_ball`` (contact), ``{r,l}_sole`` (mid-foot, where the
  foot's contact wrench is applied), ``{r,l}_hip``, ``{r,l}_knee``, ``{r,l}_ankle``,
  ``hip_centre``, ``trunk_com``, ``head`` (drawing).
* No muscles in the model: the controller's Hill muscles (unscaled, Geyer's table) give
  the joint torques, applied by ideal torque sources (no SEA, no limit).
"""
from __future__ import annotations

import math

import numpy as np

from mbs.model import Model

_D = math.pi / 180.0

#: [GM] segment data: (length [m], mass [kg], CoM distance from the lower joint [m], I)
FOOT = dict(length=0.20, mass=1.25, ball_to_com=0.14, ball_to_ankle=0.16, inertia=0.005)
SHANK = dict(length=0.50, mass=3.5, com_from_lower=0.30, inertia=0.05)
THIGH = dict(length=0.50, mass=8.5, com_from_lower=0.30, inertia=0.15)
HAT = dict(length=0.80, mass=53.5, com_from_hip=0.35, inertia=3.0)
GRAVITY = 9.81          # [GM]
HIP_HALF_WIDTH = 0.1    # drawing only (planar model)
LEG_JOINTS = ("HipSag", "KneeSag", "AnkSag")

#: [GC] initial joint angles in Geyer's convention [rad]: (ankle, knee, hip)
GEYER_STANCE_ANGLES = (85 * _D, 175 * _D, 175 * _D)   # left leg (stance)
GEYER_SWING_ANGLES = (90 * _D, 175 * _D, 140 * _D)    # right leg (swing)
#: [GC] vx0: initial forward speed [m/s]
INITIAL_SPEED = 1.3


def _diag(i):
    """A planar segment's inertia as a 3x3 tensor (only I_yy acts in the sagittal plane;
    the other two moments are set equal so the tensor is physical)."""
    return np.diag([i, i, i])


def human_walker(name="human_walker", segments=None, gravity=GRAVITY):
    """The planar 80 kg walker as an mbs Model (9 coordinates).

    segments: optional overrides of the segment dicts {"foot": {...}, "shank": ...,
    "thigh": ..., "hat": ...} (used by the bridge study to scale the model; the generated
    equations keep every length and mass a run-time parameter anyway).
    """
    seg = dict(foot=dict(FOOT), shank=dict(SHANK), thigh=dict(THIGH), hat=dict(HAT))
    for k, v in (segments or {}).items():
        seg[k].update(v)
    f, s, t, h = seg["foot"], seg["shank"], seg["thigh"], seg["hat"]
    m = Model(name, gravity=(0.0, 0.0, -gravity))
    m.add_body("HAT", joints=[("FB_T1", "T1"), ("FB_T3", "T3"), ("FB_R2", "R2")],
               mass=h["mass"], com=(0.0, 0.0, h["com_from_hip"]), inertia=_diag(h["inertia"]))
    m.add_point("hip_centre", "HAT", (0.0, 0.0, 0.0))
    m.add_point("trunk_com", "HAT", (0.0, 0.0, h["com_from_hip"]))
    m.add_point("head", "HAT", (0.0, 0.0, h["length"]))
    ankle_x = f["ball_to_ankle"]       # ball is ankle_x in front of the ankle
    heel_x = f["length"] - ankle_x     # heel is heel_x behind the ankle
    for side, y in (("r", -HIP_HALF_WIDTH), ("l", HIP_HALF_WIDTH)):
        S = side.upper()
        thigh, shank, foot = f"{side}_thigh", f"{side}_shank", f"{side}_foot"
        m.add_body(thigh, "HAT", joints=[(f"{S}HipSag", "R2")], anchor=(0.0, y, 0.0),
                   mass=t["mass"], com=(0.0, 0.0, -(t["length"] - t["com_from_lower"])),
                   inertia=_diag(t["inertia"]))
        m.add_body(shank, thigh, joints=[(f"{S}KneeSag", "R2")], anchor=(0.0, 0.0, -t["length"]),
                   mass=s["mass"], com=(0.0, 0.0, -(s["length"] - s["com_from_lower"])),
                   inertia=_diag(s["inertia"]))
        m.add_body(foot, shank, joints=[(f"{S}AnkSag", "R2")], anchor=(0.0, 0.0, -s["length"]),
                   mass=f["mass"], com=(ankle_x - f["ball_to_com"], 0.0, 0.0),
                   inertia=_diag(f["inertia"]))
        m.add_point(f"{side}_hip", thigh, (0.0, 0.0, 0.0))
        m.add_point(f"{side}_knee", shank, (0.0, 0.0, 0.0))
        m.add_point(f"{side}_ankle", foot, (0.0, 0.0, 0.0))
        m.add_point(f"{side}_heel", foot, (-heel_x, 0.0, 0.0))
        m.add_point(f"{side}_ball", foot, (ankle_x, 0.0, 0.0))
        m.add_point(f"{side}_sole", foot, (0.5 * (ankle_x - heel_x), 0.0, 0.0))
    return m


def geyer_to_robot(ankle, knee, hip):
    """Robot joint angles (HipSag, KneeSag, AnkSag) [rad] from Geyer's (ankle, knee,
    hip) [rad]; the inverse of controller.io's mapping."""
    return hip - math.pi, math.pi - knee, ankle - 0.5 * math.pi


def initial_state(eq, speed=INITIAL_SPEED, sink=0.0, stance="l"):
    """(q, qd) of GH2010's start [GC]: left leg in stance at (ankle, knee, hip) = (85,
    175, 175) deg, right leg swinging forward at (90, 175, 140) deg, forward speed 1.3 m/s.

    What [GC] leaves open, chosen here (docs/validation.md):

    * the stance foot is flat on the ground, pressed in by ``sink`` [m] at both contact
      points (so the ground carries the body from t = 0); this fixes the trunk pitch:
      5 deg forward (HAT + hip + knee + ankle of the stance leg = 0), close to GH2010's
      theta_ref of 6 deg;
    * the HAT moves forward at ``speed`` without rotating; the stance foot is at rest
      (its joint rates are solved from the foot's Jacobian: x, z and pitch still), and the
      swing leg moves with the HAT (its joint rates are zero), so nothing slides or hits
      at t = 0. With the stance thigh vertical, this is mid-stance of the left leg and
      late swing of the right one.
    """
    q = np.zeros(eq.nq)
    qd = np.zeros(eq.nq)
    j = eq.joint_index
    st, sw = (("L", "R") if stance == "l" else ("R", "L"))
    for S, ang in ((st, GEYER_STANCE_ANGLES), (sw, GEYER_SWING_ANGLES)):
        qh, qk, qa = geyer_to_robot(*ang)
        q[j(f"{S}HipSag")], q[j(f"{S}KneeSag")], q[j(f"{S}AnkSag")] = qh, qk, qa
    # stance foot flat: the pitch angles along the chain add up to zero
    q[j("FB_R2")] = -(q[j(f"{st}HipSag")] + q[j(f"{st}KneeSag")] + q[j(f"{st}AnkSag")])
    s = st.lower()
    S_ = eq.all_sensors(q, qd)
    z = min(S_["P"][eq.point_index(f"{s}_{p}")][2] for p in ("heel", "ball"))
    q[j("FB_T3")] -= z + sink
    qd[j("FB_T1")] = speed
    S_ = eq.all_sensors(q, qd)
    J = S_["J"][eq.point_index(f"{s}_sole")]
    rows = [0, 2, 4]          # x, z translation and pitch rotation rows
    cols = [j(f"{st}{n}") for n in LEG_JOINTS]
    base = [j("FB_T1"), j("FB_T3"), j("FB_R2")]
    qd[cols] = np.linalg.solve(J[np.ix_(rows, cols)], -J[np.ix_(rows, base)] @ qd[base])
    return q, qd


#: fall: the hip below this height [m]; the CoMan's 0.35 m scaled by 1 / 0.427 (its
#: leg length ratio, report s.6.1), i.e. the same crouch relative to the leg
FALL_Z = 0.35 / 0.427


def actuators(eq):
    """Ideal, unlimited torque sources at the six leg joints (the muscles' torques)."""
    from . import sea
    from controller.io import ROBOT_JOINTS
    return [(jn, sea.KIND_IDEAL, 0.0, 0.0, dict(mode="ideal", tau_max=math.inf))
            for jn in ROBOT_JOINTS]


def walk_human(reflex=None, config=None, seed=0, noise=False, speed=INITIAL_SPEED,
               ground_kind="geyer80", ground_overrides=None, model="human_walker",
               fall_z=FALL_Z, params=None):
    """(data, hooks, meta) of the human walker under the reflex controller, like
    :func:`coman_model.walking.walk`.

    reflex: the 27 parameters of config.rules (None: nominal); config: a
    controller.ControllerConfig (None: :func:`controller.params.gh2010_config`, Geyer &
    Herr's rules, unscaled muscles); noise: 5 % stimulation noise at 10 Hz (report
    Table 5.1) on top of the config's noise_amp = 0; ground_kind: coman_model.ground
    parameter set (default GH2010's 80 kg values), ground_overrides: a dict of changes;
    params: model parameter array (None: the model's defaults, e.g. for scaled bodies).
    """
    import mbs
    import controller as ctrl
    from . import ground, plant, walking
    eq = model if isinstance(model, mbs.GeneratedModel) else mbs.load(model)
    cfg = config if config is not None else ctrl.params.gh2010_config()
    if noise:
        cfg = cfg.replace(noise_amp=0.05, noise_hold=0.1)
    reflex = (ctrl.default_reflex_params(cfg.rules) if reflex is None
              else ctrl.validate_reflex_params(reflex, cfg.rules))
    cparams = ctrl.build_params(reflex, cfg)
    gp = ground.ground_params(ground_kind, **(ground_overrides or {}))
    contacts = ground.contact_points(eq, three_d=False)
    mass = plant.total_mass(eq, params)
    sink = mass * GRAVITY / (2 * gp["k_gz"])  # one foot on two points carries the body
    q0, qd0 = initial_state(eq, speed=speed, sink=sink)
    acts = actuators(eq)
    data, hooks = walking.assemble(eq, acts, contacts, gp, cparams, q0, qd0, seed=seed,
                                   fall_z=fall_z, controller_dt=cfg.dt)
    if params is not None:
        data.params[:] = params
    meta = dict(scenario="human-walk", model_name=eq.name, total_mass=mass, control="torque",
                ground_set=ground_kind, ground_params=gp,
                actuated_joints=[a[0] for a in acts], sea_joints=[],
                contact_points=[c[0] for c in contacts], fall_z=fall_z,
                walk=dict(start="gh2010", initial_speed=speed, seed=int(seed),
                          noise=bool(noise), hold=0.0, initial_q=q0.tolist(),
                          initial_qd=qd0.tolist()),
                reflex_params=reflex, controller_config=cfg.to_dict(),
                muscles=list(ctrl.params.MUSCLE_NAMES),
                robot_joints=list(ctrl.io.ROBOT_JOINTS))
    return data, hooks, meta
