"""The example-robot-data zoo (the `zoo` extra): every robot URDF that Pinocchio loads
imports, generates and matches Pinocchio loading the same file: M, c, inverse dynamics
and the link frames at random states to 1e-9 relative; with mimic joints (coupling
constraints) also the reduced dynamics of Pinocchio's mimic model. The default suite
checks a few robots that cover each importer feature; the full zoo is `-m slow`.
Our equations run as plain Python (jit=False): no compile wait.
"""
import importlib.metadata
import sys
from pathlib import Path

import pytest

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "tools"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from bench_urdf_zoo import (PACKAGE, check_robot, compare, frame_names,  # noqa: E402
                            generate_robot, import_robot, load_pinocchio, robot_label, table,
                            with_body_frames, worst_error, zoo_urdfs)

REL = 1e-9
# one small robot per feature: mimic, continuous joints, a link named 'ground', unphysical
# inertias (ANYmal's base: Ixx = Iyy = 0 < Izz; Allegro: triangle inequality). Bigger ones
# (iCub's -1e-20 eigenvalues, Romeo's massless chain ends, Baxter) are in the slow zoo;
# the same cases on small hand-written URDFs are in tests/mbs_urdf/test_urdf.py.
FEW = ("panda_description/panda", "double_pendulum_description/double_pendulum_continuous",
       "asr_twodof_description/TwoDofs", "anymal_b_simple_description/anymal",
       "allegro_hand_description/allegro_right_hand")


@pytest.fixture(scope="module")
def zoo():
    try:
        return {robot_label(p): p for p in zoo_urdfs()}
    except importlib.metadata.PackageNotFoundError:
        pytest.skip(f"{PACKAGE} is not installed (pip install -e .[zoo]): zoo test skipped")


def _run(paths, tmp_path, n_states):
    rows = [check_robot(p, tmp_path, n_states=n_states) for p in paths]
    print("\n" + table(rows))
    loaded = [r for r in rows if r["pinocchio"]]
    bad = {r["robot"]: worst_error(r) for r in loaded if not worst_error(r) < REL}
    print(f"{len(loaded)} robots that Pinocchio loads import and match Pinocchio to {REL:g}: "
          f"{len(loaded) - len(bad)}")
    assert not bad, bad
    return loaded


def test_few_robots(zoo, tmp_path):
    rows = _run([zoo[n] for n in FEW], tmp_path, n_states=3)
    assert len(rows) == len(FEW)
    by = {r["robot"]: r for r in rows}
    assert by["panda_description/panda"]["mimic"] == 1 and "reduced" in by["panda_description/panda"]
    assert by["asr_twodof_description/TwoDofs"]["renamed"] == 1
    assert by["allegro_hand_description/allegro_right_hand"]["unphysical"] > 0


@pytest.mark.slow
def test_whole_zoo(zoo, tmp_path):
    rows = _run(list(zoo.values()), tmp_path, n_states=3)
    assert len(rows) >= 60


def test_mimic_independent_is_pinocchio_default(zoo, tmp_path):
    """mimic='independent' drops the coupling: same coordinates as Pinocchio's default."""
    model, report, _ = import_robot(zoo["panda_description/panda"], mimic="independent")
    assert not model.constraints and report.mimic_mode == "independent" and len(report.mimic) == 1
    eq, _ = generate_robot(model, tmp_path)
    assert eq.nh == 0 and eq.nq == pin.buildModelFromUrdf(str(zoo["panda_description/panda"])).nv


def test_compiled_robot(zoo, tmp_path):
    """One robot through numba too: the compiled functions match Pinocchio as well."""
    path = zoo["double_pendulum_description/double_pendulum_continuous"]
    model, report, _ = import_robot(path)
    model = with_body_frames(model)
    eq, _ = generate_robot(model, tmp_path, jit=True)
    worst = compare(eq, load_pinocchio(path), frame_names(model, report), n_states=5, seed=3)
    assert max(worst.values()) < REL, worst
