"""The optimisation driver: iterations, logs, atomic checkpoints, resume.

One iteration: ``optimizer.ask()`` (unit cube) -> parameters -> K noise seeds (drawn
for the iteration, shared by its candidates) -> ``K x population`` evaluations through
the executor -> each candidate's fitness is the worst of its K runs (report s.5.3.1; or
their mean, fitness.over_seeds, ``settings.over_seeds``) ->
``optimizer.tell(-fitness)`` -> logs -> checkpoint.

Files in the output folder:

=================  ==================================================================
history.csv        per iteration: best fitness of the iteration and its stage, best so
                   far, mean fitness, evaluations so far, wall time so far [s]
evaluations.csv    every run: iteration, candidate, run, noise seed, every fitness term,
                   the parameters
best_params.json   the best candidate so far (worst-of-K fitness) and its provenance
checkpoint.pkl     the whole state (optimizer incl. its RNG states, the seed RNG,
                   iteration, best, byte offsets of the two CSV logs), written
                   atomically (temporary file, fsync, rename) after every iteration
=================  ==================================================================

Resume: load the checkpoint, cut both CSV logs back to its offsets (rows of an
iteration that was interrupted are dropped and redone) and go on. As every random draw
comes from state inside the checkpoint and the evaluations are deterministic functions
of (parameters, seed), a run killed at any point ends identical to an uninterrupted
one (apart from the wall-time columns).
"""
from __future__ import annotations

import csv
import io
import json
import os
import pickle
import time
from pathlib import Path

import numpy as np

from .cmaes import CMAES
from .fitness import over_seeds
from .pso import PSO

CHECKPOINT = "checkpoint.pkl"
HISTORY = "history.csv"
EVALUATIONS = "evaluations.csv"
#: the first columns of evaluations.csv, before the fitness terms and the parameters
EVAL_KEYS = ("iteration", "candidate", "run", "seed")
BEST = "best_params.json"
HISTORY_COLUMNS = ("iteration", "best_fitness", "best_stage", "best_so_far", "mean_fitness",
                   "evaluations", "wall_time")
METHODS = ("pso", "cmaes")
#: terms of the best candidate's runs copied into best_params.json
RUN_SUMMARY = ("fitness", "stage", "duration", "distance", "mean_speed", "fail_reason",
               "max_abs_torque")
FORMAT = 1


def run_summary(result: dict) -> dict:
    """The RUN_SUMMARY terms of one evaluation's result (those it has)."""
    return {t: result[t] for t in RUN_SUMMARY if t in result}


def make_optimizer(method, dim, population, seed, x0=None, spread=None):
    """PSO or CMA-ES in the unit cube. x0: warm start (unit cube) or None; spread: PSO
    start box width around x0 (default 1, the whole box; ignored without x0), CMA-ES
    initial sigma (default 0.2)."""
    if method == "pso":
        return PSO(dim, n_particles=population, seed=seed, x0=x0,
                   spread=1.0 if spread is None else spread)
    if method == "cmaes":
        return CMAES(dim, popsize=population, seed=seed, x0=x0,
                     sigma0=0.2 if spread is None else spread)
    raise ValueError(f"unknown method {method!r}; known: {METHODS}")


def atomic_write(path, data: bytes) -> None:
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _csv_bytes(rows) -> bytes:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    for r in rows:
        w.writerow([repr(v) if isinstance(v, float) else v for v in r])
    return buf.getvalue().encode()


def _append(path, data: bytes) -> int:
    with open(path, "ab") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
        return f.tell()


