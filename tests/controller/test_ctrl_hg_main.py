"""One controller period: noise, soft limits and their filter, saturation, standing
sanity, callability from njit code, and allocation-freeness of the compiled step."""
import math
import os
import subprocess
import sys
from pathlib import Path

import numba
import numpy as np
import pytest

from controller import hg_main as hm
from controller.io import (N_IN, N_OUT, IN_Q, IN_QD, IN_GRF_R, IN_GRF_L, IN_THETA,
                           IN_TIME, ControllerInputs, ControllerOutputs)
from controller.params import ControllerConfig, build_params, P_BODY_WEIGHT

ROOT = Path(__file__).resolve().parents[2]
D = math.pi / 180


def posture(n, hip=math.pi - 0.1, knee=math.pi - 0.25, ank=math.pi / 2, grf=(139.0, 139.0),
            theta=0.0):
    x = np.zeros((n, N_IN))
    x[:, IN_TIME] = np.arange(n) * 1e-3
    for leg in range(2):
        x[:, IN_Q + 3 * leg:IN_Q + 3 * leg + 3] = (hip, knee, ank)
    x[:, IN_GRF_R], x[:, IN_GRF_L] = grf
    x[:, IN_THETA] = theta
    return x


def run(x, params, seed=0, record=("stim", "raw", "soft", "softf", "mus")):
    st = hm.new_state()
    hm.reset(x[0], st, params, seed)
    n = x.shape[0]
    rec = {k: np.zeros((n, 14 if k in ("stim", "raw") else 6)) for k in record}
    outs = np.zeros((n, N_OUT))
    sl = {"stim": (hm.S_STIM, 14), "raw": (hm.S_STIM_RAW, 14), "soft": (hm.S_TAU_SOFT, 6),
          "softf": (hm.S_TAU_SOFT_F, 6), "mus": (hm.S_TAU_MUS, 6)}
    for k in range(n):
        hm.step(x[k], st, params, outs[k])
        for key in record:
            a, m = sl[key]
            rec[key][k] = st[a:a + m]
    return outs, rec, st


# ---- noise ---------------------------------------------------------------------------
def ref_xorshift32(x):
    x ^= (x << 13) & 0xFFFFFFFF
    x ^= x >> 17
    x ^= (x << 5) & 0xFFFFFFFF
    return x


def test_rng_matches_reference_in_python_and_numba():
    assert ref_xorshift32(1) == 270369  # Marsaglia xorshift32 (13, 17, 5) from state 1
    x = y = z = 2463534242
    for _ in range(1000):
        x = ref_xorshift32(x)
        y = hm.xorshift32(y)
        z = hm.xorshift32.py_func(z)
        assert x == y == z
    st_c, st_p = np.zeros(hm.N_STATE), np.zeros(hm.N_STATE)
    st_c[hm.S_RNG] = st_p[hm.S_RNG] = hm.rng_seed(7)
    assert hm.rng_seed(7) == hm.rng_seed.py_func(7)
    u = [hm.rng_uniform(st_c) for _ in range(1000)]
    v = [hm.rng_uniform.py_func(st_p) for _ in range(1000)]
    assert u == v
    assert -1.0 < min(u) and max(u) < 1.0 and abs(np.mean(u)) < 0.1


