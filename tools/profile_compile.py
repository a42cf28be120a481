#!/usr/bin/env python
"""Where the cold compile of a first simulate() goes: per numba function and per stage.

Runs a walk's first simulate() (10 steps) in a fresh process with empty numba and loop
caches (NUMBA_CACHE_DIR, MBS_CACHE_DIR in a temporary folder; MBS_COMPILE_ASIDE=0, so
that every compile happens in the profiled process), with timers on numba's
compile stages, and prints one row per compiled function (its exclusive time: the
compiles of its callees, nested in its type inference, are their own rows):

* typing: numba's type inference passes (nopython_type_inference, partial_type_inference);
* lowering: native_lowering without the LLVM work inside it (numba IR -> LLVM IR) and
  without the two wrappers;
* wrappers: the CPython wrapper (the function called from Python) and the cfunc wrapper
  (its C-callable address) numba makes of every function, each in a module of its own;
* IR text: an LLVM IR module written as text and parsed back into a library
  (CPUCodeLibrary.add_ir_module without its function passes);
* passes: numba's other compiler passes (untyped and typed IR rewrites, inlining);
* LLVM fn: the function-level LLVM passes run as each module is added to a library;
* LLVM module: the module-level passes of a library's final module, after its callees'
  libraries are linked in (numba re-optimises every callee it links into a caller);
* link: finalising a library without its passes and machine code (linking the callees'
  libraries into its final module);
* machine code: MCJIT's code generation of the final module;
* cache save: writing the index and data files (``cache=True``); cache load: reading
  (a warm process only);
* other: the rest of the compile (argument folding, dispatcher bookkeeping, the
  wrappers' small libraries).

A second table is what the loop's machine code is made from: the LLVM instructions of
the final module of its ``_run_steps`` (the module that "LLVM module" and "machine
code" of its row are spent on), by origin: the loop itself (mbs.loop's pieces that call
hooks, inlined), its CPython wrapper, and the callees numba links in and optimises
again in every loop (mbs.loop's and mbs.linalg's generic pieces, the model's loop
pieces, the generated kernels, the hooks by package).

Cases: ``readme`` (default) is the README's main command (tools/walk.py, the shipped
gait coman_model/params/walk.json, seed 0); ``walk`` is coman_model.walking.walk (the
GroundWalker, Table 5.2, seed 0); ``coman3d`` is the 29-coordinate CoMan falling onto
its sole contacts (tools/bench_sim.py's 3d case); ``hang`` is the SkyWalker hung by its
two rope constraints (coman_model.scenarios.hang: loop closure and the reduced
equations); ``hfl-ramp`` is report s.7.1.1's experiment on the hung SkyWalker
(coman_model.experiments.hfl_ramp: the scripted stimulation through the reflex
controller's muscles, every model point computed for the pushes).

    python tools/profile_compile.py                  # README command, cold
    python tools/profile_compile.py --case walk --top 30
    python tools/profile_compile.py --case hang       # loop closure, the reduced equations
    python tools/profile_compile.py --case hfl-ramp   # the SkyWalker experiment of report s.7.1.1
    python tools/profile_compile.py --warm           # then a second process on the same caches
    python tools/profile_compile.py --json out.json
    python tools/profile_compile.py --root ../main     # another checkout, to compare

The timers are numba's own event hooks (numba.core.event: "numba:compile",
"numba:run_pass") and wrappers around methods of numba's code library and cache
(Lower.create_cpython_wrapper, .create_cfunc_wrapper, CPUCodeLibrary.add_ir_module,
.finalize, ._optimize_functions, ._optimize_final_module,
JITCodeLibrary._finalize_specific, FunctionCache.save_overload / load_overload):
internals of the pinned numba release series (mbs.kernels.PINNED).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CATEGORIES = ("typing", "lowering", "wrappers", "ir_text", "passes", "llvm_fn", "link",
              "llvm_module", "machine_code", "cache_save", "cache_load", "other")
HEADERS = ("typing", "lowering", "wrappers", "IR text", "passes", "LLVM fn", "link",
           "LLVM module", "machine code", "cache save", "cache load", "other")
TYPING_PASSES = ("nopython_type_inference", "partial_type_inference")  # numba pass names
LOWERING_PASS = "native_lowering"


class Timers:
    """Exclusive time per (function, category): a stack of what runs now; each change
    of the stack charges the elapsed time to its top."""

    def __init__(self):
        self.acc = defaultdict(float)
        self.sigs = defaultdict(set)
        self.passes = defaultdict(float)
        self.stack = [("<python>", "python")]
        self.last = time.perf_counter()

    def _charge(self):
        now = time.perf_counter()
        self.acc[self.stack[-1]] += now - self.last
        self.last = now

    def push(self, func, category):
        self._charge()
        self.stack.append((func, category))

    def pop(self):
        self._charge()
        self.stack.pop()

    def func(self):
        return self.stack[-1][0]


def install(timers: Timers):
    """Hook the timers into numba (events and four wrapped methods)."""
    from numba.core import caching, codegen, event

    def label_of_dispatcher(d):
        f = d.py_func
        return f"{f.__module__}.{f.__qualname__}"

    class Compile(event.Listener):
        def on_start(self, ev):
            d = ev.data["dispatcher"]
            name = label_of_dispatcher(d)
            timers.sigs[name].add(str(tuple(ev.data["args"])))
            timers.push(name, "other")

        def on_end(self, ev):
            timers.pop()

    class Pass(event.Listener):
        def on_start(self, ev):
            d = ev.data
            name = f"{d['module']}.{d['qualname']}"
            pass_name = d["name"].split(" [")[0]
            category = ("lowering" if pass_name == LOWERING_PASS else
                        "typing" if pass_name in TYPING_PASSES else "passes")
            self.started = getattr(self, "started", [])
            self.started.append((pass_name, time.perf_counter()))
            timers.push(name, category)

        def on_end(self, ev):
            pass_name, t0 = self.started.pop()
            timers.passes[pass_name] += time.perf_counter() - t0
            timers.pop()

    event.register("numba:compile", Compile())
    event.register("numba:run_pass", Pass())

    def wrap(cls, method, category):
        original = getattr(cls, method)

        def wrapped(self, *args, **kwargs):
            timers.push(timers.func(), category)
            try:
                return original(self, *args, **kwargs)
            finally:
                timers.pop()

        setattr(cls, method, wrapped)

    from numba.core import lowering
    wrap(lowering.Lower, "create_cpython_wrapper", "wrappers")
    wrap(lowering.Lower, "create_cfunc_wrapper", "wrappers")
    wrap(codegen.CPUCodeLibrary, "add_ir_module", "ir_text")
    wrap(codegen.CPUCodeLibrary, "finalize", "link")
    wrap(codegen.CPUCodeLibrary, "_optimize_functions", "llvm_fn")
    wrap(codegen.CPUCodeLibrary, "_optimize_final_module", "llvm_module")
    wrap(codegen.JITCodeLibrary, "_finalize_specific", "machine_code")
    wrap(caching.FunctionCache, "save_overload", "cache_save")
    wrap(caching.FunctionCache, "load_overload", "cache_load")


def build_case(case: str):
    """(data, hooks, dt) of the case's walk."""
    if case == "readme":
        from coman_model.optimize.evaluate import build_walk
        from coman_model.optimize.gaitfile import SHIPPED, load_gait
        reflex, settings, _ = load_gait(SHIPPED)
        data, hooks, _, dt = build_walk(reflex, settings, 0)
        return data, hooks, dt
    if case == "walk":
        from coman_model import walking
        data, hooks, _ = walking.walk(seed=0)
        return data, hooks, 5e-4
    if case == "coman3d":
        import numpy as np
        import mbs
        from mbs.data import MbsData
        from mbs.hooks import Hooks
        sys.path.insert(0, str(ROOT / "tools"))
        import bench_sim
        model, points = bench_sim.CASES["3d"]
        eq = mbs.load(model)
        user = np.array([5e4, 500.0] + [eq.point_index(p) for p in points], dtype=float)
        hooks = Hooks(joint_forces=bench_sim.joint_pd, ext_forces=bench_sim.penalty_contact,
                      user=user)
        return MbsData(eq), hooks, 5e-4
    if case == "hang":
        from coman_model import scenarios
        data, hooks, _ = scenarios.hang()
        return data, hooks, 5e-4
    if case == "hfl-ramp":
        from coman_model import experiments
        data, hooks, _ = experiments.hfl_ramp()
        return data, hooks, 5e-4
    raise ValueError(f"unknown case {case!r}")


