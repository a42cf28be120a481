"""Tune the start of a gait: a start servo that takes the robot from home position into
the gait, its reflex parameters fixed (report s.3.2.1, s.5.2).

    python tools/optimize_start.py --out runs/start             # the shipped gait
    python tools/optimize_start.py coman_model/params/walk.json --population 16 \\
        --iterations 120 --evals 3 --t-end 10 --out runs/start
    python tools/optimize_start.py --resume runs/start --iterations 200   # go on
    python tools/optimize_start.py --ship runs/start --to walk_home.json  # a gait file
    python tools/optimize_start.py --ship runs/start runs/start2 --to walk_home.json

The report started its robot in two ways (s.3.2.1): a position controller on the
sagittal joints for 0.6 s with Geyer's model already running, and, later, the reflexes
alone from home. It also says what it would rather have done (s.5.2): "optimize only for
parameters giving a stable gait and ... not care about the initiation". This tool does
that for a gait that walks from a mid-stride start: the 27 reflex parameters stay as
they are, and CMA-ES searches the start servo (coman_model.interface.start_servo_spec):
the target pose of the six sagittal joints, the ramp time to it, the release time and
the fade from the servo to the reflexes (9 numbers, coman_model.optimize.space
start_servo_space). Every candidate walks from home, motionless, with the gait's
fitness and --evals noise seeds (the worst counts), through the same optimisation
driver as tools/optimize.py (history.csv, evaluations.csv, best_params.json,
fitness.png, atomic checkpoints, --resume).

--with-reflex searches the 27 reflex parameters and the start servo together (36
numbers), from the gait's values: a polish of a gait and its start as one.

--ship writes the gait file of the best start found: the gait's reflex parameters (or
the polished ones) and settings, with the home start and the start servo, and the
provenance of the search (of each search of a chain).
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import shlex
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

DEFAULT_GAIT = "coman_model/params/walk.json"


def home_settings(settings, t_end=None):
    """The gait's walk settings with the home start, motionless (for the bridge walkers
    the start is one of their arguments)."""
    if settings.walker == "coman":
        s = dataclasses.replace(settings, start="home", initial_speed=0.0)
    else:
        s = dataclasses.replace(settings, bridge=dict(settings.bridge, start="home",
                                                      initial_speed=0.0))
    return s if t_end is None else dataclasses.replace(s, t_end=float(t_end))


def initial_servo(settings):
    """A first start servo: the pose of the mid-stride start (GH2010's, left leg in
    stance, right leg swinging), reached in 0.4 s and released at 0.6 s (report
    s.3.2.1's 0.6 s)."""
    import mbs
    from coman_model import human
    from coman_model.optimize.space import SERVO_JOINTS
    eq = mbs.load("coman_groundwalker" if settings.walker != "coman" else settings.model)
    params = (human.coman_morph_params(eq, settings.bridge.get("morph", {}))
              if settings.walker == "coman-morph" else None)
    q, _ = human.initial_state(eq, speed=0.0, params=params)
    return dict(pose={j: float(q[eq.joint_index(j)]) for j in SERVO_JOINTS},
                t_ramp=0.4, t_release=0.6, fade=0.1)


def _start_leg(folder):
    """(best_params.json document, provenance summary) of one start search folder."""
    best = json.loads((Path(folder) / "best_params.json").read_text())
    prov = best["provenance"]
    keep = ("command", "method", "seed", "iterations", "evaluations", "runs_per_candidate",
            "wall_time", "gait")
    return best, dict({k: prov[k] for k in keep if k in prov}, folder=Path(folder).name,
                      space=best["space"], fitness=best["fitness"],
                      found_at_iteration=best["found_at_iteration"], runs=best["runs"])


def ship(folders, to):
    """Write the gait file of the best start servo of the last of the start search
    `folders` (a chain: each started from the previous one's best, --init), with every
    search's provenance."""
    from coman_model.optimize.evaluate import WalkSettings
    from coman_model.optimize.gaitfile import gait_inputs, save_gait
    from coman_model.optimize.space import get_space
    folders = [folders] if isinstance(folders, (str, Path)) else list(folders)
    legs = [_start_leg(f) for f in folders]
    best, _ = legs[-1]
    prov = best["provenance"]
    settings = WalkSettings(**prov["settings"])
    space = get_space(settings.space)
    reflex, settings = gait_inputs(space, [best["params"][n] for n in space.names], settings,
                                   gait_space=prov["gait_settings"]["space"])
    settings = dataclasses.replace(settings, t_end=prov["gait_settings"]["t_end"])
    gait = dict(prov.get("gait_provenance") or {})
    # a gait that was shipped with a start search of its own (this search polished it):
    # that chain goes in front of this one, and its budget is counted once
    earlier = gait.pop("start", None) or {}
    if earlier:
        gait["evaluations"] = gait.get("evaluations", 0) - earlier.get("evaluations", 0)
        gait["wall_time"] = round(gait.get("wall_time", 0.0) - earlier.get("wall_time", 0.0), 1)
    chain = list(earlier.get("legs", [])) + [leg for _, leg in legs]
    start = dict(legs[-1][1], legs=chain,
                 evaluations=sum(leg.get("evaluations", 0) for leg in chain),
                 wall_time=round(sum(leg.get("wall_time", 0.0) for leg in chain), 1))
    provenance = dict(gait, start=start,
                      evaluations=gait.get("evaluations", 0) + start["evaluations"],
                      wall_time=round(gait.get("wall_time", 0.0) + start["wall_time"], 1))
    return save_gait(to, reflex, settings, provenance)


def build_parser():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:]))
    ap.add_argument("gait", nargs="?", default=DEFAULT_GAIT,
                    help=f"gait file whose start is tuned (default {DEFAULT_GAIT})")
    ap.add_argument("--out", help="output folder")
    ap.add_argument("--resume", metavar="DIR", help="continue the optimisation in DIR")
    ap.add_argument("--population", type=int, default=16, help="CMA-ES population (default 16)")
    ap.add_argument("--iterations", type=int, default=120,
                    help="iterations in total, resumed ones included (default 120)")
    ap.add_argument("--evals", type=int, default=3,
                    help="noise seeds per candidate, the worst counts (default 3)")
    ap.add_argument("--t-end", type=float, default=10.0, help="walk duration [s] (default 10)")
    ap.add_argument("--sigma", type=float, default=0.15,
                    help="CMA-ES initial step in the unit cube of the servo's box (default 0.15)")
    ap.add_argument("--init", metavar="FILE",
                    help="start from the start servo of this gait file or best_params.json "
                         "(default: GAIT's own start servo if it has one, else the "
                         "mid-stride pose, 0.4 s ramp, release at 0.6 s)")
    ap.add_argument("--with-reflex", action="store_true",
                    help="search the gait's 27 reflex parameters together with its start "
                         "servo (a polish of both, from the gait's values and --init)")
    ap.add_argument("--target", type=float, default=None,
                    help="stop when the best worst-of-seeds fitness reaches this")
    ap.add_argument("--seed", type=int, default=0, help="CMA-ES and noise seed (default 0)")
    ap.add_argument("--workers", type=int, default=None, help="local processes (default all cores)")
    ap.add_argument("--scheduler", metavar="ADDR", help="Dask scheduler address")
    ap.add_argument("--no-progress", action="store_true", help="no tqdm bar")
    ap.add_argument("--ship", metavar="DIR", nargs="+",
                    help="do not optimise: write the gait file of the best start servo of the "
                         "last DIR to --to; several DIRs: a chain of searches, each started "
                         "from the previous one's best (--init), all in the provenance")
    ap.add_argument("--to", metavar="GAIT.json", help="with --ship: the gait file to write")
    return ap


