"""Robustness of a gait: success over fresh noise seeds and over trunk pushes.

    python tools/validate_gait.py coman_model/params/walk.json
    python tools/validate_gait.py runs/opt/best_params.json --seeds 20 --t-end 30 \\
        --push-N 10 20 40 80 --out runs/validate

PARAMS is a reflex parameter JSON ({name: value}) or a best_params.json of
tools/optimize.py; for the latter, the walk set-up it was optimised with (controller
options, start) is used, unless --config / --start are given.

1. seeds: --seeds walks with fresh stimulation-noise seeds (5 %, 10 Hz; seeds
   --first-seed + k, by default 10^6 + k, never used by tools/optimize.py's generator in
   practice). A gait picked among several by its success on these seeds is confirmed on
   another set (--first-seed 2000000): on the seeds it was picked by, it is lucky;
2. pushes (report s.7.1.3 kind of perturbation): for every force in --push-N, a
   horizontal force on the trunk centre of mass, forward and backward, during
   --push-duration from --push-time, on --push-seeds noise seeds each.

A walk succeeds when it lasts --t-end without falling (waist above 0.35 m). With
--band LO HI, the table also counts the walks that succeed at a mean speed within
[LO, HI] m/s (issue 12's gait: 0.35 0.45). Prints a table and writes validation.csv,
validation.json and validation.png into --out.

--refine K repeats the check with the RK4 step divided by K and the model unchanged
(WalkSettings.refined: the coman-morph walker's ground damping cap stays the one of the
gait's own step). An optimiser may find parameters that walk only through the
integration error of its step; those fail here (docs/gait.md, "Integration error").
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

SEED0 = 10**6
COLUMNS = ("condition", "push_N", "runs", "successes", "success_rate", "success_low",
           "success_high", "mean_duration",
           "mean_distance", "mean_speed", "speed_min", "speed_max", "in_band", "max_abs_torque")


def wilson_interval(k, n, z=1.959963984540054):
    """95 % (z: the normal 0.975 quantile) Wilson score interval (low, high) of a success rate k / n: how far
    the rate of n walks can be from the gait's true rate (Wilson 1927, J. Am. Stat.
    Assoc. 22:209). 19 of 20 gives 0.76-0.99, so two gaits 19/20 and 17/20 apart are
    not told apart by 20 seeds."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def _summary(condition, push, results, t_end, band=None):
    """One table row: success count and its interval, means, the speed range of the walks
    that succeed (nan if none) and how many of them are within `band` (lo, hi) [m/s]
    (None: not counted, -1)."""
    ok = [r["duration"] >= t_end - 1e-9 and not r["fell"] for r in results]
    low, high = wilson_interval(int(sum(ok)), len(ok))
    v_ok = [r["mean_speed"] for r, good in zip(results, ok) if good]
    return dict(condition=condition, push_N=push, runs=len(results), successes=int(sum(ok)),
                success_rate=float(np.mean(ok)), success_low=low, success_high=high,
                mean_duration=float(np.mean([r["duration"] for r in results])),
                mean_distance=float(np.mean([r["distance"] for r in results])),
                mean_speed=float(np.mean([r["mean_speed"] for r in results])),
                speed_min=float(min(v_ok, default=np.nan)), speed_max=float(max(v_ok, default=np.nan)),
                in_band=-1 if band is None else sum(band[0] <= v <= band[1] for v in v_ok),
                max_abs_torque=float(np.max([r["max_abs_torque"] for r in results])))


