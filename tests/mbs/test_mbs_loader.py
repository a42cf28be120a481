"""Stale equations, the generate CLI on a temporary registry, parameters and structural
zeros, and one numba-compiled model against the interpreted one."""
import numpy as np
import pytest

import mbs
import mbs.generate as cli
import mbs.loader as loader
from helpers import assert_close, load_interpreted, reference_for
from mbs import ModelError, StaleEquationsError
import models
from models import double_pendulum

STATE = {"arm_mass": 1.1}


def registered_walker():
    m = models.walker(name="walker_reg")
    m.body("arm").mass = STATE["arm_mass"]
    return m


models.registered_walker = registered_walker  # importable as "models:registered_walker"


@pytest.fixture
def registry(tmp_path, monkeypatch):
    """A temporary project: registry {walker_reg: models:registered_walker}, root tmp_path."""
    reg = {"walker_reg": "models:registered_walker"}
    for mod in (loader, cli):
        monkeypatch.setattr(mod, "registry", lambda: reg)
        monkeypatch.setattr(mod, "project_root", lambda: tmp_path)
    monkeypatch.setitem(STATE, "arm_mass", 1.1)
    return tmp_path


def test_missing_equations(registry):
    with pytest.raises(StaleEquationsError, match="python -m mbs.generate walker_reg"):
        mbs.load("walker_reg", jit=False)


def test_unknown_registered_name(registry):
    with pytest.raises(ModelError, match="nosuchmodel"):
        loader.build_registered("nosuchmodel")


def test_stale_equations_and_cli(registry, capsys):
    assert cli.main(["walker_reg", "-q"]) == 0
    assert (registry / "generated" / "walker_reg" / "metadata.json").exists()
    assert cli.main(["--check", "-q"]) == 0
    eq = mbs.load("walker_reg", jit=False)  # current: loads
    assert eq.nq == 19
    STATE["arm_mass"] = 1.3  # the description changes, the files do not
    with pytest.raises(StaleEquationsError, match="python -m mbs.generate walker_reg") as err:
        mbs.load("walker_reg", jit=False)
    assert "another description" in str(err.value)
    stale = mbs.load("walker_reg", jit=False, check=False)  # explicitly unchecked
    assert stale.params[stale.param_index("m_arm")] == 1.1
    assert cli.main(["--check", "-q"]) == 1
    assert "metadata.json" in capsys.readouterr().out
    assert cli.main(["walker_reg", "-q"]) == 0  # regenerate: fresh again
    assert cli.main(["--check", "-q"]) == 0
    assert mbs.load("walker_reg", jit=False).params[eq.param_index("m_arm")] == 1.3


def test_params_and_structural_zeros():
    model = models.walker()
    eq = load_interpreted(model)
    zeros = eq.meta["structural_zeros"]
    assert "l_waist_y" in zeros and "In_shank_l_xy" in zeros and "m_waist" not in zeros
    for name in zeros:
        assert eq.params[eq.param_index(name)] == 0.0
    with pytest.raises(ModelError, match="l_waist_y"):
        eq.with_params(l_waist_y=0.01)
    p = eq.params.copy()
    p[eq.param_index("In_shank_l_xy")] = 1e-3
    with pytest.raises(ModelError, match="In_shank_l_xy"):
        eq.check_params(p)
    with pytest.raises(ModelError, match="parameters"):
        eq.check_params(p[:-1])
    with pytest.raises(ModelError, match="nosuch"):
        eq.with_params(nosuch=1.0)
    # non-zero parameters are read at run time: same as regenerating with the new values
    p = eq.with_params(m_thigh_l=2.5, l_shank_r_z=-0.2, In_waist_xy=0.003, d_arm_z=0.3,
                       dpt_hand_z=-0.3, g_z=-9.7)
    model.body("thigh_l").mass = 2.5
    model.body("shank_r").com[2] = -0.2
    model.body("waist").inertia[0, 1] = model.body("waist").inertia[1, 0] = 0.003
    model.body("arm").anchor[2] = 0.3
    model.point("hand").position[2] = -0.3
    model.gravity[2] = -9.7
    ref = reference_for(model, eq)
    rng = np.random.default_rng(3)
    q, qd = rng.normal(size=eq.nq), rng.normal(size=eq.nq)
    assert_close(eq.mass_matrix(q, p), ref.mass_matrix(q), what="M with params")
    assert_close(eq.nonlinear_terms(q, qd, params=p), ref.nonlinear_terms(q, qd), what="c with params")
    assert_close(eq.sensor("hand", q, qd, p)["P"], ref.point("hand", q, qd)["P"], what="hand P")
    assert not np.allclose(eq.mass_matrix(q), ref.mass_matrix(q))  # defaults differ


def test_jit_matches_interpreted(tmp_path):
    model = double_pendulum()
    model.gravity = np.array([0.3, -0.2, -9.81])
    compiled = mbs.load(model, jit=True, folder=tmp_path / "jit")
    plain = mbs.load(model, jit=False, folder=tmp_path / "plain")
    rng = np.random.default_rng(11)
    for _ in range(5):
        q, qd, qdd = rng.normal(size=2), rng.normal(size=2), rng.normal(size=2)
        frc, trq = rng.normal(size=(2, 3)), rng.normal(size=(2, 3))
        assert np.array_equal(compiled.mass_matrix(q), plain.mass_matrix(q))
        assert np.array_equal(compiled.nonlinear_terms(q, qd, frc, trq),
                              plain.nonlinear_terms(q, qd, frc, trq))
        assert np.array_equal(compiled.inverse_dynamics(q, qd, qdd, frc, trq),
                              plain.inverse_dynamics(q, qd, qdd, frc, trq))
        a, b = compiled.sensor("tip", q, qd), plain.sensor("tip", q, qd)
        for key in a:
            assert np.array_equal(a[key], b[key]), key
    # really compiled by numba
    assert hasattr(compiled.compiled.mass_matrix, "signatures")
    assert compiled.compiled.mass_matrix.signatures
