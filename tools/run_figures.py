"""The report's kinds of figure of a CoMan run folder (``tools/plot_run.py --figure``).

Each figure function takes ``(run, other, legs)``: an :class:`mbs.results.Run`, an
optional second run to overlay (thin black / grey lines) and the legs to show
(``("right", "left")`` or one of them), and returns a matplotlib Figure. They read the
recorded channels only (never simulate): the walk and experiment records of
:func:`coman_model.interface.channels`, and the robot runtime logs (which name the muscle
channels ``stim``, ``act``, ``f_mtu``). A figure whose channel is missing raises
:class:`FigureError` naming the run, the figure and the channel.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from controller.params import MUSCLE_NAMES  # noqa: E402
from mbs.results import load_run  # noqa: E402

LEGS = ("right", "left")
SAGITTAL = ("Hip", "Knee", "Ank")
#: one colour per sagittal joint in every figure (the report keeps its joint colours, s.7.1.1)
JOINT_COLORS = ("tab:blue", "tab:green", "tab:red")
LEG_COLORS = ("tab:red", "tab:blue")
MUSCLE_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple",
                 "tab:brown", "tab:pink")
#: the walk's earlier channel names (and the robot runtime log's) for the same values
ALIASES = {"stimulation": "stim", "activation": "act", "muscle_force": "f_mtu"}
#: the fall threshold of the design (report Table 5.1 waist height) when a run has none
FALL_Z = 0.35


def run_label(run):
    """Short name of a run for titles: scenario and model, or the robot runtime."""
    m = run.meta
    if m.get("scenario") == "runtime":
        return f"robot runtime ({m.get('robot_address', ['?'])[0]})"
    return f"{m.get('scenario') or 'run'}: {m.get('model', '?')}"


class CompareError(ValueError):
    """--compare of two runs that cannot be compared (different models)."""


def check_comparable(run, other, run_dir="RUN", other_dir="RUN2"):
    """CompareError unless `run` and `other` are of the same model (name and description
    hash); a robot runtime log (model 'robot') compares with any CoMan model."""
    ma, mb = run.meta.get("model"), other.meta.get("model")
    if "robot" in (ma, mb):
        sim = mb if ma == "robot" else ma
        if sim == "robot" or str(sim).startswith("coman"):
            return
        raise CompareError(f"--compare: {run_dir} is model {ma!r} and {other_dir} is model "
                           f"{mb!r}: a robot log compares only with a CoMan model")
    if ma != mb:
        raise CompareError(f"--compare: {run_dir} is a run of model {ma!r} and {other_dir} of "
                           f"model {mb!r}; runs of different models are not compared "
                           "(their joints, channels and scales differ)")
    ha, hb = run.meta.get("description_hash"), other.meta.get("description_hash")
    if ha and hb and ha != hb:
        raise CompareError(f"--compare: {run_dir} and {other_dir} are both model {ma!r} but "
                           f"of different descriptions (hash {ha[:12]} vs {hb[:12]}); "
                           "regenerate and re-run one of them")


class FigureError(ValueError):
    """A figure that cannot be drawn from this run (missing channel, no gait cycle)."""


def joint_name(leg, k):
    """Sagittal joint k (0 hip, 1 knee, 2 ankle) of leg 'right' / 'left': e.g. LKneeSag."""
    return f"{leg[0].upper()}{SAGITTAL[k]}Sag"


def channel(run, name, figure, required=True):
    """Recorded channel `name` (or its alias), None when absent and not required."""
    for key in (name, ALIASES.get(name)):
        if key and key in run.channels:
            return run.channels[key]
    if required:
        raise FigureError(f"--figure {figure}: run {run_label(run)} has no channel {name!r} "
                          f"(has {', '.join(run.channels)})")
    return None


def _torque_columns(run, figure):
    """(SEA torques {joint: (n,)}, references {joint: (n,)}): the spring torque and the
    controller's reference (tau_ref_robot, robot convention; else the loop reference)."""
    tau = channel(run, "joint_torque", figure)
    acts = run.meta.get("actuated_joints") or []
    ref_robot = channel(run, "tau_ref_robot", figure, required=False)
    ref_loop = channel(run, "torque_ref", figure, required=False)
    out_tau, out_ref = {}, {}
    for leg in LEGS:
        for k in range(3):
            j = joint_name(leg, k)
            if j in acts:
                out_tau[j] = tau[:, acts.index(j)]
                if ref_robot is not None:
                    out_ref[j] = ref_robot[:, 3 * LEGS.index(leg) + k]
                elif ref_loop is not None:
                    out_ref[j] = ref_loop[:, acts.index(j)]
    return out_tau, out_ref


