"""Geyer & Herr 2010's rule set (ControllerConfig(rules="gh2010")) against hand
computations: every stance and swing rule, the load from the foot force, the latched
double-support flag, the 20 ms load filter and 10 ms stance delay through a full period,
the l_mtu interpolation option, and the parameter machinery of the second rule set.

The expected values are written here from GH2010's rule table (Geyer & Herr 2010,
Geyer's Simulink model), not taken from the code under test."""
import json
import math

import numpy as np
import pytest

from controller import reflexes as rf
from controller import hg_main as hm
from controller import params as cp
from controller.io import N_IN, IN_Q, IN_QD, IN_GRF_R, IN_GRF_L, IN_THETA, IN_TIME

# distinct values inside the gh2010 bounds, so swapped names show up
R = dict(S0_SOL=0.011, S0_TA=0.012, S0_GAS=0.013, S0_VAS=0.09, S0_HAM=0.014, S0_GLU=0.015,
         S0_HFL=0.016, S0_BAL=0.05, G_SOL=1.2, G_TA=1.1, G_SOL_TA=0.4, G_GAS=1.05, G_VAS=1.3,
         G_HAM=0.65, G_GLU=0.45, G_HFL=0.5, G_HAM_HFL=4.0, l_off_TA=0.72, phi_knee_off=2.97,
         l_off_HFL=0.65, l_off_HAM=0.85, k_phi=2.0, k_p=1.91, k_d=0.2, k_lean=1.15,
         delta_S=0.25, theta_ref=0.105)
CFG = cp.gh2010_config()
P = cp.build_params(R, CFG)
G = 9.81
LOAD_OFFSET = (1.25 + 3.5 + 0.8 * 8.5) * G   # foot, shank, 4/5 thigh below the sheet
LOAD_NORM = 53.5 * G                          # HAT weight
K_GLU = 0.7


def pos(x):
    return max(x, 0.0)


def clip01(x):
    return min(max(x, 0.0), 1.0)


def hand(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu, l_hfl, l_ham,
         grf_i, grf_c, theta, dtheta, lean_to):
    ta = R["G_TA"] * pos(l_ta - R["l_off_TA"])
    if stance:
        Li = pos(grf_i - LOAD_OFFSET) / LOAD_NORM
        Lc = pos(grf_c - LOAD_OFFSET) / LOAD_NORM
        Pd = R["k_p"] * (theta - R["theta_ref"]) + R["k_d"] * dtheta
        ext = clip01((R["S0_BAL"] + pos(Pd)) * Li)
        return (R["S0_SOL"] + R["G_SOL"] * f_sol,
                R["S0_TA"] + ta - R["G_SOL_TA"] * f_sol,
                R["S0_GAS"] + R["G_GAS"] * f_gas,
                R["S0_VAS"] + R["G_VAS"] * f_vas - R["k_phi"] * dphik - ds * Lc,
                ext,
                K_GLU * (ext - R["delta_S"] * ds),
                clip01((R["S0_BAL"] + pos(-Pd)) * Li) + R["delta_S"] * ds)
    return (R["S0_SOL"], R["S0_TA"] + ta, R["S0_GAS"], 0.0,
            R["S0_HAM"] + R["G_HAM"] * f_ham, R["S0_GLU"] + R["G_GLU"] * f_glu,
            R["S0_HFL"] + R["k_lean"] * lean_to + R["G_HFL"] * pos(l_hfl - R["l_off_HFL"])
            - R["G_HAM_HFL"] * pos(l_ham - R["l_off_HAM"]))


CASES = [
    # stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu, l_hfl, l_ham, grf_i, grf_c, theta, dtheta, lean
    (1.0, 0.0, 0.6, 0.3, 1.05, 0.7, 0.0, 0.2, 0.1, 0.9, 1.1, 800.0, 0.0, 0.2, 0.3, 0.0),
    (1.0, 0.0, 0.6, 0.3, 0.60, 0.7, 0.05, 0.2, 0.1, 0.9, 1.1, 400.0, 0.0, -0.1, -0.4, 0.0),
    (1.0, 1.0, 0.2, 0.1, 0.95, 0.4, 0.02, 0.2, 0.1, 0.9, 1.1, 300.0, 600.0, 0.15, 0.1, 0.0),
    (1.0, 0.0, 0.1, 0.1, 1.00, 0.1, 0.0, 0.0, 0.0, 1.0, 1.0, 2000.0, 0.0, 1.5, 2.0, 0.0),
    (1.0, 1.0, 0.1, 0.1, 1.00, 0.1, 0.0, 0.0, 0.0, 1.0, 1.0, 50.0, 900.0, 0.1, 0.0, 0.0),  # load below the offset
    (0.0, 0.0, 0.6, 0.3, 1.05, 0.7, 0.1, 0.25, 0.35, 0.95, 1.2, 0.0, 800.0, 0.2, 0.3, 0.08),
    (0.0, 0.0, 0.6, 0.3, 0.50, 0.7, 0.1, 0.25, 0.35, 0.50, 0.7, 0.0, 800.0, 0.2, 0.3, -0.05),
]


