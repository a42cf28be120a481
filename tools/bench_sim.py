#!/usr/bin/env python
"""Simulator benchmark: wall time and real-time factor of 15 s at 0.5 ms RK4.

Cases (best of --repeat runs, same machine): the 9-coordinate planar GroundWalker tree
with two point contacts per foot, and the 29-coordinate floating-base CoMan tree with
contact at its sole corners; each with numba hooks (the whole loop compiled) and with the
same hooks as plain Python functions; and both falling freely with no hook (planar-fall,
3d-fall: the free fall that tools/bench_peers.py compares with MuJoCo). Also the loop
overhead per RK4 step: the time of a step minus 4 x the time of one evaluation's
dynamics (sin/cos table, M, c, point kinematics, tree solve) measured alone in a
compiled loop at the same state, and the loop's own cost: the same with the case's
hooks evaluated in the reference too (the hooks' work not counted), each as the
median (and quartiles) of --pairs interleaved triples of 400 steps and their twice
1600 evaluations (:func:`paired_overhead`: the machine's speed drifts by up to 2x
within a day, and by enough within minutes that the difference of two bests, also
given, moved by +-1 us for the CoMan). The hooks declare their contact points
(``--points contact``, the default, as coman_model.plant's do), so the loop and the
dynamics measured alone compute those points' kinematics alone;
``--points all`` declares none (every point, every row of F).

    python tools/bench_sim.py                # everything (the 3D model compiles in about 10 s cold)
    python tools/bench_sim.py --cases planar --t-end 5
    python tools/bench_sim.py --cases planar 3d --points all   # every point computed
    python tools/bench_sim.py --cases 3d 3d-fall --python-t-end 0 --clock cpu  # loop costs
    python tools/bench_sim.py --cold --cases 3d  # first simulate() with empty caches, per backend
    python tools/bench_sim.py --walk             # the GroundWalker walk with the reflex controller

--cold: the first simulate() (10 steps) in a fresh process with empty numba and loop
caches (NUMBA_CACHE_DIR, MBS_CACHE_DIR), once with the LLVM kernels (MBS_BACKEND=llvm,
the default) and once with the numba-compiled Python functions (MBS_BACKEND=numba);
--backends llvm keeps the first only.

--readme: the README's main command, ``tools/walk.py --t-end 10 --out DIR`` (the shipped
gait, with its plots), in a fresh process with empty caches, --repeat times: the tool's
own figures (its loop: the first simulate() with its compile; its total) and the
process's wall and CPU time (user + system, of the process and its children). CPU time
moves less than wall time on a shared machine; compare runs made in the same period.
``--aside both`` times it with and without the helper process that compiles the
hooks aside (mbs.aside), interleaved.

    python tools/bench_sim.py --readme --repeat 2 --aside both

--walk: the wall time of a 15 s (--t-end) GroundWalker walk under the reflex controller
(coman_model.walking.walk: Table 5.2, seed 0, SEAs; 0.5 ms RK4, 1 ms controller with 20
muscle sub-steps, records every 2 ms), with the fall stop disabled so that every run
simulates the whole time; best of --repeat runs after a compiling warm-up.
--walk --gait FILE: the same for a gait file's walk, what a gait optimisation evaluates
(coman_model.optimize.evaluate.build_walk, noise seed --seed; its own RK4 step: the
shipped coman_model/params/walk.json runs at 0.125 ms, 120,000 steps in 15 s).

    python tools/bench_sim.py --walk --gait coman_model/params/walk.json

--clock cpu: time the runs and the dynamics loop by the CPU time of this thread
(time.thread_time) instead of the wall clock: on a shared machine the wall time of a
short run also counts the time the process waits for a core (compile and first-call
times stay wall times).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import mbs  # noqa: E402
from mbs.data import MbsData  # noqa: E402
from mbs.dirdyn import Stepper, simulate  # noqa: E402
from mbs.hooks import Hooks, no_ext_forces, no_joint_forces  # noqa: E402


@njit(cache=True)
def penalty_contact(t, P, R, V, OM, ux, user, F):
    """Vertical spring-damper and viscous friction at the points listed in user[2:]
    (a stand-in for the ground contact, stable at 0.5 ms)."""
    k, c = user[0], user[1]
    for j in range(2, user.shape[0]):
        i = int(user[j])
        pen = -P[i, 2]
        if pen > 0.0:
            fz = k * pen - c * V[i, 2]
            if fz < 0.0:
                fz = 0.0
            F[i, 0] = -0.05 * c * V[i, 0]
            F[i, 1] = -0.05 * c * V[i, 1]
            F[i, 2] = fz


@njit(cache=True)
def joint_pd(t, q, qd, ux, user, Qq):
    """Stiff PD on the actuated joints (all but the first 6 floating-base ones, or 3 in 2D)."""
    n0 = 3 if q.shape[0] < 12 else 6
    for i in range(n0, q.shape[0]):
        Qq[i] = -300.0 * q[i] - 1.0 * qd[i]


@njit  # not cached: specialised on the functions it is given, it would never hit (mbs.loop)
def _dynamics_loop(tr, mm, nl, pk, ts, jf, ef, n, q, trig, qd, params, M, c, frc, trq, P, R,
                   V, OM, x, ux, user, F, Qq):
    """n evaluations of the dynamics, with the hooks jf (joint forces) and ef (point
    forces) called as mbs.loop calls them (point forces after the point kinematics,
    joint forces before M and c). With mbs.hooks' do-nothing hooks (NO_HOOKS): the
    dynamics alone; with a case's own: the reference of the loop's own cost."""
    for _ in range(n):
        tr(q, trig)  # the table of sin q, cos q, once, as mbs.loop._evaluate
        pk(q, trig, qd, params, P, R, V, OM)
        ef(0.0, P, R, V, OM, ux, user, F)
        jf(0.0, q, qd, ux, user, Qq)
        mm(q, trig, params, M)
        nl(q, trig, qd, frc, trq, params, c)
        for i in range(q.shape[0]):
            x[i] = Qq[i] - c[i]
        ts(M, x)  # the model's tree_solve (LTDL factor + solve), as mbs.loop._solve_tree


#: the hooks of the dynamics alone (joint forces, point forces): mbs.hooks' defaults
NO_HOOKS = (no_joint_forces, no_ext_forces)


#: the clock of the timed runs and of dynamics_cost (--clock)
CLOCKS = {"wall": time.perf_counter, "cpu": time.thread_time}
clock = CLOCKS["wall"]


def _dynamics_args(eq, points=None, state=None, user=None):
    """The model's functions and the arrays of :func:`_dynamics_loop` (the hooks go
    between them); points as :func:`dynamics_cost`; state: (q, qd) to evaluate at
    (None: eq.q0 at rest); user: the hooks' user array."""
    m = eq.compiled
    q, qd = (eq.q0.copy(), np.zeros(eq.nq)) if state is None else (state[0].copy(), state[1].copy())
    functions = (m.joint_trig, m.mass_matrix_trig, m.nonlinear_terms_trig,
                 eq.point_kinematics_for(points), m.tree_solve)
    arrays = (q, np.zeros((2, eq.nq)), qd, eq.params, np.zeros((eq.nq, eq.nq)), np.zeros(eq.nq), np.zeros((eq.nbody, 3)),
              np.zeros((eq.nbody, 3)), np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3, 3)),
              np.zeros((eq.npt, 3)), np.zeros((eq.npt, 3)), np.zeros(eq.nq),
              np.zeros(0), np.zeros(0) if user is None else user, np.zeros((eq.npt, 6)),
              np.zeros(eq.nq))
    return functions, arrays


