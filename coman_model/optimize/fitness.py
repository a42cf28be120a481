"""Fitness functions of a walk (report section 5.2, and ours), on a :class:`WalkRecord`.

Both are staged like the report's figure 5.1: four terms, each 0..100, a term is added
only when the previous one is complete, so the fitness ranges 0..400 and its hundreds
digit tells the stage reached. Larger is better; a candidate scores the worst of its K
noisy runs (report s.5.3.1), or with ``over_seeds="mean"`` their mean
(:func:`over_seeds`, used by the callers).

``report`` (report s.5.2.2, Table 5.1)
    1. distance: 100 min(1, d / d_min), d = forward waist travel (>= 0), d_min 0.6 m;
    2. survival: 100 t_fall / t_end (t_fall = t_end without a fall; fall = waist below
       0.35 m, or a crashed simulation);
    3. speed: 100 / (1 + k_v (v_mean - v_ref)^2), v_ref 0.4 m/s, v_mean = d / duration;
       added when the run did not fall;
    4. effort: 100 / (1 + k_a A), A = sum_t sum_muscles (a - a_min)^2 dt; added when
       |v_mean - v_ref| < 0.05 m/s (the velocity margin of Table 5.1).

    Constants (the report gives none): k_v = 100 s^2/m^2, so the speed term is 80 at the
    0.05 m/s margin and 20 at 0.2 m/s off: a slope over the whole 0..0.8 m/s range of
    human-like walking rather than a spike; a_min = 0.01, the muscle model's minimal
    activation (the activation at rest, controller s.7.1.1 start), so a resting muscle
    costs nothing; A is integrated over time (the report's "sum at each time step"
    times dt, so it does not depend on the record rate), in s; k_a = 0.02 1/s: the
    Table 5.2 gait accumulates about 3 s of A per second walked (measured on 3 noise
    seeds before its falls; 1.7 s per second standing), so a 15 s walk has A ~ 45 s
    and an effort term near the middle of its range (about 50).

``paced`` (ours: cannot be won by standing, shuffling or lunging)
    The report's stage 1-2 reward standing still (delaying the first step earns
    survival time, 0.6 m in 15 s unlocks stage 3) and a fast lunge that falls late.
    Here every run has to keep up with a moving pace line and stay upright:

    1. on-pace time: 100 t_ok / t_end, t_ok = the first time the run fails any of
       - fall (waist below 0.35 m) or the trunk pitched more than 40 deg from upright;
       - after a grace time t_g = 2 s for gait initiation: behind the pace line
         x(t) - x(0) < v_pace (t - t_g), v_pace = 0.3 m/s (0.75 v_ref): standing fails
         at about t_g, shuffling at v < v_pace fails at t_g v_pace / (v_pace - v);
       - after t_g: no alternating foot strike (a strike of the other foot than the
         last one) for more than 1.5 s: gliding or hopping on one foot fails;
       - optionally (v_pace_max, off by default), after t_g: ahead of an upper pace
         line x(t) - x(0) > v_pace_max t. A run that keeps within both lines to t_end
         has a mean speed of at most v_pace_max. This makes a speed band part of the
         on-pace time: a gait faster than the band loses time in proportion to its
         excess speed, so a slow gait that falls late scores above a fast gait that
         walks. The speed term alone (stage 2) is only reached by runs that survive,
         and a fast survivor outscores every slow faller;
    2. speed: the report's stage 3 (k_v = 100), when t_ok = t_end;
    3. torque: 100 / (1 + k_tau E), E = integral of sum_joints max(0, |tau| - 50 N m)^2
       dt [N^2 m^2 s] of the six sagittal torque references, k_tau = 0.01; added when
       |v_mean - v_ref| < 0.05 m/s; it is 100 only when the torques stay within the
       CoMan's 50 N m;
    4. effort: the report's stage 4 (k_a, a_min as above), when E = 0; or, with
       ``last_term="stall"``, the stall margin: 100 min(1, [v_stall]+ / v_ref), v_stall
       = the least mean forward speed of the waist over any stall_window = 0.1 s after
       t_g (``min_speed``). A reflex gait nearly stops in every early stance, as it
       vaults over the stance leg, and falls backward when a step stops it (docs/gait.md,
       "The slow mode stalls"): v_stall is how far each step is from stopping. The
       worst of K seeds of it is a continuous measure of a gait's robustness that the
       optimizer can climb, where the number of seeds that walk is a step function.
       Or, with ``last_term="unsaturated"``, 100 (1 - c), c = ``ceiling_share``: the part
       of the muscle-time after t_g (14 muscles, rectangle rule) in which a muscle's
       activation is at or above ``ceiling`` = 0.99, i.e. its stimulation has been at
       the controller's ceiling of 1 for several activation time constants (10 ms).
       A reflex whose muscle sits there no longer answers its input. The CoMan's slow
       gaits found with the other terms are bang-bang: SOL and GAS at the ceiling in
       96-99 % of stance, TA and HFL in 99-100 % of swing, against none of the human
       walker's muscles (docs/gait.md, "Saturated muscles").
"""
from __future__ import annotations

