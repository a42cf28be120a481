"""Geyer's ground contact model at the foot contact points (flat ground z = 0).

The model of GH2010 appendix (spec geyer_reflex.md 5), which the report integrated in
its GroundWalker (report 4.3.1), per contact point, with ``dz = z`` (contact when
``z <= 0``):

* vertical: ``F_z = -k_gz z (1 - zd / v_gz_max)`` if ``zd < v_gz_max``, else 0 (>= 0:
  compression speed adds force, the force vanishes when the point rises faster than
  v_gz_max);
* stiction: ``F_t = -k_gx d (1 + sgn(d) vt / v_gx_max)`` per horizontal axis, ``d`` the
  displacement from the anchor, only while ``F_z > 0`` (a spring plus a damper of
  coefficient ``k_gx |d| / v_gx_max``);
* sliding: ``F_t = -mu_slide F_z vt / |vt|``; the anchor follows the point; below
  ``|vt| = v_limit`` the friction is made linear, ``-mu_slide F_z vt / v_limit``
  (a choice: the sign of the velocity otherwise chatters at the step rate inside
  the RK4 stages, and the point returns to stiction below v_limit anyway);
* stick -> slide when ``|F_t,stick| > mu_stick F_z``; slide -> stick when
  ``|vt| < v_limit``, the anchor becoming the point's position at that instant, or
  (a fixed-step addition) when the sliding velocity reversed since the last step
  (friction cannot reverse a motion: the point stopped in between; without this a
  light foot point can slide back and forth faster than v_limit at the step rate);
* touch-down starts in stiction ([SLX] initial condition) with the anchor at the
  touch-down point: the first accepted step with z <= 0 anchors the point where it is
  (a point already in contact at the start is anchored there); while a point is out of
  contact its anchor follows it, so RK4 stages that reach the ground before the next
  accepted step use the last accepted position.

The modes and anchors are discrete states, updated only in ``step_update`` (after each
accepted step, with the point kinematics of the new state), never inside RK4 stages.

2D (GroundWalker, heel and ball points): the tangential force is along x only, as the
report's GCM ("no lateral force", 4.3.1). 3D (sole corners): the same law on x and y,
each axis with Geyer's spring-damper, the stick/slide tests on the horizontal vector
(an extension the report left as future work; [M]'s mesh model does the same per axis).

Parameter sets (:func:`ground_params`): ``"coman"`` (default) = report Table 4.1 "CoMan
model" column; ``"geyer"`` = Table 4.1 "Geyer's model" column (Geyer's law with the
report's mass-scaled stiffnesses); ``"geyer80"`` = GH2010's own 80 kg values (spec
geyer_reflex.md 5).

Stability at the simulator's 0.5 ms RK4 step (checked): the springs are harmless (a
point carrying a quarter of the 28.9 kg GroundWalker: omega = sqrt(27818 / 7.2) = 62
rad/s, omega dt = 0.03; a free foot on two points about 280 rad/s, 0.14). The stiff part
is Geyer's deflection-proportional vertical damping ``k_gz |z| / v_gz,max`` acting on
the light foot (RFoot, 0.0029 kg m^2 about the ankle axis): at a few mm of penetration
the foot-pitch mode has lambda dt near RK4's limit, and after the 5 cm drop the
lightly loaded ball point then sat in a spurious step-rate limit cycle (velocities in
the RK4 stages unrelated to the motion; the ball "sliding" for 0.35 s). Checked against
dt = 1e-4 (clean): capping the vertical damping coefficient at ``c_gz_max = 600 N s/m``
per point (reached at 2.2 mm penetration with Table 4.1 values; the static sink is 2.5
mm) removes it: drop test at 0.5 ms with the cap vs 0.1 ms without: same final drift
(-17.1 vs -16.9 mm), lowest waist 0.5068 vs 0.5098 m, no spurious sliding. The cap is
part of every parameter set (a choice for the fixed 0.5 ms step, [EST]); pass
``c_gz_max=math.inf`` with dt <= 1e-4 for Geyer's law unchanged.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from mbs.layout import Layout

# ---- parameter block: its fields (offsets from the block's start) -------------------------
GROUND = Layout("ground parameter block")
G_KZ = GROUND.field("k_gz", "vertical stiffness per point [N/m]")
G_VZ = GROUND.field("v_gz_max", "[m/s]")
G_KX = GROUND.field("k_gx", "horizontal stiction stiffness per point [N/m]")
G_VX = GROUND.field("v_gx_max", "[m/s]")
G_MU_STICK = GROUND.field("mu_stick")
G_MU_SLIDE = GROUND.field("mu_slide")
G_VLIM = GROUND.field("v_limit", "slide -> stick velocity limit [m/s]")
G_3D = GROUND.field("three_d", "1: tangential force along x and y; 0: x only (2D)")
G_CZ_MAX = GROUND.field("c_gz_max", "cap of the vertical damping coefficient "
                        "k_gz |z| / v_gz,max [N s/m]")
GROUND_W = GROUND.size

# ---- per contact point block: its fields (offsets from the block's start) -----------------
CONTACT = Layout("contact point block")
C_PT = CONTACT.field("point", "point index (generated order)")
C_FOOT = CONTACT.field("foot", "0 right, 1 left")
C_MODE = CONTACT.field("mode", "STICK or SLIDE")
C_CONTACT = CONTACT.field("contact", "1 while z <= 0 (at the last accepted step)")
C_AX = CONTACT.field("anchor_x", "anchor x [m]")
C_AY = CONTACT.field("anchor_y", "anchor y [m]")
C_FX = CONTACT.field("force_x", "force at the last accepted step (what the sensor reads) [N]")
C_FY = CONTACT.field("force_y", "[N]")
C_FZ = CONTACT.field("force_z", "[N]")
C_VX = CONTACT.field("speed_x", "tangential velocity at the last accepted step (slide -> "
                     "stick on reversal) [m/s]")
C_VY = CONTACT.field("speed_y", "[m/s]")
CONTACT_W = CONTACT.size
STICK, SLIDE = 0.0, 1.0

#: report Table 4.1, "Value in the CoMan model"
COMAN = dict(k_gz=27818.0, v_gz_max=0.1, k_gx=5000.0, v_gx_max=0.1, mu_stick=0.9,
             mu_slide=0.8, v_limit=0.01, c_gz_max=600.0)
#: report Table 4.1, "Value in Geyer's model" (k_gx 2782 = 0.354 x 7848; k_gz 27818 is
#: 0.354 x 80 x 9.81 / 0.01, see spec geyer_reflex.md 5)
GEYER = dict(k_gz=27818.0, v_gz_max=0.03, k_gx=2782.0, v_gx_max=0.03, mu_stick=0.9,
             mu_slide=0.8, v_limit=0.01, c_gz_max=600.0)
#: GH2010's 80 kg walker (spec geyer_reflex.md 5): k = m g / 1 cm and m g / 10 cm
GEYER80 = dict(k_gz=78480.0, v_gz_max=0.03, k_gx=7848.0, v_gx_max=0.03, mu_stick=0.9,
               mu_slide=0.8, v_limit=0.01, c_gz_max=600.0)
PARAMETER_SETS = {"coman": COMAN, "geyer": GEYER, "geyer80": GEYER80}

#: contact points per foot: 2D heel and ball (report 4.3.1), 3D the four sole corners
POINTS_2D = ("heel", "ball")
POINTS_3D = ("sole_front_left", "sole_front_right", "sole_back_left", "sole_back_right")


def ground_params(kind="coman", **overrides) -> dict:
    """The parameter dict of a named set ('coman', 'geyer', 'geyer80'), with overrides
    (k_gz, v_gz_max, k_gx, v_gx_max, mu_stick, mu_slide, v_limit, c_gz_max)."""
    if kind not in PARAMETER_SETS:
        raise ValueError(f"unknown ground parameter set '{kind}' (have {sorted(PARAMETER_SETS)})")
    p = dict(PARAMETER_SETS[kind])
    unknown = set(overrides) - set(p)
    if unknown:
        raise ValueError(f"unknown ground parameters {sorted(unknown)}")
    p.update(overrides)
    return p


def parameter_block(params: dict, three_d: bool) -> np.ndarray:
    """The GROUND_W floats of the ground block."""
    b = np.zeros(GROUND_W)
    b[G_KZ], b[G_VZ] = params["k_gz"], params["v_gz_max"]
    b[G_KX], b[G_VX] = params["k_gx"], params["v_gx_max"]
    b[G_MU_STICK], b[G_MU_SLIDE] = params["mu_stick"], params["mu_slide"]
    b[G_VLIM] = params["v_limit"]
    b[G_3D] = 1.0 if three_d else 0.0
    b[G_CZ_MAX] = params["c_gz_max"]
    return b


def contact_points(eq, three_d=None):
    """[(point name, foot 0/1)] of a generated model: corners in 3D, heel/ball in 2D.

    three_d None: 3D when the model has a lateral base translation (FB_T2).
    """
    if three_d is None:
        three_d = "FB_T2" in eq.joints
    names = POINTS_3D if three_d else POINTS_2D
    return [(f"{side}_{n}", foot) for foot, side in enumerate("rl") for n in names]


#: each foot's reference point, where the wrench of its contact points is applied
FOOT_REF = ("r_sole", "l_sole")


def fill_contacts(user, base, eq, points, foot_pts=None, foot_ref=FOOT_REF):
    """Write the contact point blocks (anchors at the current positions are set by the
    first step_update)."""
    if foot_pts is not None:
        user[foot_pts] = eq.point_index(foot_ref[0])
        user[foot_pts + 1] = eq.point_index(foot_ref[1])
    for k, (name, foot) in enumerate(points):
        c = base + k * CONTACT_W
        user[c:c + CONTACT_W] = 0.0
        user[c + C_PT] = eq.point_index(name)
        user[c + C_FOOT] = foot
        user[c + C_MODE] = STICK


# ---- compiled pieces ------------------------------------------------------------------------
@njit(cache=True)
def _sgn(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True)
def vertical_force(g, user, z, zd):
    """Geyer: -k z (1 - zd / v_max) = -k z - (k |z| / v_max) zd, never pulling; the
    damping coefficient k |z| / v_max is capped at G_CZ_MAX (see the module doc)."""
    if z > 0.0:
        return 0.0
    k = user[g + G_KZ]
    c = -k * z / user[g + G_VZ]
    if c > user[g + G_CZ_MAX]:
        c = user[g + G_CZ_MAX]
    f = -k * z - c * zd
    return f if f > 0.0 else 0.0


@njit(cache=True)
def stiction_force(g, user, d, v):
    return -user[g + G_KX] * d * (1.0 + _sgn(d) * v / user[g + G_VX])


@njit(cache=True)
def point_force(g, user, c, px, py, pz, vx, vy, vz):
    """(fx, fy, fz) on the point of contact block c at position p, velocity v."""
    fz = vertical_force(g, user, pz, vz)
    if fz <= 0.0:
        return 0.0, 0.0, 0.0
    three_d = user[g + G_3D] != 0.0
    if user[c + C_MODE] == SLIDE:
        if three_d:
            speed = math.sqrt(vx * vx + vy * vy)
        else:
            speed = abs(vx)
        # Coulomb friction opposite to the velocity, regularised linearly below
        # v_limit (where the point returns to stiction anyway at the next step): a
        # discontinuous sign at |v| ~ 0 chatters at the step rate inside RK4
        f = -user[g + G_MU_SLIDE] * fz / max(speed, user[g + G_VLIM])
        return f * vx, (f * vy if three_d else 0.0), fz
    fx = stiction_force(g, user, px - user[c + C_AX], vx)
    fy = stiction_force(g, user, py - user[c + C_AY], vy) if three_d else 0.0
    return fx, fy, fz


@njit(cache=True)
def ext_forces(P, V, user, g, base, n, foot_pts, F):
    """Add the contact forces of n contact blocks to F, as one wrench per foot.

    The forces of a foot's contact points are summed into a force and a torque at the
    foot's reference point (point index user[foot_pts + foot], e.g. the sole centre):
    the same rigid-body wrench, but half (2D) or a quarter (3D) of the point wrenches
    the simulator has to transfer to the bodies.
    """
    for foot in range(2):
        r = int(user[foot_pts + foot])
        fx_t, fy_t, fz_t, mx, my, mz = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        for k in range(n):
            c = base + k * CONTACT_W
            if int(user[c + C_FOOT]) != foot:
                continue
            p = int(user[c + C_PT])
            fx, fy, fz = point_force(g, user, c, P[p, 0], P[p, 1], P[p, 2], V[p, 0], V[p, 1], V[p, 2])
            if fz == 0.0:
                continue
            dx, dy, dz = P[p, 0] - P[r, 0], P[p, 1] - P[r, 1], P[p, 2] - P[r, 2]
            fx_t += fx
            fy_t += fy
            fz_t += fz
            mx += dy * fz - dz * fy
            my += dz * fx - dx * fz
            mz += dx * fy - dy * fx
        if fz_t != 0.0:
            F[r, 0] += fx_t
            F[r, 1] += fy_t
            F[r, 2] += fz_t
            F[r, 3] += mx
            F[r, 4] += my
            F[r, 5] += mz


@njit(cache=True)
def step_update(P, V, user, g, base, n, grf):
    """Discrete states after an accepted step: contact flags, stick/slide modes, anchors;
    then the forces at the new state and the vertical force per foot into user[grf:grf+2]
    (the F/T sensor: sum over that foot's contact points)."""
    three_d = user[g + G_3D] != 0.0
    user[grf] = 0.0
    user[grf + 1] = 0.0
    for k in range(n):
        c = base + k * CONTACT_W
        p = int(user[c + C_PT])
        px, py, pz = P[p, 0], P[p, 1], P[p, 2]
        vx, vy, vz = V[p, 0], V[p, 1], V[p, 2]
        if pz > 0.0:  # flight: reset to stiction, the anchor follows the point
            user[c + C_CONTACT] = 0.0
            user[c + C_MODE] = STICK
            user[c + C_AX], user[c + C_AY] = px, py
        elif user[c + C_CONTACT] == 0.0:  # touch-down: stiction, anchored here
            user[c + C_CONTACT] = 1.0
            user[c + C_MODE] = STICK
            user[c + C_AX], user[c + C_AY] = px, py
        else:
            fz = vertical_force(g, user, pz, vz)
            if user[c + C_MODE] == STICK:
                fx = stiction_force(g, user, px - user[c + C_AX], vx)
                fy = stiction_force(g, user, py - user[c + C_AY], vy) if three_d else 0.0
                ft = math.sqrt(fx * fx + fy * fy)
                if fz > 0.0 and ft > user[g + G_MU_STICK] * fz:
                    user[c + C_MODE] = SLIDE
                    user[c + C_AX], user[c + C_AY] = px, py
            else:
                vy_ = vy if three_d else 0.0
                speed = math.sqrt(vx * vx + vy_ * vy_)
                user[c + C_AX], user[c + C_AY] = px, py
                reversed_ = vx * user[c + C_VX] + vy_ * user[c + C_VY] < 0.0
                if speed < user[g + G_VLIM] or reversed_:
                    user[c + C_MODE] = STICK
        user[c + C_VX], user[c + C_VY] = vx, (vy if three_d else 0.0)
        fx, fy, fz = point_force(g, user, c, px, py, pz, vx, vy, vz)
        user[c + C_FX], user[c + C_FY], user[c + C_FZ] = fx, fy, fz
        user[grf + int(user[c + C_FOOT])] += fz
