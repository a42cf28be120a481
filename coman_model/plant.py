"""The CoMan plant: the composed physics hooks (SEA, ground, ropes) and the `user` layout.

All hooks share one float64 array ``user`` (mbs.hooks), laid out by :data:`LAYOUT`
(:mod:`mbs.layout`; ``print(plant.LAYOUT.describe())`` lists it): counts, base
coordinate indices, rope model, measured ground forces, a free controller area
(:data:`CTRL`, laid out by :mod:`coman_model.interface`), the ground parameters
(:data:`coman_model.ground.GROUND` fields), the actuator blocks
(:data:`coman_model.sea.ACTUATOR` fields; a controller sets the torque reference of
actuator k with ``user[ACT0 + k * ACT_W + A_TFF] = tau``), the contact point blocks
(:data:`coman_model.ground.CONTACT`), the joint soft limits (:data:`LIMIT`) and the
first column of each recorded channel (:data:`RECORD`). The compiled hooks read it
through the module-level integer offsets derived from the layout (``U_*``, ``ACT0``,
...). :func:`make_user` may append ``extra`` floats (from EXTRA0 = USER_SIZE, laid out
by ``LAYOUT.extend``) for a controller's own state.

ux holds (theta_m, omega_m) of every motor-driven actuator, in actuator order.

Recorded channels (:func:`channels`): ``waist_pos`` (3: base x, y, z; y = 0 in 2D),
``grf`` (2: right, left), ``joint_torque`` (n_act: K_s x spring deflection, the
simulation's torque sensor; ideal sources: their torque), ``torque_ref`` (n_act: loop
reference, position mode: motor torque before saturation), ``motor_torque`` (n_act,
saturated), ``contact_slide`` (n_cont: 1 while sliding).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from numba import njit

from controller.hg_main import soft_limit_torque

from mbs.hooks import Hooks
from mbs.layout import Layout, columns

from . import ground, sea
from .sea import A_KS, A_Q, A_UX, ACT_W

MAX_ACT = 32
MAX_CONT = 8
MAX_LIM = 6
#: floats of the free controller area
CTRL_W = 64
#: the recorded channels of :func:`plant_record`, in order (widths: :func:`channels`)
CHANNELS = ("waist_pos", "grf", "joint_torque", "torque_ref", "motor_torque", "contact_slide")

# ---- one joint soft limit: its fields (offsets from the block's start) -------------------
LIMIT = Layout("soft limit block")
L_Q = LIMIT.field("q_index")
L_SIGN = LIMIT.field("sign", "phi = offset + sign q (the Geyer angle)")
L_OFFSET = LIMIT.field("offset", "[rad]")
L_LOW = LIMIT.field("low", "lower limit of phi [rad]")
L_UP = LIMIT.field("up", "upper limit of phi [rad]")
L_C = LIMIT.field("c", "stiffness [N m/rad]")
L_OMEGA = LIMIT.field("omega", "relaxation speed [rad/s]")
LIM_W = LIMIT.size

# ---- the plant's user layout -------------------------------------------------------------
LAYOUT = Layout("CoMan plant user array")
U_NQ = LAYOUT.field("nq", "number of coordinates (check)")
U_NACT = LAYOUT.field("n_act", f"number of actuator blocks in use (<= {MAX_ACT})")
U_NCONT = LAYOUT.field("n_cont", f"number of contact point blocks in use (<= {MAX_CONT})")
U_NLIM = LAYOUT.field("n_lim", f"number of joint soft-limit blocks in use (<= {MAX_LIM})")
U_FALL_Z = LAYOUT.field("fall_z", "stop when the waist (base) height is below this [m] "
                        "(-1e9: never)")
BASE_Q = LAYOUT.block("base_q", fields=("FB_T1", "FB_T2", "FB_T3"),
                      doc="q index of the base translations (-1: absent)")
U_IT1, U_IT2, U_IT3 = (BASE_Q[n] for n in BASE_Q.fields)
ROPE = LAYOUT.block("rope", fields=("k", "d", "rest_length"),
                    doc="tension-only rope (links): [N/m], [N s/m], [m]")
U_ROPE_K, U_ROPE_D, U_ROPE_L = (ROPE[n] for n in ROPE.fields)
U_GRF = LAYOUT.block("grf", 2, doc="measured vertical ground force per foot, right, left "
                     "[N] (F/T sensor: sum over the foot's points), last accepted step").offset
U_FOOT_PT = LAYOUT.block("foot_point", 2, doc="point index of each foot's wrench point "
                         "(r_sole, l_sole): a foot's contact forces act there").offset
CTRL = LAYOUT.block("controller", CTRL_W, doc="free for a controller (torque references, "
                    "flags, ...): the plant never touches it")
U_CTRL0 = CTRL.offset
GROUND0 = LAYOUT.block("ground", ground.GROUND_W, doc="ground parameters (ground.GROUND)").offset
ACT0 = LAYOUT.block("actuators", ACT_W, MAX_ACT, doc="actuator k (sea.ACTUATOR)").offset
CONT0 = LAYOUT.block("contacts", ground.CONTACT_W, MAX_CONT,
                     doc="contact point c (ground.CONTACT)").offset
LIM0 = LAYOUT.block("soft_limits", LIM_W, MAX_LIM, doc="joint soft limit k (LIMIT)").offset
RECORD = LAYOUT.block("record_columns", fields=CHANNELS,
                      doc="first record column of each channel of plant_record")
(R_WAIST, R_GRF, R_JOINT_TORQUE, R_TORQUE_REF, R_MOTOR_TORQUE,
 R_CONTACT_SLIDE) = (RECORD[n] for n in CHANNELS)
USER_SIZE = LAYOUT.size
EXTRA0 = USER_SIZE
NEVER = -1e9

#: fall threshold [m]: waist below 0.35 m, two thirds of the hip's height at home (0.517
#: m). A choice of this project: the report lists fall detection among the user's models and
#: gives no threshold.
FALL_Z = 0.35
#: tension-only rope [EST: the report gives no rope data]: a stiff rope, 7 mm stretch
#: per rope under the hung robot, lightly damped (zeta about 0.2)
ROPE_K, ROPE_D = 2.0e4, 200.0


def actuated_joints(eq):
    """The coordinates driven by an actuator: every coordinate but the floating base."""
    return [j for j in eq.joints if not j.startswith("FB_")]


def actuator_table(eq, stiff="hd"):
    """[(joint, kind, K_s, D_s)] of every actuated coordinate of `eq`
    (:func:`coman_model.sea.actuator_table` of :func:`actuated_joints`)."""
    return sea.actuator_table(actuated_joints(eq), stiff)


def total_mass(eq, params=None):
    p = eq.params if params is None else params
    return float(sum(p[i] for i in eq.meta["body_mass_params"]))


def gravity(eq, params=None) -> float:
    """Magnitude of the model's gravity [m/s^2] (its run-time parameter g_z, along -z)."""
    p = eq.params if params is None else params
    return float(-p[eq.param_index("g_z")])


