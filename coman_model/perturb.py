"""Horizontal forces on the trunk: pushes (report s.7.1.3 kind of perturbation) and a
helping hand that starts the walk.

:func:`push_ext_forces` is the plant's ``ext_forces`` hook (ground contacts) plus, on one
model point (default ``trunk_com``, the trunk's centre of mass):

* a **push**: a constant horizontal force during ``[t_start, t_start + duration)``;
* a **helping hand** (:func:`hand_spec`): what the report's experimenters did by hand
  when they held the robot in the sagittal plane (s.5.3.2, s.7.2.1), made a continuation
  variable for the home start. The hand servoes the point's forward velocity to a
  reference that ramps linearly from 0 to ``speed`` over ``t_accel``, with force
  ``share * gain * (v_ref - v_x)``, and holds the point's body (the trunk) at the pitch
  ``pitch`` with the torque ``-share * (k_pitch * (theta - pitch) + d_pitch * omega_y)``;
  it holds until ``t_release`` and then lets go linearly over ``fade``. ``share`` = 1
  is the full hand, 0 no hand: a home start that the controller must manage alone.

Both settings sit in one block appended to the walking ``user`` array (:data:`LAYOUT`;
its fields: :data:`FORCES`, the push's first, :data:`PUSH`), so the compiled hook takes
no extra argument.
"""
from __future__ import annotations

import math

from numba import njit

from mbs.layout import Layout

from . import interface, plant

#: one push: its fields (offsets from the block's start)
PUSH = Layout("push block")
PU_POINT = PUSH.field("point", "model point index (the hand's too)")
PU_T0 = PUSH.field("t_start", "[s]")
PU_T1 = PUSH.field("t_stop", "[s]")
PU_FX = PUSH.field("force_x", "forward + [N]")
PU_FY = PUSH.field("force_y", "[N]")
#: the walk's block: a push, then the helping hand (offsets from the block's start)
FORCES = Layout("push and helping hand block")
FORCES.block("push", PUSH.size, doc="the push (PUSH fields)")
HA_SHARE = FORCES.field("hand_share", "[-]")
HA_GAIN = FORCES.field("hand_gain", "[N s/m]")
HA_SPEED = FORCES.field("hand_speed", "[m/s]")
HA_TACC = FORCES.field("hand_t_accel", "[s]")
HA_TREL = FORCES.field("hand_t_release", "[s]")
HA_FADE = FORCES.field("hand_fade", "[s]")
HA_KP = FORCES.field("hand_k_pitch", "[N m/rad]")
HA_KD = FORCES.field("hand_d_pitch", "[N m s/rad]")
HA_PITCH = FORCES.field("hand_pitch", "[rad] (forward +)")
PUSH_W = FORCES.size

LAYOUT = interface.WALK.extend("push and helping hand on the walk")
PUSH0 = LAYOUT.block("forces", PUSH_W, doc="push and helping hand (FORCES fields)").offset


def push_spec(force=0.0, t_start=5.0, duration=0.1, point="trunk_com", lateral=0.0):
    """Checked push settings: force [N] forward (+) or backward (-), lateral [N] along y,
    from t_start [s] for duration [s], on the model point `point`."""
    if duration < 0.0 or t_start < 0.0:
        raise ValueError(f"push: t_start and duration must be >= 0 (got {t_start}, {duration})")
    return dict(force=float(force), t_start=float(t_start), duration=float(duration),
                point=str(point), lateral=float(lateral))


#: the helping hand's default gain [N s/m]: about the CoMan's mass (31 kg) over a 0.2 s
#: velocity time constant
HAND_GAIN = 150.0
#: its default pitch stiffness [N m/rad] and damping [N m s/rad]: about 4 x the trunk's
#: gravity stiffness over the hip (19 kg x 9.81 m/s^2 x 0.2 m = 37 N m/rad), damped
#: with a 0.1 s time constant
HAND_K_PITCH = 150.0
HAND_D_PITCH = 15.0


def hand_spec(share=1.0, gain=HAND_GAIN, speed=0.7, t_accel=1.0, t_release=2.0, fade=1.0,
              k_pitch=HAND_K_PITCH, d_pitch=HAND_D_PITCH, pitch=0.2, point="trunk_com"):
    """Checked helping-hand settings (module docstring): share [-] in [0, 1], gain
    [N s/m] >= 0, reference speed [m/s], t_accel, t_release, fade [s] >= 0 with
    t_release >= t_accel, pitch stiffness k_pitch [N m/rad] and damping d_pitch
    [N m s/rad] >= 0 about the reference trunk pitch [rad] (forward +; default 0.2, the
    shipped gait's mean lean), on the model point `point`."""
    share, gain, speed = float(share), float(gain), float(speed)
    t_accel, t_release, fade = float(t_accel), float(t_release), float(fade)
    k_pitch, d_pitch, pitch = float(k_pitch), float(d_pitch), float(pitch)
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"hand: share must be in [0, 1], got {share}")
    if min(gain, t_accel, fade, k_pitch, d_pitch) < 0.0 or t_release < t_accel:
        raise ValueError(f"hand: need gain, t_accel, fade, k_pitch, d_pitch >= 0 and "
                         f"t_release >= t_accel (got gain {gain}, t_accel {t_accel}, "
                         f"t_release {t_release}, fade {fade}, k_pitch {k_pitch}, "
                         f"d_pitch {d_pitch})")
    return dict(share=share, gain=gain, speed=speed, t_accel=t_accel, t_release=t_release,
                fade=fade, k_pitch=k_pitch, d_pitch=d_pitch, pitch=pitch, point=str(point))


