"""The 27 parameters (report Tables 3.1 / 5.2), JSON I/O with validation, scaling."""
import json
import math

import numpy as np
import pytest

from controller import params as P

# Table 5.2 of the report, typed in again here (value, min, max).
TABLE_5_2 = {
    "S0_SOL": (0.0133, 0.01, 0.02), "S0_TA": (0.0129, 0.01, 0.02),
    "S0_GAS": (0.0145, 0.01, 0.02), "S0_VAS": (0.2692, 0.03, 0.95),
    "S0_HAM": (0.0299, 0.01, 0.5), "S0_GLU": (0.0408, 0.01, 0.5),
    "S0_HFL": (0.4058, 0.01, 0.5), "G_SOL": (0.7345, 0.7, 3.0),
    "G_TA": (2.1304, 0.4, 4.0), "G_SOL_TA": (0.0608, 0.0, 0.6),
    "G_GAS": (0.6655, 0.0, 2.0), "G_VAS": (1.9257, 0.6, 15.0),
    "G_HAM": (0.6357, 0.0, 0.9), "G_GLU": (0.3454, 0.0, 0.7),
    "G_HFL": (0.6969, 0.1, 4.0), "G_HAM_HFL": (85.8509, 0.0, 150.0),
    "l_off_TA": (0.5227, 0.5, 0.95), "phi_knee_off": (2.8271, 2.5, 3.14),
    "l_off_HFL": (0.4414, 0.0, 0.8), "l_off_HAM": (1.7233, 0.75, 2.0),
    "k_phi": (1.5097, 0.0, 5.0), "k_bw": (2.5897, 0.05, 6.0),
    "k_p": (5.4631, 1.4, 24.0), "k_d": (0.65, 0.05, 1.0),
    "k_lean": (2.6112, 0.5, 6.5), "delta_S": (0.8862, 0.1, 1.4),
    "theta_ref": (0.0492, 0.017, 0.11),
}


def test_defaults_and_bounds_are_table_5_2():
    assert len(P.REFLEX_PARAM_NAMES) == 27
    assert set(P.REFLEX_PARAM_NAMES) == set(TABLE_5_2)
    for n, (v, lo, hi) in TABLE_5_2.items():
        assert P.REFLEX_DEFAULTS[n] == v
        assert P.REFLEX_BOUNDS[n] == (lo, hi)
        assert lo <= v <= hi
    # Table 3.1 groups: 7 pre-stimulations, 9 gains, 4 offsets, 5 gains, 2 special
    names = P.REFLEX_PARAM_NAMES
    assert all(n.startswith("S0_") for n in names[:7])
    assert all(n.startswith("G_") for n in names[7:16])
    assert names[16:20] == ("l_off_TA", "phi_knee_off", "l_off_HFL", "l_off_HAM")
    assert names[20:25] == ("k_phi", "k_bw", "k_p", "k_d", "k_lean")
    assert names[25:] == ("delta_S", "theta_ref")


def test_json_round_trip(tmp_path):
    d = P.default_reflex_params()
    d["k_p"] = 7.25
    f = tmp_path / "p.json"
    P.save_reflex_params(f, d)
    assert json.loads(f.read_text())["k_p"] == 7.25
    assert P.load_reflex_params(f) == d
    p = P.build_params(P.load_reflex_params(f))
    assert p[P.P_K_P] == 7.25 and p[P.P_G_HAM_HFL] == 85.8509


@pytest.mark.parametrize("edit, word", [
    (lambda d: d.update(k_foo=1.0), "unknown"),
    (lambda d: d.pop("k_d"), "missing"),
    (lambda d: d.update(k_p=24.0001), "outside bounds"),
    (lambda d: d.update(S0_SOL=0.0099), "outside bounds"),
    (lambda d: d.update(theta_ref=float("nan")), "not finite"),
    (lambda d: d.update(G_TA="2"), "not a number"),
    (lambda d: d.update(G_TA=True), "not a number"),
])
def test_invalid_sets_are_clear_errors(tmp_path, edit, word):
    d = P.default_reflex_params()
    edit(d)
    with pytest.raises(P.ParameterError, match=word):
        P.validate_reflex_params(d)
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(d))
    with pytest.raises(P.ParameterError, match=word):
        P.load_reflex_params(f)
    with pytest.raises(P.ParameterError):
        P.build_params(d)


def test_bounds_are_inclusive_and_error_names_parameter():
    d = P.default_reflex_params()
    d["k_p"], d["G_SOL_TA"] = 24.0, 0.0
    P.validate_reflex_params(d)
    d["k_lean"] = 99.0
    with pytest.raises(P.ParameterError, match="k_lean"):
        P.validate_reflex_params(d)


def test_invalid_json_file(tmp_path):
    f = tmp_path / "x.json"
    f.write_text("{not json")
    with pytest.raises(P.ParameterError, match="invalid JSON"):
        P.load_reflex_params(f)


def test_vector_dict_round_trip():
    v = P.reflex_vector(P.default_reflex_params())
    assert v.shape == (27,)
    assert P.reflex_dict(v) == P.default_reflex_params()


