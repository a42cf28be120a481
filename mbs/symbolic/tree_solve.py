"""The tree LTDL factorisation and solve of one model, written out as straight-line code.

:func:`mbs.linalg.ltdl_factor` and :func:`mbs.linalg.ltdl_solve` (Featherstone, "Efficient
factorization of the joint-space inertia matrix for branched kinematic trees", IJRR
2005: the LTDL factorisation M = L^T D L and the back-substitutions with L^T and L) walk
the parent array with data-dependent loops. The parent array of a generated model is
fixed, so the same operations can be listed once at generation: :func:`program` runs
those loops over the parent array and records each floating-point operation in the
order the loops perform it. The listing is written as Python source (the ``jit=False``
path and the reference, :func:`python_source`) and as one LLVM kernel
(:func:`kernel_ir`). Every array element goes through the same operations with the same
operands in the same order (each pivot's reciprocal 1 / D[k] taken once, the scalings
multiplications by it, as in the loops), so the results are bit-identical to the
loops'; only their loop and branch overhead is gone.

The generated function is ``tree_solve(M, x)``: M (nq, nq) holds the mass matrix (only
its lower triangle's tree entries are read) and becomes its factors in place (L below
the diagonal, unit diagonal implied; D on the diagonal; the strictly upper triangle is
scratch: M[k, k + 1] keeps the diagonal entry pivot k started from); x holds the
right-hand side b and becomes the solution of M x = b. It returns False, as ltdl_factor
does, at the first pivot at most mbs.linalg.PIVOT_TOL times its starting diagonal entry
(NaN passes the test, as there), with x unchanged and M not to be used (the LLVM kernel
leaves it unchanged, the Python source and the loops partly factorised).
"""
from __future__ import annotations

import struct
from functools import lru_cache

from mbs.linalg import PIVOT_TOL

NAME = "tree_solve"
ARGS = ["M", "x"]
DOC = ("Solve M x = b by the tree LTDL factorisation: M (nq, nq) becomes its factors in place\n"
       "    (M = L^T D L, leaf first, no fill-in: Featherstone 2005; its upper triangle is scratch),\n"
       f"    x (nq) goes from b to x. Returns False at the first pivot at most {PIVOT_TOL!r} times\n"
       "    its starting diagonal entry (x unchanged, M not to be used), else True. The\n"
       "    operations of mbs.linalg.ltdl_factor and ltdl_solve for this model's parent array,\n"
       "    in their order: the same bits.")
#: operations per function of the Python source (numba's compile time grows faster than
#: linearly with a function's length, see mbs.symbolic.codegen). Written on local
#: variables, the CoMan's 1,863 operations compile in about 40 s with numba (the
#: MBS_BACKEND=numba path; 120 s written on array elements), the LLVM kernel in 1 s.
CHUNK_OPS = 250


def _ancestors(parent, k):
    out = []
    i = parent[k]
    while i >= 0:
        out.append(i)
        i = parent[i]
    return out


def units(parent) -> tuple:
    """The operations of ltdl_factor followed by ltdl_solve on this parent array, in
    order, in units that stay together in one chunk of the Python source (a pivot's test
    and reciprocal; one ancestor's update, whose scaled entry is a temporary; each
    operation of the solve).

    Each operation is a tuple whose operands are elements ``("M", i, j)``, ``("x", i)``
    or temporaries ``("r", k)`` (1 / D[k]) and ``("a", k, i)`` (L[k, i] before it is
    stored): ``("check", a, m)`` (return False if a <= PIVOT_TOL * m, m the M[k, k] the
    pivot started from, kept at M[k, k + 1] by the first ``copy`` operations, as in
    ltdl_factor), ``("recip", d, a)`` (d = 1.0 / a), ``("mul", d, a, b)`` (d = a * b),
    ``("fms", d, a, b, c)`` (d = a - b * c), ``("copy", d, a)`` (d = a).

    Tuples of tuples, kept for the last parent array: the generator asks for one
    model's three times (its Python source, its kernel, its operation counts), and a
    100-body chain's 187 k operations take 0.3 s to list.
    """
    return _units(tuple(int(p) for p in parent))


