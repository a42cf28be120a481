"""Small allocation-free linear algebra for the compiled loop (numba).

The joint-space mass matrix of a tree has the branch-induced sparsity pattern: entry
(i, j) is structurally non-zero only when one coordinate is an ancestor of the other.
Factorising M = L^T D L leaf-first along the parent array has no fill-in (Featherstone,
"Efficient factorization of the joint-space inertia matrix for branched kinematic
trees", IJRR 2005), which is much cheaper than a dense Cholesky for a humanoid.

Each generated model also has these two loops written out for its parent array,
``tree_solve(M, x)`` (:mod:`mbs.symbolic.tree_solve`, what the simulation loop calls for a
tree of independent coordinates): the same operations in the same order, so a change of
the order here must be made there too (tests/mbs/test_mbs_llvm.py compares them bit for
bit). The loops serve the reduced trees of a partition (locked or driven coordinates).
"""
from __future__ import annotations

import numpy as np
from numba import njit
from numba.extending import overload


def fill(a, z):
    """Every entry of the array a set to z (plain Python: a slice assignment).

    Compiled (numba, inlined): a loop of stores of z over a's entries in memory order
    (a C-contiguous). The simulation loop's clears pass a z read from memory
    (mbs.loop._clear_forces): a store of a constant 0.0 in a loop is turned by LLVM into
    a call of the C library's memset, which costs more than the stores for arrays of a
    few hundred entries."""
    a[...] = z


@overload(fill, inline="always", jit_options={"cache": True})
def _fill_compiled(a, z):
    if a.ndim == 1:
        def impl(a, z):
            for i in range(a.shape[0]):
                a[i] = z
    else:  # .flat of a C-contiguous array: its entries by one index (a reshape would call
        def impl(a, z):  # numba's C helper numba_attempt_nocopy_reshape)
            for i in range(a.size):
                a.flat[i] = z
    return impl


#: A pivot D[k] of the LTDL factorisation at most this fraction of M[k, k] (the diagonal
#: entry it started from) is taken as zero: M is then singular to working precision and
#: the factorisation fails. What is subtracted from M[k, k] is the part of coordinate k's
#: inertia that its descendants' coordinates can take up; a pivot 1e-12 of M[k, k] has
#: lost 12 of its 16 digits to that cancellation, and coordinate k's acceleration
#: would be 1e12 times its forces (e.g. Cardan angles within about 1e-6 rad of gimbal
#: lock). A test on the sign alone leaves the verdict at such a point to rounding: the
#: free body at FB_R2 = pi/2 gives D = +1.4e-17 of M[k, k] = 0.09 with this order of
#: operations and 0 with the L^T L factorisation this replaced.
PIVOT_TOL = 1e-12


@njit(cache=True)
def ltdl_factor(H, parent, n):
    """In place, H[:n, :n] -> L and D with H = L^T D L (tree sparsity, no fill-in).

    The LTDL factorisation of Featherstone (IJRR 2005), leaf first: L is unit
    lower triangular, its entries below the diagonal stored there, and the diagonal of H
    becomes D. parent[i] is the parent coordinate of i (-1 at a root), parent[i] < i.
    Returns False at the first pivot D[k] at most PIVOT_TOL times the M[k, k] it started
    from (NaN passes the test). Those starting values are kept in the strictly upper
    triangle, which is otherwise not read: M[k, k] at H[k, k + 1].

    Each pivot's reciprocal r = 1 / D[k] is taken once and row k scaled by multiplying
    by it: divisions are the slow operation of this factorisation (the CoMan's has 280,
    one per entry of L), and LTDL has no square root on its chain of dependent
    operations, unlike L^T L. ltdl_solve takes the same reciprocals again (the same
    bits: 1.0 / D[k] is one correctly rounded division)."""
    for k in range(n - 1):
        H[k, k + 1] = H[k, k]
    for k in range(n - 1, -1, -1):
        d = H[k, k]
        m = H[k, k + 1] if k < n - 1 else d  # the last has no descendants: d is M[k, k]
        if d <= PIVOT_TOL * m:
            return False
        r = 1.0 / d
        i = parent[k]
        while i >= 0:  # row k, unscaled, updates the ancestors' rows; then L[k, i]
            a = H[k, i] * r
            j = i
            while j >= 0:
                H[i, j] -= a * H[k, j]
                j = parent[j]
            H[k, i] = a
            i = parent[i]
    return True


@njit(cache=True)
def ltdl_solve(L, parent, n, x):
    """Solve (L^T D L) x = b in place (x holds b on entry; L and D from ltdl_factor)."""
    for i in range(n - 1, -1, -1):  # L^T y = b: leaves first
        j = parent[i]
        while j >= 0:
            x[j] -= L[i, j] * x[i]
            j = parent[j]
    for i in range(n):  # L x = D^-1 y: root first
        x[i] *= 1.0 / L[i, i]
        j = parent[i]
        while j >= 0:
            x[i] -= L[i, j] * x[j]
            j = parent[j]


@njit(cache=True)
def chol_factor(A, n):
    """Dense Cholesky A[:n, :n] = L L^T in place (lower triangle). False if not SPD."""
    for j in range(n):
        s = A[j, j]
        for k in range(j):
            s -= A[j, k] * A[j, k]
        if s <= 0.0:
            return False
        d = np.sqrt(s)
        A[j, j] = d
        for i in range(j + 1, n):
            s = A[i, j]
            for k in range(j):
                s -= A[i, k] * A[j, k]
            A[i, j] = s / d
    return True


@njit(cache=True)
def chol_solve(L, n, x):
    """Solve L L^T x = b in place."""
    for i in range(n):
        s = x[i]
        for k in range(i):
            s -= L[i, k] * x[k]
        x[i] = s / L[i, i]
    for i in range(n - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, n):
            s -= L[k, i] * x[k]
        x[i] = s / L[i, i]


@njit(cache=True)
def lu_factor(A, n, piv):
    """LU with partial pivoting of A[:n, :n] in place; False if singular."""
    for k in range(n):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, n):
            if abs(A[i, k]) > big:
                big = abs(A[i, k])
                p = i
        piv[k] = p
        if big == 0.0:
            return False
        if p != k:
            for j in range(n):
                A[k, j], A[p, j] = A[p, j], A[k, j]
        for i in range(k + 1, n):
            A[i, k] /= A[k, k]
            for j in range(k + 1, n):
                A[i, j] -= A[i, k] * A[k, j]
    return True


@njit(cache=True)
def lu_solve(LU, n, piv, x):
    """Solve A x = b in place with the factors of lu_factor."""
    for k in range(n):
        p = piv[k]
        if p != k:
            x[k], x[p] = x[p], x[k]
    for i in range(n):
        for k in range(i):
            x[i] -= LU[i, k] * x[k]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            x[i] -= LU[i, k] * x[k]
        x[i] /= LU[i, i]


def reduced_parent(parent, keep):
    """Parent array of the coordinates `keep` (sorted) after removing the others.

    A principal sub-matrix of a tree-sparse M is tree-sparse with the nearest kept
    ancestor as parent, so the LTDL factorisation still has no fill-in.
    """
    pos = {int(c): i for i, c in enumerate(keep)}
    out = np.full(len(keep), -1, dtype=np.int64)
    for i, c in enumerate(keep):
        a = parent[c]
        while a >= 0 and a not in pos:
            a = parent[a]
        out[i] = pos[a] if a >= 0 else -1
    return out
