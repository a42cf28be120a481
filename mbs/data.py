"""Run data (Robotran's MbsData): state, forces, user states, parameters, partition.

The constant description lives in the generated model (:class:`mbs.GeneratedModel`);
everything that changes during a run lives here, as in Pinocchio's Model/Data split.
All arrays are 0-based numpy float64 (Robotran's are 1-based).
"""
from __future__ import annotations

import numpy as np

from .model import ModelError


class MbsData:
    """State and partition of one run of a generated model.

    q, qd, qdd [m, rad, /s, /s^2]: all coordinates; Qq: joint forces [N, Nm];
    frc, trq: (nbody, 3) body forces/torques at the CoM (body frame);
    ux, uxd: user states and their derivatives; params: the parameter vector;
    t: time [s]. The partition of coordinates is independent (integrated), dependent
    (solved from the constraints), locked (held at their value) and driven (imposed
    by the `driven_joints` hook).
    """

    def __init__(self, eq, n_ux: int = 0, params=None):
        self.eq = eq
        nq = eq.nq
        self.t = 0.0
        # time is t_origin + step * dt inside a run, so a restart from a saved state
        # computes bit-identical times (and so bit-identical hook outputs)
        self.t_origin = 0.0
        self.step = 0
        self.q = eq.q0.copy()
        self.qd = eq.qd0.copy()
        self.qdd = np.zeros(nq)
        self.Qq = np.zeros(nq)
        self.frc = np.zeros((eq.nbody, 3))
        self.trq = np.zeros((eq.nbody, 3))
        self.ux = np.zeros(n_ux)
        self.uxd = np.zeros(n_ux)
        self.params = eq.params.copy() if params is None else np.array(params, dtype=float)
        eq.check_params(self.params)
        natures = eq.meta["joint_natures"]
        self.nature = list(natures)
        # default: automatic (QR pivoting in mbs.dirdyn), or the coupled joints of a model
        # whose constraints are all couplings (URDF mimic joints)
        self.dependent: list[int] = [eq.joint_index(n) for n in eq.meta.get("preferred_dependent", [])]

    # ---- partition --------------------------------------------------------------
    def _idx(self, joint) -> int:
        return joint if isinstance(joint, (int, np.integer)) else self.eq.joint_index(joint)

    def lock(self, *joints, value=None):
        """Hold joints at their current (or given) value."""
        for j in joints:
            i = self._idx(j)
            self.nature[i] = "locked"
            if value is not None:
                self.q[i] = value
            self.qd[i] = 0.0

    def drive(self, *joints):
        """Impose q, qd, qdd of joints through the `driven_joints` hook."""
        for j in joints:
            self.nature[self._idx(j)] = "driven"

    def free(self, *joints):
        for j in joints:
            self.nature[self._idx(j)] = "independent"

    def set_dependent(self, *joints):
        """Choose the dependent coordinates of the constraints (default: automatic)."""
        self.dependent = [self._idx(j) for j in joints]

    def index_sets(self):
        """(independent-or-dependent, locked, driven) coordinate index arrays."""
        nat = self.nature
        free = np.array([i for i, n in enumerate(nat) if n == "independent"], dtype=np.int64)
        locked = np.array([i for i, n in enumerate(nat) if n == "locked"], dtype=np.int64)
        driven = np.array([i for i, n in enumerate(nat) if n == "driven"], dtype=np.int64)
        return free, locked, driven

    def set(self, **values):
        """Set coordinates by name: data.set(FB_T3=0.5, RKneeSag=-0.3)."""
        for name, v in values.items():
            self.q[self.eq.joint_index(name)] = v

    def copy_state(self) -> dict:
        return {"t": self.t, "q": self.q.copy(), "qd": self.qd.copy(), "ux": self.ux.copy(),
                "t_origin": self.t_origin, "step": self.step}

    def __repr__(self):
        free, locked, driven = self.index_sets()
        return (f"MbsData({self.eq.name}: t={self.t:g}, {len(free)} free, {len(locked)} locked, "
                f"{len(driven)} driven, {self.ux.size} user states)")


def check_finite(name, array, t):
    if not np.all(np.isfinite(array)):
        raise ModelError(f"{name} is not finite at t={t}")
