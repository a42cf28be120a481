"""Plot a CoMan run folder: waist height, vertical GRF per foot, joint angles, SEA torques.

    python tools/plot_run.py RUN_DIR [-o PNG]

Reads the run (never re-simulates). Default output: RUN_DIR/plot.png.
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


def plot_run(run_dir, png=None, max_joints=12):
    run = load_run(run_dir)
    meta = run.meta
    t = run.t
    png = Path(png) if png else Path(run_dir) / "plot.png"
    fig, axes = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
    title = f"{meta.get('scenario') or 'run'}: {meta.get('model', '?')}"
    if "total_mass" in meta:
        title += f", {meta['total_mass']:.2f} kg"
    title += f" - {meta.get('stop_reason', '')}"
    fig.suptitle(title)

    ax = axes[0]
    if "waist_pos" in run.channels:
        ax.plot(t, run["waist_pos"][:, 2], color="k", label="waist z")
        ax.set_ylabel("waist height [m]")
        ax2 = ax.twinx()
        ax2.plot(t, run["waist_pos"][:, 0], color="tab:gray", ls="--", lw=1, label="waist x")
        ax2.set_ylabel("waist x [m]", color="tab:gray")
        ax.legend(loc="upper left"), ax2.legend(loc="upper right")

    ax = axes[1]
    if "grf" in run.channels:
        g = run["grf"]
        ax.plot(t, g[:, 0], label="right foot", color="tab:red")
        ax.plot(t, g[:, 1], label="left foot", color="tab:blue", ls="--")
        ax.plot(t, g.sum(axis=1), label="sum", color="k", lw=0.8)
        if "total_mass" in meta:
            ax.axhline(meta["total_mass"] * 9.81, color="k", ls=":", lw=0.8, label="m g")
        ax.set_ylabel("vertical GRF [N]")
        ax.legend(loc="upper right", ncol=4)

    joints = meta.get("actuated_joints") or [j for j in meta.get("joints", []) if not j.startswith("FB_")]
    shown = joints[:max_joints]
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ax = axes[2]
    for k, j in enumerate(shown):
        ax.plot(t, np.degrees(run.joint(j)), label=j, color=colors[k % len(colors)],
                ls="-" if j.startswith("R") or not j[0] in "RL" else "--")
    ax.set_ylabel("joint angle [deg]")
    ax.legend(loc="upper right", ncol=min(6, len(shown)), fontsize=7)

    ax = axes[3]
    if "joint_torque" in run.channels:
        tau = run["joint_torque"]
        sea = set(meta.get("sea_joints", joints))
        for k, j in enumerate(joints[:max_joints]):
            if j not in sea:
                continue
            c = colors[k % len(colors)]
            ax.plot(t, tau[:, k], color=c, label=j, ls="-" if j.startswith("R") else "--")
            if "torque_ref" in run.channels and meta.get("control") == "torque":
                ax.plot(t, run["torque_ref"][:, k], color="k", lw=0.6, ls=":")
        ax.set_ylabel("SEA torque [N m]\n(spring deflection)")
        ax.legend(loc="upper right", ncol=6, fontsize=7)
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("-o", "--output", default=None, help="PNG file (default RUN_DIR/plot.png)")
    args = ap.parse_args(argv)
    try:
        print(plot_run(args.run_dir, args.output))
    except RunFolderError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
