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
"""
from __future__ import annotations

import numba
from numba.core import types

_njit = numba.njit(cache=True, error_model='numpy', fastmath={'contract'})


def jit(func):
    """``func`` compiled with the controller's options, for the plain types of its
    arguments also when a compiled caller passes constants (see the module docstring)."""
    dispatcher = _njit(func)
    resolve = dispatcher.get_call_template

    def get_call_template(args, kws):
        return resolve(tuple(types.unliteral(a) for a in args),
                       {k: types.unliteral(v) for k, v in kws.items()})

    dispatcher.get_call_template = get_call_template
    return dispatcher
