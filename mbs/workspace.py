"""The simulation loop's workspace (the Data of Pinocchio's Model/Data split): every
array one run reads and writes, allocated once by :func:`make_workspace`.

Arrays (n = nq coordinates, npt points, nb bodies, nl links, nh constraint equations):

- state and its derivatives: q, qd, qdd (n) [m, rad and their rates]; ux, uxd (user
  states of the hooks); Qq (joint forces from the hooks), Qc (forces needed at locked and
  driven coordinates), c (nonlinear terms), M (n, n) and its factor L (when every
  coordinate is independent, M's lower triangle becomes the factor instead:
  mbs.loop._solve_tree); trig (2, n) sin q and cos q of the rotation coordinates (the
  model's joint_trig, read by its point kinematics, M and c);
- forces on the bodies, body frame at the CoM: frc, trq (nb, 3) [N, N m];
- points: F (npt, 6) force and torque from ext_forces (inertial frame) [N, N m], P, R,
  V, OM (point kinematics: position [m], rotation, velocity [m/s], angular velocity
  [rad/s]; with hooks that declare their points, mbs.hooks.Hooks.points, the rows of the
  other points are NaN for the whole run); link lengths Z, rates Zd,
  Jacobians JZ (nl, n) and tensions Fl;
- loop closure: h, Jh (nh, n), jdqd (Jdot qd); B, bv, Jv, piv, G the reduced system;
- driven joints: qc, qdc, qddc (their hook's output), qdd_c (imposed accelerations);
- the partition (index arrays into q): iu independent, iv dependent, ic locked or driven,
  idrv driven; parent_u the tree of the independent coordinates (LTDL factorisation);
- the model's point and body tables: point_body, point_dpt (params indices of each
  point's position), body_com (params indices of each CoM), link_pts; force_rows, the
  rows of F the loop clears and applies to the bodies: the points on a body, or with
  declared points (mbs.hooks.Hooks.points) the declared ones on a body, as Robotran's
  user_ExtForces acts at its force sensors;
- params (the model parameters) and user (the hooks' array, the caller's);
- scratch r, tmp; flags (mbs.loop.F_*), tol (Newton-Raphson tolerance), fault (the NaN
  guard's note: code, index, t, value); zero, one +0.0 that the loop's clears store
  (read from memory so that LLVM writes the stores instead of memset calls:
  mbs.loop._clear_forces).

**How compiled code sees it.** A namedtuple is a numba tuple, passed and copied by value:
some 350 machine words (each array is numba's 7-word struct). The loop inlines its
pieces, and each inlined function gets its own copy of ``w``; each ``w.q`` loads the
whole tuple. For the README's walk that was 168 loads and 52 stores of the whole tuple in
``_run_steps`` (1.9 MB of LLVM IR, 10x what is left after LLVM's first passes), and LLVM's
function passes took 2-3 s of its cold compile taking them apart again.
:class:`WorkspaceType` types a Workspace instead as one pointer to a struct of its
arrays, filled once when a compiled function is called from Python (in the wrapper's
stack frame, alive for the call); ``w.q`` loads only q's array struct (marked invariant:
the struct never changes during a call, so LLVM keeps each field in a register as it
did the tuple's). The same arithmetic in the same order: runs are bit-identical.
"""
from __future__ import annotations

from collections import namedtuple

import numpy as np
from llvmlite import ir
from numba.core import cgutils, types
from numba.core.imputils import impl_ret_borrowed
from numba.extending import (NativeValue, infer_getattr, lower_getattr_generic, models,
                             register_model, typeof_impl, unbox)
from numba.core.typing.templates import AttributeTemplate

from .data import MbsData
from .hooks import Hooks
from .linalg import reduced_parent
from .loop import F_EXT, F_KIN, F_LINK, F_STEP, N_FLAGS
from .model import ModelError

Workspace = namedtuple("Workspace", [
    "q", "qd", "qdd", "Qq", "Qc", "c", "M", "L", "trig", "frc", "trq",
    "F", "P", "R", "V", "OM", "Z", "Zd", "JZ", "Fl",
    "h", "Jh", "jdqd", "ux", "uxd", "params", "user",
    "iu", "iv", "ic", "idrv", "parent_u",
    "qc", "qdc", "qddc", "qdd_c",
    "point_body", "point_dpt", "body_com", "link_pts", "force_rows",
    "B", "bv", "Jv", "piv", "G", "r", "tmp", "flags", "tol", "fault", "zero",
])


