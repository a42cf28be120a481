"""Robot <-> controller mapping (coman_controller.md s.1) and the array contract."""
import math

import numpy as np
import pytest

from controller import io


def test_robot_to_inputs_hand_mapping():
    q = np.array([0.1, 0.2, 0.3, -0.4, 0.5, -0.6])
    qd = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    a = np.zeros(io.N_IN)
    io.robot_to_inputs(0.25, q, qd, 100.0, 50.0, 0.07, -0.2, a)
    assert a[io.IN_TIME] == 0.25
    assert a[io.IN_Q_HIP_R] == pytest.approx(math.pi + 0.1)
    assert a[io.IN_Q_KNEE_R] == pytest.approx(math.pi - 0.2)
    assert a[io.IN_Q_ANK_R] == pytest.approx(math.pi / 2 + 0.3)
    assert a[io.IN_Q_HIP_L] == pytest.approx(math.pi - 0.4)
    assert a[io.IN_Q_KNEE_L] == pytest.approx(math.pi - 0.5)
    assert a[io.IN_Q_ANK_L] == pytest.approx(math.pi / 2 - 0.6)
    assert list(a[io.IN_QD_HIP_R:io.IN_QD_ANK_L + 1]) == [1.0, -2.0, 3.0, 4.0, -5.0, 6.0]
    assert (a[io.IN_GRF_R], a[io.IN_GRF_L], a[io.IN_THETA], a[io.IN_DTHETA]) == (100.0, 50.0, 0.07, -0.2)
    back = np.zeros(6)
    io.robot_angles(a, back)
    assert np.allclose(back, q, atol=1e-15)


def test_straight_leg_is_paper_neutral():
    c = io.ControllerInputs.from_robot(0.0, np.zeros(6), np.zeros(6), 0, 0, 0, 0)
    assert (c.hip_r, c.knee_r, c.ankle_r) == (math.pi, math.pi, math.pi / 2)


def test_outputs_to_robot_flips_knee_only():
    out = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    t = np.zeros(6)
    io.outputs_to_robot(out, t)
    assert list(t) == [1.0, -2.0, 3.0, 4.0, -5.0, 6.0]
    assert list(io.ControllerOutputs.from_array(out).to_robot()) == list(t)


def test_dataclass_array_round_trip_and_layout():
    c = io.ControllerInputs(*[float(i) for i in range(io.N_IN)])
    a = c.to_array()
    assert list(a) == list(range(io.N_IN))
    assert io.ControllerInputs.from_array(a) == c
    assert a[io.IN_GRF_L] == c.grf_l and a[io.IN_QD_KNEE_L] == c.dknee_l
    o = io.ControllerOutputs(1, 2, 3, 4, 5, 6)
    assert io.ControllerOutputs.from_array(o.to_array()) == o
    assert o.to_array()[io.OUT_KNEE_L] == 5
    with pytest.raises(ValueError):
        io.ControllerInputs.from_array(np.zeros(3))


def test_offsets_are_consecutive_and_checked():
    """controller.layout.Offsets: blocks one after the other, bad ones named; the
    sensor layout covers SENSOR_NAMES exactly."""
    from controller.layout import Offsets
    lay = Offsets("x")
    assert (lay.block("a", 3), lay.block("b"), lay.size) == (0, 3, 4)
    with pytest.raises(ValueError, match="x: block 'a' is defined twice"):
        lay.block("a")
    with pytest.raises(ValueError, match="x: block 'c' needs a width >= 1"):
        lay.block("c", 0)
    assert "    3     1  b" in lay.describe()
    widths = [w for _, w, _ in io.SENSORS.blocks.values()]
    assert sum(widths) == io.N_SEN == len(io.SENSOR_NAMES)
    assert io.INPUTS.size == io.N_IN
