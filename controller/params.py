"""Parameters of the Hill-Geyer controller.

Three groups of numbers live here:

1. The 27 optimised reflex parameters of the report (Table 3.1 layout), with the
   report's search bounds and its optimised values (Table 5.2) as the default set.
   They are exchanged as a flat ``{name: value}`` dict, saved/loaded as JSON with
   strict validation.
2. Non-optimised controller settings (:class:`ControllerConfig`): controller period,
   number of muscle sub-steps, neural delays, stance threshold, soft limits, noise,
   virtual-trunk offset, torque saturation, scaling ratios.
3. Muscle and geometry data of Geyer's 80 kg model, and the dynamic scaling to the
   CoMan (length ratio 0.427, mass ratio 0.354, report section 6.1).

:func:`build_params` turns (1)+(2)+(3) into the flat float64 ``params`` array read
by the compiled controller; its index layout is given by the ``P_*`` constants.

Sources (keys of the project's Geyer spec notes): [GM] Geyer's 2006 mechanics
init script, [GC] Geyer's control init, [SLX] the GH2010 Simulink model, [CO] the
C++ CoMan muscle layer; "report" is the 2013 CoMan report (seed 000).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, fields, asdict
from pathlib import Path

import numpy as np

# --------------------------------------------------------------------------------------
# Muscles and legs
# --------------------------------------------------------------------------------------
MUSCLE_NAMES = ("SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL")
HIP_MUSCLES = ("HAM", "GLU", "HFL")   # ControllerConfig.hip_strength scales their F_max
ANKLE_MUSCLES = ("SOL", "TA", "GAS")  # ControllerConfig.ankle_strength scales their F_max
SOL, TA, GAS, VAS, HAM, GLU, HFL = range(7)
N_MUSCLES_LEG = 7
N_LEGS = 2
N_MUSCLES = N_LEGS * N_MUSCLES_LEG  # 14, index = leg * 7 + muscle (leg 0 right, 1 left)
LEG_R, LEG_L = 0, 1

# Geyer's 80 kg muscle table [GM] (= [TH] = [CO] before scaling), geyer_reflex.md s.2.
# columns: F_max [N], l_opt [m], l_slack [m], v_max [l_opt/s]
MUSCLE_DATA_80KG = np.array(
    [
        [4000.0, 0.04, 0.26, 6.0],   # SOL
        [800.0, 0.06, 0.24, 12.0],   # TA
        [1500.0, 0.05, 0.40, 12.0],  # GAS
        [6000.0, 0.08, 0.23, 12.0],  # VAS
        [3000.0, 0.10, 0.31, 12.0],  # HAM
        [1500.0, 0.11, 0.13, 12.0],  # GLU
        [2000.0, 0.11, 0.10, 12.0],  # HFL
    ]
)
MD_FMAX, MD_LOPT, MD_LSLACK, MD_VMAX = range(4)
N_MD = 4

# Muscle-joint pairs (geometry), geyer_reflex.md s.3 [GM]. Joint: 0 hip, 1 knee, 2 ankle.
JOINT_HIP, JOINT_KNEE, JOINT_ANKLE = 0, 1, 2
PAIR_NAMES = ("SOL@ankle", "TA@ankle", "GAS@ankle", "GAS@knee", "VAS@knee",
              "HAM@knee", "HAM@hip", "GLU@hip", "HFL@hip")
N_PAIRS = 9
PAIR_MUSCLE = np.array([SOL, TA, GAS, GAS, VAS, HAM, HAM, GLU, HFL], dtype=np.int64)
PAIR_JOINT = np.array([JOINT_ANKLE, JOINT_ANKLE, JOINT_ANKLE, JOINT_KNEE, JOINT_KNEE,
                       JOINT_KNEE, JOINT_HIP, JOINT_HIP, JOINT_HIP], dtype=np.int64)
# s = -1 extensor at that joint, +1 flexor (length grows when the paper angle grows).
PAIR_SIGN = np.array([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0])
_D = math.pi / 180.0
# columns: r0 [m], phi_max [rad] (unused at the hip: constant arm), phi_ref [rad], rho [-]
GEOMETRY_80KG = np.array(
    [
        [0.05, 110 * _D, 80 * _D, 0.5],   # SOL@ankle
        [0.04, 80 * _D, 110 * _D, 0.7],   # TA@ankle
        [0.05, 110 * _D, 80 * _D, 0.7],   # GAS@ankle
        [0.05, 140 * _D, 165 * _D, 0.7],  # GAS@knee
        [0.06, 165 * _D, 125 * _D, 0.7],  # VAS@knee
        [0.05, 180 * _D, 180 * _D, 0.7],  # HAM@knee
        [0.08, 0.0, 155 * _D, 0.7],       # HAM@hip
        [0.10, 0.0, 150 * _D, 0.5],       # GLU@hip
        [0.10, 0.0, 180 * _D, 0.5],       # HFL@hip
    ]
)
G_R0, G_PHIMAX, G_PHIREF, G_RHO = range(4)
N_G = 4

# --------------------------------------------------------------------------------------
# The 27 reflex parameters: report Table 3.1 (layout) and Table 5.2 (values, bounds)
# --------------------------------------------------------------------------------------
# name: (Table 5.2 value, min, max)
_TABLE_5_2 = (
    ("S0_SOL", 0.0133, 0.01, 0.02),
    ("S0_TA", 0.0129, 0.01, 0.02),
    ("S0_GAS", 0.0145, 0.01, 0.02),
    ("S0_VAS", 0.2692, 0.03, 0.95),
    ("S0_HAM", 0.0299, 0.01, 0.5),
    ("S0_GLU", 0.0408, 0.01, 0.5),
    ("S0_HFL", 0.4058, 0.01, 0.5),
    ("G_SOL", 0.7345, 0.7, 3.0),
    ("G_TA", 2.1304, 0.4, 4.0),
    ("G_SOL_TA", 0.0608, 0.0, 0.6),
    ("G_GAS", 0.6655, 0.0, 2.0),
    ("G_VAS", 1.9257, 0.6, 15.0),
    ("G_HAM", 0.6357, 0.0, 0.9),
    ("G_GLU", 0.3454, 0.0, 0.7),
    ("G_HFL", 0.6969, 0.1, 4.0),
    ("G_HAM_HFL", 85.8509, 0.0, 150.0),
    ("l_off_TA", 0.5227, 0.5, 0.95),
    ("phi_knee_off", 2.8271, 2.5, 3.14),  # rad, absolute Geyer knee angle (162 deg)
    ("l_off_HFL", 0.4414, 0.0, 0.8),
    ("l_off_HAM", 1.7233, 0.75, 2.0),
    ("k_phi", 1.5097, 0.0, 5.0),          # 1/rad
    ("k_bw", 2.5897, 0.05, 6.0),          # per body weight
    ("k_p", 5.4631, 1.4, 24.0),           # 1/rad
    ("k_d", 0.6500, 0.05, 1.0),           # s/rad
    ("k_lean", 2.6112, 0.5, 6.5),         # 1/rad
    ("delta_S", 0.8862, 0.1, 1.4),
    ("theta_ref", 0.0492, 0.017, 0.11),   # rad
)
# Geyer & Herr 2010's own rule set (controller.reflexes.leg_stimulation_gh2010). The
# vector has the same 27 slots as Table 3.1; only slot 21 differs in meaning: k_bw
# (report) there, the balance pre-stimulation S0_BAL (inside the load gate) here.
# Values: Geyer's 2006 control file [GC] (nms_model_ControlInit.m, "H.Geyer, 5 October
# 2006"), the working set of the published 80 kg model; where Geijtenbeek's GH2010 port
# [SC] differs, its value is given in the comment. [GC] is chosen because it is the set
# that produced walking with exactly this mechanics file and initial state (issue 9's
# "published numbers, no tuning"); docs/validation.md measures both.
# Bounds: [SC]'s authored ranges (the only published ones, spec s.4.4), restricted to
# >= 0 for gains, pre-stimulations and delta_S because the signs are structural in our
# rules; phi_knee_off as an absolute knee angle within 1 rad of straight ([SC]: -1..0
# rad of flexion).
_GH2010 = (
    ("S0_SOL", 0.01, 0.0, 1.0),      # [GC] PreStimSOL
    ("S0_TA", 0.01, 0.0, 1.0),       # [GC] PreStimTA
    ("S0_GAS", 0.01, 0.0, 1.0),      # [GC] PreStimGAS
    ("S0_VAS", 0.08, 0.0, 1.0),      # [GC] PreStimVAS ([SC] 0.09)
    ("S0_HAM", 0.01, 0.0, 1.0),      # [GC] PreStimHAM (swing only)
    ("S0_GLU", 0.01, 0.0, 1.0),      # [GC] PreStimGLU (swing only)
    ("S0_HFL", 0.01, 0.0, 1.0),      # [GC] PreStimHFL (swing only)
    ("G_SOL", 1.2, 0.0, 10.0),       # [GC] GainSOL x FmaxSOL
    ("G_TA", 1.1, 0.0, 10.0),        # [GC] GainTA
    ("G_SOL_TA", 0.4, 0.0, 10.0),    # [GC] GainSOLTA x FmaxSOL ([SC] 0.3)
    ("G_GAS", 1.1, 0.0, 10.0),       # [GC] GainGAS x FmaxGAS
    ("G_VAS", 1.2, 0.0, 10.0),       # [GC] GainVAS x FmaxVAS ([SC] 1.15)
    ("G_HAM", 0.65, 0.0, 10.0),      # [GC] GainHAM x FmaxHAM
    ("G_GLU", 0.5, 0.0, 10.0),       # [GC] GainGLU x FmaxGLU ([SC] 0.4)
    ("G_HFL", 0.5, 0.0, 10.0),       # [GC] GainHFL ([SC] 0.35)
    ("G_HAM_HFL", 4.0, 0.0, 10.0),   # [GC] GainHAMHFL
    ("l_off_TA", 0.72, 0.0, 2.0),    # [GC] LceOffsetTA = 1 - 0.5 w ([SC] 0.71)
    ("phi_knee_off", 170 * _D, math.pi - 1.0, math.pi),  # [GC] KneePh23Offset [rad]
    ("l_off_HFL", 0.65, 0.0, 2.0),   # [GC] LceOffsetHFL ([SC] 0.60)
    ("l_off_HAM", 0.85, 0.0, 2.0),   # [GC] LceOffsetHAM
    ("k_phi", 2.0, 0.0, 10.0),       # [GC] GainKneOverExt [1/rad]
    ("S0_BAL", 0.05, 0.0, 1.0),      # [GC] PreStimGG (slot of k_bw)
    ("k_p", 1.0 / (30 * _D), 0.0, 10.0),  # [GC] PosGainGG [1/rad]
    ("k_d", 0.2, 0.0, 10.0),         # [GC] SpeedGainGG [s/rad] ([SC] 0.25)
    ("k_lean", 2.0 / 100 * 180 / math.pi, 0.0, 10.0),  # [GC] GainDeltaTheta [1/rad]
    ("delta_S", 0.25, 0.0, 1.0),     # [GC] K_swing
    ("theta_ref", 6 * _D, -1.0, 1.0),  # [GC] Theta0 [rad]
)


@dataclass(frozen=True)
class RuleSet:
    """The reflex parameter vector of one rule set: names (slot order), defaults, bounds."""
    name: str
    names: tuple
    defaults: dict
    bounds: dict
    description: str


def _rule_set(name, table, description):
    assert len(table) == 27
    return RuleSet(name, tuple(r[0] for r in table), {r[0]: r[1] for r in table},
                   {r[0]: (r[2], r[3]) for r in table}, description)


RULE_SETS = {
    "coman2013": _rule_set("coman2013", _TABLE_5_2,
                           "the report's rules (Table 3.1), Table 5.2 values and bounds"),
    "gh2010": _rule_set("gh2010", _GH2010,
                        "Geyer & Herr 2010's rules, Geyer's 2006 nominal values"),
}
RULES_ID = {"coman2013": 0, "gh2010": 1}
RULES_COMAN2013, RULES_GH2010 = 0, 1
#: double-support flag: "lower_force" (report s.3.2.2: the leg with the lower foot
#: force is finishing its stance) or "latched" (GH2010 [NMC FootSensor]: set on the
#: trailing leg at the contralateral touch-down, held until double support ends)
DS_RULES = {"lower_force": 0, "latched": 1, "latched_start": 2}
DS_LOWER_FORCE, DS_LATCHED, DS_LATCHED_START = 0, 1, 2

REFLEX_PARAM_NAMES = RULE_SETS["coman2013"].names
N_REFLEX = len(REFLEX_PARAM_NAMES)
assert N_REFLEX == 27
REFLEX_DEFAULTS = RULE_SETS["coman2013"].defaults
REFLEX_BOUNDS = RULE_SETS["coman2013"].bounds


def rule_set(rules: str) -> RuleSet:
    """The RuleSet named `rules` ('coman2013' or 'gh2010'); ParameterError otherwise."""
    try:
        return RULE_SETS[rules]
    except (KeyError, TypeError):
        raise ParameterError(f"unknown rule set {rules!r} (have {sorted(RULE_SETS)})") from None


def detect_rules(d: dict) -> str:
    """The rule set a {name: value} dict is written for: gh2010 when it names S0_BAL and
    not k_bw, else coman2013 (whose validation then names what is missing or unknown)."""
    if isinstance(d, dict) and "S0_BAL" in d and "k_bw" not in d:
        return "gh2010"
    return "coman2013"


(P_S0_SOL, P_S0_TA, P_S0_GAS, P_S0_VAS, P_S0_HAM, P_S0_GLU, P_S0_HFL,
 P_G_SOL, P_G_TA, P_G_SOL_TA, P_G_GAS, P_G_VAS, P_G_HAM, P_G_GLU, P_G_HFL, P_G_HAM_HFL,
 P_L_OFF_TA, P_PHI_KNEE_OFF, P_L_OFF_HFL, P_L_OFF_HAM,
 P_K_PHI, P_K_BW, P_K_P, P_K_D, P_K_LEAN,
 P_DELTA_S, P_THETA_REF) = range(27)
# S0 of muscle m is params[P_S0_SOL + m] (same order as MUSCLE_NAMES).
P_S0_BAL = P_K_BW   # gh2010 reads slot 21 as its balance pre-stimulation

# Non-optimised settings, after the 27 reflex parameters.
_CFG_NAMES = (
    "dt",             # controller period [s]
    "n_lower",        # muscle sub-steps per period [-]
    "tau_act",        # excitation-contraction time constant [s]
    "delay_long",     # [s]
    "delay_medium",   # [s]
    "delay_short",    # [s]
    "f_stance",       # foot force threshold for stance [N]
    "body_weight",    # load normaliser m*g [N]
    "k_glu",          # stance GLU factor [-]
    "theta_offset",   # virtual-trunk correction added to the measured pitch [rad]
    "noise_amp",      # relative stimulation-noise amplitude [-]
    "noise_hold",     # noise hold time [s]
    "soft_c",         # soft-limit stiffness [N m/rad]
    "soft_omega",     # soft-limit relaxation speed [rad/s]
    "soft_tau",       # soft-limit torque low-pass time constant [s]
    "ank_low", "ank_up", "knee_low", "knee_up", "hip_low", "hip_up",  # [rad]
    "torque_limit",   # |torque reference| bound [N m]; <= 0 disables
    "rules",          # RULES_ID of the rule set
    "ds_rule",        # DS_RULES of the double-support flag
    "load_tau",       # low-pass time constant of the load signal [s]; 0: unfiltered
    "stance_delay",   # delay of the stance flag [s]; 0: undelayed
    "load_offset",    # gh2010 load L = [GRF - load_offset]+ / load_norm: offset [N]
    "load_norm",      # ... and normaliser [N]
    "lmtu_interp",    # 1: l_mtu follows the joint rates over the muscle sub-steps
    "place_gain",     # swing-leg placement: gain on the leg-angle error [1/rad]; 0: off
    "place_damp",     # ... on the swing leg's angular rate [s/rad]
    "place_alpha0",   # ... target leg angle at rest [rad]
    "place_c_d",      # ... target per hip-ahead-of-stance-ankle distance [rad/m]
    "place_c_v",      # ... target per forward hip speed [rad s/m]
    "leg_length",     # thigh + shank length [m] (placement's distance and speed estimate)
    "noise_mask",     # bit m set: muscle m (MUSCLE_NAMES order) of both legs gets the noise
)
(P_DT, P_N_LOWER, P_TAU_ACT, P_DELAY_L, P_DELAY_M, P_DELAY_S, P_F_STANCE, P_BODY_WEIGHT,
 P_K_GLU, P_THETA_OFFSET, P_NOISE_AMP, P_NOISE_HOLD, P_SOFT_C, P_SOFT_OMEGA, P_SOFT_TAU,
 P_ANK_LOW, P_ANK_UP, P_KNEE_LOW, P_KNEE_UP, P_HIP_LOW, P_HIP_UP,
 P_TORQUE_LIMIT, P_RULES, P_DS_RULE, P_LOAD_TAU,
 P_STANCE_DELAY, P_LOAD_OFFSET, P_LOAD_NORM, P_LMTU_INTERP,
 P_PLACE_GAIN, P_PLACE_DAMP, P_PLACE_ALPHA0, P_PLACE_C_D, P_PLACE_C_V,
 P_LEG_LENGTH, P_NOISE_MASK) = range(N_REFLEX, N_REFLEX + len(_CFG_NAMES))
P_MUSCLE = N_REFLEX + len(_CFG_NAMES)          # muscle block: params[P_MUSCLE + 4*m + MD_*]
P_GEOM = P_MUSCLE + N_MUSCLES_LEG * N_MD        # geometry block: params[P_GEOM + 4*pair + G_*]
N_PARAMS = P_GEOM + N_PAIRS * N_G


class ParameterError(ValueError):
    """Invalid reflex parameter set (unknown, missing, non-finite or out of bounds)."""


# --------------------------------------------------------------------------------------
# Dynamic scaling (report s.6.1; derivation in geyer_reflex.md s.8)
# --------------------------------------------------------------------------------------
# Dimensions (mass, length, time exponents) of every scaled quantity.
DIMENSIONS = {
    "force": (1, 1, -2),            # F_max [N]
    "length": (0, 1, 0),            # l_opt, l_slack, r0 [m]
    "rate": (0, 0, -1),             # v_max in l_opt/s, angular speed [1/s]
    "torque_per_rad": (1, 2, -2),   # soft-limit stiffness [N m/rad]
    "time": (0, 0, 1),              # delays, tau [s]
    "acceleration": (0, 1, -2),     # gravity: must be unchanged
    "weight": (1, 1, -2),           # body weight [N]
}


def scale_factor(dim: tuple[int, int, int], lambda_L: float, lambda_M: float) -> float:
    """Factor of a quantity of dimension M^a L^b T^c under dynamic (Froude) similarity.

    g is kept, so the time ratio is lambda_T = sqrt(lambda_L) (g ~ L T^-2 unchanged).
    """
    a, b, c = dim
    lambda_T = math.sqrt(lambda_L)
    return lambda_M ** a * lambda_L ** b * lambda_T ** c


def scaled_muscle_data(lambda_L: float, lambda_M: float) -> np.ndarray:
    """Geyer's 80 kg muscle table scaled: F_max x lambda_M, lengths x lambda_L,
    v_max [l_opt/s] x 1/sqrt(lambda_L). Shape (7, 4), columns MD_*."""
    md = MUSCLE_DATA_80KG.copy()
    md[:, MD_FMAX] *= scale_factor(DIMENSIONS["force"], lambda_L, lambda_M)
    md[:, MD_LOPT] *= scale_factor(DIMENSIONS["length"], lambda_L, lambda_M)
    md[:, MD_LSLACK] *= scale_factor(DIMENSIONS["length"], lambda_L, lambda_M)
    md[:, MD_VMAX] *= scale_factor(DIMENSIONS["rate"], lambda_L, lambda_M)
    return md


def scaled_geometry(lambda_L: float, lambda_M: float) -> np.ndarray:
    """Moment arms r0 x lambda_L; angles and rho unchanged. Shape (9, 4), columns G_*."""
    g = GEOMETRY_80KG.copy()
    g[:, G_R0] *= scale_factor(DIMENSIONS["length"], lambda_L, lambda_M)
    return g


# --------------------------------------------------------------------------------------
# Non-optimised configuration
# --------------------------------------------------------------------------------------
@dataclass
class ControllerConfig:
    """Settings not optimised by the PSO. Defaults: the CoMan of the report.

    Scaling: ``lambda_L``/``lambda_M`` scale muscle data, moment arms, the soft-limit
    stiffness and the body weight. Following the report (s.6.1 lists lengths,
    velocities, maximal forces, anchor points and the soft-limit torque), times
    (delays, tau_act) are NOT scaled by default; ``scale_time=True`` applies the
    fully similar lambda_T = sqrt(lambda_L) to tau_act, delays, soft_omega, soft_tau.
    """
    lambda_L: float = 0.427   # report s.6.1: (20.1 + 22.6) cm / 100 cm
    lambda_M: float = 0.354   # report s.6.1: 28.3 kg / 80 kg
    scale_time: bool = False
    dt: float = 1e-3          # report s.3.1.1 / App. A: 1 ms controller period
    n_lower: int = 20         # report s.3.1.1: 0.05 ms muscle steps -> 20 per period
    tau_act: float = 0.01     # [GM, GC, TH, CO] 10 ms
    delay_long: float = 0.020   # [GC] 20 ms (SOL, TA, GAS)
    delay_medium: float = 0.010  # [GC] 10 ms (VAS, knee)
    delay_short: float = 0.005   # [GC] 5 ms (HAM, GLU, HFL, trunk, load)
    # [M] SwingStanceState: 20 N after the first strike (CoMan force sensors). The
    # report only says "a fixed threshold".
    f_stance: float = 20.0
    g: float = 9.81           # [GM]
    body_mass_80kg: float = 80.0  # body weight normaliser = lambda_M * 80 kg * g
    # [SLX]/[TH] Kglu = 0.7 on the stance GLU term (not in Table 3.1).
    k_glu: float = 0.7
    # Report s.6.2: the virtual trunk (hip -> trunk CoM) differs from the IMU pitch by a
    # constant 3.77 deg. Sign: the CoMan torso sits ~2 cm in front of the hip axis
    # (coman_params.json: torso origin x = +0.0053..0.020 m in Waist), so the virtual
    # trunk leans further forward: theta_used = theta_measured + theta_offset.
    theta_offset: float = 3.77 * _D
    noise_amp: float = 0.05   # report s.3.1.2: max 5 % at full stimulation
    noise_hold: float = 0.1   # report s.3.1.2: noise changed every 0.1 s
    # The muscles (MUSCLE_NAMES, both legs) whose stimulation gets the noise: all of them
    # as the report specifies; fewer only to ask which muscles' noise a fall needs (a
    # diagnostic, docs/gait.md). The others keep their noise draws, unused, so the
    # noise of the muscles kept is the same as with all of them.
    noise_muscles: tuple = MUSCLE_NAMES
    # [GM] c = 0.3 N m/deg, scaled x lambda_M*lambda_L (report: soft-limit torque scaled).
    soft_c_80kg: float = 0.3 / _D
    soft_omega: float = 1.0 * _D   # [GM] 1 deg/s
    soft_tau: float = 0.05         # [M] Articulation: 50 ms low-pass on the limit torque
    # [GM] ankle 70..130 deg, knee upper 175 deg, hip upper 230 deg (paper angles).
    ank_low: float = 70 * _D
    ank_up: float = 130 * _D
    knee_low: float = -math.inf
    knee_up: float = 175 * _D
    hip_low: float = -math.inf
    hip_up: float = 230 * _D
    torque_limit: float = 0.0      # off by default; the CoMan actuators stop at 50 N m
    # Rule set of the 27 parameters (RULE_SETS): "coman2013" the report's (Table 3.1),
    # "gh2010" Geyer & Herr's (controller.reflexes.leg_stimulation_gh2010).
    rules: str = "coman2013"
    # Double-support flag (DS_RULES): "lower_force" is the report's literal rule (s.3.2.2);
    # "latched" is GH2010's [NMC FootSensor] (trailing leg, held until double support ends);
    # "latched_start": latched, and where that flags neither leg in double support (a
    # home start on both feet) the lower-force leg is flagged and held (report s.3.2.1).
    double_support: str = "lower_force"
    # GH2010 [NMC]: the load signal is low-pass filtered (20 ms) before its short delay,
    # and the stance flag is delayed by 10 ms. 0 = the report's unfiltered/undelayed use.
    load_tau: float = 0.0
    stance_delay: float = 0.0
    # gh2010's load L = [GRF - load_offset]+ / load_norm (GH2010's thigh pressure-sheet
    # force over m_HAT g, from the foot force): load_offset [N] the weight of the leg
    # below the sheet, load_norm [N] (<= 0: the body weight). Both x lambda_M.
    load_offset: float = 0.0
    load_norm: float = 0.0
    # Muscle lengths inside the period: False holds l_mtu over the n_lower sub-steps
    # (zero-order hold, [M]); True moves it with the joint rates of the period (a
    # first-order extrapolation of the joint angles), so the tendon sees no length step
    # every period.
    lmtu_interp: bool = False
    # Swing-leg placement (off by default: place_gain = place_damp = 0). Song & Geyer
    # 2015's module for the swing leg (J Physiol 593(16):3493-3511): the hip muscles of
    # the swing leg drive its leg angle to a target that moves with the body,
    #   alpha_tgt = place_alpha0 + place_c_d d + place_c_v v,
    # the foot-placement law of SIMBICON (Yin, Loken, van de Panne 2007) and Raibert's
    # hoppers. GH2010's swing reflexes aim at no leg angle that moves with the body: the
    # step length is a by-product of the reflexes, and the gait has no speed knob
    # (docs/gait.md, "Where the gait sits").
    # Leg angle: the hip -> ankle line from the vertical, forward positive; d, v: the hip
    # ahead of the stance ankle [m] and its forward speed [m/s], both estimated from the
    # stance leg's joint angles and the IMU (controller.reflexes.leg_axis). These five
    # are in the robot's own units and not scaled (like the 27 reflex parameters).
    place_gain: float = 0.0       # [1/rad]
    place_damp: float = 0.0       # [s/rad]
    place_alpha0: float = 0.38    # [rad]: the shipped gait's leg angle at touchdown
    place_c_d: float = 0.0        # [rad/m]
    place_c_v: float = 0.0        # [rad s/m]
    # Thigh + shank, Geyer's 80 kg model's 1 m (0.5 + 0.5 m [GM]), x lambda_L: the CoMan's
    # 0.427 m (report s.6.1: 20.1 + 22.6 cm).
    leg_length_80kg: float = 1.0
    # Strength of the hip muscles (HAM, GLU, HFL): their F_max after scaling, times this
    # factor (1: dynamic similarity, report s.6.1). The CoMan's hip motors give 50 N m,
    # the scaled muscles about 30 N m of stance extension at full stimulation (measured
    # on the coman-morph walks, docs/gait.md). Issue 12's ablation list asks for this
    # knob: the hip and trunk muscles against the CoMan's 19 kg trunk. Forces enter the
    # reflexes per F_max, so the gains keep their meaning.
    hip_strength: float = 1.0
    # Strength of the ankle muscles (SOL, TA, GAS), the same way. On the CoMan's slow
    # gaits SOL and GAS are at full stimulation in 96-99 % of stance (docs/gait.md,
    # "Saturated muscles"): their force feedback has no authority left, and the stance
    # ankle torque (26-34 N m, against the motors' 50 N m) is what the scaled muscles
    # give at full stimulation.
    ankle_strength: float = 1.0
    # Strength of all seven muscles, the same way (hip_strength and ankle_strength
    # multiply on top): room for the reflexes to act below the stimulation ceiling.
    muscle_strength: float = 1.0

    def __post_init__(self):
        check_config_values(self)
        # names checked here, kept as a tuple (JSON gives a list)
        object.__setattr__(self, "noise_muscles", noise_muscle_names(self.noise_muscles))

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "ControllerConfig":
        names = {f.name for f in fields(cls)}
        unknown = set(d) - names
        if unknown:
            raise ParameterError(f"unknown controller config keys: {sorted(unknown)}")
        # strict-JSON records (mbs.results) write an infinite limit as "Infinity"/"-Infinity"
        return cls(**{k: float(v) if k in LIMIT_FIELDS and v in ("Infinity", "-Infinity") else v
                      for k, v in d.items()})

    def replace(self, **changes) -> "ControllerConfig":
        """A copy with some fields changed (unknown names: ParameterError)."""
        return ControllerConfig.from_dict({**self.to_dict(), **changes})


#: soft-limit bounds [rad] that may be infinite (-inf / +inf: no limit on that side)
LIMIT_FIELDS = ("ank_low", "ank_up", "knee_low", "knee_up", "hip_low", "hip_up")


def noise_muscle_names(muscles) -> tuple:
    """The muscle names of `muscles` (a list or tuple of names, or one name) as a tuple;
    ParameterError names an unknown one."""
    if isinstance(muscles, str):
        muscles = (muscles,)
    try:
        names = tuple(muscles)
    except TypeError:
        raise ParameterError(f"noise_muscles: expected muscle names, got {muscles!r}") from None
    bad = [m for m in names if m not in MUSCLE_NAMES]
    if bad:
        raise ParameterError(f"noise_muscles: unknown muscle(s) {bad}; known: "
                             f"{', '.join(MUSCLE_NAMES)}")
    return names


def noise_mask(muscles) -> int:
    """The bit mask (bit m: MUSCLE_NAMES[m]) of the muscle names in `muscles`
    (:func:`noise_muscle_names`)."""
    return sum(1 << MUSCLE_NAMES.index(m) for m in set(noise_muscle_names(muscles)))


def check_config_values(config) -> None:
    """Raise ParameterError naming every numeric (or bool) ControllerConfig field that is
    not a number of its type, is NaN, or is infinite outside the soft-limit bounds
    (LIMIT_FIELDS)."""
    errors = []
    for f in fields(config):
        v = getattr(config, f.name)
        if f.type in ("bool", bool):
            if not isinstance(v, (bool, np.bool_)):
                errors.append(f"{f.name}: expected true/false, got {v!r}")
            continue
        if f.type not in ("float", "int", float, int):  # named options are checked where used
            continue
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer, np.floating)):
            errors.append(f"{f.name}: not a number ({v!r})")
        elif math.isnan(v):
            errors.append(f"{f.name}: NaN")
        elif math.isinf(v) and f.name not in LIMIT_FIELDS:
            errors.append(f"{f.name}: not finite ({v})")
        elif f.type in ("int", int) and float(v) != int(v):
            errors.append(f"{f.name}: expected an integer, got {v!r}")
    if errors:
        raise ParameterError("ControllerConfig: " + "; ".join(errors))


def gh2010_config(**changes) -> ControllerConfig:
    """Geyer & Herr's 80 kg walker: unscaled muscles, GH2010 rules with their latched
    double support, 20 ms load filter and 10 ms stance delay [NMC], no virtual-trunk
    offset (the human HAT's CoM is on the hip-trunk line), no soft-limit filter (GH2010
    applies its limits in the mechanics, unfiltered), no noise, no torque limit.

    Stance threshold: GH2010's stance is "heel or ball in contact"; a force threshold of
    1 % of body weight (7.8 N) stands for it (a choice: the ground law gives exactly
    zero force out of contact, so any small positive threshold detects contact).

    Load: GH2010 measures the leg load with a compliant "pressure sheet" 4/5 up the
    thigh, normalised by the HAT weight [GM]; in single support it reads (HAT + swing
    leg + upper thigh) / HAT = 1.28, not 1. Statically the sheet force is the foot
    force less the weight below the sheet (foot, shank, 4/5 of the thigh: 11.55 kg),
    so L = [GRF - 11.55 g]+ / (53.5 g) reproduces it from the foot force sensor alone
    (the dynamic part, the acceleration of the lower leg, is neglected)."""
    g = 9.81
    base = dict(lambda_L=1.0, lambda_M=1.0, rules="gh2010", double_support="latched",
                load_tau=0.02, stance_delay=0.01, theta_offset=0.0, soft_tau=0.0,
                noise_amp=0.0, f_stance=0.01 * 80.0 * g,
                load_offset=(1.25 + 3.5 + 0.8 * 8.5) * g, load_norm=53.5 * g)
    base.update(changes)
    return ControllerConfig(**base)


def validate_bounded(d: dict, bounds: dict, what: str = "parameters") -> dict:
    """Check a {name: value} dict against ``bounds`` ({name: (min, max)}, inclusive, in
    the order of the returned copy). Raises ParameterError naming every unknown,
    missing, non-numeric, non-finite or out-of-bounds entry."""
    if not isinstance(d, dict):
        raise ParameterError(f"{what} must be a dict, got {type(d).__name__}")
    errors = []
    unknown = sorted(set(d) - set(bounds))
    missing = [n for n in bounds if n not in d]
    if unknown:
        errors.append(f"unknown parameters: {unknown}")
    if missing:
        errors.append(f"missing parameters: {missing}")
    out = {}
    for n, (lo, hi) in bounds.items():
        if n not in d:
            continue
        v = d[n]
        if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
            errors.append(f"{n}: not a number ({v!r})")
            continue
        v = float(v)
        if not math.isfinite(v):
            errors.append(f"{n}: not finite ({v})")
        elif v < lo or v > hi:
            errors.append(f"{n} = {v} outside bounds [{lo}, {hi}]")
        out[n] = v
    if errors:
        raise ParameterError(f"{what}: " + "; ".join(errors))
    return out


def validate_reflex_params(d: dict, rules: str = "coman2013") -> dict:
    """Check a {name: value} dict of the 27 reflex parameters of rule set `rules`;
    return a clean copy.

    Raises ParameterError naming every unknown, missing, non-numeric, non-finite or
    out-of-bounds entry (bounds of the rule set, inclusive: report Table 5.2 for
    coman2013).
    """
    return validate_bounded(d, rule_set(rules).bounds, f"{rules} reflex parameters")


def default_reflex_params(rules: str = "coman2013") -> dict:
    """The nominal set of a rule set: the report's optimised Table 5.2 (coman2013) or
    Geyer's 2006 values (gh2010)."""
    return dict(rule_set(rules).defaults)


