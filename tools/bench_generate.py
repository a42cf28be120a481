"""Benchmark the mbs generator: generation time, operation counts, numba compile times
and compiled per-call cost, for serial chains and random floating-base trees.

For every model kind and size:
  gen_s       wall time of mbs.symbolic.generate (all functions, in this process)
  gen_cpu_s   its CPU time (time.process_time): less sensitive to a busy machine
  M+c ops     multiplications / additions / calls of mass_matrix + nonlinear_terms
              (from the generated metadata; other functions' counts go to --json)
  backend     llvm: the LLVM kernels (generated kernels.py, what mbs.load uses);
              numba: the numba-compiled Python source of the same functions
  cold_*      fresh subprocess, empty numba cache (NUMBA_CACHE_DIR): first call of
              mass_matrix, of nonlinear_terms, and import + first call of every function
  cached_s    second fresh subprocess on the same cache: import + first call of M and c
  M, c, M+c   compiled per-call time of mass_matrix, nonlinear_terms and both, measured
              inside an @njit loop (no Python call overhead)
  fd_us       same loop plus a dense Cholesky solve qdd = M^-1 (Q - c): np.linalg.cholesky
              inside the njit loop, then two triangular substitutions written as loops

Examples: python tools/bench_generate.py --sizes 5 10 --no-compile
          python tools/bench_generate.py --sizes --models coman   # the CoMan only
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from mbs import Model  # noqa: E402
from mbs.symbolic import generate  # noqa: E402
from tqdm import tqdm  # noqa: E402


# ---- models -----------------------------------------------------------------------------
def _inertia(rng):
    x, y, z = rng.uniform(0.01, 0.1, 3)
    A = rng.normal(size=(3, 3))
    Qm, _ = np.linalg.qr(A)
    I = Qm @ np.diag([y + z, x + z, x + y]) @ Qm.T
    return 0.5 * (I + I.T)


def chain(n, seed=0) -> Model:
    """Fixed-base serial chain of n bodies, one revolute joint each (R2 R1 R3 cycling)."""
    rng = np.random.default_rng(seed)
    m = Model(f"chain{n}")
    parent = "ground"
    for i in range(n):
        m.add_body(f"b{i}", parent=parent, anchor=(0.0, 0.0, 0.0) if i == 0 else rng.uniform(-0.3, 0.3, 3),
                   joints=[(f"j{i}", ("R2", "R1", "R3")[i % 3])], mass=rng.uniform(0.5, 3.0),
                   com=rng.uniform(-0.2, 0.2, 3), inertia=_inertia(rng))
        parent = f"b{i}"
    m.add_point("tip", parent, (0.0, 0.0, -0.1))
    return m


def tree(n, seed=0) -> Model:
    """Random tree of n bodies: floating base T1 T2 T3 R1 R2 R3, then 1-2 revolute joints
    per body on a random earlier parent (a humanoid has about 29 coordinates for 24 bodies)."""
    rng = np.random.default_rng(seed)
    m = Model(f"tree{n}")
    m.add_body("b0", joints=[(f"base_{t}", t) for t in ("T1", "T2", "T3", "R1", "R2", "R3")],
               mass=5.0, com=rng.uniform(-0.05, 0.05, 3), inertia=_inertia(rng))
    for i in range(1, n):
        k = 1 + int(rng.random() < 0.25)
        types = list(rng.permutation(["R1", "R2", "R3"]))[:k]
        m.add_body(f"b{i}", parent=f"b{rng.integers(0, i)}", anchor=rng.uniform(-0.3, 0.3, 3),
                   joints=[(f"j{i}_{t}", t) for t in types], mass=rng.uniform(0.3, 3.0),
                   com=rng.uniform(-0.2, 0.2, 3), inertia=_inertia(rng))
    m.add_point("p_last", f"b{n - 1}", (0.0, 0.0, -0.1))
    return m


KINDS = {"chain": chain, "tree": tree}

# ---- subprocess worker ------------------------------------------------------------------
WORKER = r'''
import importlib, importlib.util, json, sys, time
t0 = time.perf_counter()
import numpy as np
from numba import njit
folder, modname, mode, backend = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
t_imp0 = time.perf_counter()
spec = importlib.util.spec_from_file_location(modname, folder + "/__init__.py",
                                              submodule_search_locations=[folder])
pkg = importlib.util.module_from_spec(spec)
sys.modules[modname] = pkg
spec.loader.exec_module(pkg)
if backend == "llvm":
    pkg = importlib.import_module(modname + ".kernels")
meta = json.load(open(folder + "/metadata.json"))
nq, nb = meta["nq"], len(meta["bodies"])
params = np.array(meta["param_values"])
rng = np.random.default_rng(0)
q, qd = rng.uniform(-1, 1, nq), rng.normal(size=nq)
frc, trq = np.zeros((nb, 3)), np.zeros((nb, 3))
M, c = np.zeros((nq, nq)), np.zeros(nq)
out = {}
t = time.perf_counter()
pkg.mass_matrix(q, params, M)
out["M_first_s"] = time.perf_counter() - t
t = time.perf_counter()
pkg.nonlinear_terms(q, qd, frc, trq, params, c)
out["c_first_s"] = time.perf_counter() - t
out["first_call_s"] = time.perf_counter() - t_imp0
if mode == "cold":  # every other generated function too
    from mbs.kernels import TABLE, TABLE_KERNEL
    arrays = {"q": q, "qd": qd, "params": params, "frc": frc, "trq": trq}
    for name, k in meta["kernels"].items():
        if name in ("mass_matrix", "nonlinear_terms"):
            continue
        # the public form: a function reading the sin/cos table fills its own, the table's
        # own function writes it (mbs.kernels.TABLE, TABLE_KERNEL)
        args = [arrays[a] if a in arrays else np.zeros(s) for a, s in zip(k["args"], k["shapes"])
                if a != TABLE or name == TABLE_KERNEL]
        t = time.perf_counter()
        getattr(pkg, name)(*args)
        out[name + "_first_s"] = time.perf_counter() - t
    out["all_first_s"] = time.perf_counter() - t_imp0
if mode == "time":
    mm, nl = pkg.mass_matrix, pkg.nonlinear_terms

    @njit
    def loop_m(q, qd, frc, trq, params, M, c, n):
        s = 0.0
        for k in range(n):
            q[0] += 1e-9
            mm(q, params, M)
            s += M[0, 0]
        return s

    @njit
    def loop_c(q, qd, frc, trq, params, M, c, n):
        s = 0.0
        for k in range(n):
            q[0] += 1e-9
            nl(q, qd, frc, trq, params, c)
            s += c[0]
        return s

    @njit
    def loop_mc(q, qd, frc, trq, params, M, c, n):
        s = 0.0
        for k in range(n):
            q[0] += 1e-9
            mm(q, params, M)
            nl(q, qd, frc, trq, params, c)
            s += M[0, 0] + c[0]
        return s

    @njit
    def loop_fd(q, qd, frc, trq, params, M, c, Q, qdd, y, n):
        s = 0.0
        m = q.shape[0]
        for k in range(n):
            q[0] += 1e-9
            mm(q, params, M)
            nl(q, qd, frc, trq, params, c)
            L = np.linalg.cholesky(M)
            for i in range(m):          # L y = Q - c
                acc = Q[i] - c[i]
                for j in range(i):
                    acc -= L[i, j] * y[j]
                y[i] = acc / L[i, i]
            for i in range(m - 1, -1, -1):  # L^T qdd = y
                acc = y[i]
                for j in range(i + 1, m):
                    acc -= L[j, i] * qdd[j]
                qdd[i] = acc / L[i, i]
            s += qdd[0]
        return s

    Q, qdd, y = np.zeros(nq), np.zeros(nq), np.zeros(nq)
    base = (q, qd, frc, trq, params, M, c)
    for name, fn, args in (("m_us", loop_m, base), ("c_us", loop_c, base), ("mc_us", loop_mc, base),
                           ("fd_us", loop_fd, base + (Q, qdd, y))):
        fn(*args, 10)  # compile the loop
        n = 100
        while True:
            t = time.perf_counter()
            fn(*args, n)
            dt = time.perf_counter() - t
            if dt > 0.2:
                break
            n *= 4
        best = dt
        for _ in range(4):
            t = time.perf_counter()
            fn(*args, n)
            best = min(best, time.perf_counter() - t)
        out[name] = 1e6 * best / n
print(json.dumps(out))
'''


def run_worker(folder: Path, modname: str, mode: str, backend: str, cache_dir: Path) -> dict:
    """One fresh process on `folder`, numba's cache in cache_dir (empty: a cold compile)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), NUMBA_CACHE_DIR=str(cache_dir))
    env.pop("NUMBA_DISABLE_JIT", None)
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", WORKER, str(folder), modname, mode, backend],
                          capture_output=True, text=True, env=env, timeout=3600)
    wall = time.perf_counter() - t
    if proc.returncode:
        raise RuntimeError(f"worker failed for {folder}:\n{proc.stderr[-3000:]}")
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    out["process_s"] = wall
    return out


