"""Moment-arm model (geyer_reflex.md s.3): hand computations in degrees/radians."""
import math

import numpy as np
import pytest

from controller import geometry as geo
from controller.params import (build_params, P_GEOM, N_G, G_R0, G_RHO, GEOMETRY_80KG,
                               PAIR_MUSCLE, PAIR_JOINT, SOL, TA, GAS, VAS,
                               HAM, GLU, HFL, scaled_muscle_data)

D = math.pi / 180
LL = 0.427
P = build_params()
MD = scaled_muscle_data(0.427, 0.354)
REST = MD[:, 1] + MD[:, 2]


def lengths(phi_h, phi_k, phi_a):
    out = np.zeros(7)
    geo.leg_lengths(phi_h, phi_k, phi_a, P, out, 0)
    return out


def torques(phi_h, phi_k, phi_a, forces):
    return geo.leg_torques(phi_h, phi_k, phi_a, np.asarray(forces, float), 0, P)


def test_rest_length_at_reference_angles():
    # SOL/TA/GAS-ankle refs 80/110/80 deg differ; check each muscle with its own refs
    l = lengths(155 * D, 165 * D, 80 * D)
    assert l[SOL] == pytest.approx(REST[SOL], abs=1e-15)
    assert l[GAS] == pytest.approx(REST[GAS], abs=1e-15)   # ankle 80 and knee 165
    assert l[HAM] != pytest.approx(REST[HAM])               # knee ref of HAM is 180
    l = lengths(155 * D, 180 * D, 110 * D)
    assert l[TA] == pytest.approx(REST[TA], abs=1e-15)
    assert l[HAM] == pytest.approx(REST[HAM], abs=1e-15)   # knee 180 and hip 155
    assert lengths(150 * D, 125 * D, 0)[GLU] == pytest.approx(REST[GLU], abs=1e-15)
    assert lengths(150 * D, 125 * D, 0)[VAS] == pytest.approx(REST[VAS], abs=1e-15)
    assert lengths(180 * D, 0, 0)[HFL] == pytest.approx(REST[HFL], abs=1e-15)


def test_hand_computed_lengths():
    ph, pk, pa = 170 * D, 150 * D, 100 * D
    l = lengths(ph, pk, pa)
    # SOL extensor at the ankle: s = -1, rho 0.5, r0 0.05*0.427, phi_max 110, ref 80
    sol = REST[SOL] - 0.5 * 0.05 * LL * (math.sin(-10 * D) - math.sin(-30 * D))
    # GAS: ankle like SOL but rho 0.7; knee flexor s = +1, r0 0.05, phi_max 140, ref 165
    gas = (REST[GAS] - 0.7 * 0.05 * LL * (math.sin(-10 * D) - math.sin(-30 * D))
           + 0.7 * 0.05 * LL * (math.sin(10 * D) - math.sin(25 * D)))
    # HAM: knee flexor r0 0.05 phi_max=ref=180; hip extensor r0 0.08, ref 155 (radians)
    ham = (REST[HAM] + 0.7 * 0.05 * LL * (math.sin(-30 * D) - 0.0)
           - 0.7 * 0.08 * LL * (15 * D))
    # HFL: hip flexor r0 0.10, ref 180, rho 0.5
    hfl = REST[HFL] + 0.5 * 0.10 * LL * (-10 * D)
    assert l[SOL] == pytest.approx(sol, rel=1e-14)
    assert l[GAS] == pytest.approx(gas, rel=1e-14)
    assert l[HAM] == pytest.approx(ham, rel=1e-14)
    assert l[HFL] == pytest.approx(hfl, rel=1e-14)
    # plantarflexion shortens SOL, lengthens TA; knee flexion lengthens VAS
    assert lengths(ph, pk, pa + 0.1)[SOL] < l[SOL] < lengths(ph, pk, pa - 0.1)[SOL]
    assert lengths(ph, pk, pa + 0.1)[TA] > l[TA]
    assert lengths(ph, pk - 0.1, pa)[VAS] > l[VAS]


def test_hand_computed_torques_single_muscles():
    ph, pk, pa = 170 * D, 150 * D, 100 * D
    F = 100.0
    f = np.zeros(7)
    f[SOL] = F
    h, k, a = torques(ph, pk, pa, f)
    assert (h, k) == (0.0, 0.0)
    assert a == pytest.approx(0.05 * LL * math.cos(-10 * D) * F, rel=1e-14)  # extensor +
    f = np.zeros(7)
    f[TA] = F
    assert torques(ph, pk, pa, f)[2] == pytest.approx(-0.04 * LL * math.cos(20 * D) * F, rel=1e-14)
    f = np.zeros(7)
    f[GAS] = F  # biarticular: ankle extensor, knee flexor
    h, k, a = torques(ph, pk, pa, f)
    assert h == 0.0
    assert a == pytest.approx(0.05 * LL * math.cos(-10 * D) * F, rel=1e-14)
    assert k == pytest.approx(-0.05 * LL * math.cos(10 * D) * F, rel=1e-14)
    f = np.zeros(7)
    f[HAM] = F  # biarticular: knee flexor, hip extensor
    h, k, a = torques(ph, pk, pa, f)
    assert a == 0.0
    assert k == pytest.approx(-0.05 * LL * math.cos(-30 * D) * F, rel=1e-14)
    assert h == pytest.approx(0.08 * LL * F, rel=1e-14)
    f = np.zeros(7)
    f[VAS] = F
    assert torques(ph, pk, pa, f)[1] == pytest.approx(0.06 * LL * math.cos(-15 * D) * F, rel=1e-14)
    f = np.zeros(7)
    f[GLU], f[HFL] = F, 2 * F
    assert torques(ph, pk, pa, f)[0] == pytest.approx(0.10 * LL * F - 0.10 * LL * 2 * F, rel=1e-14)


def test_torques_are_sum_of_muscles():
    rng = np.random.default_rng(1)
    for _ in range(20):
        ang = (rng.uniform(120, 230) * D, rng.uniform(100, 180) * D, rng.uniform(70, 130) * D)
        f = rng.uniform(0, 2000, 7)
        total = np.array(torques(*ang, f))
        parts = np.zeros(3)
        for m in range(7):
            g = np.zeros(7)
            g[m] = f[m]
            parts += torques(*ang, g)
        assert np.allclose(total, parts, rtol=1e-13, atol=1e-12)


def test_moment_arm_is_length_jacobian_over_rho():
    """Documents the sources' choice (s.10 point 2): tau = -s r F with
    r = s (dl/dphi) / rho, i.e. the torque is NOT -F dl/dphi."""
    ang0 = np.array([170 * D, 150 * D, 100 * D])  # hip, knee, ankle
    eps = 1e-6
    for pair in range(9):
        m, j = PAIR_MUSCLE[pair], PAIR_JOINT[pair]
        hi, lo = ang0.copy(), ang0.copy()
        hi[j] += eps
        lo[j] -= eps
        dl = (lengths(*hi)[m] - lengths(*lo)[m]) / (2 * eps)
        rho = P[P_GEOM + N_G * pair + G_RHO]
        f = np.zeros(7)
        f[m] = 1.0
        tau = torques(*ang0, f)[j]
        assert tau == pytest.approx(-dl / rho, rel=1e-7), pair
        # and r0 is Geyer's value scaled by the length ratio
        assert P[P_GEOM + N_G * pair + G_R0] == pytest.approx(GEOMETRY_80KG[pair, 0] * LL)
