"""One controller period of the Hill-Geyer controller (the report's HG_main).

Compiled API (all arguments flat float64 arrays, callable from other njit code):

    reset(inputs, state, params, seed)   # initial muscle state, delay lines, RNG
    step(inputs, state, params, out)     # one controller period; writes out[0:6]

``inputs`` has the layout of ``controller.io`` (IN_*), ``out`` the OUT_* layout (paper
convention torques), ``params`` comes from ``controller.params.build_params`` and
``state`` is ``np.zeros(N_STATE)`` (layout S_* below). ``step`` allocates nothing.
It must be called once per controller period params[P_DT]: delays and the noise hold
count periods (the input time is only recorded in state[S_TIME]).

Order of one period (report s.3.1.1 list, appendix A):
 1. l_mtu of the 14 muscles from the joint angles of this period;
 2. sensed MTU forces and CE lengths (from l_ce of the end of the previous period)
    and the other sensors are written into the delay lines;
 3. stance flags from the foot forces (delayed by stance_delay, GH2010's 10 ms, or
    not), double-support flags (report's lower-force rule or GH2010's latch); delayed
    signals are read (the load from the foot forces low-passed by load_tau); the
    stimulations from the rule set's rules (controller.reflexes: coman2013, gh2010),
    unless state[S_OPEN_LOOP] is set (then the caller's state[S_STIM_RAW:] are kept);
    with swing-leg placement on (ControllerConfig.place_gain/place_damp > 0), the
    swing legs' HFL and GLU get its hip demand (_placement);
 4. noise S <- S (1 + n), n uniform in [-noise_amp, noise_amp], one value per muscle
    held for noise_hold s (report s.3.1.2; on the muscles of noise_muscles only, all of
    them by default), then S clipped to [0.01, 1];
 5. n_lower sub-steps (HG_main_lower_step, report: 20 x 0.05 ms) of every muscle:
    explicit Euler on l_ce with the activation of the start of the sub-step, then the
    exact first-order update of the activation. Joint angles (hence l_mtu) and
    stimulations are held over the period (zero-order hold, as [M]);
 6. joint torques from the MTU forces of the last sub-step, plus the joint soft-limit
    torque low-pass filtered (report s.3.1.1: the raw limit torque varies too fast for
    the CoMan torque loop; tau_f = 50 ms from [M]); optional saturation.
"""
from __future__ import annotations

import math

from .jit import jit as _jit  # the controller's njit options (controller.jit)
import numpy as np

from .layout import Offsets
from .io import (IN_TIME, IN_Q, IN_QD, IN_GRF, IN_GRF_R, IN_GRF_L, IN_THETA, IN_DTHETA,
                 N_IN, N_OUT, ControllerInputs, ControllerOutputs)
from .params import (P_DT, P_N_LOWER, P_TAU_ACT, P_DELAY_L, P_DELAY_M, P_DELAY_S,
                     P_F_STANCE, P_THETA_OFFSET, P_THETA_REF, P_NOISE_AMP, P_NOISE_HOLD,
                     P_NOISE_MASK,
                     P_SOFT_C, P_SOFT_OMEGA, P_SOFT_TAU, P_ANK_LOW, P_ANK_UP, P_KNEE_LOW,
                     P_KNEE_UP, P_HIP_LOW, P_HIP_UP, P_TORQUE_LIMIT, P_PHI_KNEE_OFF,
                     P_MUSCLE, N_MD, MD_FMAX, MD_LOPT, MD_LSLACK, MD_VMAX, N_MUSCLES,
                     N_MUSCLES_LEG, SOL, TA, GAS, VAS, HAM, GLU, HFL, build_params,
                     P_RULES, RULES_GH2010, P_DS_RULE, DS_LATCHED, DS_LATCHED_START, P_LOAD_TAU,
                     P_STANCE_DELAY, P_LMTU_INTERP, P_PLACE_GAIN, P_PLACE_DAMP,
                     P_LEG_LENGTH)
from .muscles import (ACT_MIN, f_se, fused_euler, activation_step, clip_stim,
                      equilibrium_l_ce)
