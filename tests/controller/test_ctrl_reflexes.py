"""Geyer-Herr reflex rules against hand computations, delays exact to the sample,
stance / double-support detection. The expected values are written here from the rule
table in controller/reflexes.py (GH2010 with the report's choices), not taken from the
code under test."""
import math

import numpy as np
import pytest

from controller import reflexes as rf
from controller import hg_main as hm
from controller.io import N_IN, IN_Q, IN_QD, IN_GRF_R, IN_GRF_L, IN_THETA, IN_TIME
from controller.params import (ControllerConfig, build_params, default_reflex_params,
                               SOL, TA, GAS, VAS, HAM, GLU, HFL, P_MUSCLE, N_MD, MD_FMAX,
                               MD_LOPT, MD_LSLACK)

# a parameter set with distinct values (inside the bounds) so swapped names show up
R = dict(default_reflex_params())
R.update(S0_SOL=0.011, S0_TA=0.012, S0_GAS=0.013, S0_VAS=0.10, S0_HAM=0.05, S0_GLU=0.06,
         S0_HFL=0.07, G_SOL=1.2, G_TA=1.1, G_SOL_TA=0.4, G_GAS=1.05, G_VAS=1.3, G_HAM=0.65,
         G_GLU=0.45, G_HFL=0.5, G_HAM_HFL=4.0, l_off_TA=0.72, phi_knee_off=2.97,
         l_off_HFL=0.65, l_off_HAM=0.85, k_phi=2.0, k_bw=1.3, k_p=1.91, k_d=0.2,
         k_lean=1.15, delta_S=0.25, theta_ref=0.105)
CFG = ControllerConfig(noise_amp=0.0)
P = build_params(R, CFG)
BW = 0.354 * 80 * 9.81
K_GLU = 0.7
OFF = CFG.theta_offset


def pos(x):
    return max(x, 0.0)


def clip01(x):
    return min(max(x, 0.0), 1.0)


def hand(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu, l_hfl, l_ham,
         grf_i, grf_c, theta, dtheta, lean_to):
    ta = R["G_TA"] * pos(l_ta - R["l_off_TA"])
    if stance:
        Li = R["k_bw"] * grf_i / BW
        Lc = R["k_bw"] * grf_c / BW
        Pd = R["k_p"] * (theta - R["theta_ref"]) + R["k_d"] * dtheta
        return (R["S0_SOL"] + R["G_SOL"] * f_sol,
                R["S0_TA"] + ta - R["G_SOL_TA"] * f_sol,
                R["S0_GAS"] + R["G_GAS"] * f_gas,
                R["S0_VAS"] + R["G_VAS"] * f_vas - R["k_phi"] * dphik - ds * Lc,
                R["S0_HAM"] + clip01(pos(Pd) * Li),
                R["S0_GLU"] + K_GLU * (clip01(pos(Pd) * Li) - R["delta_S"] * ds),
                R["S0_HFL"] + clip01(pos(-Pd) * Li) + R["delta_S"] * ds)
    return (R["S0_SOL"], R["S0_TA"] + ta, R["S0_GAS"], R["S0_VAS"],
            R["S0_HAM"] + R["G_HAM"] * f_ham, R["S0_GLU"] + R["G_GLU"] * f_glu,
            R["S0_HFL"] + R["k_lean"] * lean_to + R["G_HFL"] * pos(l_hfl - R["l_off_HFL"])
            - R["G_HAM_HFL"] * pos(l_ham - R["l_off_HAM"]))


