"""Hill-Geyer muscle-reflex controller for the CoMan (imports neither mbs nor coman_model).

Modules: io (input/output layouts and robot mapping), muscles (Hill MTU), geometry
(moment arms), reflexes (Geyer-Herr rules, delays), hg_main (one controller period),
params (27 reflex parameters, configuration, dynamic scaling).
"""
from .io import ControllerInputs, ControllerOutputs, N_IN, N_OUT
from .params import (ControllerConfig, build_params, default_reflex_params,
                     load_reflex_params, save_reflex_params, validate_reflex_params,
                     ParameterError, REFLEX_PARAM_NAMES)
from .hg_main import Controller, N_STATE, reset, step

__all__ = [
    "ControllerInputs", "ControllerOutputs", "N_IN", "N_OUT", "ControllerConfig",
    "build_params", "default_reflex_params", "load_reflex_params", "save_reflex_params",
    "validate_reflex_params", "ParameterError", "REFLEX_PARAM_NAMES", "Controller",
    "N_STATE", "reset", "step",
]