def test_scaled_values_match_report_and_spec():
    md = P.scaled_muscle_data(0.427, 0.354)
    # F_max x lambda_M: 4000, 800, 1500, 6000, 3000, 1500, 2000 N
    assert np.allclose(md[:, 0], np.array([4000, 800, 1500, 6000, 3000, 1500, 2000]) * 0.354)
    assert md[0, 0] == pytest.approx(1416.0)
    # l_opt, l_slack x lambda_L (SOL 0.04 -> 0.01708 m, 0.26 -> 0.11102 m)
    assert md[0, 1] == pytest.approx(0.01708) and md[0, 2] == pytest.approx(0.11102)
    # v_max x 1/sqrt(lambda_L): 6 -> 9.18, 12 -> 18.36 l_opt/s (spec s.8)
    assert md[0, 3] == pytest.approx(9.182, abs=1e-3)
    assert md[1, 3] == pytest.approx(18.364, abs=1e-3)
    p = P.build_params()
    # soft limit 0.3 N m/deg x lambda_M lambda_L = 2.60 N m/rad (spec s.8)
    assert p[P.P_SOFT_C] == pytest.approx(0.3 * 180 / math.pi * 0.354 * 0.427)
    assert p[P.P_SOFT_C] == pytest.approx(2.60, abs=0.005)
    # body weight normaliser: 0.354 * 80 kg * 9.81
    assert p[P.P_BODY_WEIGHT] == pytest.approx(0.354 * 80 * 9.81)
    # delays are not scaled by default (report s.6.1), are with scale_time
    assert p[P.P_DELAY_L] == 0.020
    q = P.build_params(config=P.ControllerConfig(scale_time=True))
    assert q[P.P_DELAY_L] == pytest.approx(0.020 * math.sqrt(0.427))
    assert q[P.P_TAU_ACT] == pytest.approx(0.010 * math.sqrt(0.427))
    # no scaling reproduces Geyer's 80 kg table
    u = P.build_params(config=P.unscaled_config())
    assert np.array_equal(u[P.P_MUSCLE:P.P_GEOM], P.MUSCLE_DATA_80KG.ravel())


def test_scaling_exponents_are_dimensionally_consistent():
    lL, lM = 0.427, 0.354
    lT = math.sqrt(lL)
    f = lambda name: P.scale_factor(P.DIMENSIONS[name], lL, lM)
    # Froude similarity keeps g
    assert f("acceleration") == pytest.approx(1.0)
    # force = mass * acceleration, torque/rad = force * length, rate = 1/time
    assert f("force") == pytest.approx(lM * f("acceleration"))
    assert f("torque_per_rad") == pytest.approx(f("force") * f("length"))
    assert f("rate") == pytest.approx(1.0 / f("time"))
    assert f("time") == pytest.approx(lT)
    assert f("weight") == pytest.approx(lM)
    # each scaled muscle quantity follows its dimension
    md80, md = P.MUSCLE_DATA_80KG, P.scaled_muscle_data(lL, lM)
    assert np.allclose(md[:, 0] / md80[:, 0], f("force"))
    assert np.allclose(md[:, 1] / md80[:, 1], f("length"))
    assert np.allclose(md[:, 2] / md80[:, 2], f("length"))
    assert np.allclose(md[:, 3] / md80[:, 3], f("rate"))
    # absolute CE speed v_max*l_opt [m/s] scales like a velocity sqrt(lambda_L), i.e. the
    # Froude number v^2/(g l) of the muscle is invariant
    v80 = md80[:, 3] * md80[:, 1]
    v = md[:, 3] * md[:, 1]
    assert np.allclose((v ** 2 / md[:, 1]) / (v80 ** 2 / md80[:, 1]), 1.0)
    # maximal muscle torque scales like body weight x leg length
    g80 = P.GEOMETRY_80KG[:, 0] * md80[P.PAIR_MUSCLE, 0]
    g = P.scaled_geometry(lL, lM)[:, 0] * md[P.PAIR_MUSCLE, 0]
    assert np.allclose(g / g80, lM * lL)


def test_delay_longer_than_buffer_is_rejected():
    with pytest.raises(P.ParameterError, match="delay"):
        P.build_params(config=P.ControllerConfig(delay_long=0.2))
    with pytest.raises(P.ParameterError):
        P.build_params(config=P.ControllerConfig(n_lower=0))


def test_config_dict_round_trip():
    c = P.ControllerConfig(noise_amp=0.0, torque_limit=30.0)
    assert P.ControllerConfig.from_dict(c.to_dict()) == c
    with pytest.raises(P.ParameterError, match="unknown"):
        P.ControllerConfig.from_dict({"nope": 1})


@pytest.mark.parametrize("field, rows, fmax_80kg", [
    ("hip_strength", [4, 5, 6], [3000, 1500, 2000]),    # HAM, GLU, HFL [GM]
    ("ankle_strength", [0, 1, 2], [4000, 800, 1500]),   # SOL, TA, GAS [GM]
    ("muscle_strength", list(range(7)), [4000, 800, 1500, 6000, 3000, 1500, 2000]),
])
def test_strength_scales_only_its_muscles_fmax(field, rows, fmax_80kg):
    base = P.build_params()
    strong = P.build_params(config=P.ControllerConfig(**{field: 1.5}))
    md0 = base[P.P_MUSCLE:P.P_GEOM].reshape(P.N_MUSCLES_LEG, P.N_MD)
    md1 = strong[P.P_MUSCLE:P.P_GEOM].reshape(P.N_MUSCLES_LEG, P.N_MD)
    # Geyer's F_max x lambda_M x 1.5 for these muscles; everything else unchanged
    assert md1[rows, P.MD_FMAX] == pytest.approx(np.array(fmax_80kg) * 0.354 * 1.5)
    others = [k for k in range(P.N_MUSCLES_LEG) if k not in rows]
    assert np.array_equal(md1[others], md0[others])   # (none for muscle_strength)
    assert np.array_equal(md1[rows, 1:], md0[rows, 1:])
    assert np.array_equal(np.delete(strong, np.arange(P.P_MUSCLE, P.P_GEOM)),
                          np.delete(base, np.arange(P.P_MUSCLE, P.P_GEOM)))
    for bad in (0.0, -1.0):
        with pytest.raises(P.ParameterError, match=field):
            P.build_params(config=P.ControllerConfig(**{field: bad}))
