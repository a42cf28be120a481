"""numba cache entries of the controller are keyed on the package's sources (controller.jit).

A process that does not key its caches itself (``python -m controller.runtime``, a tool
calling the controller directly; not the test suite, whose conftest keys them) used to
be served entries compiled against older sources of *another* module: after an edit of
params.py alone, ``geometry.*`` and ``hg_main.step`` still read the parameters at the old
offsets and the robot runtime sent torque references of 1e13 N m (the lock-step test
failed on that warm cache). Here a copy of the package runs in plain subprocesses with
their own numba cache folder: a copied params.py with the muscle and geometry blocks one
slot later must be seen by geometry.arm_hip, whose own file did not change.
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# which params slot geometry.arm_hip reads (params[i] = i), and whether it came from the cache
PROBE = """
import json, numpy as np
from controller import geometry, params
p = np.arange(params.N_PARAMS, dtype=np.float64)
slot = geometry.arm_hip(p, 0)
print(json.dumps(dict(slot=slot, expected=params.P_GEOM + params.G_R0,
                      hits=sum(geometry.arm_hip.stats.cache_hits.values()))))
"""


def _probe(tree, cache):
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(tree), NUMBA_CACHE_DIR=str(cache))
    r = subprocess.run([sys.executable, "-c", PROBE], cwd=str(tree), env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_an_edit_of_params_alone_is_not_answered_by_a_stale_cached_function(tmp_path):
    tree = tmp_path / "tree"
    (tree / "controller").mkdir(parents=True)
    for f in (ROOT / "controller").glob("*.py"):
        shutil.copy2(f, tree / "controller" / f.name)
    cache = tmp_path / "numba_cache"

    first = _probe(tree, cache)
    assert first["slot"] == first["expected"] and first["hits"] == 0
    again = _probe(tree, cache)                      # unchanged sources: served from the cache
    assert again["slot"] == first["expected"] and again["hits"] == 1

    params_py = tree / "controller" / "params.py"
    text = params_py.read_text()
    line = "P_MUSCLE = N_REFLEX + len(_CFG_NAMES) "
    assert text.count(line) == 1
    params_py.write_text(text.replace(line, "P_MUSCLE = N_REFLEX + len(_CFG_NAMES) + 1 "))
    edited = _probe(tree, cache)                     # geometry.py itself is unchanged
    assert edited["expected"] == first["expected"] + 1
    assert edited["slot"] == edited["expected"], "a stale cache entry was served"