@pytest.mark.parametrize("case", CASES)
def test_gh2010_rules_against_hand_computation(case):
    got = rf.leg_stimulation_gh2010(*case, P)
    assert got == pytest.approx(hand(*case), rel=1e-13, abs=1e-15)


def test_gh2010_structure_differs_from_the_report_rules():
    """VAS silent in swing; no per-muscle S0 on HAM/GLU/HFL in stance; S0_BAL inside the
    load gate (no load, no balance stimulation)."""
    swing = rf.leg_stimulation_gh2010(0.0, 0.0, 0.5, 0.5, 1.0, 0.8, 0.0, 0.0, 0.0, 0.5, 0.5,
                                      0.0, 0.0, 0.105, 0.0, 0.0, P)
    assert swing[3] == 0.0
    unloaded = rf.leg_stimulation_gh2010(1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5,
                                         LOAD_OFFSET, 0.0, R["theta_ref"], 0.0, 0.0, P)
    assert unloaded[4] == 0.0 and unloaded[5] == 0.0 and unloaded[6] == 0.0
    # in single support (grf = body weight) the load reads 1.28 as GH2010's thigh sheet
    L = (80 * G - LOAD_OFFSET) / LOAD_NORM
    assert L == pytest.approx(1.28, abs=0.01)
    loaded = rf.leg_stimulation_gh2010(1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5,
                                       80 * G, 0.0, R["theta_ref"], 0.0, 0.0, P)
    assert loaded[4] == pytest.approx(R["S0_BAL"] * L)
    assert loaded[6] == pytest.approx(R["S0_BAL"] * L)


def test_latched_double_support_flags_the_trailing_leg_until_lift_off():
    f = rf.double_support_latched
    # right in stance, left lands: right (trailing) flagged
    assert f(1.0, 1.0, 1.0, 0.0, 0.0, 0.0) == (1.0, 0.0)
    # the flag holds while both stay in stance, whatever the forces
    assert f(1.0, 1.0, 1.0, 1.0, 1.0, 0.0) == (1.0, 0.0)
    # double support ends: flags cleared
    assert f(0.0, 1.0, 1.0, 1.0, 1.0, 0.0) == (0.0, 0.0)
    # left in stance, right lands
    assert f(1.0, 1.0, 0.0, 1.0, 0.0, 0.0) == (0.0, 1.0)
    # both land in the same period: neither
    assert f(1.0, 1.0, 0.0, 0.0, 0.0, 0.0) == (0.0, 0.0)
    # the report's rule for comparison: lower force flagged, here the left
    assert rf.double_support_lower_force(1.0, 1.0, 500.0, 100.0) == (0.0, 1.0)


def test_latched_start_flags_the_lower_force_leg_of_a_standing_robot_and_holds_it():
    f = rf.double_support_latched_start
    # standing on both feet from the start, no rising edge: GH2010's latch flags neither,
    # the start rule flags the lower-force leg (report s.3.2.1)
    assert rf.double_support_latched(1.0, 1.0, 1.0, 1.0, 0.0, 0.0) == (0.0, 0.0)
    assert f(1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 300.0, 310.0) == (1.0, 0.0)
    assert f(1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 310.0, 300.0) == (0.0, 1.0)
    # once flagged it holds like a latched flag, even when the forces swap
    assert f(1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 400.0, 100.0) == (1.0, 0.0)
    # exact tie: neither (the noise breaks it)
    assert f(1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 300.0, 300.0) == (0.0, 0.0)
    # walking: the rising edge decides as in GH2010, whatever the forces
    assert f(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 700.0, 50.0) == (1.0, 0.0)
    assert f(1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 50.0, 700.0) == (0.0, 1.0)
    # single support: no flag
    assert f(0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 700.0) == (0.0, 0.0)


