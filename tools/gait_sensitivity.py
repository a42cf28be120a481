"""How a gait responds to each of its parameters: one-at-a-time steps in the unit cube.

    python tools/gait_sensitivity.py                       # the shipped gait
    python tools/gait_sensitivity.py runs/V1/final_params.json --steps -0.1 -0.05 0.05 0.1 \\
        --seeds 3 --t-end 10 --out runs/sensitivity

Every parameter of the gait's search space (the 27 reflex parameters, and the start
servo's 9 for a space that has them) is moved alone by each of --steps, in the unit cube
of its search bounds (coman_model.optimize.space; a step of 0.1 is a tenth of the range
the optimizer searches) and clipped to the bounds, and the gait's walk is run on --seeds
noise seeds. This shows where the gait sits: on a plateau (the parameter barely matters)
or beside a cliff (a small step falls), and which parameters move the speed while it
still walks, which is what a continuation in the target speed needs to move (issue 12).

Writes sensitivity.csv (one row a walk) and sensitivity.png (time walked and speed, a
parameter a row, a step a column) into --out, and prints per parameter the smallest
step that falls and the speed range of the steps that walk.
"""
from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

COLUMNS = ("param", "step", "value", "seed", "walked", "duration", "mean_speed", "distance",
           "max_abs_torque", "fitness")
SEED0 = 2 * 10**6   # noise seeds of this tool: apart from the optimizers' and validate_gait's


def perturbations(space, u0, names, steps):
    """[(name, step, unit vector)]: the gait itself (name "gait", step 0) and every
    name moved alone by every step, clipped to the unit cube."""
    out = [("gait", 0.0, u0.copy())]
    for n in names:
        i = space.names.index(n)
        for s in steps:
            u = u0.copy()
            u[i] = min(1.0, max(0.0, u[i] + s))
            out.append((n, float(s), u))
    return out


def table(rows, names, steps):
    """{(name, step): (mean duration [s], mean speed of the walks that did not fall or
    nan, walks that did not fall, walks)} over the seeds."""
    out = {}
    for n in names:
        for s in steps:
            rr = [r for r in rows if r["param"] == n and r["step"] == s]
            ok = [r for r in rr if r["walked"]]
            out[n, s] = (float(np.mean([r["duration"] for r in rr])),
                         float(np.mean([r["mean_speed"] for r in ok])) if ok else float("nan"),
                         len(ok), len(rr))
    return out