from dataclasses import dataclass, asdict

import numpy as np

A_MIN = 0.01
#: the paced fitness's stage-4 terms (module docstring)
LAST_TERMS = ("effort", "stall", "unsaturated")


@dataclass
class WalkRecord:
    """What the fitness needs of a run (SI units, arrays over the recorded samples).

    t [s], waist_x, waist_z [m], pitch [rad, forward +], act (n, 14) muscle
    activations, stance (n, 2) stance flags (0/1, right, left), tau (n, 6) sagittal
    torque references [N m]; t_end: requested run time [s]; fell: the run stopped by the
    fall condition; crashed: the simulation failed (counts as a fall at t[-1])."""
    t: np.ndarray
    waist_x: np.ndarray
    waist_z: np.ndarray
    pitch: np.ndarray
    act: np.ndarray
    stance: np.ndarray
    tau: np.ndarray
    t_end: float
    fell: bool = False
    crashed: bool = False

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if self.t.size else 0.0

    @property
    def sample_dt(self) -> np.ndarray:
        """Weights of the rectangle rule over the samples [s]."""
        if self.t.size < 2:
            return np.zeros(self.t.size)
        return np.r_[np.diff(self.t), 0.0]


#: how a candidate's K noisy runs make its fitness (:func:`over_seeds`)
OVER_SEEDS = ("worst", "mean")


def over_seeds(fit, how="worst"):
    """A candidate's fitness from the fitnesses of its K noisy runs `fit` (..., K), and
    the index of its worst run (whose stage is the candidate's).

    "worst": the least, the report's rule (s.5.3.1): a candidate must walk every seed.
    "mean": the mean. Near the edge of a gait family, where most candidates fall on one
    seed of K, the worst ranks them by that one seed's luck; the mean ranks them by how
    many seeds walk and how well, which is what a gait that must walk every fresh seed
    is short of (docs/gait.md, "The mean over seeds"). A mean that reaches a target can
    include a fall: select on fresh seeds after (tools/validate_gait.py)."""
    fit = np.asarray(fit, dtype=float)
    worst_k = np.argmin(fit, axis=-1)
    if how == "worst":
        return np.take_along_axis(fit, worst_k[..., None], axis=-1)[..., 0], worst_k
    if how == "mean":
        return fit.mean(axis=-1), worst_k
    raise ValueError(f"over_seeds: one of {OVER_SEEDS}, got {how!r}")


