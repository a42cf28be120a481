"""Direct dynamics: the fixed-step RK4 / Euler run (compiled with numba hooks), solve_ivp.

The step loop itself is the module :mod:`mbs.loop` (one evaluation in Robotran's order,
the NaN guard, the RK4 stages); this module prepares a run (workspace, partition of
the coordinates, the loop for the model and hooks, the record), drives it in chunks
and turns how it ended into a Run or a SimulationError.
"""
from __future__ import annotations

import hashlib
import importlib.util
import math
import sys
import time
from dataclasses import dataclass, replace

import numpy as np
from numba import njit
from numba.core.registry import CPUDispatcher

from . import cache as _cache
from . import loop as _loop
from . import results as _results
from .data import MbsData
from .hooks import Hooks
from .loop import (F_EXT, F_KIN, F_LINK, F_STEP, FAULT_DRIVEN, FAULT_F, FAULT_FL,  # noqa: F401
                   FAULT_QDD, FAULT_QQ, FAULT_STATE, FAULT_UXD, NR_MAX_ITER, Status,
                   _nonfinite_index)
from .model import ModelError
from .workspace import Workspace, make_workspace  # noqa: F401

@njit(cache=True)
def _noop_link(q, qd, params, Z, Zd, JZ):
    pass


@njit(cache=True)
def _noop_cons(q, qd, params, h, Jh, jdqd):
    pass


# ---------------------------------------------------------------------------------------
# set-up and driver
# ---------------------------------------------------------------------------------------
class SimulationError(RuntimeError):
    """A run that could not go on. `.result` holds everything computed before it."""

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result


#: status -> the text meta.json's stop_reason starts with (see mbs.loop.Status)
STATUS = {int(s): s.text for s in Status}


def _hook_name(func, role) -> str:
    """'module.qualname' of a compiled hook (or model function), which must be a
    module-level function for the loop to bind it by name and cache it."""
    module, qualname = getattr(func, "__module__", None), getattr(func, "__qualname__", "?")
    if module is None or "<" in qualname:
        raise ModelError(f"hook {role} must be a module-level function (got {qualname})")
    return f"{module}.{qualname}"


def _loop_bindings(eq, hooks: Hooks) -> dict:
    """{global of mbs.loop: function}: the model's functions and the hooks to bind."""
    mod = eq.compiled
    bound = {"joint_trig": mod.joint_trig, "mass_matrix_trig": mod.mass_matrix_trig,
             "nonlinear_terms_trig": mod.nonlinear_terms_trig,
             "point_kinematics_trig": mod.point_kinematics_trig,
             "link_kinematics": getattr(mod, "link_kinematics", _noop_link),
             "constraints": getattr(mod, "constraints", _noop_cons)}
    bound.update({f"hook_{role}": f for role, f in hooks.resolved().items()})
    return bound


def loop_key(eq, hooks: Hooks | None = None) -> str:
    """The key of the compiled loop for this model and these hooks (None: the model's
    own copy, no hooks): the functions it binds (by name) and the digest of every source
    they and the loop depend on (mbs.cache.source_digest), so that an edit of any of
    them gives a new key."""
    bound = _loop_bindings(eq, hooks or Hooks())
    if hooks is None:
        bound = {g: f for g, f in bound.items() if not g.startswith("hook_")}
    names = [f"{g}={_hook_name(f, g.removeprefix('hook_'))}" for g, f in bound.items()]
    roots = [sys.modules[f.__module__] for f in bound.values()] + [_loop, sys.modules[__name__]]
    text = "\n".join([eq.name] + names + [_cache.source_digest(roots)])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _load_loop_copy(name: str, bound: dict):
    """A fresh module object executed from mbs/loop.py's source file, registered in
    sys.modules as `name`, with the given globals bound."""
    spec = importlib.util.spec_from_file_location(name, _loop.__file__)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    vars(module).update(bound)
    sys.modules[name] = module
    return module


