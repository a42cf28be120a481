"""Model -> generated package: Python source, LLVM kernels and metadata.json.

Each generated function is built from one algorithm module, a function of the tree and a
fresh recorder: :mod:`~mbs.symbolic.crba` (mass matrix), :mod:`~mbs.symbolic.rnea`
(nonlinear terms, inverse dynamics), :mod:`~mbs.symbolic.sensors` (points) and
:mod:`~mbs.symbolic.constraints` (links, constraints), all over
:mod:`~mbs.symbolic.kinematics`; then written by
:mod:`~mbs.symbolic.codegen` (Python) and :mod:`~mbs.symbolic.llvm_writer` (LLVM IR).
"""
from __future__ import annotations

import gc
import hashlib
import json
import time
from contextlib import contextmanager
from pathlib import Path

from ..manifest import MANIFEST, manifest_text
from ..model import Model
from .codegen import Function, emit
from .constraints import constraint_rows, link_rows
from .crba import mass_matrix_lower
from .expressions import ZERO
from .kinematics import coordinate_inputs, recorder, trig_table
from .llvm_writer import WRITER_VERSION, kernel_ir
from .rnea import rnea
from .sensors import point_kinematics
from .tree import Tree, identifier
from . import tree_solve as _tree_solve

FORMAT_VERSION = 1
XYZ = "xyz"


#: table argument of the functions the simulation loop calls in every evaluation
TRIG = "trig"
TRIG_DOC = ("trig: (2, nq) sines (row 0) and cosines (row 1) of the rotation coordinates,\n"
            "    as joint_trig(q, trig) writes them.")


def joint_trig(tree: Tree) -> Function:
    """The table of sin q and cos q that mass_matrix, nonlinear_terms and point_kinematics
    read (their ``_trig`` variants): computed once per evaluation of the loop instead of
    once in each of them."""
    rec = recorder(tree)
    fn = Function("joint_trig", ["q", TRIG],
                  "Sines and cosines of the rotation coordinates written into trig (2, nq):\n"
                  "    trig[0, i] = sin q[i], trig[1, i] = cos q[i]; other entries are left as they are.",
                  rec)
    for (row, i), sym in trig_table(tree, rec).items():
        fn.store(f"{TRIG}[{row}, {i}]", sym)
    return fn


def mass_matrix(tree: Tree) -> Function:
    rec = recorder(tree, reads_trig=True)
    fn = Function("mass_matrix", ["q", TRIG, "params", "M"],
                  "Joint-space mass matrix M(q) written into M (nq x nq).", rec)
    fn.zero.append("M")
    for (i, j), expr in mass_matrix_lower(tree, rec).items():
        sym = rec(expr, f"M_{i}_{j}")
        if sym != ZERO:
            fn.store(f"M[{i}, {j}]", sym)
    fn.mirror = "M"
    return fn


def nonlinear_terms(tree: Tree) -> Function:
    rec = recorder(tree, reads_trig=True)
    fn = Function("nonlinear_terms", ["q", TRIG, "qd", "frc", "trq", "params", "c"],
                  "Nonlinear terms c(q, qd, frc, trq, g) such that Q = M qdd + c.\n\n"
                  "    frc, trq: (nbody, 3) force and torque on each body at its CoM, body frame.", rec)
    for i, expr in enumerate(rnea(tree, rec, coordinate_inputs(tree, rec), None)):
        fn.store(f"c[{i}]", rec(expr, f"c_{i}"))
    return fn


def inverse_dynamics(tree: Tree) -> Function:
    rec = recorder(tree)
    fn = Function("inverse_dynamics", ["q", "qd", "qdd", "frc", "trq", "params", "Q"],
                  "Inverse dynamics Q = M(q) qdd + c(q, qd, frc, trq, g), recursive Newton-Euler.", rec)
    Q = rnea(tree, rec, coordinate_inputs(tree, rec), coordinate_inputs(tree, rec, "qdd"))
    for i, expr in enumerate(Q):
        fn.store(f"Q[{i}]", rec(expr, f"Q_{i}"))
    return fn


def _store_vec(fn, target, vec):
    for k, expr in enumerate(vec):
        sym = fn.rec(expr, f"{target.split('[')[0]}_{k}")
        fn.store(f"{target}{k}]", sym)


