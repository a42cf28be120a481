"""A long straight-line LLVM function written as parts of bounded length, called in order.

LLVM's code generation of one function grows much faster than its length: a 100-body
chain's mass matrix (152 k instructions) takes 171 s of machine code, the CoMan's
(7.4 k) 0.6 s (docs/performance.md, "A chain's tree solve"). :mod:`mbs.symbolic.llvm_writer`
hands a kernel's instruction lines to :func:`parts` when it is longer than
:data:`PART_LINES`:

* the lines are cut into runs of :data:`PART_SIZE` lines;
* each run becomes an internal ``noinline`` function of the kernel's arrays and a
  scratch array. A double that one part defines and a later part reads is stored into
  the scratch at the end of its part and loaded at the start of the reader (exactly: a
  double in memory). A pointer (``getelementptr``, ``bitcast`` of an argument) is
  computed again in the part that uses it;
* the kernel allocates the scratch on its stack and calls the parts in order.

The same operations run in the same order: the results are the same bits. The tree
solve (:mod:`mbs.symbolic.tree_solve`) stays one function: cut the same way, a chain's
updates the same elements over and over, and the values crossing the cuts made its IR
3.5 times longer and its compile longer than the whole one's.
"""
from __future__ import annotations

import re

#: instructions of one kernel function at most; a longer kernel is written as parts.
#: Above the registered models' longest kernel (the CoMan's sensors, 10.8 k
#: instructions). Cut in parts of 2 k, the CoMan's kernels compiled no faster (module
#: passes and machine code, llvmlite alone: sensors 2.0 s either way, M 1.0 s against
#: 0.8 s whole, c 0.8 against 0.6 s, inverse dynamics 0.6 against 0.5 s) into 17-38 %
#: more machine code.
PART_LINES = 16384
#: instructions of one part. The chain of 100 bodies' mass matrix (152 k instructions),
#: machine code of the whole 171 s; cut in parts of 16 k 86 s, of 4 k 44 s, of 2 k 26 s,
#: of 1 k 14 s (llvmlite alone, 2026-12-21, slow phase; the module passes 5-8 s in each
#: case; the object 1.0 MB whole, 1.22 MB in parts of 1 k, 1.37-1.45 MB in longer
#: ones). Per call, the CoMan's M cut into 8 parts of 1 k took 0.44 us more than
#: whole (2.14 against 1.71 us, medians of 15 interleaved runs of 20,000 calls): the
#: price of a bounded compile, paid only above PART_LINES.
PART_SIZE = 1024

_REF = re.compile(r'%"([^"]+)"')
_POINTER_OPS = (" = getelementptr ", " = bitcast ")
SCRATCH = '%"$scratch"'


def _cuts(n: int, size: int) -> list:
    """(start, end) of each part of n lines."""
    return [(a, min(a + size, n)) for a in range(0, n, size)]


def parts(symbol: str, params: str, arg_refs: list, body: list, size: int) -> list:
    """The void kernel `symbol` (parameters text `params`, argument registers `arg_refs`)
    as parts of `size` lines of `body` (its instruction lines, straight-line, without
    the final ``ret void``). Returns the module's function definitions, the kernel last."""
    cuts = _cuts(len(body), size)
    argnames = {r[2:-1] for r in arg_refs}
    defined_in, pointer_line = {}, {}
    for k, (a, b) in enumerate(cuts):
        for line in body[a:b]:
            head = line.split(" = ", 1)[0].strip()
            if head.startswith('%"') and " = " in line:
                name = head[2:-1]
                defined_in[name] = k
                if any(op in line for op in _POINTER_OPS):
                    pointer_line[name] = line
    reads = []      # per part: the earlier parts' values it reads, in first-use order
    for k, (a, b) in enumerate(cuts):
        seen = {}
        for line in body[a:b]:
            for name in _REF.findall(line):
                if name not in argnames and defined_in.get(name, k) < k:
                    seen.setdefault(name, None)
        reads.append(list(seen))
    slot = {}       # double -> its place in the scratch
    for names in reads:
        for name in names:
            if name not in pointer_line:
                slot.setdefault(name, len(slot))
    out = []
    for k, (a, b) in enumerate(cuts):
        out += [f'define internal void @"{symbol}.part{k}"({params}, double* noalias '
                f"{SCRATCH}) noinline nounwind", "{", "entry:"]
        for name in reads[k]:
            if name in pointer_line:
                out.append(pointer_line[name])
            else:
                out += [f'  %"$in.{name}" = getelementptr inbounds double, double* {SCRATCH}, '
                        f"i64 {slot[name]}",
                        f'  %"{name}" = load double, double* %"$in.{name}"']
        out += body[a:b]
        for name in (n for n in slot if defined_in[n] == k):
            out += [f'  %"$out.{name}" = getelementptr inbounds double, double* {SCRATCH}, '
                    f"i64 {slot[name]}",
                    f'  store double %"{name}", double* %"$out.{name}"']
        out += ["  ret void", "}", ""]
    call_args = ", ".join(f"double* {r}" for r in arg_refs)
    out += [f'define void @"{symbol}"({params}) noinline nounwind', "{", "entry:",
            f"  {SCRATCH} = alloca double, i64 {max(1, len(slot))}"]
    out += [f'  call void @"{symbol}.part{k}"({call_args}, double* {SCRATCH})'
            for k in range(len(cuts))]
    out += ["  ret void", "}"]
    return out
