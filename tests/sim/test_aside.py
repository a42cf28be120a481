"""mbs.aside: a second process compiles a loop's hooks into numba's cache, for exactly the
types and cache keys the loop then loads them with; a nested cache miss waits for a
compile under way in another process."""
import fcntl
import os
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from mbs import aside, cache

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent

SCRIPT = textwrap.dedent("""
    import os, pickle, subprocess, sys
    import numpy as np
    sys.path.insert(0, {here!r})
    import mbs
    from mbs import aside
    from mbs.data import MbsData
    from mbs.dirdyn import loop_module, loop_structure, simulate
    from mbs.workspace import make_workspace
    import sim_models as sm

    from mbs.hooks import Hooks
    eq = mbs.load(sm.double_pendulum(), folder={models!r})
    data = MbsData(eq)
    data.q[:] = [0.3, -0.2]
    hooks = Hooks(joint_forces=sm.joint_forces, stop=sm.stop, controller=sm.controller,
                  record=sm.record, channels=sm.CHANNELS, user=sm.user(K=2.0, D=0.1),
                  controller_period=0.01)
    w = make_workspace(data, hooks)
    loop = loop_module(eq, hooks, loop_structure(w))
    todo = aside.jobs(loop, w, np.zeros((3, sum(hooks.channels.values()))))
    print("jobs", " ".join(name for _, name, _ in todo))
    job_file = {job_file!r}
    with open(job_file, "wb") as f:  # a job the helper cannot import is skipped
        pickle.dump({{"path": sys.path, "jobs": [("no_such_module", "f", todo[0][2])] + todo}}, f)
    subprocess.run([sys.executable, "-m", "mbs.aside", job_file], check=True)
    print("saved", all(getattr(sys.modules[m], n)._cache.has_entry(sig, getattr(sys.modules[m], n).targetctx)
                       for m, n, sig in todo))
    run = simulate(data, hooks, t_end=0.05, dt=1e-3)
    for m, name, sig in todo:
        d = getattr(sys.modules[m], name)
        print("hook", name, sum(d.stats.cache_hits.values()), sum(d.stats.cache_misses.values()))
    print("left", aside.jobs(loop, w, np.zeros((3, sum(hooks.channels.values())))))
""")


def test_helper_compiles_what_the_loop_loads(tmp_path):
    """In a fresh cache: the hooks the loop lacks go to the helper, in the reverse of the
    loop's typing order; after it ran, every one is in the cache, and the loop compiled
    next loads each (a cache hit, no compile): the helper's signatures and cache keys
    are the loop's own."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"),
               MBS_CACHE_DIR=str(tmp_path / "mbs"), MBS_COMPILE_ASIDE="0",
               PYTHONPATH=os.pathsep.join([str(ROOT), str(HERE)]))
    script = SCRIPT.format(here=str(HERE), models=str(tmp_path / "models"),
                           job_file=str(tmp_path / "jobs.pkl"))
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    lines = r.stdout.splitlines()
    jobs = next(line for line in lines if line.startswith("jobs")).split()[1:]
    # the hooks of the set (not mbs.hooks' do-nothing defaults), controller first
    assert jobs == ["controller", "stop", "record", "joint_forces"]
    assert "saved True" in lines
    hits = {line.split()[1]: tuple(map(int, line.split()[2:])) for line in lines
            if line.startswith("hook")}
    assert hits == {name: (1, 0) for name in jobs}
    assert "left []" in lines  # nothing more to compile aside: no helper next time


def test_nested_miss_waits_for_a_lock_held_elsewhere(tmp_path):
    """_wait_if_locked returns False at once for a free (or absent) lock, and waits for
    a held one until it is let go (a second descriptor's flock conflicts with the first
    one's, as another process's would)."""
    path = str(tmp_path / "f.nbi.lock")
    assert cache._wait_if_locked(path) is False  # no lock file: nobody compiles it
    fd = os.open(path, os.O_CREAT | os.O_RDWR)
    assert cache._wait_if_locked(path) is False  # exists, not held
    fcntl.flock(fd, fcntl.LOCK_EX)
    threading.Timer(0.3, os.close, [fd]).start()
    t0 = time.monotonic()
    assert cache._wait_if_locked(path) is True
    assert time.monotonic() - t0 >= 0.25


def test_switch_and_spare_core(monkeypatch):
    monkeypatch.setenv(aside.ENV_SWITCH, "0")
    assert not aside.enabled()
    monkeypatch.setenv(aside.ENV_SWITCH, "1")
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.setattr(aside, "others_running", lambda: 0)
    assert aside.enabled()
    monkeypatch.setattr(aside, "others_running", lambda: 1)  # both cores busy
    assert not aside.enabled()
    monkeypatch.setattr(os, "cpu_count", lambda: 4)
    assert aside.enabled()
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    monkeypatch.setattr(aside, "others_running", lambda: 0)
    assert not aside.enabled()


def test_others_running_counts_a_busy_process():
    """A process spinning beside this one is counted (on Linux, at once)."""
    if not os.path.exists("/proc/loadavg"):
        pytest.skip("no /proc/loadavg")
    spin = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    try:
        time.sleep(0.5)
        busy = max(aside.others_running() for _ in range(20))
    finally:
        spin.kill()
        spin.wait()
    assert busy >= 1


@pytest.mark.parametrize("role", sorted(aside.HOOK_ARGS))
def test_every_role_has_its_arguments(role):
    """HOOK_ARGS lists a hook's arguments after t as mbs.hooks documents them."""
    import mbs.hooks as hooks
    doc = next(line for line in hooks.__doc__.splitlines() if line.startswith(role + " "))
    listed = doc.split("(", 1)[1].split(")", 1)[0].replace(" ", "").split(",")
    assert listed[0] == "t" and tuple(listed[1:]) == aside.HOOK_ARGS[role]
    assert role in aside.TYPING_ORDER


