"""Optimise the reflex parameters of the CoMan walk (report chapter 5): PSO or CMA-ES.

    python tools/optimize.py --out runs/opt_pso                     # the report's set-up
    python tools/optimize.py --method cmaes --particles 16 --evals 3 --t-end 10 \\
        --fitness paced --init defaults --spread 0.15 --out runs/opt_cma   # from Table 5.2
    python tools/optimize.py --out runs/opt_pso --resume --iterations 200   # go on
    python tools/optimize.py --scheduler tcp://10.0.0.5:8786 --out runs/opt_dask

Each candidate is a set of the 27 reflex parameters (report Table 3.1; search box:
Table 5.2 bounds, normalised to [0, 1]); it walks the GroundWalker from home
position --evals times with different stimulation-noise seeds (5 %, 10 Hz) and scores
the worst of those runs (report s.5.3.1). Fitnesses (--fitness): 'report', the 4 stages
of report s.5.2 (distance 0.6 m, survival, speed 0.4 m/s, activation); 'paced', ours,
which cannot be won by standing or shuffling (on-pace time, speed, 50 N m torque limit,
activation). See coman_model/optimize/fitness.py for the constants.

Output folder (--out): history.csv, evaluations.csv (every term of every run),
best_params.json (best parameters + provenance; loadable by tools/walk.py --params),
checkpoint.pkl (written atomically after every iteration) and fitness.png (the
report's figure 5.2: best fitness per iteration). --resume continues a killed or
finished run from its checkpoint with the checkpoint's settings (only --iterations,
--workers / --scheduler and --no-progress apply) and ends identical to a run that was
never interrupted.
"""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def parse_config(items):
    """--config KEY=VALUE list -> dict of ControllerConfig fields, typed like the
    defaults; ValueError naming the bad entry."""
    import controller
    defaults = controller.ControllerConfig().to_dict()
    out = {}
    for item in items or ():
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep:
            raise ValueError(f"--config {item!r}: expected KEY=VALUE")
        if key not in defaults:
            raise ValueError(f"--config {key}: unknown controller option; known: "
                             + ", ".join(sorted(defaults)))
        d = defaults[key]
        try:
            if isinstance(d, bool):
                if text.lower() not in ("true", "false", "1", "0", "yes", "no"):
                    raise ValueError(text)
                v = text.lower() in ("true", "1", "yes")
            elif isinstance(d, int):
                v = int(text)
            elif isinstance(d, float):
                v = float(text)
            else:
                v = text
        except ValueError:
            raise ValueError(f"--config {key}={text!r}: expected a {type(d).__name__}") from None
        out[key] = v
    return out


def parse_fitness_params(items):
    """--fitness-param KEY=VALUE list -> dict of FitnessSettings fields (floats; the text
    itself for the fields that are names, such as last_term or over_seeds)."""
    from coman_model.optimize.fitness import FitnessSettings
    known = FitnessSettings().to_dict()
    out = {}
    for item in items or ():
        key, sep, text = item.partition("=")
        if not sep or key not in known:
            raise ValueError(f"--fitness-param {item!r}: expected KEY=VALUE with KEY one of "
                             + ", ".join(sorted(known)))
        if isinstance(known[key], str):
            out[key] = text
            continue
        try:
            out[key] = float(text)
        except ValueError:
            raise ValueError(f"--fitness-param {key}={text!r}: expected a number") from None
    return out


def build_parser():
    ap = argparse.ArgumentParser(description="Optimise the 27 reflex parameters of the CoMan "
                                 "walk with PSO (report eqs 5.1-5.4) or CMA-ES.",
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--method", choices=("pso", "cmaes"), default="pso",
                    help="optimizer (default pso, the report's)")
    ap.add_argument("--particles", type=int, default=60,
                    help="swarm size for PSO, population for CMA-ES (default 60, report s.5.3.1)")
    ap.add_argument("--iterations", type=int, default=100,
                    help="iterations in total, resumed ones included (default 100)")
    ap.add_argument("--evals", type=int, default=5,
                    help="noisy runs per candidate; it scores the worst (default 5, report)")
    ap.add_argument("--t-end", type=float, default=15.0, help="walk duration [s] (default 15)")
    ex = ap.add_mutually_exclusive_group()
    ex.add_argument("--workers", type=int, default=None,
                    help="local worker processes (default: all cores; 1: in this process)")
    ex.add_argument("--scheduler", default=None, metavar="ADDR",
                    help="dask.distributed scheduler address, e.g. tcp://HOST:8786")
    ap.add_argument("--seed", type=int, default=0, help="seed of the optimizer and noise seeds")
    ap.add_argument("--init", default=None, metavar="FILE",
                    help="warm start: a parameter JSON ({name: value}, or a best_params.json), "
                         "or 'defaults' (the report's Table 5.2); default: PSO uniform in the "
                         "bounds, CMA-ES the centre of the box")
    ap.add_argument("--spread", type=float, default=None,
                    help="initial spread in the unit cube: CMA-ES sigma0 (default 0.2); PSO "
                         "width of the start box around --init (default 1: the whole box)")
    ap.add_argument("--fitness", choices=("report", "paced"), default="report",
                    help="fitness function (default report, s.5.2; paced: ours)")
    ap.add_argument("--fitness-param", nargs="*", default=[], metavar="KEY=VALUE",
                    help="fitness constants, e.g. k_a=0.05 v_pace=0.25 (fields of "
                         "coman_model.optimize.fitness.FitnessSettings)")
    ap.add_argument("--start", choices=("home", "step", "gh2010"), default="home",
                    help="initial state of every walk (default home, as the report; gh2010: "
                         "Geyer & Herr's mid-stride state at 0.85 m/s)")
    ap.add_argument("--rules", choices=("coman2013", "gh2010"), default="coman2013",
                    help="controller rule set: the report's (default, Table 5.2 bounds) or "
                         "Geyer & Herr's (coman_model.human.coman_gh2010_config: latched double "
                         "support, load filter, scaled time; --config overrides it)")
    ap.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE",
                    help="controller.ControllerConfig options, e.g. torque_limit=50")
    ap.add_argument("--out", default=None, help="output folder (required for a new run)")
    ap.add_argument("--resume", nargs="?", const=True, default=False, metavar="DIR",
                    help="continue the run in --out (or in DIR) from its checkpoint")
    ap.add_argument("--no-progress", action="store_true", help="no tqdm bar")
    return ap


