"""The SkyWalker muscle experiments of report s.7.1: the robot hung from its neck ropes,
the six sagittal leg joints under the Hill-muscle torques of the controller, the
stimulations scripted instead of computed by the reflex rules.

* :func:`hfl_ramp` (s.7.1.1, figure 7.3; s.3.1.1, figure 3.7): every stimulation at its
  minimum 0.01, then the left HFL stimulation ramps to 1 over ``ramp`` s, holds ``hold``
  s and ramps back down over ``ramp`` s;
* :func:`muscle_sweep` (s.7.1.2): the same trapezoid for HFL, GLU, HAM, VAS, GAS, TA,
  SOL of the left leg in turn, with ``gap`` s at rest between them;
* :func:`hfl_push` (s.7.1.3): HFL held at its maximum (``hold`` = 25 s) while
  horizontal pushes (:func:`push`: start, duration, force, point) act on the left leg.

The robot hangs in the air (report s.7.1): by default the ground is switched off (no
contact points), because the model's sole clearance when hung (2 cm,
``variants.SKY_CLEARANCE`` [EST]) is less than the toe drop of the relaxed ankles: with
every stimulation at 0.01 the ankles settle about 8 deg plantar-flexed and the toes brush
the ground (measured: up to 16 N per foot in hfl-ramp). ``ground=True`` keeps it.

Each returns ``(data, hooks, meta)`` for :func:`mbs.dirdyn.simulate`. The set-up is the
walk's (:func:`coman_model.walking.walk` with ``start="hang"`` on ``coman_skywalker``):
the same SEA torque loops, the same controller call through
:mod:`coman_model.interface` (muscle state, torques, soft limits) and the same record
(:func:`coman_model.interface.record_walk`), with two hooks replaced:

* ``controller`` = :func:`scripted_controller`: before each period it evaluates the
  stimulation profile at t and hands it to the controller in open loop
  (:func:`controller.hg_main.set_open_loop`: reflex rules skipped, noise and the
  [0.01, 1] clip still applied), then runs :func:`coman_model.interface.walk_controller`;
* ``ext_forces`` = :func:`pushes_ext_forces`: the plant's ground contacts plus the
  pushes that are on at t.

Stimulation profile: knots (t_k, S_k), S_k the 14 stimulations (index leg*7 + muscle,
right leg first, muscles SOL TA GAS VAS HAM GLU HFL), linear between knots and held
before the first and after the last. :func:`profile` builds the knots of a list of
trapezoids (:func:`trapezoid`).

``user`` blocks appended after the walk's (:data:`LAYOUT`, extending
``interface.WALK``): the knot and push counts, the profile's stimulations at the last
period, the held-joint flags, the knots (time [s], then the 14 stimulations [-]) and the
pushes (:data:`coman_model.perturb.PUSH` fields).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numba import njit

import controller as ctrl
from controller import hg_main as _hg
from controller.io import N_IN
from controller.muscles import ACT_MIN
from controller.params import MUSCLE_NAMES, N_MUSCLES, N_MUSCLES_LEG

from controller.io import ROBOT_JOINTS

from mbs.layout import Layout

from . import interface, plant, sea
from .perturb import PUSH, add_push, fill_push

MODEL = "coman_skywalker"
LEGS = ("right", "left")
#: report s.7.1.2: "HFL (hip); GLU (hip); HAM (hip and knee); VAS (knee); GAS (knee and
#: ankle); TA (ankle); SOL (ankle), all for the left leg"
SWEEP_ORDER = ("HFL", "GLU", "HAM", "VAS", "GAS", "TA", "SOL")
#: report s.7.1.1: 10 s at rest, 5 s ramp up, 5 s at 1.0, 5 s ramp down
REST, RAMP, HOLD = 10.0, 5.0, 5.0
#: report s.7.1.2: 5 s with every stimulation at 0.01 between two muscles
GAP = 5.0
#: report s.7.1.3: the HFL stimulation kept at its maximum for 25 s
PUSH_HOLD = 25.0

MAX_KNOTS = 64
MAX_PUSHES = 16
#: one knot of the stimulation profile: its fields (offsets from the knot's start)
KNOT = Layout("profile knot")
K_TIME = KNOT.field("time", "[s]")
K_STIM = KNOT.block("stim", N_MUSCLES, doc="the 14 stimulations [-]").offset
KW = KNOT.size
PW = PUSH.size
LAYOUT = interface.WALK.extend("SkyWalker muscle experiment")
E_NKNOT = LAYOUT.field("n_knots", f"number of knots in use (<= {MAX_KNOTS})")
E_NPUSH = LAYOUT.field("n_pushes", f"number of pushes in use (<= {MAX_PUSHES})")
E_STIM = LAYOUT.block("stim", N_MUSCLES, doc="the profile at the last controller period").offset
E_HELD = LAYOUT.block("held", 6, doc="1: robot joint j (controller.io.ROBOT_JOINTS order) "
                      "held at home by its motor position loop, the controller's torque "
                      "not applied").offset
KNOT0 = LAYOUT.block("knots", KW, MAX_KNOTS, doc="knot k (KNOT fields)").offset
PUSHES0 = LAYOUT.block("pushes", PW, MAX_PUSHES, doc="push k (perturb.PUSH fields)").offset
EXP0 = LAYOUT.base
EXP_W = LAYOUT.width

_S0 = interface.S0
_I0 = interface.I0
_P0 = interface.P0
_N_STATE = interface.N_STATE
_N_PARAMS = ctrl.params.N_PARAMS


def muscle_index(leg, muscle):
    """Index leg*7 + muscle of the stimulation / activation channels (leg 'right' or
    'left', muscle one of controller.params.MUSCLE_NAMES)."""
    if leg not in LEGS:
        raise ValueError(f"leg must be one of {LEGS}, got {leg!r}")
    if muscle not in MUSCLE_NAMES:
        raise ValueError(f"unknown muscle {muscle!r} (muscles: {', '.join(MUSCLE_NAMES)})")
    return N_MUSCLES_LEG * LEGS.index(leg) + MUSCLE_NAMES.index(muscle)


@dataclass(frozen=True)
class Trapezoid:
    """One stimulation trapezoid: muscle `index` (leg*7 + muscle) at `low` until
    `t_start` [s], linear to `high` over `ramp` [s], held `hold` [s], linear back to
    `low` over `ramp` [s]."""
    index: int
    t_start: float
    ramp: float
    hold: float
    low: float = ACT_MIN
    high: float = 1.0

    def __post_init__(self):
        if not 0 <= self.index < N_MUSCLES:
            raise ValueError(f"trapezoid: muscle index {self.index} outside 0..{N_MUSCLES - 1}")
        for name in ("t_start", "ramp", "hold"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0.0):
                raise ValueError(f"trapezoid: {name} must be finite and >= 0, got {v}")

    @property
    def knots(self):
        a = self.t_start + self.ramp
        b = a + self.hold
        return (self.t_start, a, b, b + self.ramp)

    @property
    def t_stop(self):
        return self.knots[-1]

    def value(self, t):
        """Stimulation at times t [s] (array)."""
        return np.interp(t, self.knots, (self.low, self.high, self.high, self.low))


def trapezoid(leg, muscle, t_start, ramp=RAMP, hold=HOLD, high=1.0):
    """:class:`Trapezoid` of one muscle by leg and name."""
    return Trapezoid(muscle_index(leg, muscle), float(t_start), float(ramp), float(hold),
                     high=float(high))


def profile(trapezoids):
    """Knots (times (n,), stimulations (n, 14)) of the stimulation profile made of the
    trapezoids on a baseline of 0.01: every trapezoid adds (value - low) to its muscle.
    The sum of piecewise-linear functions is linear between the union of their knots, so
    the knots reproduce it exactly."""
    times = np.unique(np.concatenate([[0.0]] + [p.knots for p in trapezoids]))
    stim = np.full((times.size, N_MUSCLES), ACT_MIN)
    for p in trapezoids:
        stim[:, p.index] += p.value(times) - p.low
    if times.size > MAX_KNOTS:
        raise ValueError(f"stimulation profile has {times.size} knots, at most {MAX_KNOTS}")
    return times, stim


def push(t_start, force, duration=1.0, point="l_ankle", lateral=0.0):
    """One horizontal push: force [N] along x (forward +, -: against the HFL's hip
    flexion), lateral [N] along y, from t_start [s] for duration [s], on a model point."""
    vals = dict(t_start=float(t_start), duration=float(duration), force=float(force),
                lateral=float(lateral))
    for k, v in vals.items():
        if not np.isfinite(v):
            raise ValueError(f"push: {k} must be finite, got {v}")
    if vals["t_start"] < 0 or vals["duration"] < 0:
        raise ValueError(f"push: t_start and duration must be >= 0 (got {t_start}, {duration})")
    return dict(vals, point=str(point))


def default_pushes(t_hold):
    """Report s.7.1.3 (figures 7.13-7.15: a hand pushes the raised left leg back, lets
    go, pushes again) as three pushes on the left ankle from t_hold [s], the start of
    the HFL plateau [EST: the report gives no forces or times]: 3 N for 1.5 s after 5 s,
    5 N for 0.5 s after 10 s, 2 N for 2 s after 15 s, all backwards (along -x of the
    world). A push on one leg also turns the hung robot about the vertical, the ropes'
    softest and undamped mode (the rope constraints carry no friction): 6 N for 1.5 s
    already swings it +-50 deg in yaw, and 15 N for 2 s yaws it past 60 deg, where the
    rope constraints' Newton-Raphson fails (measured)."""
    return [push(t_hold + 5.0, -3.0, 1.5), push(t_hold + 10.0, -5.0, 0.5),
            push(t_hold + 15.0, -2.0, 2.0)]