CASES = [
    # stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu, l_hfl, l_ham, grf_i, grf_c, theta, dtheta, lean
    (1.0, 0.0, 0.6, 0.3, 1.05, 0.7, 0.0, 0.2, 0.1, 0.9, 1.1, 250.0, 0.0, 0.2, 0.3, 0.0),
    (1.0, 0.0, 0.6, 0.3, 0.60, 0.7, 0.05, 0.2, 0.1, 0.9, 1.1, 120.0, 0.0, -0.1, -0.4, 0.0),
    (1.0, 1.0, 0.2, 0.1, 0.95, 0.4, 0.02, 0.2, 0.1, 0.9, 1.1, 80.0, 200.0, 0.15, 0.1, 0.0),
    (1.0, 0.0, 0.1, 0.1, 1.00, 0.1, 0.0, 0.0, 0.0, 1.0, 1.0, 2000.0, 0.0, 1.5, 2.0, 0.0),  # saturated PD
    (0.0, 0.0, 0.6, 0.3, 1.05, 0.7, 0.1, 0.25, 0.35, 0.95, 1.2, 0.0, 250.0, 0.2, 0.3, 0.08),
    (0.0, 0.0, 0.6, 0.3, 0.50, 0.7, 0.1, 0.25, 0.35, 0.50, 0.7, 0.0, 250.0, 0.2, 0.3, -0.05),
]


@pytest.mark.parametrize("case", CASES)
def test_rules_against_hand_computation(case):
    got = rf.leg_stimulation(*case, P)
    want = hand(*case)
    assert got == pytest.approx(want, rel=1e-13, abs=1e-15)


def test_saturated_pd_leaves_room_for_delta_s():
    # huge PD: HAM = S0 + 1 (inner clip), GLU reduced by k_glu*delta_S in DS
    base = list(CASES[3])
    base[1] = 1.0
    s = rf.leg_stimulation(*base, P)
    assert s[4] == pytest.approx(R["S0_HAM"] + 1.0)
    assert s[5] == pytest.approx(R["S0_GLU"] + K_GLU * (1.0 - R["delta_S"]))


def test_knee_overextension_state():
    assert rf.knee_overextension(3.0, 0.5, 2.97) == pytest.approx(0.03)
    assert rf.knee_overextension(3.0, -0.5, 2.97) == 0.0   # flexing
    assert rf.knee_overextension(2.9, 0.5, 2.97) == 0.0    # below the offset


def test_stance_and_delta_s_goes_to_lower_force_leg():
    thr = 20.0
    assert rf.phases(100.0, 60.0, thr) == (1.0, 1.0, 0.0, 1.0)   # left lower -> left DS
    assert rf.phases(60.0, 100.0, thr) == (1.0, 1.0, 1.0, 0.0)
    assert rf.phases(100.0, 10.0, thr) == (1.0, 0.0, 0.0, 0.0)   # single support: no DS
    assert rf.phases(20.0, 5.0, thr) == (0.0, 0.0, 0.0, 0.0)     # threshold is strict
    assert rf.phases(80.0, 80.0, thr) == (1.0, 1.0, 0.0, 0.0)    # exact tie: neither


def test_delay_line_exact_to_the_sample():
    buf = np.zeros(rf.N_DELAY_BUF * 2)
    rf.delay_fill(buf, 0, 1, -1.0)
    for k in range(200):
        rf.delay_push(buf, 0, 1, k, float(k))
        for n in (0, 1, 5, 20, 63):
            want = float(k - n) if k >= n else -1.0
            assert rf.delay_read(buf, 0, 1, k, n) == want
    assert np.all(buf[:rf.N_DELAY_BUF] == 0.0)  # other signal untouched


# ---------------------------------------------------------------------------------
# Through the full controller period: input history -> stimulations
# ---------------------------------------------------------------------------------
LOPT = np.array([P[P_MUSCLE + N_MD * m + MD_LOPT] for m in range(7)])
LSLACK = np.array([P[P_MUSCLE + N_MD * m + MD_LSLACK] for m in range(7)])
FMAX = np.array([P[P_MUSCLE + N_MD * m + MD_FMAX] for m in range(7)])
N_L, N_M, N_S = 20, 10, 5  # 20 / 10 / 5 ms at 1 ms


def stand_inputs(n, grf_r=200.0, grf_l=0.0, theta=0.0):
    x = np.zeros((n, N_IN))
    x[:, IN_TIME] = np.arange(n) * 1e-3
    for leg in range(2):
        x[:, IN_Q + 3 * leg:IN_Q + 3 * leg + 3] = (math.pi - 0.1, math.pi - 0.25, math.pi / 2)
    x[:, IN_GRF_R], x[:, IN_GRF_L], x[:, IN_THETA] = grf_r, grf_l, theta
    return x


