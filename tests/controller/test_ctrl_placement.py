"""Swing-leg placement (ControllerConfig.place_*, Song & Geyer 2015): the leg angle and
the hip-over-ankle estimate against planar forward kinematics written here, the sign of
the hip demand, exactly that demand in the swing leg's HFL/GLU of a controller period,
and nothing at all while it is off."""
import math

import numpy as np
import pytest

from controller import hg_main as hm
from controller.io import IN_GRF_L, IN_GRF_R, IN_QD, IN_DTHETA, IN_Q, IN_THETA, N_IN, N_OUT
from controller.params import (GLU, HAM, HFL, N_MUSCLES_LEG, P_LEG_LENGTH, ControllerConfig,
                               ParameterError, build_params, gh2010_config)
from controller.reflexes import hip_over_ankle, leg_axis, placement_drive

L = 0.427  # the CoMan's thigh + shank [m]


def ankle_from_hip(theta, phi_h, phi_k, length=L):
    """Planar kinematics: ankle position relative to the hip, x forward, z up. The trunk
    leans forward by theta (its top moves forward); a thigh aligned with the trunk
    points down; hip extension (phi_h > pi) and knee flexion (phi_k < pi) turn the thigh
    and the shank backward."""
    thigh = -theta - (phi_h - math.pi)            # forward angle from the downward vertical
    shank = thigh - (math.pi - phi_k)
    half = length / 2
    return np.array([half * (math.sin(thigh) + math.sin(shank)),
                     -half * (math.cos(thigh) + math.cos(shank))])


POSES = [(0.0, math.pi, math.pi), (0.2, math.pi - 0.5, math.pi - 0.3),
         (-0.1, math.pi + 0.4, math.pi - 1.1), (0.15, math.pi - 0.9, math.pi - 0.05)]


@pytest.mark.parametrize("theta,phi_h,phi_k", POSES)
def test_leg_axis_is_the_hip_ankle_line(theta, phi_h, phi_k):
    a = ankle_from_hip(theta, phi_h, phi_k)
    alpha, _, length, _ = leg_axis(theta, 0.0, phi_h, phi_k, 0.0, 0.0, L)
    assert alpha == pytest.approx(math.atan2(a[0], -a[1]), abs=1e-12)
    assert length == pytest.approx(np.hypot(*a), abs=1e-12)


@pytest.mark.parametrize("theta,phi_h,phi_k", POSES)
def test_rates_and_hip_over_ankle_against_finite_differences(theta, phi_h, phi_k):
    rates = (0.7, -1.3, 2.1)       # dtheta, dphi_h, dphi_k [rad/s]
    h = 1e-6

    def at(t):
        th, ph, pk = theta + rates[0] * t, phi_h + rates[1] * t, phi_k + rates[2] * t
        return leg_axis(th, rates[0], ph, pk, rates[1], rates[2], L), -ankle_from_hip(th, ph, pk)

    (alpha, dalpha, length, dlength), hip = at(0.0)
    (ap, _, lp, _), hip_p = at(h)
    (am, _, lm, _), hip_m = at(-h)
    assert dalpha == pytest.approx((ap - am) / (2 * h), rel=1e-6, abs=1e-9)
    assert dlength == pytest.approx((lp - lm) / (2 * h), rel=1e-6, abs=1e-9)
    d, v = hip_over_ankle(alpha, dalpha, length, dlength)
    assert d == pytest.approx(hip[0], abs=1e-12)     # ankle fixed: hip x relative to it
    assert v == pytest.approx((hip_p[0] - hip_m[0]) / (2 * h), rel=1e-6, abs=1e-9)


