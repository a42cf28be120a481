"""Geyer & Herr's 80 kg human walker: the reference model the reflex controller was
designed for (Geyer & Herr 2010, IEEE TNSRE 18(3):263; mechanics of Geyer's 2006 model
files, ``nms_model_MechInit.m`` / ``nms_model_ControlInit.m``, "H.Geyer, 5 October 2006").

Why it lives here: it is built from exactly the pieces of the CoMan runs (an
:class:`mbs.Model`, Geyer's ground contact of :mod:`coman_model.ground`, the plant
hooks, the controller interface of :mod:`coman_model.interface`), so a walk of the human
and a walk of the CoMan differ only in the model and its numbers. That is what makes it a
validation of the engine and the controller, and what the bridge study (human -> CoMan,
:func:`bridge_walk`) needs. ``mbs`` stays robot-agnostic and ``controller`` stays free of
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
from pathlib import Path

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


def initial_state(eq, speed=INITIAL_SPEED, sink=0.0, stance="l", params=None):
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

    Works for any planar walker with the GroundWalker's coordinate names and
    ``{r,l}_heel``/``_ball``/``_sole`` points (the CoMan GroundWalker too); params: the
    model parameters (default the model's).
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
    S_ = eq.all_sensors(q, qd, params)
    z = min(S_["P"][eq.point_index(f"{s}_{p}")][2] for p in ("heel", "ball"))
    q[j("FB_T3")] -= z + sink
    qd[j("FB_T1")] = speed
    S_ = eq.all_sensors(q, qd, params)
    J = S_["J"][eq.point_index(f"{s}_sole")]
    rows = [0, 2, 4]          # x, z translation and pitch rotation rows
    cols = [j(f"{st}{n}") for n in LEG_JOINTS]
    base = [j("FB_T1"), j("FB_T3"), j("FB_R2")]
    qd[cols] = np.linalg.solve(J[np.ix_(rows, cols)], -J[np.ix_(rows, base)] @ qd[base])
    return q, qd


#: the walking parameter set (gh2010 rules), with its provenance: Geyer's nominal values
#: but theta_ref 4.6 deg instead of 6 deg (docs/validation.md says why)
WALK_PARAMS = Path(__file__).resolve().parent / "params" / "human_walk.json"
#: the human walker's default integration step [s] (docs/validation.md: converged against
#: dt = 2.5e-5 with Geyer's ground law unchanged)
DT = 2.5e-4


def ground_damping_cap(dt, foot=FOOT):
    """Cap [N s/m] of the vertical ground damping coefficient k_gz |z| / v_gz,max per
    contact point for an RK4 step dt [s] (coman_model.ground's c_gz_max).

    GH2010's law makes the damping grow with penetration: 1.3e4 N s/m per point under
    the body weight. On the foot's pitch mode about the ankle (I = 0.0055 kg m^2 with the
    ball 0.16 m away) that is an eigenvalue c r^2 / I = 6e4 /s, which explicit RK4
    integrates only for c < 2.78 I / (r^2 dt) = 0.597 / dt. The cap is 0.55 / dt (92 %
    of that) for dt <= 0.25 ms; at larger steps that value lets the foot ring, and the
    project's CoMan cap of 600 N s/m is used (coman_model.ground). Measured in
    docs/validation.md: the gait at dt = 2.5e-4 and 1e-4 matches the uncapped law at
    dt = 2.5e-5. ``foot``: the foot segment (FOOT keys); the bound scales with its
    pitch inertia about the ankle over the squared ankle-ball distance."""
    r = foot["ball_to_ankle"]
    i_ankle = foot["inertia"] + foot["mass"] * (foot["ball_to_ankle"] - foot["ball_to_com"]) ** 2
    limit = 2.78 * i_ankle / (r * r * dt)
    return 0.92 * limit if dt <= 2.5e-4 * (1 + 1e-9) else 600.0


def plant_soft_limits(cfg):
    """GH2010's joint soft limits as plant limits (coman_model.plant.set_soft_limits):
    the limit angles, stiffness and relaxation speed of the controller config `cfg`
    (scaled as controller.build_params scales them), for the six sagittal joints.

    Geyer's model applies them in the mechanics, continuously. Applied by the 1 ms
    controller instead (the report's CoMan choice, s.3.1.1), the limit's damping
    (c |dphi| / omega, about 1000 N m s/rad per rad beyond the limit) on a light foot is
    an explicit feedback with a 1 ms hold that diverges: the dynamically scaled walker's
    ankle torque blew up to 2e6 N m at t = 4.56 s that way (docs/validation.md)."""
    import controller as ctrl
    from controller.params import P_SOFT_C, P_SOFT_OMEGA
    p = ctrl.build_params(None, cfg)
    c, om = float(p[P_SOFT_C]), float(p[P_SOFT_OMEGA])
    rows = []
    for S in "RL":
        rows += [(f"{S}HipSag", 1.0, math.pi, cfg.hip_low, cfg.hip_up, c, om),
                 (f"{S}KneeSag", -1.0, math.pi, cfg.knee_low, cfg.knee_up, c, om),
                 (f"{S}AnkSag", 1.0, 0.5 * math.pi, cfg.ank_low, cfg.ank_up, c, om)]
    return rows


def without_controller_limits(cfg):
    """cfg with the controller's soft limits switched off (they act in the plant)."""
    inf = math.inf
    return cfg.replace(ank_low=-inf, ank_up=inf, knee_low=-inf, knee_up=inf, hip_low=-inf,
                       hip_up=inf)


def walk_params():
    """The shipped walking set (gh2010 rules) of :data:`WALK_PARAMS`."""
    import controller as ctrl
    return ctrl.load_reflex_params(WALK_PARAMS, "gh2010")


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
               fall_z=FALL_Z, params=None, dt=DT, foot=FOOT, soft_limits="plant"):
    """(data, hooks, meta) of the human walker under the reflex controller, like
    :func:`coman_model.walking.walk`.

    reflex: the 27 parameters of config.rules (None: the shipped walking set
    :func:`walk_params` for gh2010, the nominal set otherwise); dt: the RK4 step the run
    will use [s] (sets the ground damping cap, :func:`ground_damping_cap`); config: a
    controller.ControllerConfig (None: :func:`controller.params.gh2010_config`, Geyer &
    Herr's rules, unscaled muscles); noise: 5 % stimulation noise at 10 Hz (report
    Table 5.1) on top of the config's noise_amp = 0; ground_kind: coman_model.ground
    parameter set (default GH2010's 80 kg values), ground_overrides: a dict of changes;
    params: model parameter array (None: the model's defaults), e.g. from
    :func:`model_params` for scaled bodies, with ``foot`` their foot segment;
    soft_limits: "plant" (GH2010: in the mechanics, :func:`plant_soft_limits`) or
    "controller" (in the 1 ms controller, the report's CoMan choice).
    """
    import mbs
    import controller as ctrl
    from . import ground, plant, walking
    eq = model if isinstance(model, mbs.GeneratedModel) else mbs.load(model)
    cfg = config if config is not None else ctrl.params.gh2010_config()
    if noise:
        cfg = cfg.replace(noise_amp=0.05, noise_hold=0.1)
    if soft_limits not in ("plant", "controller"):
        raise ValueError("soft_limits must be 'plant' or 'controller'")
    limits = plant_soft_limits(cfg) if soft_limits == "plant" else []
    if limits:
        cfg = without_controller_limits(cfg)
    if reflex is None:
        reflex = walk_params() if cfg.rules == "gh2010" else ctrl.default_reflex_params(cfg.rules)
    reflex = ctrl.validate_reflex_params(reflex, cfg.rules)
    cparams = ctrl.build_params(reflex, cfg)
    gp = ground.ground_params(ground_kind, **{"c_gz_max": ground_damping_cap(dt, foot),
                                              **(ground_overrides or {})})
    contacts = ground.contact_points(eq, three_d=False)
    mass = plant.total_mass(eq, params)
    sink = plant.ground_sink(eq, 2, gp, params)  # one foot on two points carries the body
    q0, qd0 = initial_state(eq, speed=speed, sink=sink, params=params)
    acts = actuators(eq)
    data, hooks = walking.assemble(eq, acts, contacts, gp, cparams, q0, qd0, seed=seed,
                                   fall_z=fall_z, controller_dt=cfg.dt)
    plant.set_soft_limits(hooks.user, eq, limits)
    if params is not None:
        data.params[:] = params
    meta = dict(scenario="human-walk", model_name=eq.name, total_mass=mass, control="torque",
                ground_set=ground_kind, ground_params=gp,
                actuated_joints=[a[0] for a in acts], sea_joints=[],
                contact_points=[c[0] for c in contacts], fall_z=fall_z,
                soft_limits=soft_limits,
                walk=dict(start="gh2010", initial_speed=speed, seed=int(seed), dt=dt,
                          noise=bool(noise), hold=0.0, initial_q=q0.tolist(),
                          initial_qd=qd0.tolist()),
                reflex_params=reflex, controller_config=cfg.to_dict(),
                muscles=list(ctrl.params.MUSCLE_NAMES),
                robot_joints=list(ctrl.io.ROBOT_JOINTS))
    return data, hooks, meta


