"""Bad input and faults in the simulator: time arguments, run data, hooks that write
NaN or raise, signals, unwritable or reused run folders, strict JSON records, gimbal
lock. Each case asserts the error type and that the message names the argument, the
hook output and coordinate, or the folder; and that the run folder keeps the record."""
import json
import math
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sim_models as sm
from mbs.data import MbsData
from mbs.dirdyn import INTEGRATORS, SimulationError, check_time_arguments, simulate
from mbs.hooks import Hooks
from mbs.model import Model, ModelError
from mbs.results import RUNNING, RunFolderError, load_run

HERE = Path(__file__).resolve().parent


def passive():
    """The hook set of tests/sim (sim_models.hooks) with every force off: a passive
    pendulum whose runs share the one compiled loop of the linked pendulum and these
    hooks with the other simulator tests (a hook-free Hooks() compiles a loop of its own;
    the gimbal-lock run below keeps that path)."""
    return sm.hooks(sm.user())


def strict_load(path):
    """json.loads that rejects NaN / Infinity, as jq and browsers do."""
    def reject(token):
        raise ValueError(f"{path}: non-standard JSON constant {token}")
    return json.loads(Path(path).read_text(), parse_constant=reject)


# ---- 4. time arguments --------------------------------------------------------------------
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 5),
                    st.just(0.0), st.just(1e-3), st.sampled_from(["0.1", None, True]))


@given(t_end=numbers, dt=numbers, save_every=st.one_of(st.integers(-2, 3), st.floats(0, 2),
                                                        st.just(True)),
       integrator=st.sampled_from(list(INTEGRATORS) + ["RK4", "Euler", "dop853", "rk5", "", 4]))
@settings(max_examples=300, deadline=None)
def test_time_arguments_are_named(t_end, dt, save_every, integrator):
    def number(x):
        return isinstance(x, (int, float)) and not isinstance(x, bool)
    dt_ok = number(dt) and math.isfinite(dt) and dt > 0
    t_ok = number(t_end) and math.isfinite(t_end) and t_end >= 0 and (
        t_end == 0 or dt_ok and dt <= t_end * (1 + 1e-12))
    se_ok = isinstance(save_every, int) and not isinstance(save_every, bool) and save_every >= 1
    int_ok = isinstance(integrator, str) and integrator.lower() in [i.lower() for i in INTEGRATORS]
    if dt_ok and t_ok and se_ok and int_ok:
        _, _, _, name = check_time_arguments(0.0, t_end, dt, save_every, integrator)
        assert name in INTEGRATORS and name.lower() == integrator.lower()
        return
    with pytest.raises(ModelError) as err:
        check_time_arguments(0.0, t_end, dt, save_every, integrator)
    msg = str(err.value)
    first_bad = ("dt=" if not dt_ok else "t_end=" if not t_ok else "save_every=" if not se_ok
                 else "integrator=")
    assert msg.startswith(first_bad) or (first_bad == "t_end=" and msg.startswith("dt=")), msg


def test_simulate_checks_time_before_running(load):
    eq = load(sm.linked_pendulum())
    for kwargs, expect in ((dict(dt=0.0), "dt=0.0 must be a finite number > 0"),
                           (dict(dt=math.inf), "dt=inf"), (dict(dt=math.nan), "dt=nan"),
                           (dict(dt=2.0, t_end=1.0), "dt=2.0 is longer than the run"),
                           (dict(t_end=math.nan), "t_end=nan must be a finite number"),
                           (dict(save_every=0), "save_every=0 must be an integer >= 1"),
                           (dict(integrator="RK5"), "integrator='RK5' is not known")):
        with pytest.raises(ModelError, match=expect.replace("(", r"\(").replace(".", r"\.")):
            simulate(MbsData(eq), passive(), **kwargs)
    run = simulate(MbsData(eq), passive(), t_end=0.01, dt=1e-3, integrator="RK4")  # any case
    assert run.meta["integrator"] == "rk4" and len(run.t) == 11


def test_run_data_of_the_wrong_shape_is_named(load):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q = np.zeros(3)
    with pytest.raises(ModelError, match=r"data\.q must be a float64 array of shape \(2,\)"):
        simulate(data, passive(), t_end=0.01, dt=1e-3)
    data = MbsData(eq)
    data.qd[1] = np.nan
    with pytest.raises(ModelError, match=r"data\.qd\[j2\] = nan is not finite"):
        simulate(data, passive(), t_end=0.01, dt=1e-3)
    with pytest.raises(ModelError, match=r"hooks\.channels\['grf'\]"):
        simulate(MbsData(eq), Hooks(channels={"grf": 0}), t_end=0.01, dt=1e-3)


