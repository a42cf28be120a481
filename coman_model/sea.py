"""Series elastic actuators (SEA) of the CoMan and their low-level joint loops.

Physics (spec coman.md 10.3, load-side coordinates, current/torque-source motor):

* state per motor-driven joint: motor position theta_m (reflected through the gear,
  load side) and its rate omega_m, integrated in ``ux`` (``derivatives`` hook);
* spring torque on the link, into Qq (``joint_forces`` hook):
  ``tau_s = K_s (theta_m - q) + D_s (omega_m - qd)``;
* motor: ``J_m domega_m/dt = tau_m - D_m omega_m - tau_s``, with ``tau_m`` the motor
  torque command, saturated at +/- ``tau_max`` (50 N m, URDF effort [U], spec 7.2 [EST]).

Values (spec 10.1-10.2): J_m = 0.1387 kg m^2 (5.4e-6 + 8.47e-6 kg m^2 x 100^2, [D]
drive script), D_m = 0.1996 N m s/rad (viscous only, current drive: spec 10.3; the 25.3
back-EMF part belongs to voltage drive). Compliant joints (SEA) [D][H] ``KKs``:
HipSag, KneeSag, AnkSag, WaistSag, WaistYaw: K_s = 395.46 N m/rad (415 spring in series
with the 8400 Harmonic Drive), D_s = 0.198; ShSag, ShLat, Elbj: K_s = 120, D_s = 0.198
[EST in the spec]. The other 9 core joints (HipLat, HipYaw, AnkLat, WaistLat, ShYaw)
have only the Harmonic Drive flexibility: by default they are modelled the same way
with K = 8400 N m/rad, D = 4.2 (``stiff="hd"``), which keeps their 0.1387 kg m^2
armature (spec 10.3: "must not be left out"); ``stiff="ideal"`` makes them ideal torque
sources (no motor state, no armature) instead.

Low-level loops (per joint, chosen by ``mode`` in its parameter block), modelled as
continuous (the DSP boards run them at >= 1 kHz; spec 11):

* ``MODE_TORQUE`` (torque / joint impedance, spec 15.6): the reference is
  ``tau_ref = tau_ff + K_p (q_ref - q) - D_p qd`` (K_p = D_p = 0: pure torque control,
  what the muscle controller commands); the torque loop closes it on the torque
  *measured from the spring deflection* ``tau_meas = K_s (theta_m - q)`` (as the report
  measures torques in simulation, report 7.1.1):
  ``tau_m = tau_ref + K_pt (tau_ref - tau_meas) - K_dt K_s (omega_m - qd)``.
  The feed-forward ``tau_ref`` makes the static gain exactly 1 when the link is held
  (``(1+K_pt) K_s dtheta = (1+K_pt) tau_ref``), so no integrator is needed.
  Gains: ``K_pt = 3`` and ``K_dt`` from a damping ratio zeta = 0.7 of the held-link
  loop (:func:`torque_loop_gains`): ``omega_n = sqrt((1+K_pt) K_s / J_m)``,
  ``K_dt = (2 zeta omega_n J_m - D_m - D_s) / K_s``. For the 395.46 N m/rad SEA:
  omega_n = 106.8 rad/s (17 Hz), K_dt = 0.0514 s; step response with the link held
  (RK4, 0.5 ms): overshoot 4.6 %, 2 % settling time 0.056 s, 10-90 % rise 0.020 s;
  measured by :func:`step_response` and checked in tests/coman/test_sea.py. For the 120
  N m/rad arm SEA: omega_n = 58.8 rad/s, K_dt = 0.0919 s, settling 0.102 s, rise 0.036
  s, same overshoot; for the 8400 N m/rad Harmonic-Drive joints: K_dt = 0.0113 s,
  settling 0.0125 s. The reference is clipped to +/- tau_max (a larger reference cannot
  be tracked and would leave the spring ringing against the saturated motor). (The [H] PI voltage gains
  of spec 11.2 belong to its voltage-driven motor and are not used.)
* ``MODE_POSITION`` (stiff position loop on the motor encoder, like the boards'
  position mode and [H]'s ``K_p (q_ref - theta_m) - D_p theta_m'``):
  ``tau_m = tau_ff + K_p (q_ref - theta_m) - D_p omega_m``; the joint then behaves as the
  spring K_s in series with K_p. Default gains (:data:`POSITION_GAINS`): K_p = 3000
  N m/rad, D_p from zeta = 0.7 of the held-link motor loop (30.4 N m s/rad for the leg
  SEA). This is also the report's "zero-position controller" of the non-sagittal joints
  in 3D (q_ref = 0).
* ``MODE_IDEAL``: no motor, ``tau = clip(tau_ff + K_p (q_ref - q) - D_p qd)`` straight into
  Qq (ideal torque source with a joint PD).

Every block of parameters lives in the shared ``user`` array (layout: the fields of
:data:`ACTUATOR`, the ``A_*`` offsets below, one block of ``ACT_W`` floats per actuator
starting at an offset the plant chooses, see :mod:`coman_model.plant`). The njit functions here take that
offset; they allocate nothing.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from mbs.layout import Layout

# ---- drive train (spec 10.1) -----------------------------------------------------------
GEAR_RATIO = 100.0
#: reflected drive inertia [kg m^2]: (5.4e-6 + 8.47e-6) * 100^2 [D] (spec 10.1)
J_MOTOR = 0.1387
#: motor viscous friction, load side [N m s/rad], current drive [D] (spec 10.1, 10.3)
D_MOTOR = 0.1996
#: actuator torque saturation [N m]: URDF effort 50 [U] (spec 7.2, [EST] placeholder)
TAU_MAX = 50.0
#: Harmonic Drive torsional stiffness [N m/rad] and the damping [D][H] give it (spec 10.2)
K_HD, D_HD = 8400.0, 4.2

#: compliant joints and their (series stiffness [N m/rad], series damping [N m s/rad])
#: [D] .mbs ``KKs`` = [H] ``Actuator_KKs`` (spec 10.2); damping [H] (0.198, [EST]).
SEA_JOINTS = {}
for _side in ("R", "L"):
    for _j in ("HipSag", "KneeSag", "AnkSag"):
        SEA_JOINTS[_side + _j] = (395.46, 0.198)
    for _j in ("ShSag", "ShLat", "Elbj"):
        SEA_JOINTS[_side + _j] = (120.0, 0.198)
SEA_JOINTS["WaistSag"] = (395.46, 0.198)
SEA_JOINTS["WaistYaw"] = (395.46, 0.198)

# ---- per-actuator block in `user`: the fields of one record (offsets from its start) ----
ACTUATOR = Layout("actuator block")
A_Q = ACTUATOR.field("q_index", "q index of the joint")
A_UX = ACTUATOR.field("ux_index", "ux index of theta_m (omega_m at +1); -1: no motor state "
                      "(MODE_IDEAL)")
A_KS = ACTUATOR.field("K_s", "series stiffness [N m/rad]")
A_DS = ACTUATOR.field("D_s", "series damping [N m s/rad]")
A_JM = ACTUATOR.field("J_m", "motor inertia, load side [kg m^2]")
A_DM = ACTUATOR.field("D_m", "motor viscous friction, load side [N m s/rad]")
A_TMAX = ACTUATOR.field("tau_max", "motor torque saturation [N m]")
A_KPT = ACTUATOR.field("K_pt", "torque loop proportional gain [-]")
A_KDT = ACTUATOR.field("K_dt", "torque loop derivative gain [s] (on the measured torque rate)")
A_MODE = ACTUATOR.field("mode", "MODE_TORQUE, MODE_POSITION, MODE_IDEAL")
A_KP = ACTUATOR.field("K_p", "outer gain: joint impedance (torque mode) or motor position "
                      "(position mode)")
A_DP = ACTUATOR.field("D_p", "outer damping")
A_QREF = ACTUATOR.field("q_ref", "position reference [rad]")
A_TFF = ACTUATOR.field("tau_ff", "feed-forward torque / torque reference [N m] (controller "
                       "output)")
A_KIND = ACTUATOR.field("kind", "1: SEA, 2: Harmonic-Drive-stiff joint, 3: ideal source "
                        "(information)")
A_IDEAL = ACTUATOR.field("ideal_share", "SEA/HD blocks: share of the joint torque taken from "
                         "the torque reference directly (an ideal source) instead of the "
                         "spring: 0 (the robot) .. 1; a homotopy from ideal sources to the "
                         "SEAs (gait continuation, issue 12)")
ACT_W = ACTUATOR.size

MODE_TORQUE, MODE_POSITION, MODE_IDEAL = 0, 1, 2
KIND_SEA, KIND_HD, KIND_IDEAL = 1, 2, 3
MODES = {"torque": MODE_TORQUE, "position": MODE_POSITION, "ideal": MODE_IDEAL}

#: torque loop design: proportional gain and damping ratio of the held-link loop
TORQUE_KP, TORQUE_ZETA = 3.0, 0.7
#: motor position loop: stiffness [N m/rad] and damping ratio of the held-link loop
POSITION_KP, POSITION_ZETA = 3000.0, 0.7


def torque_loop_gains(K, J=J_MOTOR, Dm=D_MOTOR, Ds=0.198, kpt=TORQUE_KP, zeta=TORQUE_ZETA):
    """(K_pt, K_dt) giving damping ratio `zeta` to the held-link torque loop."""
    wn = math.sqrt((1.0 + kpt) * K / J)
    kdt = (2.0 * zeta * wn * J - Dm - Ds) / K
    return kpt, max(kdt, 0.0)


def position_loop_gains(K, J=J_MOTOR, Dm=D_MOTOR, Ds=0.198, kp=POSITION_KP, zeta=POSITION_ZETA):
    """(K_p, D_p) of the motor position loop: damping ratio `zeta` with the link held."""
    wn = math.sqrt((kp + K) / J)
    return kp, max(2.0 * zeta * wn * J - Dm - Ds, 0.0)


def position_hold(K, D, q_ref):
    """fill_block options of a joint held at q_ref [rad] by its motor position loop
    (:func:`position_loop_gains` for series stiffness K, damping D)."""
    kp, dp = position_loop_gains(K, Ds=D)
    return dict(mode="position", kp=kp, dp=dp, q_ref=q_ref)


def actuator_table(joints, stiff="hd"):
    """[(joint, kind, K_s, D_s)] for the given actuated joint names (in that order).

    stiff: "hd" (non-SEA joints: 8400 N m/rad Harmonic Drive spring + motor inertia) or
    "ideal" (non-SEA joints: ideal torque sources).
    """
    if stiff not in ("hd", "ideal"):
        raise ValueError("stiff must be 'hd' or 'ideal'")
    out = []
    for j in joints:
        if j in SEA_JOINTS:
            K, D = SEA_JOINTS[j]
            out.append((j, KIND_SEA, K, D))
        elif stiff == "hd":
            out.append((j, KIND_HD, K_HD, D_HD))
        else:
            out.append((j, KIND_IDEAL, 0.0, 0.0))
    return out


def fill_block(user, base, q_index, ux_index, kind, K, D, mode="torque", kp=0.0, dp=0.0,
               q_ref=0.0, tau_ff=0.0, tau_max=TAU_MAX, J=J_MOTOR, Dm=D_MOTOR, ideal_share=0.0):
    """Write one actuator block at user[base:base+ACT_W] (torque-loop gains designed here).
    ideal_share: A_IDEAL (torque mode of a SEA only; 0: the spring's torque alone)."""
    if not 0.0 <= ideal_share <= 1.0:
        raise ValueError(f"ideal_share must be in [0, 1], got {ideal_share}")
    user[base:base + ACT_W] = 0.0
    user[base + A_Q] = q_index
    user[base + A_UX] = ux_index if kind != KIND_IDEAL else -1
    user[base + A_KS], user[base + A_DS] = K, D
    user[base + A_JM], user[base + A_DM] = J, Dm
    user[base + A_TMAX] = tau_max
    if kind != KIND_IDEAL:
        user[base + A_KPT], user[base + A_KDT] = torque_loop_gains(K, J, Dm, D)
    user[base + A_MODE] = MODES[mode] if isinstance(mode, str) else mode
    if kind == KIND_IDEAL:
        user[base + A_MODE] = MODE_IDEAL
    user[base + A_KP], user[base + A_DP] = kp, dp
    user[base + A_QREF], user[base + A_TFF] = q_ref, tau_ff
    user[base + A_KIND] = kind
    user[base + A_IDEAL] = ideal_share if kind != KIND_IDEAL else 0.0


# ---- compiled pieces ----------------------------------------------------------------------
@njit(cache=True)
def _clip(x, m):
    if x > m:
        return m
    if x < -m:
        return -m
    return x


@njit(cache=True)
def command(user, a, q, qd, th, om):
    """(tau_ref, tau_m) of actuator block `a` at link (q, qd) and motor (th, om) states.

    tau_ref: the torque reference of the torque loop (torque mode), or the motor torque
    before saturation (position and ideal modes); tau_m: saturated motor torque.
    """
    mode = int(user[a + A_MODE])
    i = int(user[a + A_Q])
    tmax = user[a + A_TMAX]
    if mode == MODE_POSITION:
        ref = user[a + A_TFF] + user[a + A_KP] * (user[a + A_QREF] - th) - user[a + A_DP] * om
        return ref, _clip(ref, tmax)
    ref = user[a + A_TFF] + user[a + A_KP] * (user[a + A_QREF] - q[i]) - user[a + A_DP] * qd[i]
    if mode == MODE_IDEAL:
        return ref, _clip(ref, tmax)
    ref = _clip(ref, tmax)  # a reference beyond the motor's torque cannot be tracked
    K = user[a + A_KS]
    meas = K * (th - q[i])
    rate = K * (om - qd[i])
    tm = ref + user[a + A_KPT] * (ref - meas) - user[a + A_KDT] * rate
    return ref, _clip(tm, tmax)


@njit(cache=True)
def measured_torque(user, a, q, ux):
    """Joint torque as the simulation 'sensor' gives it: K_s x spring deflection
    (ideal joints: their command is not available here, 0)."""
    k = int(user[a + A_UX])
    if k < 0:
        return 0.0
    return user[a + A_KS] * (ux[k] - q[int(user[a + A_Q])])


@njit(cache=True)
def joint_forces(q, qd, ux, user, base, n, Qq):
    """Add the spring torque (or the ideal source's torque) of n blocks to Qq."""
    for k in range(n):
        a = base + k * ACT_W
        i = int(user[a + A_Q])
        u = int(user[a + A_UX])
        if u < 0:
            ref, tm = command(user, a, q, qd, 0.0, 0.0)
            Qq[i] += tm
        else:
            spring = user[a + A_KS] * (ux[u] - q[i]) + user[a + A_DS] * (ux[u + 1] - qd[i])
            share = user[a + A_IDEAL]
            if share > 0.0:   # the homotopy to ideal sources: the reference, clipped
                ref, tm = command(user, a, q, qd, ux[u], ux[u + 1])
                spring = (1.0 - share) * spring + share * ref
            Qq[i] += spring


@njit(cache=True)
def derivatives(q, qd, ux, user, base, n, uxd):
    """Motor states: d theta_m = omega_m, J_m d omega_m = tau_m - D_m omega_m - tau_s."""
    for k in range(n):
        a = base + k * ACT_W
        u = int(user[a + A_UX])
        if u < 0:
            continue
        i = int(user[a + A_Q])
        th, om = ux[u], ux[u + 1]
        ts = user[a + A_KS] * (th - q[i]) + user[a + A_DS] * (om - qd[i])
        ref, tm = command(user, a, q, qd, th, om)
        uxd[u] = om
        uxd[u + 1] = (tm - user[a + A_DM] * om - ts) / user[a + A_JM]


# ---- the torque loop alone, link held (documentation and tests) ------------------------
@njit(cache=True)
def _held_rhs(user, a, x, q, qd, ux, dx):
    ux[0], ux[1] = x[0], x[1]
    derivatives(q, qd, ux, user, a, 1, dx)


@njit(cache=True)
def _held_run(user, t_end, dt, out_tau, out_tm):
    q = np.zeros(1)
    qd = np.zeros(1)
    x = np.zeros(2)
    ux = np.zeros(2)
    k1, k2, k3, k4, s = np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2)
    n = out_tau.shape[0]
    for step in range(n):
        out_tau[step] = user[A_KS] * x[0]
        ref, tm = command(user, 0, q, qd, x[0], x[1])
        out_tm[step] = tm
        _held_rhs(user, 0, x, q, qd, ux, k1)
        for j in range(2):
            s[j] = x[j] + 0.5 * dt * k1[j]
        _held_rhs(user, 0, s, q, qd, ux, k2)
        for j in range(2):
            s[j] = x[j] + 0.5 * dt * k2[j]
        _held_rhs(user, 0, s, q, qd, ux, k3)
        for j in range(2):
            s[j] = x[j] + dt * k3[j]
        _held_rhs(user, 0, s, q, qd, ux, k4)
        for j in range(2):
            x[j] += dt / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j])


