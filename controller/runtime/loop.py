"""The fixed-rate robot loop around ``hg_main.step`` (the report's ``CoMan_compute``,
appendix A: on the robot only this interface changes; HG_main runs unchanged).

One period (default 1 ms, :class:`RuntimeConfig`):

1. take the newest sensor packet (:class:`~controller.runtime.robot_io.RobotIO`);
2. safety: watchdog (no fresh sensor packet for ``watchdog`` s: torque references zero,
   latched, the reason logged), joint angle and rate limits and a robot that reports
   it stopped (SF_STOPPED) leave torque mode (latched);
3. ``controller.io.sensors_to_inputs`` (the same mapping the simulation interface uses),
   ``hg_main.step``, ``io.outputs_to_robot``;
4. the start sequence of the report's walk-initiation test (s.7.2.1, s.3.1.1):
   ``calibrate`` s of foot-force offset averaging (robot hanging, torques off), then the
   controller starts with the muscles at the minimal stimulation 0.01 (reflex rules off,
   s.7.1.1) and no torque sent until the CE lengths have converged (s.3.1.1: "it is
   non-sense to apply the torque references computed from this model before the muscle
   lengths converge"; converged = max |dl_CE/dt| / l_opt below ``converge_tol`` for
   ``converge_hold`` s); then the torque references are sent; at ``enable_at`` s after
   the controller start (never before the torques) the reflex rules take over;
5. torque references clamped to +/- ``torque_limit`` N m and sent;
6. one log row; period and jitter statistics, deadline misses.

Timing: a period k is due at T_k = T_0 + k P; the loop sleeps in ``select`` on the
socket until T_k (waking for incoming packets). A deadline miss is a command sent after
T_k + P; if the loop wakes more than a whole period late it skips the missed periods
(counted) instead of running them back to back. ``lockstep=True`` (for the simulated
robot's lock-step mode) steps once per fresh sensor packet instead of the wall clock.
"""
from __future__ import annotations

import gc
import math
import signal
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from .. import hg_main
from ..io import (N_IN, N_OUT, N_SEN, ROBOT_JOINTS, SEN_GRF, SEN_Q, SEN_QD, outputs_to_robot,
                  sensors_to_inputs)
from ..muscles import ACT_MIN
from ..params import MD_LOPT, N_MD, N_MUSCLES, N_MUSCLES_LEG, P_DT, P_MUSCLE
from . import protocol as pr
from .runlog import RunLog

#: CoMan sagittal joint position limits [rad], robot convention, ROBOT_JOINTS order:
#: the URDF <limit lower/upper> of the IIT CoMan model (hip -110..45 deg, knee -10..110,
#: ankle -70..70).
URDF_Q_MIN = (-1.9199, -0.1745, -1.2217, -1.9199, -0.1745, -1.2217)
URDF_Q_MAX = (0.7854, 1.9199, 1.2217, 0.7854, 1.9199, 1.2217)

# phases of the start sequence (logged as numbers)
WAIT, CALIBRATE, CONVERGE, TORQUE, REFLEX = range(5)
PHASE_NAMES = ("wait", "calibrate", "converge", "torque", "reflex")


