"""Run records: a run is a folder with data.npz (time series) and meta.json.

data.npz holds t, q, qd, qdd, Qq, Qc and ux, plus any named channels the hooks
recorded (e.g. grf, joint_torque, muscle_force). meta.json holds the model name and
description hash, parameters, options, stop reason, package version and git revision.
Plot and animation tools read runs; they never re-simulate.

Records are strict JSON (RFC 8259, which has no NaN or infinity): a non-finite float
is written as the string "NaN", "Infinity" or "-Infinity" (Python's float() and
JavaScript's Number() read these back), so jq, browsers and other languages parse
every meta.json and summary.json. :func:`write_json` is the one writer.

A run folder belongs to its run: :func:`start_run` (called by simulate before the
first step) checks that it can be written, removes the files a previous run left
there (RUN_FILES and, if it was a run folder, its *.png) and writes meta.json with stop_reason "running"; the
record and the final meta.json are written on every exit path. A meta.json still
saying "running" is a process that was killed (SIGKILL) or is still running.
"""
from __future__ import annotations

import contextlib
import json
import functools
import math
import os
import platform
import signal
import subprocess
import threading
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numba import njit

BASE = ("t", "q", "qd", "qdd", "Qq", "Qc", "ux")
#: files a run (and the tools writing into its folder) produce; removed by start_run
RUN_FILES = ("data.npz", "meta.json", "summary.json")
RUNNING = "running (or killed)"


class RunFolderError(ValueError):
    """A run folder that cannot be written, or read as a run. Names the folder or file."""


class RunInterrupted(KeyboardInterrupt):
    """SIGTERM during a simulation (raised by :func:`signals_raise`)."""

    def __init__(self, signal_name):
        super().__init__(signal_name)
        self.signal_name = signal_name


