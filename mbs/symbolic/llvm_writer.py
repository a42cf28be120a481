"""Write a recorded function as LLVM IR: one straight-line kernel, no chunks (a very long
one as parts of bounded length called in order: mbs.symbolic.ir_parts).

numba's front end (type inference and lowering of Python bytecode) is most of the
compile time of the long generated functions, and it grows faster than linearly with
their length; LLVM alone compiles the same straight-line code in a fraction of it. The
kernel here is the same computation as the Python text written by
:mod:`mbs.symbolic.codegen`, operation for operation: every expression is printed by the
same printer (:func:`~mbs.symbolic.expressions.to_code`) and its Python syntax tree is
translated node by node, so the evaluation order (left to right, as CPython and numba
evaluate it) and the rounding of every step are those of the numba code. Like numba
without ``fastmath``, no instruction carries a fast-math flag: LLVM may not reassociate
or contract (no fused multiply-add), and the results are bit-identical.

The mapping follows what numba 0.68 emits for float64 (numba/cpython/numbers.py and
mathimpl.py): ``+ - * /`` are ``fadd fsub fmul fdiv``, unary minus is ``fsub -0.0, x``,
``sin cos`` are ``llvm.sin``/``llvm.cos``, ``abs`` is ``llvm.fabs``, ``x**y`` is
``llvm.pow``; ``sqrt`` (numba: the C library's correctly rounded ``sqrt``) is the
equally correctly rounded ``llvm.sqrt``. One difference: numba raises
ZeroDivisionError on a division by zero, the kernel gives IEEE inf/nan.

The kernel's signature is ``void @symbol(double* a1, ..., double* an)``: the data
pointers of the function's arrays in argument order, C-contiguous, of the shapes given
(checked by the caller, :mod:`mbs.kernels`). Array elements are loaded and stored at
constant offsets; inputs are loaded once, where first used.
"""
from __future__ import annotations

import ast
import itertools
import math

from llvmlite import ir

from . import ir_parts
from .codegen import Function, listing

WRITER_VERSION = 1
DOUBLE = ir.DoubleType()

_CALLS = {"sin": "llvm.sin", "cos": "llvm.cos", "sqrt": "llvm.sqrt", "abs": "llvm.fabs"}
_BINARY = {ast.Add: "fadd", ast.Sub: "fsub", ast.Mult: "fmul", ast.Div: "fdiv"}
_PARSE_BATCH = 64  # statements per ast.parse


def _flat_index(shape, index, where):
    if len(index) != len(shape) or any(not 0 <= i < n for i, n in zip(index, shape)):
        raise ValueError(f"{where}: index {tuple(index)} outside shape {tuple(shape)}")
    flat = 0
    for i, n in zip(index, shape):
        flat = flat * n + i
    return flat


def _subscript(node, where):
    """(array name, constant index tuple) of ``a[i, j]``."""
    if not (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)):
        raise ValueError(f"{where}: expected an array element, got {ast.unparse(node)}")
    sl = node.slice
    items = sl.elts if isinstance(sl, ast.Tuple) else [sl]
    if not all(isinstance(e, ast.Constant) and isinstance(e.value, int) for e in items):
        raise ValueError(f"{where}: non-constant index in {ast.unparse(node)}")
    return node.value.id, [e.value for e in items]


class _Register:
    """An SSA value of the kernel: its name is final before any instruction uses it."""
    __slots__ = ("name",)

    def __init__(self, name):
        self.name = name

    @property
    def ref(self):
        return f'%"{self.name}"'


class _Constant:
    __slots__ = ("ref",)

    def __init__(self, value: float):
        self.ref = DOUBLE.format_constant(value)


class _Names:
    """The function's name scope, as llvmlite.ir keeps it: every instruction takes the
    next ".N" when created; a name asked for twice gets a ".k" suffix."""

    def __init__(self, first: int):
        self.used = set()
        self.suffix = {}
        self.count = first

    def unnamed(self) -> str:
        self.count += 1
        return f".{self.count}"   # no other name starts with a dot

    def register(self, name) -> str:
        base = name
        while name in self.used:
            self.suffix[base] = k = self.suffix.get(base, 0) + 1
            name = f"{base}.{k}"
        self.used.add(name)
        return name


