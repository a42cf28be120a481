"""Serve the simulated CoMan over UDP on 127.0.0.1 (for python -m controller.runtime).

    python tools/sim_robot.py --port P [--model coman_skywalker|coman_groundwalker] [--lockstep]

Sensor packets out, torque references in (wire format: controller.runtime.protocol),
applied through the SEA torque loops of the simulated plant (coman_model.sim_robot).
Real-time mode paces the simulation to the wall clock; --lockstep advances one
controller period per command received (then a run through the runtime gives the same
torque references as the in-process simulation). Prints "listening on HOST:PORT" once
bound (--port 0: an ephemeral port). Stops on --duration (robot time), SIGINT/SIGTERM or
a fall.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from coman_model.sim_robot import MODELS, SimRobot, serve  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--port", type=int, required=True, help="UDP port on 127.0.0.1 (0: ephemeral)")
    ap.add_argument("--model", choices=MODELS, default="coman_skywalker",
                    help="coman_skywalker: hanging from its neck ropes; coman_groundwalker: standing")
    ap.add_argument("--lockstep", action="store_true", help="one controller period per command received")
    ap.add_argument("--duration", type=float, default=None, help="stop after S s of robot time")
    ap.add_argument("--dt", type=float, default=5e-4, help="RK4 step [s]")
    ap.add_argument("--command-timeout", type=float, default=0.05,
                    help="real time: zero torque references when no command came for this long [s]")
    a = ap.parse_args(argv)
    if not 0 <= a.port <= 65535:
        ap.error(f"--port {a.port} outside 0..65535")
    robot = SimRobot(a.model, dt=a.dt)
    stop = {"why": None}

    def handler(sig, frame):
        stop["why"] = signal.Signals(sig).name

    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)
    out = serve(robot, a.port, a.lockstep, duration=a.duration, command_timeout=a.command_timeout,
                stop=lambda: stop["why"] is not None,
                on_ready=lambda addr: print(f"listening on {addr[0]}:{addr[1]}", flush=True))
    out["stop"] = stop["why"] or ("robot stopped" if out["stopped"] else "duration reached")
    print(json.dumps(out), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