from .geometry import leg_lengths, leg_torques
from .reflexes import (N_DELAY_BUF, N_DSIG, N_DSIG_LEG, D_F_SOL, D_F_GAS, D_L_TA, D_F_VAS,
                       D_PHIK, D_DPHIK, D_F_HAM, D_F_GLU, D_L_HFL, D_L_HAM, D_GRF, D_THETA,
                       D_DTHETA, D_STANCE, delay_push, delay_read, delay_fill,
                       double_support_latched, double_support_latched_start,
                       double_support_lower_force,
                       knee_overextension, leg_stimulation, leg_stimulation_gh2010,
                       leg_axis, hip_over_ankle, placement_drive, pos)

# ---- state layout -------------------------------------------------------------------
STATE = Offsets("controller state")
S_K = STATE.block("k", 1, "number of completed periods since reset")
S_TIME = STATE.block("time", 1, "input time of the last period [s]")
S_RNG = STATE.block("rng", 1, "xorshift32 state (integer in [1, 2^32), exact in float64)")
# Blocks used by the vectorised muscle loop have N_LANES = 16 slots: 14 muscles and 2
# inert padding lanes (see lower_steps).
N_LANES = 16
S_L_CE = STATE.block("l_ce", N_LANES, "CE lengths [m], index leg*7 + muscle")
S_ACT = STATE.block("act", N_LANES, "activations [-]")
S_STIM = STATE.block("stim", N_LANES, "applied stimulations (after noise, clipped) [-]")
S_STIM_RAW = STATE.block("stim_raw", N_MUSCLES, "reflex output before noise and clip [-]")
S_NOISE = STATE.block("noise", N_MUSCLES, "held relative noise per muscle [-]")
S_F_SENSE = STATE.block("f_sense", N_MUSCLES, "MTU forces at the start of the period "
                        "(sensed) [N]")
S_F_MTU = STATE.block("f_mtu", N_MUSCLES, "MTU forces at the end of the period (torques) [N]")
S_L_MTU = STATE.block("l_mtu", N_LANES, "MTU lengths of this period [m]")
S_STANCE = STATE.block("stance", 2, "stance flag per leg (0/1)")
S_DS = STATE.block("ds", 2, "finishing-stance-in-double-support flag per leg")
S_LEAN_TO = STATE.block("lean_to", 2, "held take-off theta - theta_ref per leg [rad]")
S_TAU_MUS = STATE.block("tau_mus", N_OUT, "muscle torques, OUT layout [N m]")
S_TAU_SOFT = STATE.block("tau_soft", N_OUT, "raw soft-limit torques [N m]")
S_TAU_SOFT_F = STATE.block("tau_soft_f", N_OUT, "filtered soft-limit torques [N m]")
S_INV_LOPT = STATE.block("inv_lopt", N_LANES, "scratch: 1/l_opt per muscle [1/m]")
S_INV_LSLACK = STATE.block("inv_lslack", N_LANES, "scratch: 1/l_slack [1/m]")
S_VL = STATE.block("vl", N_LANES, "scratch: v_max l_opt [m/s]")
S_N_MUS = STATE.block("n_mus", 1, "number of lanes (16), written by reset (see lower_steps)")
S_GRF_F = STATE.block("grf_f", 2, "load signal per leg: foot force low-passed by load_tau [N]")
S_DL_MTU = STATE.block("dl_mtu", N_LANES, "l_mtu rate over the sub-steps (lmtu_interp) [m/s]")
# 0 (after reset): stimulations from the reflex rules; 1: the reflex rules are skipped
# and the raw stimulations state[S_STIM_RAW + i] set by the caller are applied (muscles
# running without reflexes: the report's Hill-muscle tests, s.7.1, and the start of the
# walk-initiation test before "we start Hartmut Geyer's muscle-reflex model", s.7.2.1)
S_PLACE = STATE.block("place", 2, "swing-leg placement: hip ahead of the stance ankle d [m] "
                      "and its forward speed v [m/s], from the last single support")
