"""The CoMan walking run: GroundWalker + SEA torque loops + Hill-Geyer reflex controller.

:func:`walk` returns ``(data, hooks, meta)`` for :func:`mbs.dirdyn.simulate`, like the
scenarios of :mod:`coman_model.scenarios`::

    from mbs.dirdyn import simulate
    from coman_model.walking import walk
    data, hooks, meta = walk(seed=0)                 # Table 5.2, noise on
    run = simulate(data, hooks, t_end=10.0, dt=5e-4, save_every=2, meta=meta, out="runs/walk")

Set-up
------
* Plant: ``model`` (default the 2D GroundWalker ``coman_groundwalker``), report Table 4.1
  ground, the six sagittal leg joints are SEAs under the torque loop (``tau_ref`` =
  controller output, no joint impedance); in the 3D ``coman`` every other joint is held
  at home by its motor position loop (the report's zero-position controller).
* Controller: :func:`controller.build_params` of ``reflex`` (default Table 5.2) and a
  :class:`controller.ControllerConfig` (``noise=False``: noise_amp = 0), copied into
  the ``user`` array (:mod:`coman_model.interface` layout). The controller is reset by
  the hook's first call at t0 with the inputs of the initial state (ground forces from
  the plant's step_update at t0), so its muscle state and delay lines are consistent.
* Initial state (``start``):

  - ``"home"`` (default): the home posture standing on the ground (sink removed),
    motionless, plus an optional forward base speed ``initial_speed``. This is what the
    report's Table 5.2 set was optimised for (report s.5.3.2: "the robot starts from
    home position, as will be the case with the tests we run"; s.3.2.1: the reflexes
    alone initiate the gait, the noise picks the first swing leg).
  - ``"hang"``: the model's own home state, motionless: for ``coman_skywalker`` the
    robot hanging from its neck ropes at rest (report s.7.1, 7.2.1: the robot is hung
    while the Hill muscles start and the foot sensors are calibrated).
  - ``"step"``: report s.4.3.2 ("launch the simulation with the CoMan already
    walking"; the report gives no saved state, so this is a documented choice): right
    leg forward, the legs spread by ``step_angle`` each way at the hip, feet flat,
    the left (rear) foot on the ground and the right heel ``heel_clearance`` above it;
    forward speed ``initial_speed`` (default 0.4 m/s, the report's target speed, Table
    5.1) with joint rates that keep the rear foot still (no impact at t0).

* ``hold``: optional start-up time [s] during which the sagittal joints stay in their
  motor position loop at the initial posture while the controller already runs
  (report s.3.2.1, 0.6 s); 0 (default): the controller drives the joints from t0.
"""
from __future__ import annotations


import numpy as np

import mbs
import controller as ctrl
from mbs.data import MbsData

from . import ground, interface, perturb, plant, sea
from .description import HIP_HEIGHT
from controller.io import ROBOT_JOINTS

#: the report's target walking speed [m/s] (Table 5.1), default of start="step"
TARGET_SPEED = 0.4
STARTS = ("home", "step", "gh2010", "hang", "blend")
#: sagittal actuation: the SEA torque loops of the robot, or ideal unlimited torque
#: sources (the controller's torques applied exactly, as in Geyer's model)
ACTUATIONS = ("sea", "ideal")


def _actuators(eq, q0, hold, actuation="sea", tau_max=np.inf, sea_stiffness_scale=1.0,
               ideal_share=0.0):
    out = []
    sag = set(ROBOT_JOINTS)
    for joint, kind, K, D in plant.actuator_table(eq, "hd"):
        if kind == sea.KIND_SEA and joint in sag:
            K *= sea_stiffness_scale
        if actuation == "ideal" and joint in sag:
            out.append((joint, sea.KIND_IDEAL, 0.0, 0.0, dict(mode="ideal", tau_max=tau_max)))
            continue
        q_ref = float(q0[eq.joint_index(joint)])
        if joint in sag and not hold:
            opts = dict(mode="torque", kp=0.0, dp=0.0, q_ref=q_ref,
                        ideal_share=ideal_share if kind == sea.KIND_SEA else 0.0)
        else:
            opts = sea.position_hold(K, D, q_ref)
        out.append((joint, kind, K, D, opts))
    return out