# ---- main -------------------------------------------------------------------------------
def _row_from(pkg: Path, meta: dict, row: dict, backends, compile_: bool) -> list[dict]:
    """One row per backend: cold compile and cached timings of the package in pkg."""
    if not compile_:
        return [row]
    rows = []
    for backend in backends:
        cache = Path(tempfile.mkdtemp(prefix="mbs_bench_cache_"))
        try:
            modname = f"_bench_{meta['name']}_{backend}"
            cold = run_worker(pkg, modname, "cold", backend, cache)
            cached = run_worker(pkg, modname, "time", backend, cache)
        finally:
            shutil.rmtree(cache, ignore_errors=True)
        rows.append(dict(row, backend=backend, cold_s=cold["first_call_s"],
                         cold_M_s=cold["M_first_s"], cold_c_s=cold["c_first_s"],
                         cold_all_s=cold["all_first_s"], cold_process_s=cold["process_s"],
                         cold_functions_s={k[:-8]: v for k, v in cold.items()
                                           if k.endswith("_first_s") and k != "all_first_s"},
                         cached_s=cached["first_call_s"], m_us=cached["m_us"],
                         c_us=cached["c_us"], mc_us=cached["mc_us"], fd_us=cached["fd_us"]))
    return rows


def _timed_generate(model, out) -> tuple[float, float]:
    """(wall, CPU) seconds of generate(model, out)."""
    t, c = time.perf_counter(), time.process_time()
    generate(model, out)
    return time.perf_counter() - t, time.process_time() - c