def sensors(tree: Tree, jacobian=True, only=None) -> Function:
    """sensors (jacobian) or point_kinematics; only: the indices of the points whose
    entries are stored (None: every point). The recorder is the same either way and
    listing() keeps only the assignments the stores read, so a point kept has the same
    operations, hence the same bits, as in the full function."""
    rec = recorder(tree, reads_trig=not jacobian)  # point_kinematics: in every evaluation
    if jacobian:
        fn = Function("sensors", ["q", "qd", "params", "P", "R", "V", "OM", "J", "JdQd"],
                      "Kinematics of every named point, inertial frame.\n\n"
                      "    P, V, OM: (npt, 3) position, velocity, angular velocity; R: (npt, 3, 3) body axes\n"
                      "    (x_inertial = R x_body, the transpose of Robotran's R); J: (npt, 6, nq) with\n"
                      "    (V; OM) = J qd; JdQd: (npt, 6) = dJ/dt qd (accelerations at qdd = 0).", rec)
        fn.zero.append("J")
    else:
        fn = Function("point_kinematics", ["q", TRIG, "qd", "params", "P", "R", "V", "OM"],
                      "Position, orientation, velocity and angular velocity of every named point\n"
                      "    (inertial frame; R: x_inertial = R x_body). Cheap: no Jacobian.", rec)
    pts = point_kinematics(tree, rec, coordinate_inputs(tree, rec), jacobian=jacobian,
                           accelerations=jacobian)
    for k, pt in enumerate(pts):
        if only is not None and k not in only:
            continue
        _store_vec(fn, f"P[{k}, ", pt["P"])
        _store_vec(fn, f"V[{k}, ", pt["V"])
        _store_vec(fn, f"OM[{k}, ", pt["OM"])
        for a in range(3):
            _store_vec(fn, f"R[{k}, {a}, ", pt["R"][a])
        if jacobian:
            _store_vec(fn, f"JdQd[{k}, ", pt["JdQd"])
            for col, entries in sorted(pt["J"].items()):
                for row, expr in enumerate(entries):
                    sym = rec(expr, f"J_{k}_{row}_{col}")
                    if sym != ZERO:
                        fn.store(f"J[{k}, {row}, {col}]", sym)
    return fn


def link_kinematics(tree: Tree) -> Function:
    rec = recorder(tree)
    fn = Function("link_kinematics", ["q", "qd", "params", "Z", "Zd", "JZ"],
                  "Length Z, rate Zd and Jacobian JZ (nlink, nq) of every link (point1 -> point2).", rec)
    fn.zero.append("JZ")
    for k, (ln, Z, zd, jz) in enumerate(link_rows(tree, rec)):
        fn.store(f"Z[{k}]", Z)
        fn.store(f"Zd[{k}]", rec(zd, f"Zd_{ln}"))
        for c, expr in enumerate(jz):
            e = rec(expr, f"JZ_{ln}_{c}")
            if e != ZERO:
                fn.store(f"JZ[{k}, {c}]", e)
    return fn


def constraints(tree: Tree) -> Function:
    rec = recorder(tree)
    fn = Function("constraints", ["q", "qd", "params", "h", "Jh", "jdqd"],
                  "Constraint residuals h(q), Jacobian Jh (nh, nq) and Jdot*qd (nh).\n\n"
                  "    distance: h = (|P2 - P1|^2 - length^2) / 2; fixed: h = P1 - position.", rec)
    # coupling: h = q_joint - ratio q_master - offset (mbs.model.Constraint); not in the
    # docstring, so that models without couplings keep their generated text
    fn.zero.append("Jh")
    row = 0
    for rows in constraint_rows(tree, rec):
        for h, jrow, jd in rows:
            fn.store(f"h[{row}]", rec(h, f"h_{row}"))
            fn.store(f"jdqd[{row}]", rec(jd, f"jdqd_{row}"))
            for col, e in enumerate(jrow):
                e = rec(e, f"Jh_{row}_{col}")
                if e != ZERO:
                    fn.store(f"Jh[{row}, {col}]", e)
            row += 1
    return fn


FUNCTIONS = {
    "joint_trig": joint_trig,
    "mass_matrix": mass_matrix,
    "nonlinear_terms": nonlinear_terms,
    "inverse_dynamics": inverse_dynamics,
    "sensors": lambda t: sensors(t, True),
    "point_kinematics": lambda t: sensors(t, False),
    "link_kinematics": link_kinematics,
    "constraints": constraints,
}


