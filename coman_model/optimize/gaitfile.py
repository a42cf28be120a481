"""Gait files: reflex parameters together with the walk they were tuned for.

A gait is more than 27 numbers: the same parameters walk or fall depending on the rule
set, the controller options, the start and the actuators. A gait file (JSON) keeps them
together, so that ``tools/walk.py --gait FILE`` and ``tools/validate_gait.py FILE`` run
exactly the walk the optimisation saw::

    {"rules": "gh2010",
     "reflex": {"S0_SOL": ..., ...},            # the 27 parameters of the rule set
     "settings": {...},                         # coman_model.optimize.evaluate.WalkSettings
     "provenance": {...}}                       # how it was found (commands, budget)

``coman_model/params/walk.json`` is the shipped one.
"""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

from controller import ParameterError, validate_reflex_params

from .evaluate import WalkSettings
from .space import get_space, placement_values, reflex_space_name, servo_values

#: the shipped CoMan gait
SHIPPED = Path(__file__).resolve().parent.parent / "params" / "walk.json"


def save_gait(path, reflex: dict, settings: WalkSettings, provenance: dict, **extra) -> Path:
    """Write a gait file (parameters validated against the settings' space)."""
    space = get_space(settings.space)
    clean = space.validate(dict(reflex))
    doc = dict(rules=rules_of(settings), reflex=clean, settings=settings.to_dict(),
               provenance=provenance, **extra)
    path = Path(path)
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


def rules_of(settings: WalkSettings) -> str:
    """The controller rule set a WalkSettings runs."""
    if settings.walker != "coman":
        return "gh2010"            # the bridge walkers run Geyer & Herr's rules
    return settings.controller_config().rules


def load_gait(path) -> tuple[dict, WalkSettings, dict]:
    """(reflex dict, WalkSettings, whole document) of a gait file. Raises
    ParameterError naming the file and what is wrong."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text())
    except OSError as e:
        raise ParameterError(f"{path}: cannot read: {e}") from e
    except json.JSONDecodeError as e:
        raise ParameterError(f"{path}: invalid JSON: {e}") from e
    if not isinstance(doc, dict) or not {"reflex", "settings"} <= set(doc):
        raise ParameterError(f"{path}: not a gait file (needs 'reflex' and 'settings'; a bare "
                             "parameter file goes to --params)")
    try:
        settings = WalkSettings(**doc["settings"])
    except (TypeError, ValueError) as e:
        raise ParameterError(f"{path}: bad 'settings': {e}") from e
    rules = rules_of(settings)
    if doc.get("rules", rules) != rules:
        raise ParameterError(f"{path}: rules {doc['rules']!r} but its settings run {rules!r}")
    try:
        reflex = validate_reflex_params(doc["reflex"], rules)
    except ParameterError as e:
        raise ParameterError(f"{path}: {e}") from None
    return reflex, settings, doc


def gait_inputs(space, x, settings: WalkSettings, gait_space: str | None = None):
    """(reflex parameters, WalkSettings) that a gait file stores for candidate x of
    `space`, searched under `settings`: the whole reflex parameter set (the pinned ones,
    WalkSettings.pinned, included) and the settings with what the candidate sets (a start
    servo), nothing fixed or pinned any more, naming `gait_space` (default: the reflex
    rules' own space of settings.space, :func:`~coman_model.optimize.space.reflex_space_name`)."""
    reflex, settings = space.walk_inputs(x, settings)
    return {**reflex, **settings.pinned}, replace(
        settings, pinned={}, fixed_reflex=None,
        space=gait_space or reflex_space_name(settings.space))


def gait_vector(space, reflex: dict, settings: WalkSettings):
    """The vector of `space` for a gait's reflex parameters, its settings' start servo and
    swing-leg placement (the inverse of :func:`gait_inputs`): a space of reflex
    parameters takes the first, a start servo space the second, a space of both both, a
    placement space the reflex parameters and the placement of the settings' controller
    config (ControllerConfig's defaults, off, where it sets none). ParameterError names
    what the space needs and the gait lacks, or what is out of its bounds."""
    values = dict(reflex, **placement_values(settings.config))
    if settings.start_servo is not None:
        values.update(servo_values(settings.start_servo))
    return space.vector({n: values[n] for n in space.names if n in values})