def _own_dispatchers(module) -> dict:
    """The jitted functions defined by this module object (its globals are theirs)."""
    return {k: v for k, v in vars(module).items()
            if isinstance(v, CPUDispatcher) and v.py_func.__globals__ is vars(module)}


def _keyed_copy(name: str, bound: dict, key: str):
    """The loop copy `name` with these globals, its compiled functions' numba cache
    entries keyed on `key` (mbs.cache.KeyedCache), and the cached functions it binds
    keyed on their sources (mbs.cache.key_caches). Once per process."""
    if name in sys.modules:
        return sys.modules[name]
    _cache.key_caches([sys.modules[f.__module__] for f in bound.values()])
    module = _load_loop_copy(name, bound)
    for d in _own_dispatchers(module).values():
        d._cache = _cache.KeyedCache(d.py_func, key)
    return module


def model_loop(eq):
    """The model's copy of mbs/loop.py (``mbs_loop_model_<key>``, no hooks): its
    MODEL_PIECES (the loop closure) are compiled once per model and shared by the loops
    of all hook sets."""
    key = loop_key(eq)
    bound = {g: f for g, f in _loop_bindings(eq, Hooks()).items() if not g.startswith("hook_")}
    bound.update({n: getattr(_loop, n) for n in _loop.GENERIC_PIECES})
    return _keyed_copy(f"mbs_loop_model_{key}", bound, key)


def loop_module(eq, hooks: Hooks):
    """The compiled loop for this model and these (numba) hooks: mbs/loop.py loaded as
    module ``mbs_loop_<key>`` with the model's functions, the hooks, the model copy's
    MODEL_PIECES (:func:`model_loop`) and mbs.loop's own GENERIC_PIECES bound as its
    globals (:func:`loop_key`). Its numba cache entries are keyed on that key, the
    hooks' and the model's own cached functions on their sources (mbs.cache), so the
    cache holds across processes and an edit of any source involved is never served
    stale."""
    key = loop_key(eq, hooks)
    name = f"mbs_loop_{key}"
    if name in sys.modules:
        return sys.modules[name]
    pieces = model_loop(eq)
    bound = _loop_bindings(eq, hooks)
    bound.update({n: getattr(pieces, n) for n in _loop.MODEL_PIECES})
    bound.update({n: getattr(_loop, n) for n in _loop.GENERIC_PIECES})
    return _keyed_copy(name, bound, key)


PYTHON_CHECKS = ("_check_dynamics", "_check_output", "_first_nonfinite")
COMPILED_PIECES = ("_close_loops", "_joint_trig", "_point_kinematics", "_link_kinematics",
                   "_accelerations")


def python_loop(eq, hooks: Hooks):
    """mbs/loop.py run as plain Python with these (Python) hooks: the same functions, in
    the same order as the compiled loop (a debugger steps through mbs/loop.py). The
    hook-free pieces (COMPILED_PIECES: loop closure, kinematics, M, c and the solve)
    are the compiled ones of the model's copy (:func:`model_loop`); the NaN checks run as
    Python (a compiled call would unbox all of the workspace, tens of arrays)."""
    compiled = model_loop(eq)
    module = _load_loop_copy(f"mbs_loop_python_{id(hooks):x}", _loop_bindings(eq, hooks))
    del sys.modules[module.__name__]  # nothing of it is compiled or cached
    for name, d in _own_dispatchers(module).items():
        setattr(module, name, getattr(compiled, name) if name in COMPILED_PIECES else d.py_func)
    return module


SCIPY_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
INTEGRATORS = ("rk4", "euler") + SCIPY_METHODS


def _integrator_name(integrator) -> str:
    """The canonical spelling of an integrator name (case does not matter)."""
    by_lower = {name.lower(): name for name in INTEGRATORS}
    name = by_lower.get(integrator.lower()) if isinstance(integrator, str) else None
    if name is None:
        raise ModelError(f"integrator={integrator!r} is not known: use one of {', '.join(INTEGRATORS)}")
    return name


