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

import numba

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

_jit = numba.njit(cache=True)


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
    if a < ACT_MIN:
        return ACT_MIN
    if a > ACT_MAX:
        return ACT_MAX
    return a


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
