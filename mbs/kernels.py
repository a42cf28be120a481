"""LLVM kernels of the generated functions, called from numba code by one direct call.

The generator writes each function three ways into generated/<model>/: Python source
(<function>.py, the reference and the ``jit=False`` path), LLVM IR (<function>.ll,
:mod:`mbs.symbolic.llvm_writer`) and an njit wrapper in kernels.py that calls the kernel
through :func:`declare`. The wrapper is what ``eq.compiled`` holds. The kernels of the
point kinematics, M and c read the table ``trig`` of sin q and cos q that the kernel
joint_trig writes (the loop fills it once per evaluation); their wrappers come in two
forms, ``<name>_trig`` taking the table and ``<name>`` filling one on the stack.

:func:`declare` makes a numba ``@intrinsic`` that checks the arrays (float64, C order and
number of dimensions when typed; the shapes at run time, raising ValueError) and calls
the kernel by its symbol name with the arrays' data pointers. The IR joins numba's own
code library of the calling function (``add_llvm_module``), so the caller's machine code
holds the kernel, other njit callers link it like any njit function, and numba's
``cache=True`` keeps working across processes; a call through a ctypes or function
pointer would bake an address into the code, which numba refuses to cache.

This relies on numba's code-library interface and on the IR dialect of the LLVM in
llvmlite, so the versions are pinned (:data:`PINNED`, pyproject.toml). With other
versions :func:`available` is False and :func:`kernel_module` returns None: the loader
then uses the numba-compiled Python source (slower to compile, same results), as it does
when the environment variable ``MBS_BACKEND=numba`` asks for it.
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import json
import math
import os
import sys
import warnings
from functools import lru_cache
from pathlib import Path

import llvmlite
import llvmlite.binding as llvm
import numba
from llvmlite import ir
from numba.core import cgutils, types
from numba.core.errors import TypingError
from numba.extending import intrinsic

# numba and llvmlite release series the kernels are written for (major.minor)
PINNED = {"numba": "0.68", "llvmlite": "0.50"}


def _series(version: str) -> str:
    return ".".join(version.split(".")[:2])


def available() -> bool:
    """True when the installed numba and llvmlite are the pinned release series."""
    return (_series(numba.__version__) == PINNED["numba"]
            and _series(llvmlite.__version__) == PINNED["llvmlite"])


@lru_cache(maxsize=1)
def _warn_unavailable():
    warnings.warn(f"mbs LLVM kernels need numba {PINNED['numba']}.x and llvmlite "
                  f"{PINNED['llvmlite']}.x (installed: numba {numba.__version__}, llvmlite "
                  f"{llvmlite.__version__}); using the numba-compiled Python functions "
                  "instead (same results, slower compile)", RuntimeWarning, stacklevel=3)


def _kernel_spec(folder: Path, name: str) -> dict:
    meta = json.loads((folder / "metadata.json").read_text())
    if name not in meta.get("kernels", {}):
        raise FileNotFoundError(f"{folder / 'metadata.json'} lists no kernel '{name}': "
                                "run `python -m mbs.generate`")
    return dict(meta["kernels"][name], model=meta["name"])


@lru_cache(maxsize=None)
def _ir_text(path: str, symbol: str) -> str:
    """The kernel's IR, checked against the digest its symbol carries."""
    text = Path(path).read_text()
    digest = hashlib.sha256(text.replace(f'"{symbol}"', '"mbs.kernel.symbol"').encode()).hexdigest()
    if not symbol.endswith(digest[:16]):
        raise RuntimeError(f"{path} does not match its kernel symbol {symbol} (edited or stale "
                           "generated files): run `python -m mbs.generate`")
    return text


def _add_kernel(context, path: str, symbol: str) -> None:
    """Put the kernel's IR into the code library being compiled (once per library).

    The library's final module is then optimised and compiled once, with the kernel in
    it; numba links that library into its callers like any njit function's.
    """
    library = context.active_code_library
    try:
        library._final_module.get_function(symbol)
        return  # already there (a second call in the same function)
    except NameError:
        pass
    module = llvm.parse_assembly(_ir_text(path, symbol))
    codegen = context.codegen()
    module.triple = codegen._llvm_module.triple
    module.data_layout = codegen._llvm_module.data_layout
    module.verify()
    library.add_llvm_module(module)


TABLE, TABLE_KERNEL = "trig", "joint_trig"   # mbs.symbolic.generator.TRIG, joint_trig


#: what a kernel may return (metadata "returns"; none: void): numba type, LLVM type
RETURNS = {"bool": (types.boolean, ir.IntType(1))}


def _call_kernel(context, builder, path: str, symbol: str, pointers: list, ret=None):
    """Call kernel `symbol` (IR in `path`) with these double pointers; its result (ret: an
    LLVM return type, None for void)."""
    fnty = ir.FunctionType(ret or ir.VoidType(), [ir.DoubleType().as_pointer()] * len(pointers))
    result = builder.call(cgutils.get_or_insert_function(builder.module, fnty, symbol), pointers)
    _add_kernel(context, path, symbol)
    return result


