"""Benchmark: does the robot runtime hold its rate? (a measurement, not a test)

    nice -n 10 python tools/bench_runtime.py [--duration 10] [--rate 1000]
        [--model coman_skywalker] [--out runs/bench_runtime]

Starts the simulated CoMan in real time (tools/sim_robot.py, 127.0.0.1) and the runtime
(python -m controller.runtime) as two processes, runs the controller for --duration s
(reflexes from the start, torques on once l_CE converged) and prints the runtime's period
and jitter statistics from its run folder's summary.json: p50 / p99 / max of the period
between loop wake-ups and of |wake-up - due time|, deadline misses (command sent after
the period's end), skipped periods, the work per period, the packets.
"""
from __future__ import annotations

import argparse
import json
import os
import select
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from mbs.results import load_run  # noqa: E402


def _wait_line(proc, marker, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        r, _, _ = select.select([proc.stdout], [], [], 1.0)
        if r:
            line = proc.stdout.readline()
            if marker in line:
                return line
            if not line and proc.poll() is not None:
                break
    raise RuntimeError(f"{proc.args[1]} did not print {marker!r}: {proc.stderr.read()}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--duration", type=float, default=10.0, help="loop time [s]")
    ap.add_argument("--rate", type=float, default=1000.0, help="loop rate [Hz]")
    ap.add_argument("--model", default="coman_skywalker", choices=["coman_skywalker", "coman_groundwalker"])
    ap.add_argument("--out", default="runs/bench_runtime", help="the runtime's run folder")
    a = ap.parse_args(argv)
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    robot = subprocess.Popen([sys.executable, str(ROOT / "tools" / "sim_robot.py"), "--port", "0",
                              "--model", a.model, "--duration", str(a.duration + 30.0)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        port = int(_wait_line(robot, "listening on", 900).rsplit(":", 1)[1])
        rt = subprocess.Popen([sys.executable, "-m", "controller.runtime", "--udp", f"127.0.0.1:{port}",
                               "--rate", str(a.rate), "--duration", str(a.duration), "--enable-at", "0",
                               "--log", a.out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env, cwd=str(ROOT))
        out, err = rt.communicate(timeout=a.duration + 600)
        if rt.returncode != 0:
            raise SystemExit(f"runtime failed: {err}")
    finally:
        if robot.poll() is None:
            robot.terminate()
            robot.wait(30)
    s = json.loads((Path(a.out) / "summary.json").read_text())
    log = load_run(a.out)
    work = log["work_us"]
    p, j = s["timing"]["period_us"], s["timing"]["jitter_us"]
    n_nominal = int(round(a.duration * a.rate))
    print(f"runtime at {a.rate:g} Hz for {a.duration:g} s against the simulated {a.model} (real time)")
    print("| periods run | skipped | deadline misses | period p50 / p99 / max [us] | "
          "jitter p50 / p99 / max [us] | work p50 / p99 [us] | rejected packets |")
    print("|---:|---:|---:|---|---|---|---:|")
    print(f"| {s['periods']} / {n_nominal} | {s['skipped_periods']} | {s['deadline_misses']} | "
          f"{p['p50']:.0f} / {p['p99']:.0f} / {p['max']:.0f} | {j['p50']:.0f} / {j['p99']:.0f} / {j['max']:.0f} | "
          f"{np.percentile(work, 50):.0f} / {np.percentile(work, 99):.0f} | "
          f"{sum(s['io']['rejected'].values())} |")
    print(f"stop: {s['stop_reason']}; fault: {s['fault']}; log: {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