def dynamics_cost(eq, repeat=20000, points=None, state=None):
    """Seconds per (sin/cos table + point kinematics + M + c + tree solve), compiled loop;
    points: the names of the points whose kinematics are computed (None: every point),
    the kernel the loop calls for hooks that declare them (mbs.hooks.Hooks.points);
    state: (q, qd) to evaluate at (None: eq.q0 at rest). The C library's sin and cos
    take a shorter path for an argument of 0, which the joint angles of eq.q0 mostly
    are: the CoMan's dynamics took 2.64 us at q0 and 2.71 us at a state of a run
    (2026-12-21), 0.25 us of an RK4 step, which the loop overhead would have counted."""
    functions, arrays = _dynamics_args(eq, points, state)
    _dynamics_loop(*functions, *NO_HOOKS, 10, *arrays)
    best = np.inf
    for _ in range(5):
        t = clock()
        _dynamics_loop(*functions, *NO_HOOKS, repeat, *arrays)
        best = min(best, (clock() - t) / repeat)
    return best


#: case -> (model, contact points); None: the free fall of issue 10's MuJoCo comparison
#: (tools/bench_peers.py), no hook and no point declared (the loop computes none)
CASES = {
    "planar": ("coman_groundwalker", ["r_heel", "r_ball", "l_heel", "l_ball"]),
    "3d": ("coman", [f"{s}_sole_{a}_{b}" for s in "rl" for a in ("front", "back") for b in ("left", "right")]),
    "planar-fall": ("coman_groundwalker", None),
    "3d-fall": ("coman", None),
}


