"""Run a CoMan scenario and write a run folder (data.npz + meta.json).

    python tools/simulate.py stand --t-end 5 --out runs/stand
    python tools/simulate.py stand --model coman --t-end 2 --out runs/stand3d
    python tools/simulate.py drop --t-end 2 --out runs/drop --plot
    python tools/simulate.py hang --ropes links --t-end 3 --out runs/hang
    python tools/simulate.py human-walk --t-end 30 --out runs/human
    python tools/simulate.py hfl-ramp --out runs/hfl_ramp
    python tools/simulate.py muscle-sweep --out runs/sweep
    python tools/simulate.py hfl-push --push 20,-15,2 --push 27,-25,1 --out runs/push
    python tools/simulate.py hfl-ramp --dt 1e-3 --controller-dt 1e-3 --muscle-dt 1e-3 --out runs/r11

The set-up lives in coman_model.scenarios (stand, drop, hang) and coman_model.human
(human-walk: Geyer & Herr's 80 kg walker under the gh2010 reflex rules), so tests and
benchmarks run exactly the same thing. human-walk writes the same run folder as
tools/walk.py (data.npz, meta.json, summary.json with fell / distance / mean_speed, and
the walk plots). hfl-ramp, muscle-sweep and hfl-push (coman_model.experiments, report
s.7.1) hang the SkyWalker from its ropes with the sagittal joints under the controller's
muscle torques and the stimulations scripted; they record the walk's channels.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from coman_model import scenarios  # noqa: E402


HUMAN_WALK = "human-walk"


def _push_option(text):
    """--push T,F[,DURATION[,POINT]] -> experiments.push."""
    from coman_model.experiments import push
    parts = text.split(",")
    if not 2 <= len(parts) <= 4:
        raise argparse.ArgumentTypeError(f"--push {text!r}: expected T,F[,DURATION[,POINT]]")
    try:
        nums = [float(v) for v in parts[:3]]
        return push(nums[0], nums[1], *(nums[2:3]), *parts[3:4])
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"--push {text!r}: {exc}") from None


def experiment(args):
    """The SkyWalker muscle experiments (coman_model.experiments)."""
    import controller
    from coman_model import experiments
    from mbs.dirdyn import check_time_arguments, simulate
    from mbs.model import ModelError
    cfg = None
    if args.params:  # the muscle model's settings: a ControllerConfig object
        import json
        try:
            d = json.loads(Path(args.params).read_text())
            d = d.get("controller_config", d) if isinstance(d, dict) else d
            if not isinstance(d, dict):
                raise controller.ParameterError("expected a JSON object of controller settings")
            cfg = controller.ControllerConfig.from_dict(d)
        except (OSError, ValueError, TypeError, controller.ParameterError) as exc:
            print(f"error: --params {args.params}: {exc}", file=sys.stderr)
            return 2
    kw = dict(rest=args.rest_time, ramp=args.ramp_time, seed=args.seed, noise=args.noise,
              controller_dt=args.controller_dt, muscle_dt=args.muscle_dt, config=cfg,
              held=[j for j in (args.held_joints or "").split(",") if j], ground=args.with_ground)
    if args.plateau_time is not None:
        kw["hold"] = args.plateau_time
    if args.scenario == "muscle-sweep":
        kw["gap"] = args.gap_time
    if args.scenario == "hfl-push" and args.push:
        kw["pushes"] = args.push
    try:
        data, hooks, meta = experiments.EXPERIMENTS[args.scenario](**kw)
    except (ValueError, controller.ParameterError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    t_end = meta["experiment"]["t_end"] if args.t_end is None else args.t_end
    dt = 5e-4 if args.dt is None else args.dt
    save_every = args.save_every or max(1, int(round(0.002 / dt)))  # 500 Hz records
    try:
        check_time_arguments(0.0, t_end, dt, save_every, "rk4")
        ratio = args.controller_dt / dt
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ModelError(f"--controller-dt {args.controller_dt} must be a multiple of --dt {dt}")
    except ModelError as exc:
        print(f"error: --t-end/--dt/--controller-dt: {exc}", file=sys.stderr)
        return 2
    e = meta["experiment"]
    print(f"{args.scenario}: {experiments.MODEL}, t_end {t_end:g} s, physics dt {dt:g} s, "
          f"controller {e['controller_dt']:g} s, muscles {e['muscle_dt']:g} s "
          f"(the first run compiles for up to half a minute)", flush=True)
    return run_and_report(args, lambda: simulate(data, hooks, t_end=t_end, dt=dt,
                                                 save_every=save_every, out=args.out, meta=meta))


def run_and_report(args, run_fn):
    """Call run_fn() (it simulates and writes args.out, returns the Run), print the
    outcome and, with --plot, the overview plot; returns the exit status (2: the
    simulation failed, its record is in --out; 130: interrupted)."""
    from mbs.dirdyn import SimulationError
    from mbs.model import ModelError
    from mbs.results import RunFolderError
    wall = time.perf_counter()
    try:
        run = run_fn()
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
        print(f"plot: {plot_run(args.out)}")
    return 0


def human_walk(args):
    """The human-walk scenario: run, summary, plots (tools/walk.py's)."""
    import controller
    from coman_model import human
    from walk import run_and_report, walk_time_error  # tools/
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
          "(the first run compiles for up to half a minute)", flush=True)
    return run_and_report(data, hooks, meta, args.t_end, dt, out, plots=not args.no_plots,
                          wall=wall)


