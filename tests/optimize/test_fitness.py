"""Fitness stages (coman_model.optimize.fitness) on hand-made walk records, against
values computed by hand from report s.5.2.2 and the stated constants."""

import numpy as np
import pytest

from coman_model.optimize import fitness as fit

S = fit.FitnessSettings()


def record(t_stop=15.0, speed=0.4, act_excess=0.1, dt=0.01, t_end=15.0, fell=None,
           stride=0.5, pitch=None, tau=None):
    n = int(round(t_stop / dt)) + 1
    t = np.linspace(0.0, t_stop, n)
    leg0 = (np.floor(t / stride) % 2 == 0).astype(float) if stride else np.ones(n)
    stance = np.c_[leg0, 1.0 - leg0] if stride else np.ones((n, 2))
    return fit.WalkRecord(
        t=t, waist_x=speed * t, waist_z=np.full(n, 0.5),
        pitch=np.zeros(n) if pitch is None else pitch(t),
        act=np.full((n, 14), S.a_min + act_excess), stance=stance,
        tau=np.zeros((n, 6)) if tau is None else tau(t), t_end=t_end,
        fell=(t_stop < t_end) if fell is None else fell)


# hand values: A = 14 muscles x 0.1^2 x 15 s = 2.1 s; stage 4 = 100 / (1 + 0.02 x 2.1)
EFFORT_15S = 100.0 / (1.0 + 0.02 * 2.1)


def test_constants_are_the_stated_ones():
    assert (S.min_distance, S.v_ref, S.v_margin, S.fall_z) == (0.6, 0.4, 0.05, 0.35)
    assert (S.k_v, S.k_a, S.a_min) == (100.0, 0.02, 0.01)


def test_report_walk_at_target_speed_reaches_stage_4():
    r = fit.report_fitness(record())
    assert r["total_activation"] == pytest.approx(2.1, rel=1e-12)
    assert (r["stage1"], r["stage2"], r["stage3"]) == (100.0, 100.0, 100.0)
    assert r["stage4"] == pytest.approx(EFFORT_15S, rel=1e-12)
    assert r["stage"] == 4 and r["fitness"] == pytest.approx(300.0 + EFFORT_15S, rel=1e-12)


def test_report_fall_before_min_distance_is_stage_1():
    r = fit.report_fitness(record(t_stop=3.0, speed=0.1))   # 0.3 m of 0.6 m
    assert r["fell"] and r["stage"] == 1
    assert r["fitness"] == pytest.approx(50.0, rel=1e-12)


def test_report_fall_after_min_distance_adds_survival():
    r = fit.report_fitness(record(t_stop=3.0, speed=0.65))  # 1.95 m, fell at 3 s
    assert r["stage"] == 2 and r["stage2"] == pytest.approx(20.0)
    assert r["fitness"] == pytest.approx(120.0, rel=1e-12)


def test_report_speed_outside_margin_stops_at_stage_3():
    # shuffling 0.05 m/s for 15 s: 0.75 m > 0.6 m, no fall, speed term 100/(1+100*0.35^2)
    r = fit.report_fitness(record(speed=0.05))
    assert r["stage"] == 3
    assert r["fitness"] == pytest.approx(200.0 + 100.0 / (1.0 + 100.0 * 0.35 ** 2), rel=1e-12)
    # ... which beats a real walk that falls at 14 s: the report fitness rewards shuffling
    assert r["fitness"] > fit.report_fitness(record(t_stop=14.0))["fitness"]


def test_report_margin_edge():
    inside = fit.report_fitness(record(speed=0.449))
    outside = fit.report_fitness(record(speed=0.451))
    assert inside["stage"] == 4 and outside["stage"] == 3
    assert inside["stage3"] == pytest.approx(100.0 / (1.0 + 100.0 * 0.049 ** 2), rel=1e-9)


def test_crash_counts_as_fall():
    rec = record()
    rec.crashed = True
    r = fit.report_fitness(rec)
    assert r["fell"] and r["stage"] == 2 and r["fitness"] == pytest.approx(200.0)


def test_paced_full_walk_stage_4():
    r = fit.paced_fitness(record())
    assert r["fail_reason"] == "" and r["t_ok"] == 15.0
    assert r["stage"] == 4
    assert r["fitness"] == pytest.approx(300.0 + EFFORT_15S, rel=1e-12)


