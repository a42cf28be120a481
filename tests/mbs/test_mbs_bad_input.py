"""Bad input to mbs: model names, model files of the wrong types, argument arrays of the
wrong shape or dtype, hand-edited generated files, and singular (gimbal-lock) states.
Each case asserts the error type and that the message names the offending item."""
import json
import shutil
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mbs
import mbs.generate as cli
from mbs import Model, ModelError, StaleEquationsError
from mbs.loader import SingularConfigurationError, SingularConfigurationWarning, project_root
from mbs.model import check_model_name
from mbs.singular import aligned_axes

import models

SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def floating_body(name="float1"):
    """One free body on the Euler-angle floating base T1 T2 T3 R1 R2 R3."""
    m = Model(name)
    m.add_body("box", joints=[("FB_T1", "T1"), ("FB_T2", "T2"), ("FB_T3", "T3"),
                              ("FB_R1", "R1"), ("FB_R2", "R2"), ("FB_R3", "R3")],
               mass=2.0, com=(0.01, 0.02, 0.03), inertia=np.diag([0.05, 0.07, 0.09]))
    m.add_point("corner", "box", (0.1, 0.1, -0.1))
    return m


@pytest.fixture(scope="module")
def float_eq(tmp_path_factory):
    return mbs.load(floating_body(), folder=tmp_path_factory.mktemp("float"), jit=False)


@pytest.fixture(scope="module")
def walker_eq():
    return mbs.load("coman_groundwalker", jit=False)


# ---- 2. model names are identifiers, nothing outside the output folder is touched --------
@given(st.text(max_size=12))
@settings(max_examples=200, deadline=None)
def test_model_name_must_be_an_identifier(name):
    if name.isidentifier() and not name.startswith("__"):
        assert check_model_name(name) == name
    else:
        with pytest.raises(ModelError, match="must be a Python identifier") as err:
            check_model_name(name)
        assert repr(name) in str(err.value)


@pytest.mark.parametrize("name", ["..", "../x", "a/b", ".", "x.y", "1abc", ""])
def test_generate_cli_refuses_a_path_as_name(tmp_path, capsys, name):
    out = tmp_path / "out"
    out.mkdir()
    keep = [tmp_path / "keep.py", tmp_path / "keep.json", out / "keep.json"]
    for path in keep:
        path.write_text("user file\n")
    src = tmp_path / "src.json"
    models.double_pendulum().save(src)
    assert cli.main(["--json", str(src), "--name", name, "--out", str(out), "-q"]) == 2
    assert "must be a Python identifier" in capsys.readouterr().err
    assert all(p.read_text() == "user file\n" for p in keep)
    assert sorted(p.name for p in out.iterdir()) == ["keep.json"]


def test_generate_cli_keeps_a_foreign_folder(tmp_path, capsys):
    out = tmp_path / "out"
    (out / "mine").mkdir(parents=True)
    (out / "mine" / "notes.json").write_text("{}\n")
    src = tmp_path / "src.json"
    models.double_pendulum().save(src)
    assert cli.main(["--json", str(src), "--name", "mine", "--out", str(out), "-q"]) == 2
    err = capsys.readouterr().err
    assert "is not a generated model folder" in err and "mine" in err
    assert (out / "mine" / "notes.json").read_text() == "{}\n"


# ---- 5. a model generated from a file loads by name (or the error says how) ----------------
def test_model_generated_from_a_file_loads_by_name(tmp_path, capsys):
    src = tmp_path / "src.json"
    models.double_pendulum().save(src)
    out = tmp_path / "gen"
    assert cli.main(["--json", str(src), "--name", "mypend", "--out", str(out)]) == 0
    assert f"mbs.load('mypend', folder='{out}')" in capsys.readouterr().out
    eq = mbs.load("mypend", folder=out, jit=False)
    reference = mbs.load(models.double_pendulum(), folder=tmp_path / "ref", jit=False)
    q = np.array([0.3, -0.7])
    assert np.array_equal(eq.mass_matrix(q), reference.mass_matrix(q))
    with pytest.raises(StaleEquationsError) as err:
        mbs.load("mypend")  # not registered, not in the project's generated/
    msg = str(err.value)
    assert "'mypend' is not registered" in msg and "--urdf FILE --name mypend" in msg
    assert "mbs.load('mypend', folder='DIR')" in msg


# ---- 5. hand-edited generated files ---------------------------------------------------------
def _copy_generated(tmp_path, name="coman_groundwalker"):
    shutil.copytree(project_root() / "generated" / name, tmp_path / name,
                    ignore=shutil.ignore_patterns("__pycache__"))
    return tmp_path / name


