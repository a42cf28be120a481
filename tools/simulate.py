"""Run a CoMan scenario and write a run folder (data.npz + meta.json).

    python tools/simulate.py stand --t-end 5 --out runs/stand
    python tools/simulate.py stand --model coman --t-end 2 --out runs/stand3d
    python tools/simulate.py drop --t-end 2 --out runs/drop --plot
    python tools/simulate.py hang --ropes links --t-end 3 --out runs/hang
    python tools/simulate.py human-walk --t-end 30 --out runs/human

The set-up lives in coman_model.scenarios (stand, drop, hang) and coman_model.human
(human-walk: Geyer & Herr's 80 kg walker under the gh2010 reflex rules), so tests and
benchmarks run exactly the same thing. human-walk writes the same run folder as
tools/walk.py (data.npz, meta.json, summary.json with fell / distance / mean_speed, and
the walk plots).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from coman_model import scenarios  # noqa: E402


HUMAN_WALK = "human-walk"


def human_walk(args):
    """The human-walk scenario: run, summary, plots (tools/walk.py's)."""
    import controller
    from coman_model import human
    from coman_model.walking import run_walk
    from mbs.dirdyn import SimulationError
    from walk import walk_time_error, write_walk_plots  # tools/
    dt = human.DT if args.dt is None else args.dt
    problem = walk_time_error(dt, args.t_end)
    if problem:
        print(f"error: {problem}", file=sys.stderr)
        return 2
    reflex = None
    if args.params:
        try:
            reflex = (controller.default_reflex_params("gh2010") if args.params == "nominal"
                      else controller.load_reflex_params(args.params, "gh2010"))
        except (OSError, controller.ParameterError) as exc:
            print(f"error: --params {args.params}: {exc}", file=sys.stderr)
            return 2
    out = Path(args.out)
    wall = time.perf_counter()
    data, hooks, meta = human.walk_human(reflex=reflex, seed=args.seed, noise=not args.no_noise,
                                         dt=dt)
    print(f"human-walk: t_end {args.t_end} s, dt {dt}, seed {args.seed}, noise "
          f"{'off' if args.no_noise else 'on'}, params {args.params or 'shipped walking set'} "
          "(the first run compiles for about a minute)", flush=True)
    try:
        run, s = run_walk(data, hooks, meta, args.t_end, dt=dt, out=out)
    except SimulationError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    m = run.meta
    print(f"{s['outcome']}: distance {s['distance']:.2f} m, mean speed {s['mean_speed']:.3f} m/s, "
          f"{s['n_strikes']} foot strikes, step length {s['step_length']:.3f} m; loop "
          f"{m['wall_time']:.2f} s, total {time.perf_counter() - wall:.1f} s -> {out}")
    if not args.no_plots:
        print("plots: " + ", ".join(str(p) for p in write_walk_plots(run, out, s, data.eq)))
    return 0


def main(argv=None):
    epilog = "scenarios:\n" + "\n".join(f"  {k:10s} {v}" for k, v in scenarios.SCENARIOS.items())
    epilog += (f"\n  {HUMAN_WALK:10s} Geyer & Herr's 80 kg human walker, gh2010 reflex rules, "
               "from mid-stride at 1.3 m/s")
    ap = argparse.ArgumentParser(description="Simulate a CoMan scenario and write a run folder.",
                                 epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", choices=sorted(scenarios.SCENARIOS) + [HUMAN_WALK])
    ap.add_argument("--model", choices=["coman_groundwalker", "coman"], default=None,
                    help="stand/drop: robot model (default coman_groundwalker, the 2D GroundWalker)")
    ap.add_argument("--t-end", type=float, default=5.0, help="simulated time [s] (default 5)")
    ap.add_argument("--dt", type=float, default=None,
                    help="RK4 step [s] (default 5e-4; human-walk 2.5e-4, see docs/validation.md)")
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
    human = ap.add_argument_group("human-walk")
    human.add_argument("--seed", type=int, default=0, help="stimulation-noise seed (default 0)")
    human.add_argument("--no-noise", action="store_true",
                       help="no stimulation noise (default: 5 %% noise held 0.1 s, report Table 5.1)")
    human.add_argument("--params", default=None,
                       help="gh2010 reflex parameter JSON, or 'nominal' for Geyer's 2006 values "
                            "(default: coman_model/params/human_walk.json)")
    human.add_argument("--no-plots", action="store_true", help="write the run folder only")
    args = ap.parse_args(argv)
    if args.scenario == HUMAN_WALK:
        return human_walk(args)
    if args.dt is None:
        args.dt = 5e-4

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
