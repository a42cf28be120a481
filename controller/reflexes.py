"""Geyer-Herr stimulation rules: two rule sets.

* ``coman2013`` (:func:`leg_stimulation`): GH2010 as the 2013 CoMan report uses it
  (Table 3.1 layout), documented below;
* ``gh2010`` (:func:`leg_stimulation_gh2010`): Geyer & Herr 2010's own structure,
  documented in that function (ControllerConfig(rules="gh2010")).

Per leg, seven muscles; stance and swing rules; neural delays implemented as ring
buffers inside the flat state array; stance and double-support detection from the
vertical foot forces; trunk balance; swing-leg placement; knee overextension;
body-weight (load) feedback. All numba-compiled, scalar, allocation-free.

Notation: F_m is the MTU (tendon) force of muscle m per its F_max, l~_m = l_ce/l_opt,
[x]+ = max(x, 0), clip01 bounds to [0, 1]. "(t - dt_X)" means delayed by the long (L),
medium (M) or short (S) delay.

Stance (this leg's foot force > f_stance):
  SOL = S0_SOL + G_SOL F_SOL(t-L)
  TA  = S0_TA  + G_TA [l~_TA - l_off_TA]+(t-L) - G_SOL_TA F_SOL(t-L)
  GAS = S0_GAS + G_GAS F_GAS(t-L)
  VAS = S0_VAS + G_VAS F_VAS(t-M) - k_phi dphi_k(t-M) - DS L_contra(t-S)
  HAM = S0_HAM + clip01([P]+ L_ipsi(t-S))
  GLU = S0_GLU + k_glu (clip01([P]+ L_ipsi(t-S)) - delta_S DS)
  HFL = S0_HFL + clip01([-P]+ L_ipsi(t-S)) + delta_S DS
Swing:
  SOL = S0_SOL, GAS = S0_GAS
  TA  = S0_TA  + G_TA [l~_TA - l_off_TA]+(t-L)
  VAS = S0_VAS
  HAM = S0_HAM + G_HAM F_HAM(t-S)
  GLU = S0_GLU + G_GLU F_GLU(t-S)
  HFL = S0_HFL + k_lean (theta - theta_ref)_TO + G_HFL [l~_HFL - l_off_HFL]+(t-S)
               - G_HAM_HFL [l~_HAM - l_off_HAM]+(t-S)
with P = k_p (theta - theta_ref) + k_d dtheta (theta, dtheta delayed S; theta includes
the virtual-trunk offset), L = k_bw GRF / (m g) (body-weight feedback, delayed S),
dphi_k = (phi_k - phi_knee_off) if phi_k > phi_knee_off and dphi_k/dt > 0 else 0.
Every result is then clipped to [0.01, 1] (after noise, in hg_main).

Choices where the sources differ (geyer_reflex.md s.4, s.10; coman_controller.md s.3):
* S0: the report has one pre-stimulation per muscle, "added to all the stimulations no
  matter what is the current situation of each leg" (report s.3.1.2, Table 3.1). So
  S0_m appears in both phases, also for VAS in swing and outside the load-gated hip
  term. GH2010 instead uses S0_BAL inside the load gate and VAS = 0 in swing.
* Load / k_bw: the report's "feet forces gain" k_bw times GRF / body weight, used by
  HAM, GLU, HFL (ipsilateral) and VAS (contralateral) in stance (report s.6.2 lists
  exactly these four muscles). GH2010's thigh-sheet load has no separate gain. The
  load is delayed by the short delay like GH's thigh load; no 20 ms filter (s.10 p.5).
* Inner clip01 on the load-gated PD term is kept from [SLX] so that delta_S can
  actually reduce GLU when the PD term is saturated.
* delta_S: report s.3.2.2 says it goes to GLU and HFL of the leg finishing stance;
  sign from GH2010 (HFL + delta_S, GLU - delta_S, the swap that starts the swing).
  k_glu = 0.7 on stance GLU from [SLX]/[TH].
* [.]+ on the TA length term: kept as in GH2010/[SLX]; the report's eq. 3.3 omits it
  (irrelevant at the default l_off_TA = 0.52 < l~_TA).
* (theta - theta_ref)_TO: the delayed, offset-corrected theta of the last period in
  which the leg was in stance (current stance flag, undelayed) (s.10 point 6).
* Knee overextension uses phi_knee_off as an absolute paper knee angle (the report's
  2.8271 rad = 162 deg), applied to the converted angle, not to the robot angle.
"""
from __future__ import annotations