@dataclass
class FitnessSettings:
    """Constants of both fitnesses (see the module docstring)."""
    min_distance: float = 0.6     # [m] report Table 5.1
    v_ref: float = 0.4            # [m/s] report Table 5.1
    v_margin: float = 0.05        # [m/s] report Table 5.1
    fall_z: float = 0.35          # [m] report Table 5.1 (the stop hook's threshold)
    k_v: float = 100.0            # [s^2/m^2]
    k_a: float = 0.02             # [1/s]
    a_min: float = A_MIN          # [-]
    # paced
    v_pace: float = 0.3           # [m/s]
    t_grace: float = 2.0          # [s]
    max_pitch: float = np.radians(40.0)  # [rad]
    max_strike_gap: float = 1.5   # [s]
    torque_limit: float = 50.0    # [N m]
    k_tau: float = 0.01           # [1/(N^2 m^2 s)]
    min_swing: float = 0.05       # [s] strike debounce: swing at least this long
    v_pace_max: float | None = None  # [m/s] upper pace line; None: none
    last_term: str = "effort"     # paced stage 4: one of LAST_TERMS (module docstring)
    stall_window: float = 0.1     # [s] window of the stall margin's mean speed
    ceiling: float = 0.99         # [-] activation counted as at the ceiling (ceiling_share)
    over_seeds: str = "worst"     # a candidate's fitness over its K runs (over_seeds)

    def __post_init__(self):
        if self.last_term not in LAST_TERMS:
            raise ValueError(f"fitness_settings.last_term: one of {LAST_TERMS}, "
                             f"got {self.last_term!r}")
        if not 0.0 < self.ceiling <= 1.0:
            raise ValueError(f"fitness_settings.ceiling must be in (0, 1], "
                             f"got {self.ceiling!r}")
        if self.over_seeds not in OVER_SEEDS:
            raise ValueError(f"fitness_settings.over_seeds: one of {OVER_SEEDS}, "
                             f"got {self.over_seeds!r}")
        if not self.stall_window > 0:
            raise ValueError(f"fitness_settings.stall_window must be positive [s], "
                             f"got {self.stall_window!r}")

    def to_dict(self):
        return asdict(self)


def _decreasing(k, x):
    """The report's 100 / (1 + k x) (s.5.2.2)."""
    return 100.0 / (1.0 + k * x)


def total_activation(rec: WalkRecord, a_min=A_MIN) -> float:
    """sum over samples and muscles of (a - a_min)^2 times the sample spacing [s]."""
    if rec.t.size < 2:
        return 0.0
    return float(np.sum(((rec.act - a_min) ** 2).sum(axis=1) * rec.sample_dt))


def torque_excess(rec: WalkRecord, limit=50.0) -> float:
    """integral of sum_joints max(0, |tau| - limit)^2 dt [N^2 m^2 s]."""
    if rec.t.size < 2:
        return 0.0
    ex = np.maximum(np.abs(rec.tau) - limit, 0.0)
    return float(np.sum((ex ** 2).sum(axis=1) * rec.sample_dt))


def foot_strikes(t, stance, min_swing=0.05):
    """[(time, leg)] of swing -> stance transitions after at least min_swing [s] of
    swing, sorted by time."""
    out = []
    for leg in range(stance.shape[1] if stance.ndim == 2 else 0):
        step = np.diff((stance[:, leg] > 0.5).astype(np.int8))
        lifts = np.flatnonzero(step == -1) + 1
        lands = np.flatnonzero(step == 1) + 1
        prev = np.searchsorted(lifts, lands) - 1   # transitions alternate: the lift before
        ok = prev >= 0
        lands, prev = lands[ok], prev[ok]
        keep = t[lands] - t[lifts[prev]] >= min_swing
        out += [(float(t[i]), leg) for i in lands[keep]]
    return sorted(out)


def alternating_strikes(strikes):
    """The strikes whose foot differs from the previous strike's."""
    alt, last = [], None
    for ts, leg in strikes:
        if leg != last:
            alt.append((ts, leg))
        last = leg
    return alt


