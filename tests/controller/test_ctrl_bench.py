"""Smoke test of tools/bench_controller.py (argparse). A measured run is not part of the
suite: compiling its loop costs ~10 s."""
import runpy
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[2] / "tools" / "bench_controller.py"


def test_bench_help(capsys, monkeypatch):
    monkeypatch.setattr(sys, "argv", [str(BENCH), "--help"])
    with pytest.raises(SystemExit) as e:
        runpy.run_path(str(BENCH), run_name="__main__")
    assert e.value.code == 0
    assert "--periods" in capsys.readouterr().out