def test_noise_bounded_held_and_reproducible():
    p = build_params(config=ControllerConfig(noise_amp=0.05, noise_hold=0.1))
    x = posture(450)
    _, r1, _ = run(x, p, seed=3)
    _, r2, _ = run(x, p, seed=3)
    _, r3, _ = run(x, p, seed=4)
    assert np.array_equal(r1["stim"], r2["stim"])           # reproducible
    assert not np.array_equal(r1["stim"], r3["stim"])       # seed matters
    raw, stim = r1["raw"], r1["stim"]
    inside = (raw > 0.011) & (raw < 0.95)                   # clip inactive
    rel = stim[inside] / raw[inside] - 1.0
    assert np.all(np.abs(rel) <= 0.05)                      # <= 5 % of the stimulation
    assert np.abs(rel).max() > 0.03                         # and really present
    # relative noise held for 100 periods, redrawn at k = 0, 100, 200, ...
    n = np.zeros_like(stim)
    n[inside] = rel
    col = np.argmax(inside.all(axis=0))                     # a muscle never clipped
    assert inside[:, col].all()
    for blk in range(4):
        seg = n[blk * 100:(blk + 1) * 100, col]
        assert np.allclose(seg, seg[0], atol=1e-12)
    assert n[99, col] != pytest.approx(n[100, col], abs=1e-9)


def test_no_noise_when_amplitude_zero():
    p = build_params(config=ControllerConfig(noise_amp=0.0))
    _, r, _ = run(posture(50), p)
    assert np.array_equal(r["stim"], np.clip(r["raw"], 0.01, 1.0))


# ---- soft limits ------------------------------------------------------------------------
def test_soft_limit_only_beyond_limit_and_low_pass_filtered():
    cfg = ControllerConfig(noise_amp=0.0)
    p = build_params(config=cfg)
    c = 0.3 / D * 0.354 * 0.427          # scaled stiffness [N m/rad]
    tau_f = 0.05
    # inside every limit: no soft torque at all
    outs, r, _ = run(posture(100), p)
    assert np.all(r["soft"] == 0.0) and np.all(r["softf"] == 0.0)
    assert np.array_equal(outs, r["mus"])
    # right knee 2 deg beyond 175 deg, at rest; right ankle 3 deg below 70 deg, moving
    # inwards at 0.5 deg/s; left hip 1 deg beyond 230 deg moving outwards
    x = posture(200)
    x[:, IN_Q + 1] = 177 * D
    x[:, IN_Q + 2] = 67 * D
    x[:, IN_QD + 2] = 0.5 * D
    x[:, IN_Q + 3] = 231 * D
    x[:, IN_QD + 3] = 0.2 * D
    outs, r, _ = run(x, p)
    want_knee = -c * (2 * D)
    want_ank = -c * (-3 * D) * (1 - 0.5)
    want_hip_l = -c * (1 * D) * (1 + 0.2)
    assert r["soft"][:, 1] == pytest.approx(np.full(200, want_knee), rel=1e-12)
    assert r["soft"][:, 2] == pytest.approx(np.full(200, want_ank), rel=1e-12)
    assert r["soft"][:, 3] == pytest.approx(np.full(200, want_hip_l), rel=1e-12)
    assert np.all(r["soft"][:, [0, 4, 5]] == 0.0)
    # first-order low-pass, time constant 50 ms, starting from 0
    k = np.arange(1, 201)
    gain = 1.0 - np.exp(-k * 1e-3 / tau_f)
    assert r["softf"][:, 1] == pytest.approx(want_knee * gain, rel=1e-10)
    assert r["softf"][:, 3] == pytest.approx(want_hip_l * gain, rel=1e-10)
    assert np.allclose(outs, r["mus"] + r["softf"], rtol=0, atol=1e-12)
    # moving back into the range faster than omega: the limit does not pull
    x[:, IN_QD + 1] = -2 * D
    _, r, _ = run(x[:5], p)
    assert np.all(r["soft"][:, 1] == 0.0)


def test_torque_saturation():
    p = build_params(config=ControllerConfig(noise_amp=0.0, torque_limit=1.0))
    q = build_params(config=ControllerConfig(noise_amp=0.0))
    x = posture(300, theta=0.3)
    a, _, _ = run(x, p)
    b, _, _ = run(x, q)
    assert np.abs(b).max() > 1.0
    assert np.array_equal(a, np.clip(b, -1.0, 1.0))