# ---- the bridge from the human to the CoMan (issue: what the human teaches) ----------------
#: dynamic scaling ratios of the report (s.6.1): leg length 0.427, mass 0.354
LAMBDA_L, LAMBDA_M = 0.427, 0.354
#: GH2010's 1.3 m/s start dynamically scaled to the CoMan: 1.3 sqrt(0.427) = 0.85 m/s
SCALED_SPEED = INITIAL_SPEED * math.sqrt(LAMBDA_L)


def scaled_segments(lambda_L=LAMBDA_L, lambda_M=LAMBDA_M):
    """Geyer's segments under dynamic similarity: lengths x lambda_L, masses x lambda_M,
    inertias x lambda_M lambda_L^2 (report s.6.1)."""
    out = {}
    for key, seg in (("foot", FOOT), ("shank", SHANK), ("thigh", THIGH), ("hat", HAT)):
        s = {}
        for k, v in seg.items():
            if k == "mass":
                s[k] = v * lambda_M
            elif k == "inertia":
                s[k] = v * lambda_M * lambda_L ** 2
            else:
                s[k] = v * lambda_L
        out[key] = s
    return out


#: the CoMan GroundWalker's right-leg bodies, by the joint that turns them: the thigh
#: (HipSag), the shank (KneeSag; with RFootmot, the ankle's lateral motor housing, held to
#: the shank by the GroundWalker's locked AnkLat joint) and the foot (AnkSag: RFoot alone)
COMAN_LEG_GROUPS = dict(thigh=("RHipMot", "RThighUpLeg", "RThighLowLeg"),
                        shank=("RLowLeg", "RFootmot"), foot=("RFoot",))