CASES = ("readme", "walk", "coman3d", "hang", "hfl-ramp")


def _qualified(symbol: str) -> str:
    """The dotted name in a numba-mangled symbol (_ZN3mbs4loop6_evalB...: mbs.loop._eval);
    other symbols (the generated kernels, mbs_<model>_<function>_<digest>) as they are."""
    if not symbol.startswith("_ZN"):
        return symbol
    parts, k = [], 3
    while k < len(symbol) and symbol[k].isdigit():
        j = k
        while j < len(symbol) and symbol[j].isdigit():
            j += 1
        n = int(symbol[k:j])
        parts.append(symbol[j:j + n])
        k = j + n
    return ".".join(parts)


def module_origin(symbol: str, loop: str) -> str:
    """Which part of a loop's final module a function is (see the module docstring)."""
    name = _qualified(symbol)
    if name.startswith("cpython."):
        return "CPython wrapper"
    if name.startswith(loop + "."):
        return "the loop (_run_steps, what calls hooks inlined)"
    if name.startswith("mbs_loop_model_"):
        return "the model's loop pieces (mbs_loop_model_*)"
    if name.startswith(("mbs.loop.", "mbs.linalg.")):
        return "generic pieces (mbs.loop, mbs.linalg)"
    if name.startswith("mbs_") and "." not in name:  # not numba's: mbs_<model>_<function>_<digest>
        return "generated kernels"
    return "hooks: " + name.split(".")[0]