# ---- compiled hooks ------------------------------------------------------------------
@njit(cache=True)
def profile_at(user, t, stim):
    """The stimulation profile of the user block at time t into stim (14)."""
    n = int(user[E_NKNOT])
    last = KNOT0 + (n - 1) * KW
    if t <= user[KNOT0 + K_TIME] or n == 1:
        for i in range(N_MUSCLES):
            stim[i] = user[KNOT0 + K_STIM + i]
        return
    if t >= user[last + K_TIME]:
        for i in range(N_MUSCLES):
            stim[i] = user[last + K_STIM + i]
        return
    k = 0
    while user[KNOT0 + (k + 1) * KW + K_TIME] <= t:
        k += 1
    a = KNOT0 + k * KW
    b = a + KW
    w = (t - user[a + K_TIME]) / (user[b + K_TIME] - user[a + K_TIME])
    for i in range(N_MUSCLES):
        stim[i] = (1.0 - w) * user[a + K_STIM + i] + w * user[b + K_STIM + i]


@njit(cache=True)
def scripted_controller(t, q, qd, ux, user):
    """mbs controller hook: the profile's stimulations in open loop, then one period of
    interface.walk_controller (muscles, torques into the SEAs). The first call resets the
    controller with the inputs of the initial state first, as walk_controller would."""
    state = user[_S0:_S0 + _N_STATE]
    if user[interface.C_RESET] == 0.0:
        inputs = user[_I0:_I0 + N_IN]
        interface.fill_inputs(t, q, qd, ux, user, inputs)
        ctrl.reset(inputs, state, user[_P0:_P0 + _N_PARAMS], int(user[interface.C_SEED]))
        user[interface.C_RESET] = 1.0
    stim = user[E_STIM:E_STIM + N_MUSCLES]
    profile_at(user, t, stim)
    _hg.set_open_loop(state, stim)
    interface.walk_controller(t, q, qd, ux, user)
    for j in range(6):
        if user[E_HELD + j] != 0.0:
            user[plant.ACT0 + int(user[interface.C_IACT + j]) * sea.ACT_W + sea.A_TFF] = 0.0


