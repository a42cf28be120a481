"""Bad ControllerConfig values: NaN, infinities outside the soft limits, wrong types.
The error is a ParameterError naming every offending field."""
import json
import math
from dataclasses import fields

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controller.params import (LIMIT_FIELDS, P_KNEE_LOW, ControllerConfig, ParameterError,
                               build_params)

NUMERIC = [f.name for f in fields(ControllerConfig) if f.type in ("float", "int")]
BAD = st.sampled_from([math.nan, math.inf, -math.inf, "0.1", None, [1.0], True])


@given(name=st.sampled_from(NUMERIC), value=BAD)
@settings(max_examples=150, deadline=None)
def test_bad_value_names_the_field(name, value):
    if isinstance(value, float) and math.isinf(value) and name in LIMIT_FIELDS:
        ControllerConfig(**{name: value})  # an infinite soft limit means "no limit"
        return
    with pytest.raises(ParameterError) as err:
        ControllerConfig(**{name: value})
    assert f"{name}: " in str(err.value)


def test_every_bad_field_is_listed():
    with pytest.raises(ParameterError) as err:
        ControllerConfig(dt=math.nan, f_stance="20", n_lower=2.5, scale_time="no")
    msg = str(err.value)
    for part in ("dt: NaN", "f_stance: not a number ('20')", "n_lower: expected an integer",
                 "scale_time: expected true/false"):
        assert part in msg


def test_from_dict_checks_and_reads_strict_json_limits():
    with pytest.raises(ParameterError, match="noise_amp: NaN"):
        ControllerConfig.from_dict({"noise_amp": math.nan})
    # a strict-JSON record (mbs.results.write_json) holds infinite limits as strings
    d = json.loads(json.dumps({**ControllerConfig().to_dict(), "knee_low": "-Infinity"}))
    cfg = ControllerConfig.from_dict(d)
    assert cfg.knee_low == -math.inf
    p = build_params(config=cfg)
    assert p[P_KNEE_LOW] == -math.inf and not any(map(math.isnan, p))
    with pytest.raises(ParameterError, match="knee_up: not a number"):
        ControllerConfig.from_dict({"knee_up": "Infinite"})
