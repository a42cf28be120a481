"""Suite-wide set-up: numba caches keyed on the sources they depend on.

Tests call compiled controller and coman_model functions directly, not only through
mbs.dirdyn (which keys the caches of the hooks it binds). Keying every module of those
packages with cached numba functions here, before anything is compiled, means an edit
of, say, controller/muscles.py is never answered by a stale cached controller.step
(mbs.cache explains the problem)."""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    import importlib

    from mbs.cache import key_caches
    names = [f"{package}.{f.stem}" for package in ("controller", "coman_model")
             for f in sorted((ROOT / package).glob("*.py"))
             if f.stem != "__init__" and "cache=True" in f.read_text()]
    key_caches([importlib.import_module(n) for n in names])


#: the test files that take longest with cold caches (seconds in one cold run on 2 cores,
#: `pytest --durations=0`, summed per file), run first. xdist's --dist loadfile hands
#: files to the workers in collection order; starting the long ones first keeps one
#: worker from finishing a long file alone at the end (longest-processing-time-first
#: scheduling). A file missing from the list keeps its place after these.
SLOW_FILES_FIRST = (   # measured 2026-12-21, 14:25 UTC (a fresh clone, 4 min 25 s)
    "tests/tools/test_experiments.py",       # 69 s
    "tests/sim/test_dirdyn.py",              # 46 s
    "tests/mbs/test_mbs_llvm.py",            # 40 s
    "tests/mbs/test_mbs_numba_cache.py",     # 30 s
    "tests/coman/test_scenarios.py",         # 26 s
    "tests/sim/test_point_subset.py",        # 22 s (and since then one loop more)
    "tests/tools/test_gait_analysis.py",     # 20 s
    "tests/runtime/test_rt_lockstep.py",     # 19 s
    "tests/sim/test_sim_bad_input.py",       # 17 s
    "tests/mbs/test_mbs_expressions.py",     # 17 s
    "tests/coman/test_human.py",             # 17 s
)


def pytest_collection_modifyitems(config, items):
    rank = {f: i for i, f in enumerate(SLOW_FILES_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(rank)))
