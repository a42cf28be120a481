"""Lock-step: the controller through runtime + UDP + simulated CoMan gives the torque
references of the in-process simulation (coman_model.interface hook) to 1e-12.

The SkyWalker hangs from its neck ropes with the Hill-Geyer controller running from
t = 0 (reflexes on, noise on with seed 0), 0.5 s: sim_robot and the runtime are two
processes talking over 127.0.0.1. First run compiles the SkyWalker walk loop (minutes
on a loaded 2-core machine); later runs load numba's cache.
"""
import json

import numpy as np

from coman_model import walking
from mbs.dirdyn import simulate
from mbs.results import load_run

from rt_helpers import spawn_sim_robot, start_runtime, wait_listening

T_END = 0.5


def test_lockstep_runtime_equals_in_process_simulation(tmp_path):
    robot = spawn_sim_robot("--lockstep", "--model", "coman_skywalker", "--duration", str(T_END))
    try:
        # the in-process reference while the robot process starts
        data, hooks, meta = walking.walk(model="coman_skywalker", start="hang", fall_z=None)
        ref = simulate(data, hooks, t_end=T_END, dt=5e-4, save_every=2, meta=meta, progress=False)
        _, port = wait_listening(robot)
        rt, _ = start_runtime(("127.0.0.1", port), tmp_path / "log", "--lockstep", "--duration", str(T_END),
                              "--enable-at", "0", "--converge-tol", "inf", "--watchdog", "30")
        out, err = rt.communicate(timeout=600)
        assert rt.returncode == 0, err
        r_out, r_err = robot.communicate(timeout=120)
        assert robot.returncode == 0, r_err
    finally:
        if robot.poll() is None:
            robot.kill()
    robot_summary = json.loads(r_out.strip().splitlines()[-1])
    assert robot_summary["periods"] == 500 and robot_summary["stop"] == "duration reached"

    log = load_run(tmp_path / "log")
    s = json.loads((tmp_path / "log" / "summary.json").read_text())
    n = 500
    assert log.t.size == n and s["controller_steps"] == n and s["fault"] is None
    np.testing.assert_array_equal(log["robot_t"], ref.t[:n])        # period k <-> t_k
    tau_ref = ref["tau_ref_robot"][:n]
    assert np.abs(tau_ref).max() > 1.0                              # not a trivial run
    np.testing.assert_allclose(log["tau_ref_robot"], tau_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(log["torque_ref"], tau_ref, rtol=0, atol=1e-12)  # sent as is
    # the robot's sensors are the plant's state (joint angles of the reference run)
    cols = [ref.meta["joints"].index(j) for j in log.meta["joints"]]
    np.testing.assert_allclose(log.q, ref.q[:n][:, cols], rtol=0, atol=1e-12)
    np.testing.assert_allclose(log["stim"], ref["stim"][:n], rtol=0, atol=1e-12)


def test_real_time_robot_paces_to_the_wall_clock(tmp_path):
    """Real-time sim_robot: 1 s of robot time takes at least 1 s of wall time (it never
    runs ahead), and the runtime drives it from its own clock."""
    import time
    robot = spawn_sim_robot("--model", "coman_skywalker", "--duration", "1.0")
    try:
        _, port = wait_listening(robot)
        t0 = time.monotonic()
        rt, _ = start_runtime(("127.0.0.1", port), tmp_path / "log", "--duration", "1.5",
                              "--enable-at", "0.2", "--converge-tol", "inf", "--watchdog", "1.0")
        r_out, r_err = robot.communicate(timeout=300)
        wall = time.monotonic() - t0
        out, err = rt.communicate(timeout=300)
    finally:
        if robot.poll() is None:
            robot.kill()
    assert robot.returncode == 0, r_err
    assert rt.returncode == 0, err
    rs = json.loads(r_out.strip().splitlines()[-1])
    assert rs["periods"] == 1000 and rs["robot_t"] == 1.0
    assert wall >= 1.0
    s = json.loads((tmp_path / "log" / "summary.json").read_text())
    ev = {e["what"] for e in s["events"]}
    assert {"first_sensors", "controller_start", "torques_on"} <= ev
    assert s["controller_steps"] > 0 and rs["accepted"] > 0
