"""Sensors, link kinematics and constraints: finite differences, direct computation and
the reference's forward kinematics, on random trees."""
import numpy as np
from hypothesis import HealthCheck, given, settings

from helpers import assert_close, load_interpreted, reference_for
from reference import Reference
from strategies import random_state, random_trees

SETTINGS = settings(max_examples=20, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
H = 1e-6
FD_TOL = 1e-6  # central differences, h = 1e-6: truncation ~h^2 (relative to the derivative)


def fd_atol(values):
    """Rounding noise of a central difference: ~ eps |f| / h, for f of size |values|."""
    return 1e-8 * (1.0 + float(np.abs(values).max(initial=0.0)))


def vee(W):
    return np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2


def fd_columns(f, q, nq):
    """Central-difference derivative of f(q) (any shape) w.r.t. each q_k: list of arrays."""
    cols = []
    for k in range(nq):
        e = np.zeros(nq)
        e[k] = H
        cols.append((f(q + e) - f(q - e)) / (2 * H))
    return cols


def fd_along(f, q, qd):
    """d/dt f(q(t)) at fixed qd."""
    return (f(q + H * qd) - f(q - H * qd)) / (2 * H)


@SETTINGS
@given(random_trees(max_bodies=15))
def test_sensors(case):
    model, info = case
    eq = load_interpreted(model)
    ref = reference_for(model, eq)
    q, qd, *_ = random_state(eq.nq, eq.nbody, info["seed"])
    S = eq.all_sensors(q, qd)
    # the cheap point_kinematics function gives the same P, R, V, OM
    n = eq.npt
    P, R, V, OM = np.zeros((n, 3)), np.zeros((n, 3, 3)), np.zeros((n, 3)), np.zeros((n, 3))
    eq.compiled.point_kinematics(q, qd, eq.params, P, R, V, OM)
    for key, val in (("P", P), ("R", R), ("V", V), ("OM", OM)):
        assert_close(val, S[key], rtol=1e-13, what=f"point_kinematics {key}")
    for k, name in enumerate(eq.points):
        s = {key: val[k] for key, val in S.items()}
        r = ref.point(name, q, qd)
        for key in ("P", "R", "V", "OM", "J", "JdQd"):
            assert_close(s[key], r[key], what=f"{name} {key} vs reference")
        assert_close(s["R"] @ s["R"].T, np.eye(3), rtol=1e-12, what="R orthonormal")
        assert np.linalg.det(s["R"]) > 0
        assert_close(s["V"], s["J"][:3] @ qd, rtol=1e-11, what="V = Jv qd")
        assert_close(s["OM"], s["J"][3:] @ qd, rtol=1e-11, what="OM = Jom qd")
        if eq.nq == 0:
            continue
        pos = lambda x: eq.all_sensors(x, qd)["P"][k]
        rotm = lambda x: eq.all_sensors(x, qd)["R"][k]
        jac = lambda x: eq.all_sensors(x, qd)["J"][k]
        Jv_fd = np.array(fd_columns(pos, q, eq.nq)).T
        assert_close(s["J"][:3], Jv_fd, rtol=FD_TOL, atol=fd_atol(s["P"]), what=f"{name} Jv vs FD of P")
        Jom_fd = np.array([vee(dR @ s["R"].T) for dR in fd_columns(rotm, q, eq.nq)]).T
        assert_close(s["J"][3:], Jom_fd, rtol=FD_TOL, atol=fd_atol(1.0), what=f"{name} Jom vs FD of R")
        assert_close(s["JdQd"], fd_along(jac, q, qd) @ qd, rtol=FD_TOL,
                     atol=fd_atol(s["J"] * np.abs(qd).sum()), what=f"{name} JdQd vs FD")


@SETTINGS
@given(random_trees(max_bodies=12))
def test_links_and_constraints(case):
    model, info = case
    pre = Reference(model)
    q, qd, *_ = random_state(pre.nq, len(model.bodies), info["seed"])
    # links whose points coincide have no direction (1/Z): drop them before generating
    model.links = [l for l in model.links
                   if np.linalg.norm(pre.point(l.point2, q, qd)["P"] - pre.point(l.point1, q, qd)["P"]) > 1e-3]
    eq = load_interpreted(model)
    ref = reference_for(model, eq)
    S = eq.all_sensors(q, qd)
    P = {name: S["P"][k] for k, name in enumerate(eq.points)}
    Vp = {name: S["V"][k] for k, name in enumerate(eq.points)}
    if model.links:
        Z, Zd, JZ = eq.link_kinematics(q, qd)
        for k, link in enumerate(model.links):
            d = P[link.point2] - P[link.point1]
            assert_close(Z[k], np.linalg.norm(d), rtol=1e-13, what="Z direct")
            u = d / np.linalg.norm(d)
            assert_close(Zd[k], u @ (Vp[link.point2] - Vp[link.point1]), rtol=1e-12, what="Zd direct")
            Zr, Zdr, JZr = ref.link(link, q, qd)
            assert_close(JZ[k], JZr, what="JZ vs reference")
            assert_close(Zd[k], JZ[k] @ qd, rtol=1e-10, what="Zd = JZ qd")
            if eq.nq:
                JZ_fd = np.array(fd_columns(lambda x: eq.link_kinematics(x, qd)[0][k], q, eq.nq))
                assert_close(JZ[k], JZ_fd, rtol=FD_TOL, atol=fd_atol(Z[k]), what="JZ vs FD of Z")
    if model.constraints:
        h, Jh, jd = eq.constraints(q, qd)
        assert h.shape == (eq.nh,) and Jh.shape == (eq.nh, eq.nq)
        row = 0
        for con in model.constraints:
            if con.kind == "distance":
                d = P[con.point2] - P[con.point1]
                assert_close(h[row], 0.5 * (d @ d - con.length ** 2), rtol=1e-12, what="h distance")
                row += 1
            else:
                assert_close(h[row:row + 3], P[con.point1] - con.position, rtol=1e-12, what="h fixed")
                row += 3
        hr, Jr, jdr = ref.constraints(q, qd)
        assert_close(h, hr, what="h vs reference")
        assert_close(Jh, Jr, what="Jh vs reference")
        assert_close(jd, jdr, what="jdqd vs reference")
        if eq.nq:
            J_fd = np.array(fd_columns(lambda x: eq.constraints(x, qd)[0], q, eq.nq)).T
            assert_close(Jh, J_fd, rtol=FD_TOL, atol=fd_atol(h), what="Jh vs FD of h")
            jd_fd = fd_along(lambda x: eq.constraints(x, qd)[1], q, qd) @ qd
            assert_close(jd, jd_fd, rtol=FD_TOL, atol=fd_atol(Jh * np.abs(qd).sum()),
                         what="jdqd vs FD of Jh along qd")
