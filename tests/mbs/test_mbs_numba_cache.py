"""numba's on-disk cache is never served stale, and still holds across processes.

numba keys a cached function on its own file only: a hook whose module is unchanged but
which calls a function (or reads a constant) of an edited module would run the old
code. mbs.cache keys the cache entries on the digest of every source they depend on;
the loop builder (mbs.dirdyn.loop_module) keys the loop on the hooks it binds. Each
check runs in fresh processes with their own NUMBA_CACHE_DIR, as a user's runs do.
"""
import os
import subprocess
import sys
import time
import types
from pathlib import Path

import pytest

import mbs.dirdyn as dirdyn
from mbs import cache
from mbs.hooks import Hooks

ROOT = Path(__file__).resolve().parents[2]

DEP = """
from numba import njit
SCALE = {scale}

@njit(cache=True)
def scale(x):
    return SCALE * x
"""
HOOK = """
from numba import njit
from stalepkg.dep import scale

@njit(cache=True)
def hook(x):
    return scale(x) + 1.0
"""
#: the same hook reading the dependency's constant by value: nothing of dep is left in
#: the hook module's globals but the number (controller.geometry reads the params
#: layout's offsets so)
HOOK_CONSTANT = """
from numba import njit
from stalepkg.dep import SCALE

@njit(cache=True)
def hook(x):
    return SCALE * x + 1.0
"""
RUN = """
import sys
sys.path.insert(0, {tmp!r})
import stalepkg.hook as h
if {early}:  # compiled before keying: from numba's own (unkeyed) entry
    print(h.hook(1.0), end=" ")
if {keyed}:
    from mbs.cache import key_caches
    key_caches([h])
print(h.hook(1.0), sum(h.hook.stats.cache_hits.values()))
"""


def _package(tmp_path, scale, hook=HOOK):
    pkg = tmp_path / "stalepkg"
    pkg.mkdir(exist_ok=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "dep.py").write_text(DEP.format(scale=scale))
    if not (pkg / "hook.py").exists():  # written once: only its dependency is edited
        (pkg / "hook.py").write_text(hook)


def _run(tmp_path, keyed, early=False):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    script = RUN.format(tmp=str(tmp_path), keyed=keyed, early=early)
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    *values, hits = r.stdout.split()
    return (*map(float, values), int(hits))


@pytest.mark.parametrize("hook", [HOOK, HOOK_CONSTANT], ids=["function", "constant"])
@pytest.mark.parametrize("keyed", [True, False], ids=["key_caches", "numba_alone"])
def test_edited_dependency_of_a_cached_hook(tmp_path, keyed, hook):
    """With mbs.cache.key_caches the edit of dep.py is seen, whether the hook calls its
    function or reads its constant; numba alone serves the old SCALE (the problem this
    guards against: the control proves the test can fail)."""
    _package(tmp_path, 2.0, hook)
    assert _run(tmp_path, keyed) == (3.0, 0)   # compiled and saved
    assert _run(tmp_path, keyed) == (3.0, 1)   # the cache holds in a new process
    _package(tmp_path, 5.0)
    value, hits = _run(tmp_path, keyed)
    if keyed:
        assert (value, hits) == (6.0, 0)       # the new source: a new entry
        _package(tmp_path, 2.0)
        assert _run(tmp_path, keyed) == (3.0, 1)  # the first entry is still there
    else:
        assert (value, hits) == (3.0, 1)       # stale: numba's known limitation


HOLD = """
import sys, time
from pathlib import Path
sys.path.insert(0, {tmp!r})
import stalepkg.hook as h
from mbs import cache
cache.key_caches([h])
save = cache.KeyedCache.save_overload

def slow_save(self, sig, data):  # the compile is done and its lock held: wait, then save
    if self.key == h.hook._cache.key and "hook" in self._name:
        print("compiled", flush=True)
        while not Path({release!r}).exists():
            time.sleep(0.05)
    save(self, sig, data)

cache.KeyedCache.save_overload = slow_save
print(h.hook(1.0), flush=True)
"""
WAIT = """
import sys
sys.path.insert(0, {tmp!r})
import stalepkg.hook as h
from mbs.cache import key_caches
key_caches([h])
from numba import njit
njit(lambda x: x)(1.0)  # numba's compiler is set up: the next call looks into the cache at once
print("calling", flush=True)
print(h.hook(1.0), sum(h.hook.stats.cache_hits.values()), sum(h.hook.stats.cache_misses.values()))
"""


