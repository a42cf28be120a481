"""The fixed-step simulation loop: one RK4 / Euler step after another, all compiled.

This is an ordinary module: read it top to bottom, set a breakpoint in it (the Python
path runs these very functions as Python), import it. One derivative evaluation
(:func:`_evaluate`) follows Robotran's order (mbs_dirdyn.c):
driven joints -> loop closure (Newton-Raphson on h(q) = 0 for the dependent
coordinates, qd_v from J qd = 0) -> forces (points, links, joints) -> M, c -> reduced
equations for the independent accelerations -> user derivatives. The state integrated
is y = [q_u, qd_u, ux]; discrete states (contact anchors, controller outputs) change
only between steps (:func:`_post_step`), never inside RK4 stages.

**Where the model and the hooks come from.** The loop calls the model's functions
(``joint_trig``, ``mass_matrix_trig``, ``nonlinear_terms_trig``,
``point_kinematics_trig``, ``tree_solve``, ``link_kinematics``, ``constraints``) and the hooks (``hook_joint_forces`` ... ``hook_stop``, the roles of
:mod:`mbs.hooks`) as module globals. :func:`mbs.dirdyn.loop_module` executes this file
once per model and hook set as module ``mbs_loop_<key>``, binds those globals, and gives
its compiled functions a numba cache entry keyed on that copy (see :mod:`mbs.cache`):
numba then inlines the hooks into one compiled loop (no reference counting:
``_nrt=False`` makes any allocation a compile error) and its on-disk cache holds across
processes. Imported plainly, the globals are the do-nothing hooks and no model. Every
function works on ``w``, the run's :class:`mbs.workspace.Workspace`.

Why globals and not arguments (measured with numba 0.68 on this project's machine):
a function that takes a jitted function as an argument is specialised on the
dispatcher object, whose type does not survive pickling, so its cache never hits in a
new process (it recompiles and adds an index entry each time). Declaring the arguments
as first-class function types (``numba.types.FunctionType``) does cache, but each call
from Python unboxes every function again (235 us per call for two functions; 65 us
through objects of numba's wrapper-address protocol), each hook call goes through a
pointer (3.9 ns against 0.6 ns inlined, for three array arguments), and through the
wrapper-address objects an exception raised in a hook is printed and lost.

Which functions are compiled where: GENERIC_PIECES (no hook, no model function) once,
in this module itself; MODEL_PIECES once per model; the rest (what calls hooks) once
per hook set, inlined into :func:`_run_steps`, the one compiled entry point.
"""
from __future__ import annotations

import math
from enum import IntEnum

from numba import njit

# absolute imports: mbs.dirdyn.loop_module executes this file as other modules too
from mbs.hooks import (never_stop, no_controller, no_derivatives, no_driven_joints,
                       no_ext_forces, no_joint_forces, no_link_forces, no_record, no_step_update)
from mbs.linalg import (chol_factor, chol_solve, fill, ltdl_factor, ltdl_solve, lu_factor,
                        lu_solve)


class Status(IntEnum):
    """How a run (or one call of the loop) ended; the loop returns these as ints."""
    T_END = 0          #: t_end reached (or the steps asked for are done)
    STOP = 1           #: the stop hook returned True
    LOOP_CLOSURE = 2   #: Newton-Raphson on h(q) = 0 did not converge
    SINGULAR_MASS = 3  #: the (reduced) mass matrix is not positive definite
    # the NaN guard: which quantity (or hook output) was the first non-finite one
    STATE = 10         #: the integrated state y = [q_u, qd_u, ux]
    QDD = 11           #: an acceleration qdd (or a reaction Qc) from finite forces
    QQ = 12            #: the joint_forces hook's Qq
    UXD = 13           #: the derivatives hook's uxd
    F = 14             #: the ext_forces hook's point forces F
    FL = 15            #: the link_forces hook's tensions Fl
    DRIVEN = 16        #: the driven_joints hook's motion

    @property
    def text(self) -> str:
        """What meta.json's stop_reason says (the first words)."""
        return _STATUS_TEXT[self]

    @property
    def failed(self) -> bool:
        """True for the ends that raise SimulationError (all but T_END and STOP)."""
        return self >= Status.LOOP_CLOSURE


