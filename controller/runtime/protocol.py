"""Wire format between the robot runtime and the robot (real or simulated), over UDP.

Every datagram is one packet: a fixed header, a fixed payload that depends on the
packet kind, and a CRC-32 trailer. All fields are little-endian.

=========  ======  ===================================================================
offset     type    field
=========  ======  ===================================================================
0          4 s     magic ``b"CMRT"``
4          u8      protocol version (:data:`VERSION`)
5          u8      kind: :data:`KIND_SENSORS` (robot -> runtime) or
                   :data:`KIND_COMMAND` (runtime -> robot)
6          u16     flags (per kind, below)
8          u32     sequence number of the sender, +1 per new packet (wraps at 2^32)
12         u32     ack: sensors: 0; command: sequence number of the sensor packet the
                   command was computed from (:data:`NO_ACK` before the first one)
16         i64     sender's monotonic clock at sending [ns]
24         f64     robot time [s]: sensors: the instant the sensors were read;
                   command: robot time of the acknowledged sensor packet
32         ...     payload: N float64 (sensors: controller.io SEN_* layout, N_SEN = 22;
                   command: six torque references [N m], robot convention,
                   controller.io.ROBOT_JOINTS order)
32 + 8N    u32     CRC-32 (zlib.crc32) of every preceding byte
=========  ======  ===================================================================

Sizes: sensors 32 + 176 + 4 = 212 bytes, command 32 + 48 + 4 = 84 bytes.

Flags. Sensors: :data:`SF_TORQUE_MODE` the robot's joints are in torque mode,
:data:`SF_STOPPED` the robot (or its simulation) stopped (fall, failure).
Command: :data:`CF_TORQUE` apply the torque references in torque mode; clear: leave
torque mode (the robot holds its joints with its own position loop) and ignore the
references.

A receiver rejects, and counts by class (:data:`REJECT_CLASSES`), every datagram that is

* ``truncated``: shorter than the header + trailer, or than its kind's size;
* ``malformed``: wrong magic, unknown or unexpected kind, longer than its kind's
  size, or a non-finite payload value;
* ``wrong_version``: a version other than :data:`VERSION`;
* ``bad_checksum``: the CRC-32 does not match;
* ``out_of_order``: a sequence number not newer than the last accepted one (duplicates
  too; "newer" is modulo 2^32 within half the range, RFC 1982 serial arithmetic);
* ``stale``: delayed more than the staleness limit: its one-way delay (receive time
  minus the sender's clock) exceeds the smallest delay seen so far by more than the
  limit (the smallest delay absorbs the offset between the two clocks);
* ``foreign``: a valid packet from another address than the peer's.

Checks run in that order (the cheap shape checks first), so random bytes land in
truncated / malformed / wrong_version / bad_checksum and never reach the sequence or
age checks.
"""
from __future__ import annotations

import math
import struct
import zlib
from dataclasses import dataclass, field

import numpy as np

from ..io import N_OUT, N_SEN

MAGIC = b"CMRT"
VERSION = 1
KIND_SENSORS = 1
KIND_COMMAND = 2
NO_ACK = 0xFFFFFFFF

SF_TORQUE_MODE = 1 << 0
SF_STOPPED = 1 << 1
CF_TORQUE = 1 << 0

HEADER = struct.Struct("<4sBBHIIqd")
CRC = struct.Struct("<I")
PAYLOAD_FLOATS = {KIND_SENSORS: N_SEN, KIND_COMMAND: N_OUT}
SIZES = {k: HEADER.size + 8 * n + CRC.size for k, n in PAYLOAD_FLOATS.items()}

REJECT_CLASSES = ("truncated", "malformed", "wrong_version", "bad_checksum", "out_of_order",
                  "stale", "foreign")


@dataclass
class Packet:
    """A decoded packet. ``values``: the payload (float64 array, N_SEN or N_OUT)."""
    kind: int
    flags: int
    seq: int
    ack: int
    sent_ns: int
    robot_t: float
    values: np.ndarray


def encode(kind: int, seq: int, values, *, flags: int = 0, ack: int = 0, sent_ns: int = 0,
           robot_t: float = 0.0, version: int = VERSION) -> bytes:
    """One packet as bytes (see the module docstring). ``values``: the payload floats."""
    n = PAYLOAD_FLOATS[kind]
    v = np.ascontiguousarray(values, dtype="<f8")
    if v.shape != (n,):
        raise ValueError(f"packet kind {kind} carries {n} floats, got shape {v.shape}")
    body = HEADER.pack(MAGIC, version, kind, flags & 0xFFFF, seq & 0xFFFFFFFF, ack & 0xFFFFFFFF,
                       int(sent_ns), float(robot_t)) + v.tobytes()
    return body + CRC.pack(zlib.crc32(body))


def check(data: bytes, expect_kind: int):
    """(Packet, None) for a well-formed packet of ``expect_kind``, else (None, class)
    with the reject class of the first failed shape check (no sequence / age checks)."""
    n = len(data)
    if n < HEADER.size + CRC.size:
        return None, "truncated"
    magic, version, kind, flags, seq, ack, sent_ns, robot_t = HEADER.unpack_from(data, 0)
    if magic != MAGIC:
        return None, "malformed"
    if version != VERSION:
        return None, "wrong_version"
    if kind != expect_kind:
        return None, "malformed"
    size = SIZES[kind]
    if n < size:
        return None, "truncated"
    if n > size:
        return None, "malformed"
    if zlib.crc32(memoryview(data)[:size - CRC.size]) != CRC.unpack_from(data, size - CRC.size)[0]:
        return None, "bad_checksum"
    values = np.frombuffer(data, dtype="<f8", count=PAYLOAD_FLOATS[kind], offset=HEADER.size)
    if not (math.isfinite(robot_t) and np.isfinite(values).all()):
        return None, "malformed"
    return Packet(kind, flags, seq, ack, sent_ns, robot_t, values.astype(np.float64)), None


def seq_newer(a: int, b: int) -> bool:
    """True when sequence number a is newer than b (RFC 1982 serial arithmetic, 32 bit)."""
    d = (a - b) & 0xFFFFFFFF
    return 0 < d < 0x80000000


@dataclass
class Receiver:
    """Stateful acceptance of one peer's packets: shape checks (:func:`check`), then the
    sequence, staleness and peer checks. Rejections are counted in ``rejected``."""
    expect_kind: int
    stale_ns: int = 20_000_000
    peer: tuple | None = None          # accept only this (host, port); None: anyone
    rejected: dict = field(default_factory=lambda: dict.fromkeys(REJECT_CLASSES, 0))
    accepted: int = 0
    last_seq: int | None = None
    min_delay_ns: int | None = None

    def accept(self, data: bytes, addr, recv_ns: int):
        """The Packet if it is accepted, else None (and its class counted)."""
        pkt, why = check(data, self.expect_kind)
        if pkt is None:
            self.rejected[why] += 1
            return None
        if self.peer is not None and tuple(addr[:2]) != self.peer:
            self.rejected["foreign"] += 1
            return None
        if self.last_seq is not None and not seq_newer(pkt.seq, self.last_seq):
            self.rejected["out_of_order"] += 1
            return None
        delay = recv_ns - pkt.sent_ns
        if self.min_delay_ns is None or delay < self.min_delay_ns:
            self.min_delay_ns = delay
        if delay - self.min_delay_ns > self.stale_ns:
            self.rejected["stale"] += 1
            return None
        self.last_seq = pkt.seq
        self.accepted += 1
        return pkt

    def reject_total(self) -> int:
        return int(sum(self.rejected.values()))