def test_a_compile_under_way_elsewhere_is_waited_for(tmp_path):
    """Processes sharing a cache folder compile a function once: one that misses while
    another is compiling it (and holds its compile lock, mbs.cache.KeyedCache) waits,
    then loads the other's entry. Here the first process's entry is held back until the
    second has missed; without the lock the second would compile it too (a miss)."""
    _package(tmp_path, 2.0)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    release = tmp_path / "release"
    holder = subprocess.Popen([sys.executable, "-c", HOLD.format(tmp=str(tmp_path),
                                                                 release=str(release))],
                              cwd=ROOT, env=env, stdout=subprocess.PIPE, text=True)
    waiter = None
    try:
        assert holder.stdout.readline().strip() == "compiled"
        waiter = subprocess.Popen([sys.executable, "-c", WAIT.format(tmp=str(tmp_path))],
                                  cwd=ROOT, env=env, stdout=subprocess.PIPE, text=True)
        assert waiter.stdout.readline().strip() == "calling"
        time.sleep(1.0)
        release.write_text("")  # the holder saves its entry and lets go of the lock
        out, _ = waiter.communicate(timeout=300)
        assert waiter.returncode == 0 and out.split() == ["3.0", "1", "0"]  # a hit, no miss
        assert holder.communicate(timeout=60)[0].split() == ["3.0"]
    finally:
        release.write_text("")
        for proc in (holder, waiter):
            if proc is not None and proc.poll() is None:
                proc.kill()


def test_a_failed_compile_lets_its_lock_go(tmp_path):
    """A compile that raises (here a typing error) lets its compile lock go at once: the
    lock file is free again and the next call raises the same error, not a hang."""
    code = (f"import sys; sys.path.insert(0, {str(tmp_path)!r})\n"
            "import fcntl, os, badpkg, pytest\n"
            "from mbs import cache\n"
            "cache.key_caches([badpkg])\n"
            "for _ in range(2):\n"
            "    with pytest.raises(Exception, match='unknown_name'):\n"
            "        badpkg.bad(1.0)\n"
            "    assert cache._compiling.held is None\n"
            "    path = badpkg.bad._cache._cache_file._index_path + cache.LOCK_SUFFIX\n"
            "    fd = os.open(path, os.O_RDWR)\n"
            "    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # free: raises otherwise\n"
            "    os.close(fd)\n"
            "print('ok')\n")
    (tmp_path / "badpkg.py").write_text("from numba import njit\n\n@njit(cache=True)\n"
                                        "def bad(x):\n    return unknown_name(x)\n")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_keying_after_a_stale_load_recompiles(tmp_path):
    """A hook already loaded stale from numba's own entry (compiled before key_caches in
    this process) is forgotten by key_caches: its next call runs the current sources."""
    _package(tmp_path, 2.0)
    assert _run(tmp_path, keyed=False) == (3.0, 0)
    _package(tmp_path, 5.0)
    stale_first, fresh_after, _ = _run(tmp_path, keyed=True, early=True)
    assert (stale_first, fresh_after) == (3.0, 6.0)


def test_loop_key_follows_the_hooks_and_their_sources(tmp_path, monkeypatch):
    """The compiled loop's key (its numba cache entry) changes with the hook bound and
    with an edit of a module the hook depends on; not otherwise."""
    _package(tmp_path, 2.0)
    monkeypatch.syspath_prepend(str(tmp_path))
    import stalepkg.hook as h
    from mbs import hooks as defaults
    model = types.SimpleNamespace(joint_trig=defaults.no_record, mass_matrix_trig=defaults.no_record,
                                  nonlinear_terms_trig=defaults.no_record,
                                  point_kinematics_trig=defaults.no_record,
                                  tree_solve=defaults.no_record)
    eq = types.SimpleNamespace(name="m", compiled=model)
    base = dirdyn.loop_key(eq, Hooks())
    with_hook = dirdyn.loop_key(eq, Hooks(joint_forces=h.hook))
    assert with_hook != base and dirdyn.loop_key(eq, Hooks(joint_forces=h.hook)) == with_hook
    assert dirdyn.loop_key(eq, Hooks(stop=h.hook)) not in (base, with_hook)
    _package(tmp_path, 5.0)  # the hook's module is unchanged, its dependency is not
    assert dirdyn.loop_key(eq, Hooks(joint_forces=h.hook)) != with_hook
    assert dirdyn.loop_key(eq, Hooks()) == base