import math

from .jit import jit as _jit  # the controller's njit options (controller.jit)

from .params import (P_S0_BAL, P_S0_SOL, P_S0_TA, P_S0_GAS, P_S0_VAS, P_S0_HAM, P_S0_GLU, P_S0_HFL,
                     P_G_SOL, P_G_TA, P_G_SOL_TA, P_G_GAS, P_G_VAS, P_G_HAM, P_G_GLU,
                     P_G_HFL, P_G_HAM_HFL, P_L_OFF_TA, P_PHI_KNEE_OFF, P_L_OFF_HFL,
                     P_L_OFF_HAM, P_K_PHI, P_K_BW, P_K_P, P_K_D, P_K_LEAN, P_DELTA_S,
                     P_THETA_REF, P_K_GLU, P_BODY_WEIGHT, P_F_STANCE,
                     P_LOAD_OFFSET, P_LOAD_NORM, P_PLACE_GAIN, P_PLACE_DAMP,
                     P_PLACE_ALPHA0, P_PLACE_C_D, P_PLACE_C_V)

# ---- delay lines --------------------------------------------------------------------
N_DELAY_BUF = 64   # slots per signal: delays up to 63 controller periods
# delayed signals of one leg (index d + N_DSIG_LEG * leg)
(D_F_SOL, D_F_GAS, D_L_TA,            # long delay
 D_F_VAS, D_PHIK, D_DPHIK,            # medium delay
 D_F_HAM, D_F_GLU, D_L_HFL, D_L_HAM, D_GRF,  # short delay (D_GRF: filtered when load_tau > 0)
 D_STANCE) = range(12)                # stance flag, delayed by stance_delay
N_DSIG_LEG = 12
D_THETA = 2 * N_DSIG_LEG          # short delay, shared by both legs
D_DTHETA = D_THETA + 1
N_DSIG = D_DTHETA + 1


@_jit
def delay_push(buf, base, sig, k, value):
    """Write the sample of period k (k >= 0) of signal sig."""
    buf[base + sig * N_DELAY_BUF + k % N_DELAY_BUF] = value


@_jit
def delay_read(buf, base, sig, k, n):
    """Sample written at period k - n (0 <= n < N_DELAY_BUF): exact to the sample.
    Before period n the slots hold the value written by delay_fill at reset."""
    return buf[base + sig * N_DELAY_BUF + (k - n + N_DELAY_BUF) % N_DELAY_BUF]


@_jit
def delay_fill(buf, base, sig, value):
    b = base + sig * N_DELAY_BUF
    for i in range(N_DELAY_BUF):
        buf[b + i] = value


# ---- sensors and phases ------------------------------------------------------------
@_jit
def pos(x):
    return x if x > 0.0 else 0.0


@_jit
def clip01(x):
    if x < 0.0:
        return 0.0
    if x > 1.0:
        return 1.0
    return x


@_jit
def knee_overextension(phi_k, dphi_k, phi_off):
    """(phi_k - phi_off) while the knee is beyond phi_off and extending, else 0 [rad]."""
    if phi_k > phi_off and dphi_k > 0.0:
        return phi_k - phi_off
    return 0.0


@_jit
def phases(grf_r, grf_l, f_stance):
    """Stance flags and 'finishing stance in double support' flags of both legs.

    Stance: foot force above the threshold (report s.3.1.2, fig. 3.11).
    DS: in double support, the leg with the lower foot force is finishing its stance
    (report s.3.2.2). Equal forces (exact tie) flag neither leg.
    Returns (stance_r, stance_l, ds_r, ds_l) as 0.0/1.0.
    """
    st_r = 1.0 if grf_r > f_stance else 0.0
    st_l = 1.0 if grf_l > f_stance else 0.0
    ds_r, ds_l = double_support_lower_force(st_r, st_l, grf_r, grf_l)
    return st_r, st_l, ds_r, ds_l