S_OPEN_LOOP = STATE.block("open_loop", 1, "0: reflex rules; 1: caller's raw stimulations")
S_DELAY = STATE.block("delay", N_DSIG * N_DELAY_BUF, "delay lines: N_DSIG x N_DELAY_BUF")
N_STATE = STATE.size

_U32 = 4294967296  # 2^32


# ---- deterministic RNG (identical in Python and numba) --------------------------------
@_jit
def xorshift32(x):
    """Marsaglia xorshift32 on an int in [1, 2^32); returns the next state."""
    x ^= (x << 13) & 0xFFFFFFFF
    x ^= x >> 17
    x ^= (x << 5) & 0xFFFFFFFF
    return x


@_jit
def rng_seed(seed):
    """Non-zero 32-bit state from any integer seed (Knuth multiplicative hash)."""
    x = ((seed % _U32) * 2654435761 + 0x9E3779B9) % _U32
    if x == 0:
        x = 1
    for _ in range(4):
        x = xorshift32(x)
    return x


@_jit
def rng_uniform(state):
    """Next uniform number in (-1, 1) from the RNG stored in state[S_RNG]."""
    x = xorshift32(int(state[S_RNG]))
    state[S_RNG] = float(x)
    return 2.0 * (x / _U32) - 1.0


# ---- helpers --------------------------------------------------------------------------
@_jit
def delay_samples(delay, dt):
    """Delay in whole controller periods (rounded)."""
    return int(delay / dt + 0.5)


@_jit
def soft_limit_torque(phi, dphi, low, up, c, omega):
    """Geyer's joint soft limit [GM; SLX/NMC 'Joint Limits'] in paper convention [N m].

    Beyond the upper limit: -c (phi - up)(1 + dphi/omega) while dphi > -omega; beyond
    the lower limit: -c (phi - low)(1 - dphi/omega) while dphi < omega; 0 inside.
    It never pulls the joint back into the limit.
    """
    if phi > up:
        if dphi > -omega:
            return -c * (phi - up) * (1.0 + dphi / omega)
        return 0.0
    if phi < low:
        if dphi < omega:
            return -c * (phi - low) * (1.0 - dphi / omega)
        return 0.0
    return 0.0


@_jit
def _lengths(inputs, state, params):
    for leg in range(2):
        j = IN_Q + 3 * leg
        leg_lengths(inputs[j], inputs[j + 1], inputs[j + 2], params, state,
                    S_L_MTU + N_MUSCLES_LEG * leg)


@_jit
def _length_rates(inputs, state, params, dt):
    """l_mtu rates [m/s] into state[S_DL_MTU] when lmtu_interp is on: the lengths at the
    angles extrapolated by one period with the joint rates, minus the current ones, over
    dt. The muscle sub-steps then move l_mtu linearly instead of holding it. Off: 0."""
    on = params[P_LMTU_INTERP] > 0.0
    for leg in range(2):
        o = S_DL_MTU + N_MUSCLES_LEG * leg
        if on:
            j = IN_Q + 3 * leg
            jd = IN_QD + 3 * leg
            leg_lengths(inputs[j] + dt * inputs[jd], inputs[j + 1] + dt * inputs[jd + 1],
                        inputs[j + 2] + dt * inputs[jd + 2], params, state, o)
            for m in range(N_MUSCLES_LEG):
                i = N_MUSCLES_LEG * leg + m
                state[o + m] = (state[o + m] - state[S_L_MTU + i]) / dt
        else:
            for m in range(N_MUSCLES_LEG):
                state[o + m] = 0.0


@_jit
def _sense(state, params):
    """MTU forces from l_mtu and the current l_ce -> state[S_F_SENSE]."""
    for i in range(N_MUSCLES):
        b = P_MUSCLE + N_MD * (i % N_MUSCLES_LEG)
        state[S_F_SENSE + i] = params[b + MD_FMAX] * f_se(
            state[S_L_MTU + i] - state[S_L_CE + i], params[b + MD_LSLACK])


