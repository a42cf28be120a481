"""Benchmark our generated equations against Pinocchio and MuJoCo on the same model.

Both peers load *our* coordinates: Pinocchio reads our URDF export (every coordinate a
prismatic/revolute URDF joint through massless links, floating base included), MuJoCo
reads our MJCF export (each body one MJCF body carrying its joint chain; MuJoCo rejects
massless moving bodies, so the exporter merges massless single-child bodies). Peers
number joints depth-first; coordinates are mapped by joint name.

Measured, median of --repeat runs, per call:
  mass matrix, nonlinear terms c (Q = M qdd + c), inverse dynamics, forward dynamics;
  ours: the numba-compiled functions called in a numba-compiled loop, and from Python;
  forward dynamics is what the simulator evaluates for a tree (mbs.loop._solve_tree):
  the sin/cos table (joint_trig), M and c from it, and the model's generated tree LTDL
  solve (tree_solve); models generated without tree_solve use a dense Cholesky solve.
  Pinocchio: crba / nonLinearEffects / rnea / aba from Python; its C++ loop time through
  rneaInParallel / abaInParallel (1 thread, a batch of states; nonlinear terms = rnea at
  zero acceleration), which has no crba counterpart.
  MuJoCo: from Python, mj_kinematics + mj_comPos + mj_crb + mj_fullM (M),
  mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc=0) (c), mj_inverse, mj_forward;
  state copies into mjData included.
A 15 s free fall (no contact) at dt = 0.5 ms with RK4: ours an njit RK4 loop around that
forward dynamics; Pinocchio aba in a Python RK4 loop; MuJoCo mj_step with
integrator RK4 from Python, and mujoco.rollout (C loop). Final states are compared.

    python tools/bench_peers.py [--model coman] [--repeat N] [--json FILE]

--model: a registered model (generated/ must be up to date) or `humanoid29` / `rtreeK`
(the test models of tests/peers/peer_models.py, compiled into a cache folder).
"""
from __future__ import annotations

import argparse
import importlib
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "tests" / "peers"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

import mbs  # noqa: E402
from mbs.loader import GeneratedModel, _import_package, registry  # noqa: E402
from mbs.model import Model  # noqa: E402
from mbs.urdf import write_mjcf, write_urdf  # noqa: E402


# ---- models ------------------------------------------------------------------------
def test_model(name: str) -> Model:
    import peer_models
    if name == "humanoid29":
        return peer_models.humanoid29()
    if name.startswith("rtree") and name[5:].isdigit():
        return peer_models.random_tree(int(name[5:]))
    raise SystemExit(f"unknown model '{name}': registered {sorted(registry())}, or humanoid29, rtreeK")


def cached_load(model: Model, jit=True, cache=None) -> GeneratedModel:
    """Generate `model` into a cache folder only when its description changed, so numba's
    on-disk cache stays valid between runs."""
    from mbs.symbolic import generate
    cache = Path(cache or Path(tempfile.gettempdir()) / "mbs_peers_cache")
    pkg = cache / model.name
    meta = pkg / "metadata.json"
    if not (meta.exists() and json.loads(meta.read_text())["description_hash"] == model.description_hash()):
        generate(model, pkg)
    module = _import_package(pkg, f"_mbs_peers_{model.name}", jit)
    return GeneratedModel(module, pkg)


def load_model(name: str, jit=True):
    """(Model, GeneratedModel) of a registered or test model."""
    if name in registry():
        from mbs.loader import build_registered
        model = build_registered(name)
        try:
            return model, mbs.load(name, jit=jit)
        except mbs.StaleEquationsError:
            return model, cached_load(model, jit)
    model = test_model(name)
    return model, cached_load(model, jit)


