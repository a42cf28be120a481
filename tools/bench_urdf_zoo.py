"""URDF import over the example-robot-data zoo, cross-checked with Pinocchio.

For every robot URDF of the `example-robot-data` package (PyPI, the `zoo` extra) that
Pinocchio loads: import it (mbs.urdf.import_urdf), generate the equations (timed), and
compare at random states with Pinocchio loading the same file: M (crba), c
(nonLinearEffects), inverse dynamics (rnea) and the placement of every link frame our
model keeps (bodies and points; massless links merged into joint chains have none).
Pinocchio's continuous joints use (cos, sin) for one angle; the velocities are ours.
With mimic joints (imported as coupling constraints) and where Pinocchio's mimic=True
loads the file, the reduced dynamics G^T M G, G^T c, G^T Q (G: qd = G qd_independent from
our constraint Jacobian) and the frames are also compared with Pinocchio's mimic model.

`python tools/bench_urdf_zoo.py [--robots SUBSTR ...] [--states N] [--out table.md]`
prints (and writes) one row per robot: coordinates, import and generation times [s],
worst relative errors. `--compiled` also compares the numba-compiled functions (slow:
a compile per robot).
"""
from __future__ import annotations

import argparse
import importlib.metadata
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from mbs.loader import GeneratedModel, _import_package  # noqa: E402
from mbs.model import ModelError  # noqa: E402
from mbs.symbolic import generate  # noqa: E402
from mbs.urdf import import_urdf  # noqa: E402

PACKAGE = "example-robot-data"
KEYS = ("M", "c", "Q", "P", "R")


def zoo_urdfs() -> list[Path]:
    """Every .urdf file of the installed example-robot-data (PackageNotFoundError if absent)."""
    files = importlib.metadata.files(PACKAGE) or []
    return sorted(Path(f.locate()) for f in files if str(f).endswith(".urdf"))


def robot_label(path: Path) -> str:
    """'<package folder>/<file stem>', e.g. 'panda_description/panda'."""
    return f"{path.parents[1].name}/{path.stem}"


def _rel(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.abs(a - b).max(initial=0.0) / max(1.0, float(np.abs(b).max(initial=0.0))))


def load_pinocchio(path: Path, mimic=False):
    """Pinocchio model of a URDF file, or None if Pinocchio refuses it."""
    import pinocchio as pin
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return pin.buildModelFromUrdf(str(path), mimic=mimic)
    except (RuntimeError, ValueError):
        return None


class PinMap:
    """Our coordinates <-> the configuration/velocity vectors of a Pinocchio model."""

    def __init__(self, pmodel, joints):
        self.model = pmodel
        index = {n: i for i, n in enumerate(joints)}
        self.q_slots, self.v_slots = [], []     # (pin idx_q, nq of joint, our index)
        for jid in range(1, pmodel.njoints):
            jm = pmodel.joints[jid]
            if jm.nv == 0:   # a mimic joint of a mimic model: no own coordinate
                continue
            name = pmodel.names[jid]
            if name not in index or jm.nv != 1:
                raise ModelError(f"Pinocchio joint '{name}' ({jm.shortname()}) has no coordinate of ours")
            self.q_slots.append((jm.idx_q, jm.nq, index[name]))
            self.v_slots.append((jm.idx_v, index[name]))
        self.vperm = np.array([i for _, i in sorted(self.v_slots)], dtype=np.int64)

    def q(self, ours):
        out = np.zeros(self.model.nq)
        for iq, nq, k in self.q_slots:
            if nq == 2:    # continuous: (cos, sin)
                out[iq], out[iq + 1] = np.cos(ours[k]), np.sin(ours[k])
            else:
                out[iq] = ours[k]
        return out

    def v(self, ours):
        return np.asarray(ours, float)[self.vperm]


def import_robot(path: Path, mimic="coupled"):
    """(Model as imported, ImportReport, import time [s]); warnings silenced."""
    t = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model, report = import_urdf(path, name="zoo_" + "".join(
            ch if ch.isalnum() else "_" for ch in robot_label(path)), mimic=mimic)
    return model, report, time.perf_counter() - t


def with_body_frames(model):
    """A copy of `model` with a point '<body>__frame' at every body origin."""
    from mbs.model import Model
    out = Model.from_dict(model.to_dict())
    out.name = model.name + "_frames"
    taken = {p.name for p in out.points}
    for b in out.bodies:
        name = f"{b.name}__frame"
        while name in taken:
            name += "_"
        taken.add(name)
        out.add_point(name, b.name)
    return out