@_jit
def _write_delays(inputs, state, params, k, fill):
    """Current sensor values into the delay lines (period k), or into all slots."""
    for leg in range(2):
        o = N_MUSCLES_LEG * leg
        q = IN_Q + 3 * leg
        for d in range(N_DSIG_LEG):
            if d == D_F_SOL or d == D_F_GAS or d == D_F_VAS or d == D_F_HAM or d == D_F_GLU:
                if d == D_F_SOL:
                    m = SOL
                elif d == D_F_GAS:
                    m = GAS
                elif d == D_F_VAS:
                    m = VAS
                elif d == D_F_HAM:
                    m = HAM
                else:
                    m = GLU
                v = state[S_F_SENSE + o + m] / params[P_MUSCLE + N_MD * m + MD_FMAX]
            elif d == D_L_TA or d == D_L_HFL or d == D_L_HAM:
                if d == D_L_TA:
                    m = TA
                elif d == D_L_HFL:
                    m = HFL
                else:
                    m = HAM
                v = state[S_L_CE + o + m] / params[P_MUSCLE + N_MD * m + MD_LOPT]
            elif d == D_PHIK:
                v = inputs[q + 1]
            elif d == D_DPHIK:
                v = inputs[IN_QD + 3 * leg + 1]
            elif d == D_GRF:
                v = state[S_GRF_F + leg]
            else:  # D_STANCE: written by _stance_flags
                continue
            sig = d + N_DSIG_LEG * leg
            if fill:
                delay_fill(state, S_DELAY, sig, v)
            else:
                delay_push(state, S_DELAY, sig, k, v)
    th = inputs[IN_THETA] + params[P_THETA_OFFSET]
    if fill:
        delay_fill(state, S_DELAY, D_THETA, th)
        delay_fill(state, S_DELAY, D_DTHETA, inputs[IN_DTHETA])
    else:
        delay_push(state, S_DELAY, D_THETA, k, th)
        delay_push(state, S_DELAY, D_DTHETA, k, inputs[IN_DTHETA])


@_jit
def hg_main_lower_step(state, h, alpha):
    """One muscle sub-step of all lanes (appendix A's HG_main_lower_step): explicit
    Euler on l_ce with the activation at the start of the sub-step, then the exact
    activation update; l_mtu and S held (zero-order hold over the period)."""
    n_mus = int(state[S_N_MUS])
    for i in range(n_mus):
        state[S_L_MTU + i] += state[S_DL_MTU + i] * h
        a = state[S_ACT + i]
        state[S_L_CE + i] = fused_euler(state[S_L_CE + i], state[S_L_MTU + i], a,
                                        state[S_INV_LOPT + i], state[S_INV_LSLACK + i],
                                        state[S_VL + i], h)
        state[S_ACT + i] = activation_step(a, state[S_STIM + i], alpha)


@_jit
def lower_steps(state, n_lower, h, alpha):
    """n_lower calls of hg_main_lower_step.

    Performance notes (measured, numba 0.68 / LLVM): the loop over muscles is
    vectorised by LLVM only when (a) its trip count is not a compile-time constant
    below 16 (hence n_mus read from the state), (b) divisions do not raise
    (error_model='numpy'), and (c) it is a separate function called inside this outer
    loop (written inline, the same loop stays scalar). 16 lanes = 14 muscles + 2 inert
    padding lanes (v_max = 0) avoid a scalar remainder.
    """
    for _ in range(n_lower):
        hg_main_lower_step(state, h, alpha)


@_jit
def _filter_load(inputs, state, params, dt):
    """Low-pass the foot forces into state[S_GRF_F] (GH2010 [NMC]: 20 ms before the
    short delay); load_tau = 0 passes them through."""
    tau = params[P_LOAD_TAU]
    for leg in range(2):
        f = inputs[IN_GRF + leg]
        if tau > 0.0:
            g = state[S_GRF_F + leg]
            f = g + (f - g) * (1.0 - math.exp(-dt / tau))
        state[S_GRF_F + leg] = f