#: --points: which points the cases' hooks declare (mbs.hooks.Hooks.points): their
#: contact points, as coman_model.plant does (the loop computes and applies those alone),
#: or none, so that the loop computes every point and scans every row of F
POINT_SETS = ("contact", "all")


def _declared(points, point_set):
    """The points the hooks declare for --points point_set (None: every point); a free
    fall (points None) declares none."""
    if points is None:
        return ()
    return tuple(points) if point_set == "contact" else None


def _case_hooks(eq, points, python_hooks=False, point_set="contact"):
    """The case's PD and contact hooks on these contact points (numba or plain Python);
    points None: a free fall, no hook."""
    if points is None:
        return Hooks(points=())
    user = np.array([5e4, 500.0] + [eq.point_index(p) for p in points], dtype=float)
    jf, ef = (joint_pd.py_func, penalty_contact.py_func) if python_hooks else (joint_pd, penalty_contact)
    return Hooks(joint_forces=jf, ext_forces=ef, user=user, points=_declared(points, point_set))


def _initial(eq):
    """The state each timed run starts from: the model's q0, the CoMan 2 mm higher."""
    data = MbsData(eq)
    if "FB_T3" in eq.joints:
        data.set(FB_T3=eq.q0[eq.joint_index("FB_T3")] + 0.002)
    return data


def run_case(name, t_end, dt, python_hooks, point_set="contact", repeat=1, between=None):
    model, points = CASES[name]
    eq = mbs.load(model)
    hooks = _case_hooks(eq, points, python_hooks, point_set)
    simulate(MbsData(eq), hooks, t_end=10 * dt, dt=dt, progress=False)  # compile / warm up
    wall = np.inf
    for _ in range(repeat):  # the best of `repeat` runs from the same state
        t0 = clock()
        run = simulate(_initial(eq), hooks, t_end=t_end, dt=dt, save_every=20, progress=False)
        wall = min(wall, clock() - t0)
        if between is not None:  # e.g. the dynamics measured alone, interleaved with the runs
            between(eq, run)
    steps = run.meta["steps"]
    return eq, wall, steps, run