def ground_sink(eq, n_points, ground_params, params=None) -> float:
    """Static penetration [m] at which `n_points` contact points of the ground law
    (stiffness ground_params['k_gz'] [N/m] each) carry the model's weight evenly."""
    return total_mass(eq, params) * gravity(eq, params) / (n_points * ground_params["k_gz"])


def make_user(eq, actuators, contacts, ground_params, three_d=None, fall_z=FALL_Z,
              rope=(ROPE_K, ROPE_D, None), extra=0):
    """The user array of a CoMan run.

    actuators: [(joint, kind, K_s, D_s, options dict for sea.fill_block)];
    contacts: [(point name, foot)] (ground.contact_points); ground_params: dict
    (ground.ground_params); rope: (k, d, rest length or None = the model's rope length).
    Returns (user, n_ux).
    """
    if len(actuators) > MAX_ACT or len(contacts) > MAX_CONT:
        raise ValueError("too many actuators or contact points for the user layout")
    if three_d is None:
        three_d = "FB_T2" in eq.joints
    user = np.zeros(USER_SIZE + extra)
    user[U_NQ] = eq.nq
    user[U_NACT] = len(actuators)
    user[U_NCONT] = len(contacts)
    user[U_FALL_Z] = NEVER if fall_z is None else fall_z
    BASE_Q.fill(user, {n: eq.joint_index(n) if n in eq.joints else -1 for n in BASE_Q.fields})
    k, d, length = rope
    if length is None:
        from .variants import ROPE_LENGTH
        length = ROPE_LENGTH
    user[U_ROPE_K], user[U_ROPE_D], user[U_ROPE_L] = k, d, length
    user[GROUND0:GROUND0 + ground.GROUND_W] = ground.parameter_block(ground_params, three_d)
    n_ux = 0
    for a, (joint, kind, K, D, opts) in enumerate(actuators):
        ux_index = -1 if kind == sea.KIND_IDEAL else n_ux
        sea.fill_block(user, ACT0 + a * ACT_W, eq.joint_index(joint), ux_index, kind, K, D, **opts)
        if ux_index >= 0:
            n_ux += 2
    ground.fill_contacts(user, CONT0, eq, contacts, foot_pts=U_FOOT_PT)
    set_record_columns(user, channels(len(actuators), len(contacts)))
    return user, n_ux