@_jit
def _stance_flags(inputs, state, params, k, dt):
    """Stance and double-support flags of this period into state[S_STANCE], S_DS.

    Stance: foot force above f_stance, delayed by stance_delay (GH2010 [NMC]: 10 ms;
    0: undelayed, the report). Double support (both flags set): ``ds_rule`` selects the
    report's lower-force rule, GH2010's latched trailing-leg flag, or the latched flag
    with the report's start rule (DS_RULES)."""
    f_st = params[P_F_STANCE]
    n = delay_samples(params[P_STANCE_DELAY], dt)
    prev_r = state[S_STANCE]
    prev_l = state[S_STANCE + 1]
    for leg in range(2):
        raw = 1.0 if inputs[IN_GRF + leg] > f_st else 0.0
        sig = D_STANCE + N_DSIG_LEG * leg
        delay_push(state, S_DELAY, sig, k, raw)
        state[S_STANCE + leg] = delay_read(state, S_DELAY, sig, k, n)
    st_r = state[S_STANCE]
    st_l = state[S_STANCE + 1]
    rule = int(params[P_DS_RULE])
    if rule == DS_LATCHED:
        ds_r, ds_l = double_support_latched(st_r, st_l, prev_r, prev_l,
                                            state[S_DS], state[S_DS + 1])
    elif rule == DS_LATCHED_START:
        ds_r, ds_l = double_support_latched_start(st_r, st_l, prev_r, prev_l,
                                                  state[S_DS], state[S_DS + 1],
                                                  inputs[IN_GRF_R], inputs[IN_GRF_L])
    else:
        ds_r, ds_l = double_support_lower_force(st_r, st_l, inputs[IN_GRF_R],
                                                inputs[IN_GRF_L])
    state[S_DS] = ds_r
    state[S_DS + 1] = ds_l


@_jit
def _leg_axis(inputs, params, leg):
    """leg_axis of one leg from this period's (undelayed) inputs."""
    j = IN_Q + 3 * leg
    jd = IN_QD + 3 * leg
    return leg_axis(inputs[IN_THETA], inputs[IN_DTHETA], inputs[j], inputs[j + 1],
                    inputs[jd], inputs[jd + 1], params[P_LEG_LENGTH])


@_jit
def _placement(inputs, state, params):
    """Swing-leg placement (ControllerConfig.place_*; Song & Geyer 2015): in single
    support, d and v from the stance leg into state[S_PLACE] (held through double
    support and flight); then the hip demand u of each swing leg toward its target angle
    is added to the raw stimulations, [u]+ to HFL and [-u]+ to GLU. Undelayed signals:
    joint encoders and the IMU, as a robot's swing controller reads them."""
    st_r = state[S_STANCE]
    st_l = state[S_STANCE + 1]
    if (st_r > 0.0) != (st_l > 0.0):
        a, da, ln, dln = _leg_axis(inputs, params, 0 if st_r > 0.0 else 1)
        d, v = hip_over_ankle(a, da, ln, dln)
        state[S_PLACE] = d
        state[S_PLACE + 1] = v
    for leg in range(2):
        if state[S_STANCE + leg] > 0.0:
            continue
        a, da, _, _ = _leg_axis(inputs, params, leg)
        u = placement_drive(a, da, state[S_PLACE], state[S_PLACE + 1], params)
        o = S_STIM_RAW + N_MUSCLES_LEG * leg
        state[o + HFL] += pos(u)
        state[o + GLU] += pos(-u)


