"""mbs.workspace.WorkspaceType (compiled code sees a Workspace as one pointer to a struct
of its arrays) and mbs.cache.no_cfunc_wrapper."""
import sys

import numba
import numpy as np
import pytest
from numba import njit

import mbs
import mbs.cache
from mbs.data import MbsData
from mbs.hooks import Hooks
from mbs.workspace import Workspace, WorkspaceType, make_workspace


@pytest.fixture(scope="module")
def w():
    eq = mbs.load("coman_groundwalker")
    return make_workspace(MbsData(eq), Hooks(user=np.arange(3.0)))


def test_typed_as_one_pointer(w):
    ty = numba.typeof(w)
    assert isinstance(ty, WorkspaceType)
    assert ty.field_types == tuple(numba.typeof(a) for a in w)
    assert len(ty.field_types) == len(Workspace._fields)


@njit(_nrt=False)
def _touch_no_nrt(w, x):
    w.q[0] = x
    w.M[1, 0] = 2.0 * x
    return w.q.shape[0] + 1000 * w.M.shape[1] + 10**6 * w.user.shape[0]


@njit  # NRT on: unboxing takes a reference to each array, the wrapper gives it back
def _touch_nrt(w, x):
    w.tmp[0] = x
    return w.user[2] + w.iu[0]


def test_fields_are_the_arrays(w):
    """Reads and writes reach the workspace's own arrays, every field at its index."""
    n, nu = w.q.shape[0], w.user.shape[0]
    assert _touch_no_nrt(w, 3.5) == n + 1000 * w.M.shape[1] + 10**6 * nu
    assert w.q[0] == 3.5 and w.M[1, 0] == 7.0
    assert _touch_nrt(w, -1.25) == 2.0 + w.iu[0]
    assert w.tmp[0] == -1.25


def test_no_reference_leaked(w):
    """The NRT wrapper's cleanup gives back what unboxing took (a leak would raise the
    arrays' reference counts with each call)."""
    before = [sys.getrefcount(a) for a in w]
    for _ in range(50):
        _touch_nrt(w, 1.0)
        _touch_no_nrt(w, 1.0)
    assert [sys.getrefcount(a) for a in w] == before


def test_no_cfunc_wrapper_is_per_dispatcher():
    deco = njit(cache=False)
    a, b = deco(lambda x: x + 1), deco(lambda x: x + 2)
    assert a.targetoptions is b.targetoptions  # numba shares the decorator's dict
    mbs.cache.no_cfunc_wrapper(a)
    assert a.targetoptions["no_cfunc_wrapper"] and "no_cfunc_wrapper" not in b.targetoptions
    assert a._compiler.targetoptions is a.targetoptions
    assert a(1) == 2 and b(1) == 3
    assert not a.overloads[(numba.int64,)].fndesc.llvm_cfunc_wrapper_name in [
        f.name for f in a.overloads[(numba.int64,)].library.get_defined_functions()]
    assert b.overloads[(numba.int64,)].fndesc.llvm_cfunc_wrapper_name in [
        f.name for f in b.overloads[(numba.int64,)].library.get_defined_functions()]
