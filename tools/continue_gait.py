"""Carry a walking gait from the dynamically scaled human walker toward the CoMan, stage
by stage (coman_model.optimize.continuation: predictor, CMA-ES corrector, step halving).

    python tools/continue_gait.py --out runs/continuation            # B1b -> B2, 10 steps
    python tools/continue_gait.py --out runs/continuation            # resumes where it was
    python tools/continue_gait.py --homotopy coman-morph --init runs/continuation/final_params.json --out runs/morph
    python tools/continue_gait.py --from runs/morph --set fitness_settings.v_margin=0.05 \
        --ramp fitness_settings.v_ref=0.8,0.7,0.6,0.5,0.4 --target 180 --out runs/speed

Each stage folder is an ordinary optimisation folder (history.csv, evaluations.csv,
best_params.json, checkpoint.pkl); ``continuation.json`` lists the stages reached and
the parameters that walk at each. ``--resume`` is implicit: the same --out continues.
"""
from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def build_parser():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--homotopy", choices=("scaled-human", "coman-morph"), default="scaled-human",
                    help="scaled-human (default): the scaled human's segments blended into "
                         "the CoMan's (bridge B1b -> B2); coman-morph: the CoMan "
                         "GroundWalker's foot and trunk from B2's to its own (-> B3)")
    ap.add_argument("--steps", type=int, default=10, help="equal homotopy steps (default 10)")
    ap.add_argument("--from", dest="from_", default=None, metavar="DIR|GAIT.json",
                    help="continue from the last stage of an earlier continuation folder, "
                         "or from a gait file such as coman_model/params/walk.json (its "
                         "settings and parameters; with --ramp). With --set "
                         "'space=\"gh2010+start_servo\"' the corrector also re-tunes the "
                         "gait's start servo")
    ap.add_argument("--ramp", default=None, metavar="PATH=V1,V2,...",
                    help="stages that set one WalkSettings field (dotted path, e.g. "
                         "fitness_settings.v_ref or bridge.tau_max) to each value in turn; "
                         "the first value should walk already")
    ap.add_argument("--set", nargs="*", default=[], metavar="PATH=VALUE",
                    help="fixed WalkSettings changes for every stage of a --ramp or of a "
                         "--homotopy, e.g. fitness_settings.v_ref=0.4 (JSON values)")
    ap.add_argument("--target", type=float, default=100.0,
                    help="worst-of-seeds fitness that counts as walking (default 100: on pace "
                         "for the whole run; 180 with the paced fitness also means within "
                         "0.05 m/s of v_ref)")
    ap.add_argument("--init", default=None, metavar="FILE",
                    help="gh2010 parameters that walk at the start (default the shipped "
                         "human set coman_model/params/human_walk.json)")
    ap.add_argument("--t-end", type=float, default=10.0, help="walk duration [s] (default 10)")
    ap.add_argument("--evals", type=int, default=3, help="noise seeds per candidate, worst counts (default 3)")
    ap.add_argument("--validate", type=int, default=3,
                    help="further noise seeds a stage's parameters must also pass (default 3)")
    ap.add_argument("--population", type=int, default=16, help="CMA-ES population (default 16)")
    ap.add_argument("--sigma", type=float, default=0.08,
                    help="corrector CMA-ES step size in the unit cube (default 0.08)")
    ap.add_argument("--max-iterations", type=int, default=60,
                    help="corrector iterations per stage before the step is halved (default 60)")
    ap.add_argument("--max-splits", type=int, default=3, help="halvings per step (default 3)")
    ap.add_argument("--method", choices=("cmaes", "pso"), default="cmaes",
                    help="corrector: CMA-ES (default) or the report's PSO started in a box of "
                         "side --sigma around the parameters")
    ap.add_argument("--refine", type=int, default=1, metavar="K",
                    help="walk with the RK4 step divided by K, the model unchanged "
                         "(WalkSettings.refined; default 1). At the coman-morph walker's "
                         "0.25 ms, gaits can walk through the integration error alone "
                         "(docs/gait.md, 'Integration error'): 2 avoids that")
    ap.add_argument("--workers", type=int, default=None, help="local processes (default all cores)")
    ap.add_argument("--scheduler", default=None, metavar="ADDR", help="Dask scheduler address")
    ap.add_argument("--seed", type=int, default=0, help="CMA-ES and noise seed (default 0)")
    ap.add_argument("--out", default=None, help="output folder (an existing one resumes)")
    ap.add_argument("--no-progress", action="store_true", help="no tqdm bars")
    ap.add_argument("--ship", default=None, metavar="GAIT.json",
                    help="do not optimise: write the gait reached by the chain of continuation "
                         "folders --legs (in order, the last one's parameters) as a gait file "
                         "with every leg's provenance (e.g. coman_model/params/walk.json)")
    ap.add_argument("--legs", nargs="*", default=[], metavar="DIR", help="with --ship")
    ap.add_argument("--origin", metavar="GAIT.json", default=None,
                    help="with --ship: the gait file the first leg started from (its --from); "
                         "its legs go in front in the provenance and its start search is kept")
    ap.add_argument("--stage", default=None, metavar="NAME",
                    help="with --ship: the last leg's reached stage NAME (e.g. v_ref=0.6) "
                         "instead of its last one")
    return ap