@dataclass
class RuntimeConfig:
    """Settings of the robot loop. Times in s, torques in N m, angles in rad."""
    rate: float = 1000.0            # loop rate [Hz]; must match the controller period
    duration: float | None = None   # stop after this many s of loop time (None: signal)
    torque_limit: float = 20.0      # |tau_ref| clamp [N m] (report: far below 50 on the robot)
    enable_at: float = 5.0          # reflex rules on, s after the controller start (report 25 s)
    # l_CE converged: max |dl_CE/dt| / l_opt below converge_tol [1/s] for converge_hold s
    # (converge_tol = inf: no wait). At rest the 5 % stimulation noise (report s.3.1.2)
    # alone moves l_CE by up to 0.03 l_opt/s after each 0.1 s noise change (measured with
    # the Table 5.2 set); a start far from equilibrium moves it by ~1 l_opt/s.
    converge_tol: float = 0.05
    converge_hold: float = 0.2
    calibrate: float = 0.0          # foot-force offset averaging before the start [s]
    grf_offset: tuple = (0.0, 0.0)  # foot force sensor offsets [N] (added to a calibration)
    watchdog: float = 0.010         # max age of the newest sensor packet [s]
    stale: float = 0.020            # packets delayed more than this are rejected [s]
    q_min: tuple = URDF_Q_MIN       # joint angle limits (outside: leave torque mode)
    q_max: tuple = URDF_Q_MAX
    qd_max: float = 12.0            # joint rate limit [rad/s] [EST: swing knee ~8 rad/s]
    seed: int = 0                   # controller noise seed
    lockstep: bool = False          # one period per fresh sensor packet (simulated robot)
    resend_after: float = 0.020     # lock-step: resend the last command after this wait [s]
    # Python's cyclic garbage collector paused for the loop (collected and frozen just
    # before): a full collection holds the interpreter for as long as it walks the heap,
    # 24 ms for 200,000 container objects and 126 ms for 1,000,000 (measured on this
    # project's 2-core machine), more than the 10 ms watchdog. The loop's own objects
    # are freed by reference counting; collection resumes when the run ends.
    pause_gc: bool = True

    def validate(self):
        errors = []
        if not (self.rate > 0 and math.isfinite(self.rate)):
            errors.append(f"rate={self.rate} must be a positive number [Hz]")
        if self.duration is not None and not self.duration > 0:
            errors.append(f"duration={self.duration} must be > 0 s")
        if not self.torque_limit > 0:
            errors.append(f"torque_limit={self.torque_limit} must be > 0 N m")
        for name in ("watchdog", "stale", "calibrate", "converge_hold", "resend_after"):
            if not getattr(self, name) >= 0:
                errors.append(f"{name}={getattr(self, name)} must be >= 0 s")
        if len(self.q_min) != 6 or len(self.q_max) != 6:
            errors.append("q_min and q_max need six values (ROBOT_JOINTS order)")
        elif any(lo >= hi for lo, hi in zip(self.q_min, self.q_max)):
            errors.append("q_min must be below q_max for every joint")
        if errors:
            raise ValueError("runtime config: " + "; ".join(errors))
        return self


def _percentiles_us(x_ns: np.ndarray) -> dict:
    if x_ns.size == 0:
        return dict(p50=None, p99=None, max=None, n=0)
    us = x_ns / 1e3
    return dict(p50=float(np.percentile(us, 50)), p99=float(np.percentile(us, 99)),
                max=float(us.max()), n=int(us.size))


@dataclass
class Stats:
    periods: int = 0                # controller periods run (loop ticks)
    steps: int = 0                  # hg_main.step calls
    deadline_misses: int = 0
    skipped_periods: int = 0
    reused_sensors: int = 0         # ticks without a fresh sensor packet
    resends: int = 0                # lock-step command resends
    events: list = field(default_factory=list)


