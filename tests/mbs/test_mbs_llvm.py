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


def _arguments(eq, name, rng, table=True):
    """Random arrays for every argument of generated function `name` (outputs prefilled
    with random values too: every output element the Python code writes must match).
    table=False: without the table trig (the functions' public form computes it)."""
    spec = eq.meta["kernels"][name]
    arrays = []
    for arg, shape in zip(spec["args"], spec["shapes"]):
        if arg == "trig" and not table:
            continue
        if arg == "params":  # the description's values, perturbed, signs kept
            arrays.append(eq.params * rng.uniform(0.5, 1.5, eq.params.shape))
        elif arg == "q":
            arrays.append(rng.uniform(-np.pi, np.pi, shape))
        else:
            arrays.append(rng.normal(size=shape))
    return arrays


def _forms(meta, name):
    """(generated function, form's name, its arguments, takes the table) of each form of generated function `name`: a
    function reading the table trig has its _trig form (any table, here random) and its
    public form (which computes the table from q, on the stack in the LLVM kernels)."""
    args = meta["kernels"][name]["args"]
    if "trig" not in args or name == "joint_trig":
        return [(name, name, args, True)]
    return [(name, f"{name}_trig", args, True),
            (name, name, [a for a in args if a != "trig"], False)]


def assert_bit_identical(kernels, plain, seeds=3):
    """Every generated function of `plain` (Python) against `kernels` (LLVM), seeds states."""
    names = sorted(plain.meta["kernels"])
    for base, name, args, table in (f for n in names for f in _forms(plain.meta, n)):
        for seed in range(seeds):
            rng = np.random.default_rng(seed)
            a = _arguments(plain, base, rng, table)
            b = [x.copy() for x in a]
            getattr(kernels.compiled, name)(*b)
            try:
                getattr(plain.compiled, name)(*a)
            except ZeroDivisionError:  # a zero-length link: the kernel gives IEEE inf/nan
                assert not all(np.isfinite(y).all() for y in b), f"{plain.name}.{name}"
                continue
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


@pytest.mark.parametrize("jit", [True, False])
def test_trig_table(jit):
    """joint_trig writes the C library's sin and cos (math.sin, math.cos) of every rotation
    coordinate and nothing else; the _trig forms given that table give the bits of the
    public forms, which compute it themselves."""
    import math
    eq = mbs.load("coman", jit=jit)
    m, n = eq.compiled, eq.nq
    rng = np.random.default_rng(4)
    q, qd = rng.uniform(-3, 3, n), rng.normal(size=n)
    trig = np.full((2, n), 7.0)
    m.joint_trig(q, trig)
    rot = [t.startswith("R") for t in eq.meta["joint_types"]]
    assert 0 < sum(rot) < n  # the CoMan's floating base has translations too
    for i in range(n):
        want = [math.sin(q[i]), math.cos(q[i])] if rot[i] else [7.0, 7.0]
        assert trig[:, i].tolist() == want, eq.joints[i]
    frc, trq = rng.normal(size=(eq.nbody, 3)), rng.normal(size=(eq.nbody, 3))
    M1, M2, c1, c2 = np.zeros((n, n)), np.zeros((n, n)), np.zeros(n), np.zeros(n)
    m.mass_matrix(q, eq.params, M1)
    m.mass_matrix_trig(q, trig, eq.params, M2)
    m.nonlinear_terms(q, qd, frc, trq, eq.params, c1)
    m.nonlinear_terms_trig(q, trig, qd, frc, trq, eq.params, c2)
    assert np.array_equal(M1, M2) and np.array_equal(c1, c2)
    k1 = [np.zeros(s) for s in ((eq.npt, 3), (eq.npt, 3, 3), (eq.npt, 3), (eq.npt, 3))]
    k2 = [np.zeros_like(x) for x in k1]
    m.point_kinematics(q, qd, eq.params, *k1)
    m.point_kinematics_trig(q, trig, qd, eq.params, *k2)
    assert all(np.array_equal(x, y) for x, y in zip(k1, k2))