class _Kernel:
    """Builder state of one kernel: argument registers, named SSA values, the lines.

    The IR text is written directly, in the form llvmlite.ir prints a module built with
    its IRBuilder (same value numbering and names), much faster than building the
    llvmlite objects; llvmlite.binding parses and compiles it at load (mbs.kernels)."""

    def __init__(self, fn: Function, symbol: str):
        self.fn = fn
        self.symbol = symbol
        self.names = _Names(len(fn.args) + 1)   # llvmlite numbers the arguments first
        self.pointers = {}
        for name in fn.args:
            self.pointers[name] = _Register(self.names.register(name))
        self.lines = []        # [result register or None, instruction text]
        self.intrinsics = {}   # name -> declaration, in order of first use
        self.values = {}       # symbol name -> SSA value
        self.inputs = {s.name: src for s, src in fn.rec.inputs.items()}
        self.named = set()

    def instruction(self, text, result=True):
        """Append an instruction (its result register, unnamed for now, or None)."""
        number = self.names.unnamed()
        reg = _Register(number) if result else None
        self.lines.append([reg, text])
        return reg

    def name(self, value, name):
        """Give a new instruction the Python code's name (readable IR)."""
        if isinstance(value, _Register) and id(value) not in self.named:
            value.name = self.names.register(name)
            self.named.add(id(value))

    def intrinsic(self, name, args):
        """Declare an intrinsic once; return its reference."""
        if name not in self.intrinsics:
            params = ", ".join(f'{a} %".{i + 1}"' for i, a in enumerate(args))
            ret = "void" if name.startswith("llvm.memset") else "double"
            self.intrinsics[name] = f'declare {ret} @"{name}"({params})'
        return f'@"{name}"'

    def element(self, name, index):
        """Pointer to element `index` of argument array `name`."""
        shape = self.fn.shapes[name]
        flat = _flat_index(shape, index, f"{self.fn.name}: {name}")
        ptr = self.pointers[name].ref
        return self.instruction(f"getelementptr inbounds double, double* {ptr}, i64 {flat}")

    def call(self, intrinsic, args):
        f = self.intrinsic(intrinsic, ["double"] * len(args))
        return self.instruction(f"call double {f}(" + ", ".join(f"double {a.ref}" for a in args) + ")")

    def value(self, node):
        """SSA value of one node of a printed expression (Python syntax tree)."""
        kind = type(node)
        if kind is ast.BinOp:
            op = type(node.op)
            lhs, rhs = self.value(node.left), self.value(node.right)
            if op in _BINARY:
                return self.instruction(f"{_BINARY[op]} double {lhs.ref}, {rhs.ref}")
            if op is ast.Pow:
                return self.call("llvm.pow.f64", [lhs, rhs])
        elif kind is ast.Name:
            if node.id not in self.values:
                if node.id not in self.inputs:
                    raise ValueError(f"{self.fn.name}: {node.id} used before it is assigned")
                src = ast.parse(self.inputs[node.id], mode="eval").body
                self.values[node.id] = self.value(src)
                self.name(self.values[node.id], node.id)
            return self.values[node.id]
        elif kind is ast.Constant:
            return _constant(float(node.value))
        elif kind is ast.UnaryOp and type(node.op) is ast.USub:
            # CPython folds a negated literal into one constant; numba sees the constant
            if type(node.operand) is ast.Constant:
                return _constant(-float(node.operand.value))
            operand = self.value(node.operand)
            return self.instruction(f"fsub double {_NEG_ZERO.ref}, {operand.ref}")
        elif kind is ast.Subscript:
            ptr = self.element(*_subscript(node, self.fn.name))
            return self.instruction(f"load double, double* {ptr.ref}")
        elif (kind is ast.Call and type(node.func) is ast.Name and node.func.id in _CALLS
              and len(node.args) == 1):
            return self.call(_CALLS[node.func.id] + ".f64", [self.value(node.args[0])])
        raise ValueError(f"{self.fn.name}: cannot translate {ast.unparse(node)}")

    def zero_fill(self, name):
        """memset(0) of a whole output array: the bytes of +0.0 are all zero."""
        n = math.prod(self.fn.shapes[name])
        if n == 0:
            return
        memset = self.intrinsic("llvm.memset.p0i8.i64", ["i8*", "i8", "i64", "i1"])
        dst = self.instruction(f"bitcast double* {self.pointers[name].ref} to i8*")
        self.instruction(f"call void {memset}(i8* {dst.ref}, i8 0, i64 {8 * n}, i1 0)",
                         result=False)

    def store(self, value, name, index):
        ptr = self.element(name, index)
        self.instruction(f"store double {value.ref}, double* {ptr.ref}", result=False)

    def text(self) -> str:
        """The module's IR text: one function, or, for more than ir_parts.PART_LINES
        instructions, the function calling its parts (:func:`mbs.symbolic.ir_parts.parts`)."""
        args = ", ".join(f"double* noalias {self.pointers[a].ref}" for a in self.fn.args)
        out = [f'; ModuleID = "{self.symbol}"', 'target triple = "unknown-unknown-unknown"',
               'target datalayout = ""', ""]
        body = [f"  {reg.ref} = {text}" if reg is not None else f"  {text}"
                for reg, text in self.lines]
        if len(body) <= ir_parts.PART_LINES:
            out += [f'define void @"{self.symbol}"({args}) noinline nounwind', "{", "entry:"]
            out += body + ["}"]
        else:  # body[-1] is the ret void
            out += ir_parts.parts(self.symbol, args, [self.pointers[a].ref for a in self.fn.args],
                                  body[:-1], ir_parts.PART_SIZE)
        for decl in self.intrinsics.values():
            out += ["", decl]
        return "\n".join(out) + "\n"