_STATUS_TEXT = {
    Status.T_END: "t_end reached", Status.STOP: "stop condition",
    Status.LOOP_CLOSURE: "loop closure failed (Newton-Raphson)",
    Status.SINGULAR_MASS: "mass matrix not positive definite",
    Status.STATE: "non-finite state (q, qd or ux)", Status.QDD: "non-finite acceleration qdd",
    Status.QQ: "non-finite joint force Qq", Status.UXD: "non-finite user derivative uxd",
    Status.F: "non-finite point force F", Status.FL: "non-finite link force Fl",
    Status.DRIVEN: "non-finite driven joint motion"}

# the same values as plain ints: what the compiled code compares and returns
T_END, STOP, LOOP_CLOSURE, SINGULAR_MASS = 0, 1, 2, 3
FAULT_STATE, FAULT_QDD, FAULT_QQ, FAULT_UXD, FAULT_F, FAULT_FL, FAULT_DRIVEN = 10, 11, 12, 13, 14, 15, 16

# workspace flags (w.flags[...]): ext_forces set, link_forces set (and links exist),
# point kinematics needed in evaluations, step_update set; F_KIN_FRESH: the point
# kinematics in w are those of the state the next evaluation loads (set by _post_step,
# used and cleared by that evaluation, see _evaluate)
F_EXT, F_LINK, F_KIN, F_STEP, F_KIN_FRESH = 0, 1, 2, 3, 4
N_FLAGS = 5
NR_MAX_ITER = 20

# The model's functions and the hooks, rebound in each specialised copy of this module
# (mbs.dirdyn.loop_module). The model's are None here: this plain module has no model.
joint_trig = mass_matrix_trig = nonlinear_terms_trig = point_kinematics_trig = None
tree_solve = link_kinematics = constraints = None
hook_joint_forces = no_joint_forces
hook_ext_forces = no_ext_forces
hook_link_forces = no_link_forces
hook_derivatives = no_derivatives
hook_driven_joints = no_driven_joints
hook_controller = no_controller
hook_step_update = no_step_update
hook_record = no_record
hook_stop = never_stop
#: What a run's model and partition can need, bound in each specialised copy from the
#: run's workspace (:func:`mbs.dirdyn.loop_structure`, part of the copy's key): LOOPS,
#: dependent coordinates (loop closure); DRIVEN, driven joints; REDUCED, dependent or
#: locked/driven coordinates, or independent ones out of order (the reduced equations;
#: else the tree solve alone, and y = [q, qd, ux] copied without the index array iu);
#: LINKS, link forces. numba prunes a branch on a False global before typing it, so a copy
#: compiles none of what its runs never call (for a tree: the loop closure, the reduced
#: solve and their LU and Cholesky factorisations, some 10 s of a cold compile). The
#: run-time tests stay behind each flag. This plain module (the Python-hook loop, copies
#: built without a structure) keeps them all True: the run-time tests alone decide.
LOOPS = DRIVEN = REDUCED = LINKS = True
STRUCTURE = ("LOOPS", "DRIVEN", "REDUCED", "LINKS")
#: the globals a specialised copy binds: model function names, then hook_<role>
#: (the _trig variants read the table w.trig of sin q and cos q that joint_trig writes once
#: per evaluation, instead of each computing them: the same values; tree_solve is the
#: model's LTDL factorisation and solve as straight-line code, mbs.symbolic.tree_solve)
MODEL_FUNCTIONS = ("joint_trig", "mass_matrix_trig", "nonlinear_terms_trig",
                   "point_kinematics_trig", "tree_solve", "link_kinematics", "constraints")
#: The larger functions that call no hook are called, not inlined, by the loop of each
#: hook set, which then compiles only what calls hooks. GENERIC_PIECES call no model
#: function either: compiled once (in this module itself) for every model.
#: MODEL_PIECES call the model's functions: compiled once per model (its copy of this
#: module, mbs.dirdyn.model_loop). A call passes its arguments one machine word at a
#: time: the workspace w is one (a pointer, mbs.workspace.WorkspaceType), an array 7.
#: So the pieces called in every evaluation take w (_apply_point_forces: 8 arrays, 56
#: words stored and loaded again each call, were 0.1 us of the walk's step), the
#: smallest are inlined (inline="always"), and those with nothing to do for a model
#: (driven joints, loop closure) are not called at all.
GENERIC_PIECES = ("_set_driven", "_apply_point_forces", "_apply_link_forces", "_stage_input",
                  "_combine", "_nonfinite_index", "_solve_accelerations")