def _is_number(value) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating))


def _positive_finite(name, value) -> float:
    if not _is_number(value):
        raise ModelError(f"{name}={value!r} must be a number")
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ModelError(f"{name}={value} must be a finite number > 0")
    return value


def _positive_int(name, value, least=1) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
        raise ModelError(f"{name}={value!r} must be an integer >= {least}")
    return int(value)


def check_time_arguments(t0, t_end, dt, save_every, integrator, chunk_steps=1):
    """Validate the time arguments of simulate(); return (t_end, dt, save_every, integrator).

    Raises ModelError naming the argument: dt and t_end must be finite, dt > 0 and no
    longer than the run (t_end - t0), save_every and chunk_steps integers >= 1, the
    integrator one of INTEGRATORS (any case)."""
    dt = _positive_finite("dt", dt)
    if not (_is_number(t_end) and math.isfinite(t_end)):
        raise ModelError(f"t_end={t_end!r} must be a finite number [s]")
    t_end = float(t_end)
    if t_end < t0:
        raise ModelError(f"t_end={t_end} is before the start time t={t0}")
    if t_end > t0 and dt > (t_end - t0) * (1.0 + 1e-12):
        raise ModelError(f"dt={dt} is longer than the run (t_end - t = {t_end - t0:g} s): "
                         "no step would be taken")
    _positive_int("chunk_steps", chunk_steps)
    return t_end, dt, _positive_int("save_every", save_every), _integrator_name(integrator)


@dataclass(frozen=True)
class SimOptions:
    """How :func:`simulate` integrates and records; the keyword arguments of simulate
    with the same names make one. :meth:`checked` validates them (ModelError naming the
    option) and spells the integrator canonically.

    t_end [s]: end time; dt [s]: step (fixed-step integrators) or record interval unit
    (solve_ivp); integrator: 'rk4', 'euler' or a solve_ivp method (INTEGRATORS);
    save_every: record every n-th step; chunk_steps: steps per call of the compiled loop
    (between progress updates and signal checks); rtol, atol: solve_ivp tolerances;
    progress: tqdm bar (None: when the run is long and stderr is a terminal);
    python_hooks: run the loop as Python (None: only when a hook is not a numba function).
    """
    t_end: float = 1.0
    dt: float = 5e-4
    integrator: str = "rk4"
    save_every: int = 1
    chunk_steps: int = 2000
    rtol: float = 1e-10
    atol: float = 1e-12
    progress: bool | None = None
    python_hooks: bool | None = None

    def checked(self, t0: float) -> "SimOptions":
        """These options validated for a run starting at t0 [s]."""
        t_end, dt, save_every, integrator = check_time_arguments(
            t0, self.t_end, self.dt, self.save_every, self.integrator, self.chunk_steps)
        return replace(self, t_end=t_end, dt=dt, save_every=save_every, integrator=integrator)


def _check_data(data: MbsData):
    """The run data arrays have the model's shapes (names the first one that does not)."""
    eq = data.eq
    for name, n in (("q", eq.nq), ("qd", eq.nq), ("params", eq.params.size)):
        arr = getattr(data, name)
        if not (isinstance(arr, np.ndarray) and arr.dtype == np.float64 and arr.shape == (n,)):
            raise ModelError(f"data.{name} must be a float64 array of shape ({n},) for model "
                             f"'{eq.name}', got {type(arr).__name__} "
                             f"{getattr(arr, 'dtype', '')} {getattr(arr, 'shape', '')}")
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            names = eq.param_names if name == "params" else eq.joints
            raise ModelError(f"data.{name}[{names[bad[0]]}] = {arr[bad[0]]} is not finite")
    if not (_is_number(data.t) and math.isfinite(data.t)):
        raise ModelError(f"data.t = {data.t!r} must be a finite number [s]")