def _coman_composites():
    """(zero-pose body origins, {part: (mass [kg], CoM [m], pitch inertia about the CoM
    [kg m^2])}) of the CoMan GroundWalker's description: the three right-leg groups of
    COMAN_LEG_GROUPS and "hat", everything above the hips."""
    from .variants import coman_groundwalker
    from .description import zero_pose_frames
    m = coman_groundwalker()
    origin, rot = zero_pose_frames(m)
    bodies = {b.name: b for b in m.bodies}

    def composite(names):
        ms = np.array([bodies[n].mass for n in names])
        cs = np.array([origin[n] + rot[n] @ bodies[n].com for n in names])
        mass = ms.sum()
        com = (ms[:, None] * cs).sum(0) / mass
        iyy = sum(bodies[n].mass * ((c[0] - com[0]) ** 2 + (c[2] - com[2]) ** 2)
                  + (rot[n] @ bodies[n].inertia @ rot[n].T)[1, 1] for n, c in zip(names, cs))
        return mass, com, iyy
    leg = {n for g in COMAN_LEG_GROUPS.values() for n in g}
    leg |= {n.replace("R", "L", 1) for n in leg}
    parts = {k: composite(names) for k, names in COMAN_LEG_GROUPS.items()}
    parts["hat"] = composite([b.name for b in m.bodies if b.name not in leg])
    return origin, parts


