"""Animate a CoMan run folder as a stick figure (GIF or MP4), or write a snapshot strip.

    python tools/animate.py RUN_DIR -o walk.gif
    python tools/animate.py RUN_DIR -o hfl.mp4 --fps 30 --speed 2
    python tools/animate.py RUN_DIR -o step.png --snapshots 8 --from 5 --to 6
    python tools/animate.py RUN_DIR -o start.gif --to 3 --speed 0.5

Reads the recorded configurations q of a run (tools/simulate.py, tools/walk.py; never
re-simulates) and draws the legs (red: right, blue: left), the trunk, the feet, the
ground line (dashed grey when the run had no ground contact) and, for the SkyWalker, its
two ropes (report s.7.1, fig. 7.1). A run with a
3D floating base (SkyWalker, 3D CoMan) is drawn from the side (x-z) and from the front
(y-z); the GroundWalker from the side. Every frame shows the simulated time, the
playback speed and the waist's forward speed.

--snapshots N writes N postures evenly spaced over the window side by side into one PNG,
like the report's fig. 5.3.

Output by file extension: .gif through pillow, .mp4 through imageio-ffmpeg (both in the
optional extra: pip install -e ".[anim]"); .png only with --snapshots.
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

FORMATS = {".gif": "pillow", ".mp4": "imageio-ffmpeg"}
#: frame size [px] (multiples of 16: H.264's macro blocks)
SIZE_2D = (640, 480)
SIZE_3D = (960, 480)
DPI = 80


class AnimationError(ValueError):
    """Bad options or a missing optional dependency (the message says which)."""


def _writer_module(suffix):
    """The module that writes `suffix` (.gif: PIL, .mp4: imageio_ffmpeg), or
    AnimationError naming the package to install."""
    try:
        if suffix == ".gif":
            import PIL.Image as mod
        else:
            import imageio_ffmpeg as mod
    except ImportError:
        raise AnimationError(f"writing {suffix} needs the package {FORMATS[suffix]}: "
                             f"pip install {FORMATS[suffix]}  (or pip install -e \".[anim]\")") from None
    return mod


def ground_style(run):
    """Line style of the ground: solid, or dashed grey when the run had no ground contact
    (the hung SkyWalker experiments, coman_model.experiments)."""
    on = run.meta.get("experiment", {}).get("ground", True)
    return dict(color="k", lw=1.0) if on else dict(color="0.6", lw=0.8, ls="--")


class StickView:
    """The figure of one run: axes (side, and front for 3D), bone lines, text; draw(k)
    moves them to record row k."""

    def __init__(self, run, eq, size=None):
        from coman_model.stick_figure import GROUP_COLORS, figure_points, segments
        self.run, self.eq = run, eq
        self.points = figure_points
        self.bones = segments(eq)
        self.three_d = "FB_T2" in eq.joints
        w, h = size or (SIZE_3D if self.three_d else SIZE_2D)
        self.fig = plt.figure(figsize=(w / DPI, h / DPI), dpi=DPI)
        n = 2 if self.three_d else 1
        self.axes = [self.fig.add_subplot(1, n, i + 1) for i in range(n)]
        # horizontal axis of each view: x (side) and y (front)
        self.views = [(0, "side view: x [m] (forward)"), (1, "front view: y [m] (left)")][:n]
        P0 = figure_points(eq, run.q[0])
        allz = np.array([p[2] for p in P0.values()])
        self.top = float(allz.max()) + 0.08
        self.half = 0.5 * max(0.9, self.top + 0.1)
        self.lines = []
        for ax, (axis, label) in zip(self.axes, self.views):
            ax.axhline(0.0, **ground_style(run))
            ax.set_aspect("equal")
            ax.set_xlabel(label, fontsize=9)
            ax.set_ylabel("z [m]", fontsize=9)
            ax.set_ylim(-0.05, self.top)
            ax.grid(alpha=0.25)
            self.lines.append([ax.plot([], [], color=GROUP_COLORS[g], lw=2.0 if g != "rope" else 1.0,
                                       solid_capstyle="round")[0] for _, _, g in self.bones])
        self.text = self.fig.text(0.01, 0.97, "", va="top", fontsize=10, family="monospace")
        m = run.meta
        self.fig.suptitle(f"{m.get('scenario') or 'run'}: {m.get('model')}", fontsize=10, x=0.6)
        self.fig.tight_layout(rect=(0, 0, 1, 0.93))
        self.x = run["waist_pos"][:, 0] if "waist_pos" in run.channels else run.joint("FB_T1")
        self.speed = np.gradient(self.x, run.t) if len(run.t) > 1 else np.zeros_like(self.x)

    def draw(self, k, playback=None):
        P = self.points(self.eq, self.run.q[k])
        centre = P["hip_centre"]
        for ax, lines, (axis, _) in zip(self.axes, self.lines, self.views):
            for line, (a, b, _) in zip(lines, self.bones):
                line.set_data([P[a][axis], P[b][axis]], [P[a][2], P[b][2]])
            ax.set_xlim(centre[axis] - self.half, centre[axis] + self.half)
        # the waist speed averaged over 0.2 s, so the print does not flicker
        t = self.run.t
        sel = np.abs(t - t[k]) <= 0.1
        v = float(self.speed[sel].mean()) if sel.any() else 0.0
        pb = f"   playback x{playback:g}" if playback is not None else ""
        self.text.set_text(f"t = {t[k]:7.3f} s{pb}\nwaist speed {v:+.2f} m/s")

    def frame(self):
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[:, :, :3].copy()


def frame_rows(t, fps, speed, t_from=None, t_to=None):
    """Record rows shown by the frames: one frame every speed / fps s of simulated time
    over [t_from, t_to] (default: the whole run), the last row at or before each time."""
    if fps <= 0 or speed <= 0 or not (np.isfinite(fps) and np.isfinite(speed)):
        raise AnimationError(f"--fps and --speed must be finite and > 0 (got {fps}, {speed})")
    a = t[0] if t_from is None else max(t_from, t[0])
    b = t[-1] if t_to is None else min(t_to, t[-1])
    if b < a:
        raise AnimationError(f"empty time window [{t_from}, {t_to}]: the run spans "
                             f"[{t[0]:g}, {t[-1]:g}] s")
    times = np.arange(a, b + 1e-12, speed / fps)
    return np.clip(np.searchsorted(t, times + 1e-9, side="right") - 1, 0, len(t) - 1)


def write_animation(run_dir, out, fps=25, speed=1.0, t_from=None, t_to=None, progress=True):
    """Write the animation of a run to out (.gif or .mp4); returns (path, n_frames)."""
    import mbs
    from tqdm import tqdm
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise AnimationError(f"-o {out}: the animation must be .gif or .mp4 (.png with --snapshots)")
    writer_mod = _writer_module(suffix)
    run = load_run(run_dir)
    if len(run.t) == 0:
        raise AnimationError(f"{run_dir}: the run has no recorded rows")
    view = StickView(run, mbs.load(run.meta["model"]))
    rows = frame_rows(run.t, fps, speed, t_from, t_to)
    out.parent.mkdir(parents=True, exist_ok=True)
    bar = tqdm(rows, desc=f"frames -> {out.name}", unit="frame", disable=not progress)
    if suffix == ".mp4":
        w, h = view.fig.canvas.get_width_height()
        gen = writer_mod.write_frames(str(out), (w, h), fps=fps, quality=7,
                                      macro_block_size=16)
        gen.send(None)
        for k in bar:
            view.draw(k, speed)
            gen.send(view.frame())
        gen.close()
    else:
        Image = writer_mod
        frames = []
        for k in bar:
            view.draw(k, speed)
            frames.append(Image.fromarray(view.frame()).quantize(colors=32))
        frames[0].save(out, save_all=True, append_images=frames[1:], loop=0,
                       duration=max(20, int(round(1000 / fps))), optimize=False)
    plt.close(view.fig)
    return out, len(rows)


def write_snapshots(run_dir, out, n, t_from=None, t_to=None):
    """A strip of n postures evenly spaced over the window, side views, time under each
    (report fig. 5.3); returns the PNG path."""
    import mbs
    from coman_model.stick_figure import GROUP_COLORS, figure_points, segments
    if n < 1:
        raise AnimationError(f"--snapshots {n}: need at least 1")
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise AnimationError(f"-o {out}: --snapshots writes a .png")
    run = load_run(run_dir)
    if len(run.t) == 0:
        raise AnimationError(f"{run_dir}: the run has no recorded rows")
    eq = mbs.load(run.meta["model"])
    bones = segments(eq)
    t = run.t
    a = t[0] if t_from is None else max(t_from, t[0])
    b = t[-1] if t_to is None else min(t_to, t[-1])
    if b < a:
        raise AnimationError(f"empty time window [{t_from}, {t_to}]")
    rows = np.clip(np.searchsorted(t, np.linspace(a, b, n) + 1e-9, side="right") - 1, 0, len(t) - 1)
    fig, axes = plt.subplots(1, n, figsize=(1.8 * n + 0.5, 3.6), squeeze=False, sharey=True)
    for ax, k in zip(axes[0], rows):
        P = figure_points(eq, run.q[k])
        c = P["hip_centre"][0]
        for p, q_, g in bones:
            ax.plot([P[p][0], P[q_][0]], [P[p][2], P[q_][2]], color=GROUP_COLORS[g],
                    lw=1.8 if g != "rope" else 0.9)
        ax.axhline(0.0, **ground_style(run))
        ax.set_xlim(c - 0.35, c + 0.35)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_title(f"t = {t[k]:.2f} s", fontsize=9)
    axes[0, 0].set_ylabel("z [m]")
    m = run.meta
    fig.suptitle(f"{m.get('scenario') or 'run'}: {m.get('model')} (red: right leg, blue: left)",
                 fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("-o", "--output", required=True, help="FILE.gif, FILE.mp4 (or FILE.png with --snapshots)")
    ap.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    ap.add_argument("--speed", type=float, default=1.0,
                    help="playback speed: simulated seconds per second of video (default 1: real time)")
    ap.add_argument("--from", dest="t_from", type=float, default=None, help="start time [s]")
    ap.add_argument("--to", dest="t_to", type=float, default=None, help="end time [s]")
    ap.add_argument("--snapshots", type=int, default=None, metavar="N",
                    help="write a strip of N postures (PNG, like report fig. 5.3) instead")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    try:
        if args.snapshots is not None:
            print(write_snapshots(args.run_dir, args.output, args.snapshots, args.t_from, args.t_to))
        else:
            path, n = write_animation(args.run_dir, args.output, args.fps, args.speed,
                                      args.t_from, args.t_to, progress=not args.no_progress)
            print(f"{path}: {n} frames at {args.fps:g} fps (x{args.speed:g})")
    except (AnimationError, RunFolderError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