def test_paced_torque_excess():
    # hip torque 60 N m during 1 s: E = 10^2 x 1 s = 100, stage 3 = 100 / (1 + 0.01 x 100)
    tau = lambda t: np.c_[np.where((t >= 5.0) & (t < 6.0 - 1e-9), 60.0, 0.0), np.zeros((len(t), 5))]
    r = fit.paced_fitness(record(tau=tau))
    assert r["torque_excess"] == pytest.approx(100.0, rel=1e-9)
    assert r["max_abs_torque"] == 60.0
    assert r["stage"] == 3 and r["fitness"] == pytest.approx(250.0, rel=1e-9)


def test_paced_standing_and_shuffling_fail_early():
    # shuffling at 0.05 m/s with steps: behind x < 0.3 (t - 2) when t > 2.4 s
    r = fit.paced_fitness(record(speed=0.05))
    assert r["fail_reason"] == "behind pace"
    assert r["t_ok"] == pytest.approx(2.41, abs=1e-9)
    assert r["stage"] == 1 and r["fitness"] == pytest.approx(100.0 * 2.41 / 15.0, rel=1e-9)
    # standing (no steps): no alternating strike at the end of the grace time
    r = fit.paced_fitness(record(speed=0.0, stride=0))
    assert r["fail_reason"] == "no alternating strike" and r["t_ok"] == pytest.approx(2.0)
    # both far below a walk that keeps pace 10 s then falls
    fall = fit.paced_fitness(record(t_stop=10.0))
    assert fall["fail_reason"] == "fall" and fall["fitness"] == pytest.approx(100.0 * 10 / 15)
    assert fall["fitness"] > 4 * r["fitness"]


def test_paced_trunk_pitch_lunge():
    r = fit.paced_fitness(record(t_stop=3.0, speed=0.65,
                                 pitch=lambda t: np.where(t >= 2.5, 1.0, 0.0)))
    assert r["fail_reason"] == "trunk pitch" and r["t_ok"] == pytest.approx(2.5)
    assert r["fitness"] == pytest.approx(100.0 * 2.5 / 15.0, rel=1e-9)


def test_foot_strikes_debounced():
    t = np.arange(0.0, 1.0, 0.01)
    st = np.zeros((t.size, 2))
    st[:, 0] = 1.0
    st[30:33, 0] = 0.0        # 0.03 s flicker: not a strike
    st[50:70, 0] = 0.0        # 0.2 s swing: strike at 0.70
    st[:, 1] = 0.0
    st[80:, 1] = 1.0          # leg 1 never lifted before (starts in swing): no strike
    assert fit.foot_strikes(t, st) == [(pytest.approx(0.70), 0)]


def test_unknown_fitness_name():
    with pytest.raises(ValueError, match="paced"):
        fit.get_fitness("nope")


def test_paced_upper_pace_line():
    # off by default: a 0.5 m/s walk keeps pace for the whole run
    assert fit.paced_fitness(record(speed=0.5))["t_ok"] == 15.0
    upper = fit.FitnessSettings(v_pace_max=0.45)
    # 0.5 m/s from t = 0 is ahead of 0.45 t at once; the line starts after the grace time
    r = fit.paced_fitness(record(speed=0.5), upper)
    assert r["fail_reason"] == "ahead of pace" and r["t_ok"] == pytest.approx(2.01, abs=1e-9)
    # 0.5 m/s after a 1 s start: 0.5 (t - 1) > 0.45 t for t > 10 s, the first sample 10.01 s
    rec = record(speed=0.5)
    rec.waist_x = np.maximum(0.5 * (rec.t - 1.0), 0.0)
    r = fit.paced_fitness(rec, upper)
    assert r["fail_reason"] == "ahead of pace" and r["t_ok"] == pytest.approx(10.01, abs=1e-9)
    assert r["stage"] == 1 and r["fitness"] == pytest.approx(100.0 * 10.01 / 15.0, rel=1e-9)
    # inside the band: unchanged, and its mean speed is below the line's
    r = fit.paced_fitness(record(speed=0.42), upper)
    assert r["t_ok"] == 15.0 and r["stage"] == 4 and r["mean_speed"] <= 0.45


