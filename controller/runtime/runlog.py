"""The runtime's log: a run folder in the simulations' format (``mbs.results``).

``data.npz`` holds the base arrays of a simulation record, ``t`` (controller time of
each period from the loop start [s]), ``q`` and ``qd`` (the robot's sagittal joint
angles and rates, ``meta["joints"]`` = controller.io.ROBOT_JOINTS order), and
``qdd``, ``Qq``, ``Qc``, ``ux`` with zero columns (not measured on a robot), plus the
named channels of :data:`CHANNELS`. ``meta.json`` has the run's description (the
runtime config, controller parameters, robot address, joints), ``summary.json`` the
counters, period and jitter statistics, events and stop reason. ``mbs.results.load_run``
and ``tools/plot_run.py`` read it like a simulation run. Written with numpy and json only
(the runtime imports neither mbs nor coman_model).

Rows are written into preallocated blocks (no allocation per period once a block is
open; a new block of ``block`` rows every ``block`` periods).
"""
from __future__ import annotations

import json
import platform
import subprocess
from pathlib import Path

import numpy as np

from .. import hg_main
from ..io import N_IN, N_OUT, N_SEN, ROBOT_JOINTS, SEN_GRF, SEN_PITCH, SEN_Q, SEN_QD, SEN_TAU
from ..params import MUSCLE_NAMES, N_MUSCLES

BASE_EMPTY = ("qdd", "Qq", "Qc", "ux")

#: per-period channels (name: width), besides t, q, qd. Torques in N m, robot convention
#: unless said; names shared with the simulation record (coman_model.interface.channels)
#: where the quantity is the same.
CHANNELS = {
    "robot_t": 1,          # robot time of the sensor packet used [s]
    "sensor_seq": 1,       # its sequence number
    "sensor_age": 1,       # wall time since that packet arrived [s] (watchdog input)
    "phase": 1,            # loop.PHASE_NAMES index
    "torque_on": 1,        # 1: torque references sent in torque mode
    "fault": 1,            # 1: watchdog or limit latched
    "joint_torque": 6,     # measured joint torques (robot sensors)
    "grf_raw": 2,          # foot force sensors as read [N]
    "grf": 2,              # minus the calibrated offsets [N] (the controller's input)
    "trunk_pitch": 2,      # IMU pitch [rad] and rate [rad/s]
    "tau_ref_robot": 6,    # controller output, robot convention, before gating and clamp
    "torque_ref": 6,       # the references sent (zero while disabled, clamped)
    "ctrl_in": N_IN,       # controller inputs (controller.io layout)
    "ctrl_out": N_OUT,     # controller outputs (paper convention)
    "l_ce_rate": 1,        # max |dl_CE/dt| / l_opt over the muscles in the period [1/s]
    "stim": N_MUSCLES, "act": N_MUSCLES, "f_mtu": N_MUSCLES, "stance": 2, "ds": 2,
    "wall_t": 1,           # wall-clock start of the period from the loop start [s]
    "work_us": 1,          # time spent in the period's work [us]
}


def _git_revision():
    try:
        root = Path(__file__).resolve().parents[2]
        r = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                           text=True, timeout=5)
        return r.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


