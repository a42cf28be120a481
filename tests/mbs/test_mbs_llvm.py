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


def tree_spd(parent, rng):
    """A random symmetric positive definite matrix with the tree sparsity of `parent`:
    L^T L for a random L whose row i holds i and its ancestors (diagonal in [0.5, 2]),
    which has no fill-in (Featherstone 2005); the other entries random too, as the
    factorisation must not read them (non-tree entries of the lower triangle, the upper
    triangle), and the matrix is returned with them."""
    n = len(parent)
    L = np.zeros((n, n))
    for i in range(n):
        L[i, i] = rng.uniform(0.5, 2.0)
        j = parent[i]
        while j >= 0:
            L[i, j] = rng.normal()
            j = parent[j]
    M = L.T @ L
    tree = M != 0.0
    return np.where(tree, M, rng.normal(size=(n, n)))


def _arguments(eq, name, rng, table=True):
    """Random arrays for every argument of generated function `name` (outputs prefilled
    with random values too: every output element the Python code writes must match).
    table=False: without the table trig (the functions' public form computes it).
    tree_solve: a positive definite M with the model's tree sparsity (tree_spd)."""
    spec = eq.meta["kernels"][name]
    arrays = []
    for arg, shape in zip(spec["args"], spec["shapes"]):
        if arg == "trig" and not table:
            continue
        if name == "tree_solve" and arg == "M":
            arrays.append(tree_spd(eq.parent, rng))
        elif arg == "params":  # the description's values, perturbed, signs kept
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
            got = getattr(kernels.compiled, name)(*b)
            try:
                want = getattr(plain.compiled, name)(*a)
            except ZeroDivisionError:  # a zero-length link: the kernel gives IEEE inf/nan
                assert not all(np.isfinite(y).all() for y in b), f"{plain.name}.{name}"
                continue
            assert got == want, f"{plain.name}.{name}: returned {got}, Python {want}"
            if name == "tree_solve":
                assert got is True or plain.nq == 0, f"{plain.name}: M not positive definite"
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


def _reference_solve(M, parent, x):
    """mbs.linalg's loops over the parent array: ltdl_factor, then ltdl_solve."""
    from mbs.linalg import ltdl_factor, ltdl_solve
    n = M.shape[0]
    if not ltdl_factor(M, parent, n):
        return False
    ltdl_solve(M, parent, n, x)
    return True