def generate_robot(model, folder: Path, jit=False):
    """(GeneratedModel, generation time [s])."""
    t = time.perf_counter()
    pkg = folder / model.name
    generate(model, pkg)
    elapsed = time.perf_counter() - t
    module = _import_package(pkg, f"_mbs_zoo_{model.name}_{int(jit)}", jit)
    return GeneratedModel(module, pkg), elapsed


def frame_names(model, report):
    """{our point name: Pinocchio frame name}: body origins ('<body>__frame') and points."""
    back = {new: old for old, new in report.renamed.items()}
    link = {f"{b.name}__frame": b.name for b in model.bodies}
    return {p.name: back.get(link.get(p.name, p.name), link.get(p.name, p.name)) for p in model.points}


def link_frame_ids(pmodel, frames):
    """{our point: Pinocchio BODY frame id} (a link may share its name with a joint frame)."""
    import pinocchio as pin
    return {pt: pmodel.getFrameId(fr, pin.FrameType.BODY) for pt, fr in frames.items()}


def velocity_map(eq):
    """(G, independent, dependent, J[:, dependent]): qd = G qd[independent] keeps J qd = 0.

    The couplings are linear, so J is constant and G too (no Gdot term in c)."""
    dep = [eq.joint_index(n) for n in eq.meta.get("preferred_dependent", [])]
    ind = [i for i in range(eq.nq) if i not in dep]
    G = np.zeros((eq.nq, len(ind)))
    G[ind, np.arange(len(ind))] = 1.0
    if not dep:
        return G, ind, dep, np.zeros((0, 0))
    _, J, _ = eq.constraints(np.zeros(eq.nq), np.zeros(eq.nq))
    G[dep] = -np.linalg.solve(J[:, dep], J[:, ind])
    return G, ind, dep, J[:, dep]


def compare(eq, pmodel, frames, n_states, seed, reduced=False):
    """Worst relative errors {M, c, Q, P, R} against Pinocchio at random states.

    reduced=False: the full tree (Pinocchio's default, mimic tags ignored) at random q, qd,
    qdd. reduced=True: the coupled model on its constraint manifold, G^T M G, G^T c, G^T Q
    at qd = G v, qdd = G a against Pinocchio's mimic model (mimic=True), whose vectors are
    over the independent joints only."""
    import pinocchio as pin
    G, ind, dep, Jdep = velocity_map(eq) if reduced else (np.eye(eq.nq), list(range(eq.nq)), [], None)
    pm = PinMap(pmodel, eq.joints)
    assert sorted(int(i) for i in pm.vperm) == ind, "Pinocchio's joints differ from ours"
    inv = np.argsort(pm.vperm)      # our (independent) order -> Pinocchio's v order
    data = pmodel.createData()
    rng = np.random.default_rng(seed)
    worst = dict.fromkeys(KEYS, 0.0)
    fids = link_frame_ids(pmodel, frames)
    nu = len(ind)
    for _ in range(n_states):
        q = np.zeros(eq.nq)
        q[ind] = rng.uniform(-np.pi, np.pi, nu)
        if dep:
            h, _, _ = eq.constraints(q, np.zeros(eq.nq))
            q[dep] -= np.linalg.solve(Jdep, h)   # h is linear in q: one Newton step closes it
        qd, qdd = G @ rng.uniform(-3, 3, nu), G @ rng.uniform(-5, 5, nu)
        qp, vp, ap = pm.q(q), pm.v(qd), pm.v(qdd)
        Mp = pin.crba(pmodel, data, qp)
        Mp = (np.triu(Mp) + np.triu(Mp, 1).T)[np.ix_(inv, inv)]
        worst["M"] = max(worst["M"], _rel(G.T @ eq.mass_matrix(q) @ G, Mp))
        worst["c"] = max(worst["c"], _rel(G.T @ eq.nonlinear_terms(q, qd),
                                          pin.nonLinearEffects(pmodel, data, qp, vp)[inv]))
        worst["Q"] = max(worst["Q"], _rel(G.T @ eq.inverse_dynamics(q, qd, qdd),
                                          pin.rnea(pmodel, data, qp, vp, ap)[inv]))
        pin.framesForwardKinematics(pmodel, data, qp)
        s = eq.all_sensors(q, qd)
        for pt, fid in fids.items():
            k = eq.point_index(pt)
            worst["P"] = max(worst["P"], _rel(s["P"][k], data.oMf[fid].translation))
            worst["R"] = max(worst["R"], _rel(s["R"][k], data.oMf[fid].rotation))
    return worst