# ---- peers -------------------------------------------------------------------------
class PinocchioPeer:
    """Pinocchio model loaded from our URDF export; q_pin[perm] = q_ours."""

    def __init__(self, model: Model, joints, folder=None):
        import pinocchio as pin
        self.pin = pin
        folder = Path(folder or tempfile.mkdtemp(prefix="mbs_pin_"))
        self.urdf = folder / f"{model.name}.urdf"
        write_urdf(model, self.urdf)
        self.model = pin.buildModelFromUrdf(str(self.urdf))
        self.model.gravity.linear = np.array(model.gravity, float)
        self.data = self.model.createData()
        assert self.model.nq == self.model.nv == len(joints), "coordinates do not match"
        self.perm = np.array([self.model.idx_qs[self.model.getJointId(n)] for n in joints])

    def to_pin(self, x):
        out = np.zeros(len(self.perm))
        out[self.perm] = x
        return out

    def mass_matrix(self, q):
        M = self.pin.crba(self.model, self.data, self.to_pin(q)).copy()
        M = np.triu(M) + np.triu(M, 1).T
        return M[np.ix_(self.perm, self.perm)]

    def nonlinear_terms(self, q, qd):
        return self.pin.nonLinearEffects(self.model, self.data, self.to_pin(q), self.to_pin(qd))[self.perm]

    def inverse_dynamics(self, q, qd, qdd):
        return self.pin.rnea(self.model, self.data, self.to_pin(q), self.to_pin(qd), self.to_pin(qdd))[self.perm]

    def forward_dynamics(self, q, qd, tau=None):
        tau = np.zeros(len(q)) if tau is None else tau
        return self.pin.aba(self.model, self.data, self.to_pin(q), self.to_pin(qd), self.to_pin(tau))[self.perm]

    def frame(self, name, q):
        """Position, rotation and LOCAL_WORLD_ALIGNED Jacobian (our column order) of frame `name`."""
        pin = self.pin
        pin.computeJointJacobians(self.model, self.data, self.to_pin(q))
        pin.updateFramePlacements(self.model, self.data)
        fid = self.model.getFrameId(name)
        J = pin.getFrameJacobian(self.model, self.data, fid, pin.LOCAL_WORLD_ALIGNED)
        oMf = self.data.oMf[fid]
        return oMf.translation.copy(), oMf.rotation.copy(), J[:, self.perm]


class MujocoPeer:
    """MuJoCo model from our MJCF export; qpos[perm] = q_ours."""

    def __init__(self, model: Model, joints, timestep=5e-4):
        import mujoco
        self.mj = mujoco
        self.model = mujoco.MjModel.from_xml_string(write_mjcf(model, timestep=timestep))
        self.data = mujoco.MjData(self.model)
        assert self.model.nq == self.model.nv == len(joints), "coordinates do not match"
        self.perm = np.array([self.model.jnt_qposadr[self.model.joint(n).id] for n in joints])

    def set(self, q, qd=None, qdd=None):
        d = self.data
        d.qpos[self.perm] = q
        d.qvel[self.perm] = 0.0 if qd is None else qd
        if qdd is not None:
            d.qacc[self.perm] = qdd

    def mass_matrix(self, q):
        mj, m, d = self.mj, self.model, self.data
        self.set(q)
        mj.mj_forward(m, d)
        M = np.zeros((m.nv, m.nv))
        mj.mj_fullM(m, d, M)
        return M[np.ix_(self.perm, self.perm)]

    def nonlinear_terms(self, q, qd):
        self.set(q, qd)
        self.mj.mj_forward(self.model, self.data)
        return self.data.qfrc_bias[self.perm].copy()

    def inverse_dynamics(self, q, qd, qdd):
        self.set(q, qd, qdd)
        self.mj.mj_inverse(self.model, self.data)
        return self.data.qfrc_inverse[self.perm].copy()

    def forward_dynamics(self, q, qd):
        self.set(q, qd)
        self.mj.mj_forward(self.model, self.data)
        return self.data.qacc[self.perm].copy()