def test_drive_flexes_a_leg_behind_its_target_and_follows_the_body():
    p = build_params(config=gh2010_config(place_gain=2.0, place_damp=0.1, place_alpha0=0.3,
                                          place_c_d=0.5, place_c_v=0.2))
    assert placement_drive(0.1, 0.0, 0.0, 0.0, p) == pytest.approx(2.0 * 0.2)
    assert placement_drive(0.5, 0.0, 0.0, 0.0, p) == pytest.approx(-2.0 * 0.2)
    assert placement_drive(0.3, 1.0, 0.0, 0.0, p) == pytest.approx(-0.1)   # swinging forward
    # the body ahead and moving: the target moves forward by c_d d + c_v v
    assert placement_drive(0.3, 0.0, 0.1, 0.5, p) == pytest.approx(2.0 * (0.05 + 0.1))


def single_support(n=30):
    """Right leg in stance under the body, left leg swinging behind."""
    x = np.zeros((n, N_IN))
    x[:, IN_Q:IN_Q + 3] = (math.pi + 0.1, math.pi - 0.2, math.pi / 2)
    x[:, IN_Q + 3:IN_Q + 6] = (math.pi - 0.3, math.pi - 0.9, math.pi / 2)
    x[:, IN_QD:IN_QD + 3] = (0.8, -0.4, 0.0)
    x[:, IN_QD + 3:IN_QD + 6] = (-2.0, -1.0, 0.0)
    x[:, IN_THETA], x[:, IN_DTHETA] = 0.1, 0.05
    x[:, IN_GRF_R], x[:, IN_GRF_L] = 260.0, 0.0
    return x


def run(x, config):
    p = build_params(config=config)
    st, out = hm.new_state(), np.zeros(N_OUT)
    hm.reset(x[0], st, p, 0)
    raws = []
    for row in x:
        hm.step(row, st, p, out)
        raws.append(st[hm.S_STIM_RAW:hm.S_STIM_RAW + 14].copy())
    return np.array(raws), st, p


def test_the_swing_legs_hfl_and_glu_get_exactly_the_demand():
    x = single_support()
    off, _, _ = run(x, gh2010_config(noise_amp=0.0))
    cfg = gh2010_config(noise_amp=0.0, place_gain=1.5, place_damp=0.05, place_alpha0=0.35,
                        place_c_d=0.4, place_c_v=0.3)
    on, st, p = run(x, cfg)
    row = x[-1]
    stance = leg_axis(row[IN_THETA], row[IN_DTHETA], *row[IN_Q:IN_Q + 2], *row[IN_QD:IN_QD + 2],
                      p[P_LEG_LENGTH])
    d, v = hip_over_ankle(*stance)
    assert (st[hm.S_PLACE], st[hm.S_PLACE + 1]) == pytest.approx((d, v), abs=1e-15)
    swing = leg_axis(row[IN_THETA], row[IN_DTHETA], *row[IN_Q + 3:IN_Q + 5],
                     *row[IN_QD + 3:IN_QD + 5], p[P_LEG_LENGTH])
    u = placement_drive(swing[0], swing[1], d, v, p)
    assert u > 0.0   # the swing leg is far behind its target: flex
    # the first period: later, the muscles of the two runs differ and so do their reflexes
    diff = on[0] - off[0]
    left = N_MUSCLES_LEG
    assert diff[left + HFL] == pytest.approx(u, abs=1e-12)
    assert diff[left + GLU] == 0.0 and diff[left + HAM] == 0.0
    np.testing.assert_array_equal(diff[:left], 0.0)               # the stance leg: untouched
    np.testing.assert_array_equal(np.delete(diff[left:], [HFL]), 0.0)


def test_off_by_default_and_the_state_untouched():
    x = single_support()
    a, st_a, _ = run(x, gh2010_config())
    b, st_b, _ = run(x, gh2010_config(place_alpha0=0.1, place_c_v=0.9))   # gains 0: off
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(st_a, st_b)
    assert st_a[hm.S_PLACE] == 0.0 and st_a[hm.S_PLACE + 1] == 0.0


def test_bad_gains_are_named():
    with pytest.raises(ParameterError, match="place_gain"):
        build_params(config=ControllerConfig(place_gain=-1.0))
    with pytest.raises(ParameterError, match="leg_length_80kg"):
        build_params(config=ControllerConfig(leg_length_80kg=0.0))
