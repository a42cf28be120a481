"""The one evaluation function: build a walk, simulate it, score it.

:func:`evaluate` ``(x, settings, seed) -> dict`` is all the optimizers see of the
simulation. It runs in the worker processes; the model and the compiled loop are loaded
once per process (``mbs.load`` is cached and the loop is numba-cached on disk), so a
worker compiles at most once and then evaluates any number of candidates.

A simulation that fails (:class:`mbs.dirdyn.SimulationError`: non-finite state,
singular mass matrix, ...) or raises anything else scores as a fall at the time it
stopped, with ``crashed = True`` and the message in ``error``: it never stops the
optimisation.
"""
from __future__ import annotations

import functools
import inspect
import time
from dataclasses import dataclass, field, asdict, replace

import numpy as np

from . import fitness as fit
from .space import get_space, reflex_space_name, DEFAULT_SPACE


#: the walkers an optimisation can tune (WalkSettings.walker): "coman" is
#: coman_model.walking.walk with the fields of WalkSettings; the others are functions of
#: coman_model.human (reflex, seed, noise, **WalkSettings.bridge) -> (data, hooks, meta, dt)
_BRIDGE_WALKERS = {"scaled-human": "scaled_walk", "coman-morph": "coman_walk"}
WALKERS = ("coman",) + tuple(_BRIDGE_WALKERS)


@dataclass
class WalkSettings:
    """Everything fixed during an optimisation (picklable; sent with every task).

    t_end: walk duration [s] (report Table 5.1: 15 s); fitness: name in
    :data:`coman_model.optimize.fitness.FITNESSES`; fitness_settings: its constants
    (dict of FitnessSettings fields); model: mbs model name; start, initial_speed, hold,
    step_angle: :func:`coman_model.walking.walk` options; config: ControllerConfig
    fields overriding the defaults (a bridge walker's: on top of its own config); space:
    parameter space name; dt: RK4 step [s] (report Table 5.1: 0.5 ms); record_dt: record
    spacing [s]; noise: stimulation noise (report Table 5.1: 5 %, 10 Hz, the
    ControllerConfig defaults); push: optional trunk
    push (dict of :func:`coman_model.perturb.push_spec` arguments); walker: the walk
    builder (:data:`WALKERS`), bridge: its arguments; start_servo: the sagittal joints'
    start servo (:func:`coman_model.interface.start_servo_spec` arguments, any walker);
    fixed_reflex: the reflex parameters of a space that searches something else (the
    start servo's, :func:`coman_model.optimize.space.start_servo_space`); pinned: reflex
    parameters held at these values whatever the candidate's (a continuation in one
    reflex parameter: ``--ramp pinned.G_HAM_HFL=0.1,0.5,1``; the searched copy of a
    pinned parameter has no effect).
    """
    t_end: float = 15.0
    fitness: str = "report"
    fitness_settings: dict = field(default_factory=dict)
    model: str = "coman_groundwalker"
    start: str = "home"
    initial_speed: float | None = None
    hold: float = 0.0
    step_angle: float = 0.2
    config: dict = field(default_factory=dict)
    space: str = DEFAULT_SPACE
    dt: float = 5e-4
    record_dt: float = 2e-3
    noise: bool = True
    push: dict | None = None
    walker: str = "coman"
    bridge: dict = field(default_factory=dict)
    start_servo: dict | None = None
    fixed_reflex: dict | None = None
    pinned: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.walker not in WALKERS:
            raise ValueError(f"unknown walker {self.walker!r}; known: {WALKERS}")
        fit.get_fitness(self.fitness)
        get_space(self.space)
        self.controller_config()
        fit.FitnessSettings(**self.fitness_settings)
        if self.start_servo is not None:
            from coman_model.interface import start_servo_spec
            start_servo_spec(**self.start_servo)
        if self.pinned:
            reflex = get_space(reflex_space_name(self.space))
            unknown = sorted(set(self.pinned) - set(reflex.names))
            if unknown:
                raise ValueError(f"pinned: {', '.join(unknown)} not reflex parameters of "
                                 f"space {self.space!r}")
            reflex.validate({**dict(zip(reflex.names, reflex.defaults)), **self.pinned})

    def controller_config(self):
        import controller
        return controller.ControllerConfig.from_dict(
            {**controller.ControllerConfig().to_dict(), **self.config})

    def to_dict(self):
        return asdict(self)

    def refined(self, k: int) -> "WalkSettings":
        """The same walk integrated with the RK4 step divided by k (an integer >= 1), and
        the same model: the coman-morph walker's ground damping cap depends on the step
        it is computed for (coman_model.human.ground_damping_cap), so it stays at the
        original step's value. A gait that is a solution of the model, and not of its
        integration error, walks the same at every k (docs/gait.md, "Integration
        error")."""
        if int(k) != k or k < 1:
            raise ValueError(f"refine: k must be an integer >= 1, got {k!r}")
        if self.walker == "coman":   # walking.walk: a fixed ground law, the step is dt
            return replace(self, dt=self.dt / k)
        if self.walker != "coman-morph":
            raise ValueError(f"refine: not available for walker {self.walker!r}")
        from coman_model.human import coman_walk
        dt0 = self.bridge.get("dt", inspect.signature(coman_walk).parameters["dt"].default)
        cap_dt = self.bridge.get("cap_dt") or dt0
        return replace(self, bridge={**self.bridge, "dt": dt0 / k, "cap_dt": cap_dt})

    @property
    def term_names(self):
        return fit.TERM_NAMES + ("error", "eval_wall")

    @property
    def over_seeds(self):
        """How a candidate's K runs make its fitness (fitness.over_seeds)."""
        return fit.FitnessSettings(**self.fitness_settings).over_seeds

    def evaluate(self, x, seed):
        return evaluate(x, self, seed)