@_jit
def double_support_latched(st_r, st_l, prev_r, prev_l, ds_r, ds_l):
    """GH2010's double-support flags [NMC FootSensor]: a leg in stance is flagged
    (finishing its stance, trailing) on the rising edge of the contralateral stance,
    and the flag holds until double support ends. st_*: stance flags of this period,
    prev_*: of the previous period, ds_*: flags of the previous period (all 0.0/1.0).
    Both legs landing in the same period flag neither. Returns (ds_r, ds_l)."""
    if st_r == 0.0 or st_l == 0.0:
        return 0.0, 0.0
    if prev_l == 0.0 and prev_r > 0.0:   # left touched down, right was in stance
        return 1.0, 0.0
    if prev_r == 0.0 and prev_l > 0.0:
        return 0.0, 1.0
    return ds_r, ds_l


@_jit
def double_support_latched_start(st_r, st_l, prev_r, prev_l, ds_r, ds_l, grf_r, grf_l):
    """GH2010's latched flags (:func:`double_support_latched`), and where they flag
    neither leg in double support (both feet on the ground from the start, or both
    landing in the same period) the report's start rule: the leg with the lower foot
    force is flagged and the flag then holds like a latched one. Report s.3.2.1 and
    s.7.2.1: from home position "the leg with the biggest force will stay on the ground
    and initiate the stance phase while the other will start the swing phase". Without
    it, GH2010's rule never flags a leg of a robot standing on both feet, so neither
    hip gets the swing-initiation boost and a home start cannot take its first step.
    Returns (ds_r, ds_l)."""
    ds_r, ds_l = double_support_latched(st_r, st_l, prev_r, prev_l, ds_r, ds_l)
    if st_r > 0.0 and st_l > 0.0 and ds_r == 0.0 and ds_l == 0.0:
        return double_support_lower_force(st_r, st_l, grf_r, grf_l)
    return ds_r, ds_l


@_jit
def double_support_lower_force(st_r, st_l, grf_r, grf_l):
    """The report's rule (s.3.2.2): in double support, the leg with the lower foot
    force is finishing its stance; an exact tie flags neither. Returns (ds_r, ds_l)."""
    if st_r > 0.0 and st_l > 0.0:
        if grf_r < grf_l:
            return 1.0, 0.0
        if grf_l < grf_r:
            return 0.0, 1.0
    return 0.0, 0.0


@_jit
def load(grf, p):
    """Body-weight feedback L = k_bw [GRF]+ / (m g)."""
    return p[P_K_BW] * pos(grf) / p[P_BODY_WEIGHT]


@_jit
def ankle_knee_stance(ds, f_sol, f_gas, ta_len, f_vas, dphik, L_c, p):
    """Stance SOL, TA, GAS, VAS, the same in both rule sets: SOL = S0 + G_SOL F_SOL,
    TA = S0 + ta_len - G_SOL_TA F_SOL (ta_len = G_TA [l_TA - l_off]+), GAS = S0 + G_GAS
    F_GAS, VAS = S0_VAS + G_VAS F_VAS - k_phi dphi_k - DS L_contra."""
    return (p[P_S0_SOL] + p[P_G_SOL] * f_sol,
            p[P_S0_TA] + ta_len - p[P_G_SOL_TA] * f_sol,
            p[P_S0_GAS] + p[P_G_GAS] * f_gas,
            p[P_S0_VAS] + p[P_G_VAS] * f_vas - p[P_K_PHI] * dphik - ds * L_c)


@_jit
def hip_swing(f_ham, f_glu, l_hfl, l_ham, lean_to, p):
    """Swing HAM, GLU, HFL, the same in both rule sets: HAM = S0 + G_HAM F_HAM, GLU = S0
    + G_GLU F_GLU, HFL = S0 + k_lean (theta - theta_ref)_TO + G_HFL [l_HFL - l_off]+ -
    G_HAM_HFL [l_HAM - l_off,HAM]+."""
    return (p[P_S0_HAM] + p[P_G_HAM] * f_ham,
            p[P_S0_GLU] + p[P_G_GLU] * f_glu,
            p[P_S0_HFL] + p[P_K_LEAN] * lean_to + p[P_G_HFL] * pos(l_hfl - p[P_L_OFF_HFL])
            - p[P_G_HAM_HFL] * pos(l_ham - p[P_L_OFF_HAM]))


