"""Compile a loop's hooks aside: a second process compiles them while this one types
the loop.

A cold first ``simulate()`` is numba compiling one function after another on one core:
for the README's walk, 17-31 s depending on the machine's load, about 45 % of it the
controller hook, which the loop types last (it types its hooks in :data:`TYPING_ORDER`).
A hook is compiled on its own and saved to numba's cache as its own entry, so it can be
compiled anywhere, ahead of the loop that calls it. When a run's hooks have no cache
entry for the argument types the loop will call them with, :func:`start` launches
``python -m mbs.aside`` on the other core. It compiles the hooks in the reverse of the
loop's typing order, each as an outermost compile under its compile lock
(:class:`mbs.cache.KeyedCache`); the loop, typing in the forward order, waits for a hook
the helper is compiling and loads one it has saved, so the two meet in the middle. The
helper is stopped once the loop has compiled (it may be compiling a hook this process
compiled as well).

Nothing changes in what is compiled: the same functions, for the same argument types,
under the same cache keys (the helper keys its caches as the simulator does,
``mbs.cache.key_caches``), so runs are bit-identical whether a hook was compiled here,
aside or in an earlier process. Set ``MBS_COMPILE_ASIDE=0`` to compile everything in
this process (so does a machine with no core to spare, :func:`enabled`). Only hooks that
the helper can import by name are sent (module-level numba functions of an importable
module, not ``__main__``).
"""
from __future__ import annotations

import atexit
import importlib
import os
import pickle
import subprocess
import sys
import tempfile

import numba
from numba.core.registry import CPUDispatcher

from . import cache as _cache

#: the order in which numba types the loop's hook calls while it compiles
#: mbs.loop._run_steps (observed; a wrong order costs only time: the helper and the loop
#: then compile the same hook side by side)
TYPING_ORDER = ("driven_joints", "ext_forces", "link_forces", "joint_forces", "derivatives",
                "record", "stop", "step_update", "controller")

#: the workspace arrays each hook is called with after its time argument (mbs.loop; the
#: record hook also gets its row of the channel record, "row")
HOOK_ARGS = {
    "driven_joints": ("user", "qc", "qdc", "qddc"),
    "ext_forces": ("P", "R", "V", "OM", "ux", "user", "F"),
    "link_forces": ("Z", "Zd", "ux", "user", "Fl"),
    "joint_forces": ("q", "qd", "ux", "user", "Qq"),
    "derivatives": ("q", "qd", "ux", "user", "uxd"),
    "record": ("q", "qd", "ux", "user", "row"),
    "stop": ("q", "qd", "ux", "user"),
    "step_update": ("q", "qd", "P", "R", "V", "OM", "ux", "user"),
    "controller": ("q", "qd", "ux", "user"),
}

ENV_SWITCH = "MBS_COMPILE_ASIDE"


def others_running() -> float:
    """How many other processes run now: the runnable tasks of /proc/loadavg (Linux, an
    instant count) less this one; elsewhere the 1-minute load average less one, or 0."""
    try:
        with open("/proc/loadavg") as f:
            return max(0, int(f.read().split()[3].split("/")[0]) - 1)
    except (OSError, IndexError, ValueError):
        pass
    try:
        return max(0.0, os.getloadavg()[0] - 1.0)
    except (AttributeError, OSError):
        return 0.0


def enabled() -> bool:
    """Whether :func:`start` may launch a helper: ``MBS_COMPILE_ASIDE`` is not 0 and a
    core is to spare (this process and the others running now, :func:`others_running`,
    leave one of the machine's cores free). Beside a running optimisation or a parallel
    test run a helper would only take a core from other work."""
    if os.environ.get(ENV_SWITCH, "1") == "0":
        return False
    cores = os.cpu_count() or 1
    return 1 + others_running() <= cores - 1


def hook_signature(role: str, w, rec_ch) -> tuple:
    """The numba argument types of the loop's call of the `role` hook on workspace `w`
    (rec_ch: the run's channel record, whose rows the record hook fills)."""
    args = [numba.float64]
    for name in HOOK_ARGS[role]:
        if name == "row":  # rec_ch[k] in compiled code: one row of the 2-D record
            table = numba.typeof(rec_ch)
            args.append(table.copy(ndim=1, layout="C" if table.layout == "C" else "A"))
        else:
            args.append(numba.typeof(getattr(w, name)))
    return tuple(args)


def _importable(d) -> bool:
    f = d.py_func
    module = sys.modules.get(f.__module__)
    return (f.__module__ != "__main__" and "<" not in f.__qualname__ and module is not None
            and getattr(module, f.__qualname__, None) is d)