MODEL_PIECES = ("_close_loops",)


# ---------------------------------------------------------------------------------------
# pieces of one evaluation (shared by the compiled loop and the Python-hook loop)
# ---------------------------------------------------------------------------------------
@njit(cache=True, _nrt=False)
def _set_driven(w):
    """Copy the driven hook's output into q, qd and the c-coordinate accelerations."""
    for k in range(w.idrv.shape[0]):
        i = w.idrv[k]
        w.q[i] = w.qc[k]
        w.qd[i] = w.qdc[k]
        w.qdd_c[i] = w.qddc[k]


@njit(cache=True, inline="always")
def _add_point_wrench(k, fx, fy, fz, mx, my, mz, Rs, params, point_body, point_dpt, body_com,
                      frc, trq):
    """Add an inertial force/torque at point k to its body's frc/trq (body frame, CoM);
    Rs, params, point_body, point_dpt, body_com: the workspace's R, params and tables."""
    b = point_body[k]
    if b < 0:
        return
    R = Rs[k]
    f0 = R[0, 0] * fx + R[1, 0] * fy + R[2, 0] * fz
    f1 = R[0, 1] * fx + R[1, 1] * fy + R[2, 1] * fz
    f2 = R[0, 2] * fx + R[1, 2] * fy + R[2, 2] * fz
    m0 = R[0, 0] * mx + R[1, 0] * my + R[2, 0] * mz
    m1 = R[0, 1] * mx + R[1, 1] * my + R[2, 1] * mz
    m2 = R[0, 2] * mx + R[1, 2] * my + R[2, 2] * mz
    d0 = params[point_dpt[k, 0]] - params[body_com[b, 0]]
    d1 = params[point_dpt[k, 1]] - params[body_com[b, 1]]
    d2 = params[point_dpt[k, 2]] - params[body_com[b, 2]]
    frc[b, 0] += f0
    frc[b, 1] += f1
    frc[b, 2] += f2
    trq[b, 0] += m0 + d1 * f2 - d2 * f1
    trq[b, 1] += m1 + d2 * f0 - d0 * f2
    trq[b, 2] += m2 + d0 * f1 - d1 * f0


@njit(cache=True, inline="always", _nrt=False)
def _clear_forces(w):
    """Qq, frc, trq, F (its force rows) and Fl set to +0.0 before the hooks add to them.
    The zero is read from memory (w.zero[0]), so LLVM writes the stores in the loop
    (vectorised) instead of turning each clear into a call of the C library's memset.
    Five memset calls of different sizes an evaluation cost 0.5 to 1 us of the
    GroundWalker walk's step in the loop (a few ns each when timed alone); the stores
    cost a few ns. The same values."""
    z = w.zero[0]
    fill(w.Qq, z)
    fill(w.frc, z)
    fill(w.trq, z)
    F, rows = w.F, w.force_rows  # the rows the loop applies (the others stay as they are)
    for a in range(rows.shape[0]):
        k = rows[a]
        for j in range(6):
            F[k, j] = z
    fill(w.Fl, z)


@njit(cache=True, _nrt=False)
def _apply_point_forces(w):
    """The point forces w.F (inertial frame) onto the bodies' w.frc, w.trq: of the force
    rows (w.force_rows: the points on a body; only the declared ones when the hooks
    declare their points), those with a non-zero (or NaN) entry, found without a branch per
    entry (a sum of non-negative numbers is 0 only if each is; NaN and inf propagate).
    The GroundWalker walk declares 6 of its 25 points (the scan of all 25 took about
    0.05 us an evaluation)."""
    F, R, params, point_body, rows = w.F, w.R, w.params, w.point_body, w.force_rows
    point_dpt, body_com, frc, trq = w.point_dpt, w.body_com, w.frc, w.trq
    for a in range(rows.shape[0]):
        k = rows[a]
        f = F[k]
        if abs(f[0]) + abs(f[1]) + abs(f[2]) + abs(f[3]) + abs(f[4]) + abs(f[5]) != 0.0:
            _add_point_wrench(k, f[0], f[1], f[2], f[3], f[4], f[5], R, params, point_body,
                              point_dpt, body_com, frc, trq)