def coman_segments():
    """The CoMan GroundWalker's segments on the human's topology: the thigh, shank and
    foot composites of COMAN_LEG_GROUPS about their joints in the zero pose, and the HAT
    = everything above the hips (a point on the hip axis; its CoM from the model).
    Lengths are the CoMan's joint spacings (thigh 0.2258 m, shank 0.201 m); the foot
    keeps Geyer's proportions scaled by the CoMan's leg length (its own, larger foot is
    the next bridge step)."""
    origin, parts = _coman_composites()
    joint_z = dict(thigh=origin["RHipMot"][2], shank=origin["RLowLeg"][2],
                   foot=origin["RFoot"][2])
    out = {}
    thigh_len = joint_z["thigh"] - joint_z["shank"]
    shank_len = joint_z["shank"] - joint_z["foot"]
    for key, length in (("thigh", thigh_len), ("shank", shank_len)):
        mass, com, iyy = parts[key]
        lower = joint_z[key] - length
        out[key] = dict(length=length, mass=mass, com_from_lower=com[2] - lower, inertia=iyy)
    mass, com, iyy = parts["foot"]
    s = (thigh_len + shank_len)  # the CoMan's leg length, Geyer's foot scaled by it
    out["foot"] = dict(length=FOOT["length"] * s, ball_to_com=FOOT["ball_to_com"] * s,
                       ball_to_ankle=FOOT["ball_to_ankle"] * s, mass=mass, inertia=iyy)
    mass, com, iyy = parts["hat"]
    # the HAT's CoM height above the hip axis (its small horizontal offset,
    # upper_body_com_offset, and the report's 3.77 deg virtual-trunk correction belong to
    # the CoMan step of the bridge, coman_morph_params)
    out["hat"] = dict(length=HAT["length"] * s, mass=mass,
                      com_from_hip=float(com[2] - origin["RHipMot"][2]), inertia=iyy)
    return out


def model_params(eq, segments):
    """The parameter array of the generated human model `eq` for other segment data
    (the generated equations keep every length, mass and inertia a parameter). Raises
    ValueError if a structural zero of `eq` would become non-zero."""
    from mbs.symbolic.tree import Tree
    layout = Tree(human_walker(eq.name, segments=segments)).params
    if list(layout.names) != list(eq.param_names):
        raise ValueError("segment overrides changed the model's parameter layout")
    values = np.array(layout.values)
    zeros = [n for n, v in zip(layout.names, values) if n in eq.meta["structural_zeros"] and v != 0]
    if zeros:
        raise ValueError(f"structural zeros of {eq.name} would change: {zeros}")
    return values


#: the bridge steps, human -> CoMan (docs/validation.md, "What it teaches about the CoMan")
BRIDGE_STEPS = {
    "B0": "Geyer's 80 kg human walker",
    "B1a": "the human scaled to the CoMan (lengths x 0.427, masses x 0.354), human delays",
    "B1b": "the same, delays and time constants scaled too (x sqrt(0.427))",
    "B2": "B1 with the CoMan's segment masses, lengths and inertias (Geyer's foot)",
    "B3": "the CoMan GroundWalker (its foot and trunk), ideal torque sources",
    "B4": "the CoMan GroundWalker with its SEA torque loops and 50 N m limit",
}