def _finish(fig, axes, title, run, other):
    sub = f"{title}\n{run_label(run)}"
    if other is not None:
        sub += f"; thin black / grey: {run_label(other)}"
    fig.suptitle(sub, fontsize=10)
    for ax in np.ravel(axes):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def _muscle_panels(run, other, legs, name, scale, ylabel, title):
    y = channel(run, name, title)
    yb = channel(other, name, title, required=False) if other is not None else None
    fig, axes = plt.subplots(1, len(legs), figsize=(6.5 * len(legs), 4.5), squeeze=False,
                             sharey=True)
    for c, leg in enumerate(legs):
        ax = axes[0, c]
        o = 7 * LEGS.index(leg)
        for m, mus in enumerate(MUSCLE_NAMES):
            ax.plot(run.t, y[:, o + m] * scale, color=MUSCLE_COLORS[m], lw=1.0, label=mus)
            if yb is not None:
                ax.plot(other.t, yb[:, o + m] * scale, color="k", lw=0.6, ls=":")
        ax.set_title(f"{leg} leg", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=7, ncol=4, loc="best")
    axes[0, 0].set_ylabel(ylabel)
    return _finish(fig, axes, title, run, other)


def fig_lce(run, other, legs):
    """CE lengths of the 7 muscles per leg [mm] (report fig. 3.7)."""
    return _muscle_panels(run, other, legs, "l_ce", 1e3, "CE length l_CE [mm]",
                          "CE lengths l_CE of the Hill muscles (report fig. 3.7)")


def fig_muscle_force(run, other, legs):
    """MTU forces of the 7 muscles per leg [N] (report fig. 3.8-3.10)."""
    return _muscle_panels(run, other, legs, "muscle_force", 1.0, "MTU force F_se [N]",
                          "muscle forces (report fig. 3.8-3.10)")


