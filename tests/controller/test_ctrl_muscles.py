"""Hill-type MTU: element relations, force-velocity inverse, activation dynamics,
isometric equilibrium and l_CE convergence. Reference values are computed here from
the equations of geyer_reflex.md s.2, independently of the implementation."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.optimize import brentq

from controller import muscles as mu
from controller.params import (MUSCLE_DATA_80KG, MUSCLE_NAMES, scaled_muscle_data)

W, C, N, K, EPS_REF = 0.56, 0.05, 1.5, 5.0, 0.04
COMAN = scaled_muscle_data(0.427, 0.354)


def test_element_relations_at_characteristic_points():
    # f_l: 1 at l_opt, c at l_opt (1 +- w), symmetric
    assert mu.f_l(1.0) == 1.0
    assert mu.f_l(1.0 + W) == pytest.approx(C, rel=1e-14)
    assert mu.f_l(1.0 - W) == pytest.approx(C, rel=1e-14)
    assert mu.f_l(1.3) == pytest.approx(math.exp(math.log(C) * (0.3 / W) ** 3), rel=1e-14)
    assert mu.f_l(5.0) == mu.FL_MIN  # floored far from l_opt
    # PE: zero up to l_opt, 1 at (1 + w) l_opt
    assert mu.f_pe(1.0) == 0.0 and mu.f_pe(0.7) == 0.0
    assert mu.f_pe(1.0 + W) == pytest.approx(1.0, rel=1e-14)
    # BE: zero above (1 - w), 1 at (1 - w - w/2)
    assert mu.f_be(1.0 - W) == 0.0 and mu.f_be(0.9) == 0.0
    assert mu.f_be(1.0 - 1.5 * W) == pytest.approx(1.0, rel=1e-14)
    # SE: 1 at strain eps_ref, zero when slack
    assert mu.f_se(0.1 * (1 + EPS_REF), 0.1) == pytest.approx(1.0, rel=1e-12)
    assert mu.f_se(0.1 * (1 + 0.5 * EPS_REF), 0.1) == pytest.approx(0.25, rel=1e-12)
    assert mu.f_se(0.099, 0.1) == 0.0


def test_force_velocity_forward_hand_values():
    assert mu.fv_forward(-1.0) == 0.0
    assert mu.fv_forward(0.0) == pytest.approx(1.0, abs=1e-15)
    assert mu.fv_forward(1.0) == pytest.approx(N)
    assert mu.fv_forward(-0.5) == pytest.approx(0.5 / (1 + 0.5 * K))
    assert mu.fv_forward(0.5) == pytest.approx(N + (N - 1) * (-0.5) / (7.56 * K * 0.5 + 1))


@settings(max_examples=300, deadline=None)
@given(st.floats(min_value=-1.0, max_value=1.0, allow_nan=False))
def test_force_velocity_inverse_round_trips_forward(vbar):
    assert mu.fv_inverse(mu.fv_forward(vbar)) == pytest.approx(vbar, abs=1e-12)


def test_force_velocity_inverse_is_continuous_monotone_and_finite():
    fv = np.concatenate([np.linspace(0.0, 3.0, 30001), np.geomspace(3.0, 1e8, 200),
                         [1.0 - 1e-15, 1.0, 1.0 + 1e-15, N - 1e-15, N, N + 1e-15,
                          N + (N - 1) / (7.56 * K)]])  # last: pole of the eccentric branch
    fv = np.sort(fv)
    v = np.array([mu.fv_inverse(x) for x in fv])
    assert np.all(np.isfinite(v))
    assert np.all(np.diff(v) >= 0.0)
    assert v[0] == -1.0
    # continuity at the branch points
    for x0, v0 in ((1.0, 0.0), (N, 1.0)):
        for eps in (1e-9, 1e-12):
            assert abs(mu.fv_inverse(x0 - eps) - v0) < 1e3 * eps
            assert abs(mu.fv_inverse(x0 + eps) - v0) < 1e3 * eps
    # linear continuation beyond N (slope 0.01)
    assert mu.fv_inverse(N + 2.0) == pytest.approx(1.02, rel=1e-14)


def test_exp_fl_matches_libm_on_its_interval():
    t = np.linspace(math.log(mu.FL_MIN), 0.0, 20001)
    approx = np.array([mu.exp_fl(x) for x in t])
    rel = np.abs(approx / np.exp(t) - 1.0)
    assert rel.max() < 2e-14


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 6), st.floats(0.2, 2.0), st.floats(0.9, 1.1), st.floats(0.01, 1.0))
def test_fused_step_equals_reference_step(m, x, tendon, act):
    f_max, l_opt, l_slack, v_max = COMAN[m]
    l_ce = x * l_opt
    l_mtu = l_ce + tendon * l_slack
    h = 5e-5
    ref = mu.euler_step(l_ce, l_mtu, act, f_max, l_opt, l_slack, v_max, h)
    fast = mu.fused_euler(l_ce, l_mtu, act, 1.0 / l_opt, 1.0 / l_slack, v_max * l_opt, h)
    # the two differ only by rounding (and the 2e-14 exp approximation)
    assert fast == pytest.approx(ref, rel=1e-12, abs=1e-12 * h * v_max * l_opt)


def test_activation_exact_first_order_and_bounds():
    tau, h, S, A0 = 0.01, 5e-5, 0.7, 0.01
    alpha = 1.0 - math.exp(-h / tau)
    a = A0
    for _ in range(400):
        a = mu.activation_step(a, S, alpha)
    assert a == pytest.approx(S + (A0 - S) * math.exp(-400 * h / tau), rel=1e-12)
    assert mu.clip_stim(-3.0) == 0.01 and mu.clip_stim(7.0) == 1.0
    assert mu.clip_stim(0.5) == 0.5
    # activation stays in [0.01, 1] whatever the (clipped) stimulation sequence
    rng = np.random.default_rng(0)
    a = 0.01
    for s in rng.uniform(-1, 2, 5000):
        a = mu.activation_step(a, mu.clip_stim(s), 0.3)
        assert 0.01 <= a <= 1.0


def _equilibrium_reference(l_mtu, act, l_opt, l_slack):
    """Isometric equilibrium by brentq on CE+PE = SE (+BE), written from the equations."""
    def g(l_ce):
        x = l_ce / l_opt
        eps = (l_mtu - l_ce) / l_slack - 1.0
        se = (eps / EPS_REF) ** 2 if eps > 0 else 0.0
        fl = max(math.exp(math.log(C) * abs((x - 1) / W) ** 3), 1e-3)
        pe = ((x - 1) / W) ** 2 if x > 1 else 0.0
        be = ((x - (1 - W)) / (W / 2)) ** 2 if x < 1 - W else 0.0
        return se + be - act * fl - pe
    return brentq(g, 0.45 * l_opt, l_mtu - l_slack, xtol=1e-16, rtol=1e-15)


@pytest.mark.parametrize("m", range(7), ids=MUSCLE_NAMES)
@pytest.mark.parametrize("act", [0.01, 0.3, 1.0])
def test_isometric_equilibrium(m, act):
    """At steady state (constant l_mtu, act) the CE+PE force equals the SE force."""
    f_max, l_opt, l_slack, v_max = COMAN[m]
    l_mtu = l_opt + l_slack + 0.02 * l_slack  # tendon-loaded length
    l_ref = _equilibrium_reference(l_mtu, act, l_opt, l_slack)
    l_bis = mu.equilibrium_l_ce(l_mtu, act, l_opt, l_slack)
    assert l_bis == pytest.approx(l_ref, abs=1e-12 * l_opt)
    # integrate the dynamics long enough, starting at l_opt
    l_ce = mu.integrate_fixed(l_opt, l_mtu, act, f_max, l_opt, l_slack, v_max, 5e-5, 60000)
    x = l_ce / l_opt
    f_sesum = mu.f_se(l_mtu - l_ce, l_slack) + mu.f_be(x)
    f_ce_pe = act * mu.f_l(x) + mu.f_pe(x)
    assert f_sesum == pytest.approx(f_ce_pe, rel=1e-6)
    assert l_ce == pytest.approx(l_ref, abs=1e-6 * l_opt)


@pytest.mark.parametrize("m", range(7), ids=MUSCLE_NAMES)
@pytest.mark.parametrize("act", [0.01, 0.2])
@pytest.mark.parametrize("guess", ["slack_tendon", "l_opt", "20pc_long"])
def test_l_ce_converges_from_poor_guess_within_half_a_second(m, act, guess):
    """Report s.3.1.1: a realistic initial l_CE converges in < 0.5 s. Checked at the
    report's rest activation 0.01 and a moderate 0.2, at 0.05 ms steps, to 1e-3 l_opt.
    (At full activation SOL lengthening from a short start needs ~0.8 s: a property of
    the model, geyer_reflex.md s.10 point 11; not claimed here.)"""
    f_max, l_opt, l_slack, v_max = COMAN[m]
    l_mtu = l_opt + l_slack  # all joints at phi_ref
    l_eq = _equilibrium_reference(l_mtu, act, l_opt, l_slack)
    l0 = {"slack_tendon": l_mtu - l_slack, "l_opt": l_opt, "20pc_long": 1.2 * l_eq}[guess]
    l_ce = mu.integrate_fixed(l0, l_mtu, act, f_max, l_opt, l_slack, v_max, 5e-5, 10000)
    assert abs(l_ce - l_eq) < 1e-3 * l_opt


def test_scaled_and_unscaled_muscles_share_normalised_equilibrium():
    """Dynamic scaling keeps every normalised quantity: the equilibrium l_ce/l_opt of a
    scaled muscle equals the 80 kg one at the same normalised MTU length."""
    for m in range(7):
        _, lo80, ls80, _ = MUSCLE_DATA_80KG[m]
        _, lo, ls, _ = COMAN[m]
        a = mu.equilibrium_l_ce(lo80 + 1.01 * ls80, 0.4, lo80, ls80) / lo80
        b = mu.equilibrium_l_ce(lo + 1.01 * ls, 0.4, lo, ls) / lo
        assert a == pytest.approx(b, rel=1e-12)
