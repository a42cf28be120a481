"""Write a recorded function as LLVM IR: one straight-line kernel, no chunks.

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
import math

from llvmlite import ir

from .codegen import Function, listing

WRITER_VERSION = 1
DOUBLE = ir.DoubleType()
DOUBLE_PTR = ir.PointerType(DOUBLE)
I64 = ir.IntType(64)

_CALLS = {"sin": "llvm.sin", "cos": "llvm.cos", "sqrt": "llvm.sqrt", "abs": "llvm.fabs"}
_BINARY = {ast.Add: "fadd", ast.Sub: "fsub", ast.Mult: "fmul", ast.Div: "fdiv"}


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


class _Kernel:
    """Builder state of one kernel: argument pointers, named SSA values, the IR builder."""

    def __init__(self, fn: Function, symbol: str):
        self.fn = fn
        self.module = ir.Module(name=symbol)
        fnty = ir.FunctionType(ir.VoidType(), [DOUBLE_PTR] * len(fn.args))
        self.func = ir.Function(self.module, fnty, name=symbol)
        self.func.attributes.add("nounwind")
        self.func.attributes.add("noinline")  # one call from every caller, compiled once
        self.pointers = {}
        for arg, name in zip(self.func.args, fn.args):
            arg.name = name
            arg.add_attribute("noalias")  # distinct arrays (inputs may share: only read)
            self.pointers[name] = arg
        self.builder = ir.IRBuilder(self.func.append_basic_block("entry"))
        self.values = {}                                        # symbol name -> SSA value
        self.inputs = {s.name: src for s, src in fn.rec.inputs.items()}
        self.named = set()

    def name(self, value, name):
        """Give a new instruction the Python code's name (readable IR)."""
        if isinstance(value, ir.Instruction) and id(value) not in self.named:
            value.name = name
            self.named.add(id(value))

    def element(self, name, index):
        """Pointer to element `index` of argument array `name`."""
        shape = self.fn.shapes[name]
        flat = _flat_index(shape, index, f"{self.fn.name}: {name}")
        return self.builder.gep(self.pointers[name], [ir.Constant(I64, flat)], inbounds=True)

    def value(self, node):
        """SSA value of one node of a printed expression (Python syntax tree)."""
        b = self.builder
        if isinstance(node, ast.Constant):
            return ir.Constant(DOUBLE, float(node.value))
        if isinstance(node, ast.Name):
            if node.id not in self.values:
                if node.id not in self.inputs:
                    raise ValueError(f"{self.fn.name}: {node.id} used before it is assigned")
                src = ast.parse(self.inputs[node.id], mode="eval").body
                self.values[node.id] = self.value(src)
                self.name(self.values[node.id], node.id)
            return self.values[node.id]
        if isinstance(node, ast.Subscript):
            return b.load(self.element(*_subscript(node, self.fn.name)))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            # CPython folds a negated literal into one constant; numba sees the constant
            if isinstance(node.operand, ast.Constant):
                return ir.Constant(DOUBLE, -float(node.operand.value))
            return b.fsub(ir.Constant(DOUBLE, -0.0), self.value(node.operand))
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            lhs, rhs = self.value(node.left), self.value(node.right)
            return getattr(b, _BINARY[type(node.op)])(lhs, rhs)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            lhs, rhs = self.value(node.left), self.value(node.right)
            return b.call(self.module.declare_intrinsic("llvm.pow", [DOUBLE]), [lhs, rhs])
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in _CALLS and len(node.args) == 1):
            intr = self.module.declare_intrinsic(_CALLS[node.func.id], [DOUBLE])
            return b.call(intr, [self.value(node.args[0])])
        raise ValueError(f"{self.fn.name}: cannot translate {ast.unparse(node)}")

    def expression(self, text):
        """SSA value of one printed expression."""
        return self.value(ast.parse(text, mode="eval").body)

    def zero_fill(self, name):
        """memset(0) of a whole output array: the bytes of +0.0 are all zero."""
        n = math.prod(self.fn.shapes[name])
        if n == 0:
            return
        i8p = ir.IntType(8).as_pointer()
        memset = self.module.declare_intrinsic("llvm.memset", [i8p, I64])
        dst = self.builder.bitcast(self.pointers[name], i8p)
        self.builder.call(memset, [dst, ir.Constant(ir.IntType(8), 0), ir.Constant(I64, 8 * n),
                                   ir.Constant(ir.IntType(1), 0)])


def kernel_ir(fn: Function, symbol: str) -> str:
    """LLVM IR text (no target triple: set when loaded) of the kernel `symbol` for `fn`.

    fn.shapes must give the shape of every argument array.
    """
    k = _Kernel(fn, symbol)
    for name in fn.zero:
        k.zero_fill(name)
    body, stores = listing(fn)
    for line in body:
        value = k.expression(line.text)
        k.values[line.target] = value
        k.name(value, line.target)
    final = {}  # (array, index) -> value: the last store wins, as in the Python code
    for line in stores:
        name, index = _subscript(ast.parse(line.target, mode="eval").body, fn.name)
        final[(name, tuple(index))] = k.expression(line.text)
    if fn.mirror is not None:  # M[j, i] = M[i, j] for j < i, after all stores
        a = fn.mirror
        n = fn.shapes[a][0]
        zero = ir.Constant(DOUBLE, 0.0)
        for i in range(n):
            for j in range(i):
                if (a, (i, j)) in final:
                    final[(a, (j, i))] = final[(a, (i, j))]
                elif (a, (j, i)) in final:
                    final[(a, (j, i))] = zero  # the lower element is still zero-filled
    for (name, index), value in final.items():
        k.builder.store(value, k.element(name, list(index)))
    k.builder.ret_void()
    return str(k.module)
