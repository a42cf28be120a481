"""Geyer & Herr's human walker: the validation studies of docs/validation.md.

    python tools/human_study.py gait runs/human            # gait figures + gait_cycle.png
    python tools/human_study.py theta-scan                 # the walking set's provenance
    python tools/human_study.py ablation                   # one structural choice at a time
    python tools/human_study.py bridge --t-end 10 --split  # human -> CoMan, step by step

``gait`` reads a run folder written by ``python tools/simulate.py human-walk`` (or any
walk) and never simulates; ``theta-scan`` and ``bridge`` simulate (after a one-off
compile, each walk takes about a second) and print Markdown tables.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

#: typical adult walking at natural cadence (Winter 1991, "The biomechanics and motor
#: control of human gait", normal-cadence tables; Perry 1992, "Gait analysis" for the
#: muscle timing): approximate values, the human data GH2010 compares its model with
HUMAN = {
    "speed": ("speed [m/s]", "1.3-1.4"),
    "cadence": ("cadence [steps/min]", "105 (sd 11)"),
    "step_length": ("step length [m]", "0.75"),
    "stance_time": ("stance [s]", "0.65"),
    "swing_time": ("swing [s]", "0.45"),
    "stance_percent": ("stance [% of cycle]", "60"),
    "double_support_percent": ("double support [% of cycle]", "20 (2 x 10)"),
    "grf_first_hump_bw": ("GRF first hump [body weight]", "1.1-1.2"),
    "grf_trough_bw": ("GRF trough [body weight]", "0.7-0.8"),
    "grf_second_hump_bw": ("GRF second hump [body weight]", "1.1"),
}
HUMAN_RANGES = {"hip": "150-190 (flexion 30, extension 10)",
                "knee": "115-180 (swing flexion 60-65)",
                "ankle": "80-110 (dorsiflexion 10, plantarflexion 15-20)"}
HUMAN_TIMING = {"SOL": "10-50 (mid to late stance)", "TA": "55-100 and 0-10 (swing, loading)",
                "GAS": "10-50 (mid to late stance)", "VAS": "0-15 (loading response)",
                "HAM": "85-100 and 0-10 (late swing, early stance)",
                "GLU": "85-100 and 0-10 (late swing, early stance)",
                "HFL": "50-70 (pre-swing, early swing)"}


def gait_table(run, t_from):
    from coman_model import gait
    s = gait.summary(run, t_from=t_from)
    rows = ["| quantity | this model | human (Winter 1991; Perry 1992) |", "|---|---:|---|"]
    for k, (label, ref) in HUMAN.items():
        if k in s:
            rows.append(f"| {label} | {s[k]:.3g} | {ref} |")
    if "grf_two_humps_above_bw" in s:
        rows.append(f"| stances with two GRF humps above body weight | "
                    f"{100 * s['grf_two_humps_above_bw']:.0f} % of {s['n_cycles']} | all |")
    for j, (lo, hi) in s.get("joint_range_deg", {}).items():
        rows.append(f"| {j} angle range, Geyer's convention [deg] | {lo:.0f}-{hi:.0f} | "
                    f"{HUMAN_RANGES[j]} |")
    for m, spans in s.get("activation_above_half_percent", {}).items():
        txt = ", ".join(f"{a}-{b}" for a, b in spans)
        rows.append(f"| {m} active (> half its peak) [% of cycle] | {txt} | {HUMAN_TIMING[m]} |")
    return s, "\n".join(rows)


def plot_gait_cycle(run, png, t_from):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from coman_model import gait
    from controller.params import MUSCLE_NAMES
    cyc = gait.cycles(run, 0, t_from)
    if not cyc:
        raise SystemExit(f"error: no complete gait cycle after t = {t_from} s")
    mc = gait.mean_cycle(run, cyc)
    x = np.linspace(0, 100, 101)
    bw = float(run.meta["total_mass"]) * 9.81
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    ax = axes[0, 0]
    ax.plot(x, mc["grf"] / bw, "k")
    ax.fill_between(x, (mc["grf"] - mc["grf_sd"]) / bw, (mc["grf"] + mc["grf_sd"]) / bw,
                    color="k", alpha=0.2)
    ax.axhline(1.0, ls=":", color="gray")
    ax.set_title("vertical GRF, right foot [body weight]")
    for ax, j in zip((axes[0, 1], axes[0, 2], axes[1, 0]), ("hip", "knee", "ankle")):
        ax.plot(x, mc[j], "C0")
        ax.fill_between(x, mc[j] - mc[f"{j}_sd"], mc[j] + mc[f"{j}_sd"], color="C0", alpha=0.2)
        ax.set_title(f"{j} angle [deg] (Geyer: {'180 = straight' if j != 'ankle' else '90 = neutral'})")
    ax = axes[1, 1]
    for k, m in enumerate(MUSCLE_NAMES):
        a = mc[f"act_{m}"]
        ax.plot(x, a / max(a.max(), 1e-9) + 1.1 * k, label=m)
        ax.text(101, 1.1 * k + 0.2, m, fontsize=8)
    ax.set_yticks([])
    ax.set_title("activations, each scaled to its peak")
    ax = axes[1, 2]
    for k, m in enumerate(MUSCLE_NAMES):
        ax.plot(x, mc[f"act_{m}"], label=m)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("activations [-]")
    for ax in axes.flat:
        ax.axvline(mc["stance_percent"], color="gray", lw=0.8, ls="--")
        ax.set_xlabel("% of gait cycle")
        ax.grid(alpha=0.3)
    fig.suptitle(f"{run.meta['model']}: mean of {len(cyc)} right-leg cycles (heel strike to "
                 f"heel strike) after t = {t_from:g} s; band +- 1 sd, dashed: toe-off")
    fig.tight_layout()
    fig.savefig(png, dpi=80)
    plt.close(fig)
    return png


def cmd_gait(args):
    from mbs.results import load_run
    run = load_run(args.run)
    s, table = gait_table(run, args.t_from)
    print(table)
    out = Path(args.out or args.run)
    out.mkdir(parents=True, exist_ok=True)
    (out / "gait.json").write_text(json.dumps(s, indent=2) + "\n")
    print(f"\nplot: {plot_gait_cycle(run, out / 'gait_cycle.png', args.t_from)}")
    return 0


def _walk(reflex, dt, seed, t_end, ground=None):
    from coman_model.human import walk_human
    from coman_model.walking import run_walk
    data, hooks, meta = walk_human(reflex=reflex, noise=seed is not None, seed=seed or 0, dt=dt,
                                   ground_overrides=ground)
    return run_walk(data, hooks, meta, t_end, dt=dt)[1]


def cmd_theta_scan(args):
    import controller
    from tqdm import tqdm
    seeds = [None] + list(range(args.seeds))
    settings = [(dt, None) for dt in args.dts]
    if args.exact:
        settings.append((2.5e-5, {"c_gz_max": math.inf}))
    print("| theta_ref [deg] | " + " | ".join(
        f"dt {dt:g}" + (" (uncapped)" if g else "") for dt, g in settings) + " |")
    print("|---:|" + "---|" * len(settings))
    for th in args.thetas:
        r = controller.default_reflex_params("gh2010")
        r["theta_ref"] = math.radians(th)
        cells = []
        for dt, g in settings:
            ss = seeds if g is None else [None]
            res = [_walk(r, dt, sd, args.t_end if g is None else min(args.t_end, 15.0), g)
                   for sd in tqdm(ss, desc=f"{th} deg, dt {dt:g}", leave=False)]
            ok = sum(x["walked"] for x in res)
            v = np.mean([x["mean_speed"] for x in res if x["walked"]] or [float("nan")])
            first = min(x["t_stop"] for x in res)
            cells.append(f"{ok}/{len(res)}, {v:.2f} m/s" + ("" if ok == len(res)
                                                            else f", first fall {first:.1f} s"))
        print(f"| {th:g} | " + " | ".join(cells) + " |", flush=True)
    return 0


#: one change at a time against the shipped set-up (docs/validation.md): name ->
#: (walk_human keyword changes, controller config changes, description)
ABLATIONS = {
    "shipped": ({}, {}, "as shipped: gh2010, soft limits in the plant, load from the foot "
                "force as the thigh sheet, 1 ms controller"),
    "load GRF/BW": ({}, dict(load_offset=0.0, load_norm=0.0),
                    "load = foot force / body weight (L = 1, not 1.28, in single support)"),
    "limits in controller": (dict(soft_limits="controller"), {},
                             "soft limits in the 1 ms controller, unfiltered"),
    "controller 0.5 ms": ({}, dict(dt=5e-4, n_lower=10), "controller period 0.5 ms"),
    "l_mtu interpolated": ({}, dict(lmtu_interp=True), "l_mtu moved with the joint rates"),
    "no stance delay, no load filter": ({}, dict(stance_delay=0.0, load_tau=0.0),
                                        "stance flag undelayed, load unfiltered"),
    "double support lower force": ({}, dict(double_support="lower_force"),
                                   "the report's DS rule instead of GH2010's latch"),
}


def cmd_ablation(args):
    import controller
    from coman_model import human
    from coman_model.walking import run_walk
    from controller.params import gh2010_config
    from tqdm import tqdm
    print("| change | theta_ref [deg] | walked 30 s | mean speed [m/s] | first fall [s] |")
    print("|---|---:|---|---:|---:|")
    for name, (kw, cfg_changes, what) in ABLATIONS.items():
        for th in args.thetas:
            r = controller.default_reflex_params("gh2010")
            r["theta_ref"] = math.radians(th)
            res = []
            for seed in tqdm([None] + list(range(args.seeds)), desc=f"{name} {th}", leave=False):
                data, hooks, meta = human.walk_human(
                    reflex=r, config=gh2010_config(**cfg_changes), seed=seed or 0,
                    noise=seed is not None, **kw)
                res.append(run_walk(data, hooks, meta, args.t_end, dt=human.DT)[1])
            ok = sum(x["walked"] for x in res)
            v = np.mean([x["mean_speed"] for x in res if x["walked"]] or [float("nan")])
            first = min(x["t_stop"] for x in res)
            print(f"| {what} | {th:g} | {ok}/{len(res)} | {v:.2f} | "
                  f"{'-' if ok == len(res) else f'{first:.1f}'} |", flush=True)
    return 0


def cmd_bridge(args):
    import controller
    from coman_model import human
    from coman_model.walking import run_walk
    reflex = controller.default_reflex_params("gh2010") if args.nominal else None
    print("| step | what | time scaled | outcome | distance [m] | mean speed [m/s] | strikes |")
    print("|---|---|---|---|---:|---:|---:|")
    for step, what in human.BRIDGE_STEPS.items():
        for ts in ((False, True) if step in ("B2", "B3", "B4") else (None,)):
            for seed in [None] + list(range(args.seeds)):
                data, hooks, meta, dt = human.bridge_walk(step, reflex=reflex, seed=seed or 0,
                                                          noise=seed is not None,
                                                          scale_time=bool(ts))
                run, s = run_walk(data, hooks, meta, args.t_end, dt=dt)
                tsc = {"B0": "-", "B1a": "no", "B1b": "yes"}.get(step, "yes" if ts else "no")
                lab = what + ("" if seed is None else f" (noise seed {seed})")
                print(f"| {step} | {lab} | {tsc} | {s['outcome']} | {s['distance']:.2f} | "
                      f"{s['mean_speed']:.2f} | {s['n_strikes']} |", flush=True)
    if args.split:
        print("\nB2 split: the scaled human (B1b, time scaled) with some segments the CoMan's\n")
        print("| CoMan segments | noise | outcome | distance [m] | mean speed [m/s] | strikes |")
        print("|---|---|---|---:|---:|---:|")
        parts_list = [()] + [(k,) for k in human.SEGMENTS] + [("foot", "shank", "thigh"),
                                                             human.SEGMENTS]
        for parts in parts_list:
            for seed in [None] + list(range(args.seeds)):
                data, hooks, meta, dt = human.bridge_walk("B2", reflex=reflex, seed=seed or 0,
                                                          noise=seed is not None,
                                                          scale_time=True, coman_parts=parts)
                run, s = run_walk(data, hooks, meta, args.t_end, dt=dt)
                print(f"| {', '.join(parts) or 'none (= B1b)'} | "
                      f"{'off' if seed is None else f'seed {seed}'} | {s['outcome']} | "
                      f"{s['distance']:.2f} | {s['mean_speed']:.2f} | {s['n_strikes']} |",
                      flush=True)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("gait", help="gait figures of a run folder, beside human data")
    g.add_argument("run", help="run folder (tools/simulate.py human-walk --out RUN)")
    g.add_argument("--t-from", type=float, default=5.0,
                   help="skip the start transient: analyse t >= this [s] (default 5)")
    g.add_argument("--out", default=None, help="folder for gait.json and gait_cycle.png "
                   "(default: the run folder)")
    t = sub.add_parser("theta-scan", help="walks over theta_ref, seeds and steps")
    t.add_argument("--thetas", type=float, nargs="+", default=[6.0, 5.6, 5.2, 4.8, 4.6, 4.4, 4.0],
                   help="theta_ref values [deg]")
    t.add_argument("--dts", type=float, nargs="+", default=[2.5e-4, 5e-4, 1e-4],
                   help="RK4 steps [s] (ground damping cap: coman_model.human.ground_damping_cap)")
    t.add_argument("--exact", action="store_true",
                   help="also Geyer's ground law uncapped at dt = 2.5e-5 (slow)")
    t.add_argument("--seeds", type=int, default=4, help="noisy runs per cell, besides one "
                   "without noise (default 4)")
    t.add_argument("--t-end", type=float, default=30.0, help="walk length [s] (default 30)")
    a = sub.add_parser("ablation", help="one structural choice changed at a time")
    a.add_argument("--thetas", type=float, nargs="+", default=[6.0, 4.6],
                   help="theta_ref values [deg] (default: nominal 6 and shipped 4.6)")
    a.add_argument("--seeds", type=int, default=4, help="noisy runs besides one without noise")
    a.add_argument("--t-end", type=float, default=30.0, help="walk length [s] (default 30)")
    b = sub.add_parser("bridge", help="the human -> CoMan bridge, step by step")
    b.add_argument("--t-end", type=float, default=10.0, help="walk length [s] (default 10)")
    b.add_argument("--seeds", type=int, default=0, help="noisy runs per step (default 0)")
    b.add_argument("--split", action="store_true",
                   help="also B2 with one CoMan segment at a time (which one loses the gait)")
    b.add_argument("--nominal", action="store_true",
                   help="Geyer's nominal gh2010 values instead of the shipped walking set")
    args = ap.parse_args(argv)
    return {"gait": cmd_gait, "theta-scan": cmd_theta_scan, "ablation": cmd_ablation,
            "bridge": cmd_bridge}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
