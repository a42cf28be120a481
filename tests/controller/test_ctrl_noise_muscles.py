"""ControllerConfig.noise_muscles: the stimulation noise on some muscles only (a
diagnostic of which muscles' noise a fall needs, docs/gait.md). The muscles kept get the
same noise as with all of them; the others none."""
import numpy as np
import pytest

import controller as ctrl
from controller import hg_main
from controller.params import MUSCLE_NAMES, ParameterError, noise_mask


def _stimulations(config, periods=300):
    """Applied and raw stimulations (periods, 14) of the controller in open loop (the
    reflex outputs held at fixed values, hg_main's S_OPEN_LOOP), so that only the noise
    makes them differ."""
    params = ctrl.params.build_params(None, config)
    state = np.zeros(hg_main.N_STATE)
    inputs = np.zeros(ctrl.io.N_IN)
    inputs[ctrl.io.IN_Q:ctrl.io.IN_Q + 6] = np.radians([170.0, 170.0, 90.0] * 2)
    inputs[ctrl.io.IN_GRF_R] = inputs[ctrl.io.IN_GRF_L] = 150.0
    out = np.zeros(ctrl.io.N_OUT)
    hg_main.reset(inputs, state, params, 7)
    state[hg_main.S_OPEN_LOOP] = 1.0
    state[hg_main.S_STIM_RAW:hg_main.S_STIM_RAW + 14] = np.linspace(0.2, 0.99, 14)
    stim, raw = [], []
    for k in range(periods):
        inputs[ctrl.io.IN_TIME] = k * config.dt
        hg_main.step(inputs, state, params, out)
        stim.append(state[hg_main.S_STIM:hg_main.S_STIM + 14].copy())
        raw.append(state[hg_main.S_STIM_RAW:hg_main.S_STIM_RAW + 14].copy())
    return np.array(stim), np.array(raw)


def test_noise_on_the_muscles_named_only():
    base = ctrl.ControllerConfig(noise_amp=0.05)
    all_, raw = _stimulations(base)
    some, raw_some = _stimulations(base.replace(noise_muscles=("SOL", "HFL")))
    np.testing.assert_array_equal(raw_some, raw)  # the reflexes saw the same inputs
    kept = [leg * 7 + MUSCLE_NAMES.index(m) for leg in (0, 1) for m in ("SOL", "HFL")]
    others = [i for i in range(14) if i not in kept]
    np.testing.assert_array_equal(some[:, kept], all_[:, kept])  # the same draws
    clipped = np.clip(raw[:, others], 0.01, 1.0)
    np.testing.assert_array_equal(some[:, others], clipped)      # no noise at all
    assert np.abs(all_[:, others] - clipped).max() > 1e-3        # which all would have had


def test_default_is_every_muscle_and_names_are_checked():
    c = ctrl.ControllerConfig()
    assert c.noise_muscles == MUSCLE_NAMES and noise_mask(c.noise_muscles) == 127
    assert ctrl.ControllerConfig(noise_muscles=["GAS"]).noise_muscles == ("GAS",)  # JSON list
    assert noise_mask("VAS") == 1 << MUSCLE_NAMES.index("VAS")
    with pytest.raises(ParameterError, match="unknown muscle.*'GLUT'"):
        ctrl.ControllerConfig(noise_muscles=("GLU", "GLUT"))
    with pytest.raises(ParameterError, match="noise_muscles"):
        ctrl.ControllerConfig(noise_muscles=3)
