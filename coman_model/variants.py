"""The registered CoMan models (pyproject.toml [tool.mbs.models]).

* ``coman``: the full 3D robot, 29 coordinates (6 floating base + 23 joints).
* ``coman_groundwalker``: the report's 2D GroundWalker (report 4.2 steps 7-8, 4.3.1):
  floating base reduced to forward x (FB_T1), vertical z (FB_T3) and pitch (FB_R2), the
  six sagittal leg joints free; the other base joints, every non-sagittal leg joint and
  the whole upper body (waist, arms) locked at home and frozen at generation: 9
  coordinates.
* ``coman_skywalker``: the report's SkyWalker (report 4.2 step 7, 7.1, fig 7.1): the robot
  hung by two ropes from two fixed ground points to the two neck anchors ``r_neck`` /
  ``l_neck``, as two ``distance`` constraints (what the report's Robotran model did:
  "we impose a constant distance between the centers of these circles and two anchor
  points located at the neck"), plus two links ``rope_r`` / ``rope_l`` between the same
  points for a tension-only rope force (report 7.2.1, robot on the ground with slack
  ropes).
* ``coman_skywalker_ropes``: the same tree and points with the links only (no
  constraints), for simulations where the ropes are forces (slack allowed) and the
  simulator should not see any constraint.

SkyWalker dimension (a choice, documented): the legs are sagittal like the GroundWalker
(the report froze the non-sagittal joints in all its models, 4.3.1, 8.2) and the upper
body is frozen, but the floating base keeps all six joints. Reason: in a sagittal-only
base (x, z, pitch) two ropes symmetric about the mid-plane give two identical
constraint equations (a rank-deficient constraint Jacobian); with the 3D base they are
independent, and the hung robot keeps the four free motions of the real one (swing
forward and sideways, bifilar yaw, pitch about the neck line). 12 coordinates, 2
constraint equations.

Rope geometry [EST, the report gives no numbers]: the ground points sit vertically above
the neck anchors at the home posture, ROPE_LENGTH above them; the base height at home
puts the soles SKY_CLEARANCE above the ground. The neck anchors are directly above the
whole-body CoM at home (description.NECK_ANCHOR), so the home posture is a hanging
equilibrium and satisfies the constraints exactly.
"""
from __future__ import annotations

import numpy as np

from .description import HIP_HEIGHT, SAGITTAL_LEG_JOINTS, build_coman, zero_pose_frames

#: Rope length [m] (ground point to neck anchor) [EST].
ROPE_LENGTH = 0.5
#: Sole height above the ground when hanging at home [m] [EST: "just above the ground"].
SKY_CLEARANCE = 0.02

GROUNDWALKER_FREE = ["FB_T1", "FB_T3", "FB_R2"] + SAGITTAL_LEG_JOINTS
SKYWALKER_FREE = ["FB_T1", "FB_T2", "FB_T3", "FB_R1", "FB_R2", "FB_R3"] + SAGITTAL_LEG_JOINTS


def coman(forearms="none"):
    """Full 3D CoMan: 29 coordinates (FB_T1..FB_R3, right leg, left leg, waist, arms)."""
    return build_coman("coman", forearms=forearms)


def coman_groundwalker(forearms="none"):
    """2D GroundWalker: q = FB_T1 FB_T3 FB_R2 RHipSag RKneeSag RAnkSag LHipSag LKneeSag LAnkSag."""
    return build_coman("coman_groundwalker", forearms=forearms, free=GROUNDWALKER_FREE)


def _skywalker(name, constraints, forearms="none"):
    model = build_coman(name, forearms=forearms, free=SKYWALKER_FREE,
                        base_q0={"FB_T3": HIP_HEIGHT + SKY_CLEARANCE})
    origin, rot = zero_pose_frames(model)
    base = np.array([0.0, 0.0, HIP_HEIGHT + SKY_CLEARANCE])  # Waist origin at home
    for side in ("r", "l"):
        neck = model.point(f"{side}_neck")
        p = base + origin[neck.body] + rot[neck.body] @ neck.position
        model.add_point(f"{side}_rope_fixed", "ground", p + np.array([0.0, 0.0, ROPE_LENGTH]))
        model.add_link(f"rope_{side}", f"{side}_rope_fixed", f"{side}_neck")
        if constraints:
            model.add_constraint(f"rope_{side}", "distance", f"{side}_rope_fixed",
                                 f"{side}_neck", length=ROPE_LENGTH)
    return model


def coman_skywalker(forearms="none"):
    """SkyWalker hung by two rope constraints (and the two rope links): 12 coordinates."""
    return _skywalker("coman_skywalker", True, forearms)


def coman_skywalker_ropes(forearms="none"):
    """SkyWalker with the two ropes as links only (tension-only rope forces), no constraints."""
    return _skywalker("coman_skywalker_ropes", False, forearms)
