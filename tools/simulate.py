"""Run a CoMan scenario and write a run folder (data.npz + meta.json).

    python tools/simulate.py stand --t-end 5 --out runs/stand
    python tools/simulate.py stand --model coman --t-end 2 --out runs/stand3d
    python tools/simulate.py drop --t-end 2 --out runs/drop --plot
    python tools/simulate.py hang --ropes links --t-end 3 --out runs/hang

The set-up lives in coman_model.scenarios (stand, drop, hang), so tests and benchmarks
run exactly the same thing.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from coman_model import scenarios  # noqa: E402


def main(argv=None):
    epilog = "scenarios:\n" + "\n".join(f"  {k:6s} {v}" for k, v in scenarios.SCENARIOS.items())
    ap = argparse.ArgumentParser(description="Simulate a CoMan scenario and write a run folder.",
                                 epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", choices=sorted(scenarios.SCENARIOS))
    ap.add_argument("--model", choices=["coman_groundwalker", "coman"], default=None,
                    help="stand/drop: robot model (default coman_groundwalker, the 2D GroundWalker)")
    ap.add_argument("--t-end", type=float, default=5.0, help="simulated time [s] (default 5)")
    ap.add_argument("--dt", type=float, default=5e-4, help="RK4 step [s] (default 5e-4)")
    ap.add_argument("--save-every", type=int, default=None,
                    help="record every n-th step (default: 200 Hz records)")
    ap.add_argument("--out", required=True, help="run folder to write")
    ap.add_argument("--ground", choices=["coman", "geyer", "geyer80"], default="coman",
                    help="ground contact parameters: report Table 4.1 CoMan (default) or Geyer column, or GH2010 80 kg")
    ap.add_argument("--height", type=float, default=0.05, help="drop: sole height above the ground [m]")
    ap.add_argument("--ropes", choices=["constraints", "links"], default="constraints",
                    help="hang: rope constraints (default) or tension-only rope links")
    ap.add_argument("--hold", choices=["zero", "weak"], default="zero",
                    help="hang: zero joint torque (default) or a weak joint PD to home")
    ap.add_argument("--stiff", choices=["hd", "ideal"], default="hd",
                    help="3D non-SEA joints: Harmonic Drive spring + motor (default) or ideal torque sources")
    ap.add_argument("--plot", action="store_true", help="write RUN_DIR/plot.png with tools/plot_run.py")
    args = ap.parse_args(argv)

    from mbs.dirdyn import check_time_arguments
    from mbs.model import ModelError
    try:
        check_time_arguments(0.0, args.t_end, args.dt,
                             1 if args.save_every is None else args.save_every, "rk4")
    except ModelError as exc:
        ap.error(f"--t-end/--dt/--save-every: {exc}")
    opts = {"ground_kind": args.ground}
    if args.scenario in ("stand", "drop"):
        opts["model"] = args.model or "coman_groundwalker"
        opts["stiff"] = args.stiff
        if args.scenario == "drop":
            opts["height"] = args.height
    else:
        if args.model is not None:
            ap.error("hang runs the SkyWalker; --model is for stand and drop")
        opts.update(ropes=args.ropes, hold=args.hold)
    wall = time.perf_counter()
    from mbs.dirdyn import SimulationError
    from mbs.results import RunFolderError
    try:
        run = scenarios.run(args.scenario, args.t_end, out=args.out, dt=args.dt,
                            save_every=args.save_every, **opts)
    except (SimulationError, ModelError, RunFolderError) as exc:  # the record is in --out
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        print(f"interrupted: {' '.join(getattr(exc, '__notes__', []))}", file=sys.stderr)
        return 130
    m = run.meta
    print(f"{args.scenario}: {m['model']} ({m['total_mass']:.3f} kg), t = {m['t_stop']:.3f} s, "
          f"{m['stop_reason']}; loop {m['wall_time']:.2f} s, total {time.perf_counter() - wall:.2f} s "
          f"-> {args.out}")
    if args.plot:
        from plot_run import plot_run  # noqa: E402  (tools/ is on sys.path as the script folder)
        png = plot_run(args.out)
        print(f"plot: {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