def min_speed(rec: WalkRecord, t_from: float, window: float) -> float:
    """The least mean forward speed of the waist [m/s], (x(t + window) - x(t)) / window,
    over the windows that start at a sample t >= t_from [s from the record's start] and
    end within the record (x linear between samples); nan if no window fits."""
    if rec.t.size == 0:
        return float("nan")
    t = rec.t - rec.t[0]
    start = t[(t >= t_from - 1e-12) & (t + window <= t[-1] + 1e-12)]
    if start.size == 0:
        return float("nan")
    x0 = np.interp(start, t, rec.waist_x)
    x1 = np.interp(start + window, t, rec.waist_x)
    return float(np.min(x1 - x0) / window)


def ceiling_share(rec: WalkRecord, t_from: float, ceiling: float = 0.99) -> float:
    """Part [-] of the muscle-time from t_from [s from the record's start] on (all 14
    muscles, rectangle rule) in which the activation is at least `ceiling`; nan if no
    time is left."""
    if rec.t.size < 2:
        return float("nan")
    w = rec.sample_dt * (rec.t - rec.t[0] >= t_from - 1e-12)
    total = w.sum() * rec.act.shape[1]
    if not total > 0:
        return float("nan")
    return float(((rec.act >= ceiling).sum(axis=1) * w).sum() / total)


def walk_measures(rec: WalkRecord, s: FitnessSettings) -> dict:
    """Plain figures of a run, logged with every fitness."""
    n = rec.t.size
    dist = float(rec.waist_x[-1] - rec.waist_x[0]) if n else 0.0
    strikes = foot_strikes(rec.t, rec.stance, s.min_swing) if n else []
    alt = alternating_strikes(strikes)
    return dict(
        duration=rec.duration, fell=bool(rec.fell or rec.crashed), crashed=bool(rec.crashed),
        distance=dist, mean_speed=dist / rec.duration if rec.duration > 0 else 0.0,
        total_activation=total_activation(rec, s.a_min),
        torque_excess=torque_excess(rec, s.torque_limit),
        max_abs_torque=float(np.abs(rec.tau).max()) if n else 0.0,
        max_abs_pitch=float(np.abs(rec.pitch).max()) if n else 0.0,
        min_waist_z=float(rec.waist_z.min()) if n else float("nan"),
        n_strikes=len(strikes), n_alternating=len(alt),
        min_speed=min_speed(rec, s.t_grace, s.stall_window),
        ceiling_share=ceiling_share(rec, s.t_grace, s.ceiling))


def _staged(terms, gates):
    """Sum of terms[0..] while each gate (for the next term) holds; (fitness, stage)."""
    total, stage = terms[0], 1
    for term, gate in zip(terms[1:], gates):
        if not gate:
            break
        total += term
        stage += 1
    return total, stage


def report_fitness(rec: WalkRecord, s: FitnessSettings | None = None) -> dict:
    """The report's 4-stage fitness (s.5.2); every term, the total and the stage."""
    s = s or FitnessSettings()
    m = walk_measures(rec, s)
    fell = m["fell"] or rec.duration < rec.t_end - 1e-9
    d = max(m["distance"], 0.0)
    f1 = 100.0 * min(1.0, d / s.min_distance)
    t_alive = rec.duration if fell else rec.t_end
    f2 = 100.0 * min(1.0, t_alive / rec.t_end)
    v = m["mean_speed"]
    f3 = _decreasing(s.k_v, (v - s.v_ref) ** 2)
    f4 = _decreasing(s.k_a, m["total_activation"])
    fit, stage = _staged((f1, f2, f3, f4), (f1 >= 100.0, f2 >= 100.0 and not fell,
                                            abs(v - s.v_ref) < s.v_margin))
    return dict(m, stage1=f1, stage2=f2, stage3=f3, stage4=f4, t_ok=t_alive,
                fail_reason="fall" if fell else "", fitness=fit, stage=stage)


