"""Stick-figure geometry of a CoMan (or human walker) posture, for plots and animations.

:func:`figure_points` gives the 3D position [m] of every model point at a configuration q
plus the knees, which the CoMan has no model point for: the knee axis sits 0.1024 +
0.1234 m below the hip centre along the thigh's own -z (coman_model.description: the
HipYaw offset (0, 0, -0.1024) and the KneeSag offset (0, 0, -0.1234); HipYaw turns about
that very axis, so the knee is exact in 3D too). :func:`segments` lists the bones that
exist in a model, each tagged trunk, right, left or rope (the SkyWalker's ropes, from
their ground points to the neck anchors, report s.7.1, fig. 7.1).
"""
from __future__ import annotations

import numpy as np

#: hip centre -> knee axis along the thigh [m] (coman_model.description joint offsets)
THIGH = 0.1024 + 0.1234

#: (point a, point b, group); a bone is drawn when the model has both points
BONES = (
    ("hip_centre", "trunk_com", "trunk"), ("trunk_com", "r_neck", "trunk"),
    ("trunk_com", "l_neck", "trunk"), ("r_neck", "l_neck", "trunk"),
    ("r_hip", "hip_centre", "trunk"), ("hip_centre", "l_hip", "trunk"),
    ("r_hip", "r_knee", "right"), ("r_knee", "r_ankle", "right"),
    ("r_ankle", "r_heel", "right"), ("r_heel", "r_ball", "right"), ("r_ball", "r_ankle", "right"),
    ("l_hip", "l_knee", "left"), ("l_knee", "l_ankle", "left"),
    ("l_ankle", "l_heel", "left"), ("l_heel", "l_ball", "left"), ("l_ball", "l_ankle", "left"),
    ("r_rope_fixed", "r_neck", "rope"), ("l_rope_fixed", "l_neck", "rope"),
)
GROUP_COLORS = {"trunk": "k", "right": "tab:red", "left": "tab:blue", "rope": "tab:olive"}


def figure_points(eq, q) -> dict:
    """{point name: (3,) position [m]} of every model point at q, plus r_knee / l_knee."""
    S = eq.all_sensors(np.asarray(q, float), np.zeros(eq.nq))
    P = {name: S["P"][i].copy() for i, name in enumerate(eq.points)}
    for side in "rl":
        hip = f"{side}_hip"
        if f"{side}_knee" not in P and hip in P:
            i = eq.point_index(hip)
            P[f"{side}_knee"] = S["P"][i] + S["R"][i] @ np.array([0.0, 0.0, -THIGH])
    return P


def segments(eq):
    """The bones of BONES whose two points the model has (knees always: see above)."""
    have = set(eq.points) | {f"{s}_knee" for s in "rl" if f"{s}_hip" in eq.points}
    return [b for b in BONES if b[0] in have and b[1] in have]
