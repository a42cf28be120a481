"""The suite's own set-up (tests/conftest.py): the slow-first list names real files."""
import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _suite_conftest():
    # by path: under xdist a bare `import conftest` can find a sub-folder's conftest.py
    spec = importlib.util.spec_from_file_location("_suite_conftest", HERE / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_slow_files_listed_first_exist():
    slow = _suite_conftest().SLOW_FILES_FIRST
    missing = [f for f in slow if not (HERE.parent / f).is_file()]
    assert not missing, f"tests/conftest.py SLOW_FILES_FIRST names missing files: {missing}"
    assert len(set(slow)) == len(slow) and all(Path(f).name.startswith("test_") for f in slow)