def main(argv=None):
    epilog = "scenarios:\n" + "\n".join(f"  {k:10s} {v}" for k, v in scenarios.SCENARIOS.items())
    epilog += (f"\n  {HUMAN_WALK:10s} Geyer & Herr's 80 kg human walker, gh2010 reflex rules, "
               "from mid-stride at 1.3 m/s")
    from coman_model.experiments import EXPERIMENTS
    epilog += ("\n  hfl-ramp   SkyWalker, left HFL stimulation trapezoid 0.01 -> 1 (report 7.1.1)"
               "\n  muscle-sweep  the same for HFL GLU HAM VAS GAS TA SOL in turn (7.1.2)"
               "\n  hfl-push   HFL at its maximum for 25 s, pushes on the left leg (7.1.3)")
    ap = argparse.ArgumentParser(description="Simulate a CoMan scenario and write a run folder.",
                                 epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", choices=sorted(scenarios.SCENARIOS) + [HUMAN_WALK]
                    + list(EXPERIMENTS))
    ap.add_argument("--model", choices=["coman_groundwalker", "coman"], default=None,
                    help="stand/drop: robot model (default coman_groundwalker, the 2D GroundWalker)")
    ap.add_argument("--t-end", type=float, default=None,
                    help="simulated time [s] (default 5; experiments: the profile's end + 5 s)")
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
    exp = ap.add_argument_group("hfl-ramp, muscle-sweep, hfl-push (report 7.1)")
    exp.add_argument("--controller-dt", type=float, default=1e-3,
                     help="controller period [s] (default 1e-3, the robot's); a multiple of --dt")
    exp.add_argument("--muscle-dt", type=float, default=5e-5,
                     help="muscle sub-step [s] (default 5e-5, report 3.1.1); divides --controller-dt")
    exp.add_argument("--rest-time", type=float, default=10.0,
                     help="time at rest before the first trapezoid [s] (default 10, report 7.1.1)")
    exp.add_argument("--ramp-time", type=float, default=5.0, help="ramp up / down time [s] (default 5)")
    exp.add_argument("--plateau-time", type=float, default=None,
                     help="time at stimulation 1 [s] (default 5; hfl-push 25, report 7.1.3)")
    exp.add_argument("--gap-time", type=float, default=5.0,
                     help="muscle-sweep: rest between two muscles [s] (default 5, report 7.1.2)")
    exp.add_argument("--push", type=_push_option, action="append", default=None,
                     metavar="T,F[,DUR[,POINT]]",
                     help="hfl-push: a push at T [s] of F [N] along x (- backwards) for DUR "
                          "[s] (default 1) on POINT (default l_ankle); repeat for more pushes "
                          "(default: three pushes during the plateau)")
    exp.add_argument("--held-joints", default=None, metavar="J1,J2",
                     help="sagittal joints held at home by their motor position loop, e.g. "
                          "LAnkSag,RAnkSag (the real robot's ankles held by friction, report 7.1.1)")
    exp.add_argument("--with-ground", action="store_true",
                     help="keep the ground under the hung robot (default: hung in the air; the "
                          "relaxed toes would brush the ground, see coman_model.experiments)")
    exp.add_argument("--noise", action="store_true",
                     help="the report's 5 %% stimulation noise (default off: scripted stimulations)")
    human.add_argument("--no-noise", action="store_true",
                       help="no stimulation noise (default: 5 %% noise held 0.1 s, report Table 5.1)")
    human.add_argument("--params", default=None,
                       help="human-walk: gh2010 reflex parameter JSON, or 'nominal' for Geyer's "
                            "2006 values (default: coman_model/params/human_walk.json); "
                            "experiments: controller settings JSON (ControllerConfig fields, or a "
                            "meta.json's controller_config), e.g. {\"tau_act\": 0.02}")
    human.add_argument("--no-plots", action="store_true", help="write the run folder only")
    args = ap.parse_args(argv)
    if args.scenario == HUMAN_WALK:
        if args.t_end is None:
            args.t_end = 5.0
        return human_walk(args)
    if args.scenario in EXPERIMENTS:
        return experiment(args)
    if args.t_end is None:
        args.t_end = 5.0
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
    return run_and_report(args, lambda: scenarios.run(args.scenario, args.t_end, out=args.out,
                                                      dt=args.dt, save_every=args.save_every,
                                                      **opts))


if __name__ == "__main__":
    sys.exit(main())
