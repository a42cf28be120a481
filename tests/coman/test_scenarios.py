"""Scenarios: hang (SkyWalker ropes as constraints and as links), meta, the CLI and the plot."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import mbs
from coman_model import ground, plant, scenarios
from mbs.dirdyn import simulate
from tests.tools.test_tools_bad_input import tool as tool_module

ROOT = Path(__file__).resolve().parents[2]


def test_hang_constraints_kept():
    data, hooks, meta = scenarios.hang()
    run = simulate(data, hooks, t_end=1.0, save_every=10, meta=meta, progress=False)
    assert run.stop_reason == "t_end reached"
    eq = mbs.load("coman_skywalker")
    h = np.array([np.abs(eq.constraints(q, qd)[0]).max() for q, qd in zip(run.q, run.qd)])
    assert h.max() < 1e-10
    assert run.meta["max_constraint_residual"] < 1e-10
    # zero torque: the SEA torque loop holds the spring torque near 0
    assert np.abs(run["torque_ref"]).max() == 0.0
    assert np.abs(run["joint_torque"][run.t > 0.3]).max() < 0.5
    assert meta["model_name"] == "coman_skywalker" and meta["ropes"] == "constraints"


def test_hang_rope_links_tension_only():
    data, hooks, meta = scenarios.hang(ropes="links", hold="weak")
    assert hooks.link_forces is plant.plant_link_forces
    run = simulate(data, hooks, t_end=1.0, save_every=10, meta=meta, progress=False)
    eq = data.eq
    Z = np.array([eq.link_kinematics(q, qd)[0] for q, qd in zip(run.q, run.qd)])
    stretch = Z - hooks.user[plant.U_ROPE_L]
    # hung at rest on the pre-stretched ropes: tension m g / 2 each, within a few %
    mg = meta["total_mass"] * 9.81
    tension = plant.ROPE_K * stretch[run.t > 0.5]
    assert np.abs(tension.sum(axis=1) - mg).max() < 0.05 * mg
    assert (stretch > 0).all()


def test_stand_meta(tmp_path):
    data, hooks, meta = scenarios.stand()
    run = simulate(data, hooks, t_end=0.05, save_every=10, meta=meta, out=tmp_path, progress=False)
    m = json.loads((tmp_path / "meta.json").read_text())
    assert m["model"] == "coman_groundwalker" and m["stop_reason"] == "t_end reached"
    assert m["total_mass"] == pytest.approx(28.893, abs=1e-3)
    assert set(run.channels) >= {"waist_pos", "grf", "joint_torque"}
    assert run["waist_pos"].shape[1] == 3 and run["grf"].shape[1] == 2
    assert run["joint_torque"].shape[1] == len(m["sea_joints"]) == 6
    assert m["ground_params"]["k_gx"] == 5000.0


def test_3d_setup_without_running():
    """The 3D robot: 23 actuators (14 SEA, 9 Harmonic-Drive-stiff), 8 sole corners."""
    data, hooks, meta = scenarios.stand("coman")
    assert len(meta["actuated_joints"]) == 23 and len(meta["sea_joints"]) == 14
    assert len(meta["contact_points"]) == 8 and hooks.n_ux == 46
    assert meta["actuator_kind"]["RAnkLat"] == "harmonic_drive"
    assert hooks.user[plant.GROUND0 + ground.G_3D] == 1.0  # 3D tangential forces


@pytest.mark.slow
def test_3d_stand():
    data, hooks, meta = scenarios.stand("coman")
    run = simulate(data, hooks, t_end=3.0, save_every=10, meta=meta, progress=False)
    late = run.t > 1.5
    mg = meta["total_mass"] * 9.81
    assert np.abs(run["grf"][late].sum(axis=1) - mg).max() < 0.01 * mg
    assert np.ptp(run["waist_pos"][late, 2]) < 1e-3


def test_cli_help_and_plot(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "simulate.py"), "--help"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0
    for name in ("stand", "drop", "hang"):
        assert name in out.stdout
    data, hooks, meta = scenarios.stand()
    simulate(data, hooks, t_end=0.2, save_every=10, meta=meta, out=tmp_path / "run", progress=False)
    png = tool_module("plot_run").plot_run(tmp_path / "run")
    assert png.exists() and png.stat().st_size > 10000
