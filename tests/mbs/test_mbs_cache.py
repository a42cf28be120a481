"""mbs.load(Model) generates once per description into the cache; project_root() does
not depend on the current directory."""
from pathlib import Path

import numpy as np

import mbs
import mbs.symbolic
from mbs.loader import project_root
from models import double_pendulum


def test_load_model_cached_by_description(tmp_path, monkeypatch):
    monkeypatch.setenv("MBS_CACHE_DIR", str(tmp_path))
    made = []
    real = mbs.symbolic.generate
    monkeypatch.setattr(mbs.symbolic, "generate",
                        lambda model, *a, **k: made.append(model.name) or real(model, *a, **k))
    first = mbs.load(double_pendulum(), jit=False)
    again = mbs.load(double_pendulum(), jit=False)
    assert made == ["double_pendulum"]  # the second load reads the cached files
    assert again.folder == first.folder and first.folder.is_relative_to(tmp_path)
    heavier = mbs.load(double_pendulum(m2=2.5), jit=False)
    assert made == ["double_pendulum"] * 2 and heavier.folder != first.folder
    q = np.array([0.3, -0.4])
    assert not np.array_equal(heavier.mass_matrix(q), first.mass_matrix(q))
    assert np.array_equal(again.mass_matrix(q), first.mass_matrix(q))
    assert not list(tmp_path.glob("models/.*"))  # no half-written folder left


def test_project_root_ignores_current_directory(tmp_path, monkeypatch):
    expected = Path(mbs.__file__).resolve().parent.parent
    assert project_root() == expected
    monkeypatch.chdir(tmp_path)
    (tmp_path / "pyproject.toml").write_text("[tool.mbs.models]\n")
    (tmp_path / "mbs").mkdir()
    assert project_root() == expected
