"""User hooks (Robotran's user functions) and their do-nothing defaults.

Every hook has one signature, whether it is a numba function (fast path: the whole
fixed-step loop runs compiled) or a plain Python function (prototyping; same results).
Hooks fill the arrays they are given in place; `user` is a float64 array the caller
owns (parameters, discrete states, controller outputs held between periods).

==================  ========================================================  ===================
hook                signature (fills the last array)                          Robotran name
==================  ========================================================  ===================
joint_forces        (t, q, qd, ux, user, Qq)            Qq zeroed before      user_JointForces
ext_forces          (t, P, R, V, OM, ux, user, F)       F (npt, 6): force and user_ExtForces
                                                        torque at each point,
                                                        inertial frame
link_forces         (t, Z, Zd, ux, user, Fl)            Fl (nlink), tension>0 user_LinkForces
derivatives         (t, q, qd, ux, user, uxd)                                 user_Derivatives
driven_joints       (t, user, qc, qdc, qddc)            per driven joint      user_DrivenJoints
controller          (t, q, qd, ux, user)                at its own period     user_compute_output
step_update         (t, q, qd, P, R, V, OM, ux, user)   after each step       user_dirdyn_loop
record              (t, q, qd, ux, user, row)           named channels row
stop                (t, q, qd, ux, user) -> bool        True stops the run
==================  ========================================================  ===================
"""
from __future__ import annotations

from dataclasses import dataclass, field

from numba import njit
from numba.core.registry import CPUDispatcher


@njit(cache=True)
def no_joint_forces(t, q, qd, ux, user, Qq):
    pass


@njit(cache=True)
def no_ext_forces(t, P, R, V, OM, ux, user, F):
    pass


@njit(cache=True)
def no_link_forces(t, Z, Zd, ux, user, Fl):
    pass


@njit(cache=True)
def no_derivatives(t, q, qd, ux, user, uxd):
    pass


@njit(cache=True)
def no_driven_joints(t, user, qc, qdc, qddc):
    pass


@njit(cache=True)
def no_controller(t, q, qd, ux, user):
    pass


@njit(cache=True)
def no_step_update(t, q, qd, P, R, V, OM, ux, user):
    pass


@njit(cache=True)
def no_record(t, q, qd, ux, user, row):
    pass


@njit(cache=True)
def never_stop(t, q, qd, ux, user):
    return False


DEFAULTS = {
    "joint_forces": no_joint_forces,
    "ext_forces": no_ext_forces,
    "link_forces": no_link_forces,
    "derivatives": no_derivatives,
    "driven_joints": no_driven_joints,
    "controller": no_controller,
    "step_update": no_step_update,
    "record": no_record,
    "stop": never_stop,
}


@dataclass
class Hooks:
    """The hooks of a run. Unset hooks do nothing.

    controller_period [s]: period of the `controller` hook (a multiple of dt);
    channels: {name: width} of what `record` writes, in order, e.g. {"grf": 2};
    n_ux: number of user states integrated with the mechanics;
    points: the names of the points whose kinematics (P, R, V, OM) the hooks read in
    the loop (ext_forces, step_update; the loop itself reads R of the points that
    ext_forces loads and P, R of the link points), or None: every point, computed at
    every evaluation. Declared, only those are computed (Robotran's sensor list, report
    section 2.2): the loop's point kinematics kernel is then one of those points alone
    (mbs.loader.GeneratedModel.point_kinematics_for, the same bits for them) and the
    other rows of P, R, V, OM stay NaN for the whole run, so a hook that reads one
    gives a non-finite force, which the loop's NaN guard stops the run on
    (SimulationError). The plain-Python loop (Python hooks) computes every point.
    Declared, they are also the points where ext_forces acts, as Robotran's
    user_ExtForces acts at its force sensors: the loop clears and applies their rows of
    F alone, and a force written at another point (on a body) is not applied; the run
    then ends with a SimulationError naming that point, its record kept.
    """
    joint_forces: object = None
    ext_forces: object = None
    link_forces: object = None
    derivatives: object = None
    driven_joints: object = None
    controller: object = None
    step_update: object = None
    record: object = None
    stop: object = None
    controller_period: float = 1e-3
    channels: dict = field(default_factory=dict)
    user: object = None
    n_ux: int = 0
    points: tuple | None = None

    def resolved(self) -> dict:
        return {name: (getattr(self, name) or default) for name, default in DEFAULTS.items()}

    @property
    def compiled(self) -> bool:
        """True when every given hook is a numba function (the fast, all-compiled loop)."""
        return all(isinstance(h, CPUDispatcher) for h in self.resolved().values())

    def is_set(self, name) -> bool:
        return getattr(self, name) is not None