def _lowest_contact(eq, q, contacts, params=None):
    qd = np.zeros(eq.nq)
    S = eq.all_sensors(q, qd, params)
    return min(S["P"][eq.point_index(c[0])][2] for c in contacts)


def step_posture(eq, step_angle=0.2, knee=0.05, heel_clearance=0.005, speed=TARGET_SPEED,
                 sink=0.0):
    """(q, qd) of the 'step' start: right leg forward, left (rear) foot flat on the
    ground (pressed in by `sink`), right foot flat with its sole `heel_clearance` above
    the ground; base forward speed `speed` with the rear-leg joint rates that keep the
    rear foot still (solved from the sole Jacobian) and the front leg moving with the
    pelvis."""
    q = eq.q0.copy()
    j = eq.joint_index
    # left (rear, stance): hip extended, knee straight-ish, foot flat
    q[j("LHipSag")] = +step_angle
    q[j("LKneeSag")] = knee
    q[j("LAnkSag")] = -(step_angle + knee)
    # right (front, about to land): hip flexed, slight knee, foot flat
    q[j("RHipSag")] = -step_angle
    q[j("RKneeSag")] = knee
    q[j("RAnkSag")] = -(-step_angle + knee)
    qd = np.zeros(eq.nq)
    # put the rear sole at -sink
    iz = j("FB_T3")
    S = eq.all_sensors(q, qd)
    z_l = min(S["P"][eq.point_index(p)][2] for p in ("l_heel", "l_ball"))
    q[iz] -= z_l + sink
    S = eq.all_sensors(q, qd)
    z_r = min(S["P"][eq.point_index(p)][2] for p in ("r_heel", "r_ball"))
    if z_r < heel_clearance:  # lift the front foot: more knee flexion on the right
        for _ in range(50):
            q[j("RKneeSag")] += 0.005
            q[j("RAnkSag")] = -(-step_angle + q[j("RKneeSag")])
            S = eq.all_sensors(q, qd)
            z_r = min(S["P"][eq.point_index(p)][2] for p in ("r_heel", "r_ball"))
            if z_r >= heel_clearance:
                break
    # velocities: base x speed, base pitch rate 0, rear sole still (x, z, pitch)
    ix, ip = j("FB_T1"), j("FB_R2")
    qd[ix] = speed
    Jl = S["J"][eq.point_index("l_sole")]  # 6 x nq: translation rows 0..2, rotation 3..5
    rows = [0, 2, 4]
    cols = [j("LHipSag"), j("LKneeSag"), j("LAnkSag")]
    A = Jl[np.ix_(rows, cols)]
    b = -Jl[np.ix_(rows, [ix, ip])] @ qd[[ix, ip]]
    qd[cols] = np.linalg.solve(A, b)
    return q, qd


def assemble(eq, acts, contacts, ground_params, params, q0, qd0, seed=0, hold=0.0,
             fall_z=plant.FALL_Z, controller_dt=1e-3, push=None, hand=None):
    """(data, hooks) of a reflex-controlled walk of any planar walker model: the plant
    (actuators ``acts`` as for :func:`plant.make_user`, ground contact ``contacts`` with
    ``ground_params``), the controller (flat ``params`` of controller.build_params) wired
    through :mod:`coman_model.interface`, initial state (q0, qd0), motors (if any) at
    their joints and moving with them; push: optional horizontal push on the trunk, a
    dict of :func:`coman_model.perturb.push_spec` arguments (force [N], t_start [s],
    duration [s]); hand: optional helping hand on the trunk that starts the walk, a dict
    of :func:`coman_model.perturb.hand_spec` arguments."""
    forced = push is not None or hand is not None
    hooks = plant.make_hooks(eq, acts, contacts, ground_params, fall_z=fall_z,
                             controller=interface.controller_hooks(
                                 eq, params, seed, hold if hold > 0 else -1.0, controller_dt),
                             extra=perturb.PUSH_W if forced else 0,
                             ext_forces=perturb.push_ext_forces if forced else None,
                             ext_points=(perturb.push_point(push, hand),) if forced else None)
    if forced:
        perturb.setup_push(hooks.user, eq, push, hand)
    data = MbsData(eq, hooks.n_ux)
    data.q[:] = q0
    data.qd[:] = qd0
    # motors at their joints and moving with them
    data.ux = plant.initial_motor_states(hooks.user, data.q, hooks.n_ux, qd=data.qd)
    return data, hooks