def point_subset(model: Model, points) -> dict:
    """{file name: text} of a package holding the point kinematics of some points only:
    the kernels joint_trig and point_kinematics (its IR, metadata.json and kernels.py as
    :func:`generate` writes them), point_kinematics storing P, R, V, OM of the points
    with these indices (generated order) and writing nothing else. The loader compiles it
    for runs whose hooks declare the points they read (mbs.hooks.Hooks.points)."""
    tree = Tree(model)
    npt = len(tree.points)
    keep = sorted({int(k) for k in points})
    if not keep or keep[0] < 0 or keep[-1] >= npt:
        raise ValueError(f"point indices {keep} outside 0..{npt - 1} of '{model.name}'")
    shapes = array_shapes(tree)
    names = [tree.points[k].name for k in keep]
    kernels, docs, files = {}, {}, {}
    for name, fn in (("joint_trig", joint_trig(tree)),
                     ("point_kinematics", sensors(tree, False, only=set(keep)))):
        fn.shapes = {a: shapes[a] for a in fn.args}
        symbol, files[f"{name}.ll"] = llvm_kernel(model, fn)
        kernels[name] = {"symbol": symbol, "args": fn.args,
                         "shapes": [list(fn.shapes[a]) for a in fn.args]}
        docs[name] = fn.doc
    docs["point_kinematics"] += ("\n\n    Only of the points " + ", ".join(names) + "; the other "
                                 "rows of P, R, V, OM are not written.")
    files["kernels.py"] = kernels_module(model, kernels, docs)
    files["metadata.json"] = json.dumps({"name": model.name, "points": names,
                                         "point_indices": keep, "kernels": kernels},
                                        indent=1) + "\n"
    return files


def array_shapes(tree: Tree) -> dict:
    """Shape of every argument array of the generated functions, by argument name."""
    nq, nb, npt = tree.nq, len(tree.bodies), len(tree.points)
    nl = len(tree.model.links)
    nh = sum(c.n_equations for c in tree.model.constraints)
    vec = (nq,)
    return {"q": vec, TRIG: (2, nq), "qd": vec, "qdd": vec, "params": (len(tree.params.names),),
            "frc": (nb, 3), "trq": (nb, 3), "M": (nq, nq), "c": vec, "Q": vec,
            "P": (npt, 3), "R": (npt, 3, 3), "V": (npt, 3), "OM": (npt, 3),
            "J": (npt, 6, nq), "JdQd": (npt, 6), "Z": (nl,), "Zd": (nl,), "JZ": (nl, nq),
            "h": (nh,), "Jh": (nh, nq), "jdqd": (nh,)}


_PLACEHOLDER = "mbs.kernel.symbol"


def _named(model: Model, name: str, text: str) -> tuple[str, str]:
    """(symbol, IR text) of a kernel whose IR names itself _PLACEHOLDER: the symbol ends
    with a digest of the IR, so that two different kernels never share a name in one
    process."""
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    symbol = f"mbs_{identifier(model.name)}_{name}_{digest}"
    return symbol, text.replace(f'"{_PLACEHOLDER}"', f'"{symbol}"')


def llvm_kernel(model: Model, fn: Function) -> tuple[str, str]:
    """(symbol, IR text) of fn's LLVM kernel (see _named)."""
    return _named(model, fn.name, kernel_ir(fn, _PLACEHOLDER))


def tree_solve_kernel(model: Model, parent) -> tuple[str, str]:
    """(symbol, IR text) of the model's tree_solve kernel (mbs.symbolic.tree_solve)."""
    return _named(model, _tree_solve.NAME, _tree_solve.kernel_ir(parent, _PLACEHOLDER))


