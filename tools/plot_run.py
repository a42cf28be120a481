"""Plot a CoMan run folder: an overview, or the report's kinds of figure.

    python tools/plot_run.py RUN_DIR [-o PNG] [--compare OTHER_RUN_DIR] [--joints J1,J2,..]
    python tools/plot_run.py RUN_DIR --figure lce muscle-force torques [--leg left]
                             [--compare OTHER_RUN_DIR] [--out DIR]
    python tools/plot_run.py RUN_DIR --figure all --out DIR

Without --figure: one overview (waist height or trunk pitch, vertical GRF per foot, joint
angles, SEA torques and their references) into RUN_DIR/plot.png (or -o). With --figure,
one PNG per figure, DIR/<name>.png (DIR default RUN_DIR):

  lce            CE lengths l_CE of the 7 muscles of each leg (report fig. 3.7)
  muscle-force   MTU forces of the 7 muscles of each leg (fig. 3.8-3.10)
  waist          waist height and the fall threshold (fig. 5.4)
  torques        sagittal joint torques (SEA spring) beside the controller's references
                 (black dashed) (fig. 5.5, 7.9, 7.21, 7.22)
  joint-angles   sagittal joint angles (fig. 7.7)
  foot-forces    vertical force under each foot, stance shaded (fig. 7.20)
  gait-phases    stance / swing / double support of each leg over time
  gait-cycle     walks: mean +- sd over strides of the joint angles and torques,
                 normalised to the gait cycle (strike to strike, from the foot forces)

Reads simulation runs (tools/simulate.py, tools/walk.py) and robot runtime logs
(python -m controller.runtime --log DIR) alike: both are mbs.results run folders.
``--compare`` overlays a second run (thin black or grey lines, matched by joint name), as
the report compares simulation and robot (figures 7.8, 7.10, 7.20-7.25); it refuses two
simulations of different models (a robot log compares with any CoMan model). Never
re-simulates.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from mbs.results import RunFolderError, load_run  # noqa: E402
import run_figures  # noqa: E402  (tools/, the script's folder)
from run_figures import CompareError, check_comparable, run_label  # noqa: E402


def _joints(run):
    m = run.meta
    return m.get("actuated_joints") or [j for j in m.get("joints", []) if not j.startswith("FB_")]


def series(run):
    """What the panels show, by name: t, waist (n,3) or None, pitch (n,) or None,
    grf (n,2) or None, q {joint: (n,)}, tau {joint: (n,)}, ref {joint: (n,)}."""
    m = run.meta
    out = dict(t=run.t, waist=run.channels.get("waist_pos"), grf=run.channels.get("grf"))
    if "trunk_pitch" in run.channels:
        out["pitch"] = run["trunk_pitch"][:, 0]
    elif "FB_R2" in m.get("joints", []):
        out["pitch"] = run.joint("FB_R2")
    else:
        out["pitch"] = None
    joints = _joints(run)
    out["q"] = {j: run.joint(j) for j in joints if j in m.get("joints", [])}
    out["tau"], out["ref"] = {}, {}
    # the joints whose joint_torque column is an actuator torque: the SEA joints, or all
    # actuated joints of a walk on ideal torque sources (sea_joints empty)
    sea = set(m.get("sea_joints") or joints)
    if "joint_torque" in run.channels:
        for k, j in enumerate(joints):
            if j in sea:
                out["tau"][j] = run["joint_torque"][:, k]
                if "torque_ref" in run.channels and m.get("control") == "torque":
                    out["ref"][j] = run["torque_ref"][:, k]
    return out


def plot_run(run_dir, png=None, max_joints=12, compare=None, joints=None):
    run = load_run(run_dir)
    meta = run.meta
    other = load_run(compare) if compare else None
    if other is not None:
        check_comparable(run, other, run_dir, compare)
    a, b = series(run), (series(other) if other is not None else None)
    png = Path(png) if png else Path(run_dir) / "plot.png"
    fig, axes = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
    title = run_label(run)
    if "total_mass" in meta:
        title += f", {meta['total_mass']:.2f} kg"
    title += f" - {meta.get('stop_reason', '')}"
    if other is not None:
        title += f"\nthin black: {run_label(other)}"
    fig.suptitle(title)
    t = a["t"]

    ax = axes[0]
    if a["waist"] is not None:
        ax.plot(t, a["waist"][:, 2], color="k", label="waist z")
        ax.set_ylabel("waist height [m]")
        ax2 = ax.twinx()
        ax2.plot(t, a["waist"][:, 0], color="tab:gray", ls="--", lw=1, label="waist x")
        ax2.set_ylabel("waist x [m]", color="tab:gray")
        ax.legend(loc="upper left"), ax2.legend(loc="upper right")
    elif a["pitch"] is not None:
        ax.plot(t, np.degrees(a["pitch"]), color="tab:purple", label="trunk pitch")
        if b is not None and b["pitch"] is not None:
            ax.plot(b["t"], np.degrees(b["pitch"]), color="k", lw=0.7)
        ax.set_ylabel("trunk pitch [deg]")
        ax.legend(loc="upper right")

    ax = axes[1]
    if a["grf"] is not None:
        g = a["grf"]
        ax.plot(t, g[:, 0], label="right foot", color="tab:red")
        ax.plot(t, g[:, 1], label="left foot", color="tab:blue", ls="--")
        ax.plot(t, g.sum(axis=1), label="sum", color="k", lw=0.8)
        if b is not None and b["grf"] is not None:
            ax.plot(b["t"], b["grf"][:, 0], color="k", lw=0.6)
            ax.plot(b["t"], b["grf"][:, 1], color="k", lw=0.6, ls="--")
        if "total_mass" in meta:
            ax.axhline(meta["total_mass"] * 9.81, color="k", ls=":", lw=0.8, label="m g")
        ax.set_ylabel("vertical GRF [N]")
        ax.legend(loc="upper right", ncol=4)

    names = joints or list(a["q"])[:max_joints]
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ax = axes[2]
    for k, j in enumerate(names):
        if j not in a["q"]:
            continue
        ls = "-" if j.startswith("R") or j[0] not in "RL" else "--"
        ax.plot(t, np.degrees(a["q"][j]), label=j, color=colors[k % len(colors)], ls=ls)
        if b is not None and j in b["q"]:
            ax.plot(b["t"], np.degrees(b["q"][j]), color="k", lw=0.6, ls=ls)
    ax.set_ylabel("joint angle [deg]")
    ax.legend(loc="upper right", ncol=min(6, max(1, len(names))), fontsize=7)

    ax = axes[3]
    for k, j in enumerate(names):
        if j not in a["tau"]:
            continue
        c = colors[k % len(colors)]
        ls = "-" if j.startswith("R") else "--"
        ax.plot(t, a["tau"][j], color=c, label=j, ls=ls)
        if j in a["ref"]:
            ax.plot(t, a["ref"][j], color=c, lw=0.6, ls=":")
        if b is not None and j in b["tau"]:
            ax.plot(b["t"], b["tau"][j], color="k", lw=0.6, ls=ls)
    if a["tau"]:
        ax.set_ylabel("joint torque [N m]\n(dotted: references)")
        ax.legend(loc="upper right", ncol=6, fontsize=7)
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:3]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("-o", "--output", default=None, help="overview PNG file (default RUN_DIR/plot.png)")
    ap.add_argument("--compare", default=None, metavar="RUN_DIR",
                    help="overlay this run (simulation or runtime log) in thin black / grey")
    ap.add_argument("--joints", default=None, help="overview: comma-separated joints to show (default: all, up to 12)")
    ap.add_argument("--figure", nargs="+", default=None, metavar="NAME",
                    choices=list(run_figures.FIGURES) + ["all"],
                    help=f"report figures to write ({', '.join(run_figures.FIGURES)}, or all)")
    ap.add_argument("--leg", choices=["right", "left", "both"], default="both",
                    help="--figure: the leg(s) to show (default both)")
    ap.add_argument("--out", default=None, metavar="DIR",
                    help="--figure: folder of the PNGs (default RUN_DIR)")
    args = ap.parse_args(argv)
    joints = args.joints.split(",") if args.joints else None
    try:
        if args.figure:
            every = "all" in args.figure
            names = list(run_figures.FIGURES) if every else args.figure
            legs = ("right", "left") if args.leg == "both" else (args.leg,)
            skipped = [] if every else None  # 'all': the figures this run can give
            for png in run_figures.write_figures(args.run_dir, names, args.out or args.run_dir,
                                                 compare=args.compare, legs=legs,
                                                 skipped=skipped):
                print(png)
            for name, why in skipped or ():
                print(f"skipped {name}: {why}", file=sys.stderr)
        else:
            print(plot_run(args.run_dir, args.output, compare=args.compare, joints=joints))
    except (RunFolderError, CompareError, run_figures.FigureError) as exc:
        # names the missing, truncated or malformed file, the channel, or both models
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
