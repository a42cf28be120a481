"""sympy generator: Model -> straight-line, numba-compiled dynamics (see ARCHITECTURE.md)."""
from .generator import FUNCTIONS, generate  # noqa: F401
from .tree import Tree  # noqa: F401
