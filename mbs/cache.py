"""numba's on-disk cache for this project, kept fresh explicitly (no deletion at import).

    python -m mbs.cache info    # where the cache files are, how many, how large
    python -m mbs.cache clear   # remove them (numba recompiles on the next run)

**The stale-cache problem.** numba's ``cache=True`` keys a compiled function on its own
source file (modification time and size) and its bytecode only. A cached function that
calls jitted functions of other modules links or inlines their code and freezes their
module constants, so after an edit of one of those modules it would keep running the
old code: a cached controller hook kept an older ``controller.step``, a cached push hook
an older user layout.

**The fix** (:func:`key_caches`): every cached function of a module gets a cache whose
entry key also holds the digest of the sources of the modules it depends on (the module
and, recursively, the modules whose functions or submodules it references or whose
names it imports, constants included, outside the standard library and site-packages:
:func:`own_modules`). An edit anywhere in those
sources selects a new entry: nothing stale is served and nothing is deleted, so parallel
worker processes never race on removed files. The simulation loop builder
(:func:`mbs.dirdyn.loop_module`) calls it for the hooks and the model before anything is
compiled, and keys the loop itself on the hooks it binds (:class:`KeyedCache`). Old
entries stay on disk until ``python -m mbs.cache clear``.

This subclasses numba's ``FunctionCache`` (numba.core.caching), an internal class of the
pinned numba release series (mbs.kernels.PINNED).
"""
from __future__ import annotations

import argparse
import ast
import hashlib
import importlib.machinery
import importlib.util
import os
import pickle
import shutil
import sys
import sysconfig
import time
import types
from pathlib import Path

from numba.core import event
from numba.core.caching import FunctionCache, _CacheLocator
from numba.core.registry import CPUDispatcher

NUMBA_SUFFIXES = (".nbi", ".nbc")
#: the compile lock beside a function's index file (KeyedCache)
LOCK_SUFFIX = ".lock"
#: the longest wait [s] for another process's compile of the same function; then this
#: process compiles it too (a hung or very slow compile never blocks the others for good)
LOCK_WAIT = 600.0
#: what unpickling a cache index written by other code can raise
UNREADABLE = (AttributeError, ImportError, EOFError, pickle.UnpicklingError)


class _Compiling(event.Listener):
    """How deep this process is in numba compiles (a call compiled while another is being
    typed is nested); at the end of a failed outermost compile, its compile lock is let go."""

    def __init__(self):
        self.depth = 0
        self.held = None  # (fd, path) of the compile lock an outermost compile holds

    def on_start(self, ev):
        self.depth += 1

    def on_end(self, ev):
        self.depth -= 1
        # failed: no overload was added (numba 0.68's Event.is_failed has it backwards)
        if self.depth == 0 and tuple(ev.data["args"]) not in ev.data["dispatcher"].overloads:
            self.release()

    def release(self):
        if self.held is not None:
            fd, self.held = self.held[0], None
            os.close(fd)  # closing the descriptor drops its flock


_compiling = _Compiling()
event.register("numba:compile", _compiling)


def _lock(path: str):
    """The exclusive flock on `path` (created if needed): its descriptor, or None if
    LOCK_WAIT passed first (or the folder cannot hold a lock file, or the system has
    no flock: each process then compiles for itself, as numba alone does)."""
    try:
        import fcntl
        fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o644)
    except (ImportError, OSError):
        return None
    deadline = time.monotonic() + LOCK_WAIT
    while True:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return fd
        except BlockingIOError:
            if time.monotonic() > deadline:
                os.close(fd)
                return None
            time.sleep(0.05)