def loop_module_parts() -> dict:
    """LLVM instructions of the final module of this process's compiled loop, by origin
    (numba's CodeLibrary._final_module, as text)."""
    for name, module in sys.modules.items():
        if name.startswith("mbs_loop_") and not name.startswith("mbs_loop_model_"):
            overloads = getattr(getattr(module, "_run_steps", None), "overloads", {})
            if not overloads:
                continue
            parts, current = defaultdict(lambda: [0, 0]), None
            text = str(next(iter(overloads.values())).library._final_module)
            for ln in text.splitlines():
                if ln.startswith("define"):
                    current = module_origin(re.search(r'@"?([^"( ]+)', ln).group(1), name)
                    parts[current][0] += 1
                elif ln.startswith("}"):
                    current = None
                elif current and ln.startswith("  ") and not ln.rstrip().endswith(":"):
                    parts[current][1] += 1
            return dict(parts)
    return {}


def worker(case: str) -> dict:
    """Profile this process's first simulate() of `case`; the figures as a dict."""
    t_start = time.perf_counter()
    timers = Timers()
    install(timers)
    from mbs.dirdyn import simulate
    data, hooks, dt = build_case(case)
    t_built = time.perf_counter()
    simulate(data, hooks, t_end=10 * dt, dt=dt, progress=False)
    t_end = time.perf_counter()
    timers._charge()
    rows = defaultdict(lambda: dict.fromkeys(CATEGORIES, 0.0))
    for (func, category), s in timers.acc.items():
        if category != "python":
            rows[func][category] += s
    return dict(case=case, setup_s=t_built - t_start, simulate_s=t_end - t_built,
                python_s=timers.acc[("<python>", "python")], loop_module=loop_module_parts(),
                rows={f: dict(r, sigs=len(timers.sigs.get(f, ()))) for f, r in rows.items()},
                passes=dict(timers.passes))