def froude_ground(lambda_L=LAMBDA_L, lambda_M=LAMBDA_M):
    """GH2010's 80 kg ground under dynamic similarity: stiffnesses x lambda_M / lambda_L,
    speeds x sqrt(lambda_L) (friction unchanged)."""
    from . import ground
    g = ground.ground_params("geyer80")
    kf, vf = lambda_M / lambda_L, math.sqrt(lambda_L)
    return dict(k_gz=g["k_gz"] * kf, k_gx=g["k_gx"] * kf, v_gz_max=g["v_gz_max"] * vf,
                v_gx_max=g["v_gx_max"] * vf, v_limit=g["v_limit"] * vf)


def bridge_config(scale_time, lambda_L=LAMBDA_L, lambda_M=LAMBDA_M, segments=None, **changes):
    """gh2010 controller of the scaled walkers: muscles scaled by (lambda_L, lambda_M),
    the stance threshold with the body weight, time scaled or not. segments: the
    walker's segments, when they are not Geyer's scaled: the load sensor's constants
    (leg weight below the thigh sheet, HAT weight) then follow them (config values are
    80 kg-equivalents: build_params multiplies them by lambda_M)."""
    import controller as ctrl
    base = ctrl.params.gh2010_config()
    if segments is not None:
        g = GRAVITY
        below = segments["foot"]["mass"] + segments["shank"]["mass"] + 0.8 * segments["thigh"]["mass"]
        changes = dict(load_offset=below * g / lambda_M,
                       load_norm=segments["hat"]["mass"] * g / lambda_M, **changes)
    return base.replace(lambda_L=lambda_L, lambda_M=lambda_M, scale_time=scale_time,
                        f_stance=base.f_stance * lambda_M, **changes)


def coman_foot_segment(eq, params=None):
    """The CoMan GroundWalker's foot as a FOOT-like dict for :func:`ground_damping_cap`:
    its pitch inertia about the ankle and the ankle-ball distance (zero pose); params:
    the model parameters (default the model's)."""
    p = eq.params if params is None else params
    S = eq.all_sensors(eq.q0, np.zeros(eq.nq), p)
    ankle, ball = (S["P"][eq.point_index(n)] for n in ("r_ankle", "r_ball"))
    r = float(np.hypot(*(ball - ankle)[[0, 2]]))
    i_ankle = 0.0
    for b in ("RFoot",):   # RFootmot turns with the shank (locked AnkLat)
        m = p[eq.param_index(f"m_{b}")]
        c = np.array([p[eq.param_index(f"l_{b}_{k}")] for k in "xz"])
        i_ankle += p[eq.param_index(f"In_{b}_yy")] + m * float(c @ c)
    return dict(inertia=i_ankle, mass=0.0, ball_to_ankle=r, ball_to_com=r)


def coman_gh2010_config(scale_time=True, **changes):
    """The gh2010 controller for the CoMan GroundWalker (bridge step B4, and the gait
    optimization's ``--rules gh2010``): muscles scaled to the CoMan (report s.6.1), time
    constants scaled too by default (the bridge's finding), the load sensor's constants
    from the CoMan's segments, the 3.77 deg virtual-trunk offset (report s.6.2), and the
    soft limits in the controller with the report's 50 ms filter (the robot's SEAs cannot
    apply an unfiltered limit torque; report s.3.1.1), and the report's 5 % stimulation
    noise held 0.1 s (Table 5.1; gh2010_config itself has none)."""
    cfg = bridge_config(scale_time, segments={**scaled_segments(), **coman_segments()})
    return cfg.replace(**{"theta_offset": 3.77 * _D, "soft_tau": 0.05, "noise_amp": 0.05,
                          "noise_hold": 0.1, **changes})


#: the segments B2 takes from the CoMan (the others stay Geyer's scaled)
SEGMENTS = ("foot", "shank", "thigh", "hat")