def _wait_if_locked(path: str) -> bool:
    """If another process holds the compile lock `path`, wait until it lets go (at most
    LOCK_WAIT, through :func:`_lock`) and return True; False at once if nobody holds it
    (or it cannot be read). The lock is not kept: a nested compile never holds one."""
    try:
        import fcntl
        fd = os.open(path, os.O_RDONLY)
    except (ImportError, OSError):  # no flock, or no such lock file: nobody compiles it
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return False
    except BlockingIOError:
        pass
    finally:
        os.close(fd)  # closing the descriptor drops a lock it took
    held = _lock(path)
    if held is not None:
        os.close(held)
    return True


class KeyedCache(FunctionCache):
    """numba's per-function cache with one more part in each entry's key (``key``, a
    string): entries of the same function under different keys live side by side in
    its index file.

    **One compile per machine.** Processes sharing a cache folder (the test workers,
    an optimisation's evaluators) often need the same function at about the same time.
    An outermost compile (one called from Python, e.g. a simulation loop) holds an
    exclusive lock beside the function's index file from the cache miss until its entry
    is saved: another process that misses the same function waits for it and then loads
    the entry instead of compiling it again (it waits no longer than the compile it
    saves would take). Compiles nested in another (its callees) take no lock; a nested
    cache miss waits only while another process holds that function's lock (an
    outermost compile of it, e.g. ``mbs.aside`` compiling a loop's hooks), then loads
    its entry. A process can so wait while it holds the lock of its outermost function
    f, for a function g that f calls; the process holding g's lock waits only for
    functions that g calls. A cycle of waits would need a cycle of calls, which numba
    does not compile (no recursion here): no deadlock. A failed compile lets its lock go
    at once, a dead process's lock goes with it, and no wait lasts beyond LOCK_WAIT."""

    def __init__(self, py_func, key: str):
        self.key = key
        super().__init__(py_func)

    def _index_key(self, sig, codegen):
        return super()._index_key(sig, codegen) + (self.key,)

    # An index file written by older code can hold types that no longer exist (a renamed
    # class): numba unpickles it before it checks its stamp, and raises. Such an index
    # is read as empty and written afresh.
    def _load(self, sig, target_context):
        try:
            return super().load_overload(sig, target_context)
        except UNREADABLE:
            return None

    def has_entry(self, sig, target_context) -> bool:
        """Whether the cache holds an entry for sig under this key (its index is read,
        the entry is not loaded)."""
        key = self._index_key(sig, target_context.codegen())
        try:
            return key in self._cache_file._load_index()
        except (OSError, *UNREADABLE):
            return False

    def load_overload(self, sig, target_context):
        data = self._load(sig, target_context)
        if data is not None:
            return data
        path = self._cache_file._index_path + LOCK_SUFFIX
        if _compiling.depth > 0:  # nested: wait only for a compile under way elsewhere
            return self._load(sig, target_context) if _wait_if_locked(path) else None
        if _compiling.held is not None:
            return None
        fd = _lock(path)
        if fd is None:
            return None
        _compiling.held = (fd, path)
        data = self._load(sig, target_context)  # saved while this process waited?
        if data is not None:
            _compiling.release()
        return data

    def save_overload(self, sig, data):
        try:
            try:
                super().save_overload(sig, data)
            except UNREADABLE:
                self._cache_file.flush()
                super().save_overload(sig, data)
        finally:
            if _compiling.depth == 0:  # the outermost compile's entry is written
                _compiling.release()


def _skipped_prefixes() -> tuple:
    paths = sysconfig.get_paths()
    return tuple({paths["stdlib"], paths["purelib"], paths["platlib"]})


#: {(what, path, ...): ((mtime_ns, size), value)}: what this process computed from a
#: source file, kept while the file is unchanged (parsing every dependency's source on
#: every simulate() took 1.5-3 s of each process's first run)
_per_file: dict = {}


def _memo_per_file(key: tuple, path: str, compute):
    """compute() for the file `path`, memoised under `key` on the file's modification
    time and size (os.stat's OSError passes through)."""
    st = os.stat(path)
    stamp = (st.st_mtime_ns, st.st_size)
    memo = _per_file.get(key)
    if memo is None or memo[0] != stamp:
        memo = (stamp, compute())
        _per_file[key] = memo
    return memo[1]


