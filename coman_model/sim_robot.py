"""The simulated CoMan as a robot: sensors out, torque references in, over UDP.

:class:`SimRobot` is the plant of the walking run (:func:`coman_model.walking.walk`: the
six sagittal SEAs under their torque loops, the rest held by the motor position loops)
with the controller taken out: the hook is switched off (``interface.C_ON = 0``) and the
torque references come from outside, written into the SEA blocks exactly where the
in-process controller hook writes them. It advances with :class:`mbs.dirdyn.Stepper`, the
simulator's own compiled loop, so a lock-step run through the robot runtime passes
through the same states as the in-process simulation.

Sensors are :func:`coman_model.interface.read_sensors` (controller.io SEN_* layout), the
same virtual sensors the in-process controller reads.

:func:`serve` answers on UDP (127.0.0.1 only), wire format
:mod:`controller.runtime.protocol`:

* lock-step: one controller period per command. A command that acknowledges the last
  sensor packet is applied, the plant advances one period, the new sensors are sent; any
  other command (the runtime's request ``ack = NO_ACK``, or a resend) is answered by
  resending the last sensor packet.
* real time: from the runtime's first packet on, the plant advances one period per
  wall-clock period; the newest command is
  held (zero-order hold) and, when no command came for ``command_timeout`` s, the
  torque references fall back to zero (the robot side's own watchdog).

A command without ``CF_TORQUE`` makes the robot leave torque mode: the sagittal joints
switch to their motor position loop holding the angle they have at that moment. The
robot starts that way (holding its initial posture) until the first torque command; in
torque mode the position gains are zero, so the first torque period is the same as in
the in-process simulation, whose sagittal joints start in torque mode.
"""
from __future__ import annotations

import socket
import time

import numpy as np

from controller.io import N_SEN, ROBOT_JOINTS
from controller.runtime import protocol as pr
from controller.runtime.robot_io import receive_newest
from mbs.dirdyn import Stepper

from . import interface, sea, walking
from .plant import ACT0

MODELS = ("coman_skywalker", "coman_groundwalker")
HOST = "127.0.0.1"


class SimRobot:
    """The plant with external torque references. model: 'coman_skywalker' (hanging at
    rest from its neck ropes) or 'coman_groundwalker' (home posture on the ground)."""

    def __init__(self, model="coman_skywalker", dt=5e-4, period=1e-3):
        if model not in MODELS:
            raise ValueError(f"model must be one of {MODELS}, got {model!r}")
        start = "hang" if model == "coman_skywalker" else "home"
        data, hooks, meta = walking.walk(model=model, start=start, noise=False,
                                         fall_z=None if start == "hang" else walking.plant.FALL_Z)
        self.meta = meta
        self.user = hooks.user
        self.user[interface.C_ON] = 0.0          # the controller is remote
        steps = period / dt
        if abs(steps - round(steps)) > 1e-9:
            raise ValueError(f"controller period {period} is not a multiple of dt {dt}")
        self.steps_per_period = int(round(steps))
        self.period = period
        self.stepper = Stepper(data, hooks, dt=dt)
        self.stepper.advance(0)                  # compile / load the loop now, not in period 0
        self.blocks = [ACT0 + int(self.user[interface.C_IACT + j]) * sea.ACT_W for j in range(6)]
        self.hold_gains = [sea.position_loop_gains(self.user[b + sea.A_KS], Ds=self.user[b + sea.A_DS])
                           for b in self.blocks]
        self.sensors = np.zeros(N_SEN)
        self.torque_mode = True
        # until the first torque command the robot holds its initial posture with its
        # motor position loops (a robot that is switched on but not yet in torque mode)
        self.apply(np.zeros(6), False)

    @property
    def t(self):
        return self.stepper.t

    @property
    def stopped(self):
        return self.stepper.status != 0

    def read(self) -> np.ndarray:
        s = self.stepper
        interface.read_sensors(s.q, s.qd, s.ux, self.user, self.sensors)
        return self.sensors

    def apply(self, tau_robot, torque_on: bool):
        """Torque references [N m] (ROBOT_JOINTS order, robot convention) for the next
        period; torque_on False: leave torque mode (position hold at the current angle)."""
        u = self.user
        q = self.stepper.q
        for j, b in enumerate(self.blocks):
            if torque_on:
                if not self.torque_mode:
                    u[b + sea.A_MODE] = sea.MODE_TORQUE
                    u[b + sea.A_KP] = 0.0
                    u[b + sea.A_DP] = 0.0
                u[b + sea.A_TFF] = tau_robot[j]
                u[interface.C_TAU + j] = tau_robot[j]
            else:
                if self.torque_mode:
                    u[b + sea.A_MODE] = sea.MODE_POSITION
                    u[b + sea.A_KP], u[b + sea.A_DP] = self.hold_gains[j]
                    u[b + sea.A_QREF] = q[int(u[b + sea.A_Q])]
                u[b + sea.A_TFF] = 0.0
                u[interface.C_TAU + j] = 0.0
        self.torque_mode = bool(torque_on)

    def advance(self) -> int:
        """One controller period; returns the Stepper status (0: running)."""
        return self.stepper.advance(self.steps_per_period)


