"""Hill-type muscle-tendon units (Geyer, Seyfarth & Blickhan 2003; Geyer & Herr 2010).

One state per muscle: the contractile-element length l_ce [m]. Elements:
CE (force-length f_l, force-velocity f_v), series elastic SE (tendon), parallel
elastic PE (above l_opt), buffer elastic BE (below (1 - w) l_opt).
Equations: geyer_reflex.md s.2 ([SLX] "Hill Muscle" block; [TH], [CO] identical).

All functions are scalar and ``numba.njit(cache=True)``; they allocate nothing.
Normalised quantities: x = l_ce / l_opt, vbar = v_ce / (v_max l_opt) (negative =
shortening), forces per F_max.
"""
from __future__ import annotations

import math

from .jit import jit as _jit  # the controller's njit options (controller.jit)

# Shape constants shared by all muscles [GM, TH, CO]; unchanged by scaling.
W = 0.56            # width of the force-length bell [-]
C = 0.05            # f_l at x = 1 +- w [-]
LN_C = math.log(C)
N_ECC = 1.5         # eccentric force enhancement f_v(vbar -> +1) [-]
K_CURV = 5.0        # curvature of the force-velocity relation [-]
EPS_REF = 0.04      # tendon strain at F_max [-]
ECC_SLOPE = 7.56    # [SLX] constant of the eccentric branch
OVER_SLOPE = 0.01   # [SLX] slope of vbar vs f_v beyond f_v = N
# [CO] floor on f_l, recommended in geyer_reflex.md s.2: keeps A f_l + f_pe > 0 when
# the exp underflows far from l_opt.
FL_MIN = 0.001
ACT_MIN = 0.01      # [GM] preA, report s.3.1.1: activation/stimulation in [0.01, 1]
ACT_MAX = 1.0


@_jit
def f_se(l_se, l_slack):
    """Normalised tendon force (eps/eps_ref)^2 for eps = l_se/l_slack - 1 > 0, else 0."""
    eps = l_se / l_slack - 1.0
    if eps > 0.0:
        return (eps / EPS_REF) ** 2
    return 0.0


@_jit
def f_l(x):
    """CE force-length exp(ln c |(x - 1)/w|^3), floored at FL_MIN."""
    u = abs((x - 1.0) / W)
    v = math.exp(LN_C * u * u * u)
    return v if v > FL_MIN else FL_MIN


@_jit
def f_pe(x):
    """Parallel elastic ((x - 1)/w)^2 above l_opt."""
    if x > 1.0:
        u = (x - 1.0) / W
        return u * u
    return 0.0


@_jit
def f_be(x):
    """Buffer elastic ((x - (1 - w))/(w/2))^2 below (1 - w) l_opt."""
    if x < 1.0 - W:
        u = (x - (1.0 - W)) / (0.5 * W)
        return u * u
    return 0.0


@_jit
def fv_forward(vbar):
    """Force-velocity factor of the normalised CE velocity (Geyer 2003 form).

    vbar < 0: (1 + vbar)/(1 - K vbar); vbar >= 0: N + (N - 1)(vbar - 1)/(7.56 K vbar + 1).
    """
    if vbar < 0.0:
        return (1.0 + vbar) / (1.0 - K_CURV * vbar)
    return N_ECC + (N_ECC - 1.0) * (vbar - 1.0) / (ECC_SLOPE * K_CURV * vbar + 1.0)


