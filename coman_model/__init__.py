"""The IIT CoMan humanoid for mbs: description (23 joints + floating base) and variants.

See :mod:`coman_model.description` (data tables, conventions, choices) and
:mod:`coman_model.variants` (registered models: coman, coman_groundwalker,
coman_skywalker, coman_skywalker_ropes).
"""
from .description import HOME, build_coman, composite_inertia, whole_body_com  # noqa: F401