def run_process(case: str, cache: str, root: Path = ROOT) -> dict:
    """Profile `case` in a fresh process on the project tree `root` with the caches in
    folder `cache`."""
    env = dict(os.environ, NUMBA_CACHE_DIR=f"{cache}/numba", MBS_CACHE_DIR=f"{cache}/mbs",
               PYTHONPATH=str(root), MBS_COMPILE_ASIDE="0")  # every compile in the profile
    proc = subprocess.run([sys.executable, __file__, "--worker", case], capture_output=True,
                          text=True, env=env, cwd=root, timeout=3600)
    if proc.returncode:
        raise RuntimeError(f"the profiled process failed:\n{proc.stdout[-2000:]}"
                           f"{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def short(name: str, width: int = 58) -> str:
    name = name.replace("coman_model.", "cm.").replace("controller.", "ctl.")
    return name if len(name) <= width else name[:width - 1] + "…"


def report(r: dict, top: int, title: str) -> str:
    rows = sorted(r["rows"].items(), key=lambda kv: -sum(kv[1][c] for c in CATEGORIES))
    total = {c: sum(row[c] for _, row in rows) for c in CATEGORIES}
    grand = sum(total.values())
    out = [f"### {title}: setup (imports, model, hooks) {r['setup_s']:.1f} s, first "
           f"simulate() {r['simulate_s']:.1f} s; numba compile {grand:.1f} s in "
           f"{len(rows)} functions ({sum(row['sigs'] for _, row in rows)} dispatcher "
           f"compiles), Python outside compiles {r['python_s']:.1f} s", "",
           "| function | compiles | " + " | ".join(HEADERS) + " | total [s] |",
           "|---|---:|" + "---:|" * (len(HEADERS) + 1)]

    def line(name, sigs, row):
        return (f"| {name} | {sigs} | " + " | ".join(f"{row[c]:.2f}" for c in CATEGORIES)
                + f" | {sum(row[c] for c in CATEGORIES):.2f} |")

    for name, row in rows[:top]:
        out.append(line(f"`{short(name)}`", row["sigs"], row))
    rest = rows[top:]
    if rest:
        out.append(line(f"{len(rest)} others", sum(row["sigs"] for _, row in rest),
                        {c: sum(row[c] for _, row in rest) for c in CATEGORIES}))
    out.append(line("**all**", sum(row["sigs"] for _, row in rows), total))
    passes = sorted(r["passes"].items(), key=lambda kv: -kv[1])[:8]
    out += ["", "numba passes, inclusive (nested compiles counted in their caller's pass "
            "too): " + ", ".join(f"{p} {s:.1f} s" for p, s in passes)]
    parts = r.get("loop_module") or {}
    if parts:  # compiled here (a warm process loads the loop's machine code instead)
        n = sum(v[1] for v in parts.values())
        out += ["", f"the loop's final module (what its LLVM module passes and machine code "
                f"work on): {n} LLVM instructions", "",
                "| part | functions | instructions | share |", "|---|---:|---:|---:|"]
        for part, (funcs, instr) in sorted(parts.items(), key=lambda kv: -kv[1][1]):
            out.append(f"| {part} | {funcs} | {instr} | {100 * instr / n:.0f} % |")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=CASES, default="readme")
    ap.add_argument("--top", type=int, default=20, help="functions listed (default 20)")
    ap.add_argument("--warm", action="store_true",
                    help="then profile a second process on the same caches (what it loads)")
    ap.add_argument("--cache", metavar="DIR", help="use (and keep) this cache folder instead "
                    "of an empty temporary one")
    ap.add_argument("--root", metavar="DIR", type=Path, default=ROOT,
                    help="the project tree to profile (default: this one), e.g. another "
                         "checkout to compare with")
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("--worker", metavar="CASE", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        print(json.dumps(worker(args.worker)))
        return 0
    with tempfile.TemporaryDirectory(prefix="mbs_profile_") as tmp:
        cache = args.cache or tmp
        load = os.getloadavg()[0]
        results = [run_process(args.case, cache, args.root.resolve())]
        if args.warm:
            results.append(run_process(args.case, cache, args.root.resolve()))
    for k, r in enumerate(results):
        title = (f"{args.case}, {'cold' if k == 0 else 'warm (second process)'}"
                 + ("" if args.root.resolve() == ROOT else f", tree {args.root}"))
        print(report(r, args.top, title) + f"\n\nload average before: {load:.1f}\n")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
