"""Gait continuation: carry a walking parameter set along a chain of walkers.

Why: the dynamically scaled human walker walks with Geyer's parameters, the CoMan does
not, and optimisations started on the CoMan itself find no gait (issue 12; the bridge
study of docs/validation.md). Between the two lies a homotopy (the segments blended from
the scaled human's to the CoMan's, :func:`coman_model.human.blend_segments`; then the
CoMan's foot, actuators, start and speed). Walking is followed along it as a
predictor-corrector continuation follows a solution branch: at each stage the current
parameters are tried (predictor); if they do not walk, a short CMA-ES warm-started at
them, with a small step size, re-tunes them until they do (corrector); if the corrector
fails, the stage is split in two (halving the homotopy step) and the better of the old
and the failed stage's best parameters seeds the half step.

:func:`run_continuation` writes one folder per stage under ``out`` (an ordinary
optimisation folder of :mod:`coman_model.optimize.run`: history, every evaluation,
best_params.json, checkpoint) and ``continuation.json``: the stages done, with the
parameters that walk at each, and the schedule still to go. It resumes from there, and
the stage in progress resumes from its own checkpoint.
"""
from __future__ import annotations

import copy
import json
import zlib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .evaluate import WalkSettings, run_task
from .fitness import over_seeds
from .gaitfile import gait_inputs
from .run import Optimization, atomic_write, make_optimizer, run_summary
from .space import get_space

STATE = "continuation.json"


@dataclass(frozen=True)
class Stage:
    """One walker on the homotopy: a name (folder name, unique) and the WalkSettings
    fields that define it (merged into the continuation's base settings)."""
    name: str
    settings: dict = field(default_factory=dict)


def midpoint(a: Stage, b: Stage, name=None) -> Stage:
    """The stage half way between a and b: numeric fields (and numeric entries of dict
    fields) averaged; others taken from b. Used to halve a homotopy step. name: its
    name (default b's with "_h")."""
    def mid(x, y):
        if isinstance(x, dict) and isinstance(y, dict):
            return {k: mid(x.get(k, 0.0 if isinstance(y[k], (int, float)) else y[k]), y[k])
                    for k in y}
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(y, bool):
            return 0.5 * (x + y)
        return y
    return Stage(name or f"{b.name}_h", mid(a.settings, b.settings))


def _settings(base: WalkSettings, stage: Stage) -> WalkSettings:
    return replace(base, **stage.settings)


def score(x, settings, seeds, executor):
    """Fitness of parameter vector x over the seeds (the worst, or as
    settings.over_seeds says: fitness.over_seeds) and its per-seed results."""
    results = executor.map(run_task, [(settings, np.asarray(x, float), int(s)) for s in seeds])
    value, _ = over_seeds([r["fitness"] for r in results], settings.over_seeds)
    return float(value), results


def _load(out: Path):
    p = out / STATE
    return json.loads(p.read_text()) if p.exists() else None


def _save(out: Path, state):
    atomic_write(out / STATE, (json.dumps(state, indent=2) + "\n").encode())