def run(x, params=P):
    """Returns per period: raw stimulations (14), l_ce before the step (14), l_mtu (14),
    ds flags (2)."""
    st = hm.new_state()
    out = np.zeros(6)
    hm.reset(x[0], st, params, 0)
    n = x.shape[0]
    stim, lce, lmtu, ds = (np.zeros((n, 14)), np.zeros((n, 14)), np.zeros((n, 14)),
                           np.zeros((n, 2)))
    for k in range(n):
        lce[k] = st[hm.S_L_CE:hm.S_L_CE + 14]
        hm.step(x[k], st, params, out)
        stim[k] = st[hm.S_STIM_RAW:hm.S_STIM_RAW + 14]
        lmtu[k] = st[hm.S_L_MTU:hm.S_L_MTU + 14]
        ds[k] = st[hm.S_DS:hm.S_DS + 2]
    return stim, lce, lmtu, ds


def force(lmtu, lce, m):
    eps = (lmtu - lce) / LSLACK[m] - 1.0
    return (eps / 0.04) ** 2 if eps > 0 else 0.0   # per F_max


def lagged(arr, k, n):
    return arr[max(k - n, 0)]   # before period n the delay line holds the reset value


def test_trunk_step_reaches_stance_hip_muscles_after_short_delay():
    x = stand_inputs(60)
    k0 = 30
    x[k0:, IN_THETA] = 0.25
    stim = run(x)[0]
    for k in range(60):
        th = (0.25 if k - N_S >= k0 else 0.0) + OFF
        Pd = R["k_p"] * (th - R["theta_ref"])
        L = R["k_bw"] * 200.0 / BW
        assert stim[k, HAM] == pytest.approx(R["S0_HAM"] + clip01(pos(Pd) * L), rel=1e-13), k
        assert stim[k, HFL] == pytest.approx(R["S0_HFL"] + clip01(pos(-Pd) * L), rel=1e-13), k
    # the first period that sees the step is exactly k0 + 5
    assert stim[k0 + N_S - 1, HAM] != stim[k0 + N_S, HAM]
    assert np.all(stim[k0 + N_S:, HAM] == stim[k0 + N_S, HAM])


def test_ankle_rules_use_long_delayed_force_and_length():
    n = 80
    x = stand_inputs(n)
    t = np.arange(n) * 1e-3
    x[:, IN_Q + 2] = math.pi / 2 + 0.2 * np.sin(2 * math.pi * 8 * t)   # right ankle moves
    x[:, IN_QD + 2] = 0.2 * 2 * math.pi * 8 * np.cos(2 * math.pi * 8 * t)
    stim, lce, lmtu, _ = run(x)
    f_sol = np.array([force(lmtu[k, SOL], lce[k, SOL], SOL) for k in range(n)])
    f_gas = np.array([force(lmtu[k, GAS], lce[k, GAS], GAS) for k in range(n)])
    l_ta = lce[:, TA] / LOPT[TA]
    assert np.ptp(f_sol) > 0.01  # the history is not trivial
    for k in range(n):
        fs, fg, lt = lagged(f_sol, k, N_L), lagged(f_gas, k, N_L), lagged(l_ta, k, N_L)
        assert stim[k, SOL] == pytest.approx(R["S0_SOL"] + R["G_SOL"] * fs, rel=1e-12), k
        assert stim[k, GAS] == pytest.approx(R["S0_GAS"] + R["G_GAS"] * fg, rel=1e-12), k
        assert stim[k, TA] == pytest.approx(
            R["S0_TA"] + R["G_TA"] * pos(lt - R["l_off_TA"]) - R["G_SOL_TA"] * fs,
            rel=1e-12, abs=1e-14), k
    # one sample earlier would be wrong
    k = 50
    assert stim[k, SOL] != pytest.approx(R["S0_SOL"] + R["G_SOL"] * f_sol[k - N_L + 1], rel=1e-9)


