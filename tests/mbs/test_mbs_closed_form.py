"""Simple and double pendulum against closed-form Lagrange equations (written by hand)."""
import numpy as np
import pytest

from helpers import assert_close, load_interpreted
from mbs import Model
from models import double_pendulum

G = 9.81


def pendulum(m=1.3, l=0.7, inertia=((0.02, 0.003, -0.001), (0.003, 0.05, 0.002), (-0.001, 0.002, 0.04))):
    model = Model("pendulum")
    model.add_body("rod", joints=[("th", "R2")], mass=m, com=(0, 0, -l), inertia=np.array(inertia))
    return model


@pytest.fixture(scope="module")
def simple():
    return load_interpreted(pendulum())


@pytest.mark.parametrize("th,thd", [(0.0, 0.0), (0.4, -1.5), (-2.2, 3.0), (np.pi, 0.7)])
def test_simple_pendulum(simple, th, thd):
    """Rotation about y; CoM at (0,0,-l): x_c = (-l sin th, 0, -l cos th).
    T = 1/2 (m l^2 + Iyy) thd^2, V = -m g l cos th  =>  M = m l^2 + Iyy, c = m g l sin th.
    Body-frame force F at the CoM does virtual work (e_y x r_c) . F = -l F_x; torque: trq_y."""
    m, l, Iyy = 1.3, 0.7, 0.05
    M = simple.mass_matrix([th])
    assert M[0, 0] == pytest.approx(m * l * l + Iyy, rel=1e-13)
    c = simple.nonlinear_terms([th], [thd])
    assert c[0] == pytest.approx(m * G * l * np.sin(th), rel=1e-12, abs=1e-13)
    frc, trq = np.array([[0.8, -0.3, 1.1]]), np.array([[0.2, -0.45, 0.9]])
    c = simple.nonlinear_terms([th], [thd], frc, trq)
    expected = m * G * l * np.sin(th) - (-l * frc[0, 0]) - trq[0, 1]
    assert c[0] == pytest.approx(expected, rel=1e-12, abs=1e-13)
    qdd = 0.37
    Q = simple.inverse_dynamics([th], [thd], [qdd], frc, trq)
    assert Q[0] == pytest.approx((m * l * l + Iyy) * qdd + expected, rel=1e-12)


def double_pendulum_closed_form(q, qd, m1=1.2, m2=0.8, L1=0.9, lc1=0.4, lc2=0.35, I1=0.07, I2=0.03):
    """Lagrange: a = I1 + m1 lc1^2 + I2 + m2 (L1^2 + lc2^2), b = m2 L1 lc2, d = I2 + m2 lc2^2;
    M = [[a + 2 b cos t2, d + b cos t2], [d + b cos t2, d]];
    C = b sin t2 [-(2 t1d t2d + t2d^2), t1d^2];
    G = g [m1 lc1 s1 + m2 (L1 s1 + lc2 s12), m2 lc2 s12]."""
    t1, t2 = q
    t1d, t2d = qd
    a = I1 + m1 * lc1 ** 2 + I2 + m2 * (L1 ** 2 + lc2 ** 2)
    b = m2 * L1 * lc2
    d = I2 + m2 * lc2 ** 2
    M = np.array([[a + 2 * b * np.cos(t2), d + b * np.cos(t2)], [d + b * np.cos(t2), d]])
    C = b * np.sin(t2) * np.array([-(2 * t1d * t2d + t2d ** 2), t1d ** 2])
    s1, s12 = np.sin(t1), np.sin(t1 + t2)
    Gv = G * np.array([m1 * lc1 * s1 + m2 * (L1 * s1 + lc2 * s12), m2 * lc2 * s12])
    return M, C + Gv


@pytest.fixture(scope="module")
def double():
    return load_interpreted(double_pendulum())


@pytest.mark.parametrize("q,qd", [((0.0, 0.0), (0.0, 0.0)), ((0.3, -0.8), (1.2, -0.4)),
                                  ((2.5, 1.9), (-3.0, 2.0)), ((-1.0, np.pi / 2), (0.5, 4.0))])
def test_double_pendulum(double, q, qd):
    M_cf, c_cf = double_pendulum_closed_form(q, qd)
    assert_close(double.mass_matrix(q), M_cf, rtol=1e-13, what="M")
    assert_close(double.nonlinear_terms(q, qd), c_cf, rtol=1e-12, what="c")
    qdd = np.array([0.3, -1.7])
    assert_close(double.inverse_dynamics(q, qd, qdd), M_cf @ qdd + c_cf, rtol=1e-12, what="Q")


def test_double_pendulum_tip_sensor(double):
    """Tip at 0.7 below the lower joint: x = -(L1 s1 + 0.7 s12), z = -(L1 c1 + 0.7 c12)."""
    q, qd = np.array([0.4, -1.1]), np.array([0.9, 0.25])
    s = double.sensor("tip", q, qd)
    t1, t12 = q[0], q.sum()
    L1, lt = 0.9, 0.7
    P = np.array([-(L1 * np.sin(t1) + lt * np.sin(t12)), 0.0, -(L1 * np.cos(t1) + lt * np.cos(t12))])
    assert_close(s["P"], P, rtol=1e-14, what="P")
    Jv = np.array([[-(L1 * np.cos(t1) + lt * np.cos(t12)), -lt * np.cos(t12)], [0, 0],
                   [L1 * np.sin(t1) + lt * np.sin(t12), lt * np.sin(t12)]])
    assert_close(s["J"][:3], Jv, rtol=1e-14, what="Jv")
    assert_close(s["J"][3:], np.array([[0, 0], [1, 1], [0, 0]]), rtol=0, what="Jom")
    assert_close(s["OM"], [0.0, qd.sum(), 0.0], rtol=1e-15, what="OM")
    c, sn = np.cos(t12), np.sin(t12)
    assert_close(s["R"], [[c, 0, sn], [0, 1, 0], [-sn, 0, c]], rtol=1e-15, what="R")