def _check_hooks(hooks: Hooks):
    _positive_finite("hooks.controller_period", hooks.controller_period)
    _positive_int("hooks.n_ux", hooks.n_ux, least=0)
    for name, width in hooks.channels.items():
        _positive_int(f"hooks.channels['{name}']", width)
    for name, fn in hooks.resolved().items():
        if not callable(fn):
            raise ModelError(f"hook {name} is not callable (got {type(fn).__name__})")


def simulate(data: MbsData, hooks: Hooks | None = None, t_end=1.0, dt=5e-4, integrator="rk4",
             save_every=1, out=None, progress=None, python_hooks=None, meta=None,
             chunk_steps=2000, rtol=1e-10, atol=1e-12,
             options: SimOptions | None = None) -> "_results.Run":
    """Run direct dynamics from data's state (t, q, qd, ux) until t_end [s].

    integrator: 'rk4' (default), 'euler' (fixed step dt), or any scipy solve_ivp method
    name ('DOP853', 'RK45', 'Radau', ...; variable step for accuracy checks: records at
    multiples of dt*save_every, the discrete hooks step_update/controller are not called).
    Names are matched in any case. save_every: record every n-th step. options: a
    SimOptions holding these settings instead of the keyword arguments (it then wins
    over them). out: run folder
    to write (data.npz, meta.json). progress: tqdm bar (None: when the run is long and
    stderr is a terminal). Returns a Run; on divergence raises SimulationError whose
    .result keeps the record.

    The run folder is checked and meta.json written (stop_reason "running") before the
    first step, and the record is written on every exit path: normal end and stop
    condition; the NaN guard, a singular mass matrix or a failed loop closure
    (SimulationError); an exception raised by a hook (SimulationError naming the hook,
    chained to it); SIGINT / SIGTERM (KeyboardInterrupt / results.RunInterrupted,
    re-raised after writing). It then holds every recorded row up to the stop, and
    meta.json's stop_reason says what happened.
    """
    hooks = hooks or Hooks()
    eq = data.eq
    if options is None:
        options = SimOptions(t_end=t_end, dt=dt, integrator=integrator, save_every=save_every,
                             chunk_steps=chunk_steps, rtol=rtol, atol=atol, progress=progress,
                             python_hooks=python_hooks)
    opts = options.checked(data.t)
    t_end, dt, save_every, integrator = opts.t_end, opts.dt, opts.save_every, opts.integrator
    chunk_steps, rtol, atol, progress = opts.chunk_steps, opts.rtol, opts.atol, opts.progress
    python_hooks = opts.python_hooks
    _check_data(data)
    _check_hooks(hooks)
    w = make_workspace(data, hooks)
    compiled = hooks.compiled if python_hooks is None else not python_hooks
    loop = loop_module(eq, hooks) if compiled else python_loop(eq, hooks)
    if data.step > 0 and abs(data.t_origin + data.step * dt - data.t) <= 1e-12 * max(1.0, abs(data.t)):
        t_origin, step0 = data.t_origin, data.step
    else:
        t_origin, step0 = data.t, 0
    n_steps = max(0, int(round((t_end - t_origin) / dt)) - step0)
    ctrl_every = max(1, int(round(hooks.controller_period / dt)))
    if abs(ctrl_every * dt - hooks.controller_period) > 1e-9 * hooks.controller_period and hooks.is_set("controller"):
        raise ModelError(f"controller_period {hooks.controller_period} is not a multiple of dt {dt}")
    y = np.concatenate([w.q[w.iu], w.qd[w.iu], w.ux])
    width = int(sum(hooks.channels.values()))
    n_rec = n_steps // save_every + 1
    rec = dict(t=np.zeros(n_rec), q=np.zeros((n_rec, eq.nq)), qd=np.zeros((n_rec, eq.nq)),
               qdd=np.zeros((n_rec, eq.nq)), Qq=np.zeros((n_rec, eq.nq)), Qc=np.zeros((n_rec, eq.nq)),
               ux=np.zeros((n_rec, hooks.n_ux)), ch=np.zeros((n_rec, width)))
    counter = np.zeros(1, dtype=np.int64)
    info = dict(model=eq.name, description_hash=eq.meta["description_hash"], t0=data.t,
                t_origin=t_origin,
                t_end=t_end, dt=dt, integrator=integrator, save_every=save_every,
                controller_period=hooks.controller_period, compiled_hooks=compiled,
                independent=[eq.joints[i] for i in w.iu], dependent=[eq.joints[i] for i in w.iv],
                locked=[eq.joints[i] for i, n in enumerate(data.nature) if n == "locked"],
                driven=[eq.joints[i] for i in w.idrv], **(meta or {}))
    if out is not None:  # fail now, not after the run, if the folder cannot be written
        _results.start_run(out, _results.describe(dict(info, stop_reason=_results.RUNNING), eq, data))
    wall = time.perf_counter()
    try:
        with _results.signals_raise():
            if integrator in ("rk4", "euler"):
                status, steps = _fixed_step(data, hooks, w, loop, y, n_steps, dt, save_every,
                                            ctrl_every, integrator, rec, counter, progress,
                                            chunk_steps, t_origin, step0)
            else:
                status, steps = _variable_step(data, w, loop, y, n_steps, dt, save_every,
                                               integrator, rec, counter, rtol, atol)
    except BaseException as exc:  # noqa: BLE001 - the record is written, then it is raised
        info["wall_time"] = time.perf_counter() - wall
        _abnormal_end(exc, data, hooks, w, rec, counter, info, out, dt, t_origin, integrator)
    info["wall_time"] = time.perf_counter() - wall
    t_stop = t_origin + (step0 + steps) * dt if integrator in ("rk4", "euler") else data.t + steps * dt
    # hand the final state back to data
    nu = w.iu.shape[0]  # y = [q_u, qd_u, ux] back into the workspace
    w.q[w.iu], w.qd[w.iu], w.ux[:] = y[:nu], y[nu:2 * nu], y[2 * nu:]
    data.q[:], data.qd[:], data.ux = w.q, w.qd, w.ux.copy()
    data.qdd[:], data.Qq[:] = w.qdd, w.Qq
    data.t = t_stop
    if integrator in ("rk4", "euler"):
        data.t_origin, data.step = t_origin, step0 + steps
    status, detail = fault_detail(eq, w, status)
    what = STATUS.get(status, f"status {status}")
    info.update(stop_reason=what + (f": {detail}" if detail else ""), t_stop=t_stop, steps=steps,
                final_state={"t": t_stop, "q": w.q.tolist(), "qd": w.qd.tolist(), "ux": w.ux.tolist()},
                user_final=w.user.tolist() if w.user.size < 10000 else None,
                max_constraint_residual=float(np.abs(w.h).max()) if eq.nh else 0.0)
    run = _record_so_far(rec, counter, hooks, info, eq, data)
    if out is not None:
        run.save(out)
    if status >= 2:
        raise SimulationError(
            f"simulation of '{eq.name}' stopped at t={t_stop:.6g} s (step {steps}): {what}"
            + (f": {detail}" if detail else "")
            + (f"; the record up to there is in {out}" if out else
               "; the record up to there is in .result"), run)
    return run