def _describe(pkg: Path, kind: str, n, gen_s, gen_cpu_s) -> tuple[dict, dict]:
    meta = json.loads((pkg / "metadata.json").read_text())
    ops = meta["operations"]
    mc = {k: ops["mass_matrix"][k] + ops["nonlinear_terms"][k] for k in ("mul", "add", "call")}
    lines = {p.stem: len(p.read_text().splitlines()) for p in pkg.glob("*.py")}
    return meta, {"kind": kind, "bodies": n, "nq": meta["nq"], "gen_s": gen_s,
                  "gen_cpu_s": gen_cpu_s, "ops_mc": mc,
                  "ops": ops, "lines": lines}


def bench_one(kind: str, n: int, compile_: bool, seed: int, backends) -> list[dict]:
    model = KINDS[kind](n, seed)
    work = Path(tempfile.mkdtemp(prefix=f"mbs_bench_{model.name}_"))
    pkg = work / model.name
    try:
        gen_s, gen_cpu_s = _timed_generate(model, pkg)
        meta, row = _describe(pkg, kind, n, gen_s, gen_cpu_s)
        return _row_from(pkg, meta, row, backends, compile_)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench_registered(name: str, compile_: bool, backends) -> list[dict]:
    """A registered model's committed generated/<name> (its own numba cache is left alone:
    the workers use a fresh one). gen_s: generation of the same files, in this process."""
    from mbs.loader import build_registered
    model = build_registered(name)
    gen_s, gen_cpu_s = _timed_generate(model, None)
    pkg = ROOT / "generated" / name
    meta, row = _describe(pkg, name, len(model.bodies), gen_s, gen_cpu_s)
    return _row_from(pkg, meta, row, backends, compile_)