# ---- sanity, wrapper, njit callability -----------------------------------------------
def test_standing_open_loop_gives_bounded_torques():
    """Constant home posture, both feet carrying half the body weight each: after the
    muscles settle the torques are finite and below the CoMan's 50 N m actuator limit."""
    p = build_params()
    bw = p[P_BODY_WEIGHT]
    x = posture(3000, hip=math.pi, knee=math.pi - 10 * D, ank=math.pi / 2 + 2 * D,
                grf=(0.5 * bw, 0.5 * bw + 1.0))
    outs, r, st = run(x, p, seed=11)
    assert np.all(np.isfinite(outs))
    assert np.abs(outs).max() < 50.0
    assert np.all((r["stim"] >= 0.01) & (r["stim"] <= 1.0))
    act = st[hm.S_ACT:hm.S_ACT + 14]
    assert np.all((act >= 0.01) & (act <= 1.0))
    lce = st[hm.S_L_CE:hm.S_L_CE + 14]
    assert np.all(np.isfinite(lce)) and np.all(lce > 0)
    # the controller reached a steady regime (noise only): last second varies little
    assert np.ptp(outs[-1000:], axis=0).max() < 5.0


# not cached: a cached caller would keep stale copies of the controller code
@numba.njit
def _loop_in_njit(x, state, params, out_seq):
    for k in range(x.shape[0]):
        hm.step(x[k], state, params, out_seq[k])


def test_step_callable_from_njit_and_same_as_wrapper():
    p = build_params()
    x = posture(100, theta=0.05)
    st = hm.new_state()
    hm.reset(x[0], st, p, 5)
    o1 = np.zeros((100, N_OUT))
    _loop_in_njit(x, st, p, o1)
    c = hm.Controller(seed=5)
    c.reset(ControllerInputs.from_array(x[0]))
    o2 = np.array([c.step(ControllerInputs.from_array(x[k])).to_array() for k in range(100)])
    assert np.array_equal(o1, o2)
    o3 = np.zeros((100, N_OUT))
    st2 = hm.new_state()
    hm.reset(x[0], st2, p, 5)
    hm.run(x, st2, p, o3)
    assert np.array_equal(o1, o3)
    assert c.l_ce.shape == (2, 7) and c.stance.tolist() == [1.0, 1.0]
    assert isinstance(c.step(x[0]), ControllerOutputs)


def test_reset_starts_muscles_at_isometric_equilibrium():
    from controller.muscles import isometric_residual
    from controller.params import P_MUSCLE, N_MD, MD_LOPT, MD_LSLACK
    p = build_params()
    st = hm.new_state()
    hm.reset(posture(1)[0], st, p, 0)
    for i in range(14):
        b = P_MUSCLE + N_MD * (i % 7)
        r = isometric_residual(st[hm.S_L_CE + i], st[hm.S_L_MTU + i], 0.01, p[b + MD_LOPT],
                               p[b + MD_LSLACK])
        assert abs(r) < 1e-9


# ---- allocation-free ------------------------------------------------------------------
# Calling a compiled function from Python unboxes each array argument into an NRT
# meminfo (counted as allocations), so the step is driven from an njit loop, as the
# simulator and the robot loop do; the counts of a 10-period and a 5000-period call are
# compared: the difference is what step itself allocates.
ALLOC_SCRIPT = r"""
import numpy as np, numba
from numba.core.runtime import rtsys
from controller import hg_main as hm
from mbs.cache import key_caches
key_caches([hm])   # as tests/conftest.py keys them: the suite's compiled step loads
from controller.params import build_params
from controller.io import N_IN

@numba.njit
def allocating(n):
    s = 0.0
    for k in range(n):
        s += np.empty(3)[0] * 0.0   # one array per iteration
    return s

@numba.njit
def loop(x, st, p, out, n):
    for k in range(n):
        x[0] = k * 1e-3
        x[13] = 150.0 if (k // 400) % 2 else 0.0   # stance and swing rules both run
        hm.step(x, st, p, out)

p = build_params()
x = np.zeros(N_IN); x[1:4] = (3.0, 2.9, 1.6); x[4:7] = (3.0, 2.9, 1.6); x[14] = 150.0
st = np.zeros(hm.N_STATE); out = np.zeros(6)
hm.reset(x, st, p, 1)
loop(x, st, p, out, 10)   # warm-up (compile / load)
allocating(3)
def count(f, *a):
    s0 = rtsys.get_allocation_stats()
    f(*a)
    s1 = rtsys.get_allocation_stats()
    return s1.alloc - s0.alloc, s1.free - s0.free
probe = count(allocating, 5000)[0] - count(allocating, 10)[0]
short = count(loop, x, st, p, out, 10)
long_ = count(loop, x, st, p, out, 5000)
print(probe, long_[0] - short[0], long_[1] - short[1])
"""


