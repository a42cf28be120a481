"""Straight-line symbolic code: a recorder of named intermediates, a printer, op counts.

Every non-trivial scalar built by the recursions is assigned to a fresh symbol at once
(Robotran's "one named scalar per component and per body"), so no expression ever
grows beyond a handful of terms. sympy prunes products with 0 and 1 as they are built.
"""
from __future__ import annotations

from bisect import insort

import sympy as sp
from sympy.core.basic import _args_sortkey

ZERO = sp.Integer(0)
ONE = sp.Integer(1)
NEG_ONE = sp.Integer(-1)
TWO = sp.Integer(2)


def is_trivial(expr) -> bool:
    """Symbols, numbers and negated symbols are used in place, never assigned."""
    if expr.is_Symbol or expr.is_Number:
        return True
    if expr.is_Mul and len(expr.args) == 2:
        a, b = expr.args
        return (a is NEG_ONE or (a.is_Float and a == -1)) and b.is_Symbol
    return False


class Recorder:
    """Ordered list of assignments ``symbol = expression`` with unique names."""

    def __init__(self):
        self.assignments: list[tuple[sp.Symbol, sp.Expr]] = []
        self._names: set[str] = set()
        self.inputs: dict[sp.Symbol, str] = {}  # symbol -> source text, e.g. "q[3]"
        self._by_source: dict[str, sp.Symbol] = {}
        # True: the joints' cos q and sin q are read from the argument ``trig`` (the
        # table of mbs.symbolic.kinematics.trig_table) instead of computed
        self.reads_trig = False

    def reserve(self, names, sources: dict):
        """Take `names` (not handed out again) and add `sources` (symbol -> text) as inputs."""
        self._names.update(names)
        self.inputs.update(sources)

    def _fresh(self, name: str) -> sp.Symbol:
        base, k = name, 1
        while name in self._names:
            k += 1
            name = f"{base}_{k}"
        self._names.add(name)
        return sp.Symbol(name, real=True)

    def input(self, name: str, source: str) -> sp.Symbol:
        """The symbol read from `source` (e.g. "q[3]", "cos(q[3])"), loaded where needed;
        one symbol per source, named `name` when first asked for."""
        sym = self._by_source.get(source)
        if sym is None:
            sym = self._by_source[source] = self._fresh(name)
            self.inputs[sym] = source
        return sym

    def __call__(self, expr, name: str):
        expr = sp.sympify(expr)
        if is_trivial(expr):
            return expr
        sym = self._fresh(name)
        self.assignments.append((sym, expr))
        return sym

    def vec(self, exprs, name: str, suffixes="xyz"):
        return [self(e, f"{name}_{s}") for e, s in zip(exprs, suffixes)]


# ---- arithmetic on sympy scalars and lists of them -------------------------------------
# Products with an exact 0 or 1 and sums with 0 are what sympy would prune: they are
# taken here without building the sympy expression (most entries of the rotation
# matrices and unit axes are 0 or 1). The results are the expressions sympy builds.
def _exact(x):
    return sp.Integer(x) if type(x) is int else x


def _product(e):
    """(coefficient, factors) of a symbol, of a sum, or of a product of distinct symbols
    and sums with a coefficient 1, -1 or a Float; None for anything else."""
    if e.is_Symbol or e.is_Add:
        return ONE, (e,)
    if e.is_Mul:
        args = e.args
        head = args[0]
        if head is NEG_ONE or head.is_Float:
            coeff, factors = head, args[1:]
        else:
            coeff, factors = ONE, args
        if all(x.is_Symbol or x.is_Add for x in factors):
            return coeff, factors
    return None


def _fast_product(a, b):
    """a * b for two such products without a common factor, built as sympy's
    Mul.flatten builds it (coefficient first, factors in sympy's canonical order: symbols
    by name); None otherwise (also when sympy would distribute a number over a sum).
    tests/mbs/test_mbs_expressions.py checks it against sympy."""
    pa, pb = _product(a), _product(b)
    if pa is None or pb is None:
        return None
    (ca, fa), (cb, fb) = pa, pb
    factors = fa + fb
    if len(set(factors)) != len(factors):
        return None
    coeff = cb if ca is ONE else ca if cb is ONE else ca * cb
    if all(f.is_Symbol for f in factors):
        factors = tuple(sorted(factors, key=_name))
    else:
        factors = tuple(sorted(factors, key=_args_sortkey))
    if coeff is ONE:
        return sp.Mul._from_args(factors, True)  # two factors or more
    if coeff.is_zero or len(factors) == 1:
        return None
    return sp.Mul._from_args((coeff,) + factors, True)