def test_latched_start_rule_through_the_controller_period():
    """Both feet loaded from t0 (a home start): the latched rule never flags a leg, the
    latched_start rule flags the lower-force one once the stance flags are on and holds
    it after the forces swap, until that leg lifts off."""
    n = 80
    grf_r = np.where(np.arange(n) < 40, 380.0, 420.0)
    grf_r[70:] = 0.0                                      # right lifts off at period 70
    x = _inputs(n, grf_r, 400.0)
    latched = _run(x, P)
    assert not latched["ds"].any()
    start = _run(x, cp.build_params(R, CFG.replace(double_support="latched_start")))
    ds_r = start["ds"][:, 0]
    on = np.flatnonzero(ds_r)
    # flagged from the first period with both stance flags on, up to the right's
    # delayed lift-off; the left never
    first = np.flatnonzero(start["stance"].all(axis=1))[0]
    assert on[0] == first and np.all(ds_r[first:70 + N_STANCE] == 1.0)
    assert np.all(ds_r[70 + N_STANCE:] == 0.0) and not start["ds"][:, 1].any()


N_S = 5       # short delay, periods
N_STANCE = 10  # stance delay, periods


def _inputs(n, grf_r, grf_l):
    x = np.zeros((n, N_IN))
    x[:, IN_TIME] = np.arange(n) * 1e-3
    for leg in range(2):
        x[:, IN_Q + 3 * leg:IN_Q + 3 * leg + 3] = (math.pi - 0.1, math.pi - 0.25, math.pi / 2)
    x[:, IN_GRF_R], x[:, IN_GRF_L] = grf_r, grf_l
    x[:, IN_THETA] = R["theta_ref"]
    return x


def _run(x, params):
    st = hm.new_state()
    out = np.zeros(6)
    hm.reset(x[0], st, params, 0)
    rec = dict(stance=[], ds=[], grf_f=[], stim=[])
    for k in range(x.shape[0]):
        hm.step(x[k], st, params, out)
        rec["stance"].append(st[hm.S_STANCE:hm.S_STANCE + 2].copy())
        rec["ds"].append(st[hm.S_DS:hm.S_DS + 2].copy())
        rec["grf_f"].append(st[hm.S_GRF_F:hm.S_GRF_F + 2].copy())
        rec["stim"].append(st[hm.S_STIM_RAW:hm.S_STIM_RAW + 14].copy())
    return {k: np.array(v) for k, v in rec.items()}


def test_stance_delay_load_filter_and_latch_through_the_period():
    n = 120
    grf_l = np.where(np.arange(n) >= 30, 400.0, 0.0)     # left lands at period 30
    grf_r = np.where(np.arange(n) >= 90, 0.0, 785.0)     # right lifts off at period 90
    x = _inputs(n, grf_r, grf_l)
    rec = _run(x, P)
    # stance of the left leg: delayed by exactly 10 periods
    st_l = rec["stance"][:, 1]
    assert np.all(st_l[:30 + N_STANCE] == 0.0) and np.all(st_l[30 + N_STANCE:] == 1.0)
    st_r = rec["stance"][:, 0]
    assert np.all(st_r[:90 + N_STANCE] == 1.0) and np.all(st_r[90 + N_STANCE:] == 0.0)
    # trailing (right) leg latched from the left's delayed touch-down to the right's lift-off
    ds_r = rec["ds"][:, 0]
    assert np.all(ds_r[:40] == 0.0) and np.all(ds_r[40:100] == 1.0) and np.all(ds_r[100:] == 0.0)
    assert np.all(rec["ds"][:, 1] == 0.0)
    # load filter: first-order, tau 20 ms, exact discrete update per 1 ms period
    beta = 1.0 - math.exp(-1e-3 / 0.02)
    g = 0.0
    want = []
    for k in range(n):
        g += (grf_l[k] - g) * beta
        want.append(g)
    assert rec["grf_f"][:, 1] == pytest.approx(np.array(want), rel=1e-13, abs=1e-12)