def paired_overhead(name, dt, point_set="contact", pairs=100, steps=400):
    """The loop's cost per RK4 step [s], each as (median, first quartile, third
    quartile) over `pairs` interleaved triples: `steps` steps of the case's run
    (mbs.dirdyn.Stepper, the compiled loop simulate() runs, nothing recorded), then
    4 x `steps` evaluations of its dynamics alone at the state the steps ended in, then
    as many of its dynamics and its hooks (:func:`_dynamics_loop`); every other
    triple times these two before its steps, at the state the triple before ended in,
    so that a steady drift of the machine favours neither side. Returns
    (overhead, own): a step minus its dynamics (the loop and its hooks), and a step minus
    its dynamics and hooks (the loop's own cost: state copies, clears, the transfer of
    the point forces, the NaN guard, the RK4 stages); the same for a case without
    hooks. A triple takes some 15 ms, so the machine's drift (which moved a
    best-of-runs reference by 0.3 us, four times that in the difference) cancels within
    it. The run goes on from triple to triple (100 x 400 steps: 20 s simulated at
    0.5 ms)."""
    model, points = CASES[name]
    eq = mbs.load(model)
    hooks = _case_hooks(eq, points, False, point_set)
    stepper = Stepper(_initial(eq), hooks, dt=dt)
    functions, arrays = _dynamics_args(eq, _declared(points, point_set), user=hooks.user)
    q, qd = arrays[0], arrays[2]
    with_hooks = points is not None
    case_hooks = (hooks.joint_forces, hooks.ext_forces) if with_hooks else NO_HOOKS
    stepper.advance(10)
    _dynamics_loop(*functions, *NO_HOOKS, 10, *arrays)
    _dynamics_loop(*functions, *case_hooks, 10, *arrays)

    def references():
        t = clock()
        _dynamics_loop(*functions, *NO_HOOKS, 4 * steps, *arrays)
        t_dyn = clock() - t
        if with_hooks:
            _dynamics_loop(*functions, *case_hooks, 4 * steps, *arrays)
        return t_dyn, (clock() - t - t_dyn) if with_hooks else t_dyn

    diffs, own = np.empty(pairs), np.empty(pairs)
    for k in range(pairs):
        if k % 2:
            t_dyn, t_hooks = references()
        t0 = clock()
        stepper.advance(steps)
        t_steps = clock() - t0
        q[:], qd[:] = stepper.q, stepper.qd
        if not k % 2:
            t_dyn, t_hooks = references()
        diffs[k] = (t_steps - t_dyn) / steps
        own[k] = (t_steps - t_hooks) / steps
    return (tuple(np.percentile(diffs, [50, 25, 75])), tuple(np.percentile(own, [50, 25, 75])))


def cold_worker(case, dt):
    """In this (fresh) process: seconds to load the model and run the first simulate()."""
    t = time.perf_counter()
    model, points = CASES[case]
    eq = mbs.load(model)
    hooks = _case_hooks(eq, points, point_set="all")
    t_load = time.perf_counter()
    simulate(MbsData(eq), hooks, t_end=10 * dt, dt=dt, progress=False)
    end = time.perf_counter()
    print(json.dumps({"load_s": t_load - t, "first_simulate_s": end - t_load,
                      "compiled": eq.compiled.__name__}))


#: --aside: whether the helper that compiles the hooks aside (mbs.aside) may run, per run
ASIDE_MODES = {"on": [True], "off": [False], "both": [True, False]}


def cold_simulate(case, backend, dt, aside=True) -> dict:
    """cold_worker in a fresh process with empty caches; its timings and the process wall
    time (aside=False: MBS_COMPILE_ASIDE=0, no helper process compiles the hooks)."""
    with tempfile.TemporaryDirectory(prefix="mbs_cold_") as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=f"{tmp}/numba", MBS_CACHE_DIR=f"{tmp}/mbs",
                   MBS_BACKEND=backend, PYTHONPATH=str(Path(__file__).resolve().parent.parent),
                   MBS_COMPILE_ASIDE="1" if aside else "0")
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, __file__, "--cold-worker", case, "--dt", str(dt)],
                              capture_output=True, text=True, env=env, timeout=3600)
        wall = time.perf_counter() - t
    if proc.returncode:
        raise RuntimeError(f"cold run of {case} ({backend}) failed:\n{proc.stderr[-3000:]}")
    return dict(json.loads(proc.stdout.strip().splitlines()[-1]), process_s=wall)


