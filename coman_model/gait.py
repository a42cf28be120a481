"""Gait analysis of a walk's run record (human walker or CoMan): events, gait-cycle
figures, ground reaction force humps, joint ranges and muscle timing.

Everything here reads a :class:`mbs.results.Run` (or its folder) and never simulates.

Events come from the recorded vertical foot forces ``grf`` (N, right then left): a foot
is in contact while its force exceeds ``threshold`` (default 1 % of the body weight).
Contact intervals separated by less than ``merge_gap`` (20 ms) are one stance (a heel
that brushes the ground just before the strike is not a step), and stances shorter than
``min_stance`` (50 ms) are dropped (a toe scuff in swing). A gait cycle of a leg runs
from one of its strikes to the next.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controller.params import MUSCLE_NAMES, N_LEGS, N_MUSCLES_LEG

LEGS = ("right", "left")


@dataclass
class Stance:
    leg: int          # 0 right, 1 left
    i_on: int         # record index of the strike
    i_off: int        # record index of the toe-off (first sample out of contact)
    t_on: float       # [s]
    t_off: float      # [s]


def stances(run, threshold=None, merge_gap=0.02, min_stance=0.05):
    """[Stance] of both legs, sorted by strike time (see the module docstring)."""
    t = run.t
    grf = run["grf"]
    if threshold is None:
        threshold = 0.01 * float(run.meta.get("total_mass", 0.0)) * 9.81 or 1.0
    out = []
    for leg in range(2):
        on = grf[:, leg] > threshold
        d = np.diff(on.astype(int))
        rise = list(np.flatnonzero(d == 1) + 1)
        fall = list(np.flatnonzero(d == -1) + 1)
        if on[0]:
            rise.insert(0, 0)
        if on[-1]:
            fall.append(len(on) - 1)
        spans = []
        for a, b in zip(rise, fall):
            if spans and t[a] - t[spans[-1][1]] < merge_gap:
                spans[-1][1] = b
            else:
                spans.append([a, b])
        for a, b in spans:
            if t[b] - t[a] >= min_stance:
                out.append(Stance(leg, int(a), int(b), float(t[a]), float(t[b])))
    out.sort(key=lambda s: s.t_on)
    return out


def cycles(run, leg, t_from=0.0, **kw):
    """[(i_strike, i_next_strike, stance)] of one leg: complete gait cycles starting
    after t_from [s] whose stance starts the cycle (the first stance of the run is
    skipped when it starts at t = 0: it has no strike)."""
    st = [s for s in stances(run, **kw) if s.leg == leg and s.i_on > 0 and s.t_on >= t_from]
    return [(a.i_on, b.i_on, a) for a, b in zip(st[:-1], st[1:])]


def _resample(y, a, b, n=101):
    """y[a:b+1] resampled to n points of 0..100 % (linear interpolation)."""
    seg = y[a:b + 1]
    x = np.linspace(0.0, 1.0, len(seg))
    return np.interp(np.linspace(0.0, 1.0, n), x, seg)


def resample_cycles(y, cyc, n=101):
    """(len(cyc), n) array: y (one value per record) over each cycle (i_strike,
    i_next_strike, ...) of `cyc` resampled to n points of 0..100 % of the cycle."""
    return np.array([_resample(y, c[0], c[1], n) for c in cyc]).reshape(len(cyc), n)


def grf_humps(run, leg=0, t_from=2.0, skip=0.1, **kw):
    """Per stance of `leg` after t_from: (first hump, trough, second hump) of the vertical
    force [N]: the maxima over (skip, 50 %] and [50 %, 100 - skip) of the stance, and the
    minimum between them. ``skip`` (fraction of the stance) leaves out the impact transient
    at the strike and the unloading at toe-off. Returns an (n, 3) array."""
    out = []
    for c in (s for s in stances(run, **kw) if s.leg == leg and s.i_on > 0 and s.t_on >= t_from):
        f = _resample(run["grf"][:, leg], c.i_on, c.i_off - 1, 201)
        k0, k1, k2 = int(skip * 200), 100, int((1 - skip) * 200)
        i1 = k0 + int(np.argmax(f[k0:k1 + 1]))
        i2 = k1 + int(np.argmax(f[k1:k2 + 1]))
        out.append((f[i1], f[i1:i2 + 1].min(), f[i2]))
    return np.array(out).reshape(-1, 3)


def summary(run, t_from=5.0, **kw):
    """Walking figures after the transient (t >= t_from [s]) as a dict: speed [m/s],
    cadence [steps/min], step length [m], stride time, stance and swing time [s], stance
    [% of the cycle], double support [% of the cycle], GRF humps [body weights], joint
    ranges in Geyer's angles [deg] over the mean right-leg cycle, for each muscle the
    part of the mean cycle [%] where its activation exceeds half of its cycle maximum,
    and the parts of stance and swing where its stimulation is at the ceiling
    (:func:`stimulation_at_ceiling`)."""
    t = run.t
    mask = t >= t_from
    x = run["waist_pos"][:, 0]
    i0, i1 = int(np.argmax(mask)), len(t) - 1
    dur = float(t[i1] - t[i0])
    speed = float((x[i1] - x[i0]) / dur) if dur > 0 else float("nan")
    st = [s for s in stances(run, **kw) if s.i_on > 0 and s.t_on >= t_from]
    n_steps = len(st)
    cadence = 60.0 * n_steps / dur if dur > 0 else float("nan")
    res = dict(window=[float(t[i0]), float(t[i1])], speed=speed, cadence=cadence,
               step_length=speed * 60.0 / cadence if cadence > 0 else float("nan"))
    cyc = cycles(run, 0, t_from, **kw)
    if not cyc:
        return res
    stride = np.array([t[b] - t[a] for a, b, _ in cyc])
    stance = np.array([c.t_off - c.t_on for _, _, c in cyc])
    # double support: both feet in contact, within each right-leg cycle
    both = np.ones(len(t), bool)
    for leg in range(2):
        on = np.zeros(len(t), bool)
        for s in stances(run, **kw):
            if s.leg == leg:
                on[s.i_on:s.i_off] = True
        both &= on
    ds = np.array([both[a:b].mean() for a, b, _ in cyc])
    bw = float(run.meta.get("total_mass", 0.0)) * 9.81
    humps = grf_humps(run, 0, t_from, **kw) / bw if bw > 0 else np.zeros((0, 3))
    res.update(stride_time=float(stride.mean()), stance_time=float(stance.mean()),
               swing_time=float((stride - stance).mean()),
               stance_percent=float(100 * (stance / stride).mean()),
               double_support_percent=float(100 * ds.mean()), n_cycles=len(cyc),
               grf_first_hump_bw=float(humps[:, 0].mean()),
               grf_trough_bw=float(humps[:, 1].mean()),
               grf_second_hump_bw=float(humps[:, 2].mean()),
               grf_two_humps_above_bw=float(np.mean((humps[:, 0] > 1) & (humps[:, 2] > 1)
                                                    & (humps[:, 1] < humps[:, 0])
                                                    & (humps[:, 1] < humps[:, 2]))))
    mean = mean_cycle(run, cyc)
    res["joint_range_deg"] = {j: [float(mean[j].min()), float(mean[j].max())]
                              for j in ("hip", "knee", "ankle")}
    res["activation_above_half_percent"] = {
        m: _on_ranges(mean[f"act_{m}"]) for m in MUSCLE_NAMES}
    res["stimulation_at_ceiling_percent"] = stimulation_at_ceiling(run, t_from, **kw)
    return res


def stimulation_at_ceiling(run, t_from=5.0, ceiling=0.99, **kw):
    """Part [%] of stance and of swing time (both legs, t >= t_from [s]) in which each
    muscle's stimulation is at its ceiling (>= `ceiling`; the controller clips it to
    [0.01, 1], report s.3.1.2), as {"stance": {muscle: %}, "swing": {muscle: %}}.

    A reflex whose muscle sits at the ceiling no longer answers its input: the muscle
    gives what it can, whatever the feedback says. On the CoMan's slow gaits SOL and GAS
    are there in nearly all of stance (docs/gait.md, "Saturated muscles")."""
    t = run.t
    late = t >= t_from
    # (samples, leg, muscle): the record's 14 lanes are leg * 7 + muscle
    at = (run["stim"] >= ceiling).reshape(len(t), N_LEGS, N_MUSCLES_LEG)
    in_stance = np.zeros((len(t), N_LEGS), bool)
    for s in stances(run, **kw):
        in_stance[s.i_on:s.i_off, s.leg] = True
    out = {}
    for phase, mask in (("stance", in_stance), ("swing", ~in_stance)):
        mask = mask & late[:, None]
        n = mask.sum()
        share = (100.0 * (at & mask[:, :, None]).sum(axis=(0, 1)) / n if n
                 else np.full(N_MUSCLES_LEG, np.nan))
        out[phase] = dict(zip(MUSCLE_NAMES, map(float, share)))
    return out


def _on_ranges(a):
    """[[start %, end %], ...] where a (101 points over the cycle) exceeds half its max."""
    on = a > 0.5 * a.max()
    out, start = [], None
    for k, v in enumerate(on):
        if v and start is None:
            start = k
        if not v and start is not None:
            out.append([start, k - 1])
            start = None
    if start is not None:
        out.append([start, 100])
    return out


def mean_cycle(run, cyc, leg=0):
    """Mean over the cycles `cyc` of the leg's Geyer joint angles [deg] (hip, knee,
    ankle, from the controller inputs), its vertical force [N] and activations, each
    resampled to 0..100 % of the cycle (101 points); plus the standard deviations
    ('<name>_sd')."""
    ci = run["ctrl_in"]
    series = {"hip": np.degrees(ci[:, 1 + 3 * leg]), "knee": np.degrees(ci[:, 2 + 3 * leg]),
              "ankle": np.degrees(ci[:, 3 + 3 * leg]), "grf": run["grf"][:, leg]}
    act = run["act"]
    for m, name in enumerate(MUSCLE_NAMES):
        series[f"act_{name}"] = act[:, 7 * leg + m]
    out = {}
    for k, y in series.items():
        rs = resample_cycles(y, cyc)
        out[k] = rs.mean(axis=0)
        out[f"{k}_sd"] = rs.std(axis=0)
    out["stance_percent"] = float(np.mean([100 * (s.i_off - a) / (b - a) for a, b, s in cyc]))
    return out
