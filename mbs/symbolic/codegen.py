"""Write recorded assignments as numba-compiled, allocation-free Python functions.

numba's compile time grows faster than linearly with the length of one function
(measured here: 500 lines 6 s, 3000 lines 88 s), so a long function is emitted as
several chunk functions of bounded size. Values that cross a chunk boundary are passed
as a tuple; array reads, sin and cos are re-read in each chunk that needs them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .expressions import Recorder, count_ops, free_symbols, to_code

CHUNK_LINES = 250


@dataclass
class Function:
    """One generated function: arguments, stores into output arrays, extra lines."""
    name: str
    args: list
    doc: str
    rec: Recorder
    stores: list = field(default_factory=list)    # (target text, expr)
    shapes: dict = field(default_factory=dict)    # argument name -> array shape
    zero: list = field(default_factory=list)      # outputs set to 0.0 before the stores
    mirror: str | None = None                     # square output: lower triangle copied up
    ops: dict = field(default_factory=dict)
    listing: tuple | None = None                  # (body, stores) Lines, see listing()

    def store(self, target: str, expr):
        expr = sp.sympify(expr)
        self.stores.append((target, expr))


def _prelude(fn: Function) -> list:
    return [f"{name}[{', '.join([':'] * len(fn.shapes[name]))}] = 0.0" for name in fn.zero]


def _postlude(fn: Function) -> list:
    if fn.mirror is None:
        return []
    a = fn.mirror
    return [f"for i in range({a}.shape[0]):",
            "    for j in range(i):",
            f"        {a}[j, i] = {a}[i, j]"]


@dataclass
class Line:
    """One statement of a generated function: ``target = expression``."""
    target: str            # a symbol name or an array element ("M[3, 2]")
    expr: sp.Expr
    text: str              # the expression printed (expressions.to_code)
    free: frozenset        # its free symbols
    symbol: sp.Symbol | None = None   # the assigned symbol (None for a store)


def _line(target, expr) -> Line:
    return Line(target, expr, to_code(expr), free_symbols(expr))


def listing(fn: Function):
    """(body, stores) of fn as Lines, computed once and kept on fn: body is the
    assignments reachable from the stores (dead code removed), in demand order.

    A depth-first walk from the stores places each assignment just before its first
    use, which keeps live ranges short: few values cross a chunk boundary.
    """
    if fn.listing is not None:
        return fn.listing
    defs = dict(fn.rec.assignments)
    rank = {sym: i for i, (sym, _) in enumerate(fn.rec.assignments)}
    free = {}

    def deps(sym):
        if sym not in free:
            free[sym] = free_symbols(defs[sym])
        return free[sym]

    stores = [_line(target, expr) for target, expr in fn.stores]
    done, order = set(), []
    for st in stores:
        stack = [(s, False) for s in sorted(st.free & defs.keys(), key=rank.get, reverse=True)]
        while stack:
            sym, expanded = stack.pop()
            if sym in done:
                continue
            if expanded:
                done.add(sym)
                order.append(sym)
                continue
            stack.append((sym, True))
            todo = [s for s in deps(sym) if s in defs and s not in done]
            stack += [(s, False) for s in sorted(todo, key=rank.get, reverse=True)]
    body = [Line(sym.name, defs[sym], to_code(defs[sym]), deps(sym), sym) for sym in order]
    fn.listing = (body, stores)
    return fn.listing


def emit(fn: Function, table: Function | None = None) -> str:
    """Source text of the function and its chunks.

    A function with a table argument (``table``'s output, e.g. ``trig``) is written as
    ``<name>_<table output>``, taking it, and ``<name>`` without it: a wrapper that fills
    a table with table's own lines (it allocates it: for calls on their own, the loop
    calls the first)."""
    rec = fn.rec
    body, stores = listing(fn)
    counts = {"mul": 0, "add": 0, "call": 0}
    for line in body:
        count_ops(line.expr, counts)
    for line in stores:
        count_ops(line.expr, counts)
    counts["call"] += sum(1 for s in _used_inputs(rec, body, stores) if "(" in rec.inputs[s])
    fn.ops = counts
    chunks = [body[i:i + CHUNK_LINES] for i in range(0, len(body), CHUNK_LINES)] or [[]]
    defined_in = {}
    for k, chunk in enumerate(chunks):
        for line in chunk:
            defined_in[line.target] = k
    stores_in = [[] for _ in chunks]
    for line in stores:
        ks = [defined_in[s.name] for s in line.free if s.name in defined_in]
        stores_in[max(ks) if ks else 0].append(line)
    used_in = [set() for _ in chunks]
    for k, chunk in enumerate(chunks):
        for line in chunk:
            used_in[k] |= line.free
        for line in stores_in[k]:
            used_in[k] |= line.free
    # liveness: a value crosses the boundaries from the chunk that defines it to the last
    # chunk that uses it
    last_use = {}
    for k, used in enumerate(used_in):
        for s in used:
            last_use[s.name] = k
    live_out = [[] for _ in chunks]
    for line in body:   # in body order
        for k in range(defined_in[line.target], last_use.get(line.target, -1)):
            live_out[k].append(line.symbol)
    args = ", ".join(fn.args)
    tabled = table is not None and fn is not table and table.args[-1] in fn.args
    core = f"{fn.name}_{table.args[-1]}" if tabled else fn.name
    lines = []
    names = []
    for k, chunk in enumerate(chunks):
        cname = f"_{fn.name}_{k + 1}"
        names.append(cname)
        live_in = live_out[k - 1] if k > 0 else []
        # pass through everything that is live after this chunk
        sig = args + (", live" if live_in else "")
        lines.append("@njit(cache=True)")
        lines.append(f"def {cname}({sig}):")
        if live_in:
            lines.append(f"    {_tuple_target(live_in)} = live")
        inputs = _used_inputs(rec, chunk, stores_in[k])
        for sym in inputs:
            lines.append(f"    {sym.name} = {rec.inputs[sym]}")
        for line in chunk:
            lines.append(f"    {line.target} = {line.text}")
        for line in stores_in[k]:
            lines.append(f"    {line.target} = {line.text}")
        if k < len(chunks) - 1 and live_out[k]:
            lines.append(f"    return {_tuple_value(live_out[k])}")
        elif not (chunk or stores_in[k] or inputs):
            lines.append("    pass")
        lines.append("")
        lines.append("")
    lines.append("@njit(cache=True)")
    lines.append(f"def {core}({args}):")
    lines.append(f'    """{fn.doc}')
    if tabled:
        lines += ["", f"    {_table_note(table)}"]
    lines.append("")
    lines.append(f"    Operations: {counts['mul']} multiplications, {counts['add']} additions, "
                 f"{counts['call']} function calls.")
    lines.append('    """')
    lines.extend("    " + line for line in _prelude(fn))
    for k, cname in enumerate(names):
        call = f"{cname}({args}" + (", live" if k > 0 and live_out[k - 1] else "") + ")"
        if k < len(names) - 1 and live_out[k]:
            lines.append(f"    live = {call}")
        else:
            lines.append(f"    {call}")
    lines.extend("    " + line for line in _postlude(fn))
    if tabled:
        lines += ["", ""] + _table_wrapper(fn, core, table)
    return "\n".join(lines) + "\n"


