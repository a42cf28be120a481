"""The searched parameter space: names, bounds and defaults of one controller rule set.

Everything the optimizers and the command line know about the parameters comes from a
:class:`ParameterSpace`; :func:`reflex_space` builds the one of the report's 27 reflex
parameters (Table 3.1 layout, Table 5.2 bounds and values) from :mod:`controller.params`.
A second rule set only needs a second builder, registered in :data:`SPACES`.

The optimizers work in the unit cube: ``u = (x - lower) / (upper - lower)``, the
normalisation of the report's bounds used for CMA-ES (one common step size for all
parameters) and, equivalently, for PSO (equations 5.1-5.4 act per dimension and are
linear in x and v, so the affine map changes nothing in the trajectory).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np

from controller import params as cparams
from controller.io import ROBOT_JOINTS


@dataclass(frozen=True)
class ParameterSpace:
    """Named box ``lower <= x <= upper`` with a default point.

    names: parameter names (tuple of str); lower, upper, defaults: float arrays of the
    same length, in the parameters' own units; validate: optional function of a
    ``{name: value}`` dict returning a clean copy or raising
    :class:`controller.ParameterError` (the rule set's own checks); apply: optional
    function ``(values dict, settings) -> (reflex dict, settings)`` for a space that
    searches something else than the reflex parameters (default: the values are the
    reflex parameters, the settings unchanged).
    """
    name: str
    names: tuple
    lower: np.ndarray
    upper: np.ndarray
    defaults: np.ndarray
    validate_dict: object = None
    apply: object = None

    def __post_init__(self):
        n = len(self.names)
        for what in ("lower", "upper", "defaults"):
            a = np.asarray(getattr(self, what), dtype=float)
            if a.shape != (n,):
                raise ValueError(f"{self.name}: {what} has shape {a.shape}, expected ({n},)")
            object.__setattr__(self, what, a)
        bad = [nm for nm, lo, hi in zip(self.names, self.lower, self.upper) if not lo < hi]
        if bad:
            raise ValueError(f"{self.name}: empty range for {bad}")

    @property
    def dim(self) -> int:
        return len(self.names)

    def to_unit(self, x) -> np.ndarray:
        """Parameters -> unit cube (no clipping)."""
        return (np.asarray(x, dtype=float) - self.lower) / (self.upper - self.lower)

    def from_unit(self, u) -> np.ndarray:
        """Unit cube -> parameters, clipped to the bounds (a candidate on a bound stays
        on it despite rounding)."""
        x = self.lower + np.asarray(u, dtype=float) * (self.upper - self.lower)
        return np.clip(x, self.lower, self.upper)

    def to_dict(self, x) -> dict:
        x = np.asarray(x, dtype=float)
        if x.shape != (self.dim,):
            raise cparams.ParameterError(f"{self.name}: expected {self.dim} values, got shape {x.shape}")
        return self.validate({n: float(v) for n, v in zip(self.names, x)})

    def validate(self, d: dict) -> dict:
        """Checked copy of a {name: value} dict; ParameterError names every bad entry."""
        if self.validate_dict is not None:
            return self.validate_dict(d)
        return cparams.validate_bounded(
            d, {n: (lo, hi) for n, lo, hi in zip(self.names, self.lower, self.upper)},
            f"{self.name} parameters")

    def walk_inputs(self, x, settings):
        """(reflex parameters, walk settings) of one candidate x of this space."""
        values = self.to_dict(x)
        if self.apply is None:
            return values, settings
        return self.apply(values, settings)

    def vector(self, d: dict) -> np.ndarray:
        clean = self.validate(d)
        return np.array([clean[n] for n in self.names])

    def load(self, path) -> np.ndarray:
        """Parameter vector from a JSON file: a {name: value} object, or a
        best_params.json of tools/optimize.py (its "params" entry), or a shipped file of
        coman_model/params (its "reflex" entry)."""
        path = Path(path)
        try:
            d = json.loads(path.read_text())
        except OSError as e:
            raise cparams.ParameterError(f"{path}: cannot read: {e}") from e
        except json.JSONDecodeError as e:
            raise cparams.ParameterError(f"{path}: invalid JSON: {e}") from e
        for key in ("params", "reflex"):   # best_params.json, a shipped parameter file
            if isinstance(d, dict) and isinstance(d.get(key), dict):
                d = d[key]
        try:
            return self.vector(d)
        except cparams.ParameterError as e:
            raise cparams.ParameterError(f"{path}: {e}") from e


def reflex_space(rules: str = "coman2013") -> ParameterSpace:
    """The 27 reflex parameters of a controller rule set (controller.params.RULE_SETS):
    for coman2013 the report's Table 3.1 names, Table 5.2 bounds and values; for gh2010
    Geyer & Herr's rules with Geyer's nominal values."""
    rs = cparams.rule_set(rules)
    return ParameterSpace(
        name="reflex_table_5_2" if rules == "coman2013" else f"reflex_{rules}",
        names=tuple(rs.names), lower=[rs.bounds[n][0] for n in rs.names],
        upper=[rs.bounds[n][1] for n in rs.names], defaults=[rs.defaults[n] for n in rs.names],
        validate_dict=partial(cparams.validate_reflex_params, rules=rules))


#: the start servo's searched quantities: the target pose of the six sagittal joints
#: (model coordinates [rad]; the GroundWalker's hips flex with q < 0, its knees with
#: q > 0) and its times [s] (coman_model.interface.start_servo_spec)
SERVO_JOINT_BOUNDS = {"Hip": (-1.2, 0.5), "Knee": (0.0, 1.4), "Ank": (-0.6, 0.6)}
SERVO_TIME_BOUNDS = {"t_ramp": (0.1, 1.0), "t_release": (0.1, 1.5), "fade": (0.02, 0.5)}
#: the servoed joints: the six sagittal joints the start servo drives
SERVO_JOINTS = ROBOT_JOINTS


def _servo_bounds(joint):
    return next(b for k, b in SERVO_JOINT_BOUNDS.items() if k in joint)


def servo_values(spec: dict) -> dict:
    """The start servo space's {name: value} of a start servo spec."""
    out = {f"pose_{j}": float(spec["pose"][j]) for j in SERVO_JOINTS}
    out.update({k: float(spec[k]) for k in SERVO_TIME_BOUNDS})
    return out


def servo_spec(values: dict, base: dict | None = None) -> dict:
    """The start servo spec of the space's {name: value} (the inverse of
    :func:`servo_values`), other settings (the gains) from ``base``."""
    return {**(base or {}), "pose": {j: values[f"pose_{j}"] for j in SERVO_JOINTS},
            **{k: values[k] for k in SERVO_TIME_BOUNDS}}


def _apply_servo(values, settings):
    """(the settings' fixed reflex parameters, settings with the candidate's start servo;
    its gains from the settings' own start servo)."""
    import dataclasses
    if settings.fixed_reflex is None:
        raise ValueError("the start_servo space searches the start servo of fixed reflex "
                         "parameters: set WalkSettings.fixed_reflex")
    servo = servo_spec(values, settings.start_servo)
    return settings.fixed_reflex, dataclasses.replace(settings, start_servo=servo)


def start_servo_space() -> ParameterSpace:
    """The start servo of a fixed gait (report s.3.2.1's first walk initiation, the
    report's s.5.2 wish: "optimize only for parameters giving a stable gait and ...
    not care about the initiation"): the six sagittal joints' target pose and the
    servo's ramp, release and fade times, with a neutral default (mid-range pose)."""
    bounds = {f"pose_{j}": _servo_bounds(j) for j in SERVO_JOINTS}
    bounds.update(SERVO_TIME_BOUNDS)
    names = tuple(bounds)
    lo = [bounds[n][0] for n in names]
    hi = [bounds[n][1] for n in names]
    return ParameterSpace(name="start_servo", names=names, lower=lo, upper=hi,
                          defaults=[(a + b) / 2 for a, b in zip(lo, hi)],
                          apply=_apply_servo)


def _apply_reflex_and_servo(values, settings, reflex_names=()):
    """(the candidate's reflex parameters, settings with its start servo)."""
    import dataclasses
    reflex = {n: values[n] for n in reflex_names}
    return _apply_servo(values, dataclasses.replace(settings, fixed_reflex=reflex))


def _validate_reflex_and_extra(d, reflex=None, extra=None):
    """Checked copy of a dict of a reflex space's and another space's values."""
    clean = reflex.validate({n: v for n, v in d.items() if n not in extra.names})
    clean.update(extra.validate({n: d[n] for n in extra.names if n in d}))
    return clean


#: the suffix of the name of a space that searches a rule set's reflex parameters and the
#: start servo together (SPACES key "gh2010" + SERVO_SUFFIX)
SERVO_SUFFIX = "+start_servo"


def reflex_space_name(name: str) -> str:
    """The SPACES key of the reflex rules' own space within space `name`
    (``gh2010+start_servo``, ``gh2010+placement`` -> ``gh2010``; a reflex space's own
    name unchanged)."""
    return name.removesuffix(SERVO_SUFFIX).removesuffix(PLACEMENT_SUFFIX)


def reflex_start_servo_space(rules: str = "gh2010") -> ParameterSpace:
    """The 27 reflex parameters of a rule set and the start servo together (a gait and
    its start, polished as one)."""
    return _joined(reflex_space(rules), start_servo_space(), SERVO_SUFFIX,
                   _apply_reflex_and_servo)


def _joined(reflex: ParameterSpace, extra: ParameterSpace, suffix: str, apply) -> ParameterSpace:
    """The space of a rule set's reflex parameters followed by another space's, named
    reflex.name + suffix; apply(values, settings, reflex_names=...) maps a candidate."""
    return ParameterSpace(
        name=f"{reflex.name}{suffix}", names=reflex.names + extra.names,
        lower=np.r_[reflex.lower, extra.lower], upper=np.r_[reflex.upper, extra.upper],
        defaults=np.r_[reflex.defaults, extra.defaults],
        validate_dict=partial(_validate_reflex_and_extra, reflex=reflex, extra=extra),
        apply=partial(apply, reflex_names=reflex.names))


#: swing-leg placement's searched ControllerConfig fields (controller.params, place_*)
#: and their bounds: gain [1/rad], damping [s/rad], rest target [rad], distance and speed
#: feedback [rad/m], [rad s/m]. Gain and damping start at 0 (off: the gait unchanged), so a
#: continuation can begin from a gait that walks without it.
PLACEMENT_BOUNDS = {"place_gain": (0.0, 4.0), "place_damp": (0.0, 0.5),
                    "place_alpha0": (0.0, 0.6), "place_c_d": (-2.0, 2.0),
                    "place_c_v": (-1.0, 1.0)}
#: the suffix of the name of a space that searches a rule set's reflex parameters and
#: swing-leg placement together (SPACES key "gh2010" + PLACEMENT_SUFFIX)
PLACEMENT_SUFFIX = "+placement"


def placement_values(config: dict) -> dict:
    """The placement space's {name: value} of a WalkSettings.config dict (the
    ControllerConfig defaults where it sets none)."""
    base = cparams.ControllerConfig()
    return {n: float(config.get(n, getattr(base, n))) for n in PLACEMENT_BOUNDS}


def _apply_reflex_and_placement(values, settings, reflex_names=()):
    """(the candidate's reflex parameters, settings whose controller config has its
    placement)."""
    import dataclasses
    config = {**settings.config, **{n: values[n] for n in PLACEMENT_BOUNDS}}
    return {n: values[n] for n in reflex_names}, dataclasses.replace(settings, config=config)


def placement_space() -> ParameterSpace:
    """Swing-leg placement's five numbers (PLACEMENT_BOUNDS; ControllerConfig.place_*,
    Song & Geyer 2015), ControllerConfig's defaults (off) as the default point."""
    names = tuple(PLACEMENT_BOUNDS)
    defaults = placement_values({})
    return ParameterSpace(name="placement", names=names,
                          lower=[PLACEMENT_BOUNDS[n][0] for n in names],
                          upper=[PLACEMENT_BOUNDS[n][1] for n in names],
                          defaults=[defaults[n] for n in names])


def reflex_placement_space(rules: str = "gh2010") -> ParameterSpace:
    """The 27 reflex parameters of a rule set and swing-leg placement together."""
    return _joined(reflex_space(rules), placement_space(), PLACEMENT_SUFFIX,
                   _apply_reflex_and_placement)


#: space name -> space builder; the walk evaluation and tools/optimize.py use this
SPACES = {"reflex": reflex_space, "gh2010": partial(reflex_space, "gh2010"),
          "start_servo": start_servo_space,
          "reflex" + SERVO_SUFFIX: partial(reflex_start_servo_space, "coman2013"),
          "gh2010" + SERVO_SUFFIX: reflex_start_servo_space,
          "gh2010" + PLACEMENT_SUFFIX: reflex_placement_space}
DEFAULT_SPACE = "reflex"


def get_space(name: str = DEFAULT_SPACE) -> ParameterSpace:
    try:
        return SPACES[name]()
    except KeyError:
        raise ValueError(f"unknown parameter space {name!r}; known: {sorted(SPACES)}") from None