def test_compiled_step_allocates_nothing():
    env = dict(os.environ, NUMBA_NRT_STATS="1",
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-c", ALLOC_SCRIPT], capture_output=True, text=True,
                       env=env, cwd=str(ROOT), timeout=300)
    assert r.returncode == 0, r.stderr
    probe, allocs, frees = map(int, r.stdout.split())
    assert probe == 4990       # the same measurement sees one allocation per iteration
    assert allocs == 0 and frees == 0


def test_poor_initial_l_ce_converges_within_half_a_second_in_the_controller():
    """Report s.3.1.1: start the full controller (fused sub-steps, geometry, reflexes)
    from a poor l_CE guess (slack tendons, [SLX]'s initial condition) at constant joint
    angles; after 0.5 s it matches the run started from the equilibrium guess."""
    from controller.params import P_MUSCLE, N_MD, MD_LOPT, MD_LSLACK
    p = build_params(config=ControllerConfig(noise_amp=0.0))
    x = posture(500, grf=(0.0, 0.0))   # both legs in swing: hanging robot
    st_good, st_poor = hm.new_state(), hm.new_state()
    hm.reset(x[0], st_good, p, 0)
    hm.reset(x[0], st_poor, p, 0)
    lopt = np.array([p[P_MUSCLE + N_MD * (i % 7) + MD_LOPT] for i in range(14)])
    lslack = np.array([p[P_MUSCLE + N_MD * (i % 7) + MD_LSLACK] for i in range(14)])
    lmtu = st_poor[hm.S_L_MTU:hm.S_L_MTU + 14]
    st_poor[hm.S_L_CE:hm.S_L_CE + 14] = lmtu - lslack
    assert np.abs(st_poor[hm.S_L_CE:hm.S_L_CE + 14] - st_good[hm.S_L_CE:hm.S_L_CE + 14]).max() \
        > 0.02 * lopt.min()
    out = np.zeros(N_OUT)
    for k in range(500):
        hm.step(x[k], st_good, p, out)
        hm.step(x[k], st_poor, p, out)
    diff = np.abs(st_poor[hm.S_L_CE:hm.S_L_CE + 14] - st_good[hm.S_L_CE:hm.S_L_CE + 14])
    assert np.all(diff < 1e-3 * lopt)


def test_virtual_trunk_offset_is_added_to_measured_pitch():
    """theta_used = theta_measured + theta_offset (report s.6.2, 3.77 deg)."""
    d = 3.77 * D
    assert ControllerConfig().theta_offset == pytest.approx(d)
    p0 = build_params(config=ControllerConfig(noise_amp=0.0, theta_offset=0.0))
    p1 = build_params(config=ControllerConfig(noise_amp=0.0))
    a = run(posture(40, theta=0.02 + d), p0)[0]
    b = run(posture(40, theta=0.02), p1)[0]
    assert np.allclose(a, b, rtol=1e-12, atol=1e-12)
    c = run(posture(40, theta=0.02), p0)[0]
    assert not np.allclose(b, c)
