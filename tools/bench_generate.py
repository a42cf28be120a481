"""Benchmark the mbs generator: generation time, operation counts, numba compile times
and compiled per-call cost, for serial chains and random floating-base trees.

For every model kind and size:
  gen_s       wall time of mbs.symbolic.generate (all functions, in this process)
  M+c ops     multiplications / additions / calls of mass_matrix + nonlinear_terms
              (from the generated metadata; other functions' counts go to --json)
  cold_s      fresh subprocess, fresh folder (empty numba cache): import + first call of
              mass_matrix and nonlinear_terms (= numba cold compile of both)
  cached_s    second fresh subprocess on the same folder: import + first call (cache load)
  M+c_us      compiled per-call time of mass_matrix + nonlinear_terms, measured inside an
              @njit loop (no Python call overhead)
  fd_us       same loop plus a dense Cholesky solve qdd = M^-1 (Q - c): np.linalg.cholesky
              inside the njit loop, then two triangular substitutions written as loops

Example: python tools/bench_generate.py --sizes 5 10 --no-compile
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
import importlib.util, json, sys, time
t0 = time.perf_counter()
import numpy as np
from numba import njit
folder, modname, mode = sys.argv[1], sys.argv[2], sys.argv[3]
t_imp0 = time.perf_counter()
spec = importlib.util.spec_from_file_location(modname, folder + "/__init__.py",
                                              submodule_search_locations=[folder])
pkg = importlib.util.module_from_spec(spec)
sys.modules[modname] = pkg
spec.loader.exec_module(pkg)
meta = json.load(open(folder + "/metadata.json"))
nq, nb = meta["nq"], len(meta["bodies"])
params = np.array(meta["param_values"])
rng = np.random.default_rng(0)
q, qd = rng.uniform(-1, 1, nq), rng.normal(size=nq)
frc, trq = np.zeros((nb, 3)), np.zeros((nb, 3))
M, c = np.zeros((nq, nq)), np.zeros(nq)
pkg.mass_matrix(q, params, M)
pkg.nonlinear_terms(q, qd, frc, trq, params, c)
out = {"first_call_s": time.perf_counter() - t_imp0}
if mode == "time":
    mm, nl = pkg.mass_matrix, pkg.nonlinear_terms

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
    for name, fn, args in (("mc_us", loop_mc, (q, qd, frc, trq, params, M, c)),
                           ("fd_us", loop_fd, (q, qd, frc, trq, params, M, c, Q, qdd, y))):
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
        for _ in range(2):
            t = time.perf_counter()
            fn(*args, n)
            best = min(best, time.perf_counter() - t)
        out[name] = 1e6 * best / n
print(json.dumps(out))
'''


def run_worker(folder: Path, modname: str, mode: str) -> dict:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    env.pop("NUMBA_DISABLE_JIT", None)
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", WORKER, str(folder), modname, mode],
                          capture_output=True, text=True, env=env, timeout=3600)
    wall = time.perf_counter() - t
    if proc.returncode:
        raise RuntimeError(f"worker failed for {folder}:\n{proc.stderr[-3000:]}")
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    out["process_s"] = wall
    return out


# ---- main -------------------------------------------------------------------------------
def bench_one(kind: str, n: int, compile_: bool, seed: int) -> dict:
    model = KINDS[kind](n, seed)
    work = Path(tempfile.mkdtemp(prefix=f"mbs_bench_{model.name}_"))
    pkg = work / model.name
    try:
        t = time.perf_counter()
        generate(model, pkg)
        gen_s = time.perf_counter() - t
        meta = json.loads((pkg / "metadata.json").read_text())
        ops = meta["operations"]
        mc = {k: ops["mass_matrix"][k] + ops["nonlinear_terms"][k] for k in ("mul", "add", "call")}
        lines = {p.stem: len(p.read_text().splitlines()) for p in pkg.glob("*.py")}
        row = {"kind": kind, "bodies": n, "nq": meta["nq"], "gen_s": gen_s, "ops_mc": mc,
               "ops": ops, "lines": lines}
        if compile_:
            modname = f"_bench_{model.name}"
            cold = run_worker(pkg, modname, "cold")
            cached = run_worker(pkg, modname, "time")
            row.update(cold_s=cold["first_call_s"], cold_process_s=cold["process_s"],
                       cached_s=cached["first_call_s"], mc_us=cached["mc_us"],
                       fd_us=cached["fd_us"])
        return row
    finally:
        shutil.rmtree(work, ignore_errors=True)


def table(rows, compile_: bool) -> str:
    head = ["model", "bodies", "nq", "gen [s]", "M+c mul", "M+c add", "M+c calls",
            "ID ops", "sensors ops"]
    if compile_:
        head += ["cold compile [s]", "cached load [s]", "M+c [us]", "M+c+chol solve [us]"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        tot = lambda f: sum(r["ops"].get(f, {}).values())
        cells = [r["kind"], r["bodies"], r["nq"], f"{r['gen_s']:.2f}", r["ops_mc"]["mul"],
                 r["ops_mc"]["add"], r["ops_mc"]["call"], tot("inverse_dynamics"), tot("sensors")]
        if compile_:
            cells += [f"{r['cold_s']:.1f}", f"{r['cached_s']:.2f}", f"{r['mc_us']:.2f}",
                      f"{r['fd_us']:.2f}"]
        out.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20, 30], help="numbers of bodies")
    ap.add_argument("--kinds", nargs="+", choices=sorted(KINDS), default=["chain", "tree"])
    ap.add_argument("--no-compile", action="store_true",
                    help="only generation time and operation counts (no numba subprocesses)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random models")
    ap.add_argument("--json", metavar="FILE", help="also write all results as JSON")
    args = ap.parse_args(argv)
    rows = []
    for kind in args.kinds:
        for n in args.sizes:
            row = bench_one(kind, n, not args.no_compile, args.seed)
            rows.append(row)
            msg = f"{kind}{n}: nq {row['nq']}, gen {row['gen_s']:.2f} s"
            if not args.no_compile:
                msg += (f", cold {row['cold_s']:.1f} s, cached {row['cached_s']:.2f} s, "
                        f"M+c {row['mc_us']:.2f} us, +chol {row['fd_us']:.2f} us")
            print(msg, file=sys.stderr, flush=True)
    print(table(rows, not args.no_compile))
    if not args.no_compile:
        print("\nTimes: cold = import + first call of mass_matrix and nonlinear_terms in a fresh "
              "process on a fresh folder; cached = the same in a second process (numba cache). "
              "Per-call times inside an @njit loop; the solve uses np.linalg.cholesky in the loop "
              "plus two triangular substitutions.")
    if args.json:
        Path(args.json).write_text(json.dumps({"python": sys.version.split()[0], "rows": rows},
                                              indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