def main(argv=None):
    ap = build_parser()
    args = ap.parse_args(argv)
    from controller import ParameterError
    from coman_model.optimize.evaluate import WalkSettings
    from coman_model.optimize.executors import make_executor
    from coman_model.optimize.run import HISTORY, Optimization, make_optimizer
    from coman_model.optimize.plots import plot_fitness
    from coman_model.optimize.space import get_space

    out = args.resume if isinstance(args.resume, str) else args.out
    if out is None:
        ap.error("--out DIR is required (or --resume DIR)")
    if args.resume:
        try:
            opt = Optimization.resume(out)
        except (OSError, ValueError) as exc:
            print(f"error: --resume {out}: {exc}", file=sys.stderr)
            return 2
        print(f"resuming {out} at iteration {opt.iteration} ({opt.n_evaluations} evaluations)")
    else:
        for name in ("particles", "iterations", "evals"):
            if getattr(args, name) < 1:
                ap.error(f"--{name} must be >= 1")
        if args.t_end <= 0:
            ap.error("--t-end must be > 0")
        if args.spread is not None and not 0 < args.spread <= 1:
            ap.error("--spread must be in (0, 1] (unit cube)")
        try:
            config = parse_config(args.config)
            space_name = "reflex"
            if args.rules == "gh2010":
                from coman_model.human import coman_gh2010_config
                config = {**coman_gh2010_config().to_dict(), **config}
                space_name = "gh2010"
            settings = WalkSettings(t_end=args.t_end, fitness=args.fitness, start=args.start,
                                    config=config, space=space_name,
                                    fitness_settings=parse_fitness_params(args.fitness_param))
        except (ValueError, TypeError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        space = get_space(settings.space)
        x0 = None
        if args.init:
            try:
                x0 = space.to_unit(space.defaults if args.init == "defaults"
                                   else space.load(args.init))
            except ParameterError as exc:
                print(f"error: --init {exc}", file=sys.stderr)
                return 2
        optimizer = make_optimizer(args.method, space.dim, args.particles, args.seed, x0,
                                   args.spread)
        command = "python tools/optimize.py " + " ".join(shlex.quote(a) for a in
                                                         (sys.argv[1:] if argv is None else argv))
        prov = dict(command=command, init=args.init, spread=args.spread,
                    fitness=args.fitness, start=args.start, config_overrides=config)
        try:
            opt = Optimization(out, settings, space, optimizer, args.evals, args.seed, prov).start()
        except FileExistsError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
    executor = make_executor(args.workers, args.scheduler)
    print(f"{opt.optimizer.method}: population {opt.optimizer.n}, {opt.evals} runs each, "
          f"t_end {opt.settings.t_end} s, fitness {opt.settings.fitness}, on "
          f"{executor.description} -> {out} (workers compile or load the walk loop first)",
          flush=True)
    title = (f"{opt.optimizer.method}, population {opt.optimizer.n}, worst of {opt.evals}, "
             f"fitness {opt.settings.fitness}")
    png = Path(out) / "fitness.png"

    def replot(name, iteration):  # keep fitness.png current during long runs
        if name == "checkpointed" and iteration % 10 == 9:
            plot_fitness(Path(out) / HISTORY, png, title)

    opt.on_event = replot
    try:
        opt.run(args.iterations, executor, progress=not args.no_progress)
    finally:
        executor.close()
    plot_fitness(Path(out) / HISTORY, png, title)
    b = opt.best
    print(f"best fitness {b['fitness']:.2f} (stage {b['stage']}) at iteration {b['iteration']}; "
          f"{opt.n_evaluations} evaluations, {opt.wall_time:.1f} s -> {Path(out) / 'best_params.json'}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