@njit(cache=True)
def pushes_ext_forces(t, P, R, V, OM, ux, user, F):
    """Ground contact forces (plant_ext_forces), plus every push on at t."""
    plant.plant_ext_forces(t, P, R, V, OM, ux, user, F)
    for k in range(int(user[E_NPUSH])):
        add_push(t, user, PUSHES0 + k * PW, F)


# ---- set-up --------------------------------------------------------------------------
def fill_block(user, eq, times, stim, pushes):
    """Write the knots and pushes into the experiment block of `user` (EXP0..)."""
    times = np.asarray(times, float)
    stim = np.asarray(stim, float)
    if times.ndim != 1 or stim.shape != (times.size, N_MUSCLES) or not 1 <= times.size <= MAX_KNOTS:
        raise ValueError(f"profile: times (n,) and stimulations (n, {N_MUSCLES}) with "
                         f"1 <= n <= {MAX_KNOTS}, got {times.shape} and {stim.shape}")
    if np.any(np.diff(times) < 0) or not np.isfinite(times).all() or not np.isfinite(stim).all():
        raise ValueError("profile: knot times must be finite and non-decreasing, "
                         "stimulations finite")
    if len(pushes) > MAX_PUSHES:
        raise ValueError(f"at most {MAX_PUSHES} pushes, got {len(pushes)}")
    user[EXP0:EXP0 + EXP_W] = 0.0
    user[E_NKNOT] = times.size
    for k in range(times.size):
        knot = KNOT0 + k * KW
        user[knot + K_TIME] = times[k]
        user[knot + K_STIM:knot + K_STIM + N_MUSCLES] = stim[k]
    user[E_NPUSH] = len(pushes)
    for k, p in enumerate(pushes):
        fill_push(user, PUSHES0 + k * PW, eq, p)