# ---- reset and step ---------------------------------------------------------------------
@_jit
def reset(inputs, state, params, seed):
    """Initialise ``state`` for the posture in ``inputs``.

    l_ce: isometric equilibrium at the minimal activation 0.01 (muscles at rest, as the
    report starts its muscles, s.7.1.1); activations and stimulations 0.01; delay lines
    filled with the current sensor values (so no start-up step arrives through them);
    soft-limit filter at 0; noise RNG seeded with ``seed`` (int).
    """
    for i in range(N_STATE):
        state[i] = 0.0
    state[S_TIME] = inputs[IN_TIME]
    state[S_RNG] = float(rng_seed(seed))
    state[S_N_MUS] = N_LANES
    for i in range(N_MUSCLES, N_LANES):  # inert padding lanes
        state[S_L_CE + i] = 1.0
        state[S_L_MTU + i] = 2.0
        state[S_ACT + i] = ACT_MIN
        state[S_STIM + i] = ACT_MIN
        state[S_INV_LOPT + i] = 1.0
        state[S_INV_LSLACK + i] = 1.0
        state[S_VL + i] = 0.0
    _lengths(inputs, state, params)
    for i in range(N_MUSCLES):
        b = P_MUSCLE + N_MD * (i % N_MUSCLES_LEG)
        state[S_L_CE + i] = equilibrium_l_ce(state[S_L_MTU + i], ACT_MIN,
                                             params[b + MD_LOPT], params[b + MD_LSLACK])
        state[S_ACT + i] = ACT_MIN
        state[S_STIM + i] = ACT_MIN
        state[S_STIM_RAW + i] = ACT_MIN
    _sense(state, params)
    for i in range(N_MUSCLES):
        state[S_F_MTU + i] = state[S_F_SENSE + i]
    for leg in range(2):
        state[S_GRF_F + leg] = inputs[IN_GRF + leg]
        st = 1.0 if inputs[IN_GRF + leg] > params[P_F_STANCE] else 0.0
        delay_fill(state, S_DELAY, D_STANCE + N_DSIG_LEG * leg, st)
        state[S_STANCE + leg] = st
    _write_delays(inputs, state, params, 0, True)
    th = inputs[IN_THETA] + params[P_THETA_OFFSET]
    state[S_LEAN_TO] = th - params[P_THETA_REF]
    state[S_LEAN_TO + 1] = th - params[P_THETA_REF]