def test_edited_default_params_are_an_error(tmp_path):
    pkg = _copy_generated(tmp_path)
    mbs.load("coman_groundwalker", folder=tmp_path, jit=False)  # unedited: loads
    meta = json.loads((pkg / "metadata.json").read_text())
    k = meta["params"].index("m_Waist")  # a mass: doubles entries of M
    meta["param_values"][k] *= 2.0
    (pkg / "metadata.json").write_text(json.dumps(meta, indent=1) + "\n")
    with pytest.raises(StaleEquationsError) as err:
        mbs.load("coman_groundwalker", folder=tmp_path, jit=False)
    msg = str(err.value)
    assert "metadata.json" in msg and "edited by hand" in msg and "python -m mbs.generate" in msg


def test_edited_generated_code_is_an_error(tmp_path):
    pkg = _copy_generated(tmp_path)
    path = pkg / "mass_matrix.py"
    path.write_text(path.read_text().replace("M[0, 0] = ", "M[0, 0] = 2.0 * ", 1))
    with pytest.raises(StaleEquationsError, match=r"mass_matrix\.py differs .*python -m mbs\.generate"):
        mbs.load("coman_groundwalker", folder=tmp_path, jit=False)
    (pkg / "hashes.json").unlink()
    with pytest.raises(StaleEquationsError, match=r"hashes\.json is missing"):
        mbs.load("coman_groundwalker", folder=tmp_path, jit=False)


def test_extra_file_in_generated_folder_is_an_error(tmp_path):
    pkg = _copy_generated(tmp_path)
    (pkg / "extra.py").write_text("x = 1\n")
    with pytest.raises(StaleEquationsError, match=r"extra\.py"):
        mbs.load("coman_groundwalker", folder=tmp_path, jit=False)


# ---- 3. shapes and dtypes at the allocating wrappers' boundary ------------------------------
shapes = st.lists(st.integers(0, 12), min_size=0, max_size=3).map(tuple)
dtypes = st.sampled_from([np.float64, np.float32, np.int64, np.int32, np.bool_, np.complex128,
                          np.str_, object])


@given(shape=shapes, dtype=dtypes)
@SETTINGS
def test_wrapper_checks_shape_and_dtype_of_q(walker_eq, shape, dtype):
    eq = walker_eq
    q = np.zeros(shape, dtype=dtype) if dtype is not object else np.full(shape, None, dtype=object)
    ok = shape == (eq.nq,) and np.dtype(dtype).kind in "iuf"
    if ok:
        assert np.array_equal(eq.mass_matrix(q), eq.mass_matrix(np.zeros(eq.nq)))
        return
    with pytest.raises(ModelError, match=r"mass_matrix: argument q ") as err:
        eq.mass_matrix(q)
    assert f"{eq.nq}" in str(err.value) or "real numbers" in str(err.value)


@given(which=st.sampled_from(["q", "qd", "frc", "trq", "params"]), shape=shapes)
@SETTINGS
def test_wrapper_names_the_wrong_argument(walker_eq, which, shape):
    eq = walker_eq
    good = dict(q=np.zeros(eq.nq), qd=np.zeros(eq.nq), frc=np.zeros((eq.nbody, 3)),
                trq=np.zeros((eq.nbody, 3)), params=eq.params)
    if shape == good[which].shape:
        return
    args = dict(good, **{which: np.zeros(shape)})
    with pytest.raises(ModelError, match=fr"argument {which} has shape|expects \d+ parameters"):
        eq.nonlinear_terms(**args)


def test_empty_q_is_refused(walker_eq):
    with pytest.raises(ModelError, match=r"argument q has shape \(0,\), model 'coman_groundwalker' needs \(9,\)"):
        walker_eq.mass_matrix([])


@pytest.mark.parametrize("bad, what", [
    (np.zeros((3, 3)), r"argument M has shape \(3, 3\)"),
    (np.zeros((9, 9), dtype=np.int64), "argument M must be a float64 array"),
    (np.zeros((9, 18))[:, ::2], "argument M must be C-contiguous"),
])
def test_check_arguments_for_in_place_calls(walker_eq, bad, what):
    eq = walker_eq
    eq.check_arguments("mass_matrix", np.zeros(eq.nq), eq.params, np.zeros((eq.nq, eq.nq)))
    with pytest.raises(ModelError, match=what):
        eq.check_arguments("mass_matrix", np.zeros(eq.nq), eq.params, bad)
    with pytest.raises(ModelError, match="no generated function 'mas_matrix'"):
        eq.shapes("mas_matrix")


# ---- 7. types in model files --------------------------------------------------------------
WRONG = st.sampled_from(["1kg", "no", None, [], {}, True, [1, 2], "0.1"])


def _fields(d, prefix=""):
    """(path, key container, key) of every leaf and list field of a to_dict() form."""
    out = []
    items = d.items() if isinstance(d, dict) else enumerate(d)
    for k, v in items:
        path = f"{prefix}.{k}" if isinstance(d, dict) else f"{prefix}[{k}]"
        if isinstance(d, dict):
            out.append((path, d, k))
        if isinstance(v, (dict, list)) and not (isinstance(v, list) and v and not isinstance(v[0], (dict, list))):
            out += _fields(v, path)
    return out