def config_for(controller_dt=1e-3, muscle_dt=5e-5, noise=False, config=None):
    """ControllerConfig of an experiment: controller period controller_dt [s], muscle
    sub-step muscle_dt [s] (it must divide the period: n_lower = controller_dt /
    muscle_dt), stimulation noise on (the report's 5 %) or off (default: the report's
    scripted stimulations, s.7.1)."""
    base = config if config is not None else ctrl.ControllerConfig()
    n = controller_dt / muscle_dt
    if not (np.isfinite(n) and muscle_dt > 0 and controller_dt > 0) or abs(n - round(n)) > 1e-9 \
            or round(n) < 1:
        raise ValueError(f"muscle_dt {muscle_dt} s must be > 0 and divide controller_dt "
                         f"{controller_dt} s")
    d = dict(base.to_dict(), dt=float(controller_dt), n_lower=int(round(n)))
    if not noise:
        d["noise_amp"] = 0.0
    return ctrl.ControllerConfig.from_dict(d)


def hold_joints(user, eq, joints):
    """Put the sagittal `joints` under their motor position loop at the current q_ref
    (home) and flag them (E_HELD): the controller still runs, its torque is not applied.
    The real CoMan's ankle, held by friction when the muscle torques are small (report
    s.7.1.1), is one use."""
    table = {j: (K, D) for j, _, K, D in plant.actuator_table(eq, "hd")}
    for name in joints:
        if name not in ROBOT_JOINTS:
            raise ValueError(f"held joint {name!r} is not a sagittal leg joint "
                             f"({', '.join(ROBOT_JOINTS)})")
        j = ROBOT_JOINTS.index(name)
        a = plant.ACT0 + int(user[interface.C_IACT + j]) * sea.ACT_W
        K, D = table[name]
        user[a + sea.A_KP], user[a + sea.A_DP] = sea.position_loop_gains(K, Ds=D)
        user[a + sea.A_MODE] = sea.MODE_POSITION
        user[a + sea.A_TFF] = 0.0
        user[E_HELD + j] = 1.0