def _imported_names(path: str, package: str) -> tuple:
    """The absolute module names the import statements of the source file `path` (of
    package `package`) name; () for a file that cannot be read or parsed."""
    try:
        return _memo_per_file(("imports", path, package), path,
                              lambda: _parse_imports(path, package))
    except OSError:
        return ()


def _parse_imports(path: str, package: str) -> tuple:
    try:
        tree = ast.parse(Path(path).read_bytes())
    except (OSError, SyntaxError, ValueError):
        return ()
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            try:
                base = importlib.util.resolve_name("." * node.level + (node.module or ""),
                                                   package)
            except (ImportError, ValueError):
                continue
            names += [base] + [f"{base}.{a.name}" for a in node.names]
    return tuple(names)


#: {module name: (file or None, submodule search locations or None)}: where a module
#: that is not loaded would be loaded from (:func:`_locate`), found once per process
_located: dict = {}


def _locate(name: str):
    """(file, submodule search locations or None) of module `name` without importing it
    or its packages: the loaded module's, else what the import system's finders give
    (importlib.util.find_spec for a top-level name, which imports nothing; the path
    finder in the parent package's folders for a submodule, as find_spec of a dotted
    name would import the parents); None where no module of that name is found
    (``from .x import f`` names x.f too, a function)."""
    m = sys.modules.get(name)
    if m is not None:
        return getattr(m, "__file__", None), getattr(m, "__path__", None)
    if name in _located:
        return _located[name]
    parent, _, _ = name.rpartition(".")
    try:
        if not parent:
            spec = importlib.util.find_spec(name)
        else:
            above = _locate(parent)
            if above is None or above[1] is None:
                return None  # the parent is not a package (or not found)
            spec = importlib.machinery.PathFinder.find_spec(name, list(above[1]))
    except (ImportError, ValueError, AttributeError):
        spec = None
    if spec is None:
        return None  # not remembered: a folder added to sys.path later may hold it
    found = (spec.origin if spec.has_location else None,
             None if spec.submodule_search_locations is None
             else list(spec.submodule_search_locations))
    _located[name] = found
    return found


def _dependencies(roots) -> dict:
    """{module name: (file, module object or None if not loaded)} of the modules the
    roots depend on, outside the standard library and site-packages: the roots and,
    recursively, the modules their import statements name (wherever they stand, in a
    function too) and the modules of the functions, jitted functions and submodules
    their globals reference. A module that an import statement names but that is not
    loaded (yet: a function imports it when first called) counts all the same, found
    where it would be loaded from (:func:`_locate`) and followed through its own import
    statements, so that the result does not depend on what the process happened to
    import before (a walk after sympy's model generator was imported compiled its loop
    again under another key: issue 10's cold suite)."""
    skip = _skipped_prefixes()
    seen, todo = {}, list(roots)
    while todo:
        m = todo.pop()
        if isinstance(m, str):  # a name from an import statement
            if m in seen:
                continue
            if m not in sys.modules:
                where = _locate(m)
                if where is None or not where[0] or where[0].startswith(skip):
                    continue
                seen[m] = (where[0], None)
                package = m if where[1] is not None else m.rpartition(".")[0]
                todo += _imported_names(where[0], package)
                continue
            m = sys.modules[m]
        path = getattr(m, "__file__", None)
        if m is None or m.__name__ in seen or not path or path.startswith(skip):
            continue
        seen[m.__name__] = (path, m)
        named = _imported_names(path, m.__package__ or "")
        todo += named
        package = m.__name__ + "." if hasattr(m, "__path__") else None
        for value in list(vars(m).values()):
            if isinstance(value, types.ModuleType):
                # a package holds every loaded submodule as an attribute, whoever imported
                # it: only those its own source imports are its dependencies, or the key
                # would change with what the process happened to import first
                if (package and value.__name__.startswith(package)
                        and value.__name__ not in named):
                    continue
                todo.append(value)
            else:
                name = getattr(getattr(value, "py_func", value), "__module__", None)
                if isinstance(name, str) and name in sys.modules:
                    todo.append(sys.modules[name])
    return dict(sorted(seen.items()))


