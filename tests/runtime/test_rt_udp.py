"""The runtime over real UDP sockets on 127.0.0.1 against a fake robot thread: the
watchdog on a silent robot, every malformed packet class counted on the wire, random
bytes for a second. Loops are bounded (duration, thread run_for, joins with timeouts)."""
import json
import os
import socket
import threading
import time

import numpy as np

import controller
from controller.runtime import Runtime, RuntimeConfig, RunLog, UdpRobotIO
from controller.runtime import protocol as pr
from mbs.results import load_run

from rt_helpers import UdpFakeRobot, posture, run_runtime_against
from test_rt_protocol import malformed_packets

PARAMS = controller.build_params(None, controller.ControllerConfig(noise_amp=0.0))


def start(robot, tmp_path, **cfg):
    robot.start()
    io = UdpRobotIO(robot.address, stale_s=cfg.pop("stale", 0.02))
    rt = Runtime(io, PARAMS, RuntimeConfig(enable_at=0.0, converge_tol=float("inf"), **cfg),
                 RunLog(tmp_path / "log"))
    rt.warm_up()
    return io, rt


def finish(robot, io):
    robot.stop.set()
    robot.join(5.0)
    io.close()


def test_watchdog_zeroes_torques_within_one_period(tmp_path):
    robot = UdpFakeRobot(sensors=posture(knee=0.4, grf=(60.0, 60.0)), silent_after=0.3)
    io, rt = start(robot, tmp_path, duration=0.6, watchdog=0.01)
    s = rt.run()
    finish(robot, io)
    log = load_run(tmp_path / "log")
    assert s["watchdog_tripped"] and s["fault"].startswith("watchdog")
    k = int(np.argmax(log["fault"] > 0))
    age = log["sensor_age"]
    # what a failure on a busy machine needs to be read: where the trip fell, the sensor
    # ages around it, and when the robot went silent
    where = (f"trip at period {k} of {len(age)}, sensor ages around it "
             f"{np.round(age[max(k - 3, 0):k + 2], 4).tolist()} s, robot silent after "
             f"{(robot.last_sensor_ns - robot.first_ns) / 1e9:.4f} s of its 0.3 s")
    # tripped in the first period whose newest sensor packet is older than the limit
    assert k > 0 and age[k] > 0.01 and age[k - 1] <= 0.01, where
    assert np.abs(log["torque_ref"][k - 1]).max() > 0.0, where
    np.testing.assert_array_equal(log["torque_ref"][k:], 0.0)
    # on the wire: the robot's last nonzero command was sent before the trip, and it
    # was sent at most one period after the watchdog limit ran out
    cmds = robot.commands
    last_nonzero = max(i for i, (_, c) in enumerate(cmds) if np.abs(c.values).max() > 0)
    assert all(not np.abs(c.values).any() for _, c in cmds[last_nonzero + 1:])
    # Times: the robot's send stamp of its last sensor packet, and the runtime's own send
    # stamp in the command (sent_ns, the same monotonic clock in this one process). The
    # fake robot's receive time would add its thread's wait for the GIL and the CPU
    # (18 ms seen on a busy 2-core machine, with the trip itself in the right period).
    t_last_sensor = robot.last_sensor_ns
    t_last_nonzero = cmds[last_nonzero][1].sent_ns
    assert (t_last_nonzero - t_last_sensor) / 1e9 <= 0.01 + 1e-3 + 0.005, (  # limit + one period + delivery
        f"last nonzero command sent {(t_last_nonzero - t_last_sensor) / 1e9:.4f} s after the "
        f"last sensor packet; {where}")
    assert log["torque_on"][k:].sum() == 0