def blend_segments(toward_coman):
    """Segments between the scaled human (B1) and the CoMan's (B2): each value of segment
    k is (1 - a_k) x scaled human + a_k x CoMan, with a_k = toward_coman[k] in [0, 1]
    (missing keys: 0). The homotopy the gait continuation walks along (issue 12: the
    scaled human walks, the CoMan's mass distribution does not, so the controller is
    re-tuned in small steps between the two)."""
    bad = {k: a for k, a in toward_coman.items() if k not in SEGMENTS or not 0.0 <= a <= 1.0}
    if bad:
        raise ValueError(f"blend fractions must be in [0, 1] for segments {SEGMENTS}: {bad}")
    human, coman = scaled_segments(), coman_segments()
    out = {}
    for k in SEGMENTS:
        a = float(toward_coman.get(k, 0.0))
        out[k] = {n: (1.0 - a) * v + a * float(coman[k][n]) for n, v in human[k].items()}
    return out


#: the scaled walkers' RK4 step [s]: their time runs sqrt(0.427) = 0.65 x faster than the
#: human's, so half the human's step
SCALED_DT = 1.25e-4


def scaled_walk(toward_coman=None, reflex=None, seed=0, noise=False, scale_time=True,
                config_changes=None):
    """(data, hooks, meta, dt) of the dynamically scaled human walker (bridge step B1)
    with its segments blended toward the CoMan's (:func:`blend_segments`; None: B1 itself),
    gh2010 rules, Froude-scaled ground, GH2010's mid-stride start at the scaled speed.
    reflex: gh2010 parameters (default the shipped walking set); scale_time: the
    controller's time constants scaled by sqrt(0.427) (B1b) or not (B1a);
    config_changes: ControllerConfig fields to change."""
    import mbs
    reflex = walk_params() if reflex is None else reflex
    seg = blend_segments(toward_coman or {})
    cfg = bridge_config(scale_time, segments=seg, **(config_changes or {}))
    eq = mbs.load("human_walker")
    data, hooks, meta = walk_human(reflex=reflex, config=cfg, seed=seed, noise=noise,
                                   speed=SCALED_SPEED,
                                   ground_overrides=froude_ground(), model=eq,
                                   fall_z=FALL_Z * LAMBDA_L, params=model_params(eq, seg),
                                   dt=SCALED_DT, foot=seg["foot"])
    meta["bridge"] = dict(segments=seg, toward_coman=dict(toward_coman or {}),
                          scale_time=scale_time)
    return data, hooks, meta, SCALED_DT


def bridge_walk(step, reflex=None, seed=0, noise=False, scale_time=False, coman_parts=SEGMENTS):
    """(data, hooks, meta, dt) of one bridge step (BRIDGE_STEPS). reflex: gh2010
    parameters (default the shipped walking set); scale_time: for B2-B4, whether the
    controller's time constants are scaled (B1a: no, B1b: yes); coman_parts: for B2,
    which segments are the CoMan's (SEGMENTS, all by default; the others stay the
    scaled human's)."""
    if step not in BRIDGE_STEPS:
        raise ValueError(f"unknown bridge step {step!r} (have {sorted(BRIDGE_STEPS)})")
    reflex = walk_params() if reflex is None else reflex
    if step == "B0":
        return (*walk_human(reflex=reflex, seed=seed, noise=noise, dt=DT), DT)
    scale_time = {"B1a": False, "B1b": True}.get(step, scale_time)
    if step in ("B1a", "B1b", "B2"):
        parts = coman_parts if step == "B2" else ()
        data, hooks, meta, dt = scaled_walk({k: 1.0 for k in parts}, reflex, seed, noise,
                                            scale_time)
        meta["bridge"].update(step=step, coman_parts=list(parts))
        return data, hooks, meta, dt
    data, hooks, meta, dt = coman_walk(None, reflex, seed, noise,
                                       actuation="ideal" if step == "B3" else "sea",
                                       scale_time=scale_time)
    meta["bridge"] = dict(step=step, scale_time=scale_time)
    return data, hooks, meta, dt


# ---- the CoMan GroundWalker morphed from the bridge's B2 walker (the continuation's 2nd leg) ----
#: what :func:`coman_morph_params` morphs, each a fraction in [0, 1] (1: the real CoMan)
MORPHS = ("foot", "trunk")
#: the report's virtual-trunk offset for the CoMan's trunk CoM behind the hip (s.6.2) [rad]
COMAN_THETA_OFFSET = 3.77 * _D