def own_modules(roots) -> list:
    """The loaded modules among the roots' dependencies (:func:`_dependencies`), sorted by
    name: the ones whose cached functions :func:`key_caches` keys."""
    return [m for _, m in _dependencies(roots).values() if m is not None]


def _file_digest(path: str) -> bytes:
    """sha256 of the file's bytes, memoised while it is unchanged."""
    return _memo_per_file(("sha256", path), path,
                          lambda: hashlib.sha256(Path(path).read_bytes()).digest())


#: version of the keying rule (:func:`_dependencies`), part of every digest: an entry keyed
#: by an older rule may have linked in code its key did not cover (before version 2, a
#: constant imported by value; before 3, a module imported by a function not called yet),
#: so it is not served. Raise it when the rule changes.
KEYING_VERSION = 3


def source_digest(roots) -> str:
    """sha256 (hex, 16 digits) of the keying rule's version and of the names and sources
    of the roots' dependencies (:func:`_dependencies`: loaded or not)."""
    digest = hashlib.sha256(b"keying %d\0" % KEYING_VERSION)
    for name, (path, _) in _dependencies(roots).items():
        digest.update(name.encode() + b"\0" + _file_digest(path))
    return digest.hexdigest()[:16]


def _cached_dispatchers(module):
    """The cache=True jitted functions defined in module (not those it imports)."""
    for value in vars(module).values():
        if (isinstance(value, CPUDispatcher) and value.py_func.__globals__ is vars(module)
                and isinstance(value._cache, FunctionCache)):
            yield value


def no_cfunc_wrapper(dispatcher) -> None:
    """Compile `dispatcher`'s next overloads without numba's cfunc wrapper.

    numba adds to every compiled function a C-callable wrapper (its ``cfunc`` entry,
    what a first-class function type or ``.address`` would call), each in an LLVM module
    of its own that is optimised and turned into machine code, and again in every caller
    that links the function in. Nothing in this project calls a jitted function that way
    (the loop binds its hooks as globals, mbs.loop's module docstring), and the cold
    README walk spends about 1 s on them (tools/profile_compile.py, 'wrappers'). The
    CPython wrapper (calls from Python) is kept. The option is set on this dispatcher
    alone (its options dict is copied: a decorator shares one between its functions);
    it changes no code the function runs. Relies on numba's Dispatcher.targetoptions and
    _FunctionCompiler.targetoptions (the pinned numba series, mbs.kernels.PINNED)."""
    if dispatcher.targetoptions.get("no_cfunc_wrapper"):
        return
    options = dict(dispatcher.targetoptions, no_cfunc_wrapper=True)
    dispatcher.targetoptions = options
    dispatcher._compiler.targetoptions = options


def key_caches(roots) -> int:
    """Key the numba cache of every cached function in :func:`own_modules` (roots) on the
    digest of the sources it depends on (its module's own_modules); returns how many
    were (re)keyed. A function already compiled in this process under another key is
    cleared, so its next call loads (or compiles) the entry of the current sources.
    Each is also compiled without its cfunc wrapper (:func:`no_cfunc_wrapper`)."""
    count = 0
    for m in own_modules(roots):
        key = None
        for d in _cached_dispatchers(m):
            no_cfunc_wrapper(d)
            key = key or source_digest([m])
            if isinstance(d._cache, KeyedCache) and d._cache.key == key:
                continue
            d._cache = KeyedCache(d.py_func, key)
            if d.overloads:  # compiled (or loaded from the unkeyed entry) before: forget it
                d._reset_overloads()
            count += 1
    return count