def declare(module_file, name: str, symbol: str, own_table: bool = False):
    """The intrinsic calling kernel `name` of the generated package holding module_file.

    Called from njit code as ``kernel((a1, ..., an))`` with the function's arrays in
    argument order (a tuple: one intrinsic for any number of arrays). own_table: the
    kernel takes the table ``trig`` (sines and cosines of the joint angles); the
    intrinsic then takes the other arrays, and its call first fills a table on the stack
    with the kernel joint_trig (from q), then passes it: no allocation. A kernel whose
    metadata says "returns" (RETURNS: "bool" for tree_solve) gives that value; others
    return nothing.
    """
    folder = Path(module_file).resolve().parent
    spec = _kernel_spec(folder, name)
    if spec["symbol"] != symbol:
        raise RuntimeError(f"{folder / 'kernels.py'} and metadata.json disagree on kernel "
                           f"'{name}' (edited or stale generated files): run "
                           "`python -m mbs.generate`")
    kernel_args = spec["args"]
    if spec.get("returns", "void") not in ("void", *RETURNS):
        raise RuntimeError(f"{folder / 'metadata.json'}: kernel '{name}' returns "
                           f"{spec['returns']!r}, not one of {', '.join(RETURNS)}: run "
                           "`python -m mbs.generate`")
    result_type, result_ir = RETURNS.get(spec.get("returns"), (types.void, None))
    args, shapes = spec["args"], [tuple(s) for s in spec["shapes"]]
    label = f"{name} of '{spec['model']}'"
    ll_path = str(folder / f"{name}.ll")
    table = None
    if own_table:
        table = _kernel_spec(folder, TABLE_KERNEL)
        if table["args"] != ["q", TABLE] or TABLE not in args:
            raise RuntimeError(f"{folder / 'metadata.json'}: kernel '{name}' takes no table "
                               f"'{TABLE}' of '{TABLE_KERNEL}'(q, {TABLE}): run `python -m mbs.generate`")
        keep = [k for k, a in enumerate(args) if a != TABLE]
        args, shapes = [args[k] for k in keep], [shapes[k] for k in keep]
        table_ll = str(folder / f"{TABLE_KERNEL}.ll")
        table_size = math.prod(table["shapes"][1])

    def typer(typingctx, arrays):
        if not isinstance(arrays, types.BaseTuple) or len(arrays) != len(args):
            raise TypingError(f"{label} takes a tuple of {len(args)} arrays ({', '.join(args)})")
        for arg, shape, ty in zip(args, shapes, arrays):
            if not (isinstance(ty, types.Array) and ty.dtype == types.float64
                    and ty.ndim == len(shape) and ty.layout == "C"):
                raise TypingError(f"{label}: argument {arg} must be a C-contiguous float64 "
                                  f"array of {len(shape)} dimension(s), got {ty}")
        return result_type(arrays), codegen

    def codegen(context, builder, sig, call_args):
        (arrays,) = sig.args
        pointers = []
        for k, (arg, shape, ty) in enumerate(zip(args, shapes, arrays)):
            ary = context.make_array(ty)(context, builder, builder.extract_value(call_args[0], k))
            bad = cgutils.false_bit
            for dim, n in zip(cgutils.unpack_tuple(builder, ary.shape), shape):
                bad = builder.or_(bad, builder.icmp_signed("!=", dim, dim.type(n)))
            with cgutils.if_unlikely(builder, bad):
                context.call_conv.return_user_exc(
                    builder, ValueError, (f"{label}: argument {arg} must have shape {shape}",))
            pointers.append(builder.bitcast(ary.data, ir.DoubleType().as_pointer()))
        if table is not None:  # fill the table on the stack, pass it in its place
            by_name = dict(zip(args, pointers))
            slot = cgutils.alloca_once(builder, ir.ArrayType(ir.DoubleType(), table_size))
            by_name[TABLE] = builder.bitcast(slot, ir.DoubleType().as_pointer())
            _call_kernel(context, builder, table_ll, table["symbol"],
                         [by_name[a] for a in table["args"]])
            pointers = [by_name[a] for a in kernel_args]
        result = _call_kernel(context, builder, ll_path, symbol, pointers, result_ir)
        return context.get_dummy_value() if result_ir is None else result

    typer.__name__ = f"kernel_{name}" + ("_own_table" if own_table else "")
    return intrinsic(typer)


def kernel_module(folder, package: str | None = None):
    """The kernels.py module of a generated package folder, or None when the pinned
    numba/llvmlite are not installed (a RuntimeWarning says so once) or the folder has no
    kernels. package: its importable name (registered models: 'generated.<name>')."""
    folder = Path(folder)
    if not (folder / "kernels.py").exists():
        return None
    if not available():
        _warn_unavailable()
        return None
    if package is not None:
        return importlib.import_module(f"{package}.kernels")
    name = f"_mbs_kernels_{hashlib.sha1(str(folder.resolve()).encode()).hexdigest()[:12]}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, folder / "kernels.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def compiled_module(folder, package: str):
    """What ``eq.compiled`` holds: the LLVM kernels of the generated package `package`
    (in `folder`), or the package's numba-compiled Python functions without them or when
    the environment variable MBS_BACKEND is 'numba' (for comparisons)."""
    backend = os.environ.get("MBS_BACKEND", "llvm")
    if backend not in ("llvm", "numba"):
        raise ValueError(f"MBS_BACKEND={backend!r}: expected 'llvm' or 'numba'")
    kernels = kernel_module(folder, package) if backend == "llvm" else None
    return kernels or importlib.import_module(package)