def metadata(model: Model, tree: Tree, ops: dict, kernels: dict) -> dict:
    coords = [model.joint(n.name) for n in tree.nodes]
    pindex = {n: i for i, n in enumerate(tree.params.names)}
    meta = {
        "format": FORMAT_VERSION,
        "name": model.name,
        "description_hash": model.description_hash(),
        "nq": tree.nq,
        "joints": [n.name for n in tree.nodes],
        "joint_types": [n.type for n in tree.nodes],
        "joint_natures": [j.nature for j in coords],
        "q0": [j.q0 for j in coords],
        "qd0": [j.qd0 for j in coords],
        "parent": tree.parent_coords(),
        "frozen_joints": {j.name: j.q0 for b in model.bodies for j in b.joints if model.is_frozen(j)},
        "bodies": [b.name for b in tree.bodies],
        "body_node": [b.node for b in tree.bodies],
        "body_com_params": [[pindex[f"l_{b.name}_{k}"] for k in XYZ] for b in tree.bodies],
        "body_mass_params": [pindex[f"m_{b.name}"] for b in tree.bodies],
        "points": [p.name for p in tree.points],
        "point_body": [p.body for p in tree.points],
        "point_params": [[pindex[f"dpt_{p.name}_{k}"] for k in XYZ] for p in tree.points],
        "links": [[l.name, l.point1, l.point2] for l in model.links],
        "constraints": [[c.name, c.kind, c.n_equations] for c in model.constraints],
        "nh": sum(c.n_equations for c in model.constraints),
        "params": tree.params.names,
        "param_values": tree.params.values,
        "structural_zeros": tree.params.structural_zeros,
        "operations": ops,
        "kernels": kernels,
    }
    if model.constraints and all(c.kind == "coupling" for c in model.constraints):
        # the coupled joints (URDF mimic joints) are the natural dependent coordinates
        # (mbs.data.MbsData's default); only written when set, older metadata unchanged
        meta["preferred_dependent"] = [c.joint for c in model.constraints]
    return meta


HEADER = '''"""{title}

Generated by `python -m mbs.generate` (mbs.symbolic, format {fmt}) from model '{name}',
description sha256 {hash}. Do not edit: regenerate instead.
"""
from math import cos, sin, sqrt  # noqa: F401

import numpy as np  # noqa: F401
from numba import njit

'''


KERNELS_HEADER = '''"""LLVM kernels of '{name}': the functions of this package compiled from the .ll files
beside this one (one straight-line function each, cut into parts called in order when
very long; written by mbs.symbolic.llvm_writer, version {writer}), bit-identical to the
Python source of the same name.

Generated by `python -m mbs.generate` (mbs.symbolic, format {fmt}) from model '{name}',
description sha256 {hash}. Do not edit: regenerate instead.
"""
from numba import njit

from mbs.kernels import declare

'''


def _takes_table(kernel: dict) -> bool:
    """True for a kernel reading the table ``trig`` (not joint_trig, which writes it)."""
    return kernel["args"][-1] != TRIG and TRIG in kernel["args"]


def _tabled(kernel: dict, text: str) -> str:
    """text if the kernel reads the table ``trig``, else ''."""
    return text if _takes_table(kernel) else ""


def kernels_module(model: Model, kernels: dict, docs: dict) -> str:
    """Text of kernels.py: one njit wrapper per kernel (callable from Python and njit code;
    numba caches it with the kernel's machine code inside). A kernel taking the table
    ``trig`` has two: <name>_trig(..., trig, ...) and <name>(...), whose call fills a
    table on the stack with the joint_trig kernel first (mbs.kernels.declare).

    The wrappers are ``inline='always'``: a compiled caller (the simulation loop) takes
    the wrapper's one line, the kernel call, into its own code, and the kernel's IR joins
    the caller's library once. Otherwise numba compiles each wrapper as a function of its
    own (type inference, lowering, CPython wrapper, LLVM passes and machine code of the
    kernel, a cache entry) and then links it, kernel included, into the caller, whose
    LLVM passes and machine code treat the kernel again: some 1.2 s of the README walk's
    cold compile for its six kernels (tools/profile_compile.py). The same kernel is
    called with the same arrays."""
    text = KERNELS_HEADER.format(name=model.name, writer=WRITER_VERSION, fmt=FORMAT_VERSION,
                                 hash=model.description_hash())
    for name, k in kernels.items():
        text += f"_{name} = declare(__file__, {name!r}, {k['symbol']!r})\n"
        text += _tabled(k, f"_{name}_own_{TRIG} = declare(__file__, {name!r}, {k['symbol']!r}, "
                           "own_table=True)\n")
    for name, k in kernels.items():
        args = ", ".join(k["args"])
        if not _takes_table(k):
            ret = "return " if k.get("returns") else ""
            text += (f"\n\n@njit(cache=True, inline='always')\ndef {name}({args}):\n    \"\"\"{docs[name]}\"\"\"\n"
                     f"    {ret}_{name}(({args},))\n")
            continue
        public = ", ".join(a for a in k["args"] if a != TRIG)
        text += (f"\n\n@njit(cache=True, inline='always')\ndef {name}_{TRIG}({args}):\n"
                 f"    \"\"\"{docs[name]}\n\n    {TRIG_DOC}\"\"\"\n"
                 f"    _{name}(({args},))\n"
                 f"\n\n@njit(cache=True, inline='always')\ndef {name}({public}):\n"
                 f"    \"\"\"{docs[name]}\n\n    The table {TRIG} is computed on the stack "
                 f"(joint_trig).\"\"\"\n"
                 f"    _{name}_own_{TRIG}(({public},))\n")
    return text