@njit(cache=True, _nrt=False)
def _apply_link_forces(w):
    """Tension w.Fl pulls point1 toward point2 and point2 toward point1."""
    Fl, Z, P, link_pts, R, params = w.Fl, w.Z, w.P, w.link_pts, w.R, w.params
    point_body, point_dpt, body_com, frc, trq = w.point_body, w.point_dpt, w.body_com, w.frc, w.trq
    for k in range(Fl.shape[0]):
        a, b = link_pts[k, 0], link_pts[k, 1]
        inv = 1.0 / Z[k]
        ux = (P[b, 0] - P[a, 0]) * inv
        uy = (P[b, 1] - P[a, 1]) * inv
        uz = (P[b, 2] - P[a, 2]) * inv
        f = Fl[k]
        _add_point_wrench(a, f * ux, f * uy, f * uz, 0.0, 0.0, 0.0, R, params, point_body,
                          point_dpt, body_com, frc, trq)
        _add_point_wrench(b, -f * ux, -f * uy, -f * uz, 0.0, 0.0, 0.0, R, params, point_body,
                          point_dpt, body_com, frc, trq)


@njit(cache=True, inline="always", _nrt=False)
def _load_state(w, y):
    """q_u, qd_u and ux from y = [q_u, qd_u, ux]. Without the reduced equations
    (REDUCED False: every coordinate independent, iu = 0 ... n-1) these are plain copies,
    which LLVM vectorises; else each goes through the index array iu."""
    nu = w.iu.shape[0]
    if REDUCED:
        for k in range(nu):
            w.q[w.iu[k]] = y[k]
            w.qd[w.iu[k]] = y[nu + k]
    else:
        for k in range(nu):
            w.q[k] = y[k]
        for k in range(nu):
            w.qd[k] = y[nu + k]
    for k in range(w.ux.shape[0]):
        w.ux[k] = y[2 * nu + k]


@njit(cache=True, inline="always", _nrt=False)
def _store_derivative(w, ydot):
    """ydot = [qd_u, qdd_u, uxd] (plain copies without the reduced equations, as
    :func:`_load_state`)."""
    nu = w.iu.shape[0]
    if REDUCED:
        for k in range(nu):
            ydot[k] = w.qd[w.iu[k]]
            ydot[nu + k] = w.qdd[w.iu[k]]
    else:
        for k in range(nu):
            ydot[k] = w.qd[k]
        for k in range(nu):
            ydot[nu + k] = w.qdd[k]
    for k in range(w.ux.shape[0]):
        ydot[2 * nu + k] = w.uxd[k]


@njit(cache=True, _nrt=False)
def _stage_input(j, t, dt, y, K, stage):
    """State and time at which RK4 stage j is evaluated (stage 0: y itself, at t)."""
    if j == 0:
        for i in range(y.shape[0]):
            stage[i] = y[i]
        return t
    h = dt if j == 3 else 0.5 * dt
    for i in range(y.shape[0]):
        stage[i] = y[i] + h * K[j - 1, i]
    return t + h


@njit(cache=True, _nrt=False)
def _combine(method, y, K, dt):
    """y <- y + dt/6 (k1 + 2 k2 + 2 k3 + k4) (RK4) or y + dt k1 (Euler)."""
    if method == 1:
        for i in range(y.shape[0]):
            y[i] += dt * K[0, i]
        return
    h = dt / 6.0
    for i in range(y.shape[0]):
        y[i] += h * (K[0, i] + 2.0 * K[1, i] + 2.0 * K[2, i] + K[3, i])