def strict(obj):
    """obj with every non-finite float replaced by "NaN", "Infinity" or "-Infinity" and
    numpy values by Python ones, for strict JSON."""
    if isinstance(obj, dict):
        return {str(k): strict(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [strict(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return strict(obj.tolist())
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return "NaN" if math.isnan(obj) else ("Infinity" if obj > 0 else "-Infinity")
    if obj is None or isinstance(obj, (str, int, float, bool)):
        return obj
    return str(obj)


def write_json(path, obj) -> Path:
    """Write obj as strict JSON (see the module docstring), atomically."""
    path = Path(path)
    text = json.dumps(strict(obj), indent=1, allow_nan=False) + "\n"
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return path


def start_run(folder, meta: dict) -> Path:
    """Make `folder` ready for a new run: create it, remove a previous run's files,
    write meta.json (stop_reason "running"). RunFolderError if it cannot be written."""
    folder = Path(folder)
    try:
        if folder.exists() and not folder.is_dir():
            raise RunFolderError(f"out={folder} is a file, not a run folder")
        folder.mkdir(parents=True, exist_ok=True)
        if (folder / "meta.json").exists() or (folder / "data.npz").exists():  # a previous run
            for stale in [folder / name for name in RUN_FILES] + list(folder.glob("*.png")):
                stale.unlink(missing_ok=True)
        write_json(folder / "meta.json", meta)
    except OSError as exc:
        raise RunFolderError(f"out={folder}: cannot write the run folder "
                             f"({type(exc).__name__}: {exc.strerror or exc})") from exc
    return folder


@contextlib.contextmanager
def signals_raise():
    """Within the block, SIGTERM raises RunInterrupted (as SIGINT raises
    KeyboardInterrupt), so the run is written before the process ends. Only in the
    main thread and only if SIGTERM still has its default handler."""
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL:
        yield
        return

    def handler(signum, frame):
        raise RunInterrupted(signal.Signals(signum).name)
    signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


@njit(cache=True)
def _copy_column_groups(block, first, width, offset, dest):
    """dest[offset[c] + r * width[c] + j] = block[r, first[c] + j]: each group c of columns
    of the 2-D block copied into its own C-ordered stretch of dest."""
    for r in range(block.shape[0]):  # the block read once, in memory order
        for c in range(first.shape[0]):
            w = width[c]
            o = offset[c] + r * w
            s = first[c]
            for j in range(w):
                dest[o + j] = block[r, s + j]


def split_channels(block: np.ndarray, widths: dict) -> dict:
    """Columns of the recorded channel block, by name ({name: width}): (n, width) arrays
    (n,) for width 1, each C-contiguous, with the values of ``block[:, col:col + width]``.

    They are stretches of one new buffer, filled by one compiled pass: numpy's copy of each
    narrow column slice of a row-major block iterates row by row (about 10 ms for the
    7,500 records and 159 columns of a 15 s walk, 4 % of a gait evaluation)."""
    n = block.shape[0]
    names = list(widths)
    width = np.array([widths[k] for k in names], dtype=np.int64)
    first = np.concatenate(([0], np.cumsum(width)[:-1])).astype(np.int64)
    offset = first * n
    dest = np.empty(int(width.sum()) * n)
    if n and len(names):
        _copy_column_groups(np.ascontiguousarray(block), first, width, offset, dest)
    out = {}
    for name, w, o in zip(names, width.tolist(), offset.tolist()):
        part = dest[o:o + n * w]
        out[name] = part if w == 1 else part.reshape(n, w)
    return out


@functools.lru_cache(maxsize=None)
def git_revision() -> str | None:
    """HEAD of the source tree (asked once per process: it is recorded in every Run)."""
    try:
        root = Path(__file__).resolve().parent.parent
        rev = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=5)
        return rev.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def describe(info: dict, eq, data) -> dict:
    from . import __version__
    meta = dict(info)
    meta.update(joints=eq.joints, points=eq.points, bodies=eq.bodies,
                params=dict(zip(eq.param_names, map(float, data.params))),
                package_version=__version__, git_revision=git_revision(),
                python=platform.python_version())
    return meta


@dataclass
class Run:
    """The record of one simulation. Arrays have one row per saved step."""
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    Qq: np.ndarray
    Qc: np.ndarray
    ux: np.ndarray
    channels: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    def __getitem__(self, name):
        if name in BASE:
            return getattr(self, name)
        if name in self.channels:
            return self.channels[name]
        raise KeyError(f"run has no channel '{name}' (has {', '.join(list(BASE) + list(self.channels))})")

    def joint(self, name, what="q"):
        """Time series of one coordinate by joint name."""
        return getattr(self, what)[:, self.meta["joints"].index(name)]

    @property
    def stop_reason(self):
        return self.meta.get("stop_reason")

    def save(self, folder):
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        arrays = {k: getattr(self, k) for k in BASE}
        clash = set(arrays) & set(self.channels)
        if clash:
            raise ValueError(f"channel names clash with base arrays: {clash}")
        arrays.update(self.channels)
        tmp = folder / f".data.{os.getpid()}.npz"
        np.savez_compressed(tmp, **arrays)
        os.replace(tmp, folder / "data.npz")  # a reader never sees half a file
        write_json(folder / "meta.json", self.meta)
        return folder


def load_run(folder) -> Run:
    """Read a run folder. RunFolderError names the missing, truncated or malformed file."""
    folder = Path(folder)
    if not folder.is_dir():
        raise RunFolderError(f"{folder} is not a folder")
    data, meta_path = folder / "data.npz", folder / "meta.json"
    if not data.exists():
        raise RunFolderError(f"{folder} is not a run folder: no data.npz"
                             + (" (meta.json says the run is still running or was killed)"
                                if meta_path.exists() and RUNNING in meta_path.read_text() else ""))
    try:
        with np.load(data) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise RunFolderError(f"{data} is truncated or not an npz file ({exc})") from exc
    missing = [k for k in BASE if k not in arrays]
    if missing:
        raise RunFolderError(f"{data} has no {', '.join(missing)}: not a run record")
    if not meta_path.exists():
        raise RunFolderError(f"{folder} has no meta.json (the run's description)")
    try:
        meta = json.loads(meta_path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise RunFolderError(f"{meta_path} is not valid JSON ({exc})") from exc
    if not isinstance(meta, dict):
        raise RunFolderError(f"{meta_path} must hold a JSON object")
    base = {k: arrays.pop(k) for k in BASE}
    return Run(**base, channels=arrays, meta=meta)


def save_state(path, data, user=None):
    """Save one instant (t, q, qd, ux, optional user array) to restart from it."""
    np.savez(path, t=data.t, t_origin=data.t_origin, step=data.step, q=data.q, qd=data.qd, ux=data.ux,
             user=np.zeros(0) if user is None else user, model=data.eq.name,
             description_hash=data.eq.meta["description_hash"])


def load_state(path, data, user=None):
    """Restore an instant saved by save_state into data (and user, in place)."""
    with np.load(path) as z:
        if str(z["description_hash"]) != data.eq.meta["description_hash"]:
            raise ValueError(f"{path} was saved from model '{z['model']}' with another description")
        data.t = float(z["t"])
        data.t_origin, data.step = float(z["t_origin"]), int(z["step"])
        data.q[:], data.qd[:] = z["q"], z["qd"]
        data.ux = z["ux"].copy()
        if user is not None:
            user[:] = z["user"]
    return data


def state_at(run: Run, data, k: int):
    """Put saved record row k (t, q, qd, ux) into data, to continue from that instant."""
    data.t = float(run.t[k])
    data.t_origin = float(run.meta.get("t_origin", run.t[0]))
    data.step = int(round((data.t - data.t_origin) / run.meta["dt"])) if "dt" in run.meta else 0
    data.q[:], data.qd[:] = run.q[k], run.qd[k]
    data.ux = run.ux[k].copy()
    return data
