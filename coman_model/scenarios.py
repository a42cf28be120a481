"""Ready-made CoMan runs: each function returns ``(data, hooks, meta)`` for mbs.dirdyn.simulate.

* :func:`stand`: home posture on the ground, every actuated joint under the motor
  position loop (sea.MODE_POSITION, q_ref = home; in 3D this is also the report's
  "zero-position controller" of the non-sagittal joints);
* :func:`drop`: the same, released from ``height`` (5 cm) above the ground;
* :func:`hang`: SkyWalker hung by its two neck ropes (constraints, or tension-only rope
  links), no muscle activity: joints under zero torque (torque loop, tau_ref = 0) or a
  weak joint impedance.

``meta`` holds the model name, total mass, scenario options, ground parameters, the
actuated joints (order of the ``joint_torque`` / ``torque_ref`` / ``motor_torque``
channels), which of them are SEA, and the contact points; pass it as
``simulate(data, hooks, ..., meta=meta)``.

Usage::

    from mbs.dirdyn import simulate
    from coman_model import scenarios
    data, hooks, meta = scenarios.stand()
    run = simulate(data, hooks, t_end=5.0, meta=meta, out="runs/stand")
"""
from __future__ import annotations


import mbs
from mbs.data import MbsData

from . import ground, plant, sea
from .description import HIP_HEIGHT

#: weak joint impedance of ``hang(hold="weak")`` [EST]: K_p [N m/rad], D_p [N m s/rad]
WEAK_HOLD = (5.0, 0.5)

SCENARIOS = {
    "stand": "home posture on the ground under joint position control (GroundWalker; --model coman: 3D)",
    "drop": "home posture dropped from 5 cm onto the ground, position control",
    "hang": "SkyWalker hung by two neck ropes (--ropes constraints|links), zero torque (--hold weak: weak PD)",
}


def _actuators(eq, mode, stiff, gains=None):
    """[(joint, kind, K, D, fill_block options)] of every actuated coordinate."""
    out = []
    for joint, kind, K, D in plant.actuator_table(eq, stiff):
        q_ref = float(eq.q0[eq.joint_index(joint)])
        if mode == "position" and kind != sea.KIND_IDEAL:
            opts = sea.position_hold(K, D, q_ref)
        elif mode == "position":  # ideal source: a stiff joint PD
            opts = dict(mode="ideal", kp=300.0, dp=3.0, q_ref=q_ref)
        else:
            kp, dp = gains or (0.0, 0.0)
            opts = dict(mode="torque" if kind != sea.KIND_IDEAL else "ideal", kp=kp, dp=dp,
                        q_ref=q_ref)
        out.append((joint, kind, K, D, opts))
    return out


def build(model, mode="position", gains=None, ground_kind="coman", stiff="hd",
          fall_z=plant.FALL_Z, ropes=None, ground_overrides=None, scenario=None):
    """(data, hooks, meta) of `model` at its home q0 with the given joint control.

    mode: 'position' (motor position loop to q0) or 'torque' (torque loop; gains =
    (K_p, D_p) of the joint impedance, None = zero torque). ropes: None, 'constraints'
    or 'links' (tension-only rope forces through the link_forces hook).
    """
    eq = model if isinstance(model, mbs.GeneratedModel) else mbs.load(model)
    gp = ground.ground_params(ground_kind, **(ground_overrides or {}))
    contacts = ground.contact_points(eq)
    acts = _actuators(eq, mode, stiff, gains)
    hooks = plant.make_hooks(eq, acts, contacts, gp, fall_z=fall_z, links=ropes == "links")
    data = MbsData(eq, hooks.n_ux)
    meta = dict(scenario=scenario, model_name=eq.name, total_mass=plant.total_mass(eq),
                control=mode, ground_set=ground_kind, ground_params=gp, stiff_joints=stiff,
                actuated_joints=[a[0] for a in acts],
                sea_joints=[a[0] for a in acts if a[1] == sea.KIND_SEA],
                actuator_kind={a[0]: {1: "sea", 2: "harmonic_drive", 3: "ideal"}[a[1]] for a in acts},
                actuator_gains={a[0]: a[4] for a in acts},
                contact_points=[c[0] for c in contacts], fall_z=fall_z, ropes=ropes)
    return data, hooks, meta


def _sync_motors(data, hooks):
    data.ux = plant.initial_motor_states(hooks.user, data.q, hooks.n_ux)


def static_sink(eq, n_points):
    """Vertical penetration [m] that carries the robot's weight evenly on n points."""
    return plant.ground_sink(eq, n_points, ground.COMAN)


def stand(model="coman_groundwalker", ground_kind="coman", stiff="hd", sink=True):
    """Home posture standing on the ground under the motor position loop.

    sink: start with the soles already pressed in by the static penetration (2.5 mm in
    2D with Table 4.1's k_gz), which removes most of the initial settling.
    """
    data, hooks, meta = build(model, "position", ground_kind=ground_kind, stiff=stiff,
                              scenario="stand")
    if sink:
        dz = plant.ground_sink(data.eq, len(meta["contact_points"]), meta["ground_params"])
        data.set(FB_T3=HIP_HEIGHT - dz)
        meta["initial_sink"] = dz
    _sync_motors(data, hooks)
    return data, hooks, meta


def drop(model="coman_groundwalker", height=0.05, ground_kind="coman", stiff="hd"):
    """Home posture released `height` [m] (soles) above the ground, position loop."""
    data, hooks, meta = build(model, "position", ground_kind=ground_kind, stiff=stiff,
                              scenario="drop")
    data.set(FB_T3=HIP_HEIGHT + height)
    meta["drop_height"] = height
    _sync_motors(data, hooks)
    return data, hooks, meta


def hang(ropes="constraints", hold="zero", ground_kind="coman"):
    """SkyWalker hung by its neck ropes, no muscle activity.

    ropes: 'constraints' (coman_skywalker: two distance constraints, report 7.1) or
    'links' (coman_skywalker_ropes: tension-only ropes, pre-stretched by the static
    load so the start is at rest). hold: 'zero' (torque loop with tau_ref = 0) or
    'weak' (joint impedance WEAK_HOLD to home).
    """
    if ropes not in ("constraints", "links"):
        raise ValueError("ropes must be 'constraints' or 'links'")
    if hold not in ("zero", "weak"):
        raise ValueError("hold must be 'zero' or 'weak'")
    model = "coman_skywalker" if ropes == "constraints" else "coman_skywalker_ropes"
    data, hooks, meta = build(model, "torque", gains=WEAK_HOLD if hold == "weak" else None,
                              ground_kind=ground_kind, fall_z=None, ropes=ropes,
                              scenario="hang")
    meta["hold"] = hold
    if ropes == "links":
        stretch = meta["total_mass"] * plant.gravity(data.eq) / (2 * plant.ROPE_K)
        i = data.eq.joint_index("FB_T3")
        data.q[i] -= stretch
        meta["initial_rope_stretch"] = stretch
    _sync_motors(data, hooks)
    return data, hooks, meta


def run(name, t_end, model=None, out=None, dt=5e-4, save_every=None, progress=None, **options):
    """Set up scenario `name` and simulate it; returns the Run."""
    from mbs.dirdyn import simulate
    func = {"stand": stand, "drop": drop, "hang": hang}[name]
    if model is not None:
        options["model"] = model
    data, hooks, meta = func(**options)
    if save_every is None:
        save_every = max(1, int(round(0.005 / dt)))  # 200 Hz records
    return simulate(data, hooks, t_end=t_end, dt=dt, save_every=save_every, out=out,
                    progress=progress, meta=meta)