@_jit
def step(inputs, state, params, out):
    """One controller period. Reads inputs (N_IN), updates state (N_STATE), writes the
    six torque references (paper convention) into out (N_OUT). No allocation."""
    p = params
    k = int(state[S_K])
    dt = p[P_DT]
    n_lower = int(p[P_N_LOWER])
    h = dt / n_lower
    state[S_TIME] = inputs[IN_TIME]

    # 1-2. lengths (and their rates), sensed forces, load filter, delay lines
    _lengths(inputs, state, p)
    _length_rates(inputs, state, p, dt)
    _sense(state, p)
    _filter_load(inputs, state, p, dt)
    _write_delays(inputs, state, p, k, False)

    # 3. phases and reflexes
    _stance_flags(inputs, state, p, k, dt)
    gh2010 = int(p[P_RULES]) == RULES_GH2010
    nL = delay_samples(p[P_DELAY_L], dt)
    nM = delay_samples(p[P_DELAY_M], dt)
    nS = delay_samples(p[P_DELAY_S], dt)
    theta_d = delay_read(state, S_DELAY, D_THETA, k, nS)
    dtheta_d = delay_read(state, S_DELAY, D_DTHETA, k, nS)
    for leg in range(2):
        o = N_MUSCLES_LEG * leg
        b = N_DSIG_LEG * leg
        bc = N_DSIG_LEG * (1 - leg)
        stance = state[S_STANCE + leg]
        if stance > 0.0:
            state[S_LEAN_TO + leg] = theta_d - p[P_THETA_REF]
        if state[S_OPEN_LOOP] != 0.0:
            continue
        dphik = knee_overextension(delay_read(state, S_DELAY, b + D_PHIK, k, nM),
                                   delay_read(state, S_DELAY, b + D_DPHIK, k, nM),
                                   p[P_PHI_KNEE_OFF])
        f_sol = delay_read(state, S_DELAY, b + D_F_SOL, k, nL)
        f_gas = delay_read(state, S_DELAY, b + D_F_GAS, k, nL)
        l_ta = delay_read(state, S_DELAY, b + D_L_TA, k, nL)
        f_vas = delay_read(state, S_DELAY, b + D_F_VAS, k, nM)
        f_ham = delay_read(state, S_DELAY, b + D_F_HAM, k, nS)
        f_glu = delay_read(state, S_DELAY, b + D_F_GLU, k, nS)
        l_hfl = delay_read(state, S_DELAY, b + D_L_HFL, k, nS)
        l_ham = delay_read(state, S_DELAY, b + D_L_HAM, k, nS)
        grf_i = delay_read(state, S_DELAY, b + D_GRF, k, nS)
        grf_c = delay_read(state, S_DELAY, bc + D_GRF, k, nS)
        ds = state[S_DS + leg]
        lean = state[S_LEAN_TO + leg]
        if gh2010:
            s = leg_stimulation_gh2010(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham,
                                       f_glu, l_hfl, l_ham, grf_i, grf_c, theta_d, dtheta_d,
                                       lean, p)
        else:
            s = leg_stimulation(stance, ds, f_sol, f_gas, l_ta, f_vas, dphik, f_ham, f_glu,
                                l_hfl, l_ham, grf_i, grf_c, theta_d, dtheta_d, lean, p)
        state[S_STIM_RAW + o + SOL] = s[0]
        state[S_STIM_RAW + o + TA] = s[1]
        state[S_STIM_RAW + o + GAS] = s[2]
        state[S_STIM_RAW + o + VAS] = s[3]
        state[S_STIM_RAW + o + HAM] = s[4]
        state[S_STIM_RAW + o + GLU] = s[5]
        state[S_STIM_RAW + o + HFL] = s[6]
    if state[S_OPEN_LOOP] == 0.0 and (p[P_PLACE_GAIN] > 0.0 or p[P_PLACE_DAMP] > 0.0):
        _placement(inputs, state, p)

    # 4. noise, held for noise_hold, then clip
    amp = p[P_NOISE_AMP]
    if amp > 0.0:
        n_hold = delay_samples(p[P_NOISE_HOLD], dt)
        if n_hold < 1:
            n_hold = 1
        if k % n_hold == 0:
            for i in range(N_MUSCLES):
                state[S_NOISE + i] = amp * rng_uniform(state)
    else:
        for i in range(N_MUSCLES):
            state[S_NOISE + i] = 0.0
    mask = int(p[P_NOISE_MASK])
    for i in range(N_MUSCLES):
        # noise_muscles: a muscle left out gets none (x 0.0); the others x 1.0, exactly
        on = 1.0 if (mask >> (i % N_MUSCLES_LEG)) & 1 else 0.0
        state[S_STIM + i] = clip_stim(state[S_STIM_RAW + i]
                                      * (1.0 + state[S_NOISE + i] * on))

    # 5. lower steps. Muscles are independent within a period (S held; l_mtu held, or
    # moved with the joint rates under lmtu_interp), and
    # the muscle loop is innermost so the 14 Euler chains overlap (and vectorise).
    alpha = 1.0 - math.exp(-h / p[P_TAU_ACT])
    for i in range(N_MUSCLES):
        b = P_MUSCLE + N_MD * (i % N_MUSCLES_LEG)
        state[S_INV_LOPT + i] = 1.0 / p[b + MD_LOPT]
        state[S_INV_LSLACK + i] = 1.0 / p[b + MD_LSLACK]
        state[S_VL + i] = p[b + MD_VMAX] * p[b + MD_LOPT]
    lower_steps(state, n_lower, h, alpha)
    for i in range(N_MUSCLES):
        b = P_MUSCLE + N_MD * (i % N_MUSCLES_LEG)
        state[S_F_MTU + i] = p[b + MD_FMAX] * f_se(state[S_L_MTU + i] - state[S_L_CE + i],
                                                   p[b + MD_LSLACK])

    # 6. torques, soft limits, filter, saturation
    c = p[P_SOFT_C]
    om = p[P_SOFT_OMEGA]
    beta = 1.0 - math.exp(-dt / p[P_SOFT_TAU])
    lim = p[P_TORQUE_LIMIT]
    for leg in range(2):
        q = IN_Q + 3 * leg
        qd = IN_QD + 3 * leg
        th, tk, ta = leg_torques(inputs[q], inputs[q + 1], inputs[q + 2], state,
                                 S_F_MTU + N_MUSCLES_LEG * leg, p)
        j = 3 * leg
        state[S_TAU_MUS + j] = th
        state[S_TAU_MUS + j + 1] = tk
        state[S_TAU_MUS + j + 2] = ta
        state[S_TAU_SOFT + j] = soft_limit_torque(inputs[q], inputs[qd], p[P_HIP_LOW],
                                                  p[P_HIP_UP], c, om)
        state[S_TAU_SOFT + j + 1] = soft_limit_torque(inputs[q + 1], inputs[qd + 1],
                                                      p[P_KNEE_LOW], p[P_KNEE_UP], c, om)
        state[S_TAU_SOFT + j + 2] = soft_limit_torque(inputs[q + 2], inputs[qd + 2],
                                                      p[P_ANK_LOW], p[P_ANK_UP], c, om)
    for j in range(N_OUT):
        f = state[S_TAU_SOFT_F + j]
        f += (state[S_TAU_SOFT + j] - f) * beta
        state[S_TAU_SOFT_F + j] = f
        tau = state[S_TAU_MUS + j] + f
        if lim > 0.0:
            if tau > lim:
                tau = lim
            elif tau < -lim:
                tau = -lim
        out[j] = tau
    state[S_K] = k + 1