@given(data=st.data())
@SETTINGS
def test_model_json_wrong_types_name_the_field(tmp_path_factory, data):
    d = models.walker().to_dict()
    fields = [f for f in _fields(d) if not isinstance(f[1][f[2]], list) or f[2] in
              ("gravity", "anchor", "com", "position", "inertia", "bodies", "joints")]
    path, holder, key = data.draw(st.sampled_from(fields))
    old = holder[key]
    value = data.draw(WRONG)
    same_type = (type(value) is type(old) and not isinstance(value, (list, dict))) or (
        value is None and key in ("point1", "point2", "joint", "master"))
    empty_list = value == [] and key in ("bodies", "joints", "points", "links", "constraints",
                                         "unphysical_ok")
    if same_type or empty_list or (isinstance(old, float) and type(value) is int):
        return
    holder[key] = value
    file = tmp_path_factory.mktemp("json") / "m.json"
    file.write_text(json.dumps(d))
    with pytest.raises(ModelError) as err:
        Model.load(file)
    msg = str(err.value)
    # the field by name: ".key", "'key'", or an item of it ("bodies[0] must be an object")
    named = f".{key}" in msg or f"'{key}'" in msg or msg.split(": ")[-1].startswith(f"{key}[")
    assert str(file) in msg and named, (path, value, msg)


def test_model_json_examples_of_the_issue(tmp_path):
    d = models.walker().to_dict()
    for field, value, expect in (("freeze_locked", "no", "model.freeze_locked must be true or false"),):
        bad = dict(d, **{field: value})
        (tmp_path / "a.json").write_text(json.dumps(bad))
        with pytest.raises(ModelError, match=expect):
            Model.load(tmp_path / "a.json")
    d["bodies"][1]["mass"] = "1kg"
    d["bodies"][2]["joints"][0]["q0"] = "0.1"
    (tmp_path / "b.json").write_text(json.dumps(d))
    with pytest.raises(ModelError, match=r"bodies\[1\] \('\w+'\)\.mass must be a number, got '1kg'"):
        Model.load(tmp_path / "b.json")
    d["bodies"][1]["mass"] = 1.0
    (tmp_path / "b.json").write_text(json.dumps(d))
    with pytest.raises(ModelError, match=r"joints\[0\] \('\w+'\)\.q0 must be a number, got '0.1'"):
        Model.load(tmp_path / "b.json")


def test_binary_truncated_and_missing_model_files(tmp_path):
    good = tmp_path / "good.json"
    models.walker().save(good)
    (tmp_path / "bin.json").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe")
    (tmp_path / "cut.json").write_text(good.read_text()[:200])
    for name, expect in (("bin.json", "not a text"), ("cut.json", "not valid JSON"),
                         ("none.json", "cannot read the model file")):
        with pytest.raises(ModelError, match=expect) as err:
            Model.load(tmp_path / name)
        assert name in str(err.value)


# ---- 9. gimbal lock of the Euler-angle floating base ---------------------------------------
def test_gimbal_lock_names_the_aligned_joints(float_eq):
    eq = float_eq
    q = np.zeros(eq.nq)
    q[eq.joint_index("FB_R1")], q[eq.joint_index("FB_R3")] = 0.4, -0.2
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        M = eq.mass_matrix(q)  # pitch 0: regular, no warning
    assert np.linalg.cond(M) < 1e4
    q[eq.joint_index("FB_R2")] = np.pi / 2
    with pytest.warns(SingularConfigurationWarning) as rec:
        M = eq.mass_matrix(q)
    msg = str(rec[0].message)
    assert "FB_R1 and FB_R3" in msg and "FB_R2 = 90 deg" in msg and "'box'" in msg
    assert np.linalg.cond(M) > 1e12  # independent check: M really is singular there
    with pytest.raises(SingularConfigurationError, match="FB_R1 and FB_R3"):
        eq.forward_dynamics(q, np.zeros(eq.nq))


@given(pitch=st.floats(-np.pi, np.pi), roll=st.floats(-3, 3), yaw=st.floats(-3, 3))
@settings(max_examples=60, deadline=None)
def test_aligned_axes_exactly_at_the_singular_pitch(pitch, roll, yaw):
    """Reference: the angular velocity columns of R1 R2 R3 are x, Rx(r) y, Rx(r) Ry(p) z;
    the first and last are parallel iff cos(pitch) = 0."""
    model = floating_body()
    found = aligned_axes(model, {"FB_R1": roll, "FB_R2": pitch, "FB_R3": yaw}, tol=1e-6)
    singular = abs(np.cos(pitch)) < 1e-6
    assert bool(found) == singular
    if found:
        assert (found[0].first, found[0].second) == ("FB_R1", "FB_R3")
        assert np.isclose(found[0].sin_angle, abs(np.cos(pitch)), atol=1e-12)