class WorkspaceType(types.Type):
    """numba's type of a :data:`Workspace`: a pointer to a struct of its arrays (see the
    module docstring), one type per tuple of array types."""

    def __init__(self, field_types):
        self.field_types = tuple(field_types)
        self.index = {f: k for k, f in enumerate(Workspace._fields)}
        super().__init__(name="Workspace*(" + ", ".join(
            f"{f}: {t}" for f, t in zip(Workspace._fields, self.field_types)) + ")")


@typeof_impl.register(Workspace)
def _typeof_workspace(w, c):
    return WorkspaceType(tuple(typeof_impl(a, c) for a in w))


@register_model(WorkspaceType)
class _WorkspaceModel(models.PrimitiveModel):
    def __init__(self, dmm, fe_type):
        struct = ir.LiteralStructType([dmm.lookup(t).get_data_type() for t in fe_type.field_types])
        super().__init__(dmm, fe_type, struct.as_pointer())


@infer_getattr
class _WorkspaceAttributes(AttributeTemplate):
    key = WorkspaceType

    def generic_resolve(self, typ, attr):
        if attr in typ.index:
            return typ.field_types[typ.index[attr]]


@lower_getattr_generic(WorkspaceType)
def _workspace_getattr(context, builder, typ, value, attr):
    k = typ.index[attr]
    ptr = builder.gep(value, [ir.Constant(ir.IntType(32), 0), ir.Constant(ir.IntType(32), k)],
                      inbounds=True)
    data = builder.load(ptr)
    data.set_metadata("invariant.load", builder.module.add_metadata([]))
    array = context.data_model_manager[typ.field_types[k]].from_data(builder, data)
    # numba's rule for a getattr: a new reference (with NRT; a no-op without)
    return impl_ret_borrowed(context, builder, typ.field_types[k], array)


@unbox(WorkspaceType)
def _unbox_workspace(typ, obj, c):
    """The arrays of the tuple `obj` into a struct on the calling wrapper's stack."""
    struct = c.context.data_model_manager[typ].get_value_type().pointee
    ptr = cgutils.alloca_once(c.builder, struct)
    failed = cgutils.alloca_once_value(c.builder, cgutils.false_bit)
    arrays = []
    for k, t in enumerate(typ.field_types):
        item = c.pyapi.tuple_getitem(obj, k)  # borrowed: the tuple keeps it alive
        native = c.unbox(t, item)
        with c.builder.if_then(native.is_error, likely=False):
            c.builder.store(cgutils.true_bit, failed)
        gep = c.builder.gep(ptr, [ir.Constant(ir.IntType(32), 0), ir.Constant(ir.IntType(32), k)],
                            inbounds=True)
        c.builder.store(c.context.data_model_manager[t].as_data(c.builder, native.value), gep)
        arrays.append((t, native.value))

    def cleanup():  # with NRT, unboxing took a reference to each array: give them back
        for t, value in arrays:
            c.context.nrt.decref(c.builder, t, value)

    return NativeValue(ptr, is_error=c.builder.load(failed),
                       cleanup=cleanup if c.context.enable_nrt else None)


def partition(data: MbsData, eq):
    """(iu, iv, ic, idrv): independent, dependent, locked+driven, driven coordinates."""
    free, locked, driven = data.index_sets()
    nh = eq.nh
    if nh == 0:
        return free, np.zeros(0, np.int64), np.sort(np.r_[locked, driven]).astype(np.int64), driven
    if data.dependent:
        iv = np.array(sorted(data.dependent), dtype=np.int64)
        bad = [eq.joints[i] for i in iv if i not in free]
        if bad:
            raise ModelError(f"dependent coordinates must be free joints: {', '.join(bad)}")
    else:
        h, J, _ = eq.constraints(data.q, data.qd, data.params)
        Jf = J[:, free]
        import scipy.linalg
        _, _, perm = scipy.linalg.qr(Jf, pivoting=True)
        rank = np.linalg.matrix_rank(Jf, tol=1e-9 * max(1.0, np.abs(Jf).max()))
        if rank < nh:
            names = [c[0] for c in eq.meta["constraints"]]
            raise ModelError(f"constraints {', '.join(names)} are redundant or singular at the "
                             f"initial configuration (rank {rank} < {nh} equations)")
        iv = np.sort(free[perm[:nh]]).astype(np.int64)
    if len(iv) != nh:
        raise ModelError(f"{len(iv)} dependent coordinates given for {nh} constraint equations")
    iu = np.array([i for i in free if i not in set(iv.tolist())], dtype=np.int64)
    return iu, iv, np.sort(np.r_[locked, driven]).astype(np.int64), driven