def plot(cells, names, steps, t_end, v_gait, png, title):
    dur = np.array([[cells[n, s][0] for s in steps] for n in names])
    spd = np.array([[cells[n, s][1] for s in steps] for n in names])
    fig, axes = plt.subplots(1, 2, figsize=(11, 0.28 * len(names) + 1.8), sharey=True)
    im = axes[0].imshow(dur, aspect="auto", cmap="viridis", vmin=0.0, vmax=t_end)
    fig.colorbar(im, ax=axes[0], label="time walked [s] (mean over seeds)")
    axes[0].set_title(f"survival (of {t_end:g} s)", fontsize=9)
    dv = np.abs(spd - v_gait)
    lim = min(0.2, float(np.nanmax(dv))) if np.isfinite(dv).any() and np.nanmax(dv) > 0 else 0.1
    im = axes[1].imshow(np.ma.masked_invalid(spd), aspect="auto", cmap="RdBu_r",
                        vmin=v_gait - lim, vmax=v_gait + lim)
    axes[1].set_facecolor("black")
    fig.colorbar(im, ax=axes[1], extend="both", label="mean speed [m/s] (black: fell)")
    axes[1].set_title(f"speed of the steps that walk (gait {v_gait:.3f} m/s)", fontsize=9)
    for i in range(len(names)):
        for j in range(len(steps)):
            if dur[i, j] < t_end - 1e-9:
                axes[0].text(j, i, f"{dur[i, j]:.1f}", ha="center", va="center", fontsize=6,
                             color="w")
            if np.isfinite(spd[i, j]):
                axes[1].text(j, i, f"{spd[i, j]:.2f}", ha="center", va="center", fontsize=6)
    labels = [f"{s:+g}" for s in steps]
    for ax in axes:
        ax.set_xticks(range(len(steps)), labels, fontsize=8)
        ax.set_xlabel("step in the unit cube of the search bounds")
    axes[0].set_yticks(range(len(names)), names, fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gait", nargs="?", default=None, metavar="GAIT",
                    help="gait file (default the shipped coman_model/params/walk.json)")
    ap.add_argument("--steps", type=float, nargs="+", default=[-0.2, -0.1, -0.05, 0.05, 0.1, 0.2],
                    help="steps in the unit cube (default -0.2 -0.1 -0.05 0.05 0.1 0.2)")
    ap.add_argument("--params", nargs="+", default=None, metavar="NAME",
                    help="parameters to move (default all of the gait's space)")
    ap.add_argument("--space", default=None, metavar="NAME",
                    help="search space whose parameters are moved (default the gait's own; "
                         "e.g. gh2010+placement also moves the swing-leg placement that a "
                         "gait file keeps among its controller options)")
    ap.add_argument("--seeds", type=int, default=1, help="noise seeds per walk (default 1)")
    ap.add_argument("--t-end", type=float, default=None,
                    help="walk duration [s] (default the gait's own)")
    ex = ap.add_mutually_exclusive_group()
    ex.add_argument("--workers", type=int, default=None, help="local processes (default all cores)")
    ex.add_argument("--scheduler", default=None, metavar="ADDR", help="dask scheduler address")
    ap.add_argument("--out", default="runs/sensitivity", help="output folder (default runs/sensitivity)")
    args = ap.parse_args(argv)
    if args.seeds < 1 or (args.t_end is not None and args.t_end <= 0):
        ap.error("--seeds must be >= 1 and --t-end > 0")
    if any(s == 0 or abs(s) > 1 for s in args.steps):
        ap.error("--steps are nonzero and within -1..1 (the unit cube)")
    from dataclasses import replace
    from controller import ParameterError
    from coman_model.optimize.executors import run_walks
    from coman_model.optimize.gaitfile import SHIPPED, gait_vector, load_gait
    from coman_model.optimize.space import get_space, reflex_space_name

    path = args.gait or SHIPPED
    try:
        reflex, settings, _ = load_gait(path)
    except ParameterError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.t_end is not None:
        settings = replace(settings, t_end=args.t_end)
    settings = replace(settings, noise=True, push=None)
    if args.space is not None:
        try:
            get_space(args.space)
        except ValueError as exc:
            print(f"error: --space: {exc}", file=sys.stderr)
            return 2
        if reflex_space_name(args.space) != reflex_space_name(settings.space):
            print(f"error: --space {args.space!r}: the gait {path} has the reflex space "
                  f"{settings.space!r}", file=sys.stderr)
            return 2
        settings = replace(settings, space=args.space)
    space = get_space(settings.space)
    names = list(args.params or space.names)
    unknown = [n for n in names if n not in space.names]
    if unknown:
        print(f"error: --params {' '.join(unknown)}: not parameters of the gait's space "
              f"{settings.space!r} ({', '.join(space.names)})", file=sys.stderr)
        return 2
    u0 = space.to_unit(gait_vector(space, reflex, settings))
    cases = perturbations(space, u0, names, args.steps)
    seeds = [SEED0 + k for k in range(args.seeds)]
    tasks = [(settings, space.from_unit(u), s) for _, _, u in cases for s in seeds]
    results = run_walks(tasks, args.workers, args.scheduler, chunks=50)
    rows = []
    for k, (name, s, u) in enumerate(cases):
        value = float(space.from_unit(u)[space.names.index(name)]) if name != "gait" else float("nan")
        for j, seed in enumerate(seeds):
            r = results[k * len(seeds) + j]
            rows.append(dict(param=name, step=s, value=value, seed=seed,
                             walked=bool(r["duration"] >= settings.t_end - 1e-9 and not r["fell"]),
                             duration=r["duration"], mean_speed=r["mean_speed"],
                             distance=r["distance"], max_abs_torque=r["max_abs_torque"],
                             fitness=r["fitness"]))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "sensitivity.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS)
        w.writeheader()
        w.writerows(rows)
    gait = [r for r in rows if r["param"] == "gait"]
    v_gait = float(np.mean([r["mean_speed"] for r in gait]))
    print(f"the gait itself: walked {sum(r['walked'] for r in gait)}/{len(gait)}, "
          f"{v_gait:.3f} m/s")
    steps = sorted(args.steps)
    cells = table(rows, names, steps)
    print(f"{'parameter':16s} {'smallest step that falls':>25s} {'speed range while walking [m/s]':>32s}")
    for n in names:
        falls = [s for s in steps if cells[n, s][2] < cells[n, s][3]]
        cliff = min(falls, key=abs) if falls else None
        v = [cells[n, s][1] for s in steps if cells[n, s][2] == cells[n, s][3]]
        span = f"{min(v):.3f} .. {max(v):.3f}" if v else "-"
        print(f"{n:16s} {('%+g' % cliff) if cliff is not None else 'none':>25s} {span:>32s}")
    try:
        shown = Path(path).resolve().relative_to(Path.cwd())
    except ValueError:
        shown = path
    png = plot(cells, names, steps, settings.t_end, v_gait, out / "sensitivity.png",
               f"{shown}: one parameter at a time, {settings.t_end:g} s walks, "
               f"{args.seeds} noise seed(s)")
    print(f"-> {out / 'sensitivity.csv'}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