def coman_morph_params(eq, morph):
    """Parameter array of the CoMan GroundWalker `eq` with its foot and trunk morphed
    toward B2's (Geyer's foot shape scaled by the CoMan's leg length, the upper body's
    CoM on the hip vertical). morph: {name: fraction} for MORPHS (missing: 1, the CoMan).

    * foot: the heel and ball contact points (and the sole's height) move between
      Geyer's scaled foot (ankle at ground level, heel 1.7 cm behind and ball 6.8 cm in
      front of it) and the CoMan's sole (9 cm below the ankle, heel 6 cm behind, ball
      13 cm in front); the foot's CoM moves with them from Geyer's place (on the sole
      line, 0.85 cm in front of the ankle) to the CoMan's (its inertia about its CoM
      is the CoMan's throughout);
    * trunk: the torso's CoM is moved forward so the upper body's CoM lies (1 - a) of
      the way onto the hip vertical (a = 1: the CoMan's 1.6 cm behind it).
    """
    bad = {k: a for k, a in morph.items() if k not in MORPHS or not 0.0 <= a <= 1.0}
    if bad:
        raise ValueError(f"morph fractions must be in [0, 1] for {MORPHS}: {bad}")
    p = eq.params.copy()
    ix = eq.param_index
    a = float(morph.get("foot", 1.0))
    s = coman_segments()["foot"]
    geyer = dict(heel_x=-(s["length"] - s["ball_to_ankle"]), ball_x=s["ball_to_ankle"], z=0.0)
    for side in "rl":
        for pt, gx in (("heel", geyer["heel_x"]), ("ball", geyer["ball_x"])):
            for axis, g in (("x", gx), ("z", geyer["z"])):
                i = ix(f"dpt_{side}_{pt}_{axis}")
                p[i] = (1.0 - a) * g + a * p[i]
        i = ix(f"dpt_{side}_sole_z")
        p[i] = (1.0 - a) * geyer["z"] + a * p[i]
    geyer_com = (s["ball_to_ankle"] - s["ball_to_com"], 0.0)
    for S in "RL":   # RFoot is the only body AnkSag turns; its frame is the ankle's
        for k, axis in enumerate("xz"):
            i = ix(f"l_{S}Foot_{axis}")
            p[i] = (1.0 - a) * geyer_com[k] + a * p[i]
    a = float(morph.get("trunk", 1.0))
    mass, dx = upper_body_com_offset()
    i = ix("l_DWYTorso_x")
    p[i] -= (1.0 - a) * dx * mass / p[ix("m_DWYTorso")]
    return p


def upper_body_com_offset():
    """(mass [kg], horizontal offset [m] of the CoM from the hip axis, + forward) of the
    CoMan GroundWalker above its hips (zero pose, description values)."""
    origin, parts = _coman_composites()
    mass, com, _ = parts["hat"]
    return float(mass), float(com[0] - origin["RHipMot"][0])