def table(rows, compile_: bool) -> str:
    head = ["model", "bodies", "nq", "gen [s]", "gen CPU [s]", "M+c mul", "M+c add", "M+c calls",
            "ID ops", "sensors ops"]
    if compile_:
        head += ["backend", "cold M [s]", "cold c [s]", "cold all [s]", "cached load [s]",
                 "M [us]", "c [us]", "M+c [us]", "M+c+chol solve [us]"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        tot = lambda f: sum(r["ops"].get(f, {}).values())
        cells = [r["kind"], r["bodies"], r["nq"], f"{r['gen_s']:.2f}", f"{r['gen_cpu_s']:.2f}",
                 r["ops_mc"]["mul"],
                 r["ops_mc"]["add"], r["ops_mc"]["call"], tot("inverse_dynamics"), tot("sensors")]
        if compile_:
            cells += [r["backend"], f"{r['cold_M_s']:.2f}", f"{r['cold_c_s']:.2f}",
                      f"{r['cold_all_s']:.1f}", f"{r['cached_s']:.2f}", f"{r['m_us']:.2f}",
                      f"{r['c_us']:.2f}", f"{r['mc_us']:.2f}", f"{r['fd_us']:.2f}"]
        out.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="*", default=[5, 10, 20, 30],
                    help="numbers of bodies (none: only --models)")
    ap.add_argument("--kinds", nargs="+", choices=sorted(KINDS), default=["chain", "tree"])
    ap.add_argument("--no-compile", action="store_true",
                    help="only generation time and operation counts (no numba subprocesses)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random models")
    ap.add_argument("--models", nargs="*", default=[], metavar="NAME",
                    help="also registered models, from their committed generated/<name>")
    ap.add_argument("--backends", nargs="+", choices=("llvm", "numba"), default=["llvm", "numba"],
                    help="llvm: the LLVM kernels (kernels.py, what mbs.load uses); numba: the "
                         "numba-compiled Python source")
    ap.add_argument("--json", metavar="FILE", help="also write all results as JSON")
    args = ap.parse_args(argv)
    rows = []
    jobs = [(f"{kind}{n}", lambda kind=kind, n=n: bench_one(kind, n, not args.no_compile,
                                                             args.seed, args.backends))
            for kind in args.kinds for n in args.sizes]
    jobs += [(name, lambda name=name: bench_registered(name, not args.no_compile, args.backends))
             for name in args.models]
    for label, job in tqdm(jobs, desc="models", disable=None):
        for row in job():
            rows.append(row)
            msg = f"{label}: nq {row['nq']}, gen {row['gen_s']:.2f} s (CPU {row['gen_cpu_s']:.2f} s)"
            if not args.no_compile:
                msg += (f", {row['backend']}: cold M {row['cold_M_s']:.2f} s, c {row['cold_c_s']:.2f} s,"
                        f" all {row['cold_all_s']:.1f} s, cached {row['cached_s']:.2f} s, "
                        f"M {row['m_us']:.2f} us, c {row['c_us']:.2f} us, +chol {row['fd_us']:.2f} us")
            print(msg, file=sys.stderr, flush=True)
    print(table(rows, not args.no_compile))
    if not args.no_compile:
        print("\nTimes: cold M, c = first call of mass_matrix, nonlinear_terms in a fresh process "
              "with an empty numba cache; cold all = import + first call of every generated "
              "function; cached = import + first call of M and c in a second process (numba cache). "
              "Per-call times inside an @njit loop; the solve uses np.linalg.cholesky in the loop "
              "plus two triangular substitutions.")
    if args.json:
        Path(args.json).write_text(json.dumps({"python": sys.version.split()[0], "rows": rows},
                                              indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
