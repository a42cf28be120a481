"""The CoMan plant: the composed physics hooks (SEA, ground, ropes) and the `user` layout.

All hooks share one float64 array ``user`` (mbs.hooks). Its layout, with module-level
integer offsets so the compiled hooks read it without arguments:

==============  =========================================================================
offset          content
==============  =========================================================================
U_NQ            number of coordinates (check)
U_NACT          number of actuator blocks in use (<= MAX_ACT)
U_NCONT         number of contact point blocks in use (<= MAX_CONT)
U_FALL_Z        stop when the waist (base) height is below this [m] (-1e9: never)
U_IT1..U_IT3    q index of the base translations FB_T1, FB_T2, FB_T3 (-1: absent)
U_ROPE_K/D/L    tension-only rope model (links): stiffness [N/m], damping [N s/m],
                rest length [m]
U_GRF, +1       measured vertical ground force per foot [N], right, left (F/T sensor:
                sum over the foot's contact points), at the last accepted step
U_FOOT_PT, +1   point index of each foot's wrench point (r_sole, l_sole): the contact
                forces of a foot are applied there as one force + torque
U_CTRL0         CTRL_W floats free for a controller (torque references, flags, ...):
                the plant never touches them
GROUND0         ground parameter block (:mod:`coman_model.ground` G_* fields)
ACT0 + k ACT_W  actuator k (:mod:`coman_model.sea` A_* fields: q index, ux index,
                K_s, D_s, J_m, D_m, tau_max, torque-loop gains, mode, K_p, D_p, q_ref,
                tau_ff). A controller sets the torque reference of actuator k with
                ``user[ACT0 + k * ACT_W + A_TFF] = tau`` (or q_ref at A_QREF).
CONT0 + c CONTACT_W  contact point c (:mod:`coman_model.ground` C_* fields: point index,
                foot, stick/slide mode, contact flag, anchor x y, last force)
U_NLIM          number of joint soft-limit blocks in use (<= MAX_LIM)
LIM0 + k LIM_W  joint soft limit k (GH2010's, in the mechanics: :func:`soft_limits`):
                q index, sign and offset of the Geyer angle (phi = offset + sign q),
                lower and upper limit [rad], stiffness c [N m/rad], relaxation speed
                omega [rad/s]
USER_SIZE       end of the plant's layout; :func:`make_user` may append ``extra`` floats
                (EXTRA0 = USER_SIZE) for a controller's own state
==============  =========================================================================

ux holds (theta_m, omega_m) of every motor-driven actuator, in actuator order.

Recorded channels (:func:`channels`): ``waist_pos`` (3: base x, y, z; y = 0 in 2D),
``grf`` (2: right, left), ``joint_torque`` (n_act: K_s x spring deflection, the
simulation's torque sensor; ideal sources: their torque), ``torque_ref`` (n_act: loop
reference, position mode: motor torque before saturation), ``motor_torque`` (n_act,
saturated), ``contact_slide`` (n_cont: 1 while sliding).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from controller.hg_main import soft_limit_torque

from . import ground, sea
from .sea import A_KS, A_Q, A_UX, ACT_W

MAX_ACT = 32
MAX_CONT = 8

U_NQ = 0
U_NACT = 1
U_NCONT = 2
U_FALL_Z = 3
U_IT1 = 4
U_IT2 = 5
U_IT3 = 6
U_ROPE_K = 8
U_ROPE_D = 9
U_ROPE_L = 10
U_GRF = 12
U_FOOT_PT = 14
U_CTRL0 = 16
CTRL_W = 64
GROUND0 = U_CTRL0 + CTRL_W
ACT0 = GROUND0 + ground.GROUND_W
CONT0 = ACT0 + MAX_ACT * ACT_W
U_NLIM = 7
MAX_LIM = 6
LIM0 = CONT0 + MAX_CONT * ground.CONTACT_W
(L_Q, L_SIGN, L_OFFSET, L_LOW, L_UP, L_C, L_OMEGA) = range(7)
LIM_W = 8
USER_SIZE = LIM0 + MAX_LIM * LIM_W
EXTRA0 = USER_SIZE
NEVER = -1e9

#: fall threshold [m]: waist below 0.35 m (design ARCHITECTURE.md; hip at home 0.517 m)
FALL_Z = 0.35
#: tension-only rope [EST: the report gives no rope data]: a stiff rope, 7 mm stretch
#: per rope under the hung robot, lightly damped (zeta about 0.2)
ROPE_K, ROPE_D = 2.0e4, 200.0


def actuated_joints(eq):
    """The coordinates driven by an actuator: every coordinate but the floating base."""
    return [j for j in eq.joints if not j.startswith("FB_")]


def total_mass(eq, params=None):
    p = eq.params if params is None else params
    return float(sum(p[i] for i in eq.meta["body_mass_params"]))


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
    for off, name in ((U_IT1, "FB_T1"), (U_IT2, "FB_T2"), (U_IT3, "FB_T3")):
        user[off] = eq.joint_index(name) if name in eq.joints else -1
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
    return user, n_ux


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


def initial_motor_states(user, q, n_ux, tau0=None):
    """ux with every motor at its joint angle plus the deflection of an initial torque
    tau0 (per actuator, default 0), motor rates 0."""
    ux = np.zeros(n_ux)
    for a in range(int(user[U_NACT])):
        b = ACT0 + a * ACT_W
        u = int(user[b + A_UX])
        if u >= 0:
            t0 = 0.0 if tau0 is None else tau0[a]
            ux[u] = q[int(user[b + A_Q])] + t0 / user[b + A_KS]
    return ux


def channels(n_act, n_cont):
    return {"waist_pos": 3, "grf": 2, "joint_torque": n_act, "torque_ref": n_act,
            "motor_torque": n_act, "contact_slide": n_cont}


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
    row[0] = _q_or_zero(q, user, U_IT1)
    row[1] = _q_or_zero(q, user, U_IT2)
    row[2] = _q_or_zero(q, user, U_IT3)
    row[3] = user[U_GRF]
    row[4] = user[U_GRF + 1]
    n = int(user[U_NACT])
    for k in range(n):
        a = ACT0 + k * ACT_W
        u = int(user[a + A_UX])
        if u >= 0:
            th, om = ux[u], ux[u + 1]
            ref, tm = sea.command(user, a, q, qd, th, om)
            row[5 + k] = sea.measured_torque(user, a, q, ux)
        else:
            ref, tm = sea.command(user, a, q, qd, 0.0, 0.0)
            row[5 + k] = tm
        row[5 + n + k] = ref
        row[5 + 2 * n + k] = tm
    base = 5 + 3 * n
    for c in range(int(user[U_NCONT])):
        row[base + c] = user[CONT0 + c * ground.CONTACT_W + ground.C_MODE]


@njit(cache=True)
def plant_stop(t, q, qd, ux, user):
    i = int(user[U_IT3])
    return i >= 0 and q[i] < user[U_FALL_Z]