def test_filtered_load_reaches_the_hip_rules_after_the_short_delay():
    """Left stance HAM = clip01((S0_BAL + [P]+) L) with L from the filtered foot force
    of 5 periods earlier (theta = theta_ref: P = 0)."""
    n = 80
    grf_l = np.where(np.arange(n) >= 10, 785.0, 0.0)
    x = _inputs(n, 785.0, grf_l)
    rec = _run(x, P)
    beta = 1.0 - math.exp(-1e-3 / 0.02)
    g, filt = 0.0, []
    for k in range(n):
        g += (grf_l[k] - g) * beta
        filt.append(g)
    HAM_L = 7 + 4
    for k in range(10 + N_STANCE, n):
        L = pos(filt[k - N_S] - LOAD_OFFSET) / LOAD_NORM
        assert rec["stim"][k, HAM_L] == pytest.approx(clip01(R["S0_BAL"] * L), rel=1e-12,
                                                      abs=1e-15)


def test_lmtu_interpolation_moves_lengths_with_the_joint_rates():
    n = 3
    x = _inputs(n, 785.0, 0.0)
    x[:, IN_QD:IN_QD + 6] = (0.5, -1.0, 2.0, -0.3, 0.7, 1.5)
    on = cp.build_params(R, CFG.replace(lmtu_interp=True))
    st = hm.new_state()
    out = np.zeros(6)
    hm.reset(x[0], st, on, 0)
    hm.step(x[0], st, on, out)
    # after the n_lower sub-steps l_mtu is the length at the angles moved by one period
    ref = hm.new_state()
    y = x[0].copy()
    y[IN_Q:IN_Q + 6] += 1e-3 * x[0, IN_QD:IN_QD + 6]
    hm.reset(y, ref, on, 0)
    assert st[hm.S_L_MTU:hm.S_L_MTU + 14] == pytest.approx(ref[hm.S_L_MTU:hm.S_L_MTU + 14],
                                                           rel=1e-12, abs=1e-15)
    # off: l_mtu held over the period
    off = cp.build_params(R, CFG)
    st2 = hm.new_state()
    hm.reset(x[0], st2, off, 0)
    l0 = st2[hm.S_L_MTU:hm.S_L_MTU + 14].copy()
    hm.step(x[0], st2, off, out)
    assert np.array_equal(st2[hm.S_L_MTU:hm.S_L_MTU + 14], l0)


def test_gh2010_parameter_machinery(tmp_path):
    rs = cp.rule_set("gh2010")
    assert len(rs.names) == 27 and "S0_BAL" in rs.names and "k_bw" not in rs.names
    # same slots as Table 3.1 but slot 21
    report = cp.rule_set("coman2013").names
    assert [a == b for a, b in zip(rs.names, report)].count(False) == 1
    assert rs.names[cp.P_S0_BAL] == "S0_BAL" and report[cp.P_K_BW] == "k_bw"
    # Geyer's 2006 values
    d = cp.default_reflex_params("gh2010")
    assert d["k_p"] == pytest.approx(1 / math.radians(30)) and d["theta_ref"] == pytest.approx(
        math.radians(6)) and d["k_lean"] == pytest.approx(0.02 * 180 / math.pi)
    with pytest.raises(cp.ParameterError, match="k_bw"):
        cp.validate_reflex_params({**d, "k_bw": 1.0}, "gh2010")
    with pytest.raises(cp.ParameterError, match="G_VAS = 11.0 outside bounds"):
        cp.validate_reflex_params({**d, "G_VAS": 11.0}, "gh2010")
    with pytest.raises(cp.ParameterError, match="unknown rule set"):
        cp.rule_set("gh2011")
    f = tmp_path / "p.json"
    cp.save_reflex_params(f, d)
    assert cp.load_reflex_params(f) == d            # rule set told by the names
    f.write_text(json.dumps({"reflex": d, "provenance": {"x": 1}}))
    assert cp.load_reflex_params(f, "gh2010") == d  # a parameter file with provenance
    p = cp.build_params(d, CFG)
    assert p[cp.P_RULES] == cp.RULES_GH2010 and p[cp.P_DS_RULE] == cp.DS_LATCHED
    assert p[cp.P_S0_BAL] == d["S0_BAL"]
    with pytest.raises(cp.ParameterError):
        cp.build_params(d, cp.ControllerConfig())   # the report's rules want k_bw
    with pytest.raises(cp.ParameterError, match="double_support"):
        cp.build_params(d, CFG.replace(double_support="both"))