#: Output arrays of at most this many elements that the kernel sets to zero before its
#: stores (Function.zero: M, JZ, Jh) get a store of 0.0 in each element no other store
#: writes, instead of a memset of the whole array before the stores. The CoMan's
#: 29 x 29 M (6,728 bytes, above glibc's `rep stosb` threshold): its kernel took 30 and
#: 54 ns less a call (medians of 60 interleaved pairs in one process, 2026-12-21, of
#: about 1.25 us; 376 stores of 0.0 replace the memset), the values the same. Larger
#: arrays (the sensors' Jacobians J) keep the memset.
ZERO_STORES_MAX = 1024

_CONSTANTS = {}


def _constant(value: float) -> _Constant:
    key = value.hex()  # one key per bit pattern (-0.0 apart from 0.0)
    if key not in _CONSTANTS:
        _CONSTANTS[key] = _Constant(value)
    return _CONSTANTS[key]


_NEG_ZERO = _Constant(-0.0)


def kernel_ir(fn: Function, symbol: str) -> str:
    """LLVM IR text (no target triple: set when loaded) of the kernel `symbol` for `fn`.

    fn.shapes must give the shape of every argument array.
    """
    k = _Kernel(fn, symbol)
    stored_zeros = [a for a in fn.zero if math.prod(fn.shapes[a]) <= ZERO_STORES_MAX]
    for name in fn.zero:
        if name not in stored_zeros:
            k.zero_fill(name)
    body, stores = listing(fn)
    # statements parsed in batches (as the Python writer prints them): much faster than
    # one parse per expression, and than one parse of a very long text
    text = [f"{line.target} = {line.text}" for line in body + stores]
    parsed = [stmt for i in range(0, len(text), _PARSE_BATCH)
              for stmt in ast.parse("\n".join(text[i:i + _PARSE_BATCH])).body]
    for line, stmt in zip(body, parsed):
        value = k.value(stmt.value)
        k.values[line.target] = value
        k.name(value, line.target)
    final = {}  # (array, index) -> value: the last store wins, as in the Python code
    for stmt in parsed[len(body):]:
        name, index = _subscript(stmt.targets[0], fn.name)
        final[(name, tuple(index))] = k.value(stmt.value)
    zero = _constant(0.0)
    if fn.mirror is not None:  # M[j, i] = M[i, j] for j < i, after all stores
        a = fn.mirror
        n = fn.shapes[a][0]
        for i in range(n):
            for j in range(i):
                if (a, (i, j)) in final:
                    final[(a, (j, i))] = final[(a, (i, j))]
                elif (a, (j, i)) in final:
                    final[(a, (j, i))] = zero  # the lower element is still zero
    for name in stored_zeros:  # the elements no store writes: a zero each, no memset
        for index in itertools.product(*map(range, fn.shapes[name])):
            final.setdefault((name, index), zero)
    for (name, index), value in final.items():
        k.store(value, name, list(index))
    k.instruction("ret void", result=False)
    return k.text()