@_jit
def leg_stimulation(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu,
                    l_hfl, l_ham, grf_ipsi, grf_contra, theta, dtheta, lean_to, p):
    """Unclipped stimulations (SOL, TA, GAS, VAS, HAM, GLU, HFL) of one leg.

    All sensory arguments are the already-delayed values: forces per F_max, lengths
    per l_opt, dphik the knee overextension [rad], grf [N], theta (offset-corrected)
    [rad], dtheta [rad/s], lean_to the held take-off value of theta - theta_ref.
    stance, ds: 0.0/1.0 flags of this leg.
    """
    ta_len = p[P_G_TA] * pos(l_ta - p[P_L_OFF_TA])
    if stance > 0.0:
        L_i = load(grf_ipsi, p)
        L_c = load(grf_contra, p)
        P = p[P_K_P] * (theta - p[P_THETA_REF]) + p[P_K_D] * dtheta
        ext = clip01(pos(P) * L_i)
        flx = clip01(pos(-P) * L_i)
        dS = p[P_DELTA_S] * ds
        s_sol, s_ta, s_gas, s_vas = ankle_knee_stance(ds, f_sol, f_gas, ta_len, f_vas, dphik,
                                                      L_c, p)
        s_ham = p[P_S0_HAM] + ext
        s_glu = p[P_S0_GLU] + p[P_K_GLU] * (ext - dS)
        s_hfl = p[P_S0_HFL] + flx + dS
    else:
        s_sol = p[P_S0_SOL]
        s_ta = p[P_S0_TA] + ta_len
        s_gas = p[P_S0_GAS]
        s_vas = p[P_S0_VAS]
        s_ham, s_glu, s_hfl = hip_swing(f_ham, f_glu, l_hfl, l_ham, lean_to, p)
    return s_sol, s_ta, s_gas, s_vas, s_ham, s_glu, s_hfl


@_jit
def leg_stimulation_gh2010(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu,
                           l_hfl, l_ham, grf_ipsi, grf_contra, theta, dtheta, lean_to, p):
    """Geyer & Herr 2010's unclipped stimulations (SOL, TA, GAS, VAS, HAM, GLU, HFL) of
    one leg; same arguments as :func:`leg_stimulation` (grf: the filtered, delayed
    foot forces [N]).

    Structure of GH2010 as in Geyer's Simulink model [SLX], where the stance and swing
    parts output 0 while disabled and their sum is clipped to [0.01, 1] (hg_main):

    * load L = [GRF - load_offset]+ / load_norm, no separate gain: the foot force
      stands for GH2010's thigh pressure sheet (controller.params.gh2010_config says
      how the two constants make it read 1.28 in single support as the sheet does);
    * stance: SOL = S0 + G_SOL F_SOL; TA = S0 + G_TA [l_TA - l_off]+ - G_SOL_TA F_SOL;
      GAS = S0 + G_GAS F_GAS; VAS = S0_VAS + G_VAS F_VAS - k_phi dphi_k - DS L_contra;
      HAM = clip01((S0_BAL + [P]+) L); GLU = 0.7 (clip01((S0_BAL + [P]+) L) - delta_S
      DS) ([SLX]/[TH] K_glu); HFL = clip01((S0_BAL + [-P]+) L) + delta_S DS: the
      balance pre-stimulation S0_BAL sits inside the load gate, and the per-muscle S0
      of HAM, GLU, HFL belongs to the swing rules only;
    * swing: SOL = S0, GAS = S0, TA = S0 + G_TA [l_TA - l_off]+, VAS = 0 (silent),
      HAM = S0 + G_HAM F_HAM, GLU = S0 + G_GLU F_GLU, HFL = S0 + k_lean (theta -
      theta_ref)_TO + G_HFL [l_HFL - l_off]+ - G_HAM_HFL [l_HAM - l_off,HAM]+.
    """
    ta_len = p[P_G_TA] * pos(l_ta - p[P_L_OFF_TA])
    if stance > 0.0:
        L_i = pos(grf_ipsi - p[P_LOAD_OFFSET]) / p[P_LOAD_NORM]
        L_c = pos(grf_contra - p[P_LOAD_OFFSET]) / p[P_LOAD_NORM]
        P = p[P_K_P] * (theta - p[P_THETA_REF]) + p[P_K_D] * dtheta
        ext = clip01((p[P_S0_BAL] + pos(P)) * L_i)
        flx = clip01((p[P_S0_BAL] + pos(-P)) * L_i)
        dS = p[P_DELTA_S] * ds
        s_sol, s_ta, s_gas, s_vas = ankle_knee_stance(ds, f_sol, f_gas, ta_len, f_vas, dphik,
                                                      L_c, p)
        s_ham = ext
        s_glu = p[P_K_GLU] * (ext - dS)
        s_hfl = flx + dS
    else:
        s_sol = p[P_S0_SOL]
        s_ta = p[P_S0_TA] + ta_len
        s_gas = p[P_S0_GAS]
        s_vas = 0.0
        s_ham, s_glu, s_hfl = hip_swing(f_ham, f_glu, l_hfl, l_ham, lean_to, p)
    return s_sol, s_ta, s_gas, s_vas, s_ham, s_glu, s_hfl