@lru_cache(maxsize=1)
def _units(parent: tuple) -> tuple:
    n = len(parent)
    for k, p in enumerate(parent):
        if not -1 <= p < k:
            raise ValueError(f"parent[{k}] = {p}: a parent coordinate must come before its child")
    out = [[("copy", ("M", k, k + 1), ("M", k, k))] for k in range(n - 1)]
    for k in range(n - 1, -1, -1):  # ltdl_factor
        kk, r = ("M", k, k), ("r", k)
        start = ("M", k, k + 1) if k < n - 1 else kk
        out.append([("check", kk, start), ("recip", r, kk)])
        for i in _ancestors(parent, k):
            a = ("a", k, i)
            unit = [("mul", a, ("M", k, i), r)]
            for j in [i] + _ancestors(parent, i):
                unit.append(("fms", ("M", i, j), ("M", i, j), a, ("M", k, j)))
            out.append(unit + [("copy", ("M", k, i), a)])
    for i in range(n - 1, -1, -1):  # ltdl_solve: L^T y = b, leaves first
        for j in _ancestors(parent, i):
            out.append([("fms", ("x", j), ("x", j), ("M", i, j), ("x", i))])
    for i in range(n):  # L x = D^-1 y, root first
        out.append([("mul", ("x", i), ("x", i), ("r", i))])
        for j in _ancestors(parent, i):
            out.append([("fms", ("x", i), ("x", i), ("M", i, j), ("x", j))])
    return tuple(tuple(unit) for unit in out)


def program(parent) -> list:
    """The operations of :func:`units`, one list."""
    return [op for unit in units(parent) for op in unit]


def operation_counts(ops) -> dict:
    """Multiplications, additions (subtractions), divisions and calls of a program."""
    counts = {"mul": 0, "add": 0, "div": 0, "call": 0}
    for op in ops:
        if op[0] == "fms":
            counts["mul"] += 1
            counts["add"] += 1
        elif op[0] == "mul":
            counts["mul"] += 1
        elif op[0] == "recip":
            counts["div"] += 1
    return counts


def _temporary(e) -> bool:
    """A value of the program that is no array element (r: 1 / D[k]; a: L[k, i] before
    it is stored)."""
    return e[0] in ("r", "a")


@lru_cache(maxsize=None)
def _local(e) -> str:
    """The name of element or temporary e as a local variable of the Python source and as
    an SSA label of the kernel (``M_3_1`` for M[3, 1]); cached: a chain's program names
    each element thousands of times."""
    return "_".join([e[0]] + [str(i) for i in e[1:]])


@lru_cache(maxsize=None)
def _element(e) -> str:
    return f"{e[0]}[{', '.join(str(i) for i in e[1:])}]"


def _chunk_lines(chunk) -> list:
    """The statements of one chunk function: its operations on local variables, each
    element read where first used and written back once at the end (numba compiles
    scalar statements much faster than array-element ones); a failed pivot test
    returns before any write-back. A reciprocal 1 / D[k] computed in an earlier chunk
    is taken again from D[k] (final once its pivot is tested: the same bits); the
    temporaries a never leave their unit, hence their chunk."""
    lines, loaded, changed = [], set(), {}

    def read(e):
        if e not in loaded:
            loaded.add(e)
            if e[0] == "r":
                lines.append(f"{_local(e)} = 1.0 / {read(('M', e[1], e[1]))}")
            else:
                lines.append(f"{_local(e)} = {_element(e)}")
        return _local(e)

    used = {e for op in chunk for e in op[2:]}  # the values the chunk's operations read
    for op in chunk:
        kind = op[0]
        if kind == "check":
            lines += [f"if {read(op[1])} <= {PIVOT_TOL!r} * {read(op[2])}:", "    return False"]
            continue
        if kind == "recip":
            if op[1] not in used:  # read in later chunks alone: each takes it again there
                continue
            text = f"1.0 / {read(op[2])}"
        elif kind == "mul":
            text = f"{read(op[2])} * {read(op[3])}"
        elif kind == "copy":
            text = read(op[2])
        else:
            text = f"{read(op[2])} - {read(op[3])} * {read(op[4])}"
        loaded.add(op[1])
        if not _temporary(op[1]):
            changed[op[1]] = True
        lines.append(f"{_local(op[1])} = {text}")
    lines += [f"{_element(e)} = {_local(e)}" for e in changed]
    return lines


def _chunks(parent_units) -> list:
    """Units (:func:`units`) packed in order into chunks of about CHUNK_OPS operations."""
    chunks, current = [], []
    for unit in parent_units:
        if current and len(current) + len(unit) > CHUNK_OPS:
            chunks.append(current)
            current = []
        current.extend(unit)
    return chunks + [current] if current or not chunks else chunks