class Runtime:
    """The robot loop. ``Runtime(io, params, config, log).run()``; ``stop(reason)`` from
    a signal handler or another thread ends it after the current period."""

    def __init__(self, io, params: np.ndarray, config: RuntimeConfig | None = None,
                 log: RunLog | None = None, meta: dict | None = None):
        self.io = io
        self.cfg = (config or RuntimeConfig()).validate()
        self.params = np.asarray(params, dtype=np.float64)
        dt = self.params[P_DT]
        if abs(dt * self.cfg.rate - 1.0) > 1e-9:
            raise ValueError(f"controller period {dt} s does not match rate {self.cfg.rate} Hz")
        self.dt = float(dt)
        self.period_ns = int(round(1e9 / self.cfg.rate))
        self.log = log
        self.meta = dict(meta or {})
        self.state = np.zeros(hg_main.N_STATE)
        self.inputs = np.zeros(N_IN)
        self.out = np.zeros(N_OUT)
        self.tau_raw = np.zeros(6)
        self.tau_cmd = np.zeros(6)
        self.zero6 = np.zeros(6)
        self.l_prev = np.zeros(N_MUSCLES)
        self.sensors = np.zeros(N_SEN)
        self.grf_offset = np.array(self.cfg.grf_offset, dtype=np.float64)
        self.q_min = np.array(self.cfg.q_min, dtype=np.float64)
        self.q_max = np.array(self.cfg.q_max, dtype=np.float64)
        self.inv_lopt = np.array([1.0 / self.params[P_MUSCLE + N_MD * (i % N_MUSCLES_LEG) + MD_LOPT]
                                  for i in range(N_MUSCLES)])
        self.open_stim = np.full(N_MUSCLES, ACT_MIN)
        self.stats = Stats()
        self.phase = WAIT
        self.torque_on = False
        self.open_loop = False
        self.fault = None            # reason string once latched
        self.watchdog_tripped = False
        self.stop_reason = None
        self._conv_periods = 0
        self.l_ce_rate = math.nan       # max |dl_CE/dt| / l_opt of the last period [1/s]
        self._calib_sum = np.zeros(2)
        self._calib_n = 0
        self._phase_k0 = 0
        self._ctrl_k0 = 0
        self._last_pkt = None
        self._last_recv_ns = None
        self._used_seq = None
        self._t0_ns = None
        self.tick_ns = []            # actual start of every tick (monotonic ns)
        self.nominal_ns = []

    def warm_up(self):
        """Call every compiled function once on scratch arrays (numba compiles or loads
        its cache here, not in the first period)."""
        state, inputs, out = np.zeros(hg_main.N_STATE), np.zeros(N_IN), np.zeros(N_OUT)
        sensors_to_inputs(0.0, np.zeros(N_SEN), np.zeros(2), inputs)
        hg_main.reset(inputs, state, self.params, 0)
        hg_main.set_open_loop(state, self.open_stim)
        hg_main.set_reflexes(state)
        hg_main.step(inputs, state, self.params, out)
        outputs_to_robot(out, np.zeros(6))

    # -- control -----------------------------------------------------------------------
    def stop(self, reason: str):
        if self.stop_reason is None:
            self.stop_reason = reason

    def _event(self, k, what, **info):
        self.stats.events.append(dict(period=k, t=k * self.dt, what=what, **info))

    def _trip(self, k, kind, reason):
        if self.fault is None:
            self.fault = reason
            if kind == "watchdog":
                self.watchdog_tripped = True
            self._event(k, kind, reason=reason)
            print(f"[runtime] t={k * self.dt:.3f} s: {reason}; torque references zero", flush=True)

    # -- one period ----------------------------------------------------------------------
    def _period(self, k, now_ns, pkt):
        cfg = self.cfg
        fresh = pkt is not None and (self._used_seq is None or pr.seq_newer(pkt.seq, self._used_seq))
        if fresh:
            self._last_pkt = pkt
            self._last_recv_ns = now_ns
            self._used_seq = pkt.seq
        elif self._last_pkt is not None:
            self.stats.reused_sensors += 1
        p = self._last_pkt
        if p is not None and self.fault is None and not cfg.lockstep:
            age = (now_ns - self._last_recv_ns) / 1e9
            if age > cfg.watchdog:
                self._trip(k, "watchdog", f"watchdog: no sensor packet for {age * 1e3:.1f} ms "
                           f"(limit {cfg.watchdog * 1e3:.1f} ms)")
        torque_flag = False
        stepped = False
        if self.fault is not None:
            torque_flag = self.watchdog_tripped     # zero references, still in torque mode
        elif p is None:
            pass
        else:
            self.sensors[:] = p.values
            if self.phase == WAIT:
                self.phase = CALIBRATE if cfg.calibrate > 0 else CONVERGE
                self._phase_k0 = k
                self._event(k, "first_sensors", robot_t=p.robot_t)
            if self.phase == CALIBRATE:
                if fresh:
                    self._calib_sum += p.values[SEN_GRF:SEN_GRF + 2]
                    self._calib_n += 1
                if (k - self._phase_k0 + 1) * self.dt >= cfg.calibrate and self._calib_n:
                    self.grf_offset += self._calib_sum / self._calib_n
                    self.phase = CONVERGE
                    self._event(k, "calibrated", grf_offset=self.grf_offset.tolist())
                return self._send(p, False)
            bad = self._limits(p.values)
            if bad is not None:
                self._trip(k, "joint_limit", bad)
                return self._send(p, False)
            if p.flags & pr.SF_STOPPED:
                self._trip(k, "robot_stopped", "the robot reports it stopped (fall or failure); "
                           "leaving torque mode")
                return self._send(p, False)
            sensors_to_inputs(p.robot_t, self.sensors, self.grf_offset, self.inputs)
            if self.stats.steps == 0:
                hg_main.reset(self.inputs, self.state, self.params, cfg.seed)
                self._ctrl_k0 = k
                if cfg.enable_at > 0:
                    hg_main.set_open_loop(self.state, self.open_stim)
                    self.open_loop = True
                self._event(k, "controller_start", open_loop=self.open_loop)
            t_ctrl = (k - self._ctrl_k0) * self.dt
            if self.open_loop and self.torque_on and t_ctrl >= cfg.enable_at - 1e-12:
                hg_main.set_reflexes(self.state)
                self.open_loop = False
                self.phase = REFLEX
                self._event(k, "reflexes_on")
            self.l_prev[:] = self.state[hg_main.S_L_CE:hg_main.S_L_CE + N_MUSCLES]
            hg_main.step(self.inputs, self.state, self.params, self.out)
            stepped = True
            self.stats.steps += 1
            outputs_to_robot(self.out, self.tau_raw)
            dl = np.abs(self.state[hg_main.S_L_CE:hg_main.S_L_CE + N_MUSCLES] - self.l_prev)
            rate = self.l_ce_rate = float((dl * self.inv_lopt).max()) / self.dt
            if not self.torque_on:
                self._conv_periods = self._conv_periods + 1 if rate < cfg.converge_tol else 0
                if self._conv_periods and (math.isinf(cfg.converge_tol)
                                           or self._conv_periods * self.dt >= cfg.converge_hold - 1e-12):
                    self.torque_on = True
                    self.phase = TORQUE if self.open_loop else REFLEX
                    self._event(k, "torques_on", l_ce_rate=rate)
            torque_flag = self.torque_on
        if stepped and self.torque_on and self.fault is None:
            np.clip(self.tau_raw, -cfg.torque_limit, cfg.torque_limit, out=self.tau_cmd)
        else:
            self.tau_cmd[:] = 0.0
        return self._send(p, torque_flag)

    def _send(self, p, torque_flag):
        if not torque_flag:
            self.tau_cmd[:] = 0.0
        if p is None:
            self.io.write(self.zero6, False, pr.NO_ACK, 0.0)
        else:
            self.io.write(self.tau_cmd if torque_flag else self.zero6, torque_flag, p.seq, p.robot_t)
        return torque_flag

    def _limits(self, s):
        q = s[SEN_Q:SEN_Q + 6]
        qd = s[SEN_QD:SEN_QD + 6]
        for j in range(6):
            if not self.q_min[j] <= q[j] <= self.q_max[j]:
                return (f"joint limit: {ROBOT_JOINTS[j]} angle {q[j]:.4f} rad outside "
                        f"[{self.q_min[j]:.4f}, {self.q_max[j]:.4f}]; leaving torque mode")
            if abs(qd[j]) > self.cfg.qd_max:
                return (f"joint rate limit: {ROBOT_JOINTS[j]} rate {qd[j]:.3f} rad/s beyond "
                        f"{self.cfg.qd_max} rad/s; leaving torque mode")
        return None

    # -- the loop ------------------------------------------------------------------------
    def run(self, install_signals: bool = False) -> dict:
        """Run until duration, stop() or a signal (install_signals: SIGINT/SIGTERM end
        the loop cleanly). The log is written in every case; returns the summary."""
        old = {}
        if install_signals:
            for sig in (signal.SIGINT, signal.SIGTERM):
                old[sig] = signal.signal(sig, lambda s, f: self.stop(signal.Signals(s).name))
        gc_was_enabled = gc.isenabled()
        if self.cfg.pause_gc:
            gc.collect()
            gc.freeze()
            gc.disable()
        try:
            self._loop()
        finally:
            if self.cfg.pause_gc:
                gc.unfreeze()
                if gc_was_enabled:
                    gc.enable()
            for sig, h in old.items():
                signal.signal(sig, h)
            summary = self.summary()
            if self.log is not None:
                self.log.write(self.run_meta(), summary)
        return summary

    def _loop(self):
        cfg = self.cfg
        P = self.period_ns
        n_max = None if cfg.duration is None else int(round(cfg.duration * cfg.rate))
        t0 = time.monotonic_ns()
        self._t0_ns = t0
        k = 0
        wall_limit = None if n_max is None else t0 + int(max(10.0, 20 * cfg.duration) * 1e9)
        while self.stop_reason is None:
            if n_max is not None and k >= n_max:
                self.stop("duration reached")
                break
            if cfg.lockstep:
                pkt, now = self._wait_fresh(k)
                if pkt is None:
                    if self.stop_reason is None:
                        self.stop("lock-step: robot silent")
                    break
                nominal = now
            else:
                nominal = t0 + k * P
                pkt = None
                now = time.monotonic_ns()
                while now < nominal:
                    got = self.io.read((nominal - now) / 1e9)
                    if got is not None:
                        pkt = got
                    now = time.monotonic_ns()
                got = self.io.read(0.0)
                if got is not None:
                    pkt = got
                due = nominal
                if now - nominal > P:   # woke more than a period late: skip periods
                    skip = int((now - nominal) // P)
                    if n_max is not None:   # periods past the duration are not run
                        skip = min(skip, n_max - k)
                    self.stats.skipped_periods += skip
                    k += skip
                    nominal = t0 + k * P
                    if n_max is not None and k >= n_max:
                        self.stop("duration reached")
                        break
            self.tick_ns.append(now)
            self.nominal_ns.append(nominal if cfg.lockstep else due)   # jitter: vs the due time
            self._period(k, now, pkt)
            done = time.monotonic_ns()
            if not cfg.lockstep and done > nominal + P:
                self.stats.deadline_misses += 1
            if self.log is not None:
                self.log.row(self, k, now - t0, done - now)
            self.stats.periods += 1
            k += 1
            if wall_limit is not None and done > wall_limit:
                self.stop("wall-clock limit (robot too slow for lock-step)")

    def _wait_fresh(self, k):
        """Lock-step: the next fresh sensor packet (resending the last command while
        waiting, a lost datagram must not stall the pair); None when the robot stays
        silent for the watchdog limit (at least 1 s)."""
        limit = max(self.cfg.watchdog, 1.0)
        start = time.monotonic_ns()
        last_send = start
        if self._last_pkt is None:
            self.io.write(self.zero6, False, pr.NO_ACK, 0.0)
        while self.stop_reason is None:
            pkt = self.io.read(min(self.cfg.resend_after, 0.05))
            now = time.monotonic_ns()
            if pkt is not None and (self._used_seq is None or pr.seq_newer(pkt.seq, self._used_seq)):
                return pkt, now
            if now - start > limit * 1e9:
                self._trip(k, "watchdog", f"watchdog: lock-step robot silent for {limit:.1f} s")
                return None, now
            if now - last_send > self.cfg.resend_after * 1e9:
                self._resend()
                last_send = now
        return None, time.monotonic_ns()

    def _resend(self):
        self.stats.resends += 1
        p = self._last_pkt
        if p is None:
            self.io.write(self.zero6, False, pr.NO_ACK, 0.0)
        else:
            on = self.torque_on and self.fault is None
            self.io.write(self.tau_cmd if on else self.zero6, on, p.seq, p.robot_t)

    # -- results -------------------------------------------------------------------------
    def timing(self) -> dict:
        tick = np.array(self.tick_ns, dtype=np.int64)
        nominal = np.array(self.nominal_ns, dtype=np.int64)
        periods = np.diff(tick)
        jitter = np.abs(tick - nominal) if not self.cfg.lockstep else np.zeros(0, np.int64)
        return dict(period_us=_percentiles_us(periods), jitter_us=_percentiles_us(jitter),
                    nominal_period_us=self.period_ns / 1e3)

    def summary(self) -> dict:
        s = self.stats
        return dict(stop_reason=self.stop_reason, periods=s.periods, controller_steps=s.steps,
                    deadline_misses=s.deadline_misses, skipped_periods=s.skipped_periods,
                    reused_sensors=s.reused_sensors, lockstep_resends=s.resends,
                    fault=self.fault, watchdog_tripped=self.watchdog_tripped,
                    torques_enabled=self.torque_on, final_phase=PHASE_NAMES[self.phase],
                    grf_offset=self.grf_offset.tolist(), io=self.io.counters(),
                    timing=self.timing(), events=s.events)

    def run_meta(self) -> dict:
        meta = dict(self.meta)
        meta.update(runtime_config=asdict(self.cfg), dt=self.dt,
                    controller_period=self.dt, stop_reason=self.stop_reason)
        return meta