@_jit
def fv_inverse(fv):
    """Normalised CE velocity vbar from the force-velocity factor (>= 0 expected).

    Branches of [SLX] "CE inverse force-velocity relation" (also [HOP]):
      fv <= 1      : (fv - 1)/(1 + K fv)                 exact inverse, vbar in [-1, 0]
      1 < fv <= N  : (fv - 1)/((N - 1) - 7.56 K (fv - N)) exact inverse, vbar in (0, 1]
      fv > N       : 1 + 0.01 (fv - N)                   linear continuation
    Denominators: 1 + K fv >= 1 for fv >= 0; the eccentric one is >= N - 1 = 0.5 on its
    branch; the linear branch removes the pole at fv = N + (N - 1)/(7.56 K). The value is
    continuous at fv = 1 (0) and fv = N (1).
    Choice (geyer_reflex.md s.10 point 1): the [SLX] linear branch is kept rather than
    [CO]'s clip of fv at 1.5, so a muscle stretched beyond f_v = N still lengthens faster
    than v_max (the original model's transient), instead of being capped at v_max.
    Negative fv (not produced by the model: all forces >= 0) is clamped to 0 -> vbar = -1.
    """
    if fv <= 1.0:
        if fv < 0.0:
            fv = 0.0
        return (fv - 1.0) / (1.0 + K_CURV * fv)
    if fv <= N_ECC:
        return (fv - 1.0) / ((N_ECC - 1.0) - ECC_SLOPE * K_CURV * (fv - N_ECC))
    return 1.0 + OVER_SLOPE * (fv - N_ECC)


@_jit
def muscle_rates(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max):
    """CE velocity dl_ce/dt [m/s] and MTU force F_se [N] of one muscle.

    act: activation [0.01, 1]; l_mtu [m]; v_max in l_opt/s.
    f_v = (f_se + f_be)/(act f_l + f_pe), i.e. the PE force is also scaled by f_v
    ([SLX, TH, CO]; report eq. 3.1).
    """
    x = l_ce / l_opt
    fse = f_se(l_mtu - l_ce, l_slack)
    fv = (fse + f_be(x)) / (act * f_l(x) + f_pe(x))
    return fv_inverse(fv) * v_max * l_opt, fse * f_max


@_jit
def euler_step(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max, h):
    """One explicit Euler step of l_ce with step h [s]; l_ce kept >= 0 ([CO])."""
    v, _ = muscle_rates(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max)
    l_new = l_ce + h * v
    return l_new if l_new > 0.0 else 0.0


@_jit
def activation_step(act, stim, alpha):
    """Exact update of tau dA/dt = S - A over one step with S held:
    A <- A + (S - A) alpha, alpha = 1 - exp(-h/tau). Bounded to [0.01, 1]."""
    a = act + (stim - act) * alpha
    return min(max(a, ACT_MIN), ACT_MAX)


@_jit
def clip_stim(s):
    """Stimulation bounded to [0.01, 1] (report s.3.1.2; [SLX])."""
    if s < ACT_MIN:
        return ACT_MIN
    if s > ACT_MAX:
        return ACT_MAX
    return s


@_jit
def isometric_residual(l_ce, l_mtu, act, l_opt, l_slack):
    """(f_se + f_be) - (act f_l + f_pe): zero at isometric equilibrium (f_v = 1)."""
    x = l_ce / l_opt
    return f_se(l_mtu - l_ce, l_slack) + f_be(x) - (act * f_l(x) + f_pe(x))


@_jit
def equilibrium_l_ce(l_mtu, act, l_opt, l_slack):
    """Initial guess of l_ce: the isometric equilibrium at (l_mtu, act), by bisection.

    Better than [SLX]'s l_mtu - l_slack (zero tendon force) or [CO]'s l_opt; the robot
    should still wait ~0.5 s before applying torques (report s.3.1.1). Bracket: from
    0.01 l_opt (residual > 0 there since f_be is large) to l_mtu - l_slack (slack
    tendon: residual = f_be - act f_l - f_pe). If the residual has the same sign at
    both ends the closest end is returned. 60 bisections: exact to ~1e-18 l_opt.
    """
    lo = 0.01 * l_opt
    hi = l_mtu - l_slack
    if hi <= lo:
        return lo
    r_hi = isometric_residual(hi, l_mtu, act, l_opt, l_slack)
    if r_hi >= 0.0:
        return hi
    r_lo = isometric_residual(lo, l_mtu, act, l_opt, l_slack)
    if r_lo <= 0.0:
        return lo
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if isometric_residual(mid, l_mtu, act, l_opt, l_slack) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# --------------------------------------------------------------------------------------
# Fast fused sub-step used by hg_main (same equations, branch-free, no libm exp)
# --------------------------------------------------------------------------------------
LN_FL_MIN = math.log(FL_MIN)
_EXP_C = LN_FL_MIN / 16.0          # centre of [LN_FL_MIN/8, 0]
_EXP_EC = math.exp(_EXP_C)
# Taylor coefficients 1/n! of exp, degree 13 (|y| <= 0.432: truncation < 1e-16)
_I2, _I3, _I4, _I5, _I6, _I7, _I8, _I9, _I10, _I11, _I12, _I13 = (
    1.0 / math.factorial(n) for n in range(2, 14))