def fig_waist(run, other, legs):
    """Waist height and the fall threshold [m] (report fig. 5.4)."""
    w = channel(run, "waist_pos", "waist")
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(run.t, w[:, 2], color="tab:blue", label="waist height")
    if other is not None and "waist_pos" in other.channels:
        ax.plot(other.t, other["waist_pos"][:, 2], color="k", lw=0.7, label="waist height (compare)")
    fz = run.meta.get("fall_z")
    label = "fall threshold" if fz is not None else "fall threshold (not checked in this run)"
    ax.axhline(FALL_Z if fz is None else fz, color="tab:green", label=f"{label}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("waist height z [m]")
    ax.legend(fontsize=8)
    return _finish(fig, ax, "waist height and the fall threshold (report fig. 5.4)", run, other)


def fig_torques(run, other, legs):
    """Sagittal SEA torques and the controller's references per leg [N m] (report fig.
    5.5, 7.9, 7.21-7.25)."""
    tau, ref = _torque_columns(run, "torques")
    tb, rb = _torque_columns(other, "torques") if other is not None else ({}, {})
    fig, axes = plt.subplots(3, len(legs), figsize=(6.5 * len(legs), 8), squeeze=False,
                             sharex=True)
    for c, leg in enumerate(legs):
        for k in range(3):
            ax = axes[k, c]
            j = joint_name(leg, k)
            if j not in tau:
                raise FigureError(f"--figure torques: run {run_label(run)} has no actuator {j}")
            ax.plot(run.t, tau[j], color=JOINT_COLORS[k], lw=1.0, label="SEA torque")
            if j in ref:
                ax.plot(run.t, ref[j], color="k", lw=0.9, ls="--", label="reference")
            if j in tb:
                ax.plot(other.t, tb[j], color="tab:gray", lw=0.6, label="SEA torque (compare)")
            if j in rb:
                ax.plot(other.t, rb[j], color="k", lw=0.5, ls=":", label="reference (compare)")
            ax.set_title(j, fontsize=9)
            ax.set_ylabel("torque [N m]")
        axes[0, c].legend(fontsize=7, loc="best")
        axes[-1, c].set_xlabel("t [s]")
    return _finish(fig, axes, "sagittal joint torques and their references (black dashed) "
                   "(report fig. 5.5, 7.9)", run, other)


def fig_joint_angles(run, other, legs):
    """Sagittal joint angles per leg [deg], robot convention (report fig. 7.7)."""
    joints = run.meta.get("joints", [])
    fig, axes = plt.subplots(1, len(legs), figsize=(6.5 * len(legs), 4.5), squeeze=False,
                             sharey=True)
    for c, leg in enumerate(legs):
        ax = axes[0, c]
        for k in range(3):
            j = joint_name(leg, k)
            if j not in joints:
                raise FigureError(f"--figure joint-angles: run {run_label(run)} has no joint {j}")
            ax.plot(run.t, np.degrees(run.joint(j)), color=JOINT_COLORS[k], label=j)
            if other is not None and j in other.meta.get("joints", []):
                ax.plot(other.t, np.degrees(other.joint(j)), color="k", lw=0.6)
        ax.set_title(f"{leg} leg", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=8)
    axes[0, 0].set_ylabel("joint angle [deg] (robot convention:\nhip - forward, knee + flexed)")
    return _finish(fig, axes, "sagittal joint angles (report fig. 7.7)", run, other)


def _spans(t, on):
    """[(t_start, duration)] of the runs where the boolean array `on` is True."""
    edges = np.flatnonzero(np.diff(np.r_[0, on.astype(int), 0]))
    return [(t[a], t[min(b, len(t) - 1)] - t[a]) for a, b in zip(edges[::2], edges[1::2])]


def fig_foot_forces(run, other, legs):
    """Vertical foot forces [N], the controller's stance shaded (report fig. 7.20)."""
    g = channel(run, "grf", "foot-forces")
    st = channel(run, "stance", "foot-forces", required=False)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for leg in legs:
        i = LEGS.index(leg)
        ax.plot(run.t, g[:, i], color=LEG_COLORS[i], ls="-" if i == 0 else "--",
                label=f"{leg} foot")
        if st is not None:
            for a, d in _spans(run.t, st[:, i] > 0.5):
                ax.axvspan(a, a + d, color=LEG_COLORS[i], alpha=0.1, lw=0)
        if other is not None and "grf" in other.channels:
            ax.plot(other.t, other["grf"][:, i], color="k", lw=0.6, ls="-" if i == 0 else "--")
    if "total_mass" in run.meta:
        ax.axhline(run.meta["total_mass"] * 9.81, color="k", ls=":", lw=0.8, label="m g")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("vertical foot force [N]\n(shade: controller stance)")
    ax.legend(fontsize=8)
    return _finish(fig, ax, "vertical foot forces (report fig. 7.20)", run, other)


def fig_gait_phases(run, other, legs):
    """Stance (controller flag, and foot force above 1 % of the weight), double support."""
    from coman_model import gait
    st = channel(run, "stance", "gait-phases", required=False)
    ds = channel(run, "ds", "gait-phases", required=False)
    if st is None:
        channel(run, "grf", "gait-phases")  # neither stance flags nor foot forces: error
    fig, ax = plt.subplots(figsize=(10, 1.2 + 0.9 * len(legs)))
    ticks, labels = [], []
    row = 0
    contact = gait.stances(run) if "grf" in run.channels else []
    for leg in legs:
        i = LEGS.index(leg)
        rows = [("foot contact", [(s.t_on, s.t_off - s.t_on) for s in contact if s.leg == i],
                 "tab:gray")]
        if st is not None:
            rows.insert(0, ("controller stance", _spans(run.t, st[:, i] > 0.5), LEG_COLORS[i]))
        if ds is not None:
            rows.append(("double support", _spans(run.t, ds[:, i] > 0.5), "k"))
        for name, spans, col in rows:
            ax.broken_barh(spans, (row - 0.35, 0.7), color=col, alpha=0.8)
            ticks.append(row)
            labels.append(f"{leg}: {name}")
            row += 1
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_ylim(-0.6, row - 0.4)
    ax.set_xlim(run.t[0], run.t[-1] if len(run.t) else 1.0)
    ax.set_xlabel("t [s]")
    return _finish(fig, ax, "gait phases (bars: in the phase)", run, other)


def _cycle_stats(run, leg, figure):
    """{joint k: (angle mean, sd) [deg], (torque mean, sd) [N m]} over the cycles of leg."""
    from coman_model import gait
    i = LEGS.index(leg)
    cyc = gait.cycles(run, i)
    if not cyc:
        raise FigureError(f"--figure {figure}: run {run_label(run)} has no complete gait "
                          f"cycle of the {leg} leg (needs two strikes of that foot after the "
                          "start: a walk)")
    tau, _ = _torque_columns(run, figure)
    out = {}
    for k in range(3):
        j = joint_name(leg, k)
        a = gait.resample_cycles(np.degrees(run.joint(j)), cyc)
        m = gait.resample_cycles(tau[j], cyc)
        out[k] = (a.mean(0), a.std(0), m.mean(0), m.std(0))
    return out, len(cyc)


def fig_gait_cycle(run, other, legs):
    """Walks: mean +- sd over strides of the sagittal joint angles and SEA torques,
    normalised to the gait cycle (strike to next strike of the same foot)."""
    x = np.linspace(0.0, 100.0, 101)
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
    drawn, missing = 0, []
    for leg in legs:
        i = LEGS.index(leg)
        try:
            stats, n = _cycle_stats(run, leg, "gait-cycle")
        except FigureError as exc:
            missing.append(str(exc))
            continue
        drawn += 1
        other_stats = None
        if other is not None:
            try:
                other_stats = _cycle_stats(other, leg, "gait-cycle")[0]
            except FigureError:
                other_stats = None
        for k in range(3):
            am, asd, tm, tsd = stats[k]
            for r, (mean, sd) in enumerate(((am, asd), (tm, tsd))):
                ax = axes[r, k]
                ax.plot(x, mean, color=LEG_COLORS[i], label=f"{leg} ({n} cycles)")
                ax.fill_between(x, mean - sd, mean + sd, color=LEG_COLORS[i], alpha=0.2, lw=0)
                if other_stats is not None:
                    ax.plot(x, other_stats[k][2 * r], color="k", lw=0.8, ls="--",
                            label=f"{leg} (compare)")
    if not drawn:
        plt.close(fig)
        raise FigureError("; ".join(missing))
    for k in range(3):
        axes[0, k].set_title(SAGITTAL[k].replace("Ank", "Ankle"), fontsize=9)
        axes[1, k].set_xlabel("gait cycle [%] (strike to strike)")
    axes[0, 0].set_ylabel("joint angle [deg]")
    axes[1, 0].set_ylabel("SEA torque [N m]")
    axes[0, 0].legend(fontsize=7)
    return _finish(fig, axes, "gait cycle: mean +- sd over strides", run, other)


FIGURES = {"lce": fig_lce, "muscle-force": fig_muscle_force, "waist": fig_waist,
           "torques": fig_torques, "joint-angles": fig_joint_angles,
           "foot-forces": fig_foot_forces, "gait-phases": fig_gait_phases,
           "gait-cycle": fig_gait_cycle}


def write_figures(run_dir, names, out, compare=None, legs=LEGS, dpi=90, skipped=None):
    """Write figure `names` of the run in run_dir as out/<name>.png; returns the paths.
    compare: a second run folder to overlay (plot_run.check_comparable). skipped: None
    raises FigureError for a figure this run cannot give; a list collects
    (name, reason) instead and the other figures are written."""
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise FigureError(f"unknown figure(s) {unknown}; figures: {', '.join(FIGURES)}")
    run = load_run(run_dir)
    other = load_run(compare) if compare else None
    if other is not None:
        check_comparable(run, other, run_dir, compare)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name in names:
        try:
            fig = FIGURES[name](run, other, tuple(legs))
        except FigureError as exc:
            if skipped is None:
                raise
            skipped.append((name, str(exc)))
            continue
        png = out / f"{name}.png"
        fig.savefig(png, dpi=dpi)
        plt.close(fig)
        paths.append(png)
    return paths
