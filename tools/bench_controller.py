"""Benchmark one compiled controller period (HG_main) of the Hill-Geyer controller.

Default: 1 ms period with 20 muscle sub-steps, 14 muscles, CoMan parameters (Table 5.2),
walking-like inputs (one leg in stance, one in swing, alternating every 0.5 s so both
rule sets run). The loop calling ``step`` is itself compiled, so the figure is the cost
seen by the simulator's njit loop or a compiled robot loop.

    python tools/bench_controller.py [--periods N] [--repeats R] [--n-lower K]
"""
from __future__ import annotations

import argparse
import math
import time

import sys
from pathlib import Path

import numba
import numpy as np

try:  # run from a checkout without installing the package
    import controller  # noqa: F401
except ModuleNotFoundError:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from controller.hg_main import N_STATE, reset, step
from controller.io import (N_IN, N_OUT, IN_TIME, IN_Q, IN_QD, IN_GRF_R, IN_GRF_L,
                           IN_THETA, IN_DTHETA)
from controller.params import ControllerConfig, build_params


def make_inputs(n: int, dt: float) -> np.ndarray:
    """Synthetic gait-like input history (n, N_IN), paper angles."""
    t = np.arange(n) * dt
    x = np.zeros((n, N_IN))
    x[:, IN_TIME] = t
    ph = 2 * math.pi * t  # 1 Hz stride
    for leg, shift in ((0, 0.0), (1, math.pi)):
        a = ph + shift
        x[:, IN_Q + 3 * leg + 0] = math.pi + 0.3 * np.sin(a)
        x[:, IN_Q + 3 * leg + 1] = math.pi - 0.3 - 0.3 * np.sin(a) ** 2
        x[:, IN_Q + 3 * leg + 2] = 0.5 * math.pi + 0.15 * np.cos(a)
        x[:, IN_QD + 3 * leg + 0] = 0.3 * 2 * math.pi * np.cos(a)
        x[:, IN_QD + 3 * leg + 1] = -0.6 * 2 * math.pi * np.sin(a) * np.cos(a)
        x[:, IN_QD + 3 * leg + 2] = -0.15 * 2 * math.pi * np.sin(a)
    x[:, IN_GRF_R] = np.where(np.sin(ph) > -0.2, 250.0, 0.0)
    x[:, IN_GRF_L] = np.where(np.sin(ph + math.pi) > -0.2, 200.0, 0.0)
    x[:, IN_THETA] = 0.05 + 0.02 * np.sin(2 * ph)
    x[:, IN_DTHETA] = 0.04 * 2 * math.pi * np.cos(2 * ph)
    return x


# not cached: a cached caller would keep a stale copy of the controller code
@numba.njit
def _loop(inputs_seq, state, params, out):
    for t in range(inputs_seq.shape[0]):
        step(inputs_seq[t], state, params, out)
    return out[0]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--periods", type=int, default=20000, help="periods per repeat (default 20000)")
    ap.add_argument("--repeats", type=int, default=7, help="repeats; the best is reported (default 7)")
    ap.add_argument("--n-lower", type=int, default=20, help="muscle sub-steps per period (default 20)")
    ap.add_argument("--dt", type=float, default=1e-3, help="controller period [s] (default 1e-3)")
    ap.add_argument("--noise", type=float, default=0.05, help="stimulation noise amplitude (default 0.05)")
    args = ap.parse_args(argv)

    cfg = ControllerConfig(dt=args.dt, n_lower=args.n_lower, noise_amp=args.noise)
    params = build_params(config=cfg)
    seq = make_inputs(args.periods, args.dt)
    state = np.zeros(N_STATE)
    out = np.zeros(N_OUT)
    reset(seq[0], state, params, 1)
    t0 = time.perf_counter()
    _loop(seq[:10], state, params, out)  # compile / load from cache
    t_compile = time.perf_counter() - t0

    best = math.inf
    times = []
    for _ in range(args.repeats):
        reset(seq[0], state, params, 1)
        t0 = time.perf_counter()
        _loop(seq, state, params, out)
        dt_run = time.perf_counter() - t0
        times.append(dt_run)
        best = min(best, dt_run)
    if not np.all(np.isfinite(out)):
        raise SystemExit("non-finite torques in the benchmark run")
    per = best / args.periods * 1e9
    med = float(np.median(times)) / args.periods * 1e9
    n_muscle_steps = 14 * args.n_lower
    print(f"controller period {args.dt * 1e3:g} ms, {args.n_lower} lower steps, 14 muscles, "
          f"{args.periods} periods x {args.repeats} repeats (compile/load {t_compile:.2f} s)")
    print(f"{'quantity':<34}{'best':>12}{'median':>12}")
    print(f"{'ns per controller period':<34}{per:>12.1f}{med:>12.1f}")
    print(f"{'ns per lower step (14 muscles)':<34}{per / args.n_lower:>12.1f}{med / args.n_lower:>12.1f}")
    print(f"{'ns per muscle sub-step':<34}{per / n_muscle_steps:>12.2f}{med / n_muscle_steps:>12.2f}")
    print(f"{'real-time factor at this period':<34}{args.dt * 1e9 / per:>12.0f}{args.dt * 1e9 / med:>12.0f}")
    print(f"target < 5000 ns per period: {'met' if per < 5000 else 'NOT met'}")


if __name__ == "__main__":
    main()
