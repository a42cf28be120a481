"""mbs: a Robotran-style symbolic multibody engine (sympy generator -> numba code).

Generic: knows nothing of CoMan or muscles. A Model (bodies, joints, points, links,
constraints) goes through mbs.symbolic's generator to generated code, which mbs.load
loads; mbs.dirdyn simulates it with the user's hooks (mbs.hooks: Robotran's user
functions); coman_model and tools build on it, never the other way round.
"""
from .loader import GeneratedModel, StaleEquationsError, load  # noqa: F401
from .model import Body, Constraint, Joint, Link, Model, ModelError, Point  # noqa: F401

__version__ = "0.1.0"