# ---- our compiled loops --------------------------------------------------------------
def make_ours(cm):
    """njit loops and an RK4 free fall around the compiled functions of module `cm`."""
    from numba import njit
    from mbs.linalg import chol_factor, chol_solve
    mm, nl, idy = cm.mass_matrix, cm.nonlinear_terms, cm.inverse_dynamics

    tree = all(hasattr(cm, f) for f in ("tree_solve", "joint_trig", "mass_matrix_trig",
                                        "nonlinear_terms_trig"))
    if tree:   # the simulator's solve: mbs.loop._solve_tree
        trig, mmt, nlt, tree_solve = (cm.joint_trig, cm.mass_matrix_trig,
                                      cm.nonlinear_terms_trig, cm.tree_solve)

        @njit
        def work_shape(n):
            return (2, n)   # the sin/cos table

        @njit
        def fd(q, qd, frc, trq, params, M, c, T, qdd):
            trig(q, T)
            mmt(q, T, params, M)
            nlt(q, T, qd, frc, trq, params, c)
            for i in range(c.shape[0]):
                qdd[i] = -c[i]
            tree_solve(M, qdd)
    else:
        @njit
        def work_shape(n):
            return (n, n)   # the Cholesky factor

        @njit
        def fd(q, qd, frc, trq, params, M, c, L, qdd):
            mm(q, params, M)
            nl(q, qd, frc, trq, params, c)
            n = c.shape[0]
            for i in range(n):  # M qdd = -c by Cholesky, M's lower triangle copied into L
                qdd[i] = -c[i]
                for j in range(i + 1):
                    L[i, j] = M[i, j]
            chol_factor(L, n)
            chol_solve(L, n, qdd)

    @njit
    def loop_mm(Q, params, M, n):
        k = Q.shape[0]
        for i in range(n):
            mm(Q[i % k], params, M)

    @njit
    def loop_nl(Q, QD, frc, trq, params, c, n):
        k = Q.shape[0]
        for i in range(n):
            nl(Q[i % k], QD[i % k], frc, trq, params, c)

    @njit
    def loop_id(Q, QD, QDD, frc, trq, params, out, n):
        k = Q.shape[0]
        for i in range(n):
            idy(Q[i % k], QD[i % k], QDD[i % k], frc, trq, params, out)

    @njit
    def loop_fd(Q, QD, frc, trq, params, M, c, L, qdd, n):
        k = Q.shape[0]
        for i in range(n):
            fd(Q[i % k], QD[i % k], frc, trq, params, M, c, L, qdd)

    @njit
    def rk4(q, qd, dt, nstep, frc, trq, params):
        n = q.shape[0]
        M = np.zeros((n, n))
        L = np.zeros(work_shape(n))
        c = np.zeros(n)
        k1, k2, k3, k4 = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
        qt, vt = np.zeros(n), np.zeros(n)
        for _ in range(nstep):
            fd(q, qd, frc, trq, params, M, c, L, k1)
            for i in range(n):
                qt[i] = q[i] + 0.5 * dt * qd[i]
                vt[i] = qd[i] + 0.5 * dt * k1[i]
            fd(qt, vt, frc, trq, params, M, c, L, k2)
            v2 = vt.copy()
            for i in range(n):
                qt[i] = q[i] + 0.5 * dt * v2[i]
                vt[i] = qd[i] + 0.5 * dt * k2[i]
            fd(qt, vt, frc, trq, params, M, c, L, k3)
            v3 = vt.copy()
            for i in range(n):
                qt[i] = q[i] + dt * v3[i]
                vt[i] = qd[i] + dt * k3[i]
            fd(qt, vt, frc, trq, params, M, c, L, k4)
            for i in range(n):
                q[i] += dt / 6.0 * (qd[i] + 2.0 * v2[i] + 2.0 * v3[i] + vt[i])
                qd[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        return q, qd

    return dict(fd=fd, work_shape=work_shape, solve="tree" if tree else "cholesky",
                loop_mm=loop_mm, loop_nl=loop_nl, loop_id=loop_id, loop_fd=loop_fd, rk4=rk4)


# ---- timing ------------------------------------------------------------------------
STAT = statistics.median


def median_time(fn, n, repeat):
    """Median (or, with --stat min, minimum) over `repeat` runs of the time per call of
    fn(n) (fn runs n calls)."""
    fn(max(1, n // 20))  # warm up
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn(n)
        times.append((time.perf_counter() - t) / n)
    return STAT(times)


def machine_info():
    cpu = platform.processor() or "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba
    info = {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__, "platform": platform.platform()}
    for mod, key in (("pinocchio", "pinocchio"), ("mujoco", "mujoco")):
        try:
            info[key] = __import__(mod).__version__
        except ImportError:
            info[key] = None
    return info


def rk4_python(f, q, qd, dt, nstep):
    for _ in range(nstep):
        k1 = f(q, qd)
        v2 = qd + 0.5 * dt * k1
        k2 = f(q + 0.5 * dt * qd, v2)
        v3 = qd + 0.5 * dt * k2
        k3 = f(q + 0.5 * dt * v2, v3)
        v4 = qd + dt * k3
        k4 = f(q + dt * v3, v4)
        q = q + dt / 6.0 * (qd + 2 * v2 + 2 * v3 + v4)
        qd = qd + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return q, qd


def run(args):
    model, eq = load_model(args.model, jit=True)
    if args.backend == "numba" and eq.compiled.__name__.endswith(".kernels"):
        # the numba-compiled Python functions of the same package (eq.compiled: LLVM kernels)
        eq.compiled = importlib.import_module(eq.compiled.__name__.rsplit(".", 1)[0])
    nq, rng = eq.nq, np.random.default_rng(args.seed)
    K = 64
    Q = rng.uniform(-1.0, 1.0, (K, nq))
    QD = rng.uniform(-1.0, 1.0, (K, nq))
    QDD = rng.uniform(-1.0, 1.0, (K, nq))
    params = eq.params
    frc, trq = np.zeros((eq.nbody, 3)), np.zeros((eq.nbody, 3))
    M, c, out = np.zeros((nq, nq)), np.zeros(nq), np.zeros(nq)
    t0 = time.perf_counter()
    ours = make_ours(eq.compiled)
    L = np.zeros(ours["work_shape"](nq))
    ours["loop_mm"](Q, params, M, 1)
    ours["loop_nl"](Q, QD, frc, trq, params, c, 1)
    ours["loop_id"](Q, QD, QDD, frc, trq, params, out, 1)
    ours["loop_fd"](Q, QD, frc, trq, params, M, c, L, out, 1)
    ours["rk4"](Q[0].copy(), QD[0].copy(), 1e-4, 1, frc, trq, params)
    compile_s = time.perf_counter() - t0
    n_jit, n_py, rep = args.calls_njit, args.calls_python, args.repeat
    cm = eq.compiled
    res = {}

    def py_loop(call):
        def f(n):
            for i in range(n):
                call(i % K)
        return f

    res["M"] = {"ours_njit": median_time(lambda n: ours["loop_mm"](Q, params, M, n), n_jit, rep),
                "ours_py": median_time(py_loop(lambda i: cm.mass_matrix(Q[i], params, M)), n_py, rep)}
    res["c"] = {"ours_njit": median_time(lambda n: ours["loop_nl"](Q, QD, frc, trq, params, c, n), n_jit, rep),
                "ours_py": median_time(py_loop(lambda i: cm.nonlinear_terms(Q[i], QD[i], frc, trq, params, c)),
                                       n_py, rep)}
    res["ID"] = {"ours_njit": median_time(lambda n: ours["loop_id"](Q, QD, QDD, frc, trq, params, out, n), n_jit, rep),
                 "ours_py": median_time(py_loop(lambda i: cm.inverse_dynamics(Q[i], QD[i], QDD[i], frc, trq,
                                                                              params, out)), n_py, rep)}
    fd = ours["fd"]
    res["FD"] = {"ours_njit": median_time(lambda n: ours["loop_fd"](Q, QD, frc, trq, params, M, c, L, out, n),
                                          n_jit, rep),
                 "ours_py": median_time(py_loop(lambda i: fd(Q[i], QD[i], frc, trq, params, M, c, L, out)),
                                        n_py, rep)}
    checks = {}
    # ---- Pinocchio
    try:
        pin_peer = PinocchioPeer(model, eq.joints)
    except ImportError:
        pin_peer = None
    if pin_peer is not None:
        pin, pm, pd = pin_peer.pin, pin_peer.model, pin_peer.data
        QP = [pin_peer.to_pin(x) for x in Q]
        VP = [pin_peer.to_pin(x) for x in QD]
        AP = [pin_peer.to_pin(x) for x in QDD]
        ZP = np.zeros(nq)
        res["M"]["pin_py"] = median_time(py_loop(lambda i: pin.crba(pm, pd, QP[i])), n_py, rep)
        res["c"]["pin_py"] = median_time(py_loop(lambda i: pin.nonLinearEffects(pm, pd, QP[i], VP[i])), n_py, rep)
        res["ID"]["pin_py"] = median_time(py_loop(lambda i: pin.rnea(pm, pd, QP[i], VP[i], AP[i])), n_py, rep)
        res["FD"]["pin_py"] = median_time(py_loop(lambda i: pin.aba(pm, pd, QP[i], VP[i], ZP)), n_py, rep)
        if hasattr(pin, "rneaInParallel"):
            B = args.batch
            pool = pin.ModelPool(pm, 1)
            idx = np.arange(B) % K
            qb = np.asfortranarray(np.array(QP)[idx].T)
            vb = np.asfortranarray(np.array(VP)[idx].T)
            ab = np.asfortranarray(np.array(AP)[idx].T)
            zb = np.zeros_like(ab, order="F")
            tb = np.zeros_like(ab, order="F")

            def batch(fn, *a):
                def f(n):
                    for _ in range(n):
                        fn(1, pool, *a, tb)
                return f
            res["c"]["pin_cpp"] = median_time(batch(pin.rneaInParallel, qb, vb, zb), 3, rep) / B
            res["ID"]["pin_cpp"] = median_time(batch(pin.rneaInParallel, qb, vb, ab), 3, rep) / B
            res["FD"]["pin_cpp"] = median_time(batch(pin.abaInParallel, qb, vb, zb), 3, rep) / B
        i = 3
        checks["pin_max_rel_err_M"] = float(np.abs(pin_peer.mass_matrix(Q[i]) - eq.mass_matrix(Q[i])).max()
                                            / np.abs(eq.mass_matrix(Q[i])).max())
    # ---- MuJoCo
    try:
        mj_peer = MujocoPeer(model, eq.joints, timestep=args.dt)
    except ImportError:
        mj_peer = None
    if mj_peer is not None:
        mj, mm_, md = mj_peer.mj, mj_peer.model, mj_peer.data
        perm = mj_peer.perm
        QM = [np.ascontiguousarray(x[np.argsort(perm)]) for x in Q]
        VM = [np.ascontiguousarray(x[np.argsort(perm)]) for x in QD]
        AM = [np.ascontiguousarray(x[np.argsort(perm)]) for x in QDD]
        Mfull = np.zeros((nq, nq))
        bias = np.zeros(nq)

        def mj_M(i):
            md.qpos[:] = QM[i]
            mj.mj_kinematics(mm_, md)
            mj.mj_comPos(mm_, md)
            mj.mj_crb(mm_, md)
            mj.mj_fullM(mm_, md, Mfull)

        def mj_c(i):
            md.qpos[:] = QM[i]
            md.qvel[:] = VM[i]
            mj.mj_kinematics(mm_, md)
            mj.mj_comPos(mm_, md)
            mj.mj_comVel(mm_, md)
            mj.mj_rne(mm_, md, 0, bias)

        def mj_id(i):
            md.qpos[:] = QM[i]
            md.qvel[:] = VM[i]
            md.qacc[:] = AM[i]
            mj.mj_inverse(mm_, md)

        def mj_fd(i):
            md.qpos[:] = QM[i]
            md.qvel[:] = VM[i]
            mj.mj_forward(mm_, md)
        for key, f in (("M", mj_M), ("c", mj_c), ("ID", mj_id), ("FD", mj_fd)):
            res[key]["mj_py"] = median_time(py_loop(f), n_py, rep)
        mj_M(3)
        checks["mj_max_rel_err_M"] = float(np.abs(Mfull[np.ix_(perm, perm)] - eq.mass_matrix(Q[3])).max()
                                           / np.abs(eq.mass_matrix(Q[3])).max())
    # ---- free fall
    nstep = int(round(args.sim_time / args.dt))
    q0 = eq.q0.copy()
    qd0 = np.random.default_rng(1).uniform(-0.5, 0.5, nq)
    sim = {}
    if not args.skip_sim:
        t = time.perf_counter()
        qe, vde = ours["rk4"](q0.copy(), qd0.copy(), args.dt, nstep, frc, trq, params)
        sim["ours_njit"] = time.perf_counter() - t
        finals = {}
        if pin_peer is not None:
            def f(q, qd):
                return pin_peer.forward_dynamics(q, qd)
            # the Pinocchio RK4 works in Pinocchio's order (no permutation in the loop)
            pf = lambda qp, vp: pin.aba(pm, pd, qp, vp, ZP)  # noqa: E731
            t = time.perf_counter()
            qp, vp = rk4_python(pf, pin_peer.to_pin(q0), pin_peer.to_pin(qd0), args.dt, nstep)
            sim["pin_py"] = time.perf_counter() - t
            finals["pin"] = float(np.abs(qp[pin_peer.perm] - qe).max())
        if mj_peer is not None:
            mj_peer.set(q0, qd0)
            md.time = 0.0
            mj.mj_forward(mm_, md)
            t = time.perf_counter()
            for _ in range(nstep):
                mj.mj_step(mm_, md)
            sim["mj_py"] = time.perf_counter() - t
            finals["mujoco"] = float(np.abs(md.qpos[perm] - qe).max())
            try:
                from mujoco import rollout
                mj_peer.set(q0, qd0)
                md.time = 0.0
                spec = mj.mjtState.mjSTATE_FULLPHYSICS
                state = np.zeros(mj.mj_stateSize(mm_, spec))
                mj.mj_getState(mm_, md, state, spec)
                rollout.rollout(mm_, md, state[None], nstep=10)   # warm up
                t = time.perf_counter()
                st, _ = rollout.rollout(mm_, md, state[None], nstep=nstep)
                sim["mj_c"] = time.perf_counter() - t
                qpos_final = st[0, -1, 1:1 + nq]
                finals["mujoco_rollout"] = float(np.abs(qpos_final[perm] - qe).max())
            except Exception as exc:  # noqa: BLE001 - optional feature of the installed MuJoCo
                sim["mj_c_error"] = repr(exc)
        checks["free_fall_final_q_max_abs_diff"] = finals
    return dict(model=eq.name, backend=args.backend, compiled=eq.compiled.__name__,
                nq=nq, bodies=eq.nbody, repeat=rep, stat=args.stat, calls_njit=n_jit, calls_python=n_py,
                dt=args.dt, sim_time=args.sim_time, nstep=nstep, compile_loops_s=compile_s,
                fd_solve=ours["solve"], per_call_s=res, sim_s=sim, checks=checks, machine=machine_info())


def _us(x):
    return "–" if x is None else f"{x * 1e6:.2f}"


def _ratio(a, b):
    return "–" if a is None or b is None else f"{a / b:.2f}"


def table(r) -> str:
    m = r["machine"]
    lines = [f"Model `{r['model']}` ({r['nq']} coordinates, {r['bodies']} bodies), our functions: {r['compiled']}; per call in µs, "
             f"{r['stat']} of {r['repeat']} runs; ratios ours / peer (< 1: ours faster). Our forward "
             f"dynamics solves with the {r.get('fd_solve', 'cholesky')} solve.", "",
             "| operation | ours, njit loop | ours, from Python | Pinocchio, C++ loop | Pinocchio, from Python "
             "| MuJoCo, from Python | ours/Pin (C++ vs njit) | ours/Pin (Python) | ours/MuJoCo (Python) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    names = {"M": "mass matrix", "c": "nonlinear terms", "ID": "inverse dynamics", "FD": "forward dynamics"}
    for key, label in names.items():
        d = r["per_call_s"][key]
        g = d.get
        lines.append(f"| {label} | {_us(g('ours_njit'))} | {_us(g('ours_py'))} | {_us(g('pin_cpp'))} | "
                     f"{_us(g('pin_py'))} | {_us(g('mj_py'))} | {_ratio(g('ours_njit'), g('pin_cpp'))} | "
                     f"{_ratio(g('ours_py'), g('pin_py'))} | {_ratio(g('ours_py'), g('mj_py'))} |")
    s = r["sim_s"]
    if s:
        g = s.get
        lines += ["", f"Free fall {r['sim_time']:g} s, dt {r['dt'] * 1e3:g} ms, RK4 ({r['nstep']} steps), "
                  "wall time in s:", "",
                  "| ours, njit loop | Pinocchio aba, Python loop | MuJoCo mj_step, Python loop "
                  "| MuJoCo rollout (C loop) | ours/Pin | ours/MuJoCo (rollout) |",
                  "|---:|---:|---:|---:|---:|---:|",
                  f"| {g('ours_njit', 0):.3f} | {g('pin_py', float('nan')):.3f} | {g('mj_py', float('nan')):.3f} "
                  f"| {g('mj_c', float('nan')):.3f} | {_ratio(g('ours_njit'), g('pin_py'))} "
                  f"| {_ratio(g('ours_njit'), g('mj_c'))} |"]
        fin = r["checks"].get("free_fall_final_q_max_abs_diff", {})
        if fin:
            lines += ["", "Final q, max |ours - peer|: " + ", ".join(f"{k} {v:.1e}" for k, v in fin.items())]
    lines += ["", f"Machine: {m['cpu']}, {m['cores']} cores (shared), Python {m['python']}, numpy {m['numpy']}, "
              f"numba {m['numba']}, Pinocchio {m['pinocchio']}, MuJoCo {m['mujoco']}."]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python tools/bench_peers.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="coman", help="registered model or humanoid29/rtreeK (default coman)")
    ap.add_argument("--repeat", type=int, default=5, help="runs per measurement; the median is kept (default 5)")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    ap.add_argument("--calls-njit", type=int, default=20000, help="calls per run, njit loops (default 20000)")
    ap.add_argument("--calls-python", type=int, default=3000, help="calls per run, Python loops (default 3000)")
    ap.add_argument("--batch", type=int, default=2000, help="Pinocchio C++ batch size (default 2000)")
    ap.add_argument("--sim-time", type=float, default=15.0, help="free-fall duration [s] (default 15)")
    ap.add_argument("--dt", type=float, default=5e-4, help="RK4 step [s] (default 0.0005)")
    ap.add_argument("--skip-sim", action="store_true", help="skip the free-fall simulation")
    ap.add_argument("--stat", choices=("median", "min"), default="median",
                    help="statistic over the repeats (default median; min is steadier on a busy machine)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--backend", choices=("llvm", "numba"), default="llvm",
                    help="our functions: the LLVM kernels (default, what mbs.load gives) or the "
                         "numba-compiled Python source")
    args = ap.parse_args(argv)
    global STAT
    STAT = statistics.median if args.stat == "median" else min
    r = run(args)
    print(table(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