def plot(rows, png, title):
    fig, ax = plt.subplots(figsize=(7, 4))
    seeds = [r for r in rows if r["condition"] == "noise seeds"]
    for sign, name, col in ((1, "forward push", "tab:red"), (-1, "backward push", "tab:blue")):
        pr = sorted([r for r in rows if r["condition"] == name], key=lambda r: abs(r["push_N"]))
        if pr:
            rate = np.array([100 * r["success_rate"] for r in pr])
            band = np.array([[100 * r["success_rate"] - 100 * r["success_low"] for r in pr],
                             [100 * r["success_high"] - 100 * r["success_rate"] for r in pr]])
            ax.errorbar([abs(r["push_N"]) for r in pr], rate, yerr=band, fmt="o-", capsize=3,
                        color=col, label=f"{name} (95 % interval)")
    if seeds:
        ax.axhline(100 * seeds[0]["success_rate"], color="k", ls="--",
                   label=f"no push, {seeds[0]['runs']} seeds")
        ax.axhspan(100 * seeds[0]["success_low"], 100 * seeds[0]["success_high"], color="k",
                   alpha=0.08)
    ax.set_ylim(-5, 105)
    ax.set_xlim(left=0.0)
    ax.set_xlabel("push force on the trunk [N]")
    ax.set_ylabel("success rate [%]")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("params", metavar="PARAMS",
                    help="gait file (coman_model/params/walk.json format: parameters with the "
                         "walk they were tuned for), or a parameter JSON / best_params.json")
    ap.add_argument("--seeds", type=int, default=20, help="fresh noise seeds (default 20)")
    ap.add_argument("--first-seed", type=int, default=SEED0,
                    help=f"first noise seed; the walks, pushed or not, use it + 0, 1, ... "
                         f"(default {SEED0})")
    ap.add_argument("--band", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                    help="count the successful walks with a mean speed in [LO, HI] m/s")
    ap.add_argument("--t-end", type=float, default=15.0, help="walk duration [s] (default 15)")
    ap.add_argument("--push-N", type=float, nargs="*", default=[10.0, 20.0, 40.0, 60.0, 80.0],
                    metavar="F", help="push forces [N], each forward and backward "
                                      "(default 10 20 40 60 80; none: no pushes)")
    ap.add_argument("--push-time", type=float, default=5.0, help="push start [s] (default 5)")
    ap.add_argument("--push-duration", type=float, default=0.1, help="push length [s] (default 0.1)")
    ap.add_argument("--push-seeds", type=int, default=5, help="noise seeds per push (default 5)")
    ap.add_argument("--start", choices=("home", "step"), default=None,
                    help="initial state (default: the optimisation's, else home)")
    ap.add_argument("--config", nargs="*", default=None, metavar="KEY=VALUE",
                    help="controller options (default: the optimisation's, else the defaults)")
    ap.add_argument("--set", nargs="*", default=[], metavar="PATH=VALUE",
                    help="gait files only: change the walk the file describes, a WalkSettings "
                         "field by dotted path with a JSON value, as tools/walk.py --set, e.g. "
                         "'config.noise_muscles=[\"HAM\",\"GLU\"]' (noise on those muscles "
                         "only) or config.hip_strength=1.02")
    ex = ap.add_mutually_exclusive_group()
    ex.add_argument("--workers", type=int, default=None, help="local processes (default all cores)")
    ex.add_argument("--scheduler", default=None, metavar="ADDR", help="dask scheduler address")
    ap.add_argument("--refine", type=int, default=1, metavar="K",
                    help="integrate with the gait's RK4 step divided by K, the model (ground law) "
                         "unchanged: a convergence check (default 1; 2 halves the step)")
    ap.add_argument("--out", default="runs/validate", help="output folder (default runs/validate)")
    args = ap.parse_args(argv)
    if args.seeds < 1 or args.push_seeds < 1 or args.t_end <= 0 or args.refine < 1:
        ap.error("--seeds, --push-seeds and --refine must be >= 1, --t-end > 0")
    if any(f < 0 for f in args.push_N):
        ap.error("--push-N forces are magnitudes (>= 0); both directions are tried")
    if args.push_N and args.push_time >= args.t_end:
        ap.error("--push-time must be before --t-end")
    if args.first_seed < 0:
        ap.error("--first-seed must be >= 0")
    if args.band and not 0 <= args.band[0] < args.band[1]:
        ap.error("--band LO HI needs 0 <= LO < HI")
    from dataclasses import replace
    from controller import ParameterError
    from coman_model.optimize.continuation import apply_sets
    from coman_model.optimize.evaluate import WalkSettings
    from coman_model.optimize.executors import run_walks
    from coman_model.optimize.space import get_space
    from optimize import parse_config  # tools/ is on sys.path as the script folder

    doc = {}
    try:
        doc = json.loads(Path(args.params).read_text())
    except (OSError, json.JSONDecodeError):
        pass  # space.load reports it
    if isinstance(doc, dict) and {"reflex", "settings"} <= set(doc):   # a gait file
        from coman_model.optimize.gaitfile import load_gait
        if args.start or args.config is not None:
            ap.error("--start and --config do not apply to a gait file (it fixes its walk)")
        try:
            reflex, gsettings, _ = load_gait(args.params)
        except ParameterError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        base = replace(gsettings, t_end=args.t_end, push=None, noise=True)
        try:
            base = apply_sets(base, args.set)
        except ValueError as exc:
            ap.error(f"--set: {exc}")
        x = get_space(base.space).vector(reflex)
    else:   # a parameter file: the walk from its provenance
        if args.set:
            ap.error("--set: only with a gait file (a parameter file takes --config)")
        opt_settings = (doc.get("provenance") or {}).get("settings") or {} if isinstance(doc, dict) else {}
        try:
            config = parse_config(args.config) if args.config is not None else opt_settings.get("config", {})
            try:   # the whole walk it was tuned for (walker, bridge, step, start servo, ...)
                base = WalkSettings(**opt_settings) if opt_settings else None
            except TypeError:   # settings of another version
                base = None
            if base is None:    # the fields we know
                base = WalkSettings(fitness="paced", space=opt_settings.get("space", "reflex"))
            base = replace(base, t_end=args.t_end, push=None, noise=True, config=config,
                           start=args.start or opt_settings.get("start", "home"))
            x = get_space(base.space).load(args.params)
        except (ParameterError, ValueError) as exc:
            print(f"error: {args.params}: {exc}", file=sys.stderr)
            return 2
    if args.refine > 1:
        try:
            base = base.refined(args.refine)
        except ValueError as exc:
            print(f"error: --refine: {exc}", file=sys.stderr)
            return 2
    tasks, groups = [], []
    seeds = [args.first_seed + k for k in range(args.seeds)]
    groups.append(("noise seeds", 0.0, len(tasks), len(seeds)))
    tasks += [(base, x, s) for s in seeds]
    push_seeds = [args.first_seed + k for k in range(args.push_seeds)]
    for f in args.push_N:
        for sign, name in ((1.0, "forward push"), (-1.0, "backward push")):
            push = dict(force=sign * f, t_start=args.push_time, duration=args.push_duration)
            s = WalkSettings(**{**base.to_dict(), "push": push})
            groups.append((name, sign * f, len(tasks), len(push_seeds)))
            tasks += [(s, x, k) for k in push_seeds]
    results = run_walks(tasks, args.workers, args.scheduler, chunks=20)
    rows = [_summary(name, f, results[a:a + n], args.t_end, args.band) for name, f, a, n in groups]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "validation.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS)
        w.writeheader()
        w.writerows(rows)
    (out / "validation.json").write_text(json.dumps(dict(
        params=args.params, t_end=args.t_end, push_time=args.push_time,
        push_duration=args.push_duration, refine=args.refine, first_seed=args.first_seed,
        band=args.band, settings=base.to_dict(), rows=rows,
        runs=[dict(condition=g[0], push_N=g[1], seed=int(tasks[i][2]),
                   **{k: results[i][k] for k in ("duration", "fell", "distance", "mean_speed",
                                                  "max_abs_torque", "error")})
              for g in groups for i in range(g[2], g[2] + g[3])]), indent=2) + "\n")
    print(f"{'condition':15s} {'push [N]':>8s} {'success':>9s} {'95 % interval':>13s} "
          f"{'mean t [s]':>10s} {'speed [m/s]':>11s} {'walks at [m/s]':>14s}"
          + (f" {'in band':>7s}" if args.band else "") + f" {'max |tau|':>9s}")
    for r in rows:
        band = f"{100 * r['success_low']:.0f}-{100 * r['success_high']:.0f} %"
        print(f"{r['condition']:15s} {r['push_N']:8.0f} {r['successes']:4d}/{r['runs']:<4d} "
              f"{band:>13s} {r['mean_duration']:10.2f} {r['mean_speed']:11.3f} "
              f"{r['speed_min']:8.3f}-{r['speed_max']:.3f}"
              + (f" {r['in_band']:3d}/{r['runs']:<3d}" if args.band else "")
              + f" {r['max_abs_torque']:9.1f}")
    step = f", RK4 step / {args.refine}" if args.refine > 1 else ""
    png = plot(rows, out / "validation.png", f"{args.params}: {args.t_end:g} s walks{step}, pushes "
               f"{args.push_duration:g} s at t = {args.push_time:g} s")
    print(f"-> {out / 'validation.csv'}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