# ---------------------------------------------------------------------------------------
# the NaN guard
# ---------------------------------------------------------------------------------------
# The NaN guard notes where it found the first non-finite number in
# w.fault = [code, index, t, value] (FAULT_STATE: index into y; FAULT_QDD: joint, + nq
# for Qc; FAULT_UXD: user state); mbs.dirdyn.fault_detail then names the hook output
# it came from (FAULT_QQ ... FAULT_DRIVEN).


@njit(cache=True, inline="always")
def _fault(w, code, index, t, value):
    """Note where the first non-finite number was found; return its code."""
    w.fault[0] = code
    w.fault[1] = index
    w.fault[2] = t
    w.fault[3] = value
    return code


@njit(cache=True, _nrt=False)
def _nonfinite_index(a):
    """-1 if every entry of the 1-D array a is finite, else the first non-finite index.
    One sum decides the common case (NaN and inf propagate through it); the scan only
    runs when the sum is not finite."""
    s = 0.0
    for i in range(a.shape[0]):
        s += a[i]
    if math.isfinite(s):
        return -1
    for i in range(a.shape[0]):
        if not math.isfinite(a[i]):
            return i
    return -1  # every entry finite, only the sum overflowed


@njit(cache=True, inline="always", _nrt=False)
def _check_dynamics(w, t):
    """0, or FAULT_QDD (noted in w.fault) if an acceleration qdd or a reaction Qc at a
    locked/driven coordinate is not finite (index: joint, + nq for Qc)."""
    k = _nonfinite_index(w.qdd)
    if k >= 0:
        return _fault(w, FAULT_QDD, k, t, w.qdd[k])
    nc = w.ic.shape[0]
    if nc == 0:
        return 0
    s = 0.0
    for k in range(nc):
        s += w.Qc[w.ic[k]]
    if math.isfinite(s):
        return 0
    for k in range(nc):
        i = w.ic[k]
        if not math.isfinite(w.Qc[i]):
            return _fault(w, FAULT_QDD, w.q.shape[0] + i, t, w.Qc[i])
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _check_output(w, code, a, t):
    """0, or `code` (noted in w.fault) if the 1-D hook output a has a non-finite entry."""
    k = _nonfinite_index(a)
    if k < 0:
        return 0
    return _fault(w, code, k, t, a[k])


@njit(cache=True, inline="always", _nrt=False)
def _first_nonfinite(w, y, t):
    """0 if the integrated state y = [q_u, qd_u, ux] is finite, else FAULT_STATE (noted)."""
    k = _nonfinite_index(y)
    if k < 0:
        return 0
    return _fault(w, FAULT_STATE, k, t, y[k])


# ---------------------------------------------------------------------------------------
# one evaluation, one step, the loop (these call the model's functions and the hooks)
# ---------------------------------------------------------------------------------------
@njit(cache=True, _nrt=False)
def _close_loops(w):
    """Newton-Raphson on h(q) = 0 for q_v, then qd_v from J qd = 0. Returns iterations
    (negative if it did not converge)."""
    nv = w.iv.shape[0]
    if nv == 0:
        return 0
    for it in range(NR_MAX_ITER):
        constraints(w.q, w.qd, w.params, w.h, w.Jh, w.jdqd)
        err = 0.0
        for k in range(nv):
            err = max(err, abs(w.h[k]))
        for a in range(nv):
            for b in range(nv):
                w.Jv[a, b] = w.Jh[a, w.iv[b]]
        if err < w.tol[0]:
            break
        if not lu_factor(w.Jv, nv, w.piv):
            return -1 - it
        for k in range(nv):
            w.tmp[k] = -w.h[k]
        lu_solve(w.Jv, nv, w.piv, w.tmp)
        for k in range(nv):
            w.q[w.iv[k]] += w.tmp[k]
    else:
        return -NR_MAX_ITER
    # velocities: Jv qd_v = -(Ju qd_u + Jc qd_c)
    lu_factor(w.Jv, nv, w.piv)
    for a in range(nv):
        w.qd[w.iv[a]] = 0.0
    for a in range(nv):
        s = 0.0
        for j in range(w.q.shape[0]):
            s += w.Jh[a, j] * w.qd[j]
        w.tmp[a] = -s
    lu_solve(w.Jv, nv, w.piv, w.tmp)
    for a in range(nv):
        w.qd[w.iv[a]] = w.tmp[a]
    constraints(w.q, w.qd, w.params, w.h, w.Jh, w.jdqd)  # jdqd at the closed state
    return it


