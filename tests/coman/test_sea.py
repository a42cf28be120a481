"""SEA actuators: torque-loop step response (documented settling/overshoot), saturation,
position loop, and the SEA hooks inside a full GroundWalker run."""
import numpy as np
import pytest

from coman_model import plant, scenarios, sea


@pytest.fixture(scope="module")
def stand_run():
    from mbs.dirdyn import simulate
    data, hooks, meta = scenarios.stand()
    return simulate(data, hooks, t_end=2.0, save_every=10, meta=meta, progress=False), meta


def test_parameters_from_spec():
    # spec coman.md 10.1-10.2
    assert sea.J_MOTOR == pytest.approx((5.4e-6 + 8.47e-6) * 100 ** 2, rel=1e-3)
    assert sea.SEA_JOINTS["RKneeSag"] == (395.46, 0.198)
    assert sea.SEA_JOINTS["LShLat"][0] == 120.0
    assert "RHipLat" not in sea.SEA_JOINTS and "RShYaw" not in sea.SEA_JOINTS
    assert len(sea.SEA_JOINTS) == 14  # 14 of the 23 core joints are compliant
    table = dict((j, (k, K)) for j, k, K, _ in sea.actuator_table(["RHipSag", "RAnkLat"]))
    assert table["RHipSag"] == (sea.KIND_SEA, 395.46) and table["RAnkLat"] == (sea.KIND_HD, 8400.0)
    assert sea.actuator_table(["RAnkLat"], stiff="ideal")[0][1] == sea.KIND_IDEAL


@pytest.mark.parametrize("K, settle_max, rise", [(395.46, 0.060, 0.020), (120.0, 0.105, 0.036)])
def test_torque_step_response_documented(K, settle_max, rise):
    """Held link, 10 N m step: overshoot 4.6 % (zeta 0.7), 2 % settling 0.056 s (leg SEA)
    / 0.102 s (arm SEA), as documented in coman_model.sea."""
    t, tau, tm = sea.step_response(10.0, K=K, t_end=0.4)
    over, settle, rise_t = sea.step_metrics(t, tau, 10.0)
    assert over == pytest.approx(0.046, abs=0.005)
    assert settle <= settle_max
    assert settle >= settle_max - 0.015
    assert rise_t == pytest.approx(rise, abs=0.002)
    assert tau[-1] == pytest.approx(10.0, rel=1e-6)  # exact static gain (feed-forward)


def test_gain_design_formula():
    kpt, kdt = sea.torque_loop_gains(395.46)
    wn = np.sqrt((1 + kpt) * 395.46 / sea.J_MOTOR)
    assert wn == pytest.approx(106.8, abs=0.1)
    assert kdt == pytest.approx(0.0514, abs=1e-4)


def test_torque_saturation():
    """A 100 N m reference: the motor torque never exceeds 50 N m and the spring torque
    settles at the saturation value (the reference is clipped, so no ringing)."""
    t, tau, tm = sea.step_response(100.0, t_end=0.6)
    assert np.abs(tm).max() <= sea.TAU_MAX + 1e-12
    assert np.abs(tm).max() == pytest.approx(sea.TAU_MAX)
    assert tau[-1] == pytest.approx(sea.TAU_MAX, rel=1e-4)
    assert tau.max() < 1.1 * sea.TAU_MAX
    t, tau, tm = sea.step_response(-100.0, t_end=0.6)
    assert tm.min() >= -sea.TAU_MAX - 1e-12 and tau[-1] == pytest.approx(-sea.TAU_MAX, rel=1e-4)


def test_position_loop_static_stiffness():
    """Motor position loop: q_ref = 0.1 rad with the link held at 0: the spring carries
    K_s Kp / (K_s + Kp) x 0.1 (series stiffnesses)."""
    kp, dp = sea.position_loop_gains(395.46)
    t, tau, tm = sea.step_response(0.0, mode="position", kp=kp, dp=dp, q_ref=0.1, t_end=0.5)
    assert tau[-1] == pytest.approx(395.46 * kp / (395.46 + kp) * 0.1, rel=1e-4)
    over, settle, _ = sea.step_metrics(t, tau, tau[-1])
    assert over < 0.06 and settle < 0.06


def test_layout_offsets_disjoint():
    """Every block of the walk's user array (plant, controller, experiment) lies inside
    the array and overlaps no other; the nested controller flags lie inside the plant's
    controller area; the hooks' constants are the blocks' offsets."""
    from coman_model import experiments, interface
    lay = experiments.LAYOUT
    spans = sorted((b.offset, b.end, b.name) for part in lay.chain() for b in part.blocks.values())
    for (a0, a1, na), (b0, b1, nb) in zip(spans, spans[1:]):
        assert a1 <= b0, (na, nb)
    assert spans[0][0] == 0 and spans[-1][1] == lay.size
    inner = [(b.offset, b.end) for b in interface.CTRL.blocks.values()]
    assert plant.CTRL.offset <= min(inner)[0] and max(e for _, e in inner) <= plant.CTRL.end
    blocks = plant.LAYOUT.blocks
    assert (plant.ACT0, plant.CONT0, plant.GROUND0) == tuple(
        blocks[n].offset for n in ("actuators", "contacts", "ground"))
    assert blocks["actuators"].width == sea.ACT_W and blocks["actuators"].count == plant.MAX_ACT
    assert max(sea.A_KIND, sea.A_IDEAL, sea.A_TFF) < sea.ACT_W


def test_sea_in_groundwalker_torque_tracking(stand_run):
    """In the standing GroundWalker the recorded joint torque is the spring deflection
    and equals the Qq the simulator applied (SEA spring is the only joint force)."""
    run, meta = stand_run
    assert meta["sea_joints"] == ["RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag"]
    tau = run["joint_torque"]
    idx = [run.meta["joints"].index(j) for j in meta["actuated_joints"]]
    # Qq = K (theta - q) + D (omega - qd); the damping part is small at rest
    late = run.t > 1.0
    assert np.abs(run.Qq[late][:, idx] - tau[late]).max() < 0.05
    assert np.abs(run["motor_torque"]).max() <= sea.TAU_MAX
