"""Run records: a run is a folder with data.npz (time series) and meta.json.

data.npz holds t, q, qd, qdd, Qq, Qc and ux, plus any named channels the hooks
recorded (e.g. grf, joint_torque, muscle_force). meta.json holds the model name and
description hash, parameters, options, stop reason, package version and git revision.
Plot and animation tools read runs; they never re-simulate.
"""
from __future__ import annotations

import json
import functools
import platform
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

BASE = ("t", "q", "qd", "qdd", "Qq", "Qc", "ux")


def split_channels(block: np.ndarray, widths: dict) -> dict:
    """Columns of the recorded channel block, by name ({name: width})."""
    out, col = {}, 0
    for name, width in widths.items():
        arr = block[:, col:col + width]
        out[name] = arr[:, 0].copy() if width == 1 else arr.copy()
        col += width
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
        np.savez_compressed(folder / "data.npz", **arrays)
        (folder / "meta.json").write_text(json.dumps(self.meta, indent=1, default=_json_default) + "\n")
        return folder


def _json_default(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    return str(x)


def load_run(folder) -> Run:
    folder = Path(folder)
    if not (folder / "data.npz").exists():
        raise FileNotFoundError(f"{folder} is not a run folder (no data.npz)")
    with np.load(folder / "data.npz") as z:
        arrays = {k: z[k] for k in z.files}
    meta = json.loads((folder / "meta.json").read_text()) if (folder / "meta.json").exists() else {}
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
