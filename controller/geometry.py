"""Muscle-tendon lengths from joint angles, joint torques from muscle forces.

Geyer's moment-arm model (geyer_reflex.md s.3, [GM] values, [SLX]/[TH] "Link" blocks),
in paper angles [rad]: ankle 90 deg neutral (+ plantarflexion), knee 180 deg straight
(- flexion), hip 180 deg trunk-thigh aligned (+ extension).

Ankle and knee (variable arm):  r(phi) = r0 cos(phi - phi_max),
    dl = s rho r0 [sin(phi - phi_max) - sin(phi_ref - phi_max)]
Hip (constant arm):             r = r0,  dl = s rho r0 (phi - phi_ref)
    l_mtu = l_opt + l_slack + sum_joints dl
    tau_joint += -s r(phi) F_mtu      (positive = towards a larger paper angle)
with s = -1 for an extensor at that joint, +1 for a flexor.

Choice (geyer_reflex.md s.10 point 2): the torque uses r(phi) WITHOUT rho, as all
sources do ([SLX], [TH], [CO]); it is therefore -s F (dl/dphi)/rho, not the
energy-consistent -F dl/dphi. rho is read as the fibre-path (pennation/compliance)
factor on length changes only.
Point 3 (sign of the knee in offset coordinates) does not arise: everything here is
in paper angles, where s alone fixes the signs.
Point 4: angles are in radians throughout (the hip formula needs radians).
"""
from __future__ import annotations

import math

from .jit import jit as _jit  # the controller's njit options (controller.jit)

from .params import (P_GEOM, P_MUSCLE, N_G, N_MD, G_R0, G_PHIMAX, G_PHIREF, G_RHO,
                     MD_LOPT, MD_LSLACK, SOL, TA, GAS, VAS, HAM, GLU, HFL)

# pair indices (see params.PAIR_NAMES)
PR_SOL_A, PR_TA_A, PR_GAS_A, PR_GAS_K, PR_VAS_K, PR_HAM_K, PR_HAM_H, PR_GLU_H, PR_HFL_H = range(9)
# s per pair (params.PAIR_SIGN), repeated as literals so numba folds them.
_S_EXT = -1.0
_S_FLX = 1.0


@_jit
def dl_var(phi, s, params, pair):
    """Length change of a variable-arm (ankle/knee) pair [m]."""
    b = P_GEOM + N_G * pair
    r0 = params[b + G_R0]
    pm = params[b + G_PHIMAX]
    return s * params[b + G_RHO] * r0 * (math.sin(phi - pm) - math.sin(params[b + G_PHIREF] - pm))


@_jit
def arm_var(phi, params, pair):
    """Moment arm r0 cos(phi - phi_max) of a variable-arm pair [m]."""
    b = P_GEOM + N_G * pair
    return params[b + G_R0] * math.cos(phi - params[b + G_PHIMAX])


@_jit
def dl_hip(phi, s, params, pair):
    """Length change of a constant-arm (hip) pair [m]."""
    b = P_GEOM + N_G * pair
    return s * params[b + G_RHO] * params[b + G_R0] * (phi - params[b + G_PHIREF])


@_jit
def arm_hip(params, pair):
    return params[P_GEOM + N_G * pair + G_R0]


@_jit
def rest_length(params, m):
    """l_opt + l_slack of muscle m [m] (l_mtu with every joint at phi_ref)."""
    b = P_MUSCLE + N_MD * m
    return params[b + MD_LOPT] + params[b + MD_LSLACK]


@_jit
def leg_lengths(phi_h, phi_k, phi_a, params, out, off):
    """Write l_mtu [m] of SOL..HFL of one leg into out[off:off+7]."""
    out[off + SOL] = rest_length(params, SOL) + dl_var(phi_a, _S_EXT, params, PR_SOL_A)
    out[off + TA] = rest_length(params, TA) + dl_var(phi_a, _S_FLX, params, PR_TA_A)
    out[off + GAS] = (rest_length(params, GAS) + dl_var(phi_a, _S_EXT, params, PR_GAS_A)
                      + dl_var(phi_k, _S_FLX, params, PR_GAS_K))
    out[off + VAS] = rest_length(params, VAS) + dl_var(phi_k, _S_EXT, params, PR_VAS_K)
    out[off + HAM] = (rest_length(params, HAM) + dl_var(phi_k, _S_FLX, params, PR_HAM_K)
                      + dl_hip(phi_h, _S_EXT, params, PR_HAM_H))
    out[off + GLU] = rest_length(params, GLU) + dl_hip(phi_h, _S_EXT, params, PR_GLU_H)
    out[off + HFL] = rest_length(params, HFL) + dl_hip(phi_h, _S_FLX, params, PR_HFL_H)


@_jit
def leg_torques(phi_h, phi_k, phi_a, forces, off, params):
    """Joint torques (hip, knee, ankle) [N m] in paper convention from the MTU forces
    forces[off:off+7] [N] (SOL..HFL). GAS acts on ankle and knee, HAM on knee and hip."""
    f_sol = forces[off + SOL]
    f_ta = forces[off + TA]
    f_gas = forces[off + GAS]
    f_vas = forces[off + VAS]
    f_ham = forces[off + HAM]
    f_glu = forces[off + GLU]
    f_hfl = forces[off + HFL]
    # tau = -s r F : extensors (s = -1) +r F, flexors (s = +1) -r F
    tau_a = (arm_var(phi_a, params, PR_SOL_A) * f_sol
             - arm_var(phi_a, params, PR_TA_A) * f_ta
             + arm_var(phi_a, params, PR_GAS_A) * f_gas)
    tau_k = (-arm_var(phi_k, params, PR_GAS_K) * f_gas
             + arm_var(phi_k, params, PR_VAS_K) * f_vas
             - arm_var(phi_k, params, PR_HAM_K) * f_ham)
    tau_h = (arm_hip(params, PR_HAM_H) * f_ham
             + arm_hip(params, PR_GLU_H) * f_glu
             - arm_hip(params, PR_HFL_H) * f_hfl)
    return tau_h, tau_k, tau_a