def skywalker_muscles(name, trapezoids, pushes=(), seed=0, noise=False, controller_dt=1e-3,
                      muscle_dt=5e-5, reflex=None, config=None, t_end=None, held=(),
                      ground=False):
    """(data, hooks, meta) of a scripted-stimulation run on the hung SkyWalker (see the
    module docstring). held: sagittal joints held at home (:func:`hold_joints`);
    ground: keep the ground contacts (default off: hung in the air).
    meta['experiment'] records the profile, the pushes, the rates, the held joints and
    the suggested t_end (the last trapezoid's end plus the report's 5 s at rest)."""
    from .walking import walk
    cfg = config_for(controller_dt, muscle_dt, noise, config)
    times, stim = profile(trapezoids)
    data, hooks, meta = walk(model=MODEL, reflex=reflex, seed=seed, noise=noise, start="hang",
                             config=cfg, fall_z=None)
    if hooks.user.size != EXP0:
        raise RuntimeError("walking.walk's user layout changed: the experiment block must "
                           "follow interface.WALK_EXTRA")
    user = np.concatenate([hooks.user, np.zeros(EXP_W)])
    fill_block(user, data.eq, times, stim, list(pushes))
    hold_joints(user, data.eq, held)
    channels = hooks.channels
    if not ground:  # no contact points: the record has no contact_slide columns either
        user[plant.U_NCONT] = 0
        channels = {k: w for k, w in interface.set_record_columns(user).items() if w > 0}
    # points=None: the pushes act on any model point, so every point is computed
    hooks = replace(hooks, user=user, controller=scripted_controller,
                    ext_forces=pushes_ext_forces, channels=channels, points=None)
    end = max([p.t_stop for p in trapezoids] + [p["t_start"] + p["duration"] for p in pushes]
              + [0.0])
    meta.update(scenario=name, experiment=dict(
        name=name, trapezoids=[vars(p) for p in trapezoids],
        profile_times=times.tolist(), profile_stimulation=stim.tolist(),
        pushes=list(pushes), controller_dt=cfg.dt, muscle_dt=cfg.dt / cfg.n_lower,
        n_lower=cfg.n_lower, noise=bool(noise), seed=int(seed), held_joints=list(held),
        ground=bool(ground),
        t_end=float(t_end) if t_end is not None else end + GAP))
    return data, hooks, meta


def hfl_ramp(rest=REST, ramp=RAMP, hold=HOLD, leg="left", **kw):
    """Report s.7.1.1: the left HFL trapezoid after `rest` s at 0.01 (kw: see
    :func:`skywalker_muscles`)."""
    return skywalker_muscles("hfl-ramp", [trapezoid(leg, "HFL", rest, ramp, hold)], **kw)


def muscle_sweep(rest=REST, ramp=RAMP, hold=HOLD, gap=GAP, leg="left", order=SWEEP_ORDER, **kw):
    """Report s.7.1.2: the trapezoid for each muscle of `order` in turn, `gap` s apart."""
    period = 2 * ramp + hold + gap
    traps = [trapezoid(leg, m, rest + k * period, ramp, hold) for k, m in enumerate(order)]
    return skywalker_muscles("muscle-sweep", traps, **kw)


def hfl_push(rest=REST, ramp=RAMP, hold=PUSH_HOLD, leg="left", pushes=None, **kw):
    """Report s.7.1.3: the HFL trapezoid with a `hold` s plateau and pushes on the leg
    (None: :func:`default_pushes`)."""
    if pushes is None:
        pushes = default_pushes(rest + ramp)
    return skywalker_muscles("hfl-push", [trapezoid(leg, "HFL", rest, ramp, hold)],
                             pushes=pushes, **kw)


EXPERIMENTS = {"hfl-ramp": hfl_ramp, "muscle-sweep": muscle_sweep, "hfl-push": hfl_push}