class RunLog:
    """Collects one row per period and writes the run folder."""

    def __init__(self, folder, block: int = 20000):
        self.folder = Path(folder)
        self.block = int(block)
        off, self.slices = 0, {}
        for name, w in (("t", 1), ("q", 6), ("qd", 6)) + tuple(CHANNELS.items()):
            self.slices[name] = slice(off, off + w)
            off += w
        self.width = off
        self._blocks = []
        self._n_in_block = self.block
        s = self.slices
        self._t, self._q, self._qd = s["t"].start, s["q"], s["qd"]
        self.n = 0

    def _next(self):
        if self._n_in_block == self.block:
            self._blocks.append(np.zeros((self.block, self.width)))
            self._n_in_block = 0
        r = self._blocks[-1][self._n_in_block]
        self._n_in_block += 1
        self.n += 1
        return r

    def row(self, rt, k, wall_ns, work_ns):
        """Append the state of runtime ``rt`` after period k."""
        r = self._next()
        s = self.slices
        sen = rt.sensors
        st = rt.state
        p = rt._last_pkt
        r[self._t] = k * rt.dt
        r[self._q] = sen[SEN_Q:SEN_Q + 6]
        r[self._qd] = sen[SEN_QD:SEN_QD + 6]
        r[s["robot_t"].start] = p.robot_t if p is not None else np.nan
        r[s["sensor_seq"].start] = p.seq if p is not None else -1
        r[s["sensor_age"].start] = ((rt._t0_ns + wall_ns - rt._last_recv_ns) / 1e9
                                    if rt._last_recv_ns is not None else np.nan)
        r[s["phase"].start] = rt.phase
        r[s["torque_on"].start] = rt.torque_on and rt.fault is None
        r[s["fault"].start] = rt.fault is not None
        r[s["joint_torque"]] = sen[SEN_TAU:SEN_TAU + 6]
        r[s["grf_raw"]] = sen[SEN_GRF:SEN_GRF + 2]
        r[s["grf"]] = sen[SEN_GRF:SEN_GRF + 2] - rt.grf_offset
        r[s["trunk_pitch"]] = sen[SEN_PITCH:SEN_PITCH + 2]
        r[s["tau_ref_robot"]] = rt.tau_raw
        r[s["torque_ref"]] = rt.tau_cmd
        r[s["ctrl_in"]] = rt.inputs
        r[s["ctrl_out"]] = rt.out
        r[s["l_ce_rate"].start] = rt.l_ce_rate
        r[s["stim"]] = st[hg_main.S_STIM:hg_main.S_STIM + N_MUSCLES]
        r[s["act"]] = st[hg_main.S_ACT:hg_main.S_ACT + N_MUSCLES]
        r[s["f_mtu"]] = st[hg_main.S_F_MTU:hg_main.S_F_MTU + N_MUSCLES]
        r[s["stance"]] = st[hg_main.S_STANCE:hg_main.S_STANCE + 2]
        r[s["ds"]] = st[hg_main.S_DS:hg_main.S_DS + 2]
        r[s["wall_t"].start] = wall_ns / 1e9
        r[s["work_us"].start] = work_ns / 1e3

    def table(self) -> np.ndarray:
        if not self._blocks:
            return np.zeros((0, self.width))
        return np.concatenate(self._blocks)[:self.n]

    def write(self, meta: dict, summary: dict):
        """Write data.npz, meta.json and summary.json into the folder."""
        self.folder.mkdir(parents=True, exist_ok=True)
        tab = self.table()
        n = tab.shape[0]
        arrays = {}
        for name, sl in self.slices.items():
            a = tab[:, sl]
            arrays[name] = a[:, 0].copy() if sl.stop - sl.start == 1 else a.copy()
        for name in BASE_EMPTY:
            arrays[name] = np.zeros((n, 0))
        np.savez_compressed(self.folder / "data.npz", **arrays)
        full = dict(model="robot", scenario="runtime", source="controller.runtime",
                    joints=list(ROBOT_JOINTS), actuated_joints=list(ROBOT_JOINTS),
                    sea_joints=list(ROBOT_JOINTS), control="torque",
                    robot_joints=list(ROBOT_JOINTS), muscles=list(MUSCLE_NAMES),
                    sensor_layout=N_SEN, measured=["t", "q", "qd"] + list(CHANNELS),
                    not_measured=list(BASE_EMPTY), git_revision=_git_revision(),
                    python=platform.python_version())
        full.update(meta)
        full["stop_reason"] = summary.get("stop_reason")
        (self.folder / "meta.json").write_text(json.dumps(full, indent=1, default=_json_default) + "\n")
        (self.folder / "summary.json").write_text(json.dumps(summary, indent=1, default=_json_default) + "\n")
        return self.folder


def _json_default(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    if isinstance(x, float):
        return None
    return str(x)