# ---- 6. the NaN guard names the hook output and the coordinate ------------------------------
def nan_link_forces(t, Z, Zd, ux, user, Fl):
    Fl[0] = np.nan if t >= 0.0105 else 1.0


def nan_derivatives(t, q, qd, ux, user, uxd):
    uxd[0] = np.inf if t >= 0.0105 else 0.0


def nan_driven(t, user, qc, qdc, qddc):
    qc[0], qdc[0] = 0.1, 0.0
    qddc[0] = np.nan if t >= 0.0105 else 0.0


@pytest.mark.parametrize("hooks, driven, expect", [
    (Hooks(link_forces=nan_link_forces), False, "link_forces wrote Fl[spring] = nan at t=0.0105 s"),
    (Hooks(derivatives=nan_derivatives, n_ux=1), False, "derivatives wrote uxd[0] = inf at t=0.0105 s"),
    (Hooks(driven_joints=nan_driven), True, "driven_joints wrote qddc[j2] = nan at t=0.0105 s"),
])
def test_nan_guard_names_each_hook_output(load, tmp_path, hooks, driven, expect):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q[:] = [0.3, 0.1]
    if driven:
        data.drive("j2")
    with pytest.raises(SimulationError) as err:
        simulate(data, hooks, t_end=0.05, dt=1e-3, out=tmp_path / "run")
    assert expect in str(err.value)  # found in the RK4 stage at t + dt/2 of step 10
    run = load_run(tmp_path / "run")
    assert len(run.t) == 11 and np.all(np.isfinite(run.q)) and expect in run.stop_reason


# ---- 1. exceptions in hooks and signals: the record is kept ----------------------------------
def raising_joint_forces(t, q, qd, ux, user, Qq):
    if t >= 0.02:
        raise ValueError("sensor 3 unplugged")
    Qq[0] = -q[0]


def test_exception_in_a_hook_keeps_the_record(load, tmp_path):
    eq = load(sm.linked_pendulum())
    data = MbsData(eq)
    data.q[:] = [0.3, 0.1]
    with pytest.raises(SimulationError) as err:
        simulate(data, Hooks(joint_forces=raising_joint_forces), t_end=1.0, dt=1e-3, out=tmp_path / "r")
    msg = str(err.value)
    assert "hook joint_forces" in msg and "ValueError: sensor 3 unplugged" in msg
    assert isinstance(err.value.__cause__, ValueError)
    run = load_run(tmp_path / "r")
    assert run.t[-1] == pytest.approx(0.019) and len(run.t) == 20  # rows before the raise
    assert run.stop_reason.startswith("exception in hook joint_forces: ValueError")
    assert run.meta["final_state"]["t"] == run.t[-1] and data.t == run.t[-1]
    assert np.array_equal(run.meta["final_state"]["q"], run.q[-1])


CHILD = textwrap.dedent("""
    import sys, time
    sys.path[:0] = [{here!r}, {root!r}]
    import numpy as np
    import mbs, sim_models as sm
    from mbs.data import MbsData
    from mbs.dirdyn import simulate
    from mbs.hooks import Hooks

    def slow_forces(t, q, qd, ux, user, Qq):
        time.sleep(2e-4)
        Qq[0] = -q[0]

    eq = mbs.load(sm.linked_pendulum(), folder={models!r})
    data = MbsData(eq)
    data.q[:] = [0.3, 0.1]
    if {python}:
        hooks, save_every = Hooks(joint_forces=slow_forces), 1
    else:
        hooks, save_every = sm.hooks(sm.user(K=1.0)), 100
    # compiles or loads everything the run below uses (same options, recorded to disk), so
    # the signal lands in the run (under load the run's first compile could still be going
    # when the signal came, and the child then ran on past the test's timeout)
    simulate(MbsData(eq), hooks, t_end=0.01, dt=1e-3, save_every=save_every,
             out={out!r} + "_warmup", chunk_steps=20000)
    print("ready", flush=True)
    simulate(data, hooks, t_end=1e4, dt=1e-3, save_every=save_every, out={out!r},
             chunk_steps=20000)
""")


@pytest.mark.parametrize("sig, python", [(signal.SIGINT, True), (signal.SIGTERM, False)],
                         ids=["SIGINT-python-hooks", "SIGTERM-compiled-hooks"])
