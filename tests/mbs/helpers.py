"""Shared helpers for the mbs tests."""
from __future__ import annotations

import tempfile

import numpy as np

import mbs
from reference import Reference


def load_interpreted(model, folder=None):
    """Generate `model` and load it as plain Python (jit=False) in a temporary folder."""
    if folder is None:
        tmp = tempfile.TemporaryDirectory(prefix="mbs_test_")
        eq = mbs.load(model, jit=False, folder=tmp.name)
        eq._tmp = tmp  # keep the folder alive as long as eq
        return eq
    return mbs.load(model, jit=False, folder=folder)


def reference_for(model, eq, freeze=None):
    """Reference dynamics using the generated model's q order and frc/trq row order."""
    return Reference(model, coords=eq.joints, freeze=freeze, bodies=eq.bodies)


def assert_close(actual, expected, rtol=1e-10, what="", atol=1e-14):
    """max |actual - expected| <= rtol * max |expected| + atol."""
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} vs {expected.shape}"
    assert np.all(np.isfinite(actual)), f"{what}: non-finite values {actual}"
    scale = float(np.abs(expected).max()) if expected.size else 0.0
    err = float(np.abs(actual - expected).max()) if expected.size else 0.0
    assert err <= rtol * scale + atol, f"{what}: max error {err:.3e} vs scale {scale:.3e}"