@_jit
def phi_knee_off(p):
    return p[P_PHI_KNEE_OFF]


@_jit
def stance_threshold(p):
    return p[P_F_STANCE]


# ---- swing-leg placement (ControllerConfig.place_*) ----------------------------------
@_jit
def leg_axis(theta, dtheta, phi_h, phi_k, dphi_h, dphi_k, leg_len):
    """Angle [rad] of the hip -> ankle line from the vertical (forward positive: the foot
    ahead of the hip), its rate [rad/s], the hip-ankle distance [m] and its rate [m/s],
    from the IMU trunk pitch theta (forward lean positive; the measured pitch, without
    the virtual-trunk offset) and the paper hip and knee angles (controller.io).

    Thigh and shank of equal length leg_len / 2 (the CoMan's 20.1 and 22.6 cm, report
    s.6.1, within 6 %): the thigh's forward angle is -theta - (phi_h - pi) (hip
    extension and a forward trunk lean both move the thigh back), the knee flexion
    q_k = pi - phi_k turns the shank back by q_k, and the hip -> ankle line bisects the
    two: alpha = thigh - q_k / 2 (the leg angle of Song & Geyer 2015), at a distance
    leg_len cos(q_k / 2)."""
    q_k = math.pi - phi_k
    alpha = -theta - (phi_h - math.pi) - 0.5 * q_k
    dalpha = -dtheta - dphi_h + 0.5 * dphi_k
    half = 0.5 * q_k
    length = leg_len * math.cos(half)
    dlength = 0.5 * leg_len * math.sin(half) * dphi_k   # dq_k = -dphi_k
    return alpha, dalpha, length, dlength


@_jit
def hip_over_ankle(alpha, dalpha, length, dlength):
    """(d, v): how far the hip is ahead of the stance ankle [m] and its forward speed
    [m/s], for a stance leg at angle alpha (leg_axis) with the ankle at rest on the
    ground: d = -length sin(alpha), v = dd/dt."""
    s = math.sin(alpha)
    return -length * s, -dlength * s - length * math.cos(alpha) * dalpha


@_jit
def placement_drive(alpha, dalpha, d, v, p):
    """Hip flexion demand [-] of a swing leg at angle alpha (rate dalpha) toward Song &
    Geyer 2015's target alpha_tgt = alpha0 + c_d d + c_v v: u = place_gain (alpha_tgt -
    alpha) - place_damp dalpha. [u]+ goes to HFL, [-u]+ to GLU (hm.step)."""
    target = p[P_PLACE_ALPHA0] + p[P_PLACE_C_D] * d + p[P_PLACE_C_V] * v
    return p[P_PLACE_GAIN] * (target - alpha) - p[P_PLACE_DAMP] * dalpha
