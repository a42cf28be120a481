"""Issue 13: the SkyWalker muscle experiments (coman_model.experiments, tools/simulate.py),
the report figures (tools/plot_run.py --figure), the animation (tools/animate.py) and the
multi-rate study (tools/multirate.py).

One short hfl-ramp run through the CLI is shared by the module (the loop compiles once,
about a minute cold; the runs themselves take a fraction of a second)."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from controller.params import MUSCLE_NAMES
from coman_model import experiments, interface
from mbs.dirdyn import simulate
from mbs.results import load_run
from tests.tools.test_tools_bad_input import tool as tool_module

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
#: the short hfl-ramp of the tests: rest 2 s (the hung robot settles), ramp 2 s, plateau 1 s
RAMP = dict(rest=2.0, ramp=2.0, hold=1.0)
T_PLATEAU = (4.5, 5.0)
T_REST = (1.5, 2.0)
#: the channels issue 13 asks of every run: name -> width (n_act = 6 sagittal SEAs here)
ISSUE_CHANNELS = {"torque_ref": 6, "joint_torque": 6, "grf": 2, "stimulation": 14,
                  "activation": 14, "l_ce": 14, "muscle_force": 14, "stance": 2,
                  "waist_pos": 3, "trunk_angle": 1}


def tool(*args, timeout=600):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True,
                          cwd=ROOT, timeout=timeout)


@pytest.fixture(scope="module")
def ramp_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hfl_ramp")
    r = tool(TOOLS / "simulate.py", "hfl-ramp", "--rest-time", RAMP["rest"], "--ramp-time",
             RAMP["ramp"], "--plateau-time", RAMP["hold"], "--t-end", T_PLATEAU[1], "--out", out)
    assert r.returncode == 0, r.stderr
    return out


def _mean(run, name, window, cols):
    sel = (run.t > window[0]) & (run.t <= window[1])
    return run[name][sel][:, cols].mean(axis=0)


# ---- the stimulation profile (no simulation) ---------------------------------------------
def test_trapezoid_profile_matches_numpy_interpolation():
    traps = [experiments.trapezoid("left", "HFL", 1.0, 0.5, 0.25),
             experiments.trapezoid("right", "SOL", 1.2, 0.3, 0.0, high=0.6)]
    times, stim = experiments.profile(traps)
    t = np.linspace(-0.5, 3.0, 701)
    # independent reference: each muscle's trapezoid by np.interp on its own four corners
    ref = np.full((t.size, 14), 0.01)
    ref[:, 7 + MUSCLE_NAMES.index("HFL")] = np.interp(t, [1.0, 1.5, 1.75, 2.25], [0.01, 1, 1, 0.01])
    ref[:, MUSCLE_NAMES.index("SOL")] = np.interp(t, [1.2, 1.5, 1.5, 1.8], [0.01, 0.6, 0.6, 0.01])
    got = np.array([[np.interp(x, times, stim[:, i]) for i in range(14)] for x in t])
    np.testing.assert_allclose(got, ref, atol=1e-12)
    # the compiled evaluation of the user block gives the same values
    user = np.zeros(experiments.EXP0 + experiments.EXP_W)
    experiments.fill_block(user, _FakeEq(), times, stim, [])
    out = np.zeros(14)
    for x, row in zip(t, ref):
        experiments.profile_at(user, x, out)
        np.testing.assert_allclose(out, row, atol=1e-12)


class _FakeEq:
    name = "fake"
    points = ["l_ankle"]

    def point_index(self, name):
        return self.points.index(name)


def test_sweep_order_and_timing():
    data, hooks, meta = experiments.muscle_sweep(rest=1.0, ramp=0.5, hold=0.5, gap=0.25)
    traps = meta["experiment"]["trapezoids"]
    assert [MUSCLE_NAMES[p["index"] - 7] for p in traps] == list(experiments.SWEEP_ORDER)
    assert all(p["index"] >= 7 for p in traps)  # left leg
    starts = [p["t_start"] for p in traps]
    np.testing.assert_allclose(np.diff(starts), 2 * 0.5 + 0.5 + 0.25)
    assert meta["experiment"]["t_end"] == pytest.approx(starts[-1] + 1.5 + experiments.GAP)


def test_bad_settings_are_named():
    with pytest.raises(ValueError, match="unknown muscle 'XYZ'"):
        experiments.trapezoid("left", "XYZ", 0.0)
    with pytest.raises(ValueError, match="muscle_dt 0.0003 s must be > 0 and divide"):
        experiments.config_for(1e-3, 3e-4)
    with pytest.raises(ValueError, match="no point 'l_knee_cap'"):
        experiments.hfl_push(pushes=[experiments.push(1.0, -5.0, point="l_knee_cap")])
    with pytest.raises(ValueError, match="held joint 'WaistSag'"):
        experiments.hfl_ramp(held=["WaistSag"])


def test_walk_record_has_the_issue_channels():
    """The walk's record hook writes exactly the widths of interface.channels, and the
    new channels hold the controller state and the trunk pitch."""
    from coman_model.walking import walk
    data, hooks, meta = walk()
    ch = hooks.channels
    for name, width in ISSUE_CHANNELS.items():
        assert ch.get(name) == width, name
    width = sum(ch.values())
    row = np.full(width + 8, np.nan)
    user = hooks.user.copy()
    user[interface.S0:interface.S0 + interface.N_STATE] = np.random.default_rng(1).random(interface.N_STATE)
    q = data.q.copy()
    q[data.eq.joint_index("FB_R2")] = 0.123
    interface.record_walk(0.0, q, data.qd, data.ux, user, row)
    assert np.isfinite(row[:width]).all() and np.isnan(row[width:]).all()
    cols = {}
    c = 0
    for name, w in ch.items():
        cols[name] = row[c:c + w]
        c += w
    s = user[interface.S0:]
    from controller import hg_main
    np.testing.assert_array_equal(cols["l_ce"], s[hg_main.S_L_CE:hg_main.S_L_CE + 14])
    np.testing.assert_array_equal(cols["muscle_force"], cols["f_mtu"])
    np.testing.assert_array_equal(cols["stimulation"], cols["stim"])
    np.testing.assert_array_equal(cols["activation"], cols["act"])
    assert cols["trunk_angle"][0] == 0.123


# ---- the hfl-ramp run ------------------------------------------------------------------
def test_hfl_ramp_channels(ramp_run):
    run = load_run(ramp_run)
    n = run.t.size
    assert run.meta["scenario"] == "hfl-ramp" and run.meta["model"] == "coman_skywalker"
    assert run.q.shape == run.qd.shape == (n, 12)
    for name, width in ISSUE_CHANNELS.items():
        assert run[name].shape == ((n,) if width == 1 else (n, width)), name
    # the stimulations are the script's: 0.01 everywhere but the left HFL, 1 on the plateau
    stim = run["stimulation"]
    hfl = 7 + MUSCLE_NAMES.index("HFL")
    others = np.delete(stim, hfl, axis=1)
    np.testing.assert_allclose(others, 0.01, atol=1e-12)
    sel = (run.t >= RAMP["rest"] + RAMP["ramp"] + 0.01) & (run.t <= T_PLATEAU[1])
    np.testing.assert_allclose(stim[sel, hfl], 1.0, atol=1e-12)
    # hung in the air: no foot force; the torque loop tracks the muscle torques
    assert np.abs(run["grf"]).max() == 0.0
    np.testing.assert_allclose(run["torque_ref"], run["tau_ref_robot"], atol=1e-9)


def test_hfl_ramp_left_hip_flexes_and_sol_ta_stay_put(ramp_run):
    """Report s.3.1.1, figure 3.7: raising the left HFL stimulation flexes the left hip,
    which moves the knee; the five muscles across hip and knee change length, the
    ankle-only SOL and TA do not."""
    run = load_run(ramp_run)
    j = run.meta["joints"]
    hip = [j.index("LHipSag"), j.index("RHipSag")]
    q_rest, q_plat = (run.q[(run.t > a) & (run.t <= b)][:, hip].mean(0) for a, b in (T_REST, T_PLATEAU))
    assert q_plat[0] - q_rest[0] < np.radians(-30)   # left leg forward (robot: HipSag < 0)
    assert abs(q_plat[1] - q_rest[1]) < np.radians(5)  # right leg stays
    left = slice(7, 14)
    l0, l1 = _mean(run, "l_ce", T_REST, left), _mean(run, "l_ce", T_PLATEAU, left)
    change = dict(zip(MUSCLE_NAMES, np.abs(l1 - l0) / l0))
    assert l1[MUSCLE_NAMES.index("HFL")] < 0.8 * l0[MUSCLE_NAMES.index("HFL")]  # HFL shortens
    for m in ("GAS", "VAS", "HAM", "GLU", "HFL"):
        assert change[m] > 0.25, (m, change)
    for m in ("SOL", "TA"):
        assert change[m] < 0.1, (m, change)


def test_held_ankles_keep_sol_and_ta_exactly(tmp_path):
    """With the ankles held at home (the real robot's friction, report s.7.1.1), l_CE of
    SOL and TA depends on nothing that moves: it stays within 0.5 %; a push backwards on
    the left ankle during the plateau extends the flexed hip."""
    kw = dict(rest=1.0, ramp=0.5, hold=1.5, held=["LAnkSag", "RAnkSag"])
    runs = []
    for pushes in ([], [experiments.push(2.0, -25.0, 0.5)]):
        data, hooks, meta = experiments.hfl_push(pushes=pushes, **kw)
        runs.append(simulate(data, hooks, t_end=2.5, dt=5e-4, save_every=4, meta=meta,
                             progress=False))
    free, pushed = runs
    ank = free.meta["joints"].index("LAnkSag")
    assert np.abs(free.q[free.t > 0.5, ank]).max() < np.radians(0.5)
    left = [7 + MUSCLE_NAMES.index("SOL"), 7 + MUSCLE_NAMES.index("TA")]
    l = free["l_ce"][free.t > 1.0][:, left]
    assert (np.ptp(l, axis=0) / l.mean(0)).max() < 0.005
    hip = free.meta["joints"].index("LHipSag")
    at = np.searchsorted(free.t, 2.45)
    assert pushed.q[at, hip] - free.q[at, hip] > np.radians(3)   # pushed back
    before = np.searchsorted(free.t, 1.95)
    assert pushed.q[before, hip] == free.q[before, hip]          # identical before the push


# ---- figures, compare, animation ----------------------------------------------------------
def test_figures_are_written(ramp_run, tmp_path):
    r = tool(TOOLS / "plot_run.py", ramp_run, "--figure", "all", "--out", tmp_path / "figs")
    assert r.returncode == 0, r.stderr
    assert "skipped gait-cycle" in r.stderr  # hung: no gait cycle
    for name in ("lce", "muscle-force", "waist", "torques", "joint-angles", "foot-forces",
                 "gait-phases"):
        png = tmp_path / "figs" / f"{name}.png"
        assert png.stat().st_size > 10000, name
    r = tool(TOOLS / "plot_run.py", ramp_run, "--figure", "gait-cycle", "--out", tmp_path)
    assert r.returncode == 2 and "no complete gait cycle" in r.stderr
    # the overview (no --figure) still works, and --compare with the same model
    r = tool(TOOLS / "plot_run.py", ramp_run, "--compare", ramp_run, "-o", tmp_path / "o.png")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "o.png").stat().st_size > 10000


def test_gait_cycle_mean_of_a_periodic_walk(tmp_path):
    """gait-cycle on a synthetic walk of 1 s strides (right foot on ground for 60 % from
    each strike at t = 0.5 + k): the mean over strides of a joint angle 10 sin(2 pi
    phase) deg is that very curve, with no spread; the figure is written."""
    from mbs.results import Run
    run_figures = tool_module("run_figures")
    t = np.arange(0.0, 5.2, 1e-3)
    phase = np.mod(t - 0.5, 1.0)
    joints = ["FB_T1", "FB_T3", "FB_R2", "RHipSag", "RKneeSag", "RAnkSag", "LHipSag",
              "LKneeSag", "LAnkSag"]
    q = np.zeros((t.size, 9))
    q[:, 3] = np.radians(10.0) * np.sin(2 * np.pi * phase)
    tau = np.zeros((t.size, 6))
    tau[:, 1] = 3.0 * np.cos(2 * np.pi * phase)
    grf = np.c_[np.where((t >= 0.5) & (phase < 0.6), 200.0, 0.0),
                np.where((t >= 1.0) & (np.mod(t, 1.0) < 0.6), 200.0, 0.0)]
    z = np.zeros_like(q)
    Run(t=t, q=q, qd=z, qdd=z, Qq=z, Qc=z, ux=np.zeros((t.size, 0)),
        channels=dict(grf=grf, joint_torque=tau, tau_ref_robot=tau, waist_pos=np.zeros((t.size, 3))),
        meta=dict(model="coman_groundwalker", scenario="walk", joints=joints, total_mass=28.9,
                  actuated_joints=joints[3:], stop_reason="t_end reached")).save(tmp_path / "w")
    run = load_run(tmp_path / "w")
    stats, n = run_figures._cycle_stats(run, "right", "gait-cycle")
    assert n == 4   # strikes at 0.5 1.5 2.5 3.5 4.5
    x = np.linspace(0.0, 1.0, 101)
    np.testing.assert_allclose(stats[0][0], 10.0 * np.sin(2 * np.pi * x), atol=0.02)
    np.testing.assert_allclose(stats[1][2], 3.0 * np.cos(2 * np.pi * x), atol=0.01)
    assert stats[0][1].max() < 0.02 and stats[1][3].max() < 0.01
    paths = run_figures.write_figures(tmp_path / "w", ["gait-cycle", "gait-phases"], tmp_path)
    assert all(p.stat().st_size > 10000 for p in paths)


def test_compare_refuses_another_model(ramp_run, tmp_path):
    other = tmp_path / "other"
    shutil.copytree(ramp_run, other)
    meta = json.loads((other / "meta.json").read_text())
    meta["model"] = "coman_groundwalker"
    (other / "meta.json").write_text(json.dumps(meta))
    for extra in (["--figure", "torques", "--out", str(tmp_path)], ["-o", str(tmp_path / "x.png")]):
        r = tool(TOOLS / "plot_run.py", ramp_run, "--compare", other, *extra)
        assert r.returncode == 2
        assert "'coman_skywalker'" in r.stderr and "'coman_groundwalker'" in r.stderr
        assert "different models" in r.stderr and "Traceback" not in r.stderr


def test_animation_and_snapshots(ramp_run, tmp_path):
    pytest.importorskip("PIL")
    for name in ("a.gif", "a.mp4"):
        if name.endswith(".mp4"):
            pytest.importorskip("imageio_ffmpeg")
        r = tool(TOOLS / "animate.py", ramp_run, "-o", tmp_path / name, "--fps", 5,
                 "--speed", 2, "--no-progress")
        assert r.returncode == 0, r.stderr
        assert (tmp_path / name).stat().st_size > 10000
    from PIL import Image
    with Image.open(tmp_path / "a.gif") as im:
        assert im.n_frames == int(T_PLATEAU[1] / 2 * 5) + 1
        assert im.size == (960, 480)  # side and front views (3D base)
    r = tool(TOOLS / "animate.py", ramp_run, "-o", tmp_path / "s.png", "--snapshots", 5)
    assert r.returncode == 0 and (tmp_path / "s.png").stat().st_size > 10000
    r = tool(TOOLS / "animate.py", ramp_run, "-o", tmp_path / "a.avi")
    assert r.returncode == 2 and ".gif or .mp4" in r.stderr


def test_animation_names_the_missing_package(monkeypatch):
    animate = tool_module("animate")
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    with pytest.raises(animate.AnimationError, match=r"pip install imageio-ffmpeg"):
        animate._writer_module(".mp4")


def test_stick_figure_knee_is_on_the_leg():
    """The CoMan knee (not a model point): thigh and shank keep their lengths at any q."""
    import mbs
    from coman_model.stick_figure import THIGH, figure_points
    eq = mbs.load("coman_skywalker")
    rng = np.random.default_rng(3)
    for _ in range(5):
        P = figure_points(eq, eq.q0 + rng.normal(0.0, 0.5, eq.nq))
        for s in "rl":
            assert np.linalg.norm(P[f"{s}_knee"] - P[f"{s}_hip"]) == pytest.approx(THIGH)
            assert np.linalg.norm(P[f"{s}_ankle"] - P[f"{s}_knee"]) == pytest.approx(0.201)


# ---- multi-rate ------------------------------------------------------------------------
def test_high_frequency_power_of_sines():
    multirate = tool_module("multirate")
    t = np.arange(0, 4.0, 1e-3)
    x = np.c_[3.0 * np.sin(2 * np.pi * 50 * t), 2.0 * np.sin(2 * np.pi * 5 * t) + 7.0]
    p = multirate.high_frequency_power(x)
    assert p[0] == pytest.approx(3.0 ** 2 / 2, rel=0.02)   # a sine's power: A^2 / 2
    assert p[1] < 1e-3 * 2.0 ** 2 / 2


@pytest.mark.slow
def test_multirate_walk_start_smooth_only_with_muscle_substeps():
    """Report figs. 3.8-3.10 at the start of the walk: the swing (right) leg's muscle
    forces carry >5x more power above 20 Hz with 1 ms muscle steps than with 0.05 ms
    sub-steps or with 0.5 ms for everything."""
    multirate = tool_module("multirate")
    rows, _ = multirate.study(multirate.WALK_T_END, {}, repeat=1, progress=False, scenario="walk")
    hf = {r["case"]: r["hf_power_right"] for r in rows}
    assert hf["1ms_1ms"] > 5 * hf["1ms_0.05ms"] and hf["1ms_1ms"] > 5 * hf["0.5ms_0.5ms"]


def test_simulate_help_lists_the_experiments():
    r = tool(TOOLS / "simulate.py", "--help", timeout=120)
    assert r.returncode == 0
    for word in ("hfl-ramp", "muscle-sweep", "hfl-push", "--controller-dt", "--muscle-dt",
                 "--push", "--held-joints"):
        assert word in r.stdout
    r = tool(TOOLS / "simulate.py", "hfl-ramp", "--muscle-dt", "3e-4", "--out", "/nonexistent/x",
             timeout=120)
    assert r.returncode == 2 and "muscle_dt" in r.stderr
    for t in (TOOLS / "plot_run.py", TOOLS / "animate.py", TOOLS / "multirate.py"):
        assert tool(t, "--help", timeout=120).returncode == 0, t
