"""The runtime loop with an in-memory robot (lock-step, no sockets, no wall clock):
start sequence (torques off until l_CE converged, open-loop minimal stimulation, reflexes
at enable_at), torque clamp, joint limits, calibration, the run folder."""
import json

import numpy as np
import pytest

import controller
from controller import hg_main
from controller.io import N_IN, N_OUT, SEN_GRF, SEN_Q, SEN_QD, outputs_to_robot, sensors_to_inputs
from controller.muscles import ACT_MIN
from controller.runtime import Runtime, RuntimeConfig, RunLog
from controller.runtime import protocol as pr
from controller.runtime.loop import CONVERGE, REFLEX, TORQUE
from mbs.results import load_run
from tests.tools.test_tools_bad_input import tool as tool_module

from rt_helpers import MemoryRobot, posture

PARAMS = controller.build_params(None, controller.ControllerConfig(noise_amp=0.0))


def run_memory(sensors_at, tmp_path, n=300, flags_at=lambda k: 0, **cfg):
    robot = MemoryRobot(sensors_at, flags_at=flags_at)
    cfg = RuntimeConfig(duration=n * 1e-3, lockstep=True, **cfg)
    rt = Runtime(robot, PARAMS, cfg, RunLog(tmp_path / "log"))
    summary = rt.run()
    # the first command is the request for sensors (no ack), then one per period
    assert robot.commands[0][2] == pr.NO_ACK and not robot.commands[0][1]
    robot.commands = robot.commands[1:]
    assert len(robot.commands) == n
    return robot, rt, summary, load_run(tmp_path / "log")


def replay(sensors_at, n, k_open_end, grf_offset=(0.0, 0.0)):
    """Independent replay with hg_main directly: reset on packet 0, minimal stimulation
    without reflexes for periods < k_open_end, reflexes after."""
    state, inputs, out = np.zeros(hg_main.N_STATE), np.zeros(N_IN), np.zeros(N_OUT)
    taus = np.zeros((n, 6))
    off = np.array(grf_offset, float)
    for k in range(n):
        sensors_to_inputs(k * 1e-3, np.asarray(sensors_at(k), float), off, inputs)
        if k == 0:
            hg_main.reset(inputs, state, PARAMS, 0)
            if k_open_end > 0:
                hg_main.set_open_loop(state, np.full(14, ACT_MIN))
        if k == k_open_end and k > 0:
            hg_main.set_reflexes(state)
        hg_main.step(inputs, state, PARAMS, out)
        outputs_to_robot(out, taus[k])
    return taus


def _l_ce_history(sensors_at, n):
    """l_CE after reset and after every period of the open-loop replay."""
    state, inputs, out = np.zeros(hg_main.N_STATE), np.zeros(N_IN), np.zeros(N_OUT)
    hist = []
    for k in range(n):
        sensors_to_inputs(k * 1e-3, sensors_at(k), np.zeros(2), inputs)
        if k == 0:
            hg_main.reset(inputs, state, PARAMS, 0)
            hg_main.set_open_loop(state, np.full(14, ACT_MIN))
            hist.append(state[hg_main.S_L_CE:hg_main.S_L_CE + 14].copy())
        hg_main.step(inputs, state, PARAMS, out)
        hist.append(state[hg_main.S_L_CE:hg_main.S_L_CE + 14].copy())
    return hist


def moving(k):
    """A slowly moving posture with the right foot loaded."""
    return posture(knee=0.3 + 0.2 * np.sin(2 * np.pi * k * 1e-3), grf=(80.0, 5.0))


def test_start_sequence_converge_then_reflexes(tmp_path):
    robot, rt, s, log = run_memory(moving, tmp_path, n=400, enable_at=0.15, converge_tol=0.5,
                                   converge_hold=0.02, torque_limit=1e3)
    ev = {e["what"]: e["period"] for e in s["events"]}
    k_on, k_reflex = ev["torques_on"], ev["reflexes_on"]
    assert ev["controller_start"] == 0
    assert 20 <= k_on < 150 and k_reflex == 150
    # before the torques are on: zero references, torque mode off (robot holds itself)
    assert all(not c[1] and not c[0].any() for c in robot.commands[:k_on])
    assert all(c[1] for c in robot.commands[k_on:])
    np.testing.assert_array_equal(log["torque_ref"][:k_on], 0.0)
    np.testing.assert_array_equal(log["torque_ref"][k_on:], log["tau_ref_robot"][k_on:])
    assert np.abs(log["torque_ref"][k_on:]).max() > 0.0
    # open loop: every stimulation at the minimum until the reflexes take over
    np.testing.assert_array_equal(log["stim"][:k_reflex], ACT_MIN)
    assert log["stim"][k_reflex:].max() > 0.1   # e.g. VAS, HFL pre-stimulations
    phase = log["phase"]
    assert phase[0] == CONVERGE and phase[k_on] == TORQUE and phase[-1] == REFLEX
    # the same controller periods computed directly agree to the last bit
    np.testing.assert_array_equal(log["tau_ref_robot"], replay(moving, 400, 150))
    # convergence criterion as documented: max |dl_CE/dt| / l_opt < tol for converge_hold
    l_ce = np.array(_l_ce_history(moving, 400))
    lopt = np.array([PARAMS[controller.params.P_MUSCLE + 4 * (i % 7) + controller.params.MD_LOPT]
                     for i in range(14)])
    rate = np.abs(np.diff(l_ce, axis=0) / lopt).max(axis=1) / 1e-3  # rate[k]: in period k
    ok = rate < 0.5
    hold = 20                                  # converge_hold / dt
    first = next(k for k in range(hold - 1, 400) if ok[k - hold + 1:k + 1].all())
    assert not ok[:20].all() and k_on == first  # sent from the last of the 20 periods on