@njit(cache=True, inline="always", _nrt=False)
def _driven_and_closed(t, w):
    """The driven joints' motion at t into q, qd, then the loop closure (the calls only
    where the model has driven joints or loops). Returns _close_loops' iterations
    (negative: not converged; 0 without loops)."""
    hook_driven_joints(t, w.user, w.qc, w.qdc, w.qddc)
    if DRIVEN:
        if w.idrv.shape[0] > 0:
            _set_driven(w)
    if LOOPS:
        if w.iv.shape[0] > 0:
            return _close_loops(w)
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _joint_trig(w):
    """The table w.trig of sin q and cos q, read by the kinematics, M and c of the same q."""
    joint_trig(w.q, w.trig)


@njit(cache=True, inline="always", _nrt=False)
def _point_kinematics(w):
    if w.flags[F_KIN]:
        point_kinematics_trig(w.q, w.trig, w.qd, w.params, w.P, w.R, w.V, w.OM)


@njit(cache=True, inline="always", _nrt=False)
def _link_kinematics(w):
    if w.flags[F_LINK]:
        link_kinematics(w.q, w.qd, w.params, w.Z, w.Zd, w.JZ)


@njit(cache=True, _nrt=False)
def _solve_accelerations(w):
    """The reduced equations from M and c (in w); fills qdd (all) and Qc. False if M is
    singular."""
    n = w.q.shape[0]
    nu, nv, nc = w.iu.shape[0], w.iv.shape[0], w.ic.shape[0]
    # r = Qq - c - M e, e = accelerations of c coordinates (and bv for v)
    for i in range(n):
        w.qdd[i] = w.qdd_c[i] if nc > 0 else 0.0
    if nv > 0:  # bv = -Jv^-1 (jdqd + Jc qdd_c); B = -Jv^-1 Ju
        for a in range(nv):
            s = w.jdqd[a]
            for k in range(nc):
                s += w.Jh[a, w.ic[k]] * w.qdd_c[w.ic[k]]
            w.bv[a] = -s
        lu_solve(w.Jv, nv, w.piv, w.bv)
        for a in range(nv):
            w.qdd[w.iv[a]] = w.bv[a]
        for k in range(nu):
            for a in range(nv):
                w.tmp[a] = -w.Jh[a, w.iu[k]]
            lu_solve(w.Jv, nv, w.piv, w.tmp)
            for a in range(nv):
                w.B[a, k] = w.tmp[a]
    for i in range(n):
        s = w.Qq[i] - w.c[i]
        if nc > 0 or nv > 0:  # qdd holds only the imposed (c) and bv (v) parts here
            for j in range(n):
                s -= w.M[i, j] * w.qdd[j]
        w.r[i] = s
    if nv == 0:
        for a in range(nu):
            ia = w.iu[a]
            for b in range(a + 1):
                w.L[a, b] = w.M[ia, w.iu[b]]
            w.tmp[a] = w.r[ia]
        if not ltdl_factor(w.L, w.parent_u, nu):
            return False
        ltdl_solve(w.L, w.parent_u, nu, w.tmp)
    else:
        # G = M T (n x nu); Mr = G[u] + B^T G[v]; rhs = r[u] + B^T r[v]
        for k in range(nu):
            for i in range(n):
                s = w.M[i, w.iu[k]]
                for a in range(nv):
                    s += w.M[i, w.iv[a]] * w.B[a, k]
                w.G[i, k] = s
        for a in range(nu):
            for b in range(nu):
                s = w.G[w.iu[a], b]
                for v in range(nv):
                    s += w.B[v, a] * w.G[w.iv[v], b]
                w.L[a, b] = s
            s = w.r[w.iu[a]]
            for v in range(nv):
                s += w.B[v, a] * w.r[w.iv[v]]
            w.tmp[a] = s
        if not chol_factor(w.L, nu):
            return False
        chol_solve(w.L, nu, w.tmp)
    for a in range(nu):
        w.qdd[w.iu[a]] = w.tmp[a]
    for a in range(nv):
        s = w.bv[a]
        for k in range(nu):
            s += w.B[a, k] * w.tmp[k]
        w.qdd[w.iv[a]] = s
    if nc == 0:
        return True
    # forces needed at locked/driven joints (constraint reactions removed)
    for i in range(n):
        s = w.c[i] - w.Qq[i]
        for j in range(n):
            s += w.M[i, j] * w.qdd[j]
        w.r[i] = s
    for k in range(nc):
        w.Qc[w.ic[k]] = w.r[w.ic[k]]
    if nv > 0 and nc > 0:  # lambda: Jv^T lam = r[v]; Qc -= Jc^T lam
        for a in range(nv):
            for b in range(nv):
                w.G[a, b] = w.Jh[b, w.iv[a]]
            w.bv[a] = w.r[w.iv[a]]
        lu_factor(w.G, nv, w.piv)
        lu_solve(w.G, nv, w.piv, w.bv)
        for k in range(nc):
            s = 0.0
            for a in range(nv):
                s += w.Jh[a, w.ic[k]] * w.bv[a]
            w.Qc[w.ic[k]] -= s
        # restore the factors of Jv for the next use
        for a in range(nv):
            for b in range(nv):
                w.Jv[a, b] = w.Jh[a, w.iv[b]]
        lu_factor(w.Jv, nv, w.piv)
    return True