def test_min_speed_of_a_stall_and_the_stall_term():
    # 0.4 m/s with a 0.3 s stretch at 0.1 m/s from t = 5 s: the least mean speed over any
    # 0.1 s window after the grace time is the stall's 0.1 m/s; before the grace time a
    # stop is not counted
    def slowed(t_slow, v_slow=0.1, length=0.3):
        rec = record()
        t = rec.t
        v = np.where((t >= t_slow) & (t < t_slow + length), v_slow, 0.4)
        rec.waist_x = np.r_[0.0, np.cumsum(v[:-1] * np.diff(t))]
        return rec
    rec = slowed(5.0)
    assert fit.min_speed(rec, 2.0, 0.1) == pytest.approx(0.1, abs=1e-9)
    # a window longer than the stall averages it: (0.3 x 0.1 + 0.1 x 0.4) / 0.4
    assert fit.min_speed(rec, 2.0, 0.4) == pytest.approx(0.175, abs=1e-9)
    assert fit.min_speed(slowed(1.0), 2.0, 0.1) == pytest.approx(0.4, abs=1e-9)
    assert np.isnan(fit.min_speed(record(t_stop=1.0), 2.0, 0.1))
    # default paced: stage 4 is the effort, unchanged; "stall": 100 x 0.1 / 0.4 = 25
    assert fit.paced_fitness(rec)["stage4"] == pytest.approx(EFFORT_15S, rel=1e-12)
    r = fit.paced_fitness(rec, fit.FitnessSettings(last_term="stall"))
    assert r["min_speed"] == pytest.approx(0.1, abs=1e-9)
    assert r["stage"] == 4 and r["stage4"] == pytest.approx(25.0, abs=1e-6)
    # a walk that goes backward somewhere scores 0; a steady one 100
    back = fit.paced_fitness(slowed(5.0, v_slow=-0.1), fit.FitnessSettings(last_term="stall"))
    assert back["stage4"] == 0.0
    steady = fit.paced_fitness(record(), fit.FitnessSettings(last_term="stall"))
    assert steady["stage4"] == pytest.approx(100.0)


def test_ceiling_share_and_the_unsaturated_term():
    # activations 0.11 everywhere; muscles 0 and 1 at 1.0 from 5 s to 8 s, muscle 2 at
    # the threshold 0.99 from 1 s to 3 s (half of it before the 2 s grace time)
    rec = record()
    t = rec.t
    rec.act[(t >= 5.0) & (t < 8.0), :2] = 1.0
    rec.act[(t >= 1.0) & (t < 3.0), 2] = 0.99
    # after t_g: 13 s x 14 muscles of muscle-time; at the ceiling 2 x 3 s + 1 s
    share = fit.ceiling_share(rec, 2.0)
    assert share == pytest.approx(7.0 / (13.0 * 14), abs=1e-9)
    assert fit.ceiling_share(rec, 2.0, ceiling=0.995) == pytest.approx(6.0 / (13.0 * 14), abs=1e-9)
    assert fit.ceiling_share(record(), 2.0) == 0.0
    assert np.isnan(fit.ceiling_share(record(t_stop=0.0), 2.0))
    r = fit.paced_fitness(rec, fit.FitnessSettings(last_term="unsaturated"))
    assert r["ceiling_share"] == pytest.approx(share, abs=1e-12)
    assert r["stage"] == 4 and r["stage4"] == pytest.approx(100.0 * (1.0 - share), abs=1e-9)
    # the other last terms log the share too, and ignore it
    assert fit.paced_fitness(rec)["ceiling_share"] == pytest.approx(share, abs=1e-12)
    assert fit.paced_fitness(rec)["stage4"] != pytest.approx(100.0 * (1.0 - share))
    with pytest.raises(ValueError, match="ceiling"):
        fit.FitnessSettings(ceiling=1.5)


def test_bad_last_term_and_window_are_named():
    with pytest.raises(ValueError, match="last_term"):
        fit.FitnessSettings(last_term="speed")
    with pytest.raises(ValueError, match="stall_window"):
        fit.FitnessSettings(stall_window=0.0)


def test_over_seeds_worst_and_mean_by_hand():
    f = [[310.0, 120.0, 305.0], [180.0, 175.0, 178.0]]
    worst, k = fit.over_seeds(f)
    assert list(worst) == [120.0, 175.0] and list(k) == [1, 1]
    mean, k = fit.over_seeds(f, "mean")
    assert list(mean) == [245.0, 533.0 / 3] and list(k) == [1, 1]
    # one candidate's runs alone
    assert fit.over_seeds([3.0, 1.0, 2.0], "mean")[0] == 2.0
    with pytest.raises(ValueError, match="over_seeds"):
        fit.over_seeds(f, "median")
    with pytest.raises(ValueError, match="over_seeds"):
        fit.FitnessSettings(over_seeds="median")