def walk(model="coman_groundwalker", reflex=None, seed=0, noise=True, start="home",
         initial_speed=None, hold=0.0, config=None, ground_kind="coman",
         fall_z=plant.FALL_Z, step_angle=0.2, actuation="sea", ground_overrides=None,
         push=None, model_params=None, ideal_tau_max=np.inf, start_blend=0.0,
         sea_stiffness_scale=1.0, sea_ideal_share=0.0, hand=None, start_servo=None):
    """(data, hooks, meta) of a reflex-controlled walk (see the module docstring).

    reflex: dict of the 27 reflex parameters (None: Table 5.2), e.g. from
    controller.load_reflex_params(path); seed: noise seed (int); noise: stimulation
    noise on/off; start: 'home' | 'step' | 'hang' | 'gh2010' | 'blend'; initial_speed: forward base speed [m/s]
    (None: 0 for 'home', TARGET_SPEED for 'step'); hold: start-up position hold [s];
    config: a controller.ControllerConfig (default: the CoMan's); fall_z: stop height [m];
    start 'gh2010': Geyer & Herr's mid-stride state (coman_model.human.initial_state:
    left leg in stance, right leg swinging forward), forward speed initial_speed
    (default 1.3 sqrt(0.427) = 0.85 m/s, Geyer's 1.3 m/s dynamically scaled);
    actuation: 'sea' (the robot's torque loops) or 'ideal' (ACTUATIONS);
    ground_overrides: dict of coman_model.ground parameter changes; push: a horizontal
    push on the trunk (:func:`assemble`); model_params: the model's parameter array
    (None: its own), e.g. a morphed CoMan of :func:`coman_model.human.coman_walk`; the
    initial state and the total mass follow it ('home' then puts the lowest contact
    point at the ground instead of using the home hip height); ideal_tau_max: torque
    limit of the ideal sources [N m] (actuation 'ideal'; default none); start 'blend':
    the state (1 - start_blend) x the 'gh2010' start (at its default speed) +
    start_blend x the 'home' start (with initial_speed, default 0), lowered so its
    lowest contact point presses into the ground as much as the blend of the two
    starts' sinks (one foot carrying the body -> two feet): the homotopy of the gait
    continuation from a mid-stride start to standing (coman_model.optimize.continuation);
    sea_stiffness_scale: the sagittal SEAs' spring stiffness times this factor (their
    torque loops are designed for the stiffness they get; 1: the robot's);
    sea_ideal_share: share of each sagittal SEA's joint torque applied as an ideal source
    of its (clipped) reference instead of by its spring (0: the robot; a homotopy);
    hand: a helping hand on the trunk that starts the walk and lets go
    (:func:`coman_model.perturb.hand_spec` arguments; its ``share`` is the homotopy from
    an assisted to an unassisted home start); start_servo: the report's first walk
    initiation, a joint PD servo of the sagittal joints from the initial posture to a
    start pose that hands over to the reflexes
    (:func:`coman_model.interface.start_servo_spec` arguments; not with ``hold``).
    """
    if start not in STARTS:
        raise ValueError(f"start must be one of {STARTS}")
    if actuation not in ACTUATIONS:
        raise ValueError(f"actuation must be one of {ACTUATIONS}")
    if start_servo is not None:
        start_servo = interface.start_servo_spec(**start_servo)
        if hold > 0.0:
            raise ValueError("start_servo and hold exclude each other: both drive the "
                             "sagittal joints at the start")
    eq = model if isinstance(model, mbs.GeneratedModel) else mbs.load(model)
    missing = [n for n in ROBOT_JOINTS + ("FB_T1", "FB_T3", "FB_R2") if n not in eq.joints]
    if missing:
        raise ValueError(f"model {eq.name} lacks the joints {missing}")
    cfg = config if config is not None else ctrl.ControllerConfig()
    if not noise:
        cfg = ctrl.ControllerConfig.from_dict({**cfg.to_dict(), "noise_amp": 0.0})
    reflex = (ctrl.default_reflex_params(cfg.rules) if reflex is None
              else ctrl.validate_reflex_params(reflex, cfg.rules))
    params = ctrl.build_params(reflex, cfg)

    gp = ground.ground_params(ground_kind, **(ground_overrides or {}))
    contacts = ground.contact_points(eq)
    n_pts = len(contacts)
    mass = plant.total_mass(eq, model_params)
    sink = plant.ground_sink(eq, n_pts, gp, model_params)
    if start == "home":
        q0 = eq.q0.copy()
        if model_params is None:
            q0[eq.joint_index("FB_T3")] = HIP_HEIGHT - sink
        else:
            q0[eq.joint_index("FB_T3")] -= _lowest_contact(eq, q0, contacts, model_params) + sink
        qd0 = np.zeros(eq.nq)
        v0 = 0.0 if initial_speed is None else float(initial_speed)
        qd0[eq.joint_index("FB_T1")] = v0
    elif start == "hang":
        q0 = eq.q0.copy()
        qd0 = np.zeros(eq.nq)
        v0 = 0.0
    elif start == "step":
        v0 = TARGET_SPEED if initial_speed is None else float(initial_speed)
        q0, qd0 = step_posture(eq, step_angle=step_angle, speed=v0, sink=2 * sink)
    elif start == "gh2010":
        from . import human
        v0 = human.SCALED_SPEED if initial_speed is None else float(initial_speed)
        q0, qd0 = human.initial_state(eq, speed=v0, sink=2 * sink, params=model_params)
    else:
        from . import human
        c = float(start_blend)
        if not 0.0 <= c <= 1.0:
            raise ValueError(f"start_blend must be in [0, 1], got {start_blend}")
        qg, qdg = human.initial_state(eq, speed=human.SCALED_SPEED, params=model_params)
        qh = eq.q0.copy()
        qdh = np.zeros(eq.nq)
        qdh[eq.joint_index("FB_T1")] = 0.0 if initial_speed is None else float(initial_speed)
        q0, qd0 = (1.0 - c) * qg + c * qh, (1.0 - c) * qdg + c * qdh
        z = eq.joint_index("FB_T3")
        q0[z] -= _lowest_contact(eq, q0, contacts, model_params) + (2.0 - c) * sink
        v0 = float(qd0[eq.joint_index("FB_T1")])
    acts = _actuators(eq, q0, hold > 0.0, actuation, ideal_tau_max, sea_stiffness_scale,
                      sea_ideal_share)
    data, hooks = assemble(eq, acts, contacts, gp, params, q0, qd0, seed=seed, hold=hold,
                           fall_z=fall_z, controller_dt=cfg.dt, push=push, hand=hand)
    interface.setup_start_servo(hooks.user, q0, start_servo)
    if model_params is not None:
        data.params[:] = model_params
    meta = dict(scenario="walk", model_name=eq.name, total_mass=mass, control="torque",
                ground_set=ground_kind, ground_params=gp,
                actuated_joints=[a[0] for a in acts],
                sea_joints=[a[0] for a in acts if a[1] == sea.KIND_SEA],
                contact_points=[c[0] for c in contacts], fall_z=fall_z,
                walk=dict(start=start, initial_speed=v0, seed=int(seed), noise=bool(noise),
                          actuation=actuation,
                          push=None if push is None else perturb.push_spec(**push),
                          hand=None if hand is None else perturb.hand_spec(**hand),
                          start_servo=start_servo,
                          hold=float(hold), step_angle=step_angle if start == "step" else None,
                          start_blend=float(start_blend) if start == "blend" else None,
                          initial_q=q0.tolist(), initial_qd=qd0.tolist()),
                reflex_params=reflex, controller_config=cfg.to_dict(),
                muscles=list(ctrl.params.MUSCLE_NAMES), robot_joints=list(ROBOT_JOINTS))
    return data, hooks, meta