def ship(args):
    from coman_model.optimize.continuation import chain_provenance, final_gait
    from coman_model.optimize.gaitfile import load_gait, save_gait
    if not args.legs:
        print("error: --ship needs --legs DIR [DIR ...]", file=sys.stderr)
        return 2
    try:
        reflex, settings, _ = final_gait(args.legs[-1], args.stage)
        origin = load_gait(args.origin)[2].get("provenance") if args.origin else None
        prov = chain_provenance(args.legs, args.stage, origin)
    except (OSError, ValueError) as exc:
        print(f"error: --legs/--origin: {exc}", file=sys.stderr)
        return 2
    path = save_gait(args.ship, reflex, settings, prov)
    print(f"-> {path}: {len(args.legs)} legs, {prov['evaluations']} evaluations, "
          f"{prov['wall_time']:.0f} s of corrector wall time")
    return 0


def main(argv=None):
    args = build_parser().parse_args(argv)
    for name, value in (("--stage", args.stage), ("--origin", args.origin)):
        if value is not None and not args.ship:
            print(f"error: {name} goes with --ship", file=sys.stderr)
            return 2
    if args.ship:
        return ship(args)
    if not args.out:
        build_parser().error("--out DIR is required")
    from dataclasses import replace
    from coman_model.optimize.continuation import (SCHEDULES, apply_sets, final_gait,
                                                   parse_sets, ramp_schedule,
                                                   run_continuation)
    from coman_model.optimize.gaitfile import gait_vector, load_gait, save_gait
    from coman_model.optimize.executors import make_executor
    from coman_model.optimize.space import get_space
    from controller import ParameterError
    from_reflex = None
    if args.from_ and Path(args.from_).is_file():
        try:
            from_reflex, base, _ = load_gait(args.from_)
        except (OSError, ValueError, KeyError, ParameterError) as exc:
            print(f"error: --from {args.from_}: {exc}", file=sys.stderr)
            return 2
    elif args.from_:
        try:
            from_reflex, base, _ = final_gait(args.from_)
        except (OSError, ValueError, KeyError) as exc:
            print(f"error: --from {args.from_}: no finished stage ({exc})", file=sys.stderr)
            return 2
    else:
        make_schedule, make_base = SCHEDULES[args.homotopy]
        base = make_base(args.t_end)
    try:
        base = apply_sets(base, args.set)
    except ValueError as exc:
        print(f"error: --set: {exc}", file=sys.stderr)
        return 2
    if args.refine != 1:
        try:
            base = base.refined(args.refine)
        except ValueError as exc:
            print(f"error: --refine: {exc}", file=sys.stderr)
            return 2
    if args.ramp:
        try:
            path, vals = args.ramp.split("=", 1)
            values = [json.loads(v) for v in vals.split(",")]
            fixed = parse_sets(args.set)
            schedule = ramp_schedule(base, path, values, fixed)
            replace(base, **schedule[0].settings)   # checks the fields
        except (ValueError, TypeError) as exc:
            print(f"error: --ramp/--set: {exc}", file=sys.stderr)
            return 2
    elif args.from_:
        print("error: --from needs --ramp", file=sys.stderr)
        return 2
    else:
        schedule = make_schedule(args.steps)
    space = get_space(base.space)
    try:
        if from_reflex is not None:
            x0 = gait_vector(space, from_reflex, base)
        elif args.init:
            x0 = space.load(args.init)
        else:
            from coman_model.human import walk_params
            x0 = space.vector(walk_params())
    except (ParameterError, OSError, ValueError) as exc:
        print(f"error: --init {exc}", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cmd = out / "command.txt"
    with open(cmd, "a") as f:
        f.write("python tools/continue_gait.py " + " ".join(
            shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv)) + "\n")
    executor = make_executor(args.workers, args.scheduler)
    try:
        state = run_continuation(out, base, schedule, x0, executor, target=args.target,
                                 evals=args.evals, validate=args.validate,
                                 population=args.population,
                                 sigma=args.sigma, max_iterations=args.max_iterations,
                                 seed=args.seed, max_splits=args.max_splits, method=args.method,
                                 progress=not args.no_progress)
    finally:
        executor.close()
    done = [d["name"] for d in state["done"]]
    print(f"reached {len(done)} stages: {done}; {state['evaluations']} evaluations")
    if state["done"]:         # the last stage reached, also when the chain stopped
        reflex, settings, prov = final_gait(out)
        path = save_gait(out / "final_params.json", reflex, settings, prov)
        print(f"-> {path}: the gait of stage {prov['stage']} (a gait file: "
              f"python tools/walk.py --gait {path} --out runs/x)")
    if state["failed"]:
        print(f"stopped: stage {state['failed']['name']} not reached "
              f"(best {state['failed']['fitness']:.1f})")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