def straight_lines(fn: Function) -> list:
    """The statements of a short function in one piece: inputs, assignments, stores."""
    body, stores = listing(fn)
    inputs = _used_inputs(fn.rec, body, stores)
    return ([f"{sym.name} = {fn.rec.inputs[sym]}" for sym in inputs]
            + [f"{line.target} = {line.text}" for line in body + stores])


def _table_note(table: Function) -> str:
    out = table.args[-1]
    return f"{out}: {tuple(table.shapes[out])} table written by {table.name}({', '.join(table.args)})."


def _table_wrapper(fn: Function, core: str, table: Function) -> list:
    """``fn.name`` without the table argument: fills a new table (table's lines), calls
    the core function with it."""
    out = table.args[-1]
    shape = ", ".join(str(n) for n in table.shapes[out])
    public = [a for a in fn.args if a != out]
    return (["@njit(cache=True)", f"def {fn.name}({', '.join(public)}):",
             f'    """{fn.doc}', "",
             f"    Computes its table {out} ({table.name}); the simulation loop computes it once",
             f"    per evaluation and calls {core}.", '    """',
             f"    {out} = np.zeros(({shape}))"]
            + ["    " + line for line in straight_lines(table)]
            + [f"    {core}({', '.join(fn.args)})"])


def _used_inputs(rec, chunk, stores):
    used = set()
    for line in chunk:
        used |= line.free
    for line in stores:
        used |= line.free
    return sorted((s for s in used if s in rec.inputs), key=lambda s: s.name)


def _tuple_target(syms):
    names = ", ".join(s.name for s in syms)
    return names + ("," if len(syms) == 1 else "")


def _tuple_value(syms):
    return "(" + _tuple_target(syms) + ")"