def setup_push(user, eq, push: dict | None, hand: dict | None = None) -> None:
    """Fill the push block of a user array made with extra=interface.WALK_EXTRA + PUSH_W:
    the push (:func:`push_spec` arguments) and the helping hand (:func:`hand_spec`
    arguments); either may be None (no force). Both act on one point."""
    p = push_spec(**(push or dict(force=0.0, duration=0.0)))
    h = hand_spec(**hand) if hand is not None else None
    if push is not None and h is not None and p["point"] != h["point"]:
        raise ValueError(f"push on {p['point']!r} and hand on {h['point']!r}: both must act on one point")
    point = push_point(push, hand)
    if user.size < LAYOUT.size:
        raise ValueError("user array too small for the push block")
    user[PUSH0:PUSH0 + PUSH_W] = 0.0
    fill_push(user, PUSH0, eq, dict(p, point=point))
    if h is not None:
        for k, key in ((HA_SHARE, "share"), (HA_GAIN, "gain"), (HA_SPEED, "speed"),
                       (HA_TACC, "t_accel"), (HA_TREL, "t_release"), (HA_FADE, "fade"),
                       (HA_KP, "k_pitch"), (HA_KD, "d_pitch"), (HA_PITCH, "pitch")):
            user[PUSH0 + k] = h[key]


def push_point(push, hand) -> str:
    """The model point the push and the hand act on (:func:`setup_push` arguments)."""
    if push is None and hand is not None:
        return hand_spec(**hand)["point"]
    return push_spec(**(push or dict(force=0.0, duration=0.0)))["point"]


def fill_push(user, base, eq, p: dict) -> None:
    """Write push `p` (push_spec keys) as a PUSH block at user[base:]."""
    if p["point"] not in eq.points:
        raise ValueError(f"push: model {eq.name} has no point {p['point']!r} "
                         f"(points: {', '.join(eq.points)})")
    user[base + PU_POINT] = eq.point_index(p["point"])
    user[base + PU_T0] = p["t_start"]
    user[base + PU_T1] = p["t_start"] + p["duration"]
    user[base + PU_FX] = p["force"]
    user[base + PU_FY] = p["lateral"]


@njit(cache=True)
def add_push(t, user, base, F):
    """Add the force of the PUSH block at user[base:] to F while it is on at t."""
    if user[base + PU_T0] <= t < user[base + PU_T1]:
        i = int(user[base + PU_POINT])
        F[i, 0] += user[base + PU_FX]
        F[i, 1] += user[base + PU_FY]


@njit(cache=True)
def hand_weight(t, t_release, fade):
    """The hand's grip at time t [s]: 1 until t_release, linear to 0 over fade."""
    if t < t_release:
        return 1.0
    if fade <= 0.0 or t >= t_release + fade:
        return 0.0
    return 1.0 - (t - t_release) / fade


@njit(cache=True)
def hand_speed_ref(t, speed, t_accel):
    """The hand's reference forward speed at time t [s] [m/s]."""
    if t_accel <= 0.0 or t >= t_accel:
        return speed
    return speed * t / t_accel


@njit(cache=True)
def push_ext_forces(t, P, R, V, OM, ux, user, F):
    """Ground contact forces (plant_ext_forces), plus the push while it lasts and the
    helping hand while it holds."""
    plant.plant_ext_forces(t, P, R, V, OM, ux, user, F)
    add_push(t, user, PUSH0, F)
    i = int(user[PUSH0 + PU_POINT])
    share = user[PUSH0 + HA_SHARE]
    if share > 0.0:
        w = share * hand_weight(t, user[PUSH0 + HA_TREL], user[PUSH0 + HA_FADE])
        if w > 0.0:
            v_ref = hand_speed_ref(t, user[PUSH0 + HA_SPEED], user[PUSH0 + HA_TACC])
            F[i, 0] += w * user[PUSH0 + HA_GAIN] * (v_ref - V[i, 0])
            # R[i] turns the point's body frame into the inertial frame: its z axis is
            # R[i][:, 2], leaning forward (towards +x) for a positive pitch about +y
            pitch = math.atan2(R[i, 0, 2], R[i, 2, 2])
            F[i, 4] -= w * (user[PUSH0 + HA_KP] * (pitch - user[PUSH0 + HA_PITCH])
                            + user[PUSH0 + HA_KD] * OM[i, 1])