@_jit
def set_open_loop(state, stim):
    """Skip the reflex rules from the next period on and apply the raw stimulations
    ``stim`` (N_MUSCLES, index leg*7 + muscle; noise and the [0.01, 1] clip still
    apply). See S_OPEN_LOOP."""
    state[S_OPEN_LOOP] = 1.0
    for i in range(N_MUSCLES):
        state[S_STIM_RAW + i] = stim[i]


@_jit
def set_reflexes(state):
    """Stimulations from the reflex rules again from the next period on."""
    state[S_OPEN_LOOP] = 0.0


@_jit
def run(inputs_seq, state, params, out_seq):
    """Step through a (n, N_IN) input history, writing (n, N_OUT) torques; for tests
    and batch use. Does not reset."""
    for t in range(inputs_seq.shape[0]):
        step(inputs_seq[t], state, params, out_seq[t])


def new_state() -> np.ndarray:
    return np.zeros(N_STATE)


# ---- friendly Python wrapper -------------------------------------------------------------
class Controller:
    """Python wrapper around the compiled ``reset``/``step``.

    >>> c = Controller()                      # Table 5.2 parameters, CoMan scaling
    >>> c.reset(ControllerInputs(grf_r=139., grf_l=139.))
    >>> tau = c.step(ControllerInputs(time=1e-3, grf_r=139., grf_l=139.))
    """

    def __init__(self, reflex: dict | None = None, config=None, seed: int = 0):
        self.params = build_params(reflex, config)
        self.state = new_state()
        self.seed = int(seed)
        self._in = np.zeros(N_IN)
        self._out = np.zeros(N_OUT)

    def _inputs(self, inputs) -> np.ndarray:
        if isinstance(inputs, ControllerInputs):
            return inputs.to_array(self._in)
        a = np.asarray(inputs, dtype=np.float64)
        if a.shape != (N_IN,):
            raise ValueError(f"inputs must have shape ({N_IN},), got {a.shape}")
        return a

    def reset(self, inputs, seed: int | None = None) -> None:
        if seed is not None:
            self.seed = int(seed)
        reset(self._inputs(inputs), self.state, self.params, self.seed)

    def step(self, inputs) -> ControllerOutputs:
        step(self._inputs(inputs), self.state, self.params, self._out)
        return ControllerOutputs.from_array(self._out)

    # views of the state
    @property
    def l_ce(self):
        return self.state[S_L_CE:S_L_CE + N_MUSCLES].reshape(2, N_MUSCLES_LEG)

    @property
    def act(self):
        return self.state[S_ACT:S_ACT + N_MUSCLES].reshape(2, N_MUSCLES_LEG)

    @property
    def stim(self):
        return self.state[S_STIM:S_STIM + N_MUSCLES].reshape(2, N_MUSCLES_LEG)

    @property
    def f_mtu(self):
        return self.state[S_F_MTU:S_F_MTU + N_MUSCLES].reshape(2, N_MUSCLES_LEG)

    @property
    def stance(self):
        return self.state[S_STANCE:S_STANCE + 2]

    @property
    def ds(self):
        return self.state[S_DS:S_DS + 2]
