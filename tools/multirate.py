"""Multi-rate study (report s.3.1.1, figures 3.8-3.10): how smooth the muscle forces are,
and what a run costs, for three (physics step, controller period, muscle step) choices.

    python tools/multirate.py --out runs/multirate
    python tools/multirate.py --out runs/multirate --t-end 12 --rest-time 2 --ramp-time 3 --plateau-time 3
    python tools/multirate.py --scenario walk --out runs/multirate_walk

The report's finding: with the muscles integrated at the physics step of 1 ms the muscle
forces are "shaky" (fig. 3.8), 0.5 ms for both is better but still not smooth and costs
twice as much (fig. 3.9), and 20 muscle sub-steps of 0.05 ms per 1 ms step are smooth at
nearly the cost of the 1 ms case (fig. 3.10). Each case runs the hfl-ramp experiment
(coman_model.experiments, report s.7.1.1; the robot hung in the air) or, with --scenario
walk, the first WALK_T_END s of the GroundWalker walk from home (Table 5.2, noise off:
the right leg swings, the left is in stance; the gait falls soon after) and records at
1 kHz;
the shakiness is the
power of the 14 muscle-force signals above 20 Hz (Welch periodogram, summed over the
muscles, given per leg) [N^2], the cost the wall time of the simulation loop (best of --repeat runs,
after a compile run). Writes DIR/multirate.json, DIR/multirate.png and prints a
Markdown table. The run folders of the cases go to DIR/<case> with --keep-runs.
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

#: (name, physics RK4 step, controller period, muscle sub-step) [s], report figs 3.8-3.10
CASES = (("1ms_1ms", 1e-3, 1e-3, 1e-3), ("0.5ms_0.5ms", 5e-4, 5e-4, 5e-4),
         ("1ms_0.05ms", 1e-3, 1e-3, 5e-5))
#: record rate [Hz] of every case (Nyquist 500 Hz)
RECORD_HZ = 1000.0
#: shakiness band: above this frequency [Hz]
F_CUT = 20.0
SCENARIOS = ("hfl-ramp", "walk")
#: --scenario walk: simulated time [s]; the three cases follow the same motion (right
#: leg swinging, left in stance) until about 0.8 s, then drift apart, and the Table 5.2
#: walk from home falls at 1.4-2 s (noise off)
WALK_T_END = 0.8


def setup(scenario, controller_dt, muscle_dt, profile):
    """(data, hooks, meta) of a case."""
    if scenario == "walk":
        from coman_model.experiments import config_for
        from coman_model.walking import walk
        return walk(config=config_for(controller_dt, muscle_dt, noise=False), noise=False)
    from coman_model import experiments
    return experiments.hfl_ramp(controller_dt=controller_dt, muscle_dt=muscle_dt, **profile)


def high_frequency_power(force, fs=RECORD_HZ, f_cut=F_CUT):
    """Power [N^2] of each column of `force` (n, m) above f_cut [Hz]: the integral of
    its Welch power spectral density (scipy.signal.welch, 1 s Hann segments, mean
    removed) over [f_cut, fs/2]. Returns (m,)."""
    from scipy.signal import welch
    nper = int(min(len(force), fs))
    f, psd = welch(force, fs=fs, nperseg=nper, axis=0, detrend="constant")
    band = f >= f_cut
    return np.trapezoid(psd[band], f[band], axis=0)


def run_case(scenario, dt, controller_dt, muscle_dt, t_end, profile, out=None, repeat=1):
    """Simulate the scenario with these rates; returns (run, best loop wall time [s])."""
    from mbs.dirdyn import simulate
    best, run = np.inf, None
    for k in range(repeat):
        data, hooks, meta = setup(scenario, controller_dt, muscle_dt, profile)
        save_every = max(1, int(round(1.0 / (RECORD_HZ * dt))))
        run = simulate(data, hooks, t_end=t_end, dt=dt, save_every=save_every, meta=meta,
                       out=out if k == repeat - 1 else None, progress=False)
        best = min(best, run.meta["wall_time"])
    return run, best


def study(t_end, profile, out=None, repeat=3, keep_runs=False, progress=True,
          scenario="hfl-ramp"):
    """The three cases: list of dicts (name, rates, HF power per leg and total, wall
    time, ratio to the 1 ms case) and the runs."""
    from tqdm import tqdm
    from mbs.dirdyn import simulate
    data, hooks, meta = setup(scenario, 1e-3, 5e-5, profile)  # compile the loop, untimed
    simulate(data, hooks, t_end=0.01, dt=1e-3, meta=meta, progress=False)
    rows, runs = [], {}
    for name, dt, cdt, mdt in tqdm(CASES, desc="cases", disable=not progress):
        folder = Path(out) / name if (out is not None and keep_runs) else None
        run, wall = run_case(scenario, dt, cdt, mdt, t_end, profile, folder, repeat)
        if run.meta["stop_reason"] != "t_end reached":
            raise RuntimeError(f"case {name}: the run stopped early ({run.meta['stop_reason']})")
        hf = high_frequency_power(run["muscle_force"])
        rows.append(dict(case=name, scenario=scenario, physics_dt=dt, controller_dt=cdt, muscle_dt=mdt,
                         hf_power_right=float(hf[:7].sum()), hf_power_left=float(hf[7:].sum()),
                         hf_power=float(hf.sum()), hf_rms=float(np.sqrt(hf.sum())),
                         wall_time=float(wall), simulated=float(run.t[-1] - run.t[0])))
        runs[name] = run
    ref = rows[0]
    for r in rows:
        r["cost_vs_1ms"] = r["wall_time"] / ref["wall_time"]
        for key in ("hf_power", "hf_power_right", "hf_power_left"):
            r[key.replace("power", "vs_1ms")] = r[key] / ref[key] if ref[key] > 0 else float("nan")
    return rows, runs


def table(rows):
    """Markdown table of the study."""
    lines = ["| physics dt | controller dt | muscle dt | HF power > 20 Hz, right leg [N^2] "
             "| left leg [N^2] | loop wall time [s] | cost vs (1 ms, 1 ms) |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['physics_dt'] * 1e3:g} ms | {r['controller_dt'] * 1e3:g} ms | "
                     f"{r['muscle_dt'] * 1e3:g} ms | {r['hf_power_right']:.3g} | "
                     f"{r['hf_power_left']:.3g} | {r['wall_time']:.3f} | {r['cost_vs_1ms']:.2f} |")
    return "\n".join(lines)


def figure(rows, runs, png, window=None, scenario="hfl-ramp"):
    """Right-leg muscle forces of the three cases (report figs. 3.8-3.10), whole run and
    a 0.5 s zoom."""
    from controller.params import MUSCLE_NAMES
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
              "tab:pink")
    fig, axes = plt.subplots(len(rows), 2, figsize=(13, 3.0 * len(rows)), sharex="col",
                             gridspec_kw=dict(width_ratios=(2.2, 1)), squeeze=False)
    for r, row in enumerate(rows):
        run = runs[row["case"]]
        f = run["muscle_force"]
        if window is None:  # the zoom: 0.5 s where the 1 ms case shakes most
            base = runs[rows[0]["case"]]
            from scipy.signal import butter, sosfiltfilt
            hp = sosfiltfilt(butter(4, F_CUT, "highpass", fs=RECORD_HZ, output="sos"),
                             base["muscle_force"][:, :7], axis=0)
            k = int(np.argmax(np.abs(hp).sum(axis=1)))
            window = (max(base.t[0], base.t[k] - 0.25), base.t[k] + 0.25)
        for m, name in enumerate(MUSCLE_NAMES):
            for c in range(2):
                axes[r, c].plot(run.t, f[:, m], color=colors[m], lw=0.8,
                                label=name if c == 0 else None)
        sel = (run.t >= window[0]) & (run.t <= window[1])
        axes[r, 1].set_xlim(*window)
        if sel.any():
            lo, hi = f[sel, :7].min(), f[sel, :7].max()
            axes[r, 1].set_ylim(lo - 0.05 * (hi - lo + 1), hi + 0.05 * (hi - lo + 1))
        title = (f"physics {row['physics_dt'] * 1e3:g} ms, controller {row['controller_dt'] * 1e3:g} ms, "
                 f"muscles {row['muscle_dt'] * 1e3:g} ms: right-leg HF power {row['hf_power_right']:.3g} N^2, "
                 f"wall {row['wall_time']:.2f} s")
        axes[r, 0].set_title(title, fontsize=9)
        axes[r, 1].set_title("zoom", fontsize=9)
        axes[r, 0].set_ylabel("right-leg MTU force [N]")
        for ax in axes[r]:
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, ncol=7, loc="upper left")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle(f"{scenario}: right-leg muscle forces under three integration rates "
                 "(report figs. 3.8-3.10)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=80)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for multirate.json / .png (and the runs)")
    ap.add_argument("--scenario", choices=SCENARIOS, default="hfl-ramp",
                    help="hfl-ramp (default, hung) or walk (the start of the Table 5.2 walk)")
    ap.add_argument("--t-end", type=float, default=None,
                    help=f"simulated time [s] (default 30; walk {WALK_T_END})")
    ap.add_argument("--rest-time", type=float, default=10.0, help="hfl-ramp rest [s] (default 10)")
    ap.add_argument("--ramp-time", type=float, default=5.0, help="hfl-ramp ramp [s] (default 5)")
    ap.add_argument("--plateau-time", type=float, default=5.0, help="hfl-ramp plateau [s] (default 5)")
    ap.add_argument("--repeat", type=int, default=3, help="timed runs per case, best kept (default 3)")
    ap.add_argument("--keep-runs", action="store_true", help="write the run folders DIR/<case>")
    args = ap.parse_args(argv)
    if args.t_end is None:
        args.t_end = WALK_T_END if args.scenario == "walk" else 30.0
    if args.repeat < 1 or not (np.isfinite(args.t_end) and args.t_end > 0.1):
        ap.error("--repeat must be >= 1 and --t-end a finite time > 0.1 s")
    profile = dict(rest=args.rest_time, ramp=args.ramp_time, hold=args.plateau_time)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"multirate: 3 cases of {args.scenario} (the first run compiles for about a minute)",
          flush=True)
    rows, runs = study(args.t_end, profile, out, args.repeat, args.keep_runs,
                       scenario=args.scenario)
    from mbs.results import write_json
    write_json(out / "multirate.json", dict(scenario=args.scenario, t_end=args.t_end,
                                            profile=profile if args.scenario == "hfl-ramp" else None,
                                            f_cut=F_CUT, record_hz=RECORD_HZ, cases=rows))
    print(table(rows))
    print(figure(rows, runs, out / "multirate.png", scenario=args.scenario))
    return 0


if __name__ == "__main__":
    sys.exit(main())