def step_response(tau_ref=10.0, K=395.46, D=0.198, t_end=0.3, dt=5e-4, tau_max=TAU_MAX,
                  mode="torque", kp=0.0, dp=0.0, q_ref=0.0):
    """Torque-loop step response with the link held at q = 0 (RK4, the simulator's step).

    Returns (t, tau_meas, tau_m): time, spring-deflection torque, saturated motor torque.
    Uses the same compiled command and motor equations as the simulation hooks.
    """
    user = np.zeros(ACT_W)
    fill_block(user, 0, 0, 0, KIND_SEA, K, D, mode=mode, kp=kp, dp=dp, q_ref=q_ref,
               tau_ff=tau_ref, tau_max=tau_max)
    n = int(round(t_end / dt)) + 1
    tau, tm = np.zeros(n), np.zeros(n)
    _held_run(user, t_end, dt, tau, tm)
    return np.arange(n) * dt, tau, tm


def step_metrics(t, y, target, band=0.02):
    """(overshoot [fraction of target], settling time [s] into +/- band, 10-90 % rise [s])."""
    y = np.asarray(y) / target
    over = max(0.0, float(y.max()) - 1.0)
    outside = np.flatnonzero(np.abs(y - 1.0) > band)
    settle = float(t[outside[-1] + 1]) if outside.size and outside[-1] + 1 < len(t) else (
        float(t[0]) if not outside.size else math.inf)
    r10 = t[np.argmax(y >= 0.1)]
    r90 = t[np.argmax(y >= 0.9)]
    return over, settle, float(r90 - r10)