def save_reflex_params(path, d: dict, rules: str | None = None) -> None:
    """Validate and write the 27 parameters as a JSON object {name: value} (rules None:
    told by the names)."""
    clean = validate_reflex_params(d, rules or detect_rules(d))
    Path(path).write_text(json.dumps(clean, indent=2) + "\n")


def load_reflex_params(path, rules: str | None = None) -> dict:
    """Read and validate a JSON object of the 27 parameters. A file may also hold
    {"reflex": {...}, ...} (a parameter file with provenance) or {"params": {...}, ...}
    (a best_params.json of tools/optimize.py). rules None: told by the names (k_bw:
    coman2013, S0_BAL: gh2010)."""
    try:
        d = json.loads(Path(path).read_text())
    except json.JSONDecodeError as e:
        raise ParameterError(f"{path}: invalid JSON: {e}") from e
    for key in ("reflex", "params"):
        if isinstance(d, dict) and isinstance(d.get(key), dict):
            d = d[key]
    try:
        return validate_reflex_params(d, rules or detect_rules(d))
    except ParameterError as e:
        raise ParameterError(f"{path}: {e}") from None


def reflex_vector(d: dict, rules: str = "coman2013") -> np.ndarray:
    """27-vector in slot order (Table 3.1 for coman2013) from a validated dict."""
    clean = validate_reflex_params(d, rules)
    return np.array([clean[n] for n in rule_set(rules).names])