def python_source(parent) -> str:
    """Source text of tree_solve (and its chunk functions) for this parent array."""
    counts = operation_counts(program(parent))
    chunks = _chunks(units(parent))
    args = ", ".join(ARGS)
    lines = []
    for k, chunk in enumerate(chunks):
        lines += ["@njit(cache=True)", f"def _{NAME}_{k + 1}({args}):"]
        lines += ["    " + line for line in _chunk_lines(chunk)]
        lines += ["    return True", "", ""]
    lines += ["@njit(cache=True)", f"def {NAME}({args}):", f'    """{DOC}', "",
              f"    Operations: {counts['mul']} multiplications, {counts['add']} additions, "
              f"{counts['div']} divisions.", '    """']
    for k in range(len(chunks)):
        lines += [f"    if not _{NAME}_{k + 1}({args}):", "        return False"]
    lines.append("    return True")
    return "\n".join(lines) + "\n"


#: PIVOT_TOL as an LLVM IR double literal (its bits in hexadecimal)
_TOL_IR = "0x%016X" % struct.unpack("<Q", struct.pack("<d", PIVOT_TOL))[0]


def kernel_ir(parent, symbol: str) -> str:
    """LLVM IR text of the kernel ``i1 @symbol(double* M, double* x)`` (no target triple:
    set when loaded, mbs.kernels): the program's operations on SSA values, each element
    loaded once, where first used, and each result stored once, at the end (storing
    every intermediate value took 10 to 20 % longer); a pivot test branches to
    ``ret i1 0``, so a failed factorisation leaves M and x unchanged (the Python source
    and the loops leave M partly factorised: M is not to be used then, x is unchanged
    in all three). As in mbs.symbolic.llvm_writer, no fast-math flags: fsub, fmul and
    fdiv round as numba's code does. The temporaries (r, a) are SSA values alone."""
    n = len(parent)
    ops = program(parent)
    shapes = {"M": (n, n), "x": (n,)}
    body = []
    pointers, values, versions = {}, {}, {}
    count = [0]

    def flat(e):
        if e[0] == "M":
            return e[1] * shapes["M"][1] + e[2]
        return e[1]

    def pointer(e):
        if e not in pointers:
            pointers[e] = f'%"p{_local(e)}"'
            body.append(f"  {pointers[e]} = getelementptr inbounds double, double* %\"{e[0]}\", "
                        f"i64 {flat(e)}")
        return pointers[e]

    def value(e):
        if e not in values:
            values[e] = f'%"{_local(e)}"'
            body.append(f"  {values[e]} = load double, double* {pointer(e)}")
        return values[e]

    def assign(e, text):
        versions[e] = versions.get(e, 0) + 1
        reg = f'%"{_local(e)}.{versions[e]}"'
        body.append(f"  {reg} = {text}")
        values[e] = reg

    for op in ops:
        kind = op[0]
        if kind == "check":
            count[0] += 1
            test = f'%"bad{count[0]}"'
            bound = f'%"bound{count[0]}"'
            body.append(f"  {bound} = fmul double {_TOL_IR}, {value(op[2])}")
            body.append(f"  {test} = fcmp ole double {value(op[1])}, {bound}")
            body.append(f'  br i1 {test}, label %"fail", label %"pivot{count[0]}"')
            body.append(f'pivot{count[0]}:')
        elif kind == "recip":
            assign(op[1], f"fdiv double 1.0, {value(op[2])}")
        elif kind == "mul":
            assign(op[1], f"fmul double {value(op[2])}, {value(op[3])}")
        elif kind == "copy":
            versions[op[1]] = versions.get(op[1], 0) + 1
            values[op[1]] = value(op[2])
        else:
            a, b, c = value(op[2]), value(op[3]), value(op[4])
            prod = f'%"t{len(body)}"'
            body.append(f"  {prod} = fmul double {b}, {c}")
            assign(op[1], f"fsub double {a}, {prod}")
    # every result stored once, after the last pivot test: an early return stores nothing
    body += [f"  store double {values[e]}, double* {pointer(e)}" for e in versions
             if not _temporary(e)]
    args = ", ".join(f'double* noalias %"{a}"' for a in ARGS)
    out = [f'; ModuleID = "{symbol}"', 'target triple = "unknown-unknown-unknown"',
           'target datalayout = ""', "",
           f'define i1 @"{symbol}"({args}) noinline nounwind', "{", "entry:"]
    out += body
    out += ["  ret i1 1", "fail:", "  ret i1 0", "}"]
    return "\n".join(out) + "\n"