class _Link:
    """The robot's UDP end: sensor packets out, command packets in."""

    def __init__(self, port: int):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((HOST, port))
        self.sock.setblocking(False)
        self.address = self.sock.getsockname()
        self.receiver = pr.Receiver(pr.KIND_COMMAND, stale_ns=10**12)
        self.peer = None
        self.seq = 0
        self.last_packet = None
        self.sent = 0

    def poll(self, timeout):
        """Newest accepted command within timeout [s] (None: none); learns the peer."""
        pkt, addr = receive_newest(self.sock, self.receiver, timeout)
        if pkt is not None and self.peer is None:
            self.peer = tuple(addr[:2])
            self.receiver.peer = self.peer
        return pkt

    def send_sensors(self, robot, new=True):
        if self.peer is None:
            return
        if new or self.last_packet is None:
            self.seq = (self.seq + 1) & 0xFFFFFFFF
            flags = (pr.SF_TORQUE_MODE if robot.torque_mode else 0) | (pr.SF_STOPPED if robot.stopped else 0)
            self.last_packet = pr.encode(pr.KIND_SENSORS, self.seq, robot.read(), flags=flags,
                                         sent_ns=time.monotonic_ns(), robot_t=robot.t)
        try:
            self.sock.sendto(self.last_packet, self.peer)
            self.sent += 1
        except OSError:
            pass


def serve(robot: SimRobot, port: int, lockstep: bool, duration=None, command_timeout=0.05,
          stop=lambda: False, on_ready=None) -> dict:
    """Serve ``robot`` on 127.0.0.1:port until ``duration`` s of robot time, ``stop()``
    or the robot's stop (fall). on_ready(address) is called once bound. Returns counters."""
    link = _Link(port)
    if on_ready is not None:
        on_ready(link.address)
    n_max = None if duration is None else int(round(duration / robot.period))
    periods = 0
    zero = np.zeros(6)
    try:
        if lockstep:
            while not stop() and (n_max is None or periods < n_max):
                cmd = link.poll(0.1)
                if cmd is None:
                    continue
                if cmd.ack == link.seq and link.last_packet is not None:
                    robot.apply(cmd.values, bool(cmd.flags & pr.CF_TORQUE))
                    robot.advance()
                    periods += 1
                    link.send_sensors(robot, new=True)
                else:
                    link.send_sensors(robot, new=link.last_packet is None)
        else:
            P = int(round(robot.period * 1e9))
            while link.peer is None and not stop():   # the clock starts with the runtime
                link.poll(0.1)
            t0 = time.monotonic_ns()
            last_cmd_ns = None
            cmd_now = None
            while not stop() and (n_max is None or periods < n_max):
                due = t0 + periods * P
                now = time.monotonic_ns()
                got = link.poll(max(0, due - now) / 1e9)
                while got is not None:
                    if got.ack != pr.NO_ACK:
                        cmd_now, last_cmd_ns = got, time.monotonic_ns()
                    if time.monotonic_ns() >= due:
                        break
                    got = link.poll(max(0, due - time.monotonic_ns()) / 1e9)
                if cmd_now is not None and time.monotonic_ns() - last_cmd_ns <= command_timeout * 1e9:
                    robot.apply(cmd_now.values, bool(cmd_now.flags & pr.CF_TORQUE))
                elif robot.torque_mode:
                    robot.apply(zero, True)
                robot.advance()
                periods += 1
                link.send_sensors(robot, new=True)
            # (the last sensors are sent; the runtime's watchdog sees the silence after)
    finally:
        link.sock.close()
    return dict(periods=periods, robot_t=robot.t, stopped=robot.stopped, sent=link.sent,
                accepted=link.receiver.accepted, rejected=dict(link.receiver.rejected),
                joints=list(ROBOT_JOINTS))