def reflex_dict(vec, rules: str = "coman2013") -> dict:
    vec = np.asarray(vec, dtype=float)
    if vec.shape != (N_REFLEX,):
        raise ParameterError(f"expected {N_REFLEX} values, got shape {vec.shape}")
    return validate_reflex_params({n: float(v) for n, v in zip(rule_set(rules).names, vec)},
                                  rules)


def build_params(reflex: dict | None = None, config: ControllerConfig | None = None) -> np.ndarray:
    """Flat float64 array (length N_PARAMS) read by the compiled controller.

    reflex: the 27 parameters of config.rules (default: that rule set's nominal values,
    Table 5.2 for coman2013); config: ControllerConfig (default: CoMan). Muscle data and
    geometry are Geyer's 80 kg values scaled with config.lambda_L / lambda_M.
    """
    if config is None:
        config = ControllerConfig()
    c = config
    if reflex is None:
        reflex = default_reflex_params(c.rules)
    if c.dt <= 0 or int(c.n_lower) < 1 or c.tau_act <= 0:
        raise ParameterError("dt, tau_act must be > 0 and n_lower >= 1")
    if c.double_support not in DS_RULES:
        raise ParameterError(f"double_support must be one of {sorted(DS_RULES)}, "
                             f"got {c.double_support!r}")
    if not (c.load_tau >= 0 and c.stance_delay >= 0 and c.soft_tau >= 0):
        raise ParameterError("load_tau, stance_delay and soft_tau must be >= 0")
    p = np.zeros(N_PARAMS)
    p[:N_REFLEX] = reflex_vector(reflex, c.rules)
    p[P_RULES] = RULES_ID[c.rules]
    p[P_DS_RULE] = DS_RULES[c.double_support]
    lL, lM = c.lambda_L, c.lambda_M
    t_fac = scale_factor(DIMENSIONS["time"], lL, lM) if c.scale_time else 1.0
    p[P_DT] = c.dt
    p[P_N_LOWER] = int(c.n_lower)
    p[P_TAU_ACT] = c.tau_act * t_fac
    p[P_DELAY_L] = c.delay_long * t_fac
    p[P_DELAY_M] = c.delay_medium * t_fac
    p[P_DELAY_S] = c.delay_short * t_fac
    from .reflexes import N_DELAY_BUF  # local import: avoids a cycle at module load
    p[P_LMTU_INTERP] = 1.0 if c.lmtu_interp else 0.0
    if c.place_gain < 0 or c.place_damp < 0 or c.leg_length_80kg <= 0:
        raise ParameterError(f"place_gain ({c.place_gain}) and place_damp ({c.place_damp}) "
                             f"must be >= 0 and leg_length_80kg ({c.leg_length_80kg}) > 0")
    p[P_PLACE_GAIN] = c.place_gain
    p[P_PLACE_DAMP] = c.place_damp     # the placement's numbers are the robot's own, unscaled
    p[P_PLACE_ALPHA0] = c.place_alpha0
    p[P_PLACE_C_D] = c.place_c_d
    p[P_PLACE_C_V] = c.place_c_v
    p[P_LEG_LENGTH] = c.leg_length_80kg * scale_factor(DIMENSIONS["length"], lL, lM)
    p[P_LOAD_TAU] = c.load_tau * t_fac
    m_fac = scale_factor((1, 0, 0), lL, lM)
    p[P_LOAD_OFFSET] = c.load_offset * m_fac
    p[P_LOAD_NORM] = (c.load_norm * m_fac if c.load_norm > 0
                      else c.body_mass_80kg * c.g * m_fac)
    p[P_STANCE_DELAY] = c.stance_delay * t_fac
    for i in (P_DELAY_L, P_DELAY_M, P_DELAY_S, P_STANCE_DELAY):
        n = int(round(p[i] / c.dt))
        if n < 0 or n >= N_DELAY_BUF:
            raise ParameterError(
                f"delay {p[i]} s = {n} samples: must be in [0, {N_DELAY_BUF - 1}] samples")
    p[P_F_STANCE] = c.f_stance
    p[P_BODY_WEIGHT] = c.body_mass_80kg * c.g * scale_factor((1, 0, 0), lL, lM)
    p[P_K_GLU] = c.k_glu
    p[P_THETA_OFFSET] = c.theta_offset
    p[P_NOISE_AMP] = c.noise_amp
    p[P_NOISE_HOLD] = c.noise_hold
    p[P_NOISE_MASK] = noise_mask(c.noise_muscles)
    p[P_SOFT_C] = c.soft_c_80kg * scale_factor(DIMENSIONS["torque_per_rad"], lL, lM)
    p[P_SOFT_OMEGA] = c.soft_omega / t_fac
    p[P_SOFT_TAU] = c.soft_tau * t_fac
    p[P_ANK_LOW], p[P_ANK_UP] = c.ank_low, c.ank_up
    p[P_KNEE_LOW], p[P_KNEE_UP] = c.knee_low, c.knee_up
    p[P_HIP_LOW], p[P_HIP_UP] = c.hip_low, c.hip_up
    p[P_TORQUE_LIMIT] = c.torque_limit
    md = scaled_muscle_data(lL, lM)
    for name, muscles in (("muscle_strength", MUSCLE_NAMES), ("hip_strength", HIP_MUSCLES),
                          ("ankle_strength", ANKLE_MUSCLES)):
        factor = getattr(c, name)
        if not factor > 0:
            raise ParameterError(f"{name} must be > 0, got {factor}")
        md[[MUSCLE_NAMES.index(m) for m in muscles], MD_FMAX] *= factor
    p[P_MUSCLE:P_GEOM] = md.ravel()
    p[P_GEOM:N_PARAMS] = scaled_geometry(lL, lM).ravel()
    return p


def unscaled_config() -> ControllerConfig:
    """Geyer's 80 kg model (no scaling), e.g. for checks against the original model."""
    return ControllerConfig(lambda_L=1.0, lambda_M=1.0)