# ---------------------------------------------------------------------------------------
# the command line: where the files are, and removing them
# ---------------------------------------------------------------------------------------
def _source_dirs() -> list:
    """Folders with Python sources whose numba cache files are ours: the project tree
    (mbs, coman_model, controller, generated/, tools, tests) and mbs's cache folder
    (models compiled from descriptions)."""
    from .loader import cache_root, project_root
    dirs = set()
    for base in (project_root(), cache_root()):
        if not base.is_dir():
            continue
        for root, sub, files in os.walk(base):
            sub[:] = [s for s in sub if not s.startswith(".") and s not in ("runs", "node_modules")]
            if any(f.endswith(".py") for f in files):
                dirs.add(Path(root))
    return sorted(dirs)


def numba_cache_dirs() -> list:
    """Where numba keeps the cache files of our sources (numba's own rule: beside the
    source in __pycache__, or under $NUMBA_CACHE_DIR when that is set)."""
    from numba.core import config
    if config.CACHE_DIR:
        out = [Path(config.CACHE_DIR) / _CacheLocator.get_suitable_cache_subpath(str(d / "x.py"))
               for d in _source_dirs()]
    else:
        out = [d / "__pycache__" for d in _source_dirs()]
    return [p for p in out if p.is_dir()]


def _legacy_dirs() -> list:
    """The loop modules the former string-assembled loop wrote (~/.cache/mbs/loops)."""
    from .loader import cache_root
    return [p for p in (cache_root() / "loops",) if p.is_dir()]


def cache_files() -> list:
    """Every numba cache file (index .nbi, data .nbc) of our sources."""
    return sorted(f for d in numba_cache_dirs() for f in d.iterdir() if f.suffix in NUMBA_SUFFIXES)


def lock_files() -> list:
    """The compile locks beside the index files (KeyedCache), empty files."""
    return sorted(f for d in numba_cache_dirs() for f in d.iterdir()
                  if f.name.endswith(".nbi" + LOCK_SUFFIX))


def info() -> str:
    """A few lines: each folder with numba cache files, its file count and size."""
    lines, total, size = [], 0, 0
    for d in numba_cache_dirs():
        files = [f for f in d.iterdir() if f.suffix in NUMBA_SUFFIXES]
        if files:
            s = sum(f.stat().st_size for f in files)
            lines.append(f"{len(files):6d} files {s / 1e6:9.2f} MB  {d}")
            total, size = total + len(files), size + s
    for d in _legacy_dirs():
        lines.append(f"{'':6s} (former loop modules, removed by clear)  {d}")
    lines.append(f"{total:6d} files {size / 1e6:9.2f} MB  in all")
    return "\n".join(lines)


def clear() -> int:
    """Remove every numba cache file of our sources and the former loop modules; returns
    the number of files removed. Compiled code is rebuilt on the next run."""
    n = 0
    for f in cache_files():
        try:
            f.unlink()
            n += 1
        except FileNotFoundError:  # another process removed it first
            pass
    for f in lock_files():  # not counted: they hold no compiled code
        f.unlink(missing_ok=True)
    for d in _legacy_dirs():
        n += sum(1 for _ in d.rglob("*") if _.is_file())
        shutil.rmtree(d, ignore_errors=True)
    return n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m mbs.cache",
        description="numba's on-disk cache of this project's compiled code (mbs, the "
                    "generated models, coman_model, controller, the simulation loops). "
                    "Entries are keyed on the sources they were compiled from, so an edit "
                    "never serves stale code; 'clear' only frees the space of old entries "
                    "(or forces a full recompile).")
    ap.add_argument("action", choices=("info", "clear"),
                    help="info: list the cache folders, file counts and sizes; clear: "
                         "remove the cache files")
    args = ap.parse_args(argv)
    if args.action == "info":
        print(info())
    else:
        print(f"removed {clear()} cache files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
