"""Per-evaluation wall time of the walk evaluation (coman_model.optimize.evaluate).

    python tools/bench_optimize.py                  # 15 s and 10 s walks, 5 repeats each
    python tools/bench_optimize.py --t-end 15 --repeats 10

One process, one core, after a warm-up evaluation (compile or cache load). The walks
must last the whole t_end to measure the full cost: by default the sagittal joints
stay in their start-up position loop for the whole run (walk hold = t_end) while the
controller runs every period as in a walk, so the cost is that of a walk that does not
fall (Table 5.2 falls after about 1.4-2.3 s). --params FILE times a given set instead
(no hold: it costs what it survives).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-end", type=float, nargs="*", default=[15.0, 10.0],
                    help="walk durations to time [s] (default 15 10)")
    ap.add_argument("--repeats", type=int, default=5, help="timed evaluations each (default 5)")
    ap.add_argument("--params", default=None, help="parameter JSON (default Table 5.2, held)")
    ap.add_argument("--fitness", default="report", help="fitness name (default report)")
    ap.add_argument("--workers", type=int, default=0,
                    help="also time --repeats x workers walks of the first --t-end through "
                         "that many local worker processes (throughput; default 0: skip)")
    args = ap.parse_args(argv)
    from tqdm import tqdm
    from coman_model.optimize.evaluate import WalkSettings, evaluate
    from coman_model.optimize.space import get_space
    space = get_space()
    x = space.load(args.params) if args.params else space.defaults
    t0 = time.perf_counter()
    evaluate(x, WalkSettings(t_end=0.05, fitness=args.fitness), seed=0)
    print(f"warm-up (compile or cache load): {time.perf_counter() - t0:.1f} s")
    for t_end in args.t_end:
        hold = 0.0 if args.params else t_end
        s = WalkSettings(t_end=t_end, fitness=args.fitness, hold=hold)
        walls, dur = [], []
        for k in tqdm(range(args.repeats), desc=f"{t_end:g} s walks", leave=False):
            r = evaluate(x, s, seed=k)
            walls.append(r["eval_wall"])
            dur.append(r["duration"])
        print(f"t_end {t_end:g} s: simulated {statistics.mean(dur):.2f} s, evaluation wall "
              f"median {statistics.median(walls):.3f} s (min {min(walls):.3f}, max {max(walls):.3f}) "
              f"over {args.repeats}; {statistics.median(walls) / max(statistics.mean(dur), 1e-9) * 1e3:.1f} ms "
              f"per simulated s")
    if args.workers:
        from coman_model.optimize.evaluate import run_task
        from coman_model.optimize.executors import ProcessExecutor
        t_end = args.t_end[0]
        s = WalkSettings(t_end=t_end, fitness=args.fitness, hold=0.0 if args.params else t_end)
        with ProcessExecutor(args.workers) as ex:
            t0 = time.perf_counter()
            ex.map(run_task, [(WalkSettings(t_end=0.05), x, k) for k in range(args.workers)])
            print(f"{args.workers} workers started and warm in {time.perf_counter() - t0:.1f} s")
            n = args.repeats * args.workers
            t0 = time.perf_counter()
            ex.map(run_task, [(s, x, k) for k in range(n)])
            wall = time.perf_counter() - t0
        print(f"{n} walks of {t_end:g} s on {args.workers} workers: {wall:.2f} s, "
              f"{wall / n:.3f} s per walk; 30,000 walks (60 x 100 x 5) would take "
              f"{30000 * wall / n / 3600:.2f} h")
    return 0


if __name__ == "__main__":
    sys.exit(main())