class Optimization:
    """State and loop of one optimisation (see the module docstring).

    out: folder; settings: WalkSettings or SyntheticSettings (has evaluate(x, seed),
    term_names, over_seeds, to_dict()); space: ParameterSpace; optimizer: PSO or CMAES; evals: K
    runs per candidate; seed: seed of the noise-seed generator; provenance: dict stored
    in best_params.json (command line, ...); on_event: optional callback(name,
    iteration) at 'evaluated' (after the evaluations), 'logged' (CSV rows written) and
    'checkpointed' of each iteration (tests kill the process there).
    """

    def __init__(self, out, settings, space, optimizer, evals=5, seed=0, provenance=None):
        self.out = Path(out)
        self.settings, self.space, self.optimizer = settings, space, optimizer
        self.evals = int(evals)
        if self.evals < 1:
            raise ValueError("evals (runs per candidate) must be >= 1")
        self.seed = int(seed)
        self.seed_rng = np.random.Generator(np.random.PCG64([self.seed, 12]))
        self.iteration = 0
        self.n_evaluations = 0
        self.wall_time = 0.0
        self.best = None
        self.provenance = dict(provenance or {})
        self.offsets = {}
        self.terms = tuple(settings.term_names)   # the logged terms (resume: the log's own)
        self.on_event = None

    # ---- files ------------------------------------------------------------------------
    @property
    def eval_columns(self):
        return EVAL_KEYS + self.terms + tuple(self.space.names)

    def start(self):
        """Create the folder and the CSV headers (a new optimisation)."""
        self.out.mkdir(parents=True, exist_ok=True)
        if (self.out / CHECKPOINT).exists():
            raise FileExistsError(f"{self.out} holds a checkpoint: resume it or use another folder")
        for name, cols in ((HISTORY, HISTORY_COLUMNS), (EVALUATIONS, self.eval_columns)):
            atomic_write(self.out / name, _csv_bytes([cols]))
            self.offsets[name] = (self.out / name).stat().st_size
        self.checkpoint()
        return self

    def checkpoint(self):
        state = dict(format=FORMAT, settings=self.settings, space=self.space,
                     optimizer=self.optimizer, evals=self.evals, seed=self.seed,
                     seed_rng=self.seed_rng, iteration=self.iteration,
                     n_evaluations=self.n_evaluations, wall_time=self.wall_time, best=self.best,
                     provenance=self.provenance, offsets=dict(self.offsets))
        atomic_write(self.out / CHECKPOINT, pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL))

    @classmethod
    def resume(cls, out):
        """The optimisation saved in folder `out`, logs cut back to its checkpoint."""
        out = Path(out)
        path = out / CHECKPOINT
        if not path.exists():
            raise FileNotFoundError(f"{out}: no {CHECKPOINT} to resume")
        state = pickle.loads(path.read_bytes())
        if state.get("format") != FORMAT:
            raise ValueError(f"{path}: checkpoint format {state.get('format')} != {FORMAT}")
        self = cls(out, state["settings"], state["space"], state["optimizer"], state["evals"],
                   state["seed"], state["provenance"])
        for k in ("seed_rng", "iteration", "n_evaluations", "wall_time", "best", "offsets"):
            setattr(self, k, state[k])
        for name, size in self.offsets.items():
            have = (out / name).stat().st_size if (out / name).exists() else -1
            if have < size:
                raise ValueError(f"{out / name} is shorter ({have} bytes) than its checkpoint "
                                 f"offset ({size} bytes): the log was edited or lost")
            with open(out / name, "r+b") as f:
                f.truncate(size)
        # a log begun before a term was added keeps its columns
        with open(out / EVALUATIONS, newline="") as f:
            header = next(csv.reader(f))
        self.terms = tuple(header[len(EVAL_KEYS):len(header) - len(self.space.names)])
        return self

    def _event(self, name, iteration):
        if self.on_event is not None:
            self.on_event(name, iteration)

    # ---- one iteration ----------------------------------------------------------------
    def step(self, executor):
        """One ask / evaluate / tell / log / checkpoint cycle; returns the history row."""
        from .evaluate import run_task
        wall = time.perf_counter()
        it = self.iteration
        U = self.optimizer.ask()
        X = self.space.from_unit(U)
        seeds = self.seed_rng.integers(0, 2**31 - 1, self.evals)
        tasks = [(self.settings, X[j], int(s)) for j in range(len(X)) for s in seeds]
        results = executor.map(run_task, tasks)
        self._event("evaluated", it)
        K = self.evals
        fit = np.array([r["fitness"] for r in results], dtype=float).reshape(len(X), K)
        fit = np.where(np.isfinite(fit), fit, -np.inf)
        score, worst_k = over_seeds(fit, self.settings.over_seeds)
        self.optimizer.tell(U, -score)
        j = int(np.argmax(score))
        stage_j = results[j * K + int(worst_k[j])].get("stage", 0)
        if self.best is None or score[j] > self.best["fitness"]:
            self.best = dict(fitness=float(score[j]), stage=int(stage_j), iteration=self.iteration,
                             candidate=j, x=X[j].tolist(), seeds=[int(s) for s in seeds],
                             runs=[run_summary(results[j * K + k]) for k in range(K)])
        self.n_evaluations += len(tasks)
        self.wall_time += time.perf_counter() - wall
        terms = self.terms
        rows = [(self.iteration, i // K, i % K, int(seeds[i % K]))
                + tuple(r.get(t, "") for t in terms) + tuple(float(v) for v in X[i // K])
                for i, r in enumerate(results)]
        hist = (self.iteration, float(score[j]), int(stage_j), float(self.best["fitness"]),
                float(np.mean(score[np.isfinite(score)])) if np.isfinite(score).any() else float("nan"),
                self.n_evaluations, round(self.wall_time, 3))
        self.offsets[EVALUATIONS] = _append(self.out / EVALUATIONS, _csv_bytes(rows))
        self.offsets[HISTORY] = _append(self.out / HISTORY, _csv_bytes([hist]))
        self.iteration += 1
        self._event("logged", it)
        self.write_best()
        self.checkpoint()
        self._event("checkpointed", it)
        return dict(zip(HISTORY_COLUMNS, hist))

    def write_best(self):
        if self.best is None:
            return
        b = self.best
        settings = self.settings.to_dict()
        prov = dict(self.provenance, method=self.optimizer.method, seed=self.seed,
                    iterations=self.iteration, evaluations=self.n_evaluations,
                    runs_per_candidate=self.evals, wall_time=round(self.wall_time, 3),
                    optimizer=self.optimizer.describe(), settings=settings)
        if hasattr(self.settings, "controller_config"):
            prov["controller_options"] = self.settings.controller_config().to_dict()
        doc = dict(params=dict(zip(self.space.names, b["x"])), fitness=b["fitness"],
                   stage=b["stage"], found_at_iteration=b["iteration"], candidate=b["candidate"],
                   noise_seeds=b["seeds"], runs=b["runs"], space=self.space.name,
                   provenance=prov)
        atomic_write(self.out / BEST, (json.dumps(doc, indent=2, default=_jsonable) + "\n").encode())

    # ---- loop -------------------------------------------------------------------------
    def run(self, iterations, executor, progress=True, target=None):
        """Iterate until `iterations` iterations are done in total (resumed ones count),
        or until the best fitness reaches `target` (None: no early stop)."""
        from tqdm import tqdm
        bar = tqdm(total=iterations, initial=min(self.iteration, iterations), unit="it",
                   disable=not progress, desc=f"{self.optimizer.method}", dynamic_ncols=True)
        try:
            while self.iteration < iterations and not self.reached(target):
                row = self.step(executor)
                bar.update(1)
                bar.set_postfix(best=f"{row['best_so_far']:.1f}", stage=self.best["stage"],
                                it_best=f"{row['best_fitness']:.1f}", evals=self.n_evaluations)
        finally:
            bar.close()
        return self

    def reached(self, target):
        """Whether the best fitness so far is at least `target` (None: never)."""
        return target is not None and self.best is not None and self.best["fitness"] >= target


def _jsonable(v):
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")


def read_history(path):
    """history.csv as a dict of numpy arrays."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {c: np.array([float(r[c]) for r in rows]) for c in HISTORY_COLUMNS}