def test_enable_at_zero_runs_reflexes_from_the_first_period(tmp_path):
    robot, rt, s, log = run_memory(moving, tmp_path, n=100, enable_at=0.0,
                                   converge_tol=float("inf"), torque_limit=1e3)
    np.testing.assert_array_equal(log["tau_ref_robot"], replay(moving, 100, 0))
    np.testing.assert_array_equal(log["torque_ref"], log["tau_ref_robot"])
    assert robot.commands[0][1]


def test_torque_clamp(tmp_path):
    lim = 0.05
    robot, rt, s, log = run_memory(moving, tmp_path, n=200, enable_at=0.0,
                                   converge_tol=float("inf"), torque_limit=lim)
    raw = log["tau_ref_robot"]
    assert np.abs(raw).max() > 2 * lim           # the clamp is active
    np.testing.assert_array_equal(log["torque_ref"], np.clip(raw, -lim, lim))
    sent = np.array([c[0] for c in robot.commands])
    assert np.abs(sent).max() == lim


@pytest.mark.parametrize("what", ["angle", "rate"])
def test_joint_limits_leave_torque_mode(tmp_path, what):
    def sensors_at(k):
        s = posture(knee=0.3)
        if k >= 120:
            if what == "angle":
                s[SEN_Q + 4] = 2.0           # LKneeSag beyond the URDF 1.9199 rad
            else:
                s[SEN_QD + 2] = -13.0        # RAnkSag faster than qd_max 12 rad/s
        return s
    robot, rt, s, log = run_memory(sensors_at, tmp_path, n=200, enable_at=0.0,
                                   converge_tol=float("inf"))
    assert s["fault"] and ("LKneeSag" in s["fault"] if what == "angle" else "RAnkSag" in s["fault"])
    assert not s["watchdog_tripped"]
    assert all(c[1] for c in robot.commands[:120])
    assert all(not c[1] and not c[0].any() for c in robot.commands[120:])   # latched
    assert log["fault"][119] == 0 and log["fault"][120:].all()
    assert np.abs(log["torque_ref"][119]).max() > 0
    np.testing.assert_array_equal(log["torque_ref"][120:], 0.0)   # the log says what was sent
    assert log["torque_on"][120:].sum() == 0
    assert s["controller_steps"] == 120


def test_robot_reporting_stopped_leaves_torque_mode(tmp_path):
    robot, rt, s, log = run_memory(moving, tmp_path, n=100, enable_at=0.0, converge_tol=float("inf"),
                                   flags_at=lambda k: pr.SF_STOPPED if k >= 40 else 0)
    assert "stopped" in s["fault"] and s["controller_steps"] == 40
    assert all(c[1] for c in robot.commands[:40]) and not any(c[1] for c in robot.commands[40:])


def test_foot_sensor_calibration_while_hanging(tmp_path):
    offset = np.array([7.5, -3.0])                 # sensor offsets of a hanging robot

    def sensors_at(k):
        hang = k < 100
        s = posture(grf=offset + (0.0 if hang else np.array([90.0, 60.0])))
        s[SEN_GRF] += 0.2 * np.sin(k)              # sensor noise, mean ~0 over 100 samples
        return s
    robot, rt, s, log = run_memory(sensors_at, tmp_path, n=300, calibrate=0.1, enable_at=0.0,
                                   converge_tol=float("inf"))
    noise_mean = 0.2 * np.mean(np.sin(np.arange(100)))
    np.testing.assert_allclose(s["grf_offset"], offset + [noise_mean, 0.0], rtol=0, atol=1e-12)
    ev = {e["what"]: e["period"] for e in s["events"]}
    assert ev["calibrated"] == 99 and ev["controller_start"] == 100
    # the controller sees the offset-corrected forces
    k = 200
    raw = sensors_at(k)[SEN_GRF:SEN_GRF + 2]
    np.testing.assert_allclose(log["ctrl_in"][k, 13:15], raw - s["grf_offset"], rtol=0, atol=1e-12)


