import os
from pathlib import Path

import pytest

import mbs


@pytest.fixture(scope="session")
def model_dir():
    """A persistent folder for the test models, so numba's cache survives between runs."""
    base = Path(os.environ.get("MBS_CACHE_DIR", Path.home() / ".cache" / "mbs")) / "test_models"
    base.mkdir(parents=True, exist_ok=True)
    return base


@pytest.fixture(scope="session")
def load(model_dir):
    cache = {}

    def _load(model):
        if model.name not in cache:
            cache[model.name] = mbs.load(model, folder=model_dir)
        return cache[model.name]
    return _load