def _record_so_far(rec, counter, hooks, info, eq, data) -> "_results.Run":
    k = int(counter[0])
    channels = _results.split_channels(rec["ch"][:k], hooks.channels)
    return _results.Run(t=rec["t"][:k], q=rec["q"][:k], qd=rec["qd"][:k], qdd=rec["qdd"][:k],
                        Qq=rec["Qq"][:k], Qc=rec["Qc"][:k], ux=rec["ux"][:k], channels=channels,
                        meta=_results.describe(info, eq, data))


def _raising_hook(exc, hooks: Hooks):
    """The name of the hook whose code raised exc (innermost in its traceback), or None."""
    codes = {}
    for name, fn in hooks.resolved().items():
        code = getattr(getattr(fn, "py_func", fn), "__code__", None)
        if code is not None:
            codes[code] = name
    tb, found = exc.__traceback__, None
    while tb is not None:
        found = codes.get(tb.tb_frame.f_code, found)
        tb = tb.tb_next
    return found


def _abnormal_end(exc, data, hooks, w, rec, counter, info, out, dt, t_origin, integrator):
    """A run ended by an exception or a signal: save what was recorded, then raise.

    The state handed back (to data, and meta's final_state) is the last recorded row:
    the state inside the interrupted step is not consistent."""
    eq = data.eq
    k = int(counter[0])
    if k:
        data.t, data.q[:], data.qd[:] = float(rec["t"][k - 1]), rec["q"][k - 1], rec["qd"][k - 1]
        data.ux = rec["ux"][k - 1].copy()
        if integrator in ("rk4", "euler"):
            data.t_origin, data.step = t_origin, int(round((data.t - t_origin) / dt))
    if isinstance(exc, KeyboardInterrupt):
        reason = f"interrupted ({getattr(exc, 'signal_name', 'SIGINT')})"
    else:
        hook = _raising_hook(exc, hooks)
        where = f"hook {hook}" if hook else "the simulation loop"
        reason = f"exception in {where}: {type(exc).__name__}: {exc}"
    info.update(stop_reason=reason, t_stop=data.t, steps=int(round((data.t - t_origin) / dt)),
                final_state={"t": data.t, "q": data.q.tolist(), "qd": data.qd.tolist(),
                             "ux": data.ux.tolist()},
                user_final=w.user.tolist() if w.user.size < 10000 else None)
    run = _record_so_far(rec, counter, hooks, info, eq, data)
    saved = ""
    if out is not None:
        run.save(out)
        saved = f"; the {k} rows recorded up to t={data.t:.6g} s are in {out}"
    if not isinstance(exc, Exception):  # KeyboardInterrupt, RunInterrupted, SystemExit
        exc.add_note(f"simulation of '{eq.name}' {reason}" + (saved or ""))
        raise exc
    raise SimulationError(f"simulation of '{eq.name}' stopped near t={data.t:.6g} s: {reason}"
                          + (saved or "; the record up to there is in .result"), run) from exc


