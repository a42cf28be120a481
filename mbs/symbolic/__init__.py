"""sympy generator: Model -> straight-line dynamics (Python source and LLVM kernels) and
their metadata; mbs.symbolic.generator says which module builds which function."""
from .generator import FUNCTIONS, generate  # noqa: F401
from .tree import Tree  # noqa: F401
