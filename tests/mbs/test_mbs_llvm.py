"""LLVM kernels (mbs.kernels) against the plain-Python source of the same generated
functions (jit=False): bit for bit, for every function of every registered model and of
random trees; and the kernels' argument checks."""
import tempfile

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

import mbs
from mbs.kernels import available
from mbs.loader import registry
from strategies import random_trees

pytestmark = pytest.mark.skipif(not available(), reason="numba/llvmlite not the pinned series")


def _arguments(eq, name, rng):
    """Random arrays for every argument of generated function `name` (outputs prefilled
    with random values too: every output element the Python code writes must match)."""
    spec = eq.meta["kernels"][name]
    arrays = []
    for arg, shape in zip(spec["args"], spec["shapes"]):
        if arg == "params":  # the description's values, perturbed, signs kept
            arrays.append(eq.params * rng.uniform(0.5, 1.5, eq.params.shape))
        elif arg == "q":
            arrays.append(rng.uniform(-np.pi, np.pi, shape))
        else:
            arrays.append(rng.normal(size=shape))
    return arrays


def assert_bit_identical(kernels, plain, seeds=3):
    """Every generated function of `plain` (Python) against `kernels` (LLVM), seeds states."""
    names = sorted(plain.meta["kernels"])
    for name in names:
        for seed in range(seeds):
            rng = np.random.default_rng(seed)
            a = _arguments(plain, name, rng)
            b = [x.copy() for x in a]
            getattr(kernels.compiled, name)(*b)
            try:
                getattr(plain.compiled, name)(*a)
            except ZeroDivisionError:  # a zero-length link: the kernel gives IEEE inf/nan
                assert not all(np.isfinite(y).all() for y in b), f"{plain.name}.{name}"
                continue
            args = plain.meta["kernels"][name]["args"]
            for arg, x, y in zip(args, a, b):
                assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), \
                    f"{plain.name}.{name}: {arg} differs (seed {seed}), max |diff| {np.nanmax(abs(x - y))}"


@pytest.mark.parametrize("name", sorted(registry()))
def test_registered_models_bit_identical(name):
    kernels = mbs.load(name)
    assert kernels.compiled.__name__ == f"generated.{name}.kernels"
    assert_bit_identical(kernels, mbs.load(name, jit=False))


@settings(max_examples=6, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(random_trees(max_bodies=8))
def test_random_trees_bit_identical(case):
    model, _ = case
    with tempfile.TemporaryDirectory(prefix="mbs_llvm_") as tmp:
        kernels = mbs.load(model, folder=tmp)
        assert kernels.compiled.__name__.endswith(".kernels")
        assert_bit_identical(kernels, mbs.load(model, jit=False, folder=tmp), seeds=2)


def test_argument_checks():
    eq = mbs.load("coman_groundwalker")
    q, M = np.zeros(eq.nq), np.zeros((eq.nq, eq.nq))
    with pytest.raises(ValueError, match=r"mass_matrix of 'coman_groundwalker': argument M "
                                         rf"must have shape \({eq.nq}, {eq.nq}\)"):
        eq.compiled.mass_matrix(q, eq.params, np.zeros((eq.nq, eq.nq + 1)))
    with pytest.raises(ValueError, match="argument params must have shape"):
        eq.compiled.mass_matrix(q, eq.params[:-1], M)
    with pytest.raises(Exception, match="argument M must be a C-contiguous float64 array"):
        eq.compiled.mass_matrix(q, eq.params, np.zeros((eq.nq, eq.nq)).T)
    with pytest.raises(Exception, match="argument q must be a C-contiguous float64 array"):
        eq.compiled.mass_matrix(np.zeros(eq.nq, np.float32), eq.params, M)
    eq.compiled.mass_matrix(q, eq.params, M)  # and the right arrays pass
    assert np.array_equal(M, eq.mass_matrix(q))
