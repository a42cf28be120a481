"""The suite's own set-up (tests/conftest.py): the slow-first list names real files."""
from pathlib import Path

from conftest import ROOT, SLOW_FILES_FIRST


def test_slow_files_listed_first_exist():
    missing = [f for f in SLOW_FILES_FIRST if not (ROOT / f).is_file()]
    assert not missing, f"tests/conftest.py SLOW_FILES_FIRST names missing files: {missing}"
    assert len(set(SLOW_FILES_FIRST)) == len(SLOW_FILES_FIRST)
    assert all(Path(f).name.startswith("test_") for f in SLOW_FILES_FIRST)