@njit(cache=True, inline="always", _nrt=False)
def _solve_tree(M, c, Qq, qdd):
    """qdd = M^-1 (Qq - c) by the model's tree_solve (the tree LTDL factorisation and
    solve of mbs.linalg written out for its parent array, mbs.symbolic.tree_solve), when
    every coordinate is independent (no loops, nothing locked or driven): the same
    operations in the same order as :func:`_solve_accelerations` then does with
    ltdl_factor and ltdl_solve, without its copy of M (M's lower triangle becomes the
    factor: the factorisation and the solve read nothing else, and the evaluation needs
    M no more). False if M is not positive definite (qdd then 0, as
    _solve_accelerations leaves it)."""
    for i in range(qdd.shape[0]):
        qdd[i] = Qq[i] - c[i]
    if not tree_solve(M, qdd):
        for i in range(qdd.shape[0]):
            qdd[i] = 0.0
        return False
    return True


@njit(cache=True, inline="always", _nrt=False)
def _accelerations(w):
    """M(q) and c(q, qd, forces) from the model's functions, then the accelerations
    (:func:`_solve_tree` for a tree of independent coordinates, else
    :func:`_solve_accelerations`). False if M is singular. w.trig must be that of w.q."""
    mass_matrix_trig(w.q, w.trig, w.params, w.M)
    nonlinear_terms_trig(w.q, w.trig, w.qd, w.frc, w.trq, w.params, w.c)
    if REDUCED:
        if w.iv.shape[0] > 0 or w.ic.shape[0] > 0:
            return _solve_accelerations(w)
    return _solve_tree(w.M, w.c, w.Qq, w.qdd)