def test_loop_is_a_real_module():
    """mbs.loop imports plainly; the loop copies execute that very file (a debugger's
    breakpoints in mbs/loop.py hold), and a closure hook is refused by name."""
    import mbs.loop as loop
    assert loop._run_steps.py_func.__code__.co_filename == loop.__file__
    assert int(loop.Status.STOP) == loop.STOP and loop.Status(11).text.startswith("non-finite")

    def local_hook(t, q, qd, ux, user, Qq):
        pass
    eq = types.SimpleNamespace(name="m", compiled=types.SimpleNamespace(
        joint_trig=loop.no_record, mass_matrix_trig=loop.no_record,
        nonlinear_terms_trig=loop.no_record, point_kinematics_trig=loop.no_record,
        tree_solve=loop.no_record))
    with pytest.raises(dirdyn.ModelError, match="hook joint_forces must be a module-level"):
        dirdyn.loop_key(eq, Hooks(joint_forces=local_hook))


def test_cache_cli(tmp_path):
    """python -m mbs.cache --help / info / clear, on a private NUMBA_CACHE_DIR."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), MBS_CACHE_DIR=str(tmp_path / "mbs"))

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "mbs.cache", *args], cwd=ROOT, env=env,
                              capture_output=True, text=True, timeout=300)
    r = cli("--help")
    assert r.returncode == 0 and "info" in r.stdout and "clear" in r.stdout
    compile_one = ("import mbs.linalg as l, numpy as np; "
                   "l.lu_factor(np.eye(2), 2, np.zeros(2, np.int64))")
    subprocess.run([sys.executable, "-c", compile_one], cwd=ROOT, env=env, check=True, timeout=300)
    r = cli("info")
    assert r.returncode == 0 and "in all" in r.stdout
    total = int(r.stdout.strip().splitlines()[-1].split()[0])
    assert total >= 2  # lu_factor's index and data files
    r = cli("clear")
    assert r.returncode == 0 and f"removed {total} cache files" in r.stdout
    assert int(cli("info").stdout.strip().splitlines()[-1].split()[0]) == 0
    r = cli("bogus")
    assert r.returncode == 2 and "invalid choice" in r.stderr
    assert cache.KeyedCache.__mro__[1].__name__ == "FunctionCache"


def test_an_index_written_by_older_code_is_read_as_empty(tmp_path, monkeypatch):
    """numba unpickles a cache index before checking its stamp, so an index whose keys
    name a class that no longer exists (e.g. after a rename) makes numba's own cache
    raise; KeyedCache reads it as empty and writes it afresh."""
    import pickle

    import numba
    from numba.core.caching import FunctionCache
    (tmp_path / "oldidx.py").write_text(
        "from numba import njit\n\n@njit(cache=True)\ndef f(x):\n    return x + 1.0\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    import oldidx
    d = oldidx.f
    d._cache = cache.KeyedCache(d.py_func, "k")
    assert d(1.0) == 2.0
    index = Path(d._cache._cache_file._index_path)
    ghost_module = types.ModuleType("mbs_ghost_module")
    ghost = type("Ghost", (), {"__module__": "mbs_ghost_module"})
    ghost_module.Ghost = ghost
    monkeypatch.setitem(sys.modules, "mbs_ghost_module", ghost_module)
    unreadable = pickle.dumps(("stamp", {ghost(): "f.1.nbc"}))
    monkeypatch.delitem(sys.modules, "mbs_ghost_module")
    index.write_bytes(pickle.dumps(numba.__version__) + unreadable)
    sig = next(iter(d.overloads))
    with pytest.raises(ImportError):  # numba's own cache
        FunctionCache(d.py_func).load_overload(sig, d.targetctx)
    d._reset_overloads()
    d._cache = cache.KeyedCache(d.py_func, "k")
    assert d(1.0) == 2.0  # read as empty, compiled, saved
    assert len(cache.KeyedCache(d.py_func, "k")._cache_file._load_index()) == 1


def test_dependencies_do_not_depend_on_what_else_was_imported(tmp_path, monkeypatch):
    """A hook that imports a sibling through its package (``from orderpkg import dep``)
    depends on the package and the sibling, not on another submodule that the process
    happened to import too (the package holds it as an attribute): otherwise a walk after
    an optimisation import would compile its loop again under another key."""
    pkg = tmp_path / "orderpkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "dep.py").write_text("K = 2.0\n")
    (pkg / "other.py").write_text("J = 3.0\n")
    (pkg / "hook.py").write_text("from orderpkg import dep\n\n\ndef f():\n    return dep.K\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    import importlib
    hook = importlib.import_module("orderpkg.hook")
    before = [m.__name__ for m in cache.own_modules([hook])]
    digest = cache.source_digest([hook])
    importlib.import_module("orderpkg.other")
    assert [m.__name__ for m in cache.own_modules([hook])] == before == [
        "orderpkg", "orderpkg.dep", "orderpkg.hook"]
    assert cache.source_digest([hook]) == digest


def test_dependencies_include_what_a_function_imports_before_it_runs(tmp_path, monkeypatch):
    """A module that a function imports when first called (``def f(): from lazypkg
    import later``) is a dependency before that call as after it, followed through its
    own imports (later imports lazypkg.sub.deep): the digest is the same either way (a
    walk's loop got another key, and compiled again, once sympy's model generator had been
    imported by anything else), and an edit of a module not loaded yet changes it."""
    import importlib
    pkg = tmp_path / "lazypkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "deep.py").write_text("D = 1.0\n")
    (pkg / "later.py").write_text("from .sub.deep import D\n\nK = 2.0 * D\n")
    (pkg / "hook.py").write_text("def f():\n    from lazypkg import later\n    return later.K\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    hook = importlib.import_module("lazypkg.hook")
    digest = cache.source_digest([hook])
    (pkg / "sub" / "deep.py").write_text("D = 10.0\n")  # not loaded yet, edited
    edited = cache.source_digest([hook])
    assert edited != digest and "lazypkg.later" not in sys.modules
    names = ["lazypkg", "lazypkg.hook", "lazypkg.later", "lazypkg.sub.deep"]
    assert list(cache._dependencies([hook])) == names
    assert [m.__name__ for m in cache.own_modules([hook])] == ["lazypkg", "lazypkg.hook"]
    assert hook.f() == 20.0  # imports later and, through it, sub.deep
    assert "lazypkg.sub.deep" in sys.modules
    assert cache.source_digest([hook]) == edited
    assert list(cache._dependencies([hook])) == names
    assert [m.__name__ for m in cache.own_modules([hook])] == names


WALK_KEY = """
import sys
from dataclasses import replace
from coman_model import walking
import mbs.dirdyn as dd
data, hooks, _ = walking.walk(seed=0)
hooks = replace(hooks, points=None)  # every point: no point kernel to build (sympy)
before = dd.loop_key(data.eq, hooks)
loaded = "mbs.symbolic.generator" in sys.modules
import mbs.symbolic.generator, coman_model.human  # what a cold point kernel, a test imports
print(loaded, before == dd.loop_key(data.eq, hooks))
"""


def test_walk_loop_key_is_the_same_after_the_generator_is_imported(tmp_path):
    """The walk loop's key in a process that has not imported sympy's model generator
    equals its key once it has (a cold first run imports it to build the point kernel of
    the plant's points, a later run loads that kernel): before, the second run of the
    README command compiled the walk loop again under another key."""
    env = dict(os.environ, MBS_CACHE_DIR=str(tmp_path / "mbs"))
    r = subprocess.run([sys.executable, "-c", WALK_KEY], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["False", "True"]