@_jit
def exp_fl(t):
    """exp(t) for t in [ln FL_MIN, 0] (= [-6.91, 0]) without a libm call.

    exp(t) = (e^c P(t/8 - c))^8 with P the degree-13 Taylor polynomial, c the centre
    of the reduced interval; relative error < 2e-14 on the interval (rounding of the
    polynomial amplified 8x by the three squarings; checked in the tests). Arguments below ln FL_MIN must be clamped by the caller.
    Reason: the scalar libm exp dominated the cost of a controller period (~20 ns per
    call, 280 calls per period).
    """
    y = t * 0.125 - _EXP_C
    p = _I13
    p = p * y + _I12
    p = p * y + _I11
    p = p * y + _I10
    p = p * y + _I9
    p = p * y + _I8
    p = p * y + _I7
    p = p * y + _I6
    p = p * y + _I5
    p = p * y + _I4
    p = p * y + _I3
    p = p * y + _I2
    p = p * y + 1.0
    p = p * y + 1.0
    p *= _EXP_EC
    p = p * p
    p = p * p
    return p * p


_INV_W = 1.0 / W
_INV_HALF_W = 2.0 / W
_INV_EPS_REF = 1.0 / EPS_REF


@_jit
def fused_euler(l_ce, l_mtu, act, inv_lopt, inv_lslack, vl, h):
    """One explicit Euler step of l_ce, identical in value to euler_step (up to the
    2e-14 relative error of exp_fl), written without branches on data so that the
    loop over muscles can be vectorised. inv_lopt = 1/l_opt, inv_lslack = 1/l_slack,
    vl = v_max l_opt [m/s]."""
    x = l_ce * inv_lopt
    eps = (l_mtu - l_ce) * inv_lslack - 1.0
    e = max(eps, 0.0) * _INV_EPS_REF
    fse = e * e
    u = abs(x - 1.0) * _INV_W
    t = max(LN_C * u * u * u, LN_FL_MIN)
    fl = max(exp_fl(t), FL_MIN)
    upe = max(x - 1.0, 0.0) * _INV_W
    ube = min(x - (1.0 - W), 0.0) * _INV_HALF_W
    fv = (fse + ube * ube) / (act * fl + upe * upe)
    # fv_inverse with one division: the three branches share num = fv - 1
    fvc = max(fv, 0.0)
    den_con = 1.0 + K_CURV * fvc
    den_ecc = (N_ECC - 1.0) - ECC_SLOPE * K_CURV * (min(fv, N_ECC) - N_ECC)
    den = den_con if fv <= 1.0 else den_ecc
    vbar = (fvc - 1.0) / den
    vbar = vbar if fv <= N_ECC else 1.0 + OVER_SLOPE * (fv - N_ECC)
    return max(l_ce + h * vl * vbar, 0.0)


@_jit
def integrate_fixed(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max, h, n):
    """n explicit Euler steps of l_ce at constant l_mtu and activation (the reference
    euler_step); returns l_ce. For checks of convergence and steady state."""
    for _ in range(n):
        l_ce = euler_step(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max, h)
    return l_ce
