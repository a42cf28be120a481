#!/usr/bin/env python
"""Where the time of one RK4 step of a reflex-controlled walk goes.

Each piece of a step is timed alone, compiled, called many times in a row on a
realistic state: the state (q, qd, ux and the whole user array: contact anchors,
controller state, delay lines) reached after --t-state seconds of the walk itself. The
pieces are the ones the compiled loop (mbs.loop) calls, with the counts per step of an
RK4 step (4 evaluations, one post-step update, the controller every controller period,
a record every save_every steps):

* generated kernels: the sin/cos table (joint_trig), point kinematics, M (mass_matrix),
  c (nonlinear_terms) (their _trig variants, as the loop calls them), and the
  solve for the accelerations (mbs.loop._solve_tree: the model's tree_solve, the LTDL
  factorisation and solve written out; or _solve_accelerations);
* loop bookkeeping: state load/store, clears, force transfer to the bodies, NaN checks,
  RK4 stage inputs and combination;
* plant hooks (coman_model.plant, sea, ground): contact law, SEA/ideal torques and
  motor derivatives, soft limits, the discrete contact update;
* the controller hook (coman_model.interface.walk_controller: sensors, controller.step
  with its 20 muscle sub-steps per period), the record and stop hooks.

The full step (the whole 15 s walk, wall time / steps) is measured too; what the pieces
do not explain (calls, cache effects, the loop's own control flow) is the last row.

    python tools/profile_walk.py                      # the GroundWalker walk (walking.walk)
    python tools/profile_walk.py --gait coman_model/params/walk.json   # a gait file's walk
    python tools/profile_walk.py --json prof.json

Times are best-of --repeat batches of --calls calls (µs per call), so they are floor
values on a loaded machine.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from mbs.dirdyn import loop_module, loop_structure, make_workspace, simulate  # noqa: E402


_RUNNERS = {}


def _calls(fn, n_args):
    """A compiled loop (n, keep, saved, *args) of n calls of fn(*args), copying `saved`
    back into `keep` before each call (for the hooks that change a discrete state: each
    call then starts from the same one). fn is a constant of the loop, so that it is
    called, or inlined (mbs.loop's inline="always" pieces), as in mbs.loop."""
    key = (fn, n_args)
    if key in _RUNNERS:
        return _RUNNERS[key]
    # one explicit call per argument count: numba inlines no call with *args, and an
    # inline="always" piece (the kernels' wrappers, mbs.loop's) cannot be called with *args
    src = "def call(a):\n    fn(" + ", ".join(f"a[{i}]" for i in range(n_args)) + ")\n"
    ns = {"fn": fn}
    exec(src, ns)
    call = njit(inline="always", _nrt=False)(ns["call"])

    # _nrt=False as mbs.loop's: with reference counting, numba increfs and decrefs each
    # of the workspace's 49 arrays around an inlined piece that takes it (~0.5 µs)
    @njit(_nrt=False)
    def run(n, keep, saved, *args):
        for _ in range(n):
            for i in range(keep.shape[0]):
                keep[i] = saved[i]
            call(args)
    _RUNNERS[key] = run
    return run


@njit
def _copy_only(n, keep, saved):
    for _ in range(n):
        for i in range(keep.shape[0]):
            keep[i] = saved[i]


def _best(run, calls, repeat):
    """Best-of-repeat seconds per call of run(calls)."""
    run(10)
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        run(calls)
        best = min(best, (time.perf_counter() - t) / calls)
    return best


def build(args):
    """(data, hooks, dt) of the walk to profile, the fall stop disabled."""
    if args.gait:
        from coman_model.optimize.evaluate import build_walk
        from coman_model.optimize.gaitfile import load_gait
        reflex, settings, _ = load_gait(args.gait)
        data, hooks, _, dt = build_walk(reflex, settings, seed=args.seed)
    else:
        from coman_model import walking
        data, hooks, _ = walking.walk(seed=args.seed)
        dt = 5e-4
    from coman_model import plant
    hooks.user[plant.U_FALL_Z] = plant.NEVER
    return data, hooks, dt


def profile(args):
    data, hooks, dt = build(args)
    eq = data.eq
    t_first = time.perf_counter()
    simulate(data, hooks, t_end=args.t_state, dt=dt, save_every=4, progress=False)
    t_first = time.perf_counter() - t_first
    # the state after t_state: data holds q, qd, ux; hooks.user the discrete state
    w = make_workspace(data, hooks)
    loop = loop_module(eq, hooks, loop_structure(w))  # the loop simulate() ran
    lp = vars(loop)
    t = float(data.t)
    ny = 2 * w.iu.shape[0] + w.ux.shape[0]
    y = np.concatenate([w.q[w.iu], w.qd[w.iu], w.ux])
    ydot, stage, K = np.zeros(ny), np.zeros(ny), np.zeros((4, ny))
    ctrl_every = max(1, int(round(hooks.controller_period / dt)))
    save_every = max(1, int(round(2e-3 / dt)))
    # one evaluation first: every array of w at its consistent value
    loop._evaluate(t, y, ydot, w)
    for j in range(4):
        K[j] = ydot
    m = eq.compiled
    hk = hooks.resolved()
    n, r = args.calls, args.repeat

    empty = np.zeros(0)

    def timed(fn, *a):
        return _best(lambda c: _calls(fn, len(a))(c, empty, empty, *a), n, r)

    def timed_restoring(fn, keep, *a):
        """timed(fn, *a), `keep` (an array fn changes) restored before each call."""
        saved = keep.copy()
        cost = _best(lambda c: _calls(fn, len(a))(c, keep, saved, *a), n, r)
        copy = _best(lambda c: _copy_only(c, keep, saved), n, r)
        keep[:] = saved
        return max(cost - copy, 0.0)

    rows = []  # (group, piece, seconds per call, calls per step)

    def add(group, piece, sec, per_step):
        rows.append((group, piece, sec, per_step))

    rec_t = np.zeros(1)
    nq = eq.nq
    recs = (rec_t, np.zeros((1, nq)), np.zeros((1, nq)), np.zeros((1, nq)), np.zeros((1, nq)),
            np.zeros((1, nq)), np.zeros((1, w.ux.shape[0])),
            np.zeros((1, int(sum(hooks.channels.values())))))
    ev = 4.0
    # 4 per step: with a step_update hook, the 4 evaluations and the post-step update
    # less the first evaluation's (it reuses the post-step kinematics); without, the 4
    n_pk = ev
    # as mbs.loop: the sin/cos table once per evaluation (and with the post-step kinematics,
    # reused by the first), read by the _trig kernels
    add("kernels", "sin/cos table (joint_trig)", timed(m.joint_trig, w.q, w.trig), n_pk)
    # the loop's own: of the points the hooks declare (hooks.points), else of every point
    add("kernels", "point kinematics", timed(loop.point_kinematics_trig, w.q, w.trig, w.qd,
                                              w.params, w.P, w.R, w.V, w.OM), n_pk)
    add("kernels", "M (mass_matrix)", timed(m.mass_matrix_trig, w.q, w.trig, w.params, w.M), ev)
    add("kernels", "c (nonlinear_terms)", timed(m.nonlinear_terms_trig, w.q, w.trig, w.qd, w.frc,
                                                 w.trq, w.params, w.c), ev)
    if w.iv.shape[0] == 0 and w.ic.shape[0] == 0:  # M factorised in place: restored each call
        solve = timed_restoring(lp["_solve_tree"], w.M.reshape(-1), w.M, w.c, w.Qq, w.qdd)
    else:
        solve = timed(lp["_solve_accelerations"], w)
    add("kernels", "solve for qdd (LTDL factor + solve)", solve, ev)
    add("loop", "load state", timed(lp["_load_state"], w, y), ev + 1)
    add("loop", "driven joints + loop closure", timed(lp["_driven_and_closed"], t, w), ev + 1)
    add("loop", "clear forces", timed(lp["_clear_forces"], w), ev)
    add("loop", "point forces -> bodies", timed(lp["_apply_point_forces"], w), ev)
    add("loop", "NaN checks", timed(lp["_check_dynamics"], w, t)
        + timed(lp["_check_output"], w, 13, w.uxd, t), ev)
    add("loop", "NaN check of y", timed(lp["_first_nonfinite"], w, y, t), 1)
    add("loop", "store derivative", timed(lp["_store_derivative"], w, ydot), ev)
    add("loop", "RK4 stage inputs + combine", timed(lp["_stage_input"], 1, t, dt, y, K, stage)
        * 3 / 4 + timed(lp["_combine"], 0, stage, K, dt) / 4, 4)
    add("plant", "ext_forces (ground contact)", timed(hk["ext_forces"], t, w.P, w.R, w.V, w.OM,
                                                       w.ux, w.user, w.F), ev)
    add("plant", "joint_forces (actuators, soft limits)", timed(hk["joint_forces"], t, w.q, w.qd,
                                                                w.ux, w.user, w.Qq), ev)
    add("plant", "derivatives (motor states)", timed(hk["derivatives"], t, w.q, w.qd, w.ux,
                                                      w.user, w.uxd), ev)
    add("plant", "step_update (contact modes, anchors)",
        timed_restoring(hk["step_update"], w.user, t, w.q, w.qd, w.P, w.R, w.V, w.OM, w.ux, w.user), 1)
    add("controller", "controller (1 period: sensors, reflexes, 20 muscle sub-steps)",
        timed_restoring(hk["controller"], w.user, t, w.q, w.qd, w.ux, w.user), 1.0 / ctrl_every)
    add("record", "record hook (every 2 ms) + stop hook", timed(hk["record"], t, w.q, w.qd, w.ux,
                                                             w.user, recs[-1][0])
        / save_every + timed(hk["stop"], t, w.q, w.qd, w.ux, w.user), 1)
    one_eval = timed(lp["_evaluate"], t, y, ydot, w)
    # the whole walk: wall time per step
    walls = []
    for _ in range(r):
        d2, h2, _ = build(args)
        run = simulate(d2, h2, t_end=args.t_end, dt=dt, save_every=save_every, progress=False)
        walls.append(run.meta["wall_time"] / run.meta["steps"])
    step = min(walls)
    return dict(rows=rows, step=step, one_eval=one_eval, dt=dt, t_end=args.t_end,
                ctrl_every=ctrl_every, first_simulate_s=t_first, model=eq.name,
                case=args.gait or "walking.walk()")


def report(res):
    rows, step = res["rows"], res["step"]
    print(f"walk: {res['case']} ({res['model']}), dt = {res['dt'] * 1e3:g} ms RK4, controller "
          f"every {res['ctrl_every']} steps; full step {step * 1e6:.2f} µs "
          f"({res['t_end'] / (step * res['t_end'] / res['dt']):.0f}x real time); one evaluation "
          f"alone {res['one_eval'] * 1e6:.2f} µs\n")
    print("| group | piece | µs per call | calls per step | µs per step | share |")
    print("|---|---|---:|---:|---:|---:|")
    total = 0.0
    groups = {}
    for g, piece, sec, k in rows:
        us = sec * k * 1e6
        total += us
        groups[g] = groups.get(g, 0.0) + us
        print(f"| {g} | {piece} | {sec * 1e6:.3f} | {k:g} | {us:.2f} | {us / (step * 1e6):.0%} |")
    rest = step * 1e6 - total
    print(f"| rest | not explained by the pieces (calls, caches, control flow) | | | {rest:.2f} | "
          f"{rest / (step * 1e6):.0%} |")
    print(f"| **all** | full step (best of the whole walk) | | | **{step * 1e6:.2f}** | 100% |")
    print("\n| group | µs per step | share |")
    print("|---|---:|---:|")
    for g, us in groups.items():
        print(f"| {g} | {us:.2f} | {us / (step * 1e6):.0%} |")
    print(f"| rest | {rest:.2f} | {rest / (step * 1e6):.0%} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gait", metavar="FILE", help="a gait file (coman_model/params/walk.json): "
                    "its walk (optimize.evaluate.build_walk) instead of walking.walk()")
    ap.add_argument("--seed", type=int, default=3, help="noise seed (default 3)")
    ap.add_argument("--t-state", type=float, default=3.0,
                    help="simulated seconds before the state the pieces are timed on (default 3)")
    ap.add_argument("--t-end", type=float, default=15.0, help="the whole walk timed [s] (default 15)")
    ap.add_argument("--calls", type=int, default=20000, help="calls per timed batch")
    ap.add_argument("--repeat", type=int, default=5, help="batches (best kept)")
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args(argv)
    res = profile(args)
    report(res)
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
