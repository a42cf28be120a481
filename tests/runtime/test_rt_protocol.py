"""Wire format (controller.runtime.protocol): every reject class, by hand-made packets."""
import struct
import time
import zlib

import numpy as np
import pytest

from controller.io import N_OUT, N_SEN
from controller.runtime import protocol as pr

PEER = ("127.0.0.1", 4000)


def sensors(seq, sent_ns, values=None, **kw):
    v = np.arange(N_SEN, dtype=float) * 0.01 if values is None else values
    return pr.encode(pr.KIND_SENSORS, seq, v, sent_ns=sent_ns, robot_t=seq * 1e-3, **kw)


def test_round_trip_and_documented_sizes():
    v = np.linspace(-3, 3, N_SEN)
    data = pr.encode(pr.KIND_SENSORS, 7, v, flags=pr.SF_TORQUE_MODE, sent_ns=123, robot_t=0.25)
    assert len(data) == 212 == pr.SIZES[pr.KIND_SENSORS]        # module docstring
    assert len(pr.encode(pr.KIND_COMMAND, 1, np.zeros(N_OUT))) == 84
    pkt, why = pr.check(data, pr.KIND_SENSORS)
    assert why is None
    assert (pkt.seq, pkt.flags, pkt.sent_ns, pkt.robot_t) == (7, pr.SF_TORQUE_MODE, 123, 0.25)
    np.testing.assert_array_equal(pkt.values, v)
    # independent decode of the documented layout
    magic, ver, kind, flags, seq, ack, ns, t = struct.unpack_from("<4sBBHIIqd", data)
    assert (magic, ver, kind, seq) == (b"CMRT", 1, 1, 7)
    assert struct.unpack_from("<I", data, 208)[0] == zlib.crc32(data[:208])
    np.testing.assert_array_equal(np.frombuffer(data[32:208], "<f8"), v)


def _with_crc(body):
    return body + struct.pack("<I", zlib.crc32(body))


def malformed_packets(now):
    """(class, bytes) of every shape-reject class, each a packet that is otherwise valid."""
    good = sensors(1, now)
    body = good[:-4]
    nan = np.zeros(N_SEN)
    nan[3] = np.nan
    return [
        ("truncated", good[:20]),                                  # shorter than a header
        ("truncated", _with_crc(body[:100])),                      # shorter than its kind
        ("malformed", _with_crc(b"XXXX" + body[4:])),              # magic
        ("malformed", _with_crc(body + b"\0" * 8)),                # too long
        ("malformed", pr.encode(pr.KIND_COMMAND, 1, np.zeros(N_OUT))),  # wrong kind
        ("malformed", _with_crc(body[:5] + bytes([9]) + body[6:])),     # unknown kind
        ("malformed", sensors(1, now, values=nan)),                # non-finite value
        ("wrong_version", sensors(1, now, version=2)),
        ("bad_checksum", body + struct.pack("<I", zlib.crc32(body) ^ 1)),
        ("bad_checksum", good[:40] + bytes([good[40] ^ 0xFF]) + good[41:]),  # flipped payload bit
    ]


def test_every_shape_class_rejected_and_counted():
    now = time.monotonic_ns()
    rx = pr.Receiver(pr.KIND_SENSORS, stale_ns=20_000_000, peer=PEER)
    expect = dict.fromkeys(pr.REJECT_CLASSES, 0)
    for cls, data in malformed_packets(now):
        assert rx.accept(data, PEER, now) is None, cls
        expect[cls] += 1
    assert rx.rejected == expect
    assert rx.accepted == 0 and rx.last_seq is None


def test_sequence_staleness_and_peer():
    t = 10**12
    rx = pr.Receiver(pr.KIND_SENSORS, stale_ns=5_000_000, peer=PEER)
    assert rx.accept(sensors(10, t), PEER, t + 100_000) is not None       # delay 0.1 ms
    assert rx.accept(sensors(10, t), PEER, t + 200_000) is None           # duplicate
    assert rx.accept(sensors(9, t), PEER, t + 200_000) is None            # older
    assert rx.rejected["out_of_order"] == 2
    assert rx.accept(sensors(12, t), PEER, t + 6_000_000) is None         # 5.9 ms late
    assert rx.rejected["stale"] == 1
    assert rx.accept(sensors(13, t + 6_000_000), PEER, t + 6_050_000) is not None
    assert rx.accept(sensors(14, t), ("127.0.0.1", 4001), t) is None      # another port
    assert rx.rejected["foreign"] == 1
    # wrap-around: 2^32 - 1 -> 0 is newer (serial arithmetic)
    rx2 = pr.Receiver(pr.KIND_SENSORS)
    assert rx2.accept(sensors(0xFFFFFFFF, t), PEER, t) is not None
    assert rx2.accept(sensors(0, t), PEER, t) is not None
    assert rx.accepted == 2 and rx2.accepted == 2


def test_encode_rejects_wrong_payload():
    with pytest.raises(ValueError, match="carries 22 floats"):
        pr.encode(pr.KIND_SENSORS, 1, np.zeros(6))


def test_random_bytes_never_accepted():
    rng = np.random.default_rng(0)
    rx = pr.Receiver(pr.KIND_SENSORS)
    n = 5000
    for _ in range(n):
        size = int(rng.integers(0, 400))
        data = rng.integers(0, 256, size, dtype=np.uint8).tobytes()
        if rng.random() < 0.3 and size >= 6:   # some with the right magic/version/kind
            data = b"CMRT\x01\x01" + data[6:]
        assert rx.accept(data, PEER, 0) is None
    assert rx.reject_total() == n
