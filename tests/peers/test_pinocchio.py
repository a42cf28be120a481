"""Cross-check our generated equations against Pinocchio on the same coordinates.

Pinocchio loads our URDF export (every coordinate a prismatic/revolute joint through
massless links, the floating base included), so its q is ours up to a permutation
(depth-first order), mapped by joint name. At many random states: M = crba,
c = nonLinearEffects, Q = rnea to 1e-9 relative, and every named point's position,
orientation and Jacobian = the Pinocchio frame of the point link (LOCAL_WORLD_ALIGNED).
Our equations run as plain Python (jit=False): no compile wait.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "tests" / "peers", ROOT / "tools"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

import mbs  # noqa: E402
from mbs.loader import registry  # noqa: E402
from bench_peers import MujocoPeer, PinocchioPeer, cached_load  # noqa: E402
from peer_models import humanoid29, random_tree  # noqa: E402

REL = 1e-9


def _rel(a, b):
    return float(np.abs(a - b).max() / max(1.0, np.abs(b).max()))


def _check(model, eq, n_states, seed, sensor_every=1, tmp=None):
    peer = PinocchioPeer(model, eq.joints, folder=tmp)
    rng = np.random.default_rng(seed)
    nq = eq.nq
    worst = {"M": 0.0, "c": 0.0, "Q": 0.0, "P": 0.0, "R": 0.0, "J": 0.0}
    for k in range(n_states):
        q = rng.uniform(-np.pi, np.pi, nq)
        qd = rng.uniform(-3, 3, nq)
        qdd = rng.uniform(-5, 5, nq)
        worst["M"] = max(worst["M"], _rel(eq.mass_matrix(q), peer.mass_matrix(q)))
        worst["c"] = max(worst["c"], _rel(eq.nonlinear_terms(q, qd), peer.nonlinear_terms(q, qd)))
        worst["Q"] = max(worst["Q"], _rel(eq.inverse_dynamics(q, qd, qdd), peer.inverse_dynamics(q, qd, qdd)))
        if k % sensor_every == 0:
            s = eq.all_sensors(q, qd)
            for i, name in enumerate(eq.points):
                P, R, J = peer.frame(name, q)
                worst["P"] = max(worst["P"], _rel(s["P"][i], P))
                worst["R"] = max(worst["R"], _rel(s["R"][i], R))
                worst["J"] = max(worst["J"], _rel(s["J"][i], J))
    assert max(worst.values()) < REL, worst
    print(f"{model.name}: {n_states} states, worst relative errors {worst}")
    return worst


def test_humanoid29_1000_states(tmp_path):
    model = humanoid29()
    eq = cached_load(model, jit=False)
    assert eq.nq == 29
    _check(model, eq, 1000, seed=0, sensor_every=5, tmp=tmp_path)


@pytest.mark.parametrize("seed", range(6))
def test_random_trees(seed, tmp_path):
    model = random_tree(seed, nbody=8)
    eq = cached_load(model, jit=False)
    _check(model, eq, 100, seed=seed, tmp=tmp_path)


def test_coman_1000_states(tmp_path):
    if "coman" not in registry():
        pytest.skip("model 'coman' not registered yet")
    from mbs.loader import build_registered
    model = build_registered("coman")
    try:
        eq = mbs.load("coman", jit=False)
    except mbs.StaleEquationsError:
        eq = cached_load(model, jit=False)
    _check(model, eq, 1000, seed=1, sensor_every=10, tmp=tmp_path)


def test_forward_dynamics_and_gravity(tmp_path):
    """aba = our dense M^-1 (Q - c), with a non-default gravity."""
    model = random_tree(1, nbody=8)     # M well conditioned (some random trees are singular)
    model.gravity = np.array([1.0, -2.0, -7.0])
    eq = cached_load(model, jit=False)
    peer = PinocchioPeer(model, eq.joints, folder=tmp_path)
    rng = np.random.default_rng(4)
    for _ in range(50):
        q, qd, tau = rng.uniform(-2, 2, (3, eq.nq))
        assert _rel(eq.forward_dynamics(q, qd, tau), peer.forward_dynamics(q, qd, tau)) < 1e-8


def test_mujoco_same_dynamics():
    """MuJoCo (our MJCF export) gives the same M, bias and accelerations (massless bodies merged)."""
    pytest.importorskip("mujoco")
    model = humanoid29()
    eq = cached_load(model, jit=False)
    peer = MujocoPeer(model, eq.joints)
    rng = np.random.default_rng(7)
    for _ in range(50):
        q, qd = rng.uniform(-2, 2, (2, eq.nq))
        assert _rel(eq.mass_matrix(q), peer.mass_matrix(q)) < REL
        assert _rel(eq.nonlinear_terms(q, qd), peer.nonlinear_terms(q, qd)) < REL
        assert _rel(eq.forward_dynamics(q, qd), peer.forward_dynamics(q, qd)) < 1e-8


def test_bench_help():
    import subprocess
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_peers.py"), "--help"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and "--repeat" in r.stdout and "--json" in r.stdout