def make_workspace(data: MbsData, hooks: Hooks, nr_tol=1e-12) -> Workspace:
    """The loop's Workspace for a run of data's model from data's state with these hooks:
    partitions the coordinates (:func:`partition`), assembles the closed loops at the
    initial state, and allocates every buffer once. nr_tol: Newton-Raphson tolerance on
    |h(q)| of the loop closure."""
    eq = data.eq
    n, npt, nb = eq.nq, eq.npt, eq.nbody
    nl, nh = len(eq.meta["links"]), eq.nh
    iu, iv, ic, idrv = partition(data, eq)
    nu, nv = len(iu), len(iv)
    if nv:
        from .constraints import assemble
        assemble(eq, data.q, data.qd, data.params, iv)
    user = np.zeros(0) if hooks.user is None else hooks.user
    if not (isinstance(user, np.ndarray) and user.dtype == np.float64 and user.ndim == 1):
        raise ModelError("hooks.user must be a 1-D float64 numpy array")
    if data.ux.size != hooks.n_ux:
        data.ux = np.resize(data.ux, hooks.n_ux)
        data.uxd = np.zeros(hooks.n_ux)
    pidx = {p: i for i, p in enumerate(eq.points)}
    point_body = np.array(eq.meta["point_body"], dtype=np.int64)
    rows = range(npt) if hooks.points is None else sorted({eq.point_index(p) for p in hooks.points})
    force_rows = np.array([k for k in rows if point_body[k] >= 0], dtype=np.int64)
    link_pts = np.array([[pidx[a], pidx[b]] for _, a, b in eq.meta["links"]], dtype=np.int64).reshape(nl, 2)
    flags = np.zeros(N_FLAGS, dtype=np.int64)
    flags[F_EXT] = hooks.is_set("ext_forces")
    flags[F_LINK] = hooks.is_set("link_forces") and nl > 0
    flags[F_KIN] = bool(flags[F_EXT] or flags[F_LINK] or hooks.is_set("step_update"))
    flags[F_STEP] = hooks.is_set("step_update")
    m = max(n, 1)
    # hooks that declare the points they read: the loop's kernel writes those rows alone
    # (mbs.hooks.Hooks.points), the others stay NaN
    kin = np.nan if hooks.points is not None else 0.0
    return Workspace(
        q=data.q.copy(), qd=data.qd.copy(), qdd=np.zeros(n), Qq=np.zeros(n), Qc=np.zeros(n),
        c=np.zeros(n), M=np.zeros((n, n)), L=np.zeros((m, m)), trig=np.zeros((2, n)),
        frc=np.zeros((nb, 3)), trq=np.zeros((nb, 3)), F=np.zeros((npt, 6)),
        P=np.full((npt, 3), kin), R=np.full((npt, 3, 3), kin), V=np.full((npt, 3), kin),
        OM=np.full((npt, 3), kin),
        Z=np.ones(nl), Zd=np.zeros(nl), JZ=np.zeros((nl, n)), Fl=np.zeros(nl),
        h=np.zeros(nh), Jh=np.zeros((nh, n)), jdqd=np.zeros(nh),
        ux=data.ux.copy(), uxd=np.zeros(hooks.n_ux), params=data.params, user=user,
        iu=iu, iv=iv, ic=ic, idrv=idrv,
        parent_u=reduced_parent(eq.parent, iu) if nv == 0 else np.full(nu, -1, np.int64),
        qc=np.zeros(len(idrv)), qdc=np.zeros(len(idrv)), qddc=np.zeros(len(idrv)), qdd_c=np.zeros(n),
        point_body=point_body, force_rows=force_rows,
        point_dpt=np.array(eq.meta["point_params"], dtype=np.int64).reshape(npt, 3),
        body_com=np.array(eq.meta["body_com_params"], dtype=np.int64).reshape(nb, 3),
        link_pts=link_pts, B=np.zeros((max(nv, 1), max(nu, 1))), bv=np.zeros(max(nv, 1)),
        Jv=np.zeros((max(nv, 1), max(nv, 1))), piv=np.zeros(max(nv, 1), np.int64),
        G=np.zeros((m, m)), r=np.zeros(n), tmp=np.zeros(m), flags=flags,
        tol=np.array([nr_tol]), fault=np.zeros(4), zero=np.zeros(1))