def test_run_folder_format(tmp_path):
    robot, rt, s, log = run_memory(moving, tmp_path, n=50, enable_at=0.0, converge_tol=float("inf"))
    folder = tmp_path / "log"
    meta = json.loads((folder / "meta.json").read_text())
    summ = json.loads((folder / "summary.json").read_text())
    assert meta["joints"] == list(controller.io.ROBOT_JOINTS)
    assert meta["runtime_config"]["lockstep"] is True
    assert summ["periods"] == 50 == log.t.size and summ["stop_reason"] == "duration reached"
    for key in ("p50", "p99", "max"):
        assert key in summ["timing"]["period_us"]
    assert set(summ["io"]) >= {"accepted", "rejected", "sent"}
    np.testing.assert_allclose(log.t, np.arange(50) * 1e-3, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(log.joint("LKneeSag"), [moving(k)[SEN_Q + 4] for k in range(50)])
    assert log.qdd.shape == (50, 0)      # not measured on a robot


def test_config_errors_are_named():
    with pytest.raises(ValueError, match="torque_limit"):
        RuntimeConfig(torque_limit=-1).validate()
    with pytest.raises(ValueError, match="does not match rate"):
        Runtime(MemoryRobot(moving), PARAMS, RuntimeConfig(rate=500.0))


def test_plot_run_reads_runtime_logs_and_compares(tmp_path):
    import subprocess
    import sys
    from rt_helpers import ROOT, env
    run_memory(moving, tmp_path, n=60, enable_at=0.0, converge_tol=float("inf"))
    folder = tmp_path / "log"
    png = tmp_path / "cmp.png"
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "plot_run.py"), str(folder),
                        "--compare", str(folder), "-o", str(png)], capture_output=True, text=True,
                       env=env(), timeout=300)
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 10000
    plot_run = tool_module("plot_run")
    s = plot_run.series(load_run(folder))
    assert list(s["q"]) == list(controller.io.ROBOT_JOINTS) == list(s["tau"]) == list(s["ref"])
    np.testing.assert_array_equal(s["ref"]["RKneeSag"], load_run(folder)["torque_ref"][:, 1])


@pytest.mark.parametrize("pause", [True, False])
def test_the_garbage_collector_is_paused_for_the_loop_only(tmp_path, pause):
    """RuntimeConfig.pause_gc: a full collection of a test worker's or an application's
    heap takes longer than the watchdog, so the loop runs with the cyclic collector off
    (and collects before), and the caller's collector state comes back after."""
    import gc
    seen = []

    class Robot(MemoryRobot):
        def read(self, timeout):
            seen.append(gc.isenabled())
            return super().read(timeout)

    assert gc.isenabled()
    robot = Robot(lambda k: posture())
    rt = Runtime(robot, PARAMS, RuntimeConfig(duration=0.02, lockstep=True, pause_gc=pause),
                 RunLog(tmp_path / "log"))
    rt.run()
    assert seen and all(s is (not pause) for s in seen)
    assert gc.isenabled() and not gc.get_freeze_count() if pause else gc.isenabled()


class _Clock:
    """monotonic_ns for the free-running loop: 10 us per reading, one jump of 2.5
    periods the first time the time passes jump_ns."""

    def __init__(self, jump_ns):
        self.ns, self.jump_ns = 0, jump_ns

    def monotonic_ns(self):
        self.ns += 10_000
        if self.jump_ns is not None and self.ns >= self.jump_ns:
            self.ns += 2_500_000
            self.jump_ns = None
        return self.ns


class _ClockedRobot(MemoryRobot):
    """A fresh packet on every read; a read with a timeout waits it out on the clock."""

    def __init__(self, clock, sensors_at):
        super().__init__(sensors_at)
        self.clock = clock

    def read(self, timeout):
        self.clock.ns += int(timeout * 1e9)
        return super().read(timeout)


@pytest.mark.parametrize("late_at, skipped", [(1.0, 2), (1.9984, 1)])
def test_free_running_periods_and_skips_add_up_to_the_duration(monkeypatch, late_at, skipped):
    # the loop wakes 2.5 periods late once, mid-run (two periods skipped) or in its
    # second-to-last period (the last one skipped; the period after it is past the end
    # and is not run): the periods run and the ones skipped add up to duration x rate
    from controller.runtime import loop as rt_loop
    clock = _Clock(int(late_at * 1e9))
    monkeypatch.setattr(rt_loop, "time", clock)
    robot = _ClockedRobot(clock, lambda k: posture(knee=0.2))
    cfg = RuntimeConfig(duration=2.0, lockstep=False, watchdog=1.0, enable_at=0.0,
                        converge_tol=float("inf"))
    s = Runtime(robot, PARAMS, cfg, None).run()
    assert s["stop_reason"] == "duration reached"
    assert s["skipped_periods"] == skipped
    assert s["periods"] + s["skipped_periods"] == 2000