def coman_walk(morph=None, reflex=None, seed=0, noise=False, actuation="ideal",
               start="gh2010", initial_speed=None, config_changes=None, dt=2.5e-4,
               tau_max=math.inf, start_blend=0.0, push=None, soft_limits=None,
               sea_stiffness_scale=1.0, sea_ideal_share=0.0, soft_controller_share=None,
               scale_time=True, hand=None, start_servo=None, cap_dt=None):
    """(data, hooks, meta, dt) of the CoMan GroundWalker under the gh2010 controller with
    its foot and trunk morphed (:func:`coman_morph_params`; None: the real CoMan) and the
    virtual-trunk offset morphed with the trunk (0 -> 3.77 deg). actuation "ideal" (bridge
    step B3: ideal torque sources, GH2010's soft limits in the mechanics) or "sea" (B4:
    the SEA torque loops, 50 N m, soft limits in the controller with the report's 50 ms
    filter); start, initial_speed: :func:`coman_model.walking.walk` (default GH2010's
    mid-stride start at 0.85 m/s); config_changes: ControllerConfig fields to change;
    dt: the RK4 step [s] (sets the ground damping cap, unless cap_dt [s] is given: the
    step the cap is computed for, so that a convergence check can halve dt with the
    ground law unchanged, WalkSettings.refined); tau_max: the ideal sources' torque
    limit [N m] (the SEAs have their own 50 N m); start_blend: with start "blend", the
    fraction of the way from GH2010's mid-stride state to the home posture
    (:func:`coman_model.walking.walk`); push: a horizontal push on the trunk (dict of
    :func:`coman_model.perturb.push_spec` arguments); soft_limits: "plant" (GH2010's, in
    the mechanics) or "controller" (filtered, the report's robot choice); None: plant for
    ideal sources, controller for SEAs; sea_stiffness_scale: the SEAs' spring stiffness
    (and with it their torque-loop bandwidth) times this factor (1: the robot's);
    sea_ideal_share: share of the SEAs' joint torque applied as ideal sources of their
    references (0: the robot's SEAs; walking.walk); soft_controller_share: share w of the
    soft-limit stiffness in the controller (filtered), the rest (1 - w) in the plant;
    overrides soft_limits. The last three are homotopies from Geyer's ideal actuators to
    the robot's. scale_time: the controller's time constants scaled (the bridge's
    finding, :func:`coman_gh2010_config`); hand: a helping hand on the trunk for a home
    start (:func:`coman_model.perturb.hand_spec` arguments; walking.walk); start_servo:
    the report's start servo of the sagittal joints (walking.walk)."""
    import mbs
    from . import plant, walking
    morph = dict(morph or {})
    reflex = walk_params() if reflex is None else reflex
    eq = mbs.load("coman_groundwalker")
    p = coman_morph_params(eq, morph)
    gnd = froude_ground()
    gnd["c_gz_max"] = ground_damping_cap(dt if cap_dt is None else cap_dt,
                                         coman_foot_segment(eq, p))
    changes = dict(theta_offset=float(morph.get("trunk", 1.0)) * COMAN_THETA_OFFSET,
                   noise_amp=0.05 if noise else 0.0, **(config_changes or {}))
    cfg = coman_gh2010_config(scale_time, **changes)
    if soft_limits is None:
        soft_limits = "plant" if actuation == "ideal" else "controller"
    if soft_limits not in ("plant", "controller"):
        raise ValueError(f"soft_limits must be 'plant' or 'controller', got {soft_limits!r}")
    w = float(soft_limits == "controller") if soft_controller_share is None else float(soft_controller_share)
    if not 0.0 <= w <= 1.0:
        raise ValueError(f"soft_controller_share must be in [0, 1], got {soft_controller_share}")
    # GH2010's limits in the mechanics (like B0-B3) with share 1 - w of their stiffness
    limits = [row[:5] + (row[5] * (1.0 - w),) + row[6:] for row in plant_soft_limits(cfg)]
    limits = limits if w < 1.0 else []
    cfg = without_controller_limits(cfg) if w == 0.0 else cfg.replace(soft_c_80kg=cfg.soft_c_80kg * w)
    data, hooks, meta = walking.walk(model=eq, reflex=reflex, seed=seed, noise=noise,
                                     start=start, initial_speed=initial_speed, config=cfg,
                                     ground_kind="geyer80", ground_overrides=gnd,
                                     actuation=actuation, model_params=p,
                                     ideal_tau_max=tau_max, start_blend=start_blend,
                                     push=push, sea_stiffness_scale=sea_stiffness_scale,
                                     sea_ideal_share=sea_ideal_share, hand=hand,
                                     start_servo=start_servo)
    plant.set_soft_limits(hooks.user, eq, limits)
    meta["bridge"] = dict(morph=morph, actuation=actuation, soft_controller_share=w,
                          sea_stiffness_scale=sea_stiffness_scale,
                          sea_ideal_share=sea_ideal_share)
    return data, hooks, meta, dt