def run_continuation(out, base: WalkSettings, schedule, x0, executor, *, evals=3,
                     validate=3, population=16, sigma=0.08, max_iterations=60, target=100.0,
                     seed=0, max_splits=3, progress=True, log=print, method="cmaes"):
    """Follow walking along `schedule` (list of Stage) from parameters x0 (the space's
    units) that walk at the first stage. evals: noise seeds per candidate in the
    corrector (worst counts); validate: further noise seeds a stage's parameters must
    also pass (a corrector's best is re-scored on them, so a candidate that was lucky on
    its seeds is not taken: its best fitness drops to the validated worst and the search
    goes on; every candidate validated gets seeds of its own); population, sigma (unit
    cube), max_iterations: the corrector CMA-ES of each stage; target: fitness that
    counts as walking (paced fitness: 100 = on pace for the whole run in every seed);
    max_splits: how often one step may be halved. Returns the state dict (also in
    out/continuation.json); state["done"][-1]["x"] walks at the last stage reached;
    state["failed"] names the stage that could not be reached. method: the corrector,
    "cmaes" (sigma: its initial step) or "pso" (sigma: the side of the start box around
    the parameters, in the unit cube)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    space = base.space() if callable(base.space) else get_space(base.space)
    state = _load(out)
    if state is None:
        state = dict(base=base.to_dict(), todo=[[s.name, s.settings, 0] for s in schedule],
                     done=[], failed=None, evaluations=0)
        x = np.asarray(x0, dtype=float)
    else:
        x = np.asarray(state["done"][-1]["x"] if state["done"] else x0, dtype=float)
        if state["failed"]:
            return state

    def seeds_of(name, n):   # noise seeds of a stage: fixed by (seed, stage name), so a
        # resumed continuation sees the same seeds
        g = np.random.Generator(np.random.PCG64([int(seed), 7, zlib.crc32(name.encode())]))
        return [int(s) for s in g.integers(0, 2**31 - 1, n)]

    prev = Stage(state["done"][-1]["name"], state["done"][-1]["settings"]) if state["done"] else None
    while state["todo"]:
        name, fields, splits = state["todo"][0]
        stage = Stage(name, fields)
        settings = _settings(base, stage)
        seeds = seeds_of(name, evals) + seeds_of(name + "/validate", validate)
        folder = out / (name if not splits else f"{name}_retry{splits}")
        worst, results = score(x, settings, seeds, executor)
        state["evaluations"] += len(seeds)
        how = "predictor"
        best_x, best_f = x, worst
        runs = [run_summary(r) for r in results]
        if worst < target:
            how = "corrector"
            if (folder / "checkpoint.pkl").exists():
                opt = Optimization.resume(folder)
            else:
                # a retry's corrector (a stage after `splits` halvings) draws with seed +
                # splits: the first attempt's seed, from the same start, would repeat
                # its failed search sample for sample
                run_seed = seed + splits
                opt = Optimization(folder, settings, space,
                                   make_optimizer(method, space.dim, population, run_seed,
                                                  space.to_unit(x), sigma),
                                   evals, run_seed, dict(stage=name, stage_settings=fields)).start()
            n0 = opt.n_evaluations
            while opt.iteration < max_iterations:
                opt.run(max_iterations, executor, progress=progress, target=target)
                if not opt.reached(target) or not validate:
                    break
                # fresh validation seeds for every candidate validated (named by the
                # iteration, so a resumed stage draws the same): with one fixed set, a
                # corrector that validates many candidates ends up taking one that passes
                # those seeds by chance (R5's v_ref 0.41 stage: 8 of 8 on its seeds, 10 of
                # 20 fresh; docs/gait.md, "The stall margin")
                vseeds = seeds_of(f"{name}/validate@{opt.iteration}", validate)
                vf, vres = score(opt.best["x"], settings, vseeds, executor)
                state["evaluations"] += len(vseeds)
                opt.best["validated"] = float(vf)
                opt.best["runs"] = list(opt.best["runs"]) + [run_summary(r) for r in vres]
                if vf < target:   # lucky on its seeds: search on
                    opt.best["fitness"] = float(vf)
                opt.write_best()
                opt.checkpoint()
                if vf >= target:
                    break
            state["evaluations"] += opt.n_evaluations - n0
            if opt.best is not None and opt.best["fitness"] > best_f:
                best_x, best_f = np.asarray(opt.best["x"]), opt.best["fitness"]
                runs = opt.best["runs"]
        log(f"stage {name}: {how}, worst-of-{len(seeds)} fitness {best_f:.1f}")
        if best_f >= target:
            x = np.asarray(best_x)
            state["done"].append(dict(name=name, settings=fields, x=x.tolist(),
                                      fitness=float(best_f), how=how, runs=runs,
                                      params=dict(zip(space.names, map(float, x)))))
            state["todo"].pop(0)
            prev = stage
        elif prev is not None and splits < max_splits:
            state["halvings"] = state.get("halvings", 0) + 1
            half = midpoint(prev, stage, f"{name.split('_h')[0]}_h{state['halvings']}")
            log(f"stage {name} not reached: halving the step ({half.name})")
            # seed the half step with whichever of the old and the new parameters scores
            # better there (nothing to choose when the corrector found nothing better)
            if best_x is not x:
                hs = _settings(base, half)
                hseeds = seeds_of(half.name, evals + validate)
                f_old, _ = score(x, hs, hseeds, executor)
                f_new, _ = score(best_x, hs, hseeds, executor)
                state["evaluations"] += 2 * len(hseeds)
                if f_new > f_old:
                    x = np.asarray(best_x)
            state["todo"][0][2] = splits + 1
            state["todo"].insert(0, [half.name, half.settings, splits + 1])
        else:
            state["failed"] = dict(name=name, fitness=float(best_f), x=list(map(float, best_x)))
            _save(out, state)
            return state
        _save(out, state)
    return state


# ---- the homotopies ------------------------------------------------------------------------
def scaled_human_schedule(steps=10, parts=("foot", "shank", "thigh", "hat")):
    """Stages from the scaled human (B1b, alpha = 0: the start, where the initial
    parameters must walk) to the scaled human with the CoMan's segments `parts` (B2,
    alpha = 1), in `steps` equal steps of the blend fraction alpha
    (coman_model.human.blend_segments)."""
    out = []
    for i in range(0, steps + 1):
        a = i / steps
        out.append(Stage(f"a{a:.3f}", dict(bridge=dict(toward_coman={k: a for k in parts},
                                                       scale_time=True))))
    return out


#: paced-fitness constants of the scaled-human stages: its gait runs at 0.55-0.9 m/s
#: (docs/validation.md), so on pace means 0.3 m/s after 2 s and any speed within
#: 0.6 +- 0.3 m/s enters the speed term; the rest as FitnessSettings
SCALED_HUMAN_FITNESS = dict(v_pace=0.3, v_ref=0.6, v_margin=0.3)


def scaled_human_base(t_end=10.0):
    """The WalkSettings every scaled-human stage starts from (5 % noise, gh2010 space)."""
    return WalkSettings(t_end=t_end, fitness="paced", fitness_settings=dict(SCALED_HUMAN_FITNESS),
                        space="gh2010", walker="scaled-human", noise=True,
                        bridge=dict(scale_time=True))


def coman_morph_schedule(steps=10, parts=("foot", "trunk")):
    """Stages from the CoMan GroundWalker dressed as B2 (Geyer's scaled foot shape, the
    upper body's CoM on the hip vertical, no virtual-trunk offset: morph 0, the start) to
    the real CoMan GroundWalker (morph 1: bridge step B3, ideal torque sources), in `steps`
    equal steps (coman_model.human.coman_morph_params)."""
    return [Stage(f"m{i / steps:.3f}", dict(bridge=dict(morph={k: i / steps for k in parts},
                                                        actuation="ideal")))
            for i in range(0, steps + 1)]


def coman_morph_base(t_end=10.0):
    """The WalkSettings of the CoMan morph stages (5 % noise, gh2010 space, paced fitness
    with the scaled human's constants: the gait still runs at its natural 0.5-0.9 m/s)."""
    return WalkSettings(t_end=t_end, fitness="paced", fitness_settings=dict(SCALED_HUMAN_FITNESS),
                        space="gh2010", walker="coman-morph", noise=True,
                        bridge=dict(actuation="ideal"))


def set_path(settings: dict, path: str, value) -> dict:
    """Copy of a WalkSettings field dict with the dotted `path` set to value, e.g.
    ``fitness_settings.v_ref`` or ``bridge.morph.foot`` (missing dicts are created)."""
    out = copy.deepcopy(settings)
    keys = path.split(".")
    d = out
    for k in keys[:-1]:
        d = d.setdefault(k, {})
        if not isinstance(d, dict):
            raise ValueError(f"{path}: {k} is not a dict field")
    d[keys[-1]] = value
    return out


def parse_sets(items) -> dict:
    """{dotted path: value} of command-line changes 'PATH=JSON' (ValueError names the bad
    one), e.g. ``['bridge.start="home"', 'bridge.initial_speed=0']``."""
    out = {}
    for item in items:
        path, sep, value = item.partition("=")
        if not sep or not path:
            raise ValueError(f"{item!r} is not PATH=VALUE")
        try:
            out[path] = json.loads(value)
        except json.JSONDecodeError as exc:
            raise ValueError(f"{item!r}: the value is not JSON ({exc}); quote strings "
                             "as '\"home\"'") from None
    return out


def apply_sets(settings: WalkSettings, items) -> WalkSettings:
    """`settings` with each 'PATH=JSON' of `items` applied (:func:`parse_sets`,
    :func:`set_path`); ValueError names what is wrong."""
    fields = settings.to_dict()
    for path, value in parse_sets(items).items():
        fields = set_path(fields, path, value)
    try:
        return WalkSettings(**fields)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{' '.join(items)}: {exc}") from None


def ramp_schedule(base: WalkSettings, path: str, values, fixed=None):
    """Stages that set the dotted WalkSettings `path` to each of `values` in turn (on top
    of `base` and of the `fixed` {path: value} changes), e.g. the target speed
    ``fitness_settings.v_ref`` from the gait's own speed down to the report's 0.4 m/s.
    The first value should be one where the starting parameters walk."""
    fields = base.to_dict()
    for k, v in (fixed or {}).items():
        fields = set_path(fields, k, v)
    leaf = path.split(".")[-1]
    return [Stage(f"{leaf}={v:g}" if isinstance(v, (int, float)) else f"{leaf}={v}",
                  {k: w for k, w in set_path(fields, path, v).items()
                   if k in {path.split('.')[0], *[f.split('.')[0] for f in (fixed or {})]}})
            for v in values]


SCHEDULES = {"scaled-human": (scaled_human_schedule, scaled_human_base),
             "coman-morph": (coman_morph_schedule, coman_morph_base)}


def final_gait(out, stage=None):
    """(reflex dict, WalkSettings, provenance) of the last stage a continuation folder
    reached, or of its reached stage named `stage`: what a gait file holds
    (coman_model.optimize.gaitfile.save_gait)."""
    out = Path(out)
    state = _load(out)
    if not state or not state["done"]:
        raise ValueError(f"{out}: no stage reached yet ({STATE} missing or empty)")
    names = [d["name"] for d in state["done"]]
    if stage is not None and stage not in names:
        raise ValueError(f"{out}: no reached stage {stage!r} (reached: {', '.join(names)})")
    last = state["done"][-1 if stage is None else names.index(stage)]
    settings = _settings(WalkSettings(**state["base"]), Stage(last["name"], last["settings"]))
    space = get_space(settings.space)
    cmd = out / "command.txt"
    prov = dict(folder=out.name, stage=last["name"], how=last["how"],
                fitness=last["fitness"], evaluations=state["evaluations"],
                stages=[d["name"] for d in state["done"]],
                command=cmd.read_text().splitlines()[-1] if cmd.exists() else None)
    reflex, settings = gait_inputs(space, np.asarray(last["x"]), settings)
    return reflex, settings, prov


def leg_wall_time(out) -> float:
    """Wall time [s] of the corrector optimisations of a continuation folder (from their
    history.csv; the predictor checks, a few walks per stage, are not included)."""
    from .run import HISTORY, read_history
    total = 0.0
    for h in Path(out).glob(f"*/{HISTORY}"):
        wall = read_history(h)["wall_time"]
        if len(wall):
            total += float(wall[-1])
    return total


def chain_provenance(legs, stage=None, origin=None) -> dict:
    """Provenance of a gait found by a chain of continuations (folders in order): each
    leg's command, stages, evaluations and corrector wall time, and the totals; stage:
    the last leg's stage the gait is (default its last). origin: the provenance of the
    gait file the first leg started from (``--from GAIT.json``): its legs go in front,
    and its start search (a gait file's ``start``, tools/optimize_start.py) is kept
    and counted, so the chain reads from its very beginning."""
    origin = origin or {}
    out = list(origin.get("legs", []))
    for k, leg in enumerate(legs):
        _, _, prov = final_gait(leg, stage if k == len(legs) - 1 else None)
        out.append(dict(prov, wall_time=round(leg_wall_time(leg), 1)))
    start = origin.get("start") or {}
    return dict(method="continuation (coman_model.optimize.continuation): predictor + CMA-ES "
                       "corrector with validation seeds, step halving",
                legs=out, **(dict(start=start) if start else {}),
                evaluations=sum(p["evaluations"] for p in out) + start.get("evaluations", 0),
                wall_time=round(sum(p["wall_time"] for p in out)
                                + start.get("wall_time", 0.0), 1))
