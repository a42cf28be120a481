"""mbs: a Robotran-style symbolic multibody engine (sympy generator -> numba code).

Generic: knows nothing of CoMan or muscles. See ARCHITECTURE.md.
"""
from .loader import GeneratedModel, StaleEquationsError, load  # noqa: F401
from .model import Body, Constraint, Joint, Link, Model, ModelError, Point  # noqa: F401

__version__ = "0.1.0"
