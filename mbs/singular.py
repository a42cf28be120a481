"""Singular configurations of a joint chain: rotation axes that align (gimbal lock).

Rotations that follow each other in one body's joint chain turn about one point. When
two of their axes become parallel (the Euler-angle floating base T1 T2 T3 R1 R2 R3 at
a middle angle of +-90 deg), the two coordinates move the body the same way: the
columns of the Jacobian, hence of the mass matrix, coincide and M is singular
(Featherstone, Rigid Body Dynamics Algorithms, 2008, s.4.5 on the singularities of
Euler-angle joints). :func:`aligned_axes` finds such pairs from the model description
and the state, so a singular M can be explained by name.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: |sin(angle between two axes)| below which they count as aligned (M's condition
#: number grows like 1 / sin^2, so 1e-6 is a condition number near 1e12)
ALIGNED_SIN = 1e-6


@dataclass
class Alignment:
    """Coordinates `first` and `second` of `body`'s chain turn about parallel axes."""
    body: str
    first: str
    second: str
    sin_angle: float
    between: dict  # {joint: value [rad]} of the rotations between them

    def __str__(self):
        where = ", ".join(f"{j} = {math.degrees(v):.4g} deg" for j, v in self.between.items())
        return (f"the axes of joints {self.first} and {self.second} (body '{self.body}') are "
                f"aligned (gimbal lock{': ' + where if where else ''}; |sin| = {self.sin_angle:.1e})")


def _rotation(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R = np.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
    return R


def rotation_runs(model) -> list:
    """The runs of three or more consecutive rotations of one body's chain (only those
    can align two moving axes through a joint between them): [(body, [Joint, ...])]."""
    runs = []
    for body in model.bodies:
        run = []
        for joint in body.joints + [None]:  # None closes the last run
            if joint is not None and joint.is_rotation:
                run.append(joint)
                continue
            if len(run) >= 3:
                runs.append((body.name, run))
            run = []
    return runs


def aligned_axes(model, joint_values: dict, tol: float = ALIGNED_SIN, runs=None) -> list:
    """Pairs of coordinates of one chain's rotation run whose axes are parallel.

    model: the mbs.Model; joint_values: {joint name: angle [rad]} (joints missing from
    it, e.g. frozen ones, take their q0); runs: rotation_runs(model), if already known.
    Returns Alignment items, most aligned first.
    """
    found = []
    for body, run in (rotation_runs(model) if runs is None else runs):
        R, seen = np.eye(3), []
        for joint in run:
            axis = R[:, joint.axis]  # the joint's axis in the frame before the run
            if not model.is_frozen(joint) and joint.nature == "independent":
                for k, (other, other_axis) in enumerate(seen):
                    s = float(np.linalg.norm(np.cross(axis, other_axis)))
                    if s < tol:
                        between = {j.name: joint_values.get(j.name, j.q0) for j, _ in seen[k + 1:]}
                        found.append(Alignment(body, other.name, joint.name, s, between))
                seen.append((joint, axis))
            R = R @ _rotation(joint.axis, joint_values.get(joint.name, joint.q0))
    return sorted(found, key=lambda a: a.sin_angle)


def explain_singular(eq, q, tol: float = ALIGNED_SIN) -> str:
    """A sentence naming aligned joint axes of generated model eq at q, or ''."""
    model, runs = eq.rotation_runs()
    if not runs:
        return ""
    found = aligned_axes(model, dict(zip(eq.joints, map(float, q))), tol, runs)
    return "; ".join(str(a) for a in found)