@contextmanager
def _cyclic_gc_paused():
    """Generation makes and drops millions of small objects (sympy expressions, parse
    trees), all freed by reference counting; the cyclic collector's passes over the
    growing heap cost about 40 % of the time (measured on a 100-body chain, same peak
    memory without them). Paused here, restored after."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def generate(model: Model, out_dir, only=None, verbose=False) -> dict:
    """Write the package for `model` into out_dir; return {file name: text}."""
    with _cyclic_gc_paused():
        return _generate(model, out_dir, verbose)


def _generate(model: Model, out_dir, verbose) -> dict:
    t0 = time.perf_counter()
    tree = Tree(model)
    shapes = array_shapes(tree)
    files, ops, timings, kernels, docs = {}, {}, {}, {}, {}
    table = None  # joint_trig, built first: the table the others may take
    for name, build in FUNCTIONS.items():
        if name == "link_kinematics" and not model.links:
            continue
        if name == "constraints" and not model.constraints:
            continue
        t = time.perf_counter()
        fn = build(tree)
        fn.shapes = {a: shapes[a] for a in fn.args}
        if name == "joint_trig":
            table = fn
        text = emit(fn, table)
        ops[name] = fn.ops
        header = HEADER.format(title=f"{name} of '{model.name}'", fmt=FORMAT_VERSION,
                               name=model.name, hash=model.description_hash())
        files[f"{name}.py"] = header + "\n" + text
        symbol, files[f"{name}.ll"] = llvm_kernel(model, fn)
        kernels[name] = {"symbol": symbol, "args": fn.args,
                         "shapes": [list(fn.shapes[a]) for a in fn.args]}
        docs[name] = fn.doc
        timings[name] = time.perf_counter() - t
    # the tree solve: straight-line code from the parent array, no symbolic algebra
    t = time.perf_counter()
    parent, name = tree.parent_coords(), _tree_solve.NAME
    header = HEADER.format(title=f"{name} of '{model.name}'", fmt=FORMAT_VERSION,
                           name=model.name, hash=model.description_hash())
    files[f"{name}.py"] = header + "\n" + _tree_solve.python_source(parent)
    symbol, files[f"{name}.ll"] = tree_solve_kernel(model, parent)
    kernels[name] = {"symbol": symbol, "args": list(_tree_solve.ARGS),
                     "shapes": [[tree.nq, tree.nq], [tree.nq]], "returns": "bool"}
    ops[name] = _tree_solve.operation_counts(_tree_solve.program(parent))
    docs[name] = _tree_solve.DOC
    timings[name] = time.perf_counter() - t
    names = sorted(ops)
    init = HEADER.format(title=f"Generated equations of '{model.name}'", fmt=FORMAT_VERSION,
                         name=model.name, hash=model.description_hash()).split("from math")[0]
    init += "".join(f"from .{n} import {n}{_tabled(kernels[n], f', {n}_{TRIG}')}  # noqa: F401\n"
                    for n in names)
    init += f"\nDESCRIPTION_HASH = {model.description_hash()!r}\nFUNCTIONS = {tuple(names)!r}\n"
    files["__init__.py"] = init
    files["kernels.py"] = kernels_module(model, kernels, docs)
    files["metadata.json"] = json.dumps(metadata(model, tree, ops, kernels), indent=1) + "\n"
    files["model.json"] = json.dumps(model.to_dict(), indent=1) + "\n"
    files[MANIFEST] = manifest_text(files)  # checked at load (mbs.manifest)
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        for fname, text in files.items():
            path = out / fname
            if not path.exists() or path.read_text() != text:  # keep numba's cache valid
                path.write_text(text)
    if verbose:
        total = time.perf_counter() - t0
        print(f"{model.name}: {tree.nq} coordinates, generated in {total:.2f} s "
              + ", ".join(f"{k} {v:.2f}s" for k, v in timings.items()))
    return files