def summarize(run, min_stance=0.05, min_swing=0.05):
    """Walking figures of a Run: duration, distance and mean speed of the waist, foot
    strikes (swing -> stance transitions of the controller's stance flag, debounced:
    the foot must have been in swing >= min_swing and stays in stance >= min_stance
    [s]), step length (median forward distance between successive strikes of
    alternate feet, measured at the striking foot's sole)."""
    t = run.t
    x = run["waist_pos"][:, 0]
    z = run["waist_pos"][:, 2]
    st = run["stance"] if "stance" in run.channels else (run["grf"] > 20.0).astype(float)
    strikes = []
    for leg in range(2):
        on = st[:, leg] > 0.5
        edges = np.flatnonzero(np.diff(on.astype(int)))
        # runs of constant state; a run shorter than its minimum (a flicker of the flag
        # at lift-off, a bounce at touch-down) belongs to the state before it. A strike
        # is the touch-down that ends the last full swing before a full stance.
        clean = []                        # [stance?, end of its last full swing run]
        for a, b in zip(np.r_[0, edges + 1], np.r_[edges + 1, len(on)]):
            dur = t[min(b, len(t) - 1)] - t[a]
            short = dur < (min_stance if on[a] else min_swing) and b < len(on)
            if not clean or not (short or clean[-1][0] == on[a]):
                clean.append([bool(on[a]), None])
            if not on[a] and not short:
                clean[-1][1] = int(b)
        for (was_stance, swing_end), (stance, _) in zip(clean[:-1], clean[1:]):
            if stance and not was_stance and swing_end is not None and swing_end < len(on):
                strikes.append((float(t[swing_end]), leg, swing_end))
    strikes.sort()
    step_len = float("nan")
    if len(strikes) >= 2 and "q" in dir(run):
        eq = None
        try:
            import mbs
            eq = mbs.load(run.meta["model"])
        except Exception:  # noqa: BLE001 - summary without the model
            eq = None
        if eq is not None:
            xs = []
            for ti, leg, i in strikes:
                S = eq.all_sensors(run.q[i], np.zeros(eq.nq))
                xs.append((leg, float(S["P"][eq.point_index(("r_sole", "l_sole")[leg])][0])))
            d = [b[1] - a[1] for a, b in zip(xs[:-1], xs[1:]) if a[0] != b[0]]
            if d:
                step_len = float(np.median(d))
    dur = float(t[-1] - t[0]) if t.size else 0.0
    dist = float(x[-1] - x[0]) if t.size else 0.0
    return dict(duration=dur, distance=dist, mean_speed=dist / dur if dur > 0 else 0.0,
                n_strikes=len(strikes), step_length=step_len,
                min_waist_z=float(z.min()) if t.size else float("nan"),
                strike_times=[s[0] for s in strikes],
                strike_legs=["right" if s[1] == 0 else "left" for s in strikes])