def _cached(d, sig) -> bool:
    """Whether `d` has an overload for sig in this process or an entry in its cache."""
    if sig in d.overloads:
        return True
    cache = d._cache
    if not isinstance(cache, _cache.KeyedCache):
        return False
    return cache.has_entry(sig, d.targetctx)


def jobs(loop, w, rec_ch) -> list:
    """[(module, name, signature)]: the hooks bound in the loop copy `loop` that have
    neither an overload in this process nor a cache entry for the types the loop calls
    them with, in the helper's order (the reverse of :data:`TYPING_ORDER`). The
    do-nothing defaults of mbs.hooks are left to the loop (they compile in milliseconds)."""
    out = []
    for role in reversed(TYPING_ORDER):
        d = getattr(loop, "hook_" + role, None)
        if not isinstance(d, CPUDispatcher) or d.py_func.__module__ == "mbs.hooks":
            continue
        sig = hook_signature(role, w, rec_ch)
        if _importable(d) and not _cached(d, sig):
            out.append((d.py_func.__module__, d.py_func.__qualname__, sig))
    return out


def start(loop, w, rec_ch):
    """Launch the helper for :func:`jobs` (loop, w, rec_ch), or do nothing (None) when
    there is none or :func:`enabled` says no. Returns the helper's Popen; pass it to
    :func:`stop` when the loop has compiled."""
    if not enabled() or not isinstance(getattr(loop, "_run_steps", None), CPUDispatcher) \
            or loop._run_steps.overloads:
        return None
    todo = jobs(loop, w, rec_ch)
    if not todo:
        return None
    path = None
    try:  # anything in the way (no temporary folder, no process) only costs the speed-up
        paths = [p for p in sys.path if p]
        fd, path = tempfile.mkstemp(prefix="mbs_aside_", suffix=".pkl")
        with os.fdopen(fd, "wb") as f:
            pickle.dump({"path": paths, "jobs": todo}, f)
        # this process's sys.path, so that the helper finds mbs (and the hooks' modules)
        # wherever this process found them, installed or not
        env = dict(os.environ, **{ENV_SWITCH: "0", "PYTHONPATH": os.pathsep.join(paths)})
        proc = subprocess.Popen([sys.executable, "-m", "mbs.aside", path], env=env,
                                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        if path is not None:
            try:
                os.unlink(path)
            except OSError:
                pass
        return None
    proc.job_file = path
    atexit.register(stop, proc)
    return proc


def stop(proc) -> None:
    """End the helper `proc` (from :func:`start`; None: nothing) if it still runs, and
    remove its job file. Its compile locks go with it; an entry it was writing is either
    whole or absent (numba replaces cache files atomically)."""
    if proc is None:
        return
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    try:
        os.unlink(proc.job_file)
    except OSError:
        pass


def compile_jobs(todo) -> int:
    """Compile each (module, name, signature) of `todo` in order, its module's caches
    keyed as the simulator keys them; returns how many were compiled or loaded. A job
    whose module or function is gone, or whose compile fails, is skipped (the loop then
    compiles that hook itself and reports its error)."""
    done = 0
    for module_name, name, sig in todo:
        try:
            module = importlib.import_module(module_name)
            _cache.key_caches([module])
            getattr(module, name).compile(sig)
            done += 1
        except Exception:  # noqa: BLE001 - the loop compiles it again and raises there
            continue
    return done


def main(argv=None) -> int:
    """``python -m mbs.aside JOBFILE``: the helper's entry point (see the module
    docstring); JOBFILE is the pickle :func:`start` writes."""
    import argparse
    ap = argparse.ArgumentParser(
        prog="python -m mbs.aside",
        description="Compile a simulation loop's hooks into numba's cache, in the order "
                    "a job file lists them. simulate() starts this itself for a cold "
                    "loop when a core is to spare (MBS_COMPILE_ASIDE=0: never); there is "
                    "no need to run it by hand.")
    ap.add_argument("jobfile", help="pickle of {'path': sys.path entries, 'jobs': "
                                    "[(module, function, numba signature)]}")
    args = ap.parse_args(argv)
    try:
        with open(args.jobfile, "rb") as f:
            spec = pickle.load(f)
        paths, todo = spec["path"], spec["jobs"]
    except (OSError, pickle.UnpicklingError, EOFError, KeyError, TypeError) as exc:
        ap.error(f"{args.jobfile}: not a job file of mbs.aside.start ({exc})")
    sys.path[:0] = [p for p in paths if p not in sys.path]
    compile_jobs(todo)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
