"""Small allocation-free linear algebra for the compiled loop (numba).

The joint-space mass matrix of a tree has the branch-induced sparsity pattern: entry
(i, j) is structurally non-zero only when one coordinate is an ancestor of the other.
Factorising M = L^T L leaf-first along the parent array has no fill-in (Featherstone,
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


@njit(cache=True)
def ltl_factor(H, parent, n):
    """In place, H[:n, :n] -> L with H = L^T L (L lower triangular, tree sparsity).

    parent[i] is the parent coordinate of i (-1 at a root), parent[i] < i.
    Returns False if H is not positive definite.
    """
    for k in range(n - 1, -1, -1):
        if H[k, k] <= 0.0:
            return False
        H[k, k] = np.sqrt(H[k, k])
        i = parent[k]
        while i >= 0:
            H[k, i] /= H[k, k]
            i = parent[i]
        i = parent[k]
        while i >= 0:
            j = i
            while j >= 0:
                H[i, j] -= H[k, i] * H[k, j]
                j = parent[j]
            i = parent[i]
    return True


@njit(cache=True)
def ltl_solve(L, parent, n, x):
    """Solve (L^T L) x = b in place (x holds b on entry)."""
    # L^T y = b: L^T is upper triangular; process leaves first
    for i in range(n - 1, -1, -1):
        x[i] /= L[i, i]
        j = parent[i]
        while j >= 0:
            x[j] -= L[i, j] * x[i]
            j = parent[j]
    # L x = y
    for i in range(n):
        j = parent[i]
        while j >= 0:
            x[i] -= L[i, j] * x[j]
            j = parent[j]
        x[i] /= L[i, i]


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
    ancestor as parent, so the LTL factorisation still has no fill-in.
    """
    pos = {int(c): i for i, c in enumerate(keep)}
    out = np.full(len(keep), -1, dtype=np.int64)
    for i, c in enumerate(keep):
        a = parent[c]
        while a >= 0 and a not in pos:
            a = parent[a]
        out[i] = pos[a] if a >= 0 else -1
    return out
