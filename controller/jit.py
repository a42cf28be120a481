"""The controller's one numba decorator: ``numba.njit(cache=True, error_model='numpy',
fastmath={'contract'})``, each function compiled once for plain argument types.

error_model='numpy': no ZeroDivisionError branches (they block vectorisation, and a
1 kHz loop must not raise); 'contract' allows fused multiply-add.

numba types a constant argument of a call made in compiled code (a muscle index, a
delay-line offset, a flag: ``rest_length(params, SOL)``) as a literal (``Literal[int](0)``)
and compiles the callee once for every such value. The first compile of the walk made 40
of these extra copies of the small geometry and delay-line functions (rest_length seven
times, once per muscle), some 8 % of its compile time. :func:`jit` makes compiled
callers resolve a call with the plain types of the arguments instead (int64, bool): one
copy, into which LLVM still inlines and folds the constants of each call site (the same
operations in the same order: runs are bit-identical). Calls from Python are unchanged
(they never pass literals).

This reaches into one method of numba's dispatcher (``get_call_template``: how a
compiled caller resolves the call), an internal of the pinned numba release series
(pyproject.toml).

**Cache entries keyed on the package's sources.** numba's ``cache=True`` keys an entry
on the function's own source file and bytecode only, but a compiled controller function
freezes the constants it imports (the ``params`` layout: ``P_GEOM``, ``P_MUSCLE``, ...)
and links the code of the jitted functions it calls from other modules. After an edit
of params.py alone (new ControllerConfig fields shift ``P_MUSCLE`` and ``P_GEOM``), a
process that did not key its caches (``python -m controller.runtime``, a tool calling
the controller directly) was served the entries of ``geometry.*`` and ``hg_main.step``
compiled with the old offsets: the robot runtime computed torque references of 1e13
N m from the first period on. Every function :func:`jit` makes therefore keys its
entries also on the digest of every module of this package (:data:`SOURCE_DIGEST`;
the compiled code depends on nothing else of the project): an edit of any of them
selects new entries, nothing stale is served, nothing is deleted. Processes that key
their caches themselves (``mbs.cache.key_caches``: the simulator, the test suite)
replace this cache by theirs, entries unchanged. This subclasses numba's
``FunctionCache`` (numba.core.caching), an internal of the same pinned series.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

import numba
from numba.core import types
from numba.core.caching import FunctionCache

_njit = numba.njit(cache=True, error_model='numpy', fastmath={'contract'})


def source_digest(folder=None) -> str:
    """sha256 (hex, 16 digits) of the names and bytes of the package's modules
    (``folder``/*.py, default this package's folder; the runtime subpackage holds no
    compiled code)."""
    folder = Path(__file__).resolve().parent if folder is None else Path(folder)
    digest = hashlib.sha256(b"controller sources\0")
    for f in sorted(folder.glob("*.py")):
        digest.update(f.name.encode() + b"\0" + hashlib.sha256(f.read_bytes()).digest())
    return digest.hexdigest()[:16]


#: the digest every controller cache entry is keyed on (the sources as imported)
SOURCE_DIGEST = source_digest()


class SourceKeyedCache(FunctionCache):
    """numba's per-function cache whose entry key also holds :data:`SOURCE_DIGEST`
    (entries of other package sources live beside it in the same index file)."""

    key = SOURCE_DIGEST

    def _index_key(self, sig, codegen):
        return super()._index_key(sig, codegen) + ("controller", self.key)


def jit(func):
    """``func`` compiled with the controller's options, for the plain types of its
    arguments also when a compiled caller passes constants (see the module docstring)."""
    dispatcher = _njit(func)
    dispatcher._cache = SourceKeyedCache(func)   # see "Cache entries keyed on ..." above
    resolve = dispatcher.get_call_template

    def get_call_template(args, kws):
        return resolve(tuple(types.unliteral(a) for a in args),
                       {k: types.unliteral(v) for k, v in kws.items()})

    dispatcher.get_call_template = get_call_template
    return dispatcher
