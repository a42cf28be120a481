"""Assembly of closed loops (Robotran's MbsPart / close_loops before a run).

The compiled loop keeps h(q) = 0 by Newton-Raphson from the previous step, which needs
a good start; this module finds a closed configuration from a rough one first, by
least squares on the dependent coordinates (scipy), and the matching velocities.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from .model import ModelError


def assemble(eq, q, qd, params, dependent, tol=1e-12):
    """Move q[dependent] (in place) so that h(q) = 0, and set qd[dependent] from J qd = 0.

    Raises ModelError naming the constraints when no closed configuration is found.
    """
    dependent = np.asarray(dependent, dtype=np.int64)
    if eq.nh == 0 or dependent.size == 0:
        return q, qd

    def residual(qv):
        q[dependent] = qv
        return eq.constraints(q, qd, params)[0]

    def jac(qv):
        q[dependent] = qv
        return eq.constraints(q, qd, params)[1][:, dependent]

    sol = least_squares(residual, q[dependent].copy(), jac=jac, xtol=1e-15, ftol=1e-15, gtol=1e-15)
    q[dependent] = sol.x
    h, J, _ = eq.constraints(q, qd, params)
    if np.abs(h).max() > max(tol, 1e-9):
        names = ", ".join(c[0] for c in eq.meta["constraints"])
        raise ModelError(f"cannot close the loops ({names}) of '{eq.name}' from the initial "
                         f"configuration: residual {np.abs(h).max():.3g}")
    free = np.setdiff1d(np.arange(eq.nq), dependent)
    qd[dependent] = np.linalg.solve(J[:, dependent], -J[:, free] @ qd[free])
    return q, qd
