"""Suite-wide set-up: numba caches keyed on the sources they depend on.

Tests call compiled controller and plant functions directly, not only through
mbs.dirdyn (which keys the caches of the hooks it binds). Keying them here, before
anything is compiled, means an edit of, say, controller/muscles.py is never answered
by a stale cached controller.step (mbs.cache explains the problem)."""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    import importlib

    from mbs.cache import key_caches
    names = ("controller.hg_main", "coman_model.plant", "coman_model.interface",
             "coman_model.perturb")
    key_caches([importlib.import_module(n) for n in names])
