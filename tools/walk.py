"""Simulate the CoMan walking under the Hill-Geyer reflex controller and write plots.

    python tools/walk.py --t-end 10 --out runs/walk                   # the shipped gait
    python tools/walk.py --t-end 5 --out runs/walk_s3 --seed 3
    python tools/walk.py --gait table5.2 --t-end 5 --out runs/walk_t52  # the report's set
    python tools/walk.py --t-end 5 --out runs/walk_nn --no-noise --params my_reflex.json

By default runs the shipped gait (coman_model/params/walk.json: the 2D GroundWalker with
ideal torque sources limited to 50 N m on its six sagittal joints, Geyer & Herr's reflex
rules, the parameters and walk settings the gait optimisation found, from home through
its start servo; coman_model.optimize.gaitfile). With
``--gait table5.2`` or ``--params FILE`` it runs the report's rules with the report's
Table 5.2 (or the file's) parameters as the report did (coman_model.walking.walk), and
--model, --start, --initial-speed, --hold and --dt apply. Writes the run folder
(data.npz, meta.json, summary.json) and PNG plots:

  walk_overview.png   waist height / forward position, vertical GRF per foot (stance
                      shading), sagittal joint angles
  walk_torques.png    controller torque references vs SEA (spring) torques per joint
  walk_muscles.png    stimulations, activations and MTU forces of the 14 muscles
  walk_sticks.png     stick-figure snapshot strip of the gait
  plot.png            the generic run plot of tools/plot_run.py

The run stops when the waist falls below 0.35 m (report Table 5.1): the tool then
reports "fell at t = ..." and still writes the plots; the exit status is 0 either way
(2 only for a diverged simulation with no record, or a bad option).
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

JOINTS = ("RHipSag", "RKneeSag", "RAnkSag", "LHipSag", "LKneeSag", "LAnkSag")
MUSCLES = ("SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL")
LEG_COLORS = ("tab:red", "tab:blue")


def _shade_stance(ax, t, stance, leg, alpha=0.12):
    on = stance[:, leg] > 0.5
    if not on.any():
        return
    edges = np.flatnonzero(np.diff(np.r_[0, on.astype(int), 0]))
    for a, b in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], color=LEG_COLORS[leg], alpha=alpha, lw=0)


def plot_overview(run, png, summary):
    t = run.t
    fig, axes = plt.subplots(4, 1, figsize=(11, 11), sharex=True)
    m = run.meta
    fig.suptitle(f"CoMan walk ({m.get('model')}), seed {m['walk']['seed']}, "
                 f"noise {'on' if m['walk']['noise'] else 'off'}: {summary['outcome']}")
    ax = axes[0]
    ax.plot(t, run["waist_pos"][:, 2], "k", label="waist z")
    ax.axhline(m.get("fall_z", 0.35), color="k", ls=":", lw=0.8, label="fall threshold")
    ax.set_ylabel("waist height [m]")
    ax2 = ax.twinx()
    ax2.plot(t, run["waist_pos"][:, 0], color="tab:green", label="waist x")
    ax2.set_ylabel("waist forward x [m]", color="tab:green")
    ax.legend(loc="lower left", fontsize=8), ax2.legend(loc="upper left", fontsize=8)

    ax = axes[1]
    g = run["grf"]
    st = run["stance"]
    for leg, name in enumerate(("right", "left")):
        ax.plot(t, g[:, leg], color=LEG_COLORS[leg], ls="-" if leg == 0 else "--",
                label=f"{name} foot")
        _shade_stance(ax, t, st, leg)
    ax.axhline(m["total_mass"] * 9.81, color="k", ls=":", lw=0.8, label="m g")
    ax.set_ylabel("vertical GRF [N]\n(shade: stance)")
    ax.legend(loc="upper right", ncol=3, fontsize=8)

    ax = axes[2]
    ax.plot(t, np.degrees(run.joint("FB_R2")), "k", label="trunk pitch (FB_R2, fwd +)")
    ax.set_ylabel("trunk pitch [deg]")
    ax.legend(loc="upper left", fontsize=8)

    ax = axes[3]
    cols = ("tab:orange", "tab:purple", "tab:brown")
    for k, j in enumerate(JOINTS):
        ax.plot(t, np.degrees(run.joint(j)), color=cols[k % 3], ls="-" if k < 3 else "--",
                label=j)
    ax.set_ylabel("sagittal joint angle [deg]\n(robot convention)")
    ax.legend(loc="upper right", ncol=6, fontsize=7)
    axes[-1].set_xlabel("t [s]")
    for a in axes:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=85)
    plt.close(fig)


def plot_torques(run, png):
    t = run.t
    joints = run.meta["actuated_joints"]
    fig, axes = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    fig.suptitle("torque reference (controller, robot convention) vs SEA spring torque")
    for k, j in enumerate(JOINTS):
        ax = axes[k % 3, k // 3]
        a = joints.index(j)
        ax.plot(t, run["tau_ref_robot"][:, k], color="k", lw=0.8, label="controller reference")
        ax.plot(t, run["torque_ref"][:, a], color="tab:gray", lw=0.8, ls=":",
                label="loop reference (clipped)")
        ax.plot(t, run["joint_torque"][:, a], color=LEG_COLORS[k // 3], lw=1.0,
                label="SEA torque K_s (theta_m - q)")
        ax.set_title(j, fontsize=9)
        ax.set_ylabel("[N m]")
        lim = np.nanmax(np.abs(run["joint_torque"][:, a])) if len(t) else 1.0
        ax.set_ylim(-1.3 * max(lim, 5.0), 1.3 * max(lim, 5.0))
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(png, dpi=85)
    plt.close(fig)


def plot_muscles(run, png):
    t = run.t
    fig, axes = plt.subplots(7, 3, figsize=(13, 14), sharex=True)
    fig.suptitle("muscles: stimulation, activation, MTU force (red: right leg, blue dashed: left)")
    for m, name in enumerate(MUSCLES):
        for leg in range(2):
            i = 7 * leg + m
            ls = "-" if leg == 0 else "--"
            axes[m, 0].plot(t, run["stim"][:, i], color=LEG_COLORS[leg], ls=ls, lw=0.8)
            axes[m, 1].plot(t, run["act"][:, i], color=LEG_COLORS[leg], ls=ls, lw=0.8)
            axes[m, 2].plot(t, run["f_mtu"][:, i], color=LEG_COLORS[leg], ls=ls, lw=0.8)
        axes[m, 0].set_ylabel(name)
        for c in range(2):
            axes[m, c].set_ylim(-0.02, 1.05)
    for c, title in enumerate(("stimulation S [-]", "activation A [-]", "MTU force [N]")):
        axes[0, c].set_title(title, fontsize=9)
        axes[-1, c].set_xlabel("t [s]")
    for a in axes.flat:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=75)
    plt.close(fig)


def plot_sticks(run, png, n_frames=14, eq=None, spacing=0.45):
    """Snapshot strip: n_frames postures evenly spaced in time, each drawn in its own
    slot (shifted so its waist sits at slot centre; label: t and the real waist x), and
    a second panel with every posture at its true x (coman_model.stick_figure bones)."""
    import mbs
    from coman_model.stick_figure import GROUP_COLORS, figure_points, segments
    eq = eq or mbs.load(run.meta["model"])
    bones = [b for b in segments(eq) if b[2] != "rope"]
    t = run.t
    if len(t) == 0:
        return
    idx = np.unique(np.linspace(0, len(t) - 1, n_frames).round().astype(int))
    S0 = eq.all_sensors(run.q[0], np.zeros(eq.nq))
    top = max(1.0, float(S0["P"][:, 2].max()) + 0.1)   # 1 m for the CoMan, more for the human
    spacing = spacing * top
    fig, (ax, axt) = plt.subplots(2, 1, figsize=(15, 6.5),
                                  gridspec_kw=dict(height_ratios=(1.0, 1.0)))
    for n, i in enumerate(idx):
        P = {k: v[[0, 2]] for k, v in figure_points(eq, run.q[i]).items()}
        x_w = P["hip_centre"][0]
        frac = n / max(1, len(idx) - 1)
        for axis, dx, alpha in ((ax, n * spacing - x_w, 1.0), (axt, 0.0, 0.3 + 0.7 * frac)):
            for a, b, group in bones:
                axis.plot([P[a][0] + dx, P[b][0] + dx], [P[a][1], P[b][1]],
                          color=GROUP_COLORS[group], lw=1.5, alpha=alpha)
        ax.plot([n * spacing - 0.2, n * spacing + 0.2], [0, 0], color="k", lw=0.8)
        ax.text(n * spacing, top - 0.12 * top, f"t={t[i]:.2f}\nx={x_w:.2f}", ha="center",
                fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlim(-0.3, (len(idx) - 1) * spacing + 0.3)
    ax.set_ylim(-0.05, top + 0.05)
    ax.set_xticks([]), ax.set_ylabel("z [m]")
    ax.set_title("gait snapshots (red: right leg, blue: left leg; t [s], waist x [m])", fontsize=9)
    axt.axhline(0.0, color="k", lw=0.8)
    axt.set_aspect("equal")
    xw = run["waist_pos"][:, 0]
    axt.set_xlim(xw.min() - 0.3, xw.max() + 0.4)
    axt.set_ylim(-0.05, top)
    axt.set_xlabel("x [m]"), axt.set_ylabel("z [m]")
    axt.set_title("the same postures at their true forward position (later = darker)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=85)
    plt.close(fig)


def walk_time_error(dt, t_end):
    """The message for a bad --dt / --t-end of a walk, or None: dt must be finite, > 0 and
    divide the 1 ms controller period; t_end finite and at least one step."""
    if not (math.isfinite(dt) and dt > 0) or abs(1e-3 / dt - round(1e-3 / dt)) > 1e-9:
        return (f"--dt {dt}: must be > 0 and divide the 1 ms controller period "
                "(e.g. 5e-4, 2.5e-4, 1e-4)")
    if not (math.isfinite(t_end) and t_end >= dt):
        return f"--t-end {t_end}: must be a finite time of at least one step (--dt {dt})"
    return None


def write_walk_plots(run, out, summary, eq=None):
    """The walk plots of a run into folder `out`: overview, torques, muscles, stick
    figures and the generic run plot (tools/plot_run.py). Returns their paths."""
    out = Path(out)
    pngs = [out / "walk_overview.png", out / "walk_torques.png", out / "walk_muscles.png",
            out / "walk_sticks.png"]
    plot_overview(run, pngs[0], summary)
    plot_torques(run, pngs[1])
    plot_muscles(run, pngs[2])
    plot_sticks(run, pngs[3], eq=eq)
    from plot_run import plot_run  # tools/ is on sys.path as the script folder
    pngs.append(plot_run(out, out / "plot.png"))
    return pngs


def main(argv=None):
    ap = argparse.ArgumentParser(description="Simulate the CoMan walking (GroundWalker, Hill-Geyer "
                                 "reflex controller) and write plots.",
                                 epilog=__doc__.split("\n\n")[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-end", type=float, default=10.0, help="simulated time [s] (default 10)")
    ap.add_argument("--out", required=True, help="run folder to write (data.npz, meta.json, PNGs)")
    ap.add_argument("--seed", type=int, default=0, help="stimulation-noise seed (default 0)")
    ap.add_argument("--no-noise", action="store_true", help="no stimulation noise")
    ap.add_argument("--gait", default=None, metavar="FILE|table5.2",
                    help="gait file (reflex parameters + the walk they were tuned for); default "
                         "the shipped gait coman_model/params/walk.json; 'table5.2': the "
                         "report's rules and Table 5.2 parameters")
    ap.add_argument("--params", default=None,
                    help="reflex parameter JSON (controller.params.save_reflex_params format) "
                         "for the report's rules (implies --gait table5.2 unless --gait FILE "
                         "is given: then the file's walk with these parameters)")
    ap.add_argument("--dt", type=float, default=None,
                    help="RK4 step [s] (table5.2 only; default 5e-4; must divide the 1 ms "
                         "controller period; a gait file fixes its own)")
    ap.add_argument("--model", choices=["coman_groundwalker", "coman"], default=None,
                    help="table5.2 only: robot model (default the 2D GroundWalker; coman: 3D, "
                         "other joints held at home)")
    ap.add_argument("--start", choices=["home", "step"], default=None,
                    help="table5.2 only: home posture at rest (default, what Table 5.2 was "
                         "optimised for) or 'step' (right leg forward, moving)")
    ap.add_argument("--initial-speed", type=float, default=None,
                    help="table5.2 only: initial forward speed [m/s] (default 0 for home, 0.4 "
                         "for step)")
    ap.add_argument("--hold", type=float, default=None,
                    help="table5.2 only: start-up position hold of the sagittal joints [s] "
                         "(report 3.2.1; default 0)")
    ap.add_argument("--set", nargs="*", default=[], metavar="PATH=VALUE",
                    help="gait files only: change the walk the file describes, a WalkSettings "
                         "field by dotted path with a JSON value, e.g. 'bridge.start=\"home\"' "
                         "bridge.initial_speed=0 (coman_model.optimize.continuation.apply_sets)")
    ap.add_argument("--no-plots", action="store_true", help="write the run folder only")
    args = ap.parse_args(argv)

    import controller
    from coman_model.walking import walk

    gait = args.gait or ("table5.2" if args.params else "shipped")
    if gait == "shipped":
        from coman_model.optimize.gaitfile import SHIPPED
        if not SHIPPED.exists():
            print(f"note: no shipped gait ({SHIPPED.name}) in this checkout: running the "
                  "report's Table 5.2", flush=True)
            gait = "table5.2"
    table52 = gait == "table5.2"
    reflex = None
    if args.params:
        try:
            reflex = controller.load_reflex_params(args.params)
        except (OSError, controller.ParameterError) as exc:
            print(f"error: --params {args.params}: {exc}", file=sys.stderr)
            return 2
    dt_arg = 5e-4 if args.dt is None else args.dt
    problem = walk_time_error(dt_arg, args.t_end)
    if problem:
        ap.error(problem)
    if table52 and args.set:
        ap.error("--set: only with a gait file (--gait FILE or the shipped one)")
    if not table52:
        only = [f"--{n.replace('_', '-')}" for n in ("model", "start", "initial_speed", "hold", "dt")
                if getattr(args, n) is not None]
        if only:
            ap.error(f"{', '.join(only)}: only with --gait table5.2 (a gait file fixes its walk; "
                     "--set changes it)")
        from dataclasses import replace
        from coman_model.optimize.continuation import apply_sets
        from coman_model.optimize.evaluate import build_walk
        from coman_model.optimize.gaitfile import SHIPPED, load_gait, rules_of
        path = SHIPPED if gait == "shipped" else Path(gait)
        try:
            gait_reflex, settings, _ = load_gait(path)
            if reflex is not None and controller.params.detect_rules(reflex) != rules_of(settings):
                raise controller.ParameterError(
                    f"--params {args.params} is for other rules than the gait {path}")
        except (OSError, controller.ParameterError) as exc:
            print(f"error: --gait {exc}", file=sys.stderr)
            return 2
        reflex = gait_reflex if reflex is None else reflex
        settings = replace(settings, noise=not args.no_noise)
        try:
            settings = apply_sets(settings, args.set)
        except ValueError as exc:
            ap.error(f"--set: {exc}")
    out = Path(args.out)
    wall = time.perf_counter()
    if table52:
        model = args.model or "coman_groundwalker"
        data, hooks, meta = walk(model=model, reflex=reflex, seed=args.seed,
                                 noise=not args.no_noise, start=args.start or "home",
                                 initial_speed=args.initial_speed, hold=args.hold or 0.0)
        dt = dt_arg
        what = f"{model}, report rules, params {args.params or 'Table 5.2'}"
    else:
        try:
            data, hooks, meta, dt = build_walk(reflex, settings, args.seed)
        except (TypeError, ValueError) as exc:
            print(f"error: the walk of {path}{' with --set ' + ' '.join(args.set) if args.set else ''}: "
                  f"{exc}", file=sys.stderr)
            return 2
        meta["gait_file"] = str(path)
        meta["gait_changes"] = list(args.set)
        what = f"gait {path.name if gait == 'shipped' else path}"
    print(f"walk: {what}, t_end {args.t_end} s, dt {dt}, seed {args.seed}, "
          f"noise {'off' if args.no_noise else 'on'} (the first run compiles for 10-30 s)", flush=True)
    return run_and_report(data, hooks, meta, args.t_end, dt, out, plots=not args.no_plots,
                          wall=wall)


def run_and_report(data, hooks, meta, t_end, dt, out, plots=True, wall=None):
    """Simulate a walk into run folder `out` (coman_model.walking.run_walk), print its
    outcome and write its plots; the exit status: 0 (walked or fell), 2 (no record: the
    folder cannot be written or the run diverged at once), 130 (interrupted, record
    kept). wall: perf_counter at the start of the set-up (default now)."""
    from coman_model.walking import run_walk
    from mbs.dirdyn import SimulationError
    from mbs.results import RunFolderError
    wall = time.perf_counter() if wall is None else wall
    try:
        run, s = run_walk(data, hooks, meta, t_end, dt=dt, out=out)
    except RunFolderError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:  # simulate wrote the record before re-raising
        print(f"interrupted: {' '.join(getattr(exc, '__notes__', []))}", file=sys.stderr)
        return 130
    except SimulationError as exc:  # diverged before the first record
        print(f"error: {exc}", file=sys.stderr)
        return 2
    m = run.meta
    print(f"{s['outcome']}: distance {s['distance']:.3f} m, mean speed {s['mean_speed']:.3f} m/s, "
          f"{s['n_strikes']} foot strikes, step length {s['step_length']:.3f} m; "
          f"loop {m['wall_time']:.1f} s, total {time.perf_counter() - wall:.1f} s -> {out}")
    if plots:
        print("plots: " + ", ".join(str(p) for p in write_walk_plots(run, out, s, data.eq)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