def test_vas_medium_delay_knee_overextension():
    n = 60
    x = stand_inputs(n)
    phi = np.linspace(2.90, 3.05, n)           # right knee extends through 2.97 rad
    x[:, IN_Q + 1] = phi
    x[:, IN_QD + 1] = (phi[1] - phi[0]) / 1e-3
    stim, lce, lmtu, _ = run(x)
    f_vas = np.array([force(lmtu[k, VAS], lce[k, VAS], VAS) for k in range(n)])
    for k in range(n):
        ph = lagged(phi, k, N_M)
        dphik = ph - R["phi_knee_off"] if ph > R["phi_knee_off"] else 0.0
        want = R["S0_VAS"] + R["G_VAS"] * lagged(f_vas, k, N_M) - R["k_phi"] * dphik
        assert stim[k, VAS] == pytest.approx(want, rel=1e-12), k
    assert stim[-1, VAS] < R["S0_VAS"] + R["G_VAS"] * f_vas[-1 - N_M]  # inhibition active


def test_swing_rules_and_held_take_off_lean():
    n = 70
    x = stand_inputs(n)
    t = np.arange(n)
    x[:, IN_THETA] = 0.01 * t                       # trunk leans forward steadily
    k1 = 40
    x[k1:, IN_GRF_R] = 0.0                         # right foot leaves the ground at k1
    x[k1:, IN_GRF_L] = 200.0
    stim, lce, lmtu, _ = run(x)
    lean = (0.01 * (k1 - 1 - N_S) + OFF) - R["theta_ref"]   # theta_d of the last stance period
    for k in range(k1, n):
        lh = lagged(lce[:, HFL], k, N_S) / LOPT[HFL]
        lm = lagged(lce[:, HAM], k, N_S) / LOPT[HAM]
        fh = lagged(np.array([force(lmtu[j, HAM], lce[j, HAM], HAM) for j in range(n)]), k, N_S)
        fg = lagged(np.array([force(lmtu[j, GLU], lce[j, GLU], GLU) for j in range(n)]), k, N_S)
        want_hfl = (R["S0_HFL"] + R["k_lean"] * lean + R["G_HFL"] * pos(lh - R["l_off_HFL"])
                    - R["G_HAM_HFL"] * pos(lm - R["l_off_HAM"]))
        assert stim[k, HFL] == pytest.approx(want_hfl, rel=1e-12), k
        assert stim[k, HAM] == pytest.approx(R["S0_HAM"] + R["G_HAM"] * fh, rel=1e-12), k
        assert stim[k, GLU] == pytest.approx(R["S0_GLU"] + R["G_GLU"] * fg, rel=1e-12), k
        assert stim[k, SOL] == R["S0_SOL"] and stim[k, VAS] == R["S0_VAS"]


def test_delta_s_in_double_support_goes_to_lower_force_leg():
    n = 30
    x = stand_inputs(n, grf_r=150.0, grf_l=100.0, theta=0.0)
    stim, _, _, ds = run(x)
    assert np.all(ds == [0.0, 1.0])
    th = OFF
    Pd = R["k_p"] * (th - R["theta_ref"])
    for leg, grf_i, grf_c, d in ((0, 150.0, 100.0, 0.0), (1, 100.0, 150.0, 1.0)):
        Li = R["k_bw"] * grf_i / BW
        o = 7 * leg
        assert stim[-1, o + HFL] == pytest.approx(
            R["S0_HFL"] + clip01(pos(-Pd) * Li) + R["delta_S"] * d, rel=1e-13)
        assert stim[-1, o + GLU] == pytest.approx(
            R["S0_GLU"] + K_GLU * (clip01(pos(Pd) * Li) - R["delta_S"] * d), rel=1e-13)
    # swapping the forces moves delta_S to the right leg
    _, _, _, ds2 = run(stand_inputs(n, grf_r=90.0, grf_l=100.0))
    assert np.all(ds2 == [1.0, 0.0])