def run_walk(data, hooks, meta, t_end, dt=5e-4, out=None, record_dt=0.002):
    """Simulate a walk set up by :func:`walk` (or :func:`coman_model.human.walk_human`)
    and summarise it: returns (run, summary). With ``out``, writes the run folder and
    ``summary.json``. A diverging simulation keeps its record (the summary says so)."""
    from pathlib import Path
    from mbs.dirdyn import SimulationError, simulate
    from mbs.results import write_json
    save_every = max(1, int(round(record_dt / dt)))
    diverged = None
    try:
        run = simulate(data, hooks, t_end=t_end, dt=dt, save_every=save_every, out=out,
                       meta=meta)
    except SimulationError as exc:
        diverged = str(exc)
        run = exc.result
        if run is None or len(run.t) == 0:
            raise
        # simulate has written the run folder up to the failure
    s = summarize(run)
    m = run.meta
    stopped = m["stop_reason"] == "stop condition"
    z_final = m["final_state"]["q"][data.eq.joint_index("FB_T3")]
    fell = stopped and z_final < m["fall_z"]
    if diverged:
        outcome = f"simulation diverged at t = {m['t_stop']:.3f} s"
    elif fell:
        outcome = f"fell at t = {m['t_stop']:.3f} s"
    elif stopped:
        outcome = f"stopped at t = {m['t_stop']:.3f} s (non-finite controller torque)"
    else:
        outcome = f"walked {t_end:g} s without falling"
    s.update(outcome=outcome, fell=bool(fell), walked=not (fell or diverged or stopped),
             diverged=diverged,
             t_stop=m["t_stop"], stop_reason=m["stop_reason"], wall_time=m["wall_time"])
    if out is not None:
        write_json(Path(out) / "summary.json", {k: v for k, v in s.items() if k != "strike_times"})
    return run, s
