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