@pytest.mark.parametrize("name", ["coman", "coman_groundwalker", "coman_skywalker"])
@pytest.mark.parametrize("jit", [True, False])
def test_tree_solve_is_the_ltdl_loops(name, jit):
    """The generated tree_solve (LLVM kernel, or the Python source with jit=False) gives
    the bits of mbs.linalg.ltdl_factor + ltdl_solve on the model's parent array: for its
    mass matrix at random states and for random tree-sparse SPD matrices (factor in M,
    solution in x), solves M x = b (numpy's dense solve, to rounding); when a pivot is
    not positive it returns False with x unchanged (and M unchanged by the kernel; the
    Python source leaves it partly factorised); a NaN in M passes the pivot tests, as in
    the loops."""
    eq = mbs.load(name, jit=jit)
    ref = mbs.load(name)
    n, parent = eq.nq, eq.parent
    rng = np.random.default_rng(11)
    cases = []
    for k in range(4):
        cases.append(("M(q)", ref.mass_matrix(rng.uniform(-1.5, 1.5, n))))
        cases.append(("tree SPD", tree_spd(parent, rng)))
    for k in (n - 1, n // 2, 0):  # row k negated: pivot k fails (the pivots before it,
        # of k's descendants, do not read row k)
        M = ref.mass_matrix(rng.uniform(-1.5, 1.5, n))
        M[k, :k + 1] *= -1.0
        M[k, k] = -abs(M[k, k])
        cases.append((f"negative pivot {k}", M))
    M = ref.mass_matrix(rng.uniform(-1.5, 1.5, n))
    M[n // 2, 0] = np.nan
    cases.append(("NaN", M))
    for label, M in cases:
        b = rng.normal(size=n)
        M1, x1, M2, x2 = M.copy(), b.copy(), M.copy(), b.copy()
        want = _reference_solve(M1, parent, x1)
        got = eq.compiled.tree_solve(M2, x2)
        assert got == want, f"{name} {label}: returned {got}, the loops {want}"
        assert np.array_equal(x1, x2, equal_nan=True), f"{name} {label}: x differs"
        if label.startswith("negative"):
            assert not got and np.array_equal(x2, b), f"{name} {label}"
            if jit:
                assert np.array_equal(M2, M), f"{name} {label}: the kernel changed M"
            continue
        assert got, f"{name} {label}"
        assert np.array_equal(M1, M2, equal_nan=True), f"{name} {label}: factor differs"
        if label == "NaN":
            assert np.isnan(x2).all()
        else:
            np.testing.assert_allclose(x2, np.linalg.solve(_sym(M, parent), b), rtol=1e-9,
                                       atol=1e-9 * np.abs(x2).max())


def _sym(M, parent):
    """The symmetric matrix tree_solve factorises: M's tree entries (i and its ancestors
    in row i, mirrored); the others zero."""
    n = len(parent)
    S = np.zeros((n, n))
    for i in range(n):
        j = i
        while j >= 0:
            S[i, j] = S[j, i] = M[i, j]
            j = parent[j]
    return S


def test_a_pivot_lost_to_cancellation_fails_the_factorisation():
    """A pivot at most PIVOT_TOL of the diagonal entry it started from counts as zero
    (M singular to working precision), in the loops and in the generated source alike:
    the chain 0 <- 1 with M = [[1, 1], [1, 1 + e]] has D[0] = 1 - 1 / (1 + e), about e.
    e = 1e-14 fails, e = 1e-9 (D[0] about 1e-9 M[0, 0]) factorises and solves."""
    from mbs.linalg import PIVOT_TOL, ltdl_factor
    from mbs.symbolic import tree_solve as ts
    parent = np.array([-1, 0])
    namespace = {}  # the generated source as plain Python (its njit decorators left out)
    exec(ts.python_source(parent).replace("@njit(cache=True)\n", ""), namespace)
    assert PIVOT_TOL == 1e-12
    for e, ok in ((1e-14, False), (1e-9, True)):
        M = np.array([[1.0, 9.0], [1.0, 1.0 + e]])  # 9: the upper triangle is scratch
        b = np.array([1.0, 2.0])
        H, x = M.copy(), b.copy()
        assert ltdl_factor(H, parent, 2) == ok
        assert namespace["tree_solve"](M.copy(), x) == ok
        if ok:
            S = np.array([[1.0, 1.0], [1.0, 1.0 + e]])
            np.testing.assert_allclose(x, np.linalg.solve(S, b), rtol=1e-5)
        else:
            assert np.array_equal(x, b)


def test_small_zeroed_outputs_are_stored_not_memset():
    """Outputs zeroed before their stores (M, the link and constraint Jacobians JZ, Jh)
    get a store of 0.0 in each element no other store writes when they have at most
    llvm_writer.ZERO_STORES_MAX elements, instead of a memset of the whole array (the
    values are checked above, outputs prefilled with random numbers); the CoMan's
    sensor Jacobians J, larger, keep the memset."""
    from mbs.symbolic.llvm_writer import ZERO_STORES_MAX
    for name in sorted(registry()):
        eq = mbs.load(name)
        for fn in ("mass_matrix", "link_kinematics", "constraints"):
            path = eq.folder / f"{fn}.ll"
            if path.exists():
                assert "llvm.memset" not in path.read_text(), path
    coman = mbs.load("coman")
    assert 6 * coman.nq * coman.npt > ZERO_STORES_MAX  # J: (npt, 6, nq)
    assert "llvm.memset" in (coman.folder / "sensors.ll").read_text()


@settings(max_examples=3, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(random_trees(max_bodies=6))
def test_kernels_written_in_parts_are_bit_identical(case):
    """A kernel longer than ir_parts.PART_LINES instructions is written as parts called
    in order, the values crossing a cut passed through a scratch array: with the limit
    lowered to 40 instructions (parts of 20), every function (the memsets and the stores
    of zeros included) still equals the Python source bit for bit."""
    from mbs.symbolic import ir_parts
    model, _ = case
    with (tempfile.TemporaryDirectory(prefix="mbs_parts_") as tmp,
          pytest.MonkeyPatch.context() as mp):
        mp.setattr(ir_parts, "PART_LINES", 40)
        mp.setattr(ir_parts, "PART_SIZE", 20)
        kernels = mbs.load(model, folder=tmp)
        cut = {p.stem for p in kernels.folder.glob("*.ll") if '.part1"' in p.read_text()}
        assert "sensors" in cut, cut
        assert "tree_solve" not in cut  # one function always (mbs.symbolic.ir_parts)
        assert_bit_identical(kernels, mbs.load(model, jit=False, folder=tmp), seeds=2)
