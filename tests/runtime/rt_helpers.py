"""Shared pieces of the runtime tests: a posture, an in-memory robot and a UDP fake robot
(127.0.0.1 only, every loop bounded in time)."""
from __future__ import annotations

import os
import select
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

from controller.io import N_SEN, SEN_GRF, SEN_Q
from controller.runtime import protocol as pr

ROOT = Path(__file__).resolve().parents[2]
HOST = "127.0.0.1"


def posture(knee=0.3, grf=(0.0, 0.0)):
    """Robot sensors of a still posture: knees flexed by `knee` rad, ankles compensating."""
    s = np.zeros(N_SEN)
    for leg in range(2):
        s[SEN_Q + 3 * leg + 1] = knee
        s[SEN_Q + 3 * leg + 2] = -0.5 * knee
        s[SEN_Q + 3 * leg + 0] = -0.5 * knee
    s[SEN_GRF:SEN_GRF + 2] = grf
    return s


class MemoryRobot:
    """RobotIO in memory: a fresh sensor packet on every read (use with lockstep=True);
    ``sensors_at(k)`` gives the sensors of packet k; commands are kept in ``commands``."""

    def __init__(self, sensors_at, n_max=100000, flags_at=lambda k: 0):
        self.sensors_at = sensors_at
        self.flags_at = flags_at
        self.seq = 0
        self.n_max = n_max
        self.commands = []

    def read(self, timeout):
        if self.seq >= self.n_max:
            time.sleep(timeout)
            return None
        self.seq += 1
        return pr.Packet(pr.KIND_SENSORS, self.flags_at(self.seq - 1), self.seq, 0, time.monotonic_ns(),
                         (self.seq - 1) * 1e-3, np.array(self.sensors_at(self.seq - 1), float))

    def write(self, tau, torque_on, ack, robot_t):
        self.commands.append((np.array(tau, float), bool(torque_on), ack))

    def counters(self):
        return dict(accepted=self.seq, rejected={}, sent=len(self.commands))

    def close(self):
        pass


class UdpFakeRobot(threading.Thread):
    """A robot on 127.0.0.1 that answers every command with a sensor packet of a still
    posture until ``silent_after`` s after its first packet, then only listens. Records
    (receive time, command Packet) of every command; ``send_raw(bytes)`` sends anything
    from its socket to the runtime."""

    def __init__(self, sensors=None, silent_after=None, run_for=30.0):
        super().__init__(daemon=True)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((HOST, 0))
        self.address = self.sock.getsockname()
        self.sensors = posture() if sensors is None else sensors
        self.silent_after = silent_after
        self.run_for = run_for
        self.commands = []
        self.peer = None
        self.seq = 0
        self.first_ns = None
        self.last_sensor_ns = None
        self.stop = threading.Event()
        self.lock = threading.Lock()

    def send_sensors(self):
        self.seq += 1
        now = time.monotonic_ns()
        self.sock.sendto(pr.encode(pr.KIND_SENSORS, self.seq, self.sensors, sent_ns=now,
                                   robot_t=self.seq * 1e-3), self.peer)
        self.last_sensor_ns = now

    def send_raw(self, data):
        with self.lock:
            self.sock.sendto(data, self.peer)

    def run(self):
        end = time.monotonic() + self.run_for
        rx = pr.Receiver(pr.KIND_COMMAND, stale_ns=10**12)
        while not self.stop.is_set() and time.monotonic() < end:
            r, _, _ = select.select([self.sock], [], [], 0.05)
            if not r:
                continue
            data, addr = self.sock.recvfrom(4096)
            pkt = rx.accept(data, addr, time.monotonic_ns())
            if pkt is None:
                continue
            now = time.monotonic_ns()
            self.commands.append((now, pkt))
            if self.peer is None:
                self.peer, self.first_ns = tuple(addr[:2]), now
            if self.silent_after is None or now - self.first_ns < self.silent_after * 1e9:
                with self.lock:
                    self.send_sensors()


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    return e


def spawn_sim_robot(*args):
    """tools/sim_robot.py --port 0 ARGS as a subprocess (pass it to wait_listening)."""
    return subprocess.Popen([sys.executable, str(ROOT / "tools" / "sim_robot.py"), "--port", "0", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env(),
                            cwd=str(ROOT))


def wait_listening(proc, timeout=600.0):
    """(process, port) once the sim_robot process prints that it listens."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        r, _, _ = select.select([proc.stdout], [], [], 1.0)
        if r:
            line = proc.stdout.readline()
            if line.startswith("listening on"):
                return proc, int(line.rsplit(":", 1)[1])
            if not line and proc.poll() is not None:
                break
    proc.kill()
    raise RuntimeError(f"sim_robot did not start: {proc.stderr.read()}")


def start_runtime(robot_address, log_dir, *args, timeout=300.0):
    """python -m controller.runtime --udp ROBOT --log DIR ARGS as a subprocess (its own
    process, as on a robot); returns (process, (host, port) it is bound to)."""
    cmd = [sys.executable, "-m", "controller.runtime", "--udp", f"{robot_address[0]}:{robot_address[1]}",
           "--log", str(log_dir), *args]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env(), cwd=str(ROOT))
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        r, _, _ = select.select([proc.stdout], [], [], 1.0)
        if r:
            line = proc.stdout.readline()
            if "bound to" in line:
                host, port = line.split("bound to ")[1].split(",")[0].rsplit(":", 1)
                return proc, (host, int(port))
            if not line and proc.poll() is not None:
                break
    proc.kill()
    raise RuntimeError(f"runtime did not start: {proc.stderr.read()}")


def run_runtime_against(robot, log_dir, args, during, timeout=120.0):
    """Start the fake ``robot`` thread and the runtime CLI against it; once the runtime
    talks to the robot call ``during(proc, runtime_address)``, then wait for the runtime
    to exit. Returns (returncode, stderr); the robot thread is stopped in every case."""
    robot.start()
    proc, addr = start_runtime(robot.address, log_dir, *args)
    try:
        end = time.monotonic() + 60.0
        while robot.peer is None and time.monotonic() < end:
            time.sleep(0.01)
        during(proc, addr)
        _, err = proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            proc.kill()
        robot.stop.set()
        robot.join(5.0)
    return proc.returncode, err