def walk_record(run, t_end, crashed=False) -> fit.WalkRecord:
    """The fitness inputs of a walking Run (coman_model.walking channels)."""
    m = run.meta
    pitch = run.joint("FB_R2").copy() if len(run.t) else np.zeros(0)
    if "WaistSag" in m.get("joints", []) and len(run.t):
        pitch += run.joint("WaistSag")
    fell = False
    if m.get("stop_reason") == "stop condition":
        # walk_stop: the waist below fall_z (a fall) or a non-finite torque (a crash)
        z_final = m["final_state"]["q"][m["joints"].index("FB_T3")]
        fell = True
        crashed = crashed or not z_final < m.get("fall_z", fit.FitnessSettings.fall_z)
    return fit.WalkRecord(t=run.t, waist_x=run["waist_pos"][:, 0], waist_z=run["waist_pos"][:, 2],
                          pitch=pitch, act=run["act"], stance=run["stance"],
                          tau=run["tau_ref_robot"], t_end=t_end, fell=fell, crashed=crashed)


@functools.lru_cache(maxsize=None)
def _model(name):
    """The generated model, loaded once per worker process (mbs.load rebuilds and checks
    the description at every call: about 6 ms)."""
    import mbs
    return mbs.load(name)


def build_walk(reflex, settings: WalkSettings, seed):
    """(data, hooks, meta, dt) of one walk of the reflex parameters `reflex` (dict) under
    `settings` with noise seed `seed`: what an evaluation simulates, and what
    tools/walk.py runs for a shipped gait. settings.pinned replaces parameters of reflex."""
    reflex = {**reflex, **settings.pinned}
    if settings.walker in _BRIDGE_WALKERS:
        from coman_model import human
        make = getattr(human, _BRIDGE_WALKERS[settings.walker])
        kw = dict(settings.bridge)
        if settings.config:   # ControllerConfig fields on top of the bridge's own config
            kw["config_changes"] = {**kw.get("config_changes", {}), **settings.config}
        if settings.start_servo is not None:
            kw["start_servo"] = settings.start_servo
        if settings.push is not None:
            if settings.walker != "coman-morph":
                raise ValueError(f"walker {settings.walker!r} takes no push")
            kw["push"] = settings.push
        return make(reflex=reflex, seed=int(seed), noise=settings.noise, **kw)
    from coman_model.walking import walk
    data, hooks, meta = walk(model=_model(settings.model), reflex=reflex, seed=int(seed),
                             noise=settings.noise, start=settings.start,
                             initial_speed=settings.initial_speed, hold=settings.hold,
                             config=settings.controller_config(),
                             step_angle=settings.step_angle, push=settings.push,
                             start_servo=settings.start_servo)
    return data, hooks, meta, settings.dt