def set_record_columns(user, channels_):
    """Write the first record column of each plant channel (:data:`RECORD`) for a
    record row laid out as `channels_` ({name: width}, the plant's first, in order)."""
    cols = columns(channels_)
    RECORD.fill(user, {name: cols[name] for name in CHANNELS})
    return cols


@dataclass(frozen=True)
class ControllerHooks:
    """What a controller adds to the plant's hooks (:func:`make_hooks`): its
    ``controller`` hook (called every ``period`` [s]), the ``record`` and ``stop`` hooks
    that replace the plant's (they call the plant's themselves), ``channels(n_act,
    n_cont)`` ({name: width} of that record), ``extra`` floats appended to the plant's
    user layout and ``setup(user)``, which fills them once the plant's blocks are
    written. :func:`coman_model.interface.controller_hooks` makes the reflex
    controller's."""
    controller: object
    record: object
    stop: object
    channels: Callable
    period: float
    extra: int
    setup: Callable


def make_hooks(eq, actuators, contacts, ground_params, controller=None, fall_z=FALL_Z,
               rope=(ROPE_K, ROPE_D, None), links=False, extra=0, ext_forces=None,
               ext_points=None) -> Hooks:
    """The hooks of a CoMan-style run: the plant (SEA/ideal actuators, ground contact,
    soft limits, ropes) and optionally a controller, with their user array, motor
    states count and record channels (``hooks.user``, ``hooks.n_ux``,
    ``hooks.channels``).

    actuators, contacts, ground_params, fall_z, rope: as for :func:`make_user`;
    controller: a :class:`ControllerHooks` (None: no controller, the plant's record and
    stop hooks); links: tension-only ropes through the link_forces hook (models with
    links); extra: floats appended after the plant's and the controller's blocks (a
    caller's own, e.g. a push) and ext_forces: a hook replacing the plant's (it calls
    :func:`plant_ext_forces` itself); ext_points: the names of the points that hook
    reads or loads beyond the plant's (None with an ext_forces hook: it may read any, so
    every point is computed).

    ``hooks.points`` declares the points whose kinematics the hooks read in the loop
    (:func:`plant_points`), so that the loop computes those alone (mbs.hooks.Hooks).
    """
    width = extra + (controller.extra if controller is not None else 0)
    user, n_ux = make_user(eq, actuators, contacts, ground_params, fall_z=fall_z, rope=rope,
                           extra=width)
    n_act, n_cont = len(actuators), len(contacts)
    wiring = dict(record=plant_record, stop=plant_stop, channels=channels(n_act, n_cont))
    if controller is not None:
        controller.setup(user)
        wiring = dict(controller=controller.controller, record=controller.record,
                      stop=controller.stop, controller_period=controller.period,
                      channels=controller.channels(n_act, n_cont))
    points = plant_points(eq, contacts, links)
    if ext_forces is not None:
        points = None if ext_points is None else points + tuple(ext_points)
    return Hooks(joint_forces=plant_joint_forces, derivatives=plant_derivatives,
                 ext_forces=plant_ext_forces if ext_forces is None else ext_forces,
                 step_update=plant_step_update,
                 link_forces=plant_link_forces if links else None,
                 user=user, n_ux=n_ux, points=points, **wiring)


def plant_points(eq, contacts, links=False) -> tuple:
    """The points whose kinematics the plant's hooks read in the loop: each contact
    point (P, V: ground.ext_forces and ground.step_update), each foot's reference point
    (ground.FOOT_REF: P in ground.ext_forces; R where mbs.loop applies the foot's
    wrench) and, with links, the link end points (P, R: mbs.loop._apply_link_forces).
    The controller, record and stop hooks read q, qd, ux and user only."""
    names = [c[0] for c in contacts] + list(ground.FOOT_REF)
    if links:
        names += [n for _, a, b in eq.meta["links"] for n in (a, b)]
    return tuple(dict.fromkeys(names))


def set_soft_limits(user, eq, limits):
    """Write joint soft limits (GH2010's joint limits acting in the mechanics, continuous
    in time, instead of in the 1 ms controller) into the user array.

    limits: [(joint, sign, offset, low, up, c, omega)]: the Geyer angle phi = offset +
    sign q [rad], limits in that angle [rad] (+-inf: none), stiffness [N m/rad] and
    relaxation speed [rad/s] of controller.hg_main.soft_limit_torque."""
    if len(limits) > MAX_LIM:
        raise ValueError(f"at most {MAX_LIM} soft limits")
    user[U_NLIM] = len(limits)
    for k, (joint, sign, offset, low, up, c, omega) in enumerate(limits):
        b = LIM0 + k * LIM_W
        user[b + L_Q] = eq.joint_index(joint)
        user[b + L_SIGN], user[b + L_OFFSET] = sign, offset
        user[b + L_LOW], user[b + L_UP] = low, up
        user[b + L_C], user[b + L_OMEGA] = c, omega