def test_signal_during_a_run_keeps_the_record(load, model_dir, tmp_path, sig, python):
    load(sm.linked_pendulum())  # compiled (and cached) before the child starts
    if not python:  # the compiled loop of these hooks, cached for the child
        simulate(MbsData(load(sm.linked_pendulum())), sm.hooks(sm.user()), t_end=0.01, dt=1e-3)
    out = tmp_path / "run"
    script = CHILD.format(here=str(HERE), root=str(HERE.parents[1]), models=str(model_dir),
                          python=python, out=str(out))
    # the child gets SIGINT's default disposition: were it ignored in the test process, the
    # child would inherit that across exec and Python would install no KeyboardInterrupt
    # handler (the full suite hung here so: its children had SIGINT in their ignored mask)
    inherited = signal.getsignal(signal.SIGINT)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert child.stdout.readline() == "ready\n", child.stderr.read()  # after the warm-up run
    deadline = time.time() + 240
    while not (out / "meta.json").exists():  # written before the first step
        assert child.poll() is None, child.stderr.read()
        assert time.time() < deadline, "the child never started its run"
        time.sleep(0.2)
    assert strict_load(out / "meta.json")["stop_reason"] == RUNNING
    time.sleep(1.5)
    child.send_signal(sig)
    try:
        _, err = child.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        child.kill()
        raise AssertionError(f"the child ignored {signal.Signals(sig).name} (test process "
                             f"SIGINT disposition: {inherited})") from None
    assert child.returncode != 0
    name = signal.Signals(sig).name
    assert f"interrupted ({name})" in err and "rows recorded up to" in err
    run = load_run(out)
    meta = strict_load(out / "meta.json")
    assert meta["stop_reason"] == f"interrupted ({name})"
    assert len(run.t) > 5 and np.all(np.diff(run.t) > 0) and np.all(np.isfinite(run.q))
    assert meta["final_state"]["t"] == run.t[-1] and meta["t_stop"] == run.t[-1]
    assert np.array_equal(meta["final_state"]["q"], run.q[-1])


# ---- 1. run folders: unwritable, reused -----------------------------------------------------
def test_unwritable_out_fails_before_the_run(load, tmp_path):
    eq = load(sm.linked_pendulum())
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    for out in (blocker, blocker / "sub"):
        with pytest.raises(RunFolderError) as err:
            simulate(MbsData(eq), passive(), t_end=0.01, dt=1e-3, out=out)
        assert f"out={out}" in str(err.value)
    assert blocker.read_text() == "not a folder"


def test_reused_out_folder_holds_only_the_new_run(load, tmp_path):
    eq = load(sm.linked_pendulum())
    out = tmp_path / "run"
    simulate(MbsData(eq), passive(), t_end=0.02, dt=1e-3, out=out)
    (out / "summary.json").write_text("{}")
    (out / "plot.png").write_bytes(b"old")
    (out / "notes.txt").write_text("mine")
    simulate(MbsData(eq), passive(), t_end=0.01, dt=1e-3, out=out)
    assert sorted(p.name for p in out.iterdir()) == ["data.npz", "meta.json", "notes.txt"]
    assert len(load_run(out).t) == 11


# ---- 8. strict JSON -----------------------------------------------------------------------
def test_meta_json_is_strict(load, tmp_path):
    eq = load(sm.linked_pendulum())
    meta = {"limit_low": -math.inf, "limit_up": math.inf, "missing": math.nan,
            "nested": {"values": [1.0, math.nan, np.float64(-np.inf)]}}
    simulate(MbsData(eq), passive(), t_end=0.01, dt=1e-3, out=tmp_path / "r", meta=meta)
    back = strict_load(tmp_path / "r" / "meta.json")
    assert back["limit_low"] == "-Infinity" and back["limit_up"] == "Infinity"
    assert back["missing"] == "NaN" and back["nested"]["values"] == [1.0, "NaN", "-Infinity"]
    assert float(back["limit_low"]) == -math.inf  # readable back as a float


# ---- 9. gimbal lock in a run --------------------------------------------------------------
def free_body(name="sim_free"):
    m = Model(name)
    m.add_body("box", joints=[("FB_T1", "T1"), ("FB_T2", "T2"), ("FB_T3", "T3"),
                              ("FB_R1", "R1"), ("FB_R2", "R2"), ("FB_R3", "R3")],
               mass=2.0, com=(0.0, 0.0, 0.0), inertia=np.diag([0.05, 0.07, 0.09]))
    return m


def test_gimbal_lock_in_a_run_names_the_joints(load, tmp_path):
    eq = load(free_body())
    data = MbsData(eq)
    data.set(FB_R2=np.pi / 2)
    with pytest.raises(SimulationError) as err:
        simulate(data, Hooks(), t_end=0.01, dt=1e-3, out=tmp_path / "r")
    msg = str(err.value)
    assert "FB_R1 and FB_R3" in msg and "gimbal lock: FB_R2 = 90 deg" in msg
    assert "FB_R1 and FB_R3" in load_run(tmp_path / "r").stop_reason
