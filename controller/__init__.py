"""Hill-Geyer muscle-reflex controller for the CoMan (imports neither mbs nor coman_model).

Modules: io (input/output layouts and robot mapping), muscles (Hill MTU), geometry
(moment arms), reflexes (Geyer-Herr rules, delays), hg_main (one controller period),
params (27 reflex parameters, configuration, dynamic scaling); the subpackage runtime
is the fixed-rate robot loop around hg_main.step (``python -m controller.runtime``).

Use from Python::

    from controller import Controller, ControllerInputs
    c = Controller()                    # Table 5.2 parameters, CoMan scaling, seed 0
    c.reset(ControllerInputs(...))      # initial posture
    tau = c.step(ControllerInputs(...)) # every 1 ms -> ControllerOutputs (paper convention)

Use from compiled code (simulator RK4 loop, robot loop)::

    params = controller.build_params(reflex_dict, ControllerConfig(...))  # float64[N_PARAMS]
    state = np.zeros(controller.N_STATE)
    controller.reset(inputs, state, params, seed)      # inputs: float64[N_IN], io.IN_*
    controller.step(inputs, state, params, out)        # out: float64[6], io.OUT_*
    # both are numba.njit functions: call them from inside other njit code.
    # io.robot_to_inputs / io.outputs_to_robot map CoMan joint angles and torques.

Numba caching: ``cache=True`` keys each cached function on its own source file only, so
after an edit of, say, muscles.py or params.py a cached ``hg_main.step`` (which inlines
the muscle code and the parameter offsets) would be stale. Every compiled function of
this package therefore keys its cache entries also on the digest of all the package's
modules (controller.jit.SOURCE_DIGEST), in every process (the robot runtime, tools
calling the controller directly); the simulator and the test suite key them on the
sources they depend on instead (``mbs.cache.key_caches``).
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