def simulate_walk(x, settings: WalkSettings, seed):
    """(Run or None, crashed, error text) of one walk of parameter vector x."""
    from mbs.dirdyn import SimulationError, simulate
    reflex, settings = get_space(settings.space).walk_inputs(x, settings)
    data, hooks, meta, dt = build_walk(reflex, settings, seed)
    save_every = max(1, int(round(settings.record_dt / dt)))
    try:
        run = simulate(data, hooks, t_end=settings.t_end, dt=dt,
                       save_every=save_every, meta=meta, progress=False)
        return run, False, ""
    except SimulationError as exc:
        return exc.result, True, str(exc)
    except (ArithmeticError, ValueError, RuntimeError) as exc:  # noqa: BLE001 - logged as a fall
        return None, True, f"{type(exc).__name__}: {exc}"


def _empty_record(t_end):
    z = np.zeros(1)
    return fit.WalkRecord(t=z, waist_x=z, waist_z=z, pitch=z, act=np.zeros((1, 14)),
                          stance=np.zeros((1, 2)), tau=np.zeros((1, 6)), t_end=t_end,
                          crashed=True)


def evaluate(x, settings: WalkSettings, seed=0) -> dict:
    """Every fitness term of one walk of parameter vector x (the space's own units)
    with noise seed `seed`: the fitness named by settings, its four stage terms, the
    walk measures (coman_model.optimize.fitness.TERM_NAMES), 'error' and the wall
    time 'eval_wall' [s]."""
    wall = time.perf_counter()
    run, crashed, error = simulate_walk(x, settings, seed)
    if run is None or len(run.t) == 0:
        rec = _empty_record(settings.t_end)
    else:
        rec = walk_record(run, settings.t_end, crashed)
    fs = fit.FitnessSettings(**settings.fitness_settings)
    terms = fit.get_fitness(settings.fitness)(rec, fs)
    if rec.crashed and not error:
        error = "stopped by a non-finite controller torque"
    terms.update(error=error.replace("\n", " ")[:300], eval_wall=time.perf_counter() - wall)
    return terms


def run_task(task):
    """Executor entry point: task = (settings, x, seed) -> settings.evaluate(x, seed)."""
    settings, x, seed = task
    return settings.evaluate(np.asarray(x, dtype=float), seed)


# --------------------------------------------------------------------------------------
# synthetic objectives (tests, benchmarks of the machinery)
# --------------------------------------------------------------------------------------
def sphere(x):
    return float(np.sum(np.asarray(x) ** 2))


def rastrigin(x):
    x = np.asarray(x)
    return float(10.0 * x.size + np.sum(x ** 2 - 10.0 * np.cos(2.0 * np.pi * x)))


SYNTHETIC = {"sphere": sphere, "rastrigin": rastrigin}


@dataclass
class SyntheticSettings:
    """A cheap objective in the evaluate interface: fitness = -(f(x - offset) + noise),
    with noise = noise_amp * N(0, 1) drawn from the seed (so 'worst of K' is exercised);
    offset moves the optimum (a homotopy for the continuation's tests). The parameter
    space is the box [lower, upper]^dim."""
    function: str = "sphere"
    dim: int = 3
    lower: float = -5.12
    upper: float = 5.12
    noise_amp: float = 0.0
    t_end: float = 0.0
    fitness: str = "synthetic"
    offset: float = 0.0
    over_seeds: str = "worst"

    def space(self):
        from .space import ParameterSpace
        return ParameterSpace(name=f"{self.function}{self.dim}",
                              names=tuple(f"x{i}" for i in range(self.dim)),
                              lower=np.full(self.dim, self.lower),
                              upper=np.full(self.dim, self.upper), defaults=np.zeros(self.dim))

    def to_dict(self):
        return asdict(self)

    @property
    def term_names(self):
        return ("fitness", "stage", "f", "noise")

    def evaluate(self, x, seed):
        f = SYNTHETIC[self.function](np.asarray(x) - self.offset)
        noise = self.noise_amp * float(np.random.default_rng(int(seed)).normal())
        return dict(fitness=-(f + noise), stage=1, f=f, noise=noise)