def _name(sym):
    return sym.name


def _terms(e):
    """The terms of a sum (e itself if not a sum) as {factors: term}; None if e has a
    constant term or a term that is not a product as _product sees it."""
    out = {}
    for t in (e.args if e.is_Add else (e,)):
        if t.is_Add:
            return None
        m = _product(t)
        if m is None:
            return None
        out[m[1]] = t
    return out


def _sum_of_distinct(a, b):
    """a + b for two sums of products (see _product) without a like term in common,
    built as sympy's Add.flatten builds it (terms in sympy's canonical order); None
    otherwise."""
    ta = _terms(a)
    if ta is None:
        return None
    tb = _terms(b)
    if tb is None or not ta.keys().isdisjoint(tb.keys()):
        return None
    if len(tb) == 1:    # one term into a sorted sum: a binary search
        terms = list(ta.values())
        insort(terms, b, key=_args_sortkey)
    elif len(ta) == 1:
        terms = list(tb.values())
        insort(terms, a, key=_args_sortkey)
    else:               # two sorted runs: one merge
        terms = sorted(list(ta.values()) + list(tb.values()), key=_args_sortkey)
    return sp.Add._from_args(terms, True)


def mul(a, b):
    """a * b."""
    a, b = _exact(a), _exact(b)
    if a is ZERO or b is ZERO:
        return ZERO
    if a is ONE:
        return b
    if b is ONE:
        return a
    if a.is_Symbol and b.is_Symbol:  # the most common product
        if a.name == b.name:
            return sp.Pow(a, TWO)
        return sp.Mul._from_args((a, b) if a.name < b.name else (b, a), True)
    fast = _fast_product(a, b)
    return a * b if fast is None else fast


def plus(a, b):
    """a + b."""
    if a is ZERO:
        return b
    if b is ZERO:
        return a
    fast = _sum_of_distinct(a, b)
    return a + b if fast is None else fast


def total(terms):
    """Sum of terms, left to right (sum(terms, 0)); three or more sums without a like
    term in common are sorted into one sum at once."""
    items = [t for t in terms if t is not ZERO]
    if len(items) > 2:
        collected = {}
        for t in items:
            tt = _terms(t)
            if tt is None or not collected.keys().isdisjoint(tt.keys()):
                break
            collected.update(tt)
        else:
            return sp.Add._from_args(sorted(collected.values(), key=_args_sortkey), True)
    out = ZERO
    for t in items:
        out = plus(out, t)
    return out


def minus(a, b):
    """a - b."""
    if b is ZERO:
        return a
    return plus(a, -b)


def cross(a, b):
    return [minus(mul(a[1], b[2]), mul(a[2], b[1])), minus(mul(a[2], b[0]), mul(a[0], b[2])),
            minus(mul(a[0], b[1]), mul(a[1], b[0]))]


def dot(a, b):
    return total(mul(x, y) for x, y in zip(a, b))


def add(*vs):
    return [total(c) for c in zip(*vs)]


def sub(a, b):
    return [minus(x, y) for x, y in zip(a, b)]


def scale(s, a):
    return [mul(s, x) for x in a]


def matvec(m, v):
    """m v."""
    return [total(mul(m[i][j], v[j]) for j in range(3)) for i in range(3)]


def mat_t_vec(m, v):
    """m^T v."""
    return [total(mul(m[j][i], v[j]) for j in range(3)) for i in range(3)]


def matmul(a, b):
    """a b of 3x3 nested lists."""
    return [[total(mul(a[i][k], b[k][j]) for k in range(3)) for j in range(3)] for i in range(3)]


def matmul_t(a, b, upper=False):
    """a b^T of 3x3 nested lists (upper: only the entries j >= i, others None)."""
    return [[total(mul(a[i][k], b[j][k]) for k in range(3)) if j >= i or not upper else None
             for j in range(3)] for i in range(3)]


