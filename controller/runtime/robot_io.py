"""The runtime's view of a robot: :class:`RobotIO` and its UDP implementation.

The runtime needs three things from a robot: the newest sensor packet, a way to send
a command, and counters. Anything with these methods is a robot for the runtime (a
real CoMan's bridge, the simulated CoMan of tools/sim_robot.py behind UDP, or an
in-memory fake in tests).
"""
from __future__ import annotations

import select
import socket
import time
from typing import Protocol

import numpy as np

from . import protocol as pr


class RobotIO(Protocol):
    def read(self, timeout: float) -> "pr.Packet | None":
        """Wait at most ``timeout`` [s] for sensor data; return the newest accepted
        sensor packet received in that call (all waiting datagrams are consumed), or
        None. Returns as soon as at least one accepted packet is in."""

    def write(self, tau_robot: np.ndarray, torque_on: bool, ack: int, robot_t: float) -> None:
        """Send the six torque references [N m] (robot convention); torque_on False: the
        robot leaves torque mode. ack: sequence number of the sensor packet used
        (protocol.NO_ACK: none yet, a request for sensors)."""

    def counters(self) -> dict:
        """{'accepted': n, 'rejected': {class: n}, 'sent': n}."""

    def close(self) -> None:
        ...


def parse_address(text: str, default_port: int | None = None) -> tuple:
    """'HOST:PORT' -> (host, port); a clear error naming the bad text."""
    host, sep, port = text.rpartition(":")
    if not sep:
        if default_port is None:
            raise ValueError(f"address {text!r} must be HOST:PORT")
        host, port = text, str(default_port)
    try:
        p = int(port)
    except ValueError:
        raise ValueError(f"address {text!r}: port {port!r} is not an integer") from None
    if not 0 <= p <= 65535:
        raise ValueError(f"address {text!r}: port {p} outside 0..65535")
    return host or "127.0.0.1", p


def receive_newest(sock, receiver, timeout: float):
    """(packet, address) of the newest datagram ``receiver`` accepts on the non-blocking
    ``sock`` within ``timeout`` s (every waiting datagram is consumed; returns as soon as
    one is accepted), or (None, None)."""
    newest, source = None, None
    end = time.monotonic() + max(0.0, timeout)
    while True:
        while True:
            try:
                data, addr = sock.recvfrom(4096)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:  # e.g. ICMP port unreachable surfaced on Linux
                break
            pkt = receiver.accept(data, addr, time.monotonic_ns())
            if pkt is not None:
                newest, source = pkt, addr
        left = end - time.monotonic()
        if newest is not None or left <= 0.0:
            return newest, source
        try:
            select.select([sock], [], [], left)
        except InterruptedError:
            return None, None


class UdpRobotIO:
    """RobotIO over UDP (protocol: :mod:`controller.runtime.protocol`).

    robot: (host, port) of the robot; bind: the runtime's own (host, port), default an
    ephemeral port on the robot's interface (``self.address`` after construction).
    Only datagrams from the robot's address are accepted (others: 'foreign').
    """

    def __init__(self, robot: tuple, bind: tuple | None = None, stale_s: float = 0.02):
        self.robot = (socket.gethostbyname(robot[0]), int(robot[1]))
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(bind if bind is not None else (self.robot[0], 0))
        self.sock.setblocking(False)
        self.address = self.sock.getsockname()
        self.receiver = pr.Receiver(pr.KIND_SENSORS, stale_ns=int(stale_s * 1e9), peer=self.robot)
        self.seq = 0
        self.sent = 0
        self.send_errors = 0

    def read(self, timeout: float):
        return receive_newest(self.sock, self.receiver, timeout)[0]

    def write(self, tau_robot, torque_on, ack, robot_t):
        self.seq = (self.seq + 1) & 0xFFFFFFFF
        data = pr.encode(pr.KIND_COMMAND, self.seq, tau_robot,
                         flags=pr.CF_TORQUE if torque_on else 0, ack=ack,
                         sent_ns=time.monotonic_ns(), robot_t=robot_t)
        try:
            self.sock.sendto(data, self.robot)
            self.sent += 1
        except OSError:  # robot not (yet) listening: the watchdog handles silence
            self.send_errors += 1

    def counters(self):
        return dict(accepted=self.receiver.accepted, rejected=dict(self.receiver.rejected),
                    sent=self.sent, send_errors=self.send_errors)

    def close(self):
        self.sock.close()
