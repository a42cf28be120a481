"""Run the Hill-Geyer controller against a robot over UDP.

    python -m controller.runtime --udp HOST:PORT [--bind HOST:PORT] [--rate 1000]
        [--duration S] [--params FILE] [--torque-limit NM] [--enable-at S] --log DIR

``--udp`` is the robot's address, ``--bind`` the runtime's own (default: an ephemeral
port on the robot's interface, printed at start). Writes the run folder DIR (data.npz,
meta.json, summary.json) when the loop ends: duration reached, SIGINT or SIGTERM, a
silent lock-step robot. Exit status 0 on a clean stop (a latched watchdog or joint
limit is reported in the summary and on stdout, not an error), 2 on bad arguments.
"""
from __future__ import annotations

import argparse
import json
import sys

from .. import params as _params
from ..params import ControllerConfig, build_params, default_reflex_params, load_reflex_params
from .loop import Runtime, RuntimeConfig
from .robot_io import UdpRobotIO, parse_address
from .runlog import RunLog


def build_parser():
    d = RuntimeConfig()
    ap = argparse.ArgumentParser(prog="python -m controller.runtime",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--udp", required=True, metavar="HOST:PORT", help="the robot's address")
    ap.add_argument("--bind", default=None, metavar="HOST:PORT",
                    help="the runtime's address (default: ephemeral port on the robot's interface)")
    ap.add_argument("--rate", type=float, default=d.rate, help="loop rate [Hz] (controller period 1/rate)")
    ap.add_argument("--duration", type=float, default=None, help="stop after S s (default: run until SIGINT/SIGTERM)")
    ap.add_argument("--params", default=None, metavar="FILE",
                    help="JSON of the 27 reflex parameters (default: report Table 5.2)")
    ap.add_argument("--torque-limit", type=float, default=d.torque_limit, help="clamp |tau_ref| [N m]")
    ap.add_argument("--enable-at", type=float, default=d.enable_at,
                    help="reflex rules on this many s after the controller start (0: from the start)")
    ap.add_argument("--converge-tol", type=float, default=d.converge_tol,
                    help="torques on once max |dl_CE/dt|/l_opt < this [1/s] (inf: at once)")
    ap.add_argument("--converge-hold", type=float, default=d.converge_hold, help="... for this long [s]")
    ap.add_argument("--calibrate", type=float, default=d.calibrate,
                    help="average the foot force sensors this long [s] before the start (robot hanging) and use them as offsets")
    ap.add_argument("--grf-offset", type=float, nargs=2, default=list(d.grf_offset), metavar=("R", "L"),
                    help="foot force sensor offsets [N]")
    ap.add_argument("--watchdog", type=float, default=d.watchdog, help="max sensor age [s]")
    ap.add_argument("--stale", type=float, default=d.stale, help="reject packets delayed more than this [s]")
    ap.add_argument("--qd-max", type=float, default=d.qd_max, help="joint rate limit [rad/s]")
    ap.add_argument("--seed", type=int, default=d.seed, help="controller noise seed")
    ap.add_argument("--no-noise", action="store_true", help="stimulation noise off")
    ap.add_argument("--lockstep", action="store_true",
                    help="one period per fresh sensor packet (tools/sim_robot.py --lockstep)")
    ap.add_argument("--log", required=True, metavar="DIR", help="run folder to write")
    return ap


def main(argv=None):
    ap = build_parser()
    a = ap.parse_args(argv)
    try:
        robot = parse_address(a.udp)
        bind = parse_address(a.bind) if a.bind else None
        reflex = load_reflex_params(a.params) if a.params else default_reflex_params()
        ccfg = ControllerConfig(dt=1.0 / a.rate, noise_amp=0.0 if a.no_noise else ControllerConfig.noise_amp)
        params = build_params(reflex, ccfg)
        cfg = RuntimeConfig(rate=a.rate, duration=a.duration, torque_limit=a.torque_limit,
                            enable_at=a.enable_at, converge_tol=a.converge_tol,
                            converge_hold=a.converge_hold, calibrate=a.calibrate,
                            grf_offset=tuple(a.grf_offset), watchdog=a.watchdog, stale=a.stale,
                            qd_max=a.qd_max, seed=a.seed, lockstep=a.lockstep).validate()
    except (ValueError, OSError, _params.ParameterError) as e:
        ap.error(str(e))
    io = UdpRobotIO(robot, bind, stale_s=cfg.stale)
    print(f"[runtime] robot {robot[0]}:{robot[1]}, bound to {io.address[0]}:{io.address[1]}, "
          f"{cfg.rate:g} Hz{' lock-step' if cfg.lockstep else ''}, log {a.log}", flush=True)
    meta = dict(robot_address=list(robot), runtime_address=list(io.address),
                reflex_params=reflex, controller_config=ccfg.to_dict())
    rt = Runtime(io, params, cfg, RunLog(a.log), meta=meta)
    rt.warm_up()  # compile / load the controller before the first period
    _fine_timer_slack()
    try:
        summary = rt.run(install_signals=True)
    finally:
        io.close()
    t = summary["timing"]
    print(f"[runtime] {summary['stop_reason']}: {summary['periods']} periods, "
          f"{summary['controller_steps']} controller steps, deadline misses "
          f"{summary['deadline_misses']}, period p50/p99/max "
          f"{_fmt(t['period_us'])} us, rejected {json.dumps(summary['io']['rejected'])}"
          + (f", FAULT: {summary['fault']}" if summary["fault"] else ""), flush=True)
    return 0


def _fine_timer_slack(ns=1000):
    """Linux: wake from select() within ~1 us of the deadline instead of the default
    50 us timer slack (prctl PR_SET_TIMERSLACK, this process only); elsewhere a no-op."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(29, ns, 0, 0, 0)  # 29 = PR_SET_TIMERSLACK
    except (OSError, AttributeError):
        pass


def _fmt(p):
    return "/".join("-" if p[k] is None else f"{p[k]:.0f}" for k in ("p50", "p99", "max"))


if __name__ == "__main__":
    sys.exit(main())