FAULT_NAMES = {FAULT_QQ: "joint_forces", FAULT_F: "ext_forces", FAULT_FL: "link_forces",
               FAULT_UXD: "derivatives", FAULT_DRIVEN: "driven_joints"}
POINT_COMPONENTS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


def _blame(eq, w):
    """(fault code, entry, value) of the first non-finite hook output left in w by the
    failing evaluation, in the order they are written, or None."""
    for kind, arr in (("qc", w.qc), ("qdc", w.qdc), ("qddc", w.qddc)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            return FAULT_DRIVEN, f"{kind}[{eq.joints[w.idrv[bad[0]]]}]", arr[bad[0]]
    if w.flags[F_EXT]:
        on_bodies = w.point_body >= 0  # forces at ground points act on nothing
        bad = np.argwhere(~np.isfinite(w.F) & on_bodies[:, None])
        if bad.size:
            k, j = bad[0]
            return FAULT_F, f"F[{eq.points[k]}, {POINT_COMPONENTS[j]}]", w.F[k, j]
    if w.flags[F_LINK]:
        bad = np.flatnonzero(~np.isfinite(w.Fl))
        if bad.size:
            return FAULT_FL, f"Fl[{eq.meta['links'][bad[0]][0]}]", w.Fl[bad[0]]
    bad = np.flatnonzero(~np.isfinite(w.Qq))
    if bad.size:
        return FAULT_QQ, f"Qq[{eq.joints[bad[0]]}]", w.Qq[bad[0]]
    return None


def fault_detail(eq, w, status):
    """(status, text): what the NaN guard found, refined to the hook output and the
    coordinate it came from, or why M is singular. status is unchanged unless a hook
    output is to blame (then FAULT_QQ, FAULT_F, FAULT_FL or FAULT_DRIVEN)."""
    code, index, t, value = int(w.fault[0]), int(w.fault[1]), float(w.fault[2]), float(w.fault[3])
    blamed = _blame(eq, w) if status in (2, 3, FAULT_QDD) else None
    if blamed:  # a non-finite hook output spoilt the loop closure, M or qdd
        refined, entry, bad = blamed
        at = f" at t={t:.6g} s" if status == FAULT_QDD else ""
        return refined, f"{FAULT_NAMES[refined]} wrote {entry} = {bad}{at}"
    if status == 3:
        return status, (_singular_detail(eq, w.q)
                        or "no aligned joint axes found: check the masses and inertias")
    if status < 10 or code != status:
        return status, ""
    if code == FAULT_QDD:
        n = eq.nq
        what = f"qdd[{eq.joints[index]}]" if index < n else f"Qc[{eq.joints[index - n]}]"
        why = _singular_detail(eq, w.q)
        return status, (f"the dynamics gave {what} = {value} at t={t:.6g} s from finite forces"
                        + (f" ({why})" if why else ""))
    if code == FAULT_STATE:
        nu = w.iu.shape[0]
        if index < 2 * nu:
            name = ("q" if index < nu else "qd") + f"[{eq.joints[w.iu[index % nu]]}]"
        else:
            name = f"ux[{index - 2 * nu}]"
        return status, f"{name} = {value} at t={t:.6g} s"
    return status, f"derivatives wrote uxd[{index}] = {value} at t={t:.6g} s"


def _singular_detail(eq, q) -> str:
    from .singular import explain_singular
    try:
        return explain_singular(eq, q, tol=1e-3)
    except (OSError, ModelError):  # no model.json beside the generated code
        return ""


def _fixed_step(data, hooks, w, loop, y, n_steps, dt, save_every, ctrl_every,
                integrator, rec, counter, progress, chunk_steps, t_origin, step0):
    """Run the compiled loop in chunks of chunk_steps (progress bar, signals between
    them): the first call starts the run (discrete state at step0), the last one also
    records the final state. Returns (status, steps done)."""
    method = 0 if integrator == "rk4" else 1
    stage, K = np.zeros_like(y), np.zeros((4, y.size))
    recs = (rec["t"], rec["q"], rec["qd"], rec["qdd"], rec["Qq"], rec["Qc"], rec["ux"], rec["ch"])
    bar = _progress_bar(progress, n_steps, dt)
    done, start = 0, True
    try:
        while True:
            n = min(chunk_steps, n_steps - done)
            finish = done + n >= n_steps
            status, steps = loop._run_steps(t_origin, dt, step0 + done, n, method, save_every,
                                            ctrl_every, start, finish, y, stage, K, w, *recs,
                                            counter)
            start = False
            done += steps
            if bar is not None:
                bar.update(steps)
            if status != 0 or finish:
                return status, done
    finally:
        if bar is not None:
            bar.close()


def _progress_bar(progress, n_steps, dt):
    import sys
    if progress is False:
        return None
    if progress is None and not (sys.stderr.isatty() and n_steps > 20000):
        return None
    from tqdm import tqdm
    return tqdm(total=n_steps, unit="step", desc="simulating", unit_scale=True,
                postfix={"sim s": n_steps * dt})


def _variable_step(data, w, loop, y0, n_steps, dt, save_every, method, rec, counter, rtol, atol):
    from scipy.integrate import solve_ivp

    def ev(t, y, ydot):
        return loop._evaluate(t, y, ydot, w)
    ydot = np.zeros_like(y0)
    state = {"status": 0}

    def f(t, y):
        y = np.ascontiguousarray(y, dtype=float)
        st = ev(t, y, ydot)
        if st:
            state["status"] = st
        return ydot.copy()

    n_rec = rec["t"].shape[0]
    t_eval = data.t + np.arange(n_rec) * dt * save_every
    sol = solve_ivp(f, (data.t, t_eval[-1]), y0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    if sol.status < 0:
        state["status"] = state["status"] or 10
    for k in range(sol.y.shape[1]):
        yk = np.ascontiguousarray(sol.y[:, k])
        ev(sol.t[k], yk, ydot)
        loop._record(k, sol.t[k], w, rec["t"], rec["q"], rec["qd"], rec["qdd"], rec["Qq"],
                     rec["Qc"], rec["ux"], rec["ch"])
    counter[0] = sol.y.shape[1]
    y0[:] = sol.y[:, -1] if sol.y.shape[1] else y0
    return state["status"], int(round((sol.t[-1] - data.t) / dt)) if sol.t.size else 0


class Stepper:
    """A fixed-step run advanced a few steps at a time by its caller (a simulated
    robot's clock: each controller command moves it one period).

    The same compiled loop, the same order of the discrete hooks and the same
    arithmetic as :func:`simulate` (rk4 or euler): ``Stepper(data, hooks).advance(n)``
    repeated gives the states ``simulate`` passes through, bit for bit. Between calls
    the caller may change ``self.user`` (e.g. a torque reference), exactly as a
    controller hook would at that step. Nothing is recorded; ``q``, ``qd``, ``ux``,
    ``user`` are the live arrays of the state at time ``t``.
    """

    def __init__(self, data: MbsData, hooks: Hooks | None = None, dt=5e-4, integrator="rk4"):
        if integrator not in ("rk4", "euler"):
            raise ModelError(f"Stepper integrator must be 'rk4' or 'euler', got {integrator!r}")
        self.hooks = hooks or Hooks()
        self.eq = data.eq
        self.dt = float(dt)
        self.method = 0 if integrator == "rk4" else 1
        self.w = make_workspace(data, self.hooks)
        self.loop = loop_module(self.eq, self.hooks)
        self.ctrl_every = max(1, int(round(self.hooks.controller_period / self.dt)))
        self.y = np.concatenate([self.w.q[self.w.iu], self.w.qd[self.w.iu], self.w.ux])
        self._stage, self._K = np.zeros_like(self.y), np.zeros((4, self.y.size))
        width = int(sum(self.hooks.channels.values()))
        eq = self.eq
        # one record row, written at step 0 only (save_every is larger than any run)
        self._recs = (np.zeros(1), np.zeros((1, eq.nq)), np.zeros((1, eq.nq)), np.zeros((1, eq.nq)),
                      np.zeros((1, eq.nq)), np.zeros((1, eq.nq)), np.zeros((1, self.hooks.n_ux)),
                      np.zeros((1, width)))
        self._counter = np.zeros(1, dtype=np.int64)
        self._save_every = 2 ** 62
        self.t_origin = float(data.t)
        self.step = 0
        self.status = Status.T_END
        # the discrete state at the start: kinematics, step_update, the controller
        if self._run(0, start=True) != 0:
            raise ModelError(f"{eq.name}: loop closure failed at the initial state")

    @property
    def t(self) -> float:
        return self.t_origin + self.step * self.dt

    @property
    def q(self):
        return self.w.q

    @property
    def qd(self):
        return self.w.qd

    @property
    def ux(self):
        return self.w.ux

    @property
    def user(self):
        return self.w.user

    def advance(self, n_steps: int) -> int:
        """Run n_steps steps; returns the Status (T_END: done, STOP: stop hook, a failure
        otherwise), also kept in ``self.status``. A stopped run stays stopped."""
        if self.status != Status.T_END:
            return self.status
        self.status = Status(self._run(int(n_steps)))
        return self.status

    def _run(self, n_steps: int, start=False) -> int:
        status, steps = self.loop._run_steps(self.t_origin, self.dt, self.step, n_steps,
                                             self.method, self._save_every, self.ctrl_every,
                                             start, False, self.y, self._stage, self._K, self.w,
                                             *self._recs, self._counter)
        self.step += steps
        return int(status)