def test_cli_help_and_bad_job_file(tmp_path):
    """--help explains it; a file that is not a job file is a clear error, not a traceback."""
    r = subprocess.run([sys.executable, "-m", "mbs.aside", "--help"], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "hooks into numba's cache" in r.stdout
    bad = tmp_path / "jobs.pkl"
    bad.write_text("not a pickle")
    r = subprocess.run([sys.executable, "-m", "mbs.aside", str(bad)], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "not a job file" in r.stderr and "Traceback" not in r.stderr


class ColdLoop:
    """A loop copy whose _run_steps has not compiled yet (what start() looks at)."""
    from numba import njit as _njit
    _run_steps = _njit(lambda: 0)


def test_no_helper_when_nothing_can_start_one(tmp_path, monkeypatch):
    """A temporary folder that cannot be written costs only the speed-up: start() gives
    None and the run goes on compiling in its own process."""
    monkeypatch.setattr(aside, "enabled", lambda: True)
    monkeypatch.setattr(aside, "jobs", lambda loop, w, rec_ch: [("m", "f", ())])

    def refuse(*args, **kwargs):
        raise OSError("read-only temporary folder")
    monkeypatch.setattr(aside.tempfile, "mkstemp", refuse)
    assert aside.start(ColdLoop, None, None) is None
    monkeypatch.undo()
    monkeypatch.setattr(aside, "enabled", lambda: True)
    monkeypatch.setattr(aside, "jobs", lambda loop, w, rec_ch: [("m", "f", ())])
    monkeypatch.setattr(aside.subprocess, "Popen", refuse)
    monkeypatch.setattr(aside.tempfile, "tempdir", str(tmp_path))
    assert aside.start(ColdLoop, None, None) is None
    assert list(tmp_path.iterdir()) == []  # the job file is removed again


def test_helper_gets_this_process_path_and_job_file(monkeypatch):
    """The helper is `python -m mbs.aside JOBFILE` with this process's sys.path as its
    PYTHONPATH (it imports mbs and the hooks from where this process did) and the
    switch off (it starts no helper of its own); stop() removes the job file."""
    import pickle
    seen = {}

    class Proc:
        def __init__(self, cmd, env, **kw):
            seen.update(cmd=cmd, env=env)

        def poll(self):
            return 0
    monkeypatch.setattr(aside, "enabled", lambda: True)
    monkeypatch.setattr(aside, "jobs", lambda loop, w, rec_ch: [("m", "f", ())])
    monkeypatch.setattr(aside.subprocess, "Popen", Proc)
    proc = aside.start(ColdLoop, None, None)
    assert seen["cmd"][1:3] == ["-m", "mbs.aside"]
    assert seen["env"]["PYTHONPATH"].split(os.pathsep) == [p for p in sys.path if p]
    assert seen["env"][aside.ENV_SWITCH] == "0"
    with open(seen["cmd"][3], "rb") as f:
        assert pickle.load(f)["jobs"] == [("m", "f", ())]
    aside.stop(proc)
    assert not os.path.exists(seen["cmd"][3])