# ---- printing ------------------------------------------------------------------------
def _num(x) -> str:
    return repr(float(x))


def to_code(expr) -> str:
    """Python/numba source text for one small expression."""
    if expr.is_Symbol:
        return expr.name
    if expr.is_Number:
        return _num(expr)
    if expr.is_Add:
        terms = list(expr.args)
        # numbers last, then print with explicit signs
        terms.sort(key=lambda t: 1 if t.is_Number else 0)
        out = ""
        for i, term in enumerate(terms):
            neg, body = _split_sign(term)
            if i == 0:
                out = ("-" if neg else "") + body
            else:
                out += (" - " if neg else " + ") + body
        return out
    if expr.is_Mul:
        neg, body = _split_sign(expr)
        return ("-" if neg else "") + body
    if expr.is_Pow:
        return _pow(expr)
    if isinstance(expr, sp.Function):
        # sqrt(x**2) of a real x comes back from sympy as Abs(x)
        name = {"Abs": "abs"}.get(type(expr).__name__, type(expr).__name__)
        return f"{name}({to_code(expr.args[0])})"
    raise TypeError(f"cannot print {expr!r}")


def _factor(f) -> str:
    text = to_code(f)
    if f.is_Add or (f.is_Number and float(f) < 0):
        return f"({text})"
    return text


def _coeff_factors(term):
    """(coefficient, factors) of a product: term.as_coeff_Mul() with the rest split by
    Mul.make_args, without building the rest."""
    args = term.args
    if args[0].is_Number:
        if len(args) == 2:
            rest = args[1]
            return args[0], (rest.args if rest.is_Mul else (rest,))
        return args[0], args[1:]
    return ONE, args


def _split_sign(term):
    """(negative?, text of |term|) for a product or atom."""
    if term.is_Number:
        v = float(term)
        return v < 0, _num(abs(v))
    if not term.is_Mul:
        return False, _factor(term) if term.is_Add else to_code(term)
    coeff, factors = _coeff_factors(term)
    if coeff is ONE or coeff is NEG_ONE:  # the common cases, without sympy comparisons
        neg, unit = coeff is NEG_ONE, True
    else:
        neg, unit = coeff < 0, abs(coeff) == 1
    parts = [] if unit else [_num(abs(coeff))]
    parts += [_factor(f) for f in factors]
    return neg, "*".join(parts)


def _pow(expr) -> str:
    base, exp = expr.args
    b = _factor(base)
    if exp.is_Integer and 1 < int(exp) <= 4:
        return "*".join([b] * int(exp))
    if exp == -1:
        return f"1.0/{b}"
    if exp == sp.Rational(1, 2):
        return f"sqrt({to_code(base)})"
    if exp == sp.Rational(-1, 2):
        return f"1.0/sqrt({to_code(base)})"
    return f"{b}**{_num(exp)}"


def free_symbols(expr) -> frozenset:
    """The symbols in expr (sympy's expr.free_symbols for the generator's expressions:
    numbers, symbols, sums, products, powers and functions of them), faster."""
    if expr.is_Symbol:
        return frozenset((expr,))
    out, stack = set(), list(expr.args)
    while stack:
        x = stack.pop()
        if x.is_Symbol:
            out.add(x)
        elif x.args:
            stack.extend(x.args)
    return frozenset(out)


# ---- operation counts ------------------------------------------------------------------
def count_ops(expr, counts: dict):
    """Add multiplications, additions and function calls of `expr` into `counts`."""
    if expr.is_Atom:
        return
    if expr.is_Add:
        counts["add"] += len(expr.args) - 1
    elif expr.is_Mul:
        coeff, factors = _coeff_factors(expr)
        n = len(factors)
        unit = coeff is ONE or coeff is NEG_ONE or abs(coeff) == 1
        counts["mul"] += n - 1 + (0 if unit else 1)
    elif expr.is_Pow:
        exp = expr.args[1]
        counts["mul"] += int(exp) - 1 if exp.is_Integer and exp > 0 else 1
    else:
        counts["call"] += 1
    for a in expr.args:
        count_ops(a, counts)