def on_pace_time(rec: WalkRecord, s: FitnessSettings):
    """(t_ok [s from start], reason) of the paced fitness (module docstring)."""
    t = rec.t - rec.t[0]
    if t.size == 0:
        return 0.0, "empty"
    fail = {}
    if rec.crashed:
        fail["crash"] = t[-1]
    elif rec.fell or t[-1] < rec.t_end - 1e-9:
        fail["fall"] = t[-1]
    tilted = np.flatnonzero(np.abs(rec.pitch) > s.max_pitch)
    if tilted.size:
        fail["trunk pitch"] = t[tilted[0]]
    behind = np.flatnonzero((t > s.t_grace) &
                            (rec.waist_x - rec.waist_x[0] < s.v_pace * (t - s.t_grace)))
    if behind.size:
        fail["behind pace"] = t[behind[0]]
    if s.v_pace_max is not None:
        ahead = np.flatnonzero((t > s.t_grace) &
                               (rec.waist_x - rec.waist_x[0] > s.v_pace_max * t))
        if ahead.size:
            fail["ahead of pace"] = t[ahead[0]]
    alt = [ts - rec.t[0] for ts, _ in
           alternating_strikes(foot_strikes(rec.t, rec.stance, s.min_swing))]
    marks = np.r_[0.0, alt, np.inf]
    gaps = np.diff(marks) > s.max_strike_gap
    for a, b in zip(marks[:-1][gaps], marks[1:][gaps]):
        when = max(a + s.max_strike_gap, s.t_grace)
        if when < min(b, t[-1]):
            fail["no alternating strike"] = when
            break
    if not fail:
        return rec.t_end, ""
    reason = min(fail, key=fail.get)
    return float(fail[reason]), reason


def paced_fitness(rec: WalkRecord, s: FitnessSettings | None = None) -> dict:
    """Our fitness (module docstring): on-pace time, speed, torque limit, and effort,
    stall margin or unsaturated muscle-time."""
    s = s or FitnessSettings()
    m = walk_measures(rec, s)
    t_ok, reason = on_pace_time(rec, s)
    f1 = 100.0 * min(1.0, t_ok / rec.t_end)
    v = m["mean_speed"]
    f2 = _decreasing(s.k_v, (v - s.v_ref) ** 2)
    f3 = _decreasing(s.k_tau, m["torque_excess"])
    if s.last_term == "effort":
        f4 = _decreasing(s.k_a, m["total_activation"])
    elif s.last_term == "stall":
        v_stall = m["min_speed"]
        f4 = 100.0 * min(1.0, max(0.0, v_stall) / s.v_ref) if np.isfinite(v_stall) else 0.0
    else:   # "unsaturated"
        c = m["ceiling_share"]
        f4 = 100.0 * (1.0 - c) if np.isfinite(c) else 0.0
    fit, stage = _staged((f1, f2, f3, f4), (f1 >= 100.0, abs(v - s.v_ref) < s.v_margin,
                                            f3 >= 100.0))
    return dict(m, stage1=f1, stage2=f2, stage3=f3, stage4=f4, t_ok=t_ok,
                fail_reason=reason, fitness=fit, stage=stage)


#: name -> fitness function of (WalkRecord, FitnessSettings)
FITNESSES = {"report": report_fitness, "paced": paced_fitness}


def get_fitness(name):
    try:
        return FITNESSES[name]
    except KeyError:
        raise ValueError(f"unknown fitness {name!r}; known: {sorted(FITNESSES)}") from None


#: columns of one evaluation, in log order
TERM_NAMES = ("fitness", "stage", "stage1", "stage2", "stage3", "stage4", "t_ok", "fail_reason",
              "duration", "fell", "crashed", "distance", "mean_speed", "total_activation",
              "torque_excess", "max_abs_torque", "max_abs_pitch", "min_waist_z", "n_strikes",
              "n_alternating", "min_speed", "ceiling_share")