def first_servo(gait_settings, init=None) -> dict:
    """The start servo a search starts from: --init's, else the gait's own (a polish),
    else :func:`initial_servo`'s first guess."""
    if init:
        return _init_servo(init)
    if gait_settings.start_servo is not None:
        return gait_settings.start_servo
    return initial_servo(gait_settings)


def _init_servo(path):
    d = json.loads(Path(path).read_text())
    if "params" in d and "pose_RHipSag" in d["params"]:
        from coman_model.optimize.space import servo_spec
        return servo_spec(d["params"])
    servo = d.get("settings", {}).get("start_servo")
    if servo is None:
        raise ValueError(f"{path}: neither a start-servo best_params.json nor a gait file "
                         "with a start servo")
    return servo


def main(argv=None):
    ap = build_parser()
    args = ap.parse_args(argv)
    if args.ship:
        if not args.to:
            ap.error("--ship needs --to GAIT.json")
        print(f"wrote {ship(args.ship, args.to)}")
        return 0
    from controller import ParameterError
    from coman_model.interface import start_servo_spec
    from coman_model.optimize.executors import make_executor
    from coman_model.optimize.gaitfile import gait_vector, load_gait
    from coman_model.optimize.plots import plot_fitness
    from coman_model.optimize.run import HISTORY, Optimization, make_optimizer
    from coman_model.optimize.space import SERVO_SUFFIX, get_space
    if args.resume:
        opt = Optimization.resume(args.resume)
    else:
        if not args.out:
            ap.error("--out DIR is required (or --resume DIR)")
        try:
            reflex, gait_settings, doc = load_gait(args.gait)
            servo = start_servo_spec(**first_servo(gait_settings, args.init))
        except (ParameterError, ValueError, OSError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        name = gait_settings.space + SERVO_SUFFIX if args.with_reflex else "start_servo"
        settings = dataclasses.replace(home_settings(gait_settings, args.t_end), space=name,
                                       start_servo=servo,
                                       fixed_reflex=None if args.with_reflex else reflex)
        space = get_space(name)
        try:
            x0 = space.to_unit(gait_vector(space, reflex, settings))
        except ParameterError as exc:
            print(f"error: the initial start servo is outside the search box: {exc}",
                  file=sys.stderr)
            return 2
        optimizer = make_optimizer("cmaes", space.dim, args.population, args.seed, x0=x0,
                                   spread=args.sigma)
        prov = dict(command="python tools/optimize_start.py " + shlex.join(sys.argv[1:] if argv is None else argv),
                    gait=str(args.gait), gait_settings=gait_settings.to_dict(),
                    gait_provenance=doc.get("provenance"))
        opt = Optimization(args.out, settings, space, optimizer, args.evals, args.seed, prov).start()
    executor = make_executor(args.workers, args.scheduler)
    print(f"start servo search, {opt.evals} seeds per candidate, {executor.description} "
          f"-> {opt.out}")
    png = opt.out / "fitness.png"
    title = f"start servo, CMA-ES, worst of {opt.evals}, fitness {opt.settings.fitness}"
    try:
        opt.run(args.iterations, executor, progress=not args.no_progress, target=args.target)
    finally:
        executor.close()
        plot_fitness(opt.out / HISTORY, png, title)
    b = opt.best
    print(f"best worst-of-{opt.evals} fitness {b['fitness']:.1f} (stage {b['stage']}) after "
          f"{opt.iteration} iterations, {opt.n_evaluations} walks; {opt.out / 'best_params.json'}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