def check_robot(path: Path, folder: Path, n_states=5, seed=0, mimic="coupled", jit=False) -> dict:
    """Import, generate (timed) and compare one robot; a row of the zoo table.

    The comparison runs on a copy with a point at every body origin (the frames)."""
    pmodel = load_pinocchio(path)
    row = {"robot": robot_label(path), "pinocchio": pmodel is not None}
    if pmodel is None:
        return row
    model, report, t_import = import_robot(path, mimic)
    _, t_gen = generate_robot(model, folder, jit)       # the time `mbs.generate --urdf` takes
    model = with_body_frames(model)
    eq, _ = generate_robot(model, folder, jit)
    frames = frame_names(model, report)
    row.update(nq=eq.nq, nh=eq.nh, mimic=len(report.mimic), t_import=t_import, t_generate=t_gen,
               renamed=len(report.renamed), unphysical=len(report.unphysical))
    row["full"] = compare(eq, pmodel, frames, n_states, seed)
    if report.mimic and mimic == "coupled":
        pmimic = load_pinocchio(path, mimic=True)
        if pmimic is not None:
            row["reduced"] = compare(eq, pmimic, frames, n_states, seed, reduced=True)
    return row


def worst_error(row) -> float:
    return max([max(row[k].values()) for k in ("full", "reduced", "compiled") if k in row] + [0.0])


def table(rows) -> str:
    head = ("| robot | nq | mimic | import [s] | generate [s] | worst rel. error (full) "
            "| worst rel. error (mimic, reduced) |\n|---|---:|---:|---:|---:|---:|---:|\n")
    lines = []
    for r in rows:
        if not r["pinocchio"]:
            lines.append(f"| {r['robot']} | - | - | - | - | Pinocchio refuses the file | - |")
            continue
        red = f"{max(r['reduced'].values()):.1e}" if "reduced" in r else "-"
        lines.append(f"| {r['robot']} | {r['nq']} | {r['mimic']} | {r['t_import']:.2f} | "
                     f"{r['t_generate']:.2f} | {max(r['full'].values()):.1e} | {red} |")
    return head + "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", nargs="*", default=[], metavar="SUBSTR",
                    help="only robots whose label contains one of these")
    ap.add_argument("--states", type=int, default=5, help="random states per robot (default 5)")
    ap.add_argument("--mimic", choices=("coupled", "independent"), default="coupled")
    ap.add_argument("--compiled", action="store_true", help="also compare the numba-compiled functions (slow: a compile per robot)")
    ap.add_argument("--out", metavar="FILE", help="write the markdown table there")
    args = ap.parse_args(argv)
    from tqdm import tqdm
    try:
        paths = zoo_urdfs()
    except importlib.metadata.PackageNotFoundError:
        print(f"{PACKAGE} is not installed: pip install -e .[zoo]", file=sys.stderr)
        return 2
    paths = [p for p in paths if not args.robots or any(s in robot_label(p) for s in args.robots)]
    folder = Path(tempfile.mkdtemp(prefix="mbs_zoo_"))
    rows = []
    for p in tqdm(paths, desc="robots", file=sys.stderr):
        row = check_robot(p, folder, args.states, mimic=args.mimic)
        if args.compiled and row["pinocchio"]:   # the numba functions: same comparison
            model, report, _ = import_robot(p, args.mimic)
            model = with_body_frames(model)
            model.name += "_jit"
            eq, _ = generate_robot(model, folder, jit=True)
            t = time.perf_counter()
            row["compiled"] = compare(eq, load_pinocchio(p), frame_names(model, report), 2, seed=1)
            row["t_compile"] = time.perf_counter() - t
        rows.append(row)
    text = table(rows)
    ok = [r for r in rows if r["pinocchio"]]
    bad = [r["robot"] for r in ok if worst_error(r) >= 1e-9]
    text += (f"\n{len(ok)} robots that Pinocchio loads (of {len(rows)} files): "
             f"{len(ok) - len(bad)} match to 1e-9" + (f"; mismatch: {', '.join(bad)}" if bad else "") + "\n")
    slow = [f"{r['robot']} ({r['t_generate']:.1f} s)" for r in ok if r["nq"] <= 45 and r["t_generate"] > 3.0]
    text += "generation over 3 s with <= 45 coordinates: " + (", ".join(slow) or "none") + "\n"
    if args.compiled:
        text += "compiled (numba) vs Pinocchio, compile + 2 states [s], worst error: " + ", ".join(
            f"{r['robot']} {r['t_compile']:.1f} s {max(r['compiled'].values()):.1e}" for r in ok) + "\n"
    print(text)
    if args.out:
        Path(args.out).write_text(text)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