def test_malformed_packets_on_the_wire_are_counted_and_the_loop_keeps_stepping(tmp_path):
    robot = UdpFakeRobot(sensors=posture(knee=0.2))
    io, rt = start(robot, tmp_path, duration=1.0, watchdog=0.5)  # not under test here
    expect = dict.fromkeys(pr.REJECT_CLASSES, 0)

    def attack():
        end = time.monotonic() + 5.0
        while robot.peer is None and time.monotonic() < end:
            time.sleep(0.01)
        time.sleep(0.2)
        for _ in range(3):
            now = time.monotonic_ns()
            for cls, data in malformed_packets(now):
                robot.send_raw(data)
                expect[cls] += 1
            with robot.lock:   # an old sequence number, a stale packet, a foreign one
                robot.sock.sendto(pr.encode(pr.KIND_SENSORS, 1, robot.sensors, sent_ns=now), robot.peer)
                expect["out_of_order"] += 1
                robot.seq += 1
                robot.sock.sendto(pr.encode(pr.KIND_SENSORS, robot.seq, robot.sensors,
                                            sent_ns=now - 10**9), robot.peer)
                expect["stale"] += 1
            other = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            other.bind(("127.0.0.1", 0))
            other.sendto(pr.encode(pr.KIND_SENSORS, 10**6, robot.sensors, sent_ns=now), robot.peer)
            other.close()
            expect["foreign"] += 1
            time.sleep(0.1)
    th = threading.Thread(target=attack, daemon=True)
    th.start()
    s = rt.run()
    th.join(5.0)
    finish(robot, io)
    assert s["io"]["rejected"] == expect
    assert all(v > 0 for v in expect.values())
    assert not s["watchdog_tripped"] and s["fault"] is None
    # the controller kept stepping through it
    assert s["controller_steps"] > 0.5 * s["periods"]


def test_random_bytes_for_a_second_leave_the_loop_running(tmp_path):
    sent = [0]

    def fuzz(proc, addr):
        time.sleep(0.2)
        rng = np.random.default_rng(1)
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        stop = time.monotonic() + 1.0
        while time.monotonic() < stop:
            n = int(rng.integers(0, 300))
            data = bytearray(os.urandom(n))
            if n > 8 and rng.random() < 0.5:
                data[:6] = b"CMRT\x01\x01"  # plausible headers too
            sock.sendto(bytes(data), addr)
            sent[0] += 1
            time.sleep(0.0005)
        sock.close()
    rc, err = run_runtime_against(UdpFakeRobot(sensors=posture(knee=0.2), run_for=120.0),
                                  tmp_path / "log", ["--duration", "2.0", "--enable-at", "0",
                                                     "--converge-tol", "inf", "--watchdog", "0.5"],
                                  fuzz)
    assert rc == 0, err
    sent = sent[0]
    s = json.loads((tmp_path / "log" / "summary.json").read_text())
    rej = s["io"]["rejected"]
    assert sent > 300
    # every random datagram rejected by its shape (they come from a foreign port, but
    # the shape checks come first)
    assert sum(rej[c] for c in ("truncated", "malformed", "wrong_version", "bad_checksum")) == sent
    assert not s["watchdog_tripped"] and s["fault"] is None
    assert s["stop_reason"] == "duration reached"
    # at its rate: every nominal period run or counted as skipped, and the median period
    # is the nominal one (the median is robust to the shared machine's descheduling;
    # the timing itself is measured by tools/bench_runtime.py, not asserted here)
    assert s["periods"] + s["skipped_periods"] == 2000
    assert 900.0 < s["timing"]["period_us"]["p50"] < 1100.0
    log = load_run(tmp_path / "log")
    assert np.isfinite(log["tau_ref_robot"]).all()
    assert s["controller_steps"] >= 0.9 * s["periods"]


def test_sigterm_and_sigint_stop_cleanly_and_flush_the_log(tmp_path):
    import signal
    for sig in (signal.SIGTERM, signal.SIGINT):
        robot = UdpFakeRobot(sensors=posture(knee=0.2), run_for=120.0)
        log_dir = tmp_path / sig.name

        def signal_later(proc, addr):
            end = time.monotonic() + 60.0
            while len(robot.commands) < 300 and time.monotonic() < end:
                time.sleep(0.01)
            proc.send_signal(sig)
        rc, err = run_runtime_against(robot, log_dir, ["--enable-at", "0", "--converge-tol", "inf",
                                                       "--watchdog", "0.5"], signal_later)
        assert rc == 0, err
        s = json.loads((log_dir / "summary.json").read_text())
        assert s["stop_reason"] == sig.name
        log = load_run(log_dir)
        assert log.t.size == s["periods"] >= 300
        assert json.loads((log_dir / "meta.json").read_text())["stop_reason"] == sig.name