def initial_motor_states(user, q, n_ux, tau0=None, qd=None):
    """ux with every motor at its joint angle plus the deflection of an initial torque
    tau0 (per actuator, default 0); motor rates those of their joints in `qd` (None: 0)."""
    ux = np.zeros(n_ux)
    for a in range(int(user[U_NACT])):
        b = ACT0 + a * ACT_W
        u = int(user[b + A_UX])
        if u >= 0:
            t0 = 0.0 if tau0 is None else tau0[a]
            ux[u] = q[int(user[b + A_Q])] + t0 / user[b + A_KS]
            if qd is not None:
                ux[u + 1] = qd[int(user[b + A_Q])]
    return ux


def channels(n_act, n_cont):
    """{name: width} of the plant's record channels (:data:`CHANNELS` order)."""
    return dict(zip(CHANNELS, (3, 2, n_act, n_act, n_act, n_cont)))


# ---- the hooks ---------------------------------------------------------------------------
@njit(cache=True)
def plant_joint_forces(t, q, qd, ux, user, Qq):
    sea.joint_forces(q, qd, ux, user, ACT0, int(user[U_NACT]), Qq)
    for k in range(int(user[U_NLIM])):
        b = LIM0 + k * LIM_W
        i = int(user[b + L_Q])
        s = user[b + L_SIGN]
        tau = soft_limit_torque(user[b + L_OFFSET] + s * q[i], s * qd[i], user[b + L_LOW],
                                user[b + L_UP], user[b + L_C], user[b + L_OMEGA])
        Qq[i] += s * tau


@njit(cache=True)
def plant_derivatives(t, q, qd, ux, user, uxd):
    sea.derivatives(q, qd, ux, user, ACT0, int(user[U_NACT]), uxd)


@njit(cache=True)
def plant_ext_forces(t, P, R, V, OM, ux, user, F):
    ground.ext_forces(P, V, user, GROUND0, CONT0, int(user[U_NCONT]), U_FOOT_PT, F)


@njit(cache=True)
def plant_link_forces(t, Z, Zd, ux, user, Fl):
    """Tension-only ropes: k (Z - L) + d Zd while stretched, never pushing."""
    for k in range(Fl.shape[0]):
        stretch = Z[k] - user[U_ROPE_L]
        if stretch > 0.0:
            f = user[U_ROPE_K] * stretch + user[U_ROPE_D] * Zd[k]
            Fl[k] = f if f > 0.0 else 0.0


@njit(cache=True)
def plant_step_update(t, q, qd, P, R, V, OM, ux, user):
    ground.step_update(P, V, user, GROUND0, CONT0, int(user[U_NCONT]), U_GRF)


@njit(cache=True)
def _q_or_zero(q, user, off):
    i = int(user[off])
    return q[i] if i >= 0 else 0.0


@njit(cache=True)
def plant_record(t, q, qd, ux, user, row):
    """The plant channels (:func:`channels`) at the columns of :data:`RECORD`."""
    c = int(user[R_WAIST])
    row[c] = _q_or_zero(q, user, U_IT1)
    row[c + 1] = _q_or_zero(q, user, U_IT2)
    row[c + 2] = _q_or_zero(q, user, U_IT3)
    c = int(user[R_GRF])
    row[c] = user[U_GRF]
    row[c + 1] = user[U_GRF + 1]
    c_tau, c_ref, c_tm = int(user[R_JOINT_TORQUE]), int(user[R_TORQUE_REF]), int(user[R_MOTOR_TORQUE])
    for k in range(int(user[U_NACT])):
        a = ACT0 + k * ACT_W
        u = int(user[a + A_UX])
        if u >= 0:
            th, om = ux[u], ux[u + 1]
            ref, tm = sea.command(user, a, q, qd, th, om)
            row[c_tau + k] = sea.measured_torque(user, a, q, ux)
        else:
            ref, tm = sea.command(user, a, q, qd, 0.0, 0.0)
            row[c_tau + k] = tm
        row[c_ref + k] = ref
        row[c_tm + k] = tm
    c = int(user[R_CONTACT_SLIDE])
    for k in range(int(user[U_NCONT])):
        row[c + k] = user[CONT0 + k * ground.CONTACT_W + ground.C_MODE]


@njit(cache=True)
def plant_stop(t, q, qd, ux, user):
    i = int(user[U_IT3])
    return i >= 0 and q[i] < user[U_FALL_Z]
