"""The generator's arithmetic shortcuts (mbs.symbolic.expressions: mul, plus, minus,
total) build exactly the expression sympy builds: same value, same arguments in the same
order (the generated text depends on it), on random monomials and sums of them."""
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from mbs.symbolic.expressions import free_symbols, minus, mul, plus, total

NAMES = ["a", "b", "B", "x2", "x10", "x_1", "x__1", "q_LHip", "C_q", "S_q", "_b", "z9"]
SYMS = [sp.Symbol(n, real=True) for n in NAMES]
COEFFS = [sp.Integer(1), sp.Integer(-1), sp.Integer(0), sp.Integer(2), sp.Float(0.5, 17),
          sp.Float(-1.0, 17), sp.Float(1.0, 17), sp.Float(0.1234567890123456789, 17),
          sp.Float(-3.75e-3, 17)]


@st.composite
def monomials(draw):
    syms = draw(st.lists(st.sampled_from(SYMS), min_size=0, max_size=3))
    out = draw(st.sampled_from(COEFFS))
    for s in syms:
        out = out * s
    return out


@st.composite
def sums(draw):
    return sp.Add(*draw(st.lists(monomials(), min_size=1, max_size=4)))


@st.composite
def expressions(draw):
    """Numbers, monomials, sums of monomials, products with sums and sums of those, and
    now and then a power (the cases the shortcuts hand back to sympy)."""
    out = draw(sums())
    kind = draw(st.integers(0, 9))
    if kind == 0:
        out = out * draw(st.sampled_from(SYMS))
    elif kind == 1:
        out = draw(st.sampled_from(SYMS)) ** 2 + out
    elif kind == 2:
        out = draw(monomials()) * out
    elif kind == 3:
        out = out + draw(monomials()) * draw(sums())
    elif kind == 4:
        out = draw(sums()) * out * draw(st.sampled_from(SYMS))
    return out


def same(fast, slow):
    assert fast == slow
    assert sp.srepr(fast) == sp.srepr(slow)  # arguments and their order


@settings(max_examples=600, deadline=None)
@given(expressions(), expressions(), st.lists(st.one_of(monomials(), expressions()),
                                              min_size=1, max_size=5))
def test_shortcuts_build_what_sympy_builds(a, b, more):
    same(mul(a, b), a * b)
    same(plus(a, b), a + b)
    same(minus(a, b), a - b)
    same(total([a, b, a]), a + b + a)
    same(total([a, b] + more), sum([a, b] + more, sp.Integer(0)))
    same(total(more), sum(more, sp.Integer(0)))


def test_python_integers():
    x = SYMS[0]
    same(mul(2, x), 2 * x)
    same(mul(x, 0), sp.Integer(0))
    same(mul(1, x), x)


@settings(max_examples=200, deadline=None)
@given(expressions(), expressions())
def test_free_symbols_are_sympys(a, b):
    for e in (a, b, a * b, sp.sqrt(a * a + b), sp.cos(a) + sp.Abs(b), a ** sp.Float(2.5)):
        assert free_symbols(e) == e.free_symbols
