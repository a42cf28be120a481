"""coman_model.walking.summarize: foot strikes from the controller's stance flag, with
the flag's flickers at lift-off and bounces at touch-down not counted as steps."""
import numpy as np

from coman_model.walking import summarize


class _Run:
    """The channels summarize reads, without a model (no step length)."""

    def __init__(self, t, stance):
        self.t = t
        self.channels = {"stance": 2, "waist_pos": 3}
        self._d = {"stance": stance, "waist_pos": np.c_[0.5 * t, 0 * t, 0.5 + 0 * t]}
        self.meta = {}

    def __getitem__(self, name):
        return self._d[name]


def _flag(t, spans):
    return np.array([any(a <= ti < b for a, b in spans) for ti in t], dtype=float)


def test_strikes_ignore_flicker_and_bounce():
    t = np.arange(0.0, 4.0, 0.002)
    # right: stance from t0, lift-off at 0.6 with a 4 ms flicker, strike at 1.2 with a
    # 10 ms bounce (stance 1.2-1.21, swing 1.21-1.214), lift-off 1.8, strike 2.4
    right = _flag(t, [(0, 0.6), (0.602, 0.606), (1.2, 1.21), (1.214, 1.8), (2.4, 4.0)])
    # left: stance until 0.0 + strikes at 0.9 and 2.1 (clean)
    left = _flag(t, [(0.9, 1.5), (2.1, 2.7), (3.3, 4.0)])
    s = summarize(_Run(t, np.c_[right, left]))
    assert s["n_strikes"] == 5
    np.testing.assert_allclose(s["strike_times"], [0.9, 1.2, 2.1, 2.4, 3.3], atol=1e-9)
    assert s["strike_legs"] == ["left", "right", "left", "right", "left"]
    assert s["mean_speed"] == np.float64(0.5) or abs(s["mean_speed"] - 0.5) < 1e-12