@njit(cache=True, inline="always", _nrt=False)
def _evaluate(t, y, ydot, w):
    """ydot = f(t, y); leaves the whole consistent state in w. Returns status (0 ok).

    The NaN guard checks the accelerations (and the reactions at imposed coordinates)
    where they are computed, in every RK4 stage: a non-finite hook output (driven
    motion, point, link or joint forces) always reaches them, and stays in w for
    mbs.dirdyn.fault_detail to name the hook and the entry. One sum per array: see
    mbs.dirdyn._nonfinite_index."""
    _load_state(w, y)
    if _driven_and_closed(t, w) < 0:
        return LOOP_CLOSURE
    _clear_forces(w)
    if w.flags[F_KIN_FRESH]:  # the first stage of a step: _post_step computed them
        w.flags[F_KIN_FRESH] = 0  # (and w.trig)
    else:
        _joint_trig(w)
        _point_kinematics(w)
    if w.flags[F_EXT]:
        hook_ext_forces(t, w.P, w.R, w.V, w.OM, w.ux, w.user, w.F)
        _apply_point_forces(w)
    if LINKS:
        if w.flags[F_LINK]:
            _link_kinematics(w)
            hook_link_forces(t, w.Z, w.Zd, w.ux, w.user, w.Fl)
            _apply_link_forces(w)
    hook_joint_forces(t, w.q, w.qd, w.ux, w.user, w.Qq)
    if not _accelerations(w):
        return SINGULAR_MASS
    if _check_dynamics(w, t):
        return FAULT_QDD
    hook_derivatives(t, w.q, w.qd, w.ux, w.user, w.uxd)
    if _check_output(w, FAULT_UXD, w.uxd, t):
        return FAULT_UXD
    _store_derivative(w, ydot)
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _post_step(t, y, w):
    """Kinematics at the accepted state (no dynamics), then the discrete hooks."""
    _load_state(w, y)
    if _driven_and_closed(t, w) < 0:
        return LOOP_CLOSURE
    if w.flags[F_STEP]:  # the point kinematics are for step_update only
        _joint_trig(w)
        _point_kinematics(w)
        # the next evaluation (the next step's first stage, or the final record) is at
        # this very state (same t, y, hence q, qd): it reuses these kinematics and w.trig
        w.flags[F_KIN_FRESH] = 1
        hook_step_update(t, w.q, w.qd, w.P, w.R, w.V, w.OM, w.ux, w.user)
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _record(k, t, w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc, rec_ux, rec_ch):
    rec_t[k] = t
    for i in range(w.q.shape[0]):  # element loops: a slice copy may allocate a temporary
        rec_q[k, i] = w.q[i]
        rec_qd[k, i] = w.qd[i]
        rec_qdd[k, i] = w.qdd[i]
        rec_Qq[k, i] = w.Qq[i]
        rec_Qc[k, i] = w.Qc[i]
    for i in range(w.ux.shape[0]):
        rec_ux[k, i] = w.ux[i]
    hook_record(t, w.q, w.qd, w.ux, w.user, rec_ch[k])


@njit(cache=True, _nrt=False)
def _run_steps(t0, dt, step0, n_steps, method, save_every, ctrl_every, start, finish, y, stage,
               K, w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc, rec_ux, rec_ch, counter):
    """Advance n_steps fixed steps from global step index step0 (time t0 + step0 dt).

    The one entry point of the compiled loop (each other function here is inlined into
    it once, which keeps the compile short). start: this call begins a run, so first
    bring the discrete state up to date at step0 (kinematics, step_update, and the
    controller when step0 is on its period), as after every step. finish: this call
    ends a run, so also evaluate and record the state after the last step when it falls
    on a record step. K: (4, ny) stage derivatives; counter[0]: records written.
    Returns (status, steps done), status a Status value.
    """
    n_stages = 4 if method == 0 else 1
    s = -1 if start else 0  # s = -1: only the discrete update at step0
    # kinematics left in w by an earlier call are not trusted (between calls a caller
    # may change the workspace, e.g. mbs.dirdyn.Stepper's): recomputed once
    w.flags[F_KIN_FRESH] = 0
    while True:
        if s >= 0:
            step = step0 + s
            t = t0 + step * dt
            final = s == n_steps
            if final and not (finish and step % save_every == 0 and counter[0] < rec_t.shape[0]):
                return T_END, n_steps
            for j in range(1 if final else n_stages):
                tj = _stage_input(j, t, dt, y, K, stage)
                status = _evaluate(tj, stage, K[j], w)
                if j == 0:
                    if status == 0:
                        status = _first_nonfinite(w, y, t)
                    if status != 0:
                        return status, s
                    if step % save_every == 0:
                        _record(counter[0], t, w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc,
                                rec_ux, rec_ch)
                        counter[0] += 1
                    if final:
                        return T_END, n_steps
                    if hook_stop(t, w.q, w.qd, w.ux, w.user):
                        return STOP, s
                elif status != 0:
                    return status, s
            _combine(method, y, K, dt)
        s += 1
        t1 = t0 + (step0 + s) * dt
        if _post_step(t1, y, w) != 0:
            return LOOP_CLOSURE, max(s - 1, 0)
        if (step0 + s) % ctrl_every == 0:
            hook_controller(t1, w.q, w.qd, w.ux, w.user)