def main_cold(args):
    rows = []
    modes = ASIDE_MODES[args.aside]
    for case in args.cases:
        for backend in args.backends:
            for aside in modes:
                r = dict(cold_simulate(case, backend, args.dt, aside), case=case,
                         backend_requested=backend, aside="on" if aside else "off")
                print(f"{case} {backend}, aside {r['aside']}: load {r['load_s']:.1f} s, first "
                      f"simulate() {r['first_simulate_s']:.1f} s, process {r['process_s']:.1f} s",
                      file=sys.stderr)
                rows.append(r)
    print("| case | backend | hooks compiled aside | load [s] | first simulate() [s] | process [s] |")
    print("|---|---|---|---:|---:|---:|")
    for r in rows:
        print(f"| {r['case']} | {r['backend_requested']} | {r['aside']} | {r['load_s']:.1f} | "
              f"{r['first_simulate_s']:.1f} | {r['process_s']:.1f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


def readme_command(t_end=10.0, aside=True) -> dict:
    """The README's main command (tools/walk.py --t-end T --out DIR) in a fresh process
    with empty numba and loop caches: the tool's loop and total time [s] (what it
    prints), the process wall and CPU time [s] (the CPU time includes the helper that
    compiles the hooks aside, mbs.aside; aside=False: MBS_COMPILE_ASIDE=0, one process
    compiles everything)."""
    import re
    import resource
    root = Path(__file__).resolve().parent.parent
    with tempfile.TemporaryDirectory(prefix="mbs_readme_") as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=f"{tmp}/numba", MBS_CACHE_DIR=f"{tmp}/mbs",
                   PYTHONPATH=str(root), MBS_COMPILE_ASIDE="1" if aside else "0")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, str(root / "tools" / "walk.py"), "--t-end",
                               str(t_end), "--out", f"{tmp}/run"], capture_output=True,
                              text=True, env=env, cwd=root, timeout=3600)
        wall = time.perf_counter() - t
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    found = re.search(r"loop ([0-9.]+) s, total ([0-9.]+) s", proc.stdout)
    if proc.returncode or not found:
        raise RuntimeError(f"tools/walk.py failed:\n{proc.stdout[-2000:]}{proc.stderr[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return dict(loop_s=float(found[1]), total_s=float(found[2]), process_s=wall, cpu_s=cpu)


def main_readme(args):
    rows = []
    modes = ASIDE_MODES[args.aside]
    for k in range(args.repeat):
        for aside in modes:  # interleaved
            load = os.getloadavg()[0]
            r = dict(readme_command(aside=aside), load=load, run=k + 1,
                     aside="on" if aside else "off")
            print(f"run {k + 1}, aside {r['aside']}: loop {r['loop_s']:.1f} s, total "
                  f"{r['total_s']:.1f} s, process {r['process_s']:.1f} s wall, "
                  f"{r['cpu_s']:.1f} s CPU (load before {load:.1f})", file=sys.stderr)
            rows.append(r)
    print("| run | hooks compiled aside | tool loop (first simulate()) [s] | tool total [s] | "
          "process wall [s] | process CPU [s] | load before |")
    print("|---:|---|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r['run']} | {r['aside']} | {r['loop_s']:.1f} | {r['total_s']:.1f} | "
              f"{r['process_s']:.1f} | {r['cpu_s']:.1f} | {r['load']:.1f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


def walk_case(args):
    """(data, hooks, dt, label) of the walk to time, its fall stop disabled."""
    if args.gait is None:
        from coman_model import walking
        data, hooks, _ = walking.walk(fall_z=-1e9)
        return data, hooks, args.dt, "GroundWalker, reflex controller"
    from coman_model import plant
    from coman_model.optimize.evaluate import build_walk
    from coman_model.optimize.gaitfile import load_gait
    reflex, settings, _ = load_gait(args.gait)
    data, hooks, _, dt = build_walk(reflex, settings, seed=args.seed)
    hooks.user[plant.U_FALL_Z] = plant.NEVER
    return data, hooks, dt, f"{Path(args.gait).name} ({settings.walker}, seed {args.seed})"


def main_walk(args):
    data, hooks, dt, label = walk_case(args)
    t = time.perf_counter()
    simulate(data, hooks, t_end=10 * dt, dt=dt, progress=False)  # compile / warm up
    first = time.perf_counter() - t
    walls = []
    save_every = max(1, int(round(2e-3 / dt)))
    for _ in range(args.repeat):
        data, hooks, dt, _ = walk_case(args)
        t = clock()
        run = simulate(data, hooks, t_end=args.t_end, dt=dt, save_every=save_every,
                       progress=False)
        walls.append(run.meta["wall_time"] if args.clock == "wall" else clock() - t)
    best = min(walls)
    row = dict(case="walk", clock=args.clock, gait=args.gait, t_end=args.t_end, dt=dt, first_simulate_s=first,
               walls_s=walls, best_s=best, rtf=args.t_end / best, steps=run.meta["steps"],
               step_us=best / run.meta["steps"] * 1e6, stop_reason=run.meta["stop_reason"])
    print("| walk | simulated [s] | RK4 step [ms] | first simulate() [s] | best wall [s] | "
          "real-time factor | per step [us] |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    print(f"| {label} | {args.t_end:g} | {dt * 1e3:g} | {first:.1f} | {best:.3f} | "
          f"{row['rtf']:.0f} | {row['step_us']:.2f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(row, indent=1))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--t-end", type=float, default=15.0, help="simulated seconds (default 15)")
    ap.add_argument("--dt", type=float, default=5e-4)
    ap.add_argument("--python-t-end", type=float, default=1.0,
                    help="simulated seconds for the Python-hook runs (scaled to --t-end in the "
                    "table; 0: none)")
    ap.add_argument("--pairs", type=int, default=100,
                    help="loop overhead and the loop's own cost: interleaved triples of 400 "
                    "steps, their dynamics alone and their dynamics with the hooks "
                    "(paired_overhead; the table gives the median and quartiles; "
                    "default 100, 0: none)")
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("--cold", action="store_true",
                    help="time the first simulate() with empty caches, LLVM kernels vs numba")
    ap.add_argument("--backends", nargs="+", default=["llvm", "numba"], choices=["llvm", "numba"],
                    help="--cold: the backends to time (default both)")
    ap.add_argument("--walk", action="store_true",
                    help="time the 15 s GroundWalker walk with the reflex controller")
    ap.add_argument("--readme", action="store_true",
                    help="time the README's main command from empty caches (tools/walk.py "
                         "--t-end 10), --repeat times")
    ap.add_argument("--aside", choices=["on", "off", "both"], default="on",
                    help="--readme, --cold: compile the hooks aside in a second process "
                         "(mbs.aside; on, the default, as a user's run does), not (off: "
                         "MBS_COMPILE_ASIDE=0), or both, interleaved")
    ap.add_argument("--repeat", type=int, default=3, help="the cases (numba hooks) and "
                    "--walk: timed runs, best kept; --readme: runs (default 3)")
    ap.add_argument("--gait", metavar="FILE", help="--walk: a gait file's walk (e.g. "
                    "coman_model/params/walk.json) instead of walking.walk()")
    ap.add_argument("--seed", type=int, default=3, help="--walk --gait: noise seed (default 3)")
    ap.add_argument("--clock", choices=list(CLOCKS), default="wall",
                    help="timed runs and dynamics loop: wall clock (default) or this "
                    "thread's CPU time")
    ap.add_argument("--points", choices=POINT_SETS, default="contact",
                    help="the cases' hooks declare their contact points (contact, the default, "
                    "as coman_model.plant's do: the loop computes and applies those alone, and "
                    "the dynamics measured alone use the same point kernel) or none (all: every "
                    "point computed and every row of F scanned, the definition before "
                    "2026-12-21)")
    ap.add_argument("--cold-worker", metavar="CASE", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.python_t_end < 0:
        ap.error(f"--python-t-end must be 0 (no Python-hook run) or positive, got {args.python_t_end}")
    if args.pairs < 0:
        ap.error(f"--pairs must be 0 (no paired overhead) or positive, got {args.pairs}")
    global clock
    clock = CLOCKS[args.clock]
    if args.cold_worker:
        return cold_worker(args.cold_worker, args.dt)
    if args.cold:
        return main_cold(args)
    if args.walk:
        return main_walk(args)
    if args.readme:
        return main_readme(args)
    rows = []
    for case in args.cases:
        points = _declared(CASES[case][1], args.points)
        costs = []  # the dynamics alone, measured after each timed run at the state it
        # ended in: the best of both then comes from the same minutes of a machine whose
        # speed drifts, and the dynamics are evaluated where the loop evaluates them
        eq, wall, steps, run = run_case(
            case, args.t_end, args.dt, False, args.points, args.repeat,
            between=lambda eq, run: costs.append(dynamics_cost(
                eq, points=points, state=(run.q[-1], run.qd[-1]))))
        per_eval = min(costs)
        overhead = wall / steps - 4 * per_eval
        paired, own = (paired_overhead(case, args.dt, args.points, args.pairs) if args.pairs
                       else ((float("nan"),) * 3,) * 2)
        if args.python_t_end > 0:
            _, wall_py, steps_py, _ = run_case(case, args.python_t_end, args.dt, True, args.points)
            scale = steps / steps_py
        else:  # --python-t-end 0: no Python-hook run
            wall_py, scale = float("nan"), 1.0
        rows.append(dict(case=case, clock=args.clock, points=args.points, model=eq.name, nq=eq.nq, t_end=args.t_end, steps=steps,
                         wall_numba=wall, rtf_numba=args.t_end / wall, wall_python=wall_py * scale,
                         rtf_python=args.t_end / (wall_py * scale), dynamics_us=per_eval * 1e6,
                         step_us=wall / steps * 1e6, loop_overhead_us=paired[0] * 1e6,
                         loop_overhead_quartiles_us=[paired[1] * 1e6, paired[2] * 1e6],
                         loop_own_us=own[0] * 1e6,
                         loop_own_quartiles_us=[own[1] * 1e6, own[2] * 1e6],
                         overhead_of_bests_us=overhead * 1e6,
                         final_height=float(run.q[-1, eq.joint_index("FB_T3")])))
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"\n15 s-type runs: t_end = {args.t_end} s, dt = {args.dt * 1e3:g} ms RK4 "
          f"(Python-hook runs: {args.python_t_end} s, scaled); points: {args.points} "
          f"({'the hooks declare their contact points' if args.points == 'contact' else 'every point'})\n")
    print("| case | nq | numba hooks wall [s] | real-time factor | Python hooks wall [s] | "
          "real-time factor | ratio | one evaluation's dynamics [us] | RK4 step [us] | "
          "loop overhead per step, paired [us] | loop's own cost (hooks in the reference), "
          "paired [us] | step - 4 x dynamics, bests [us] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        q, o = r["loop_overhead_quartiles_us"], r["loop_own_quartiles_us"]
        print(f"| {r['case']} ({r['model']}) | {r['nq']} | {r['wall_numba']:.3f} | {r['rtf_numba']:.0f} | "
              f"{r['wall_python']:.1f} | {r['rtf_python']:.2f} | {r['wall_python'] / r['wall_numba']:.0f}x | "
              f"{r['dynamics_us']:.2f} | {r['step_us']:.2f} | {r['loop_overhead_us']:.2f} "
              f"({q[0]:.2f}-{q[1]:.2f}) | {r['loop_own_us']:.2f} ({o[0]:.2f}-{o[1]:.2f}) | "
              f"{r['overhead_of_bests_us']:.2f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
